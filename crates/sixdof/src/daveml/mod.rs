//! DAVE-ML (ANSI/AIAA S-119-2011) models: `DAVEfunc` files read into a [`DaveModel`]
//! and compiled into a function graph ([`crate::graph`]), so an imported model is
//! evaluated in any scalar and trim and linearization keep exact derivatives.
//!
//! What is read: the `fileHeader` (kept as provenance); every `variableDef` with its
//! `units`, `initialValue`, `minValue`/`maxValue` (applied as limits wherever the
//! variable takes its value), flags (`isInput`, `isOutput`, `isState`,
//! `isStateDeriv`, `isStdAIAA`) and `calculation` in MathML-2 content markup
//! ([`mathml`]); `breakpointDef`s; `griddedTableDef`s; `function`s, gridded
//! (`independentVarRef`s with their `min`, `max` and `extrapolate`, a `dependentVarRef`,
//! a `functionDefn` holding or referring to a gridded table) or simple
//! (`independentVarPts` / `dependentVarPts`), interpolated linearly; and `checkData`
//! with its `staticShot`s ([`check`]). Ungridded tables and interpolation other than
//! linear are refused by name, as is any element of the model this reader does not
//! know; documentation elements (`description`, `provenance`, `reference` ...) are kept
//! out of the way.
//!
//! A variable takes its value, in this order of precedence, from its `calculation`, the
//! function whose output it is, the caller (an input), or its `initialValue`. Values
//! stay in the file's own units inside the model; [`units`] converts them where they
//! cross into sixdof.

pub mod check;
mod mathml;
pub mod units;

use std::collections::HashMap;
use std::path::Path;

use roxmltree::{Document, Node, ParsingOptions};

use crate::graph::table::{Breakpoints, Dimension, Extrapolation, Table};
use crate::graph::{Expr, GraphBuilder, GraphError};

/// Why a DAVE-ML file was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DaveError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Read {
        /// The path as given.
        path: String,
        /// Why.
        reason: String,
    },
    /// The file is wrong at a place.
    #[error("{file}:{line}: <{element}>: {message}")]
    Invalid {
        /// File name.
        file: String,
        /// Line, from 1.
        line: u32,
        /// The element (with its identifying attribute, if any).
        element: String,
        /// What is wrong.
        message: String,
    },
}

/// The document being read, for errors that name the file and the line.
pub(crate) struct Reader<'a, 'i> {
    file: &'a str,
    doc: &'a Document<'i>,
}

impl Reader<'_, '_> {
    /// The error at `node`.
    pub(crate) fn error(&self, node: Node, message: &str) -> DaveError {
        let line = self.doc.text_pos_at(node.range().start).row;
        let tag = node.tag_name().name();
        let id = ["varID", "bpID", "gtID", "name"]
            .iter()
            .find_map(|a| node.attribute(*a).map(|v| format!(" {a}=\"{v}\"")))
            .unwrap_or_default();
        DaveError::Invalid {
            file: self.file.to_string(),
            line,
            element: format!("{tag}{id}"),
            message: message.to_string(),
        }
    }
}

/// The file's header: what the model is and which version.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// The model's name (`fileHeader name`).
    pub name: String,
    /// `fileVersion`, where given.
    pub version: Option<String>,
    /// `creationDate`, where given.
    pub created: Option<String>,
    /// The header's description, whitespace collapsed.
    pub description: String,
}

/// A `variableDef`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// `name`.
    pub name: String,
    /// `varID`, by which calculations, functions and check data refer to it.
    pub id: String,
    /// `units`, as written (see [`units`]).
    pub units: String,
    /// `initialValue`.
    pub initial: Option<f64>,
    /// `minValue`: the variable is limited to at least this.
    pub min: Option<f64>,
    /// `maxValue`: the variable is limited to at most this.
    pub max: Option<f64>,
    /// `isInput`.
    pub is_input: bool,
    /// `isOutput`.
    pub is_output: bool,
    /// `isState`.
    pub is_state: bool,
    /// `isStateDeriv`.
    pub is_state_derivative: bool,
    /// `isStdAIAA`.
    pub is_standard: bool,
    /// The `calculation`, its variables named by `varID`.
    pub calculation: Option<Expr>,
    /// Line of the definition.
    pub line: u32,
}

