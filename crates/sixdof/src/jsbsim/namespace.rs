//! The property namespace of a JSBSim aircraft with a flight control system: what each
//! property read is, in this order:
//!
//! 1. a property a component, a system's `<function name=...>`, a function of
//!    `<aerodynamics>` or an engine defines: the graph's value of that name;
//! 2. a property a `<system>` declares (`<property value="...">`) and nothing defines:
//!    a parameter of that name, at the declared value (0 by default);
//! 3. a pilot's command ([`COMMANDS`]): the control it is;
//! 4. what `FGFCS` ties to a command where no component sets it: `fcs/throttle-pos-norm[i]`
//!    is `fcs/throttle-cmd-norm[i]`, and so are the mixture, propeller advance and
//!    feather positions; FGFCS keeps a surface's position in radians, degrees and its
//!    magnitude together (`fcs/elevator-pos-deg` is `fcs/elevator-pos-rad` in degrees
//!    where a component sets that, `fcs/mag-elevator-pos-rad` its magnitude); a surface
//!    position no component sets in any form is FGFCS's own property, which stays 0
//!    (the gear's `gear/gear-pos-norm` 1, down, as FGFCS starts it);
//! 5. a quantity of the flight ([`super::properties::standard`]);
//! 6. else it is refused ("a property no component defines").
//!
//! Engines are not read in this branch of the reader: `propulsion/...` properties are
//! refused where nothing defines them; [`Namespace::add_engine`] adds what an engine
//! defines.

use std::collections::HashMap;

use roxmltree::Node;

use super::engine::EngineModel;
use super::fcs::{defines, Dynamic};
use super::xml::{declaration, elements, is_documentation, JsbsimError, Source};
use crate::aircraft::ControlRole;
use crate::graph::Expr;

/// A pilot's command: the property (without an engine index `[i]`), the control it is,
/// its role, its limits and where it is held by default.
#[derive(Debug)]
pub struct Command {
    /// The property, `fcs/elevator-cmd-norm`.
    pub property: &'static str,
    /// The control's name.
    pub control: &'static str,
    /// Its role, if trim solves it.
    pub role: Option<ControlRole>,
    /// Limits, as JSBSim's commands go.
    pub limits: [f64; 2],
    /// Where a control without a role is held unless set (a pilot flies with the
    /// mixture rich, and FGFCS starts with the gear down).
    pub setting: f64,
}

const fn command(
    property: &'static str,
    control: &'static str,
    role: Option<ControlRole>,
    limits: [f64; 2],
    setting: f64,
) -> Command {
    Command {
        property,
        control,
        role,
        limits,
        setting,
    }
}

/// The pilot's commands a flight control system reads, as sixdof's controls (each a
/// fraction of travel). `throttle` moves every engine's `fcs/throttle-cmd-norm[i]`
/// together, as JSBSim's trim does; so do the mixture, advance and feather.
pub const COMMANDS: [Command; 15] = [
    command(
        "fcs/elevator-cmd-norm",
        "elevator",
        Some(ControlRole::Elevator),
        [-1.0, 1.0],
        0.0,
    ),
    command(
        "fcs/aileron-cmd-norm",
        "aileron",
        Some(ControlRole::Aileron),
        [-1.0, 1.0],
        0.0,
    ),
    command(
        "fcs/rudder-cmd-norm",
        "rudder",
        Some(ControlRole::Rudder),
        [-1.0, 1.0],
        0.0,
    ),
    command(
        "fcs/throttle-cmd-norm",
        "throttle",
        Some(ControlRole::Throttle),
        [0.0, 1.0],
        0.0,
    ),
    command(
        "fcs/pitch-trim-cmd-norm",
        "pitch_trim",
        None,
        [-1.0, 1.0],
        0.0,
    ),
    command(
        "fcs/roll-trim-cmd-norm",
        "roll_trim",
        None,
        [-1.0, 1.0],
        0.0,
    ),
    command("fcs/yaw-trim-cmd-norm", "yaw_trim", None, [-1.0, 1.0], 0.0),
    command("fcs/flap-cmd-norm", "flap", None, [0.0, 1.0], 0.0),
    command(
        "fcs/speedbrake-cmd-norm",
        "speedbrake",
        None,
        [0.0, 1.0],
        0.0,
    ),
    command("fcs/spoiler-cmd-norm", "spoiler", None, [0.0, 1.0], 0.0),
    command("gear/gear-cmd-norm", "gear", None, [0.0, 1.0], 1.0),
    command("fcs/steer-cmd-norm", "steer", None, [-1.0, 1.0], 0.0),
    command("fcs/mixture-cmd-norm", "mixture", None, [0.0, 1.0], 1.0),
    command("fcs/advance-cmd-norm", "advance", None, [0.0, 1.0], 0.0),
    command("fcs/feather-cmd-norm", "feather", None, [0.0, 1.0], 0.0),
];

/// `fcs/throttle-cmd-norm[1]` is `fcs/throttle-cmd-norm`: the base name and whether it
/// had an index.
fn base(name: &str) -> &str {
    match name.find('[') {
        Some(i) if name.ends_with(']') => &name[..i],
        _ => name,
    }
}

/// The pilot's command `name` is, if it is one.
pub fn command_of(name: &str) -> Option<&'static Command> {
    let b = base(name);
    COMMANDS.iter().find(|c| c.property == b)
}

/// The command FGFCS ties a position to (`fcs/throttle-pos-norm[i]` is
/// `fcs/throttle-cmd-norm[i]` ...), where no component sets it.
pub fn tied_command(name: &str) -> Option<&'static Command> {
    let b = base(name);
    let cmd = match b {
        "fcs/throttle-pos-norm" => "fcs/throttle-cmd-norm",
        "fcs/mixture-pos-norm" => "fcs/mixture-cmd-norm",
        "fcs/advance-pos-norm" => "fcs/advance-cmd-norm",
        "fcs/feather-pos-norm" => "fcs/feather-cmd-norm",
        _ => return None,
    };
    COMMANDS.iter().find(|c| c.property == cmd)
}

