//! The XML of a JSBSim file: elements with the file and line they stand at, numbers,
//! and the errors that name them.

use roxmltree::{Document, Node, ParsingOptions};

/// Why a JSBSim file was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum JsbsimError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Read {
        /// The path as given.
        path: String,
        /// Why.
        reason: String,
    },
    /// The file is wrong, or holds what is not read, at a place.
    #[error("{file}:{line}: <{element}>: {message}")]
    Invalid {
        /// File name.
        file: String,
        /// Line, from 1.
        line: u32,
        /// The element, with its `name` attribute where it has one.
        element: String,
        /// What is wrong.
        message: String,
    },
}

/// Parses XML text; `file` names it in errors.
pub(crate) fn parse<'i>(text: &'i str, file: &str) -> Result<Document<'i>, JsbsimError> {
    let options = ParsingOptions {
        allow_dtd: true,
        nodes_limit: 5_000_000,
        ..ParsingOptions::default()
    };
    Document::parse_with_options(text, options).map_err(|e| JsbsimError::Invalid {
        file: file.to_string(),
        line: e.pos().row,
        element: "xml".into(),
        message: e.to_string(),
    })
}

/// A parsed file, for errors that name the file and the line.
#[derive(Clone, Copy)]
pub(crate) struct Source<'a, 'i> {
    pub file: &'a str,
    pub doc: &'a Document<'i>,
}

impl Source<'_, '_> {
    /// The line `node` starts on, from 1.
    pub fn line(&self, node: Node) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }

    /// The error at `node`.
    pub fn error(&self, node: Node, message: &str) -> JsbsimError {
        self.error_at(node, self.line(node), message)
    }

    /// The error about `node`, at `line` (a line inside it).
    pub fn error_at(&self, node: Node, line: u32, message: &str) -> JsbsimError {
        let tag = node.tag_name().name();
        let name = node
            .attribute("name")
            .map(|v| format!(" name=\"{v}\""))
            .unwrap_or_default();
        JsbsimError::Invalid {
            file: self.file.to_string(),
            line,
            element: format!("{tag}{name}"),
            message: message.to_string(),
        }
    }

    /// `file:line` of `node`, for notes.
    pub fn place(&self, node: Node) -> String {
        format!("{}:{}", self.file, self.line(node))
    }

    /// The element's text as one number.
    pub fn number(&self, node: Node) -> Result<f64, JsbsimError> {
        let text = text(node);
        match text.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(self.error(node, &format!("'{text}' is not a finite number"))),
        }
    }
}

/// The element children of a node.
pub(crate) fn elements<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> + Clone {
    node.children().filter(|n| n.is_element())
}

/// The first element child named `name`.
pub(crate) fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    elements(node).find(|n| n.tag_name().name() == name)
}

/// The text directly inside an element (comments left out), trimmed.
pub(crate) fn text(node: Node) -> String {
    node.children()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect::<String>()
        .trim()
        .to_string()
}

/// Elements that document a file and change nothing it computes.
pub(crate) fn is_documentation(node: Node) -> bool {
    matches!(
        node.tag_name().name(),
        "description" | "documentation" | "documentation_note" | "author" | "note"
    )
}

/// A `<property value="x">name</property>` declaration: the property's name (without a
/// leading `/`) and its value, 0 where none is given.
pub(crate) fn declaration(src: &Source, p: Node) -> Result<(String, f64), JsbsimError> {
    let value = match p.attribute("value") {
        None => 0.0,
        Some(v) => v
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| src.error(p, &format!("value '{v}' is not a finite number")))?,
    };
    Ok((text(p).trim_start_matches('/').to_string(), value))
}