/// A `function`: a gridded table of its input variables, giving its output variable.
#[derive(Debug, Clone, PartialEq)]
struct Function {
    /// `varID`s of the independent variables, one per dimension, with their `min`/`max`.
    inputs: Vec<(String, Option<f64>, Option<f64>)>,
    /// `varID` of the dependent variable.
    output: String,
    table: Table,
    line: u32,
}

/// One signal of a static shot's expected values.
#[derive(Debug, Clone, PartialEq)]
pub struct Expected {
    /// The variable, by index in [`DaveModel::variables`].
    pub variable: usize,
    /// The expected value, in the variable's units.
    pub value: f64,
    /// The shot's tolerance (`tol`), if it gives one.
    pub tolerance: Option<f64>,
}

/// A `staticShot` of the file's `checkData`: inputs and the outputs they must give.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticShot {
    /// `name`.
    pub name: String,
    /// Line of the shot.
    pub line: u32,
    /// `checkInputs`: variable index and value.
    pub inputs: Vec<(usize, f64)>,
    /// `checkOutputs`.
    pub outputs: Vec<Expected>,
    /// `internalValues`: intermediate values the file also gives.
    pub internal: Vec<Expected>,
}

/// A DAVE-ML model (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct DaveModel {
    /// The file's name, for messages.
    pub file: String,
    /// The header.
    pub header: Header,
    /// The variables, in the file's order.
    pub variables: Vec<Variable>,
    functions: Vec<Function>,
    /// The check data.
    pub shots: Vec<StaticShot>,
}

/// Elements that document the model and do not change what it computes.
const DOCUMENTATION: [&str; 6] = [
    "description",
    "provenance",
    "provenanceRef",
    "reference",
    "modificationRecord",
    "author",
];

/// The element children of a node.
fn elements<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> + Clone {
    node.children().filter(|n| n.is_element())
}