/// The surfaces whose positions FGFCS holds in radians, degrees and as a magnitude.
const SURFACES: [&str; 7] = [
    "elevator",
    "left-aileron",
    "right-aileron",
    "rudder",
    "flap",
    "speedbrake",
    "spoiler",
];

/// What FGFCS derives a surface position from where a component sets another form of
/// it: setting `fcs/X-pos-rad` sets `fcs/X-pos-deg` (and the other way round) and
/// `fcs/mag-X-pos-rad` (`FGFCS::SetDePos` ...). Gives the defined property and the
/// factor, and whether the magnitude is taken.
pub fn surface_form(name: &str, defined: &dyn Fn(&str) -> bool) -> Option<(String, f64, bool)> {
    let rest = name.strip_prefix("fcs/")?;
    let deg = 180.0 / std::f64::consts::PI;
    for s in SURFACES {
        let rad = format!("fcs/{s}-pos-rad");
        let degree = format!("fcs/{s}-pos-deg");
        let (magnitude, forms) = if rest == format!("{s}-pos-deg") {
            (false, [(rad, deg)])
        } else if rest == format!("{s}-pos-rad") {
            (false, [(degree, 1.0 / deg)])
        } else if rest == format!("mag-{s}-pos-rad") {
            if defined(&rad) {
                return Some((rad, 1.0, true));
            }
            (true, [(degree, 1.0 / deg)])
        } else {
            continue;
        };
        return forms
            .into_iter()
            .find(|(p, _)| defined(p))
            .map(|(p, f)| (p, f, magnitude));
    }
    None
}

/// What the file's systems define and declare, gathered before anything is compiled.
#[derive(Debug, Clone, Default)]
pub struct Namespace {
    /// Defined properties, with `file:line` of what defines each (the first definition).
    pub defined: HashMap<String, String>,
    /// Declared properties `(name, value)` that nothing defines: parameters.
    pub declared: Vec<(String, f64)>,
    /// Definitions added by engines.
    pub engine_definitions: Vec<(String, Expr)>,
    /// Internal states added by engines.
    pub engine_states: Vec<Dynamic>,
    /// Where each defined property is defined.
    pub sites: HashMap<String, Site>,
}

impl Namespace {
    /// Adds what one engine with its thruster defines (its properties and states).
    pub fn add_engine(&mut self, engine: &EngineModel, place: &str) {
        for (name, expr) in &engine.definitions {
            self.defined
                .entry(name.clone())
                .or_insert_with(|| place.to_string());
            self.engine_definitions.push((name.clone(), expr.clone()));
        }
        for s in &engine.states {
            // An engine's state rests where its rate is zero; trim solves it.
            self.engine_states.push(Dynamic {
                state: s.clone(),
                steady: s.input.clone(),
            });
        }
    }

    /// The value a declared property is held at, if it is one nothing defines.
    pub fn declared(&self, name: &str) -> Option<f64> {
        if self.defined.contains_key(name) {
            return None;
        }
        self.declared
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }
}

/// Where a defined property is defined: file, line and element, for errors.
#[derive(Debug, Clone)]
pub struct Site {
    /// The file.
    pub file: String,
    /// The line, from 1.
    pub line: u32,
    /// The element, with its name.
    pub element: String,
}

impl Site {
    /// The error at this site.
    pub fn error(&self, message: String) -> JsbsimError {
        JsbsimError::Invalid {
            file: self.file.clone(),
            line: self.line,
            element: self.element.clone(),
            message,
        }
    }
}

/// What the sections define and declare (components' names and outputs, systems'
/// `<function name=...>`s and `<property>` declarations, those given inside a
/// `<system file=...>` element among them).
pub(crate) fn namespace_of(
    main: &Source,
    sections: &[(Source, Node)],
    elements_with_files: &[Node],
    refusals: &mut Vec<JsbsimError>,
) -> Namespace {
    let mut ns = Namespace::default();
    let define = |ns: &mut Namespace, name: String, s: &Source, node: Node| {
        ns.defined
            .entry(name.clone())
            .or_insert_with(|| s.place(node));
        ns.sites.entry(name).or_insert_with(|| {
            let JsbsimError::Invalid {
                file,
                line,
                element,
                ..
            } = s.error(node, "")
            else {
                unreachable!("an element's error names its place")
            };
            Site {
                file,
                line,
                element,
            }
        });
    };
    let mut declare = |ns: &mut Namespace, s: &Source, p: Node| match declaration(s, p) {
        Ok((name, value)) => {
            if !ns.declared.iter().any(|(n, _)| *n == name) {
                ns.declared.push((name, value));
            }
        }
        Err(e) => refusals.push(e),
    };
    for (s, section) in sections {
        for ch in elements(*section) {
            match ch.tag_name().name() {
                "channel" => {
                    for comp in elements(ch).filter(|c| !is_documentation(*c)) {
                        for name in defines(comp) {
                            define(&mut ns, name, s, comp);
                        }
                    }
                }
                "function" => {
                    if let Some(n) = ch.attribute("name") {
                        define(&mut ns, n.trim_start_matches('/').to_string(), s, ch);
                    }
                }
                "property" => declare(&mut ns, s, ch),
                _ => {}
            }
        }
    }
    for n in elements_with_files
        .iter()
        .filter(|n| n.attribute("file").is_some())
    {
        for p in elements(*n).filter(|p| p.tag_name().name() == "property") {
            declare(&mut ns, main, p);
        }
    }
    ns
}