/// All the text inside a node (comments left out), whitespace collapsed.
fn text_of(node: Node) -> String {
    let text: String = node
        .descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join(" ");
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl DaveModel {
    /// Reads a DAVE-ML file (size-capped).
    pub fn read(path: &Path) -> Result<Self, DaveError> {
        let text = crate::io::read_capped(path).map_err(|e| DaveError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses the text of a DAVE-ML file; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Self, DaveError> {
        let options = ParsingOptions {
            allow_dtd: true,
            nodes_limit: 5_000_000,
            ..ParsingOptions::default()
        };
        let doc = Document::parse_with_options(text, options).map_err(|e| {
            let pos = e.pos();
            DaveError::Invalid {
                file: file.to_string(),
                line: pos.row,
                element: "xml".into(),
                message: e.to_string(),
            }
        })?;
        let reader = Reader { file, doc: &doc };
        let root = doc.root_element();
        if root.tag_name().name() != "DAVEfunc" {
            return Err(reader.error(root, "a DAVE-ML model's root element is DAVEfunc"));
        }
        let mut model = DaveModel {
            file: file.to_string(),
            header: Header::default(),
            variables: Vec::new(),
            functions: Vec::new(),
            shots: Vec::new(),
        };
        let mut breakpoints: HashMap<String, Breakpoints> = HashMap::new();
        let mut tables: HashMap<String, Node> = HashMap::new();
        let mut checks = Vec::new();
        let mut functions = Vec::new();
        for node in elements(root) {
            match node.tag_name().name() {
                "fileHeader" => model.header = header(node),
                "variableDef" => model.variables.push(variable(&reader, node)?),
                "breakpointDef" => {
                    let id = required(&reader, node, "bpID")?;
                    let values = numbers(&reader, child(&reader, node, "bpVals")?)?;
                    let set = Breakpoints::new(id, values)
                        .map_err(|e| reader.error(node, &e.to_string()))?;
                    if breakpoints.insert(id.to_string(), set).is_some() {
                        return Err(reader.error(node, "bpID defined twice"));
                    }
                }
                "griddedTableDef" => {
                    let id = required(&reader, node, "gtID")?;
                    if tables.insert(id.to_string(), node).is_some() {
                        return Err(reader.error(node, "gtID defined twice"));
                    }
                }
                "ungriddedTableDef" => {
                    return Err(reader.error(
                        node,
                        "ungridded tables are not read: give the data on a grid (griddedTableDef)",
                    ))
                }
                "function" => functions.push(node),
                "checkData" => checks.push(node),
                name if DOCUMENTATION.contains(&name) => {}
                other => {
                    return Err(reader.error(
                        node,
                        &format!("'{other}' is not an element of a DAVEfunc this reader knows"),
                    ))
                }
            }
        }
        let mut ids = HashMap::new();
        for (i, v) in model.variables.iter().enumerate() {
            if ids.insert(v.id.clone(), i).is_some() {
                return Err(DaveError::Invalid {
                    file: file.to_string(),
                    line: v.line,
                    element: format!("variableDef varID=\"{}\"", v.id),
                    message: "varID defined twice".into(),
                });
            }
        }
        for node in functions {
            let f = function(&reader, node, &breakpoints, &tables)?;
            for id in f.inputs.iter().map(|(id, _, _)| id).chain([&f.output]) {
                if !ids.contains_key(id) {
                    return Err(reader.error(node, &format!("no variableDef has varID '{id}'")));
                }
            }
            let out = &model.variables[ids[&f.output]];
            if out.calculation.is_some() {
                return Err(reader.error(
                    node,
                    &format!(
                        "'{}' has a calculation and is a function's output",
                        f.output
                    ),
                ));
            }
            if model.functions.iter().any(|g| g.output == f.output) {
                return Err(reader.error(
                    node,
                    &format!("'{}' is the output of two functions", f.output),
                ));
            }
            model.functions.push(f);
        }
        for node in checks {
            for shot in elements(node) {
                match shot.tag_name().name() {
                    "staticShot" => model.shots.push(static_shot(&reader, shot, &model, &ids)?),
                    name if DOCUMENTATION.contains(&name) => {}
                    other => {
                        return Err(reader.error(
                            shot,
                            &format!("'{other}' check data are not read (static shots are)"),
                        ))
                    }
                }
            }
        }
        Ok(model)
    }

    /// The variable of a `varID`.
    pub fn variable(&self, id: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.id == id)
    }

    /// Adds the model's variables to `builder`, each named `prefix` + its `varID`; an
    /// input takes the expression `input(variable)` gives (over the builder's names),
    /// or, where that is `None`, its initial value. A variable's limits apply to
    /// whatever value it takes.
    pub fn define(
        &self,
        builder: &mut GraphBuilder,
        prefix: &str,
        input: &mut dyn FnMut(&Variable) -> Option<Expr>,
    ) -> Result<(), DaveError> {
        let name = |id: &str| format!("{prefix}{id}");
        for v in &self.variables {
            let function = self.functions.iter().find(|f| f.output == v.id);
            let value = if let Some(calculation) = &v.calculation {
                renamed(calculation, &name)
            } else if let Some(f) = function {
                let args = f
                    .inputs
                    .iter()
                    .map(|(id, lo, hi)| limited(Expr::Var(name(id)), *lo, *hi))
                    .collect();
                Expr::table(&f.table, args)
            } else if let Some(expr) = v.is_input.then(|| input(v)).flatten() {
                expr
            } else if let Some(x) = v.initial {
                Expr::Const(x)
            } else if v.is_input {
                return Err(
                    self.error_at(v, "an input without an initialValue must be given a value")
                );
            } else {
                return Err(self.error_at(
                    v,
                    "has no calculation, no function, no initialValue and is not an input",
                ));
            };
            builder.define(&name(&v.id), limited(value, v.min, v.max));
        }
        Ok(())
    }

    fn error_at(&self, v: &Variable, message: &str) -> DaveError {
        DaveError::Invalid {
            file: self.file.clone(),
            line: v.line,
            element: format!("variableDef varID=\"{}\"", v.id),
            message: message.to_string(),
        }
    }

    /// A graph compile error in the terms of this file, where it concerns a variable
    /// named `prefix` + a `varID` of it.
    pub fn graph_error(&self, prefix: &str, error: &GraphError) -> Option<DaveError> {
        let own = |name: &str| name.strip_prefix(prefix).and_then(|id| self.variable(id));
        let strip = |name: &str| name.strip_prefix(prefix).unwrap_or(name).to_string();
        match error {
            GraphError::Unknown {
                name,
                referenced_by,
            } => own(referenced_by).map(|v| {
                self.error_at(
                    v,
                    &format!("uses '{}', which no variableDef defines", strip(name)),
                )
            }),
            GraphError::Cycle { cycle } => own(&cycle[0]).map(|v| {
                let ids: Vec<String> = cycle.iter().map(|n| strip(n)).collect();
                self.error_at(
                    v,
                    &format!("the calculations form a cycle: {}", ids.join(" -> ")),
                )
            }),
            GraphError::Duplicate { name } => own(name)
                .map(|v| self.error_at(v, "its name is taken by another part of the vehicle")),
            _ => None,
        }
    }

    /// The provenance in one line: file, model name, version.
    pub fn provenance(&self) -> String {
        let file = Path::new(&self.file)
            .file_name()
            .map_or(self.file.clone(), |f| f.to_string_lossy().into_owned());
        let mut line = format!("{file}: {}", self.header.name);
        if let Some(v) = &self.header.version {
            line += &format!(", {v}");
        }
        if let Some(d) = &self.header.created {
            line += &format!(" (created {d})");
        }
        line
    }
}

/// `x` limited to `[lo, hi]` where given.
fn limited(x: Expr, lo: Option<f64>, hi: Option<f64>) -> Expr {
    let x = match lo {
        Some(lo) => x.max(Expr::Const(lo)),
        None => x,
    };
    match hi {
        Some(hi) => x.min(Expr::Const(hi)),
        None => x,
    }
}

/// `expr` with every variable renamed by `name`.
fn renamed(expr: &Expr, name: &dyn Fn(&str) -> String) -> Expr {
    let r = |e: &Expr| renamed(e, name);
    match expr {
        Expr::Const(x) => Expr::Const(*x),
        Expr::Var(v) => Expr::Var(name(v)),
        Expr::Unary(op, a) => r(a).unary(*op),
        Expr::Binary(op, a, b) => r(a).binary(*op, r(b)),
        Expr::Sum(terms) => Expr::Sum(terms.iter().map(r).collect()),
        Expr::Product(factors) => Expr::Product(factors.iter().map(r).collect()),
        Expr::Piecewise { pieces, otherwise } => Expr::piecewise(
            pieces.iter().map(|(c, v)| (r(c), r(v))).collect(),
            r(otherwise),
        ),
        Expr::Table(t, args) => Expr::table(t, args.iter().map(r).collect()),
    }
}

fn header(node: Node) -> Header {
    let mut h = Header {
        name: node.attribute("name").unwrap_or("").to_string(),
        ..Header::default()
    };
    for c in elements(node) {
        match c.tag_name().name() {
            "fileVersion" => h.version = Some(text_of(c)),
            "creationDate" => h.created = c.attribute("date").map(str::to_string),
            "description" => h.description = text_of(c),
            _ => {}
        }
    }
    h
}

fn required<'a>(
    reader: &Reader,
    node: Node<'a, '_>,
    attribute: &str,
) -> Result<&'a str, DaveError> {
    node.attribute(attribute)
        .ok_or_else(|| reader.error(node, &format!("the attribute '{attribute}' is missing")))
}

fn child<'a, 'i>(
    reader: &Reader,
    node: Node<'a, 'i>,
    name: &str,
) -> Result<Node<'a, 'i>, DaveError> {
    elements(node)
        .find(|c| c.tag_name().name() == name)
        .ok_or_else(|| reader.error(node, &format!("the element '{name}' is missing")))
}

/// A number attribute, if present.
fn number_attribute(
    reader: &Reader,
    node: Node,
    attribute: &str,
) -> Result<Option<f64>, DaveError> {
    match node.attribute(attribute) {
        None => Ok(None),
        Some(text) => match text.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(reader.error(node, &format!("{attribute} '{text}' is not a number"))),
        },
    }
}

/// A list of numbers separated by commas or whitespace.
fn numbers(reader: &Reader, node: Node) -> Result<Vec<f64>, DaveError> {
    text_of(node)
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(reader.error(node, &format!("'{t}' is not a number"))),
        })
        .collect()
}

fn variable(reader: &Reader, node: Node) -> Result<Variable, DaveError> {
    let line = reader.doc.text_pos_at(node.range().start).row;
    let mut v = Variable {
        name: required(reader, node, "name")?.to_string(),
        id: required(reader, node, "varID")?.to_string(),
        units: node.attribute("units").unwrap_or("").to_string(),
        initial: number_attribute(reader, node, "initialValue")?,
        min: number_attribute(reader, node, "minValue")?,
        max: number_attribute(reader, node, "maxValue")?,
        is_input: false,
        is_output: false,
        is_state: false,
        is_state_derivative: false,
        is_standard: false,
        calculation: None,
        line,
    };
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo > hi {
            return Err(reader.error(node, &format!("minValue {lo} is above maxValue {hi}")));
        }
    }
    for c in elements(node) {
        match c.tag_name().name() {
            "isInput" => v.is_input = true,
            "isOutput" => v.is_output = true,
            "isState" => v.is_state = true,
            "isStateDeriv" => v.is_state_derivative = true,
            "isStdAIAA" => v.is_standard = true,
            "calculation" => {
                let math = child(reader, c, "math")?;
                v.calculation = Some(mathml::math(reader, math)?);
            }
            "uncertainty" => {
                return Err(reader.error(c, "uncertainty descriptions are not read"));
            }
            name if DOCUMENTATION.contains(&name) => {}
            other => {
                return Err(reader.error(c, &format!("'{other}' is not part of a variableDef")));
            }
        }
    }
    Ok(v)
}

/// The extrapolation rule of an `extrapolate` attribute (DAVE-ML's default: neither).
fn extrapolation(reader: &Reader, node: Node) -> Result<Extrapolation, DaveError> {
    match node.attribute("extrapolate").unwrap_or("neither") {
        "neither" => Ok(Extrapolation::Neither),
        "min" => Ok(Extrapolation::Min),
        "max" => Ok(Extrapolation::Max),
        "both" => Ok(Extrapolation::Both),
        other => Err(reader.error(
            node,
            &format!("extrapolate '{other}' is none of neither, min, max, both"),
        )),
    }
}

/// Only linear interpolation is read.
fn linear(reader: &Reader, node: Node) -> Result<(), DaveError> {
    match node.attribute("interpolate").unwrap_or("linear") {
        "linear" => Ok(()),
        other => Err(reader.error(
            node,
            &format!("interpolate '{other}' is not read: linear interpolation is"),
        )),
    }
}

fn function(
    reader: &Reader,
    node: Node,
    breakpoints: &HashMap<String, Breakpoints>,
    tables: &HashMap<String, Node>,
) -> Result<Function, DaveError> {
    let line = reader.doc.text_pos_at(node.range().start).row;
    let name = node.attribute("name").unwrap_or("function");
    let mut refs = Vec::new();
    let mut output = None;
    let mut definition = None;
    let mut simple = (None, None);
    for c in elements(node) {
        match c.tag_name().name() {
            "independentVarRef" => refs.push(c),
            "dependentVarRef" => output = Some(required(reader, c, "varID")?.to_string()),
            "functionDefn" => definition = Some(c),
            "independentVarPts" if simple.0.is_none() => simple.0 = Some(c),
            "dependentVarPts" => simple.1 = Some(c),
            "independentVarPts" => {
                return Err(reader.error(c, "a simple function has one independent variable"))
            }
            n if DOCUMENTATION.contains(&n) => {}
            other => return Err(reader.error(c, &format!("'{other}' is not part of a function"))),
        }
    }
    if let (Some(x), Some(y)) = simple {
        linear(reader, x)?;
        let set = Breakpoints::new(name, numbers(reader, x)?)
            .map_err(|e| reader.error(x, &e.to_string()))?;
        let dimension = Dimension {
            breakpoints: set,
            extrapolation: extrapolation(reader, x)?,
        };
        let table = Table::new(name, vec![dimension], numbers(reader, y)?)
            .map_err(|e| reader.error(y, &e.to_string()))?;
        return Ok(Function {
            inputs: vec![(required(reader, x, "varID")?.to_string(), None, None)],
            output: required(reader, y, "varID")?.to_string(),
            table,
            line,
        });
    }
    let output = output.ok_or_else(|| reader.error(node, "a function needs a dependentVarRef"))?;
    let definition =
        definition.ok_or_else(|| reader.error(node, "a function needs a functionDefn"))?;
    let mut grid = None;
    for c in elements(definition) {
        match c.tag_name().name() {
            "griddedTableDef" => grid = Some(c),
            "griddedTableRef" => {
                let id = required(reader, c, "gtID")?;
                grid = Some(*tables.get(id).ok_or_else(|| {
                    reader.error(c, &format!("no griddedTableDef has gtID '{id}'"))
                })?);
            }
            "ungriddedTableDef" | "ungriddedTableRef" => {
                return Err(reader.error(
                    c,
                    "ungridded tables are not read: give the data on a grid (griddedTableDef)",
                ))
            }
            n if DOCUMENTATION.contains(&n) => {}
            other => {
                return Err(reader.error(c, &format!("'{other}' is not part of a functionDefn")))
            }
        }
    }
    let grid =
        grid.ok_or_else(|| reader.error(definition, "a functionDefn needs a gridded table"))?;
    let bp_refs: Vec<Node> = elements(child(reader, grid, "breakpointRefs")?).collect();
    if bp_refs.len() != refs.len() {
        return Err(reader.error(
            node,
            &format!(
                "{} independentVarRefs for a table of {} dimensions",
                refs.len(),
                bp_refs.len()
            ),
        ));
    }
    let mut dimensions = Vec::new();
    let mut inputs = Vec::new();
    for (var, bp) in refs.iter().zip(&bp_refs) {
        linear(reader, *var)?;
        let id = required(reader, *bp, "bpID")?;
        let set = breakpoints
            .get(id)
            .ok_or_else(|| reader.error(*bp, &format!("no breakpointDef has bpID '{id}'")))?;
        dimensions.push(Dimension {
            breakpoints: set.clone(),
            extrapolation: extrapolation(reader, *var)?,
        });
        inputs.push((
            required(reader, *var, "varID")?.to_string(),
            number_attribute(reader, *var, "min")?,
            number_attribute(reader, *var, "max")?,
        ));
    }
    let values = numbers(reader, child(reader, grid, "dataTable")?)?;
    let table_name = grid
        .attribute("name")
        .or(grid.attribute("gtID"))
        .unwrap_or(name);
    let table = Table::new(table_name, dimensions, values)
        .map_err(|e| reader.error(grid, &e.to_string()))?;
    Ok(Function {
        inputs,
        output,
        table,
        line,
    })
}

fn static_shot(
    reader: &Reader,
    node: Node,
    model: &DaveModel,
    ids: &HashMap<String, usize>,
) -> Result<StaticShot, DaveError> {
    let mut shot = StaticShot {
        name: node.attribute("name").unwrap_or("").to_string(),
        line: reader.doc.text_pos_at(node.range().start).row,
        inputs: Vec::new(),
        outputs: Vec::new(),
        internal: Vec::new(),
    };
    for part in elements(node) {
        let kind = part.tag_name().name();
        if DOCUMENTATION.contains(&kind) {
            continue;
        }
        if !["checkInputs", "checkOutputs", "internalValues"].contains(&kind) {
            return Err(reader.error(part, &format!("'{kind}' is not part of a staticShot")));
        }
        for signal in elements(part).filter(|s| s.tag_name().name() == "signal") {
            let mut name = None;
            let mut value = None;
            let mut tolerance = None;
            for c in elements(signal) {
                match c.tag_name().name() {
                    "signalName" | "varID" => name = Some((c.tag_name().name(), text_of(c))),
                    "signalValue" => {
                        value = Some(
                            text_of(c)
                                .parse::<f64>()
                                .ok()
                                .filter(|x| x.is_finite())
                                .ok_or_else(|| {
                                    reader.error(c, &format!("'{}' is not a number", text_of(c)))
                                })?,
                        )
                    }
                    "tol" => {
                        tolerance = Some(
                            text_of(c)
                                .parse::<f64>()
                                .ok()
                                .filter(|x| *x >= 0.0)
                                .ok_or_else(|| {
                                    reader.error(
                                        c,
                                        &format!("tolerance '{}' is not a number >= 0", text_of(c)),
                                    )
                                })?,
                        )
                    }
                    _ => {}
                }
            }
            let (how, name) =
                name.ok_or_else(|| reader.error(signal, "a signal needs a signalName or varID"))?;
            let variable = if how == "varID" {
                ids.get(&name).copied()
            } else {
                model.variables.iter().position(|v| v.name == name)
            }
            .ok_or_else(|| reader.error(signal, &format!("the model has no variable '{name}'")))?;
            let value =
                value.ok_or_else(|| reader.error(signal, "a signal needs a signalValue"))?;
            match kind {
                "checkInputs" => {
                    if !model.variables[variable].is_input {
                        return Err(
                            reader.error(signal, &format!("'{name}' is not an input of the model"))
                        );
                    }
                    shot.inputs.push((variable, value))
                }
                "checkOutputs" => shot.outputs.push(Expected {
                    variable,
                    value,
                    tolerance,
                }),
                _ => shot.internal.push(Expected {
                    variable,
                    value,
                    tolerance,
                }),
            }
        }
    }
    Ok(shot)
}
