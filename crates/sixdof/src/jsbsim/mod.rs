//! JSBSim aircraft files (`<fdm_config>`): the reference geometry (`<metrics>`), the
//! mass properties (`<mass_balance>` and the fuel of `<propulsion>`'s tanks) and the
//! aerodynamics (`<aerodynamics>`, compiled into a function graph,
//! [`crate::graph`]), each element named with `file:line` where it is refused.
//!
//! [`Airframe::read`] reads these three whatever else the file holds: properties that
//! the file's flight control system, systems or engines set become graph inputs named
//! after the property ([`Airframe::external`]), in the property's own unit. An aircraft
//! ([`load`]) is made only of a file where nothing else changes the flight: no engine,
//! no property of the aerodynamics set by a `<flight_control>`, `<system>` or
//! `<propulsion>`; what is refused is named with `file:line`. What cannot change the
//! flight (the ground reactions, input and output sockets, a flight control system
//! whose only outputs the aerodynamics read are the surface positions) is reported in
//! a note ([`Airframe::notes`]).
//!
//! Frames: JSBSim's structural frame (inches, x aft, y right, z up) is converted to
//! body axes about the CG ([`mass::to_body`]); the units of every `unit=` attribute to
//! SI ([`units`]). `docs/jsbsim.md` describes the reader for users.

pub mod aero;
pub mod engine;
pub mod external;
pub mod fcs;
pub mod function;
pub mod mass;
pub mod metrics;
pub mod namespace;
pub mod piston;
pub mod propeller;
pub mod properties;
pub mod propulsion;
pub mod turbine;
pub mod units;
pub mod vehicle;
mod xml;

use std::collections::HashMap;
use std::path::Path;

use roxmltree::Node;

pub use aero::{Frame, Summary};
pub use mass::{MassBalance, Total};
pub use metrics::Metrics;
pub use properties::{Surface, GROUND_ELEVATION};
pub use xml::JsbsimError;

use crate::aircraft::graph::{GraphAerodynamics, GraphOutputs};
use crate::aircraft::{
    Aerodynamics, Aircraft, ControlRole, ControlSet, ControlUnit, DataRange, Environment, Geometry,
    MassProperties, Propulsion, ReferenceCondition,
};
use crate::graph::{Expr, Graph, GraphBuilder, GraphError};
use function::Compiler;
use properties::{Property, Reference};
pub use vehicle::Vehicle;
use xml::{child, elements, text as text_of, Source};

/// A property of the aerodynamics that another part of the file sets: a graph input
/// named after the property, in its own unit.
#[derive(Debug, Clone, PartialEq)]
pub struct External {
    /// The property.
    pub property: String,
    /// What sets it, in words (`<flight_control name="...">` at `file:line`).
    pub set_by: String,
}

/// What a JSBSim file's metrics, mass balance and aerodynamics hold (module docs).
#[derive(Debug, Clone)]
pub struct Airframe {
    /// The file, as given.
    pub file: String,
    /// `fdm_config name`.
    pub name: String,
    /// The file header's description, whitespace collapsed.
    pub description: String,
    /// `<metrics>`.
    pub metrics: Metrics,
    /// `<mass_balance>` and the tanks.
    pub mass_balance: MassBalance,
    /// The whole aircraft's mass, CG and inertia.
    pub total: Total,
    /// The aerodynamics: inputs the standard graph inputs (SI,
    /// [`crate::aircraft::graph`]), the surface controls, [`GROUND_ELEVATION`] and the
    /// external properties; outputs `X Y Z` (N, body axes) and `L M N` (N m, about the CG).
    pub graph: Graph,
    /// The axis systems and the functions read.
    pub summary: Summary,
    /// The surface positions the aerodynamics read, as controls, in first-use order.
    pub surfaces: Vec<Surface>,
    /// Properties set elsewhere in the file.
    pub external: Vec<External>,
    /// What was left out because it cannot change the flight.
    pub notes: Vec<String>,
    /// Why the file is not an aircraft sixdof flies (empty if it is), in file order.
    pub refusals: Vec<JsbsimError>,
    /// The aerodynamics with the flight control system and systems, where the file has
    /// any (`None` for a glider without one: its surfaces are the controls).
    pub vehicle: Option<Vehicle>,
    aero_line: u32,
    mass_line: u32,
}

/// The refused parts of the flight control system and systems: a refusal where the
/// forces and moments (or a state they need) read a property the part defines, else a
/// note, since nothing it computes changes the flight.
fn refused_parts(v: &Vehicle, notes: &mut Vec<String>, refusals: &mut Vec<JsbsimError>) {
    let Ok((graph, _)) = v.pruned() else {
        refusals.extend(v.refused.iter().map(|r| r.error.clone()));
        return;
    };
    for r in &v.refused {
        if r.defines.is_empty() || r.defines.iter().any(|p| graph.index(p).is_ok()) {
            refusals.push(r.error.clone());
        } else {
            notes.push(format!(
                "{}; what it computes changes no force or moment, so it is left out",
                r.error
            ));
        }
    }
}

/// Whether a file is a JSBSim aircraft file: its name ends in `.xml`.
pub fn is_jsbsim_file(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
}

/// Reads a JSBSim aircraft file into an aircraft (module docs).
pub fn load(path: &Path) -> Result<Aircraft, JsbsimError> {
    Airframe::read(path)?.aircraft()
}

/// [`load`] with the engine and system files of a JSBSim root directory
/// (`ROOT/engine`, `ROOT/systems`), as JSBSim's `--root` gives them, rather than
/// `../../engine` and `../../systems` from the aircraft file.
pub fn load_with(path: &Path, root: Option<&Path>) -> Result<Aircraft, JsbsimError> {
    Airframe::read_with(path, root)?.aircraft()
}

impl Airframe {
    /// Reads a JSBSim aircraft file (size-capped).
    pub fn read(path: &Path) -> Result<Self, JsbsimError> {
        Self::read_with(path, None)
    }

    /// Parses the text of a JSBSim aircraft file; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Self, JsbsimError> {
        Self::parse_with(text, file, None)
    }

    /// [`Airframe::read`] with the engine and system files found under a JSBSim root
    /// directory (`ROOT/engine`, `ROOT/systems`) rather than `../../engine` and
    /// `../../systems` from the aircraft file.
    pub fn read_with(path: &Path, root: Option<&Path>) -> Result<Self, JsbsimError> {
        let text = crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse_with(&text, &path.display().to_string(), root)
    }

    /// [`Airframe::parse`] with the engine and system files under `engine_root` where
    /// given ([`Airframe::read_with`]).
    pub fn parse_with(
        text: &str,
        file: &str,
        engine_root: Option<&Path>,
    ) -> Result<Self, JsbsimError> {
        let doc = xml::parse(text, file)?;
        let src = Source { file, doc: &doc };
        let root = doc.root_element();
        if root.tag_name().name() != "fdm_config" {
            return Err(src.error(root, "a JSBSim aircraft file's root element is fdm_config"));
        }
        let mut notes = Vec::new();
        let mut refusals = Vec::new();
        let mut sections: HashMap<&str, Node> = HashMap::new();
        let mut fcs_nodes: Vec<Node> = Vec::new();
        let mut engines = false;
        let mut description = String::new();
        for c in elements(root) {
            let tag = c.tag_name().name();
            match tag {
                "fileheader" => {
                    description = child(c, "description")
                        .map(|d| text_of(d).split_whitespace().collect::<Vec<_>>().join(" "))
                        .unwrap_or_default();
                }
                "metrics" | "mass_balance" | "aerodynamics" | "propulsion"
                | "external_reactions" => {
                    if sections.insert(tag, c).is_some() {
                        return Err(src.error(c, &format!("<{tag}> is given twice")));
                    }
                }
                "ground_reactions" => notes.push(format!(
                    "{}: <ground_reactions> not read: the aircraft flies clear of the ground",
                    src.place(c)
                )),
                "input" | "output" => notes.push(format!(
                    "{}: <{tag}> (a data socket or log) not read: it changes no force",
                    src.place(c)
                )),
                "flight_control" | "system" | "autopilot" => fcs_nodes.push(c),
                _ if xml::is_documentation(c) => {}
                other => refusals.push(src.error(
                    c,
                    &format!("<{other}> is not read, and it may change the flight"),
                )),
            }
        }
        let section = |name: &str| {
            sections
                .get(name)
                .copied()
                .ok_or_else(|| src.error(root, &format!("<{name}> is missing")))
        };
        let metrics = Metrics::read(&src, section("metrics")?)?;
        let mass_node = section("mass_balance")?;
        let mut mass_balance = MassBalance::read(&src, mass_node)?;
        if let Some(p) = sections.get("propulsion") {
            for c in elements(*p) {
                match c.tag_name().name() {
                    "tank" => mass_balance.read_tank(&src, c)?,
                    "engine" => engines = true,
                    _ if xml::is_documentation(c) => {}
                    other => refusals
                        .push(src.error(c, &format!("<{other}> of <propulsion> is not read"))),
                }
            }
        }
        let total = mass_balance.total();
        let aero = section("aerodynamics")?;
        let rp_body = mass::to_body(metrics.aero_rp, total.cg);
        let reference = Reference {
            wing_area: metrics.wing_area,
            span: metrics.span,
            chord: metrics.chord,
            incidence: metrics.wing_incidence,
            tail: metrics.tail,
            rp_body,
            mass: total.mass,
            empty_mass: mass_balance.empty_mass,
            cg: total.cg,
            inertia: total.inertia,
            eyepoint: mass::to_body(metrics.eyepoint.unwrap_or([0.0; 3]), total.cg),
        };
        // The system files, found where JSBSim finds them, each read (size-capped) and
        // parsed; what cannot be is refused at its <system file=...>.
        let dir = Path::new(file)
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        let mut loaded: Vec<(String, String)> = Vec::new();
        let mut at_file: Vec<Option<usize>> = Vec::new();
        for n in &fcs_nodes {
            let Some(f) = n.attribute("file") else {
                at_file.push(None);
                continue;
            };
            match vehicle::system_file(&dir, f, engine_root) {
                Err(tried) => {
                    at_file.push(None);
                    refusals.push(src.error(
                        *n,
                        &format!("the system file '{f}' is missing: looked for {tried}"),
                    ));
                }
                Ok(path) => match crate::io::read_capped(&path) {
                    Ok(t) => {
                        at_file.push(Some(loaded.len()));
                        loaded.push((path.display().to_string(), t));
                    }
                    Err(e) => {
                        at_file.push(None);
                        refusals
                            .push(src.error(*n, &format!("cannot read {}: {e}", path.display())));
                    }
                },
            }
        }
        let mut docs = Vec::new();
        for (path, t) in &loaded {
            match xml::parse(t, path) {
                Ok(d) => docs.push(Some(d)),
                Err(e) => {
                    refusals.push(e);
                    docs.push(None);
                }
            }
        }
        let sources: Vec<Option<Source>> = loaded
            .iter()
            .zip(&docs)
            .map(|((path, _), d)| d.as_ref().map(|doc| Source { file: path, doc }))
            .collect();
        // The sections, each with the file it is in.
        let mut sections: Vec<(Source, Node)> = Vec::new();
        for (n, k) in fcs_nodes.iter().zip(&at_file) {
            match k {
                None if n.attribute("file").is_some() => {}
                None => sections.push((src, *n)),
                Some(k) => {
                    let Some(s) = sources[*k] else { continue };
                    let r = s.doc.root_element();
                    if matches!(
                        r.tag_name().name(),
                        "system" | "autopilot" | "flight_control"
                    ) {
                        sections.push((s, r));
                    } else {
                        refusals.push(s.error(
                            r,
                            "a system file's root element is system, autopilot or flight_control",
                        ));
                    }
                }
            }
        }
        let ns = namespace::namespace_of(&src, &sections, &fcs_nodes, &mut refusals);
        let defined = &ns.defined;
        let named: Vec<(String, Node)> = aero::named_functions(aero);
        let hysteresis = child(aero, "hysteresis_limits");
        // `<property value="x">name</property>` inside <aerodynamics>: a constant, unless
        // another part of the file sets it.
        let mut declared: Vec<(String, f64)> = Vec::new();
        for p in elements(aero).filter(|n| n.tag_name().name() == "property") {
            declared.push(xml::declaration(&src, p)?);
        }
        let mut inputs: Vec<&'static str> = vec!["alpha", "beta", "qbar"];
        let mut surfaces: Vec<Surface> = Vec::new();
        let mut external: Vec<External> = Vec::new();
        let mut ground = false;
        let mut resolve = |name: &str| -> Result<Expr, String> {
            if named.iter().any(|(n, _)| n == name) || name == "aero/cl-squared" {
                return Ok(Expr::var(name));
            }
            let set_by = if name == "aero/stall-hyst-norm" {
                match hysteresis {
                    None => return Ok(Expr::Const(0.0)),
                    Some(h) => Some(format!(
                        "the stall hysteresis of <hysteresis_limits> at {} (a state of the flight's history)",
                        src.place(h)
                    )),
                }
            } else {
                None
            };
            let set_by = set_by
                .or_else(|| defined.get(name).map(|at| format!("the component at {at}")))
                .or_else(|| {
                    namespace::command_of(name)
                        .or_else(|| namespace::tied_command(name))
                        .map(|c| format!("the pilot's command {}", c.property))
                })
                .or_else(|| {
                    let prefix = name.split('/').next().unwrap_or("");
                    (prefix == "propulsion" && engines)
                        .then(|| "the engines of <propulsion>".to_string())
                });
            if set_by.is_none() {
                if let Some((_, value)) = declared
                    .iter()
                    .find(|(n, _)| n == name.trim_start_matches('/'))
                {
                    return Ok(Expr::Const(*value));
                }
            }
            let standard = properties::standard(name, &reference);
            match (standard, set_by) {
                (Some(Property::Flight(e, reads)), _) => {
                    for r in reads {
                        if r == GROUND_ELEVATION {
                            ground = true;
                        } else if !inputs.contains(&r) {
                            inputs.push(r);
                        }
                    }
                    Ok(e)
                }
                (Some(Property::Surface(s, e)), _) => {
                    if !surfaces.contains(&s) {
                        surfaces.push(s);
                    }
                    Ok(e)
                }
                (Some(Property::Refused(why)), _) => Err(format!("{name}: {why}")),
                (None, Some(set_by)) => {
                    if !external.iter().any(|x| x.property == name) {
                        external.push(External {
                            property: name.to_string(),
                            set_by,
                        });
                    }
                    Ok(Expr::var(name))
                }
                (None, None) => Err(format!(
                    "unknown property '{name}': neither a quantity of the flight this reader \
                     knows (docs/jsbsim.md lists them) nor one that a function of \
                     <aerodynamics> or another part of the file defines"
                )),
            }
        };
        let mut builder = GraphBuilder::new();
        let mut compiler = Compiler::new(&src, &mut resolve);
        let summary = aero::define(
            &mut compiler,
            aero,
            &mut builder,
            rp_body,
            metrics.chord,
            metrics.wing_area,
            &mut notes,
        )?;
        drop(compiler);
        for i in &inputs {
            builder.input(i);
        }
        for s in &surfaces {
            builder.input(s.control);
        }
        if ground {
            builder.input(GROUND_ELEVATION);
        }
        for x in &external {
            builder.input(&x.property);
        }
        let graph = builder.compile().map_err(|e| {
            let at = |name: &str| named.iter().find(|(n, _)| n == name).map(|(_, node)| *node);
            match &e {
                GraphError::Cycle { cycle } => {
                    let node = cycle.iter().find_map(|n| at(n)).unwrap_or(aero);
                    src.error(
                        node,
                        &format!(
                            "the functions use one another in a circle: {}",
                            cycle.join(" -> ")
                        ),
                    )
                }
                other => src.error(aero, &other.to_string()),
            }
        })?;
        let vehicle =
            if fcs_nodes.is_empty() && !engines && child(root, "external_reactions").is_none() {
                None
            } else {
                let engine_dir = engine_root.map_or_else(
                    || propulsion::default_engine_dir(Path::new(file)),
                    |root| root.join("engine"),
                );
                let propulsion = child(root, "propulsion")
                    .filter(|_| engines)
                    .map(|n| (n, engine_dir.as_path(), total.cg));
                let compile = |notes: &mut Vec<String>, refusals: &mut Vec<JsbsimError>| {
                    vehicle::vehicle_of(
                        &src, aero, &named, &reference, &declared, hysteresis, propulsion, &ns,
                        &sections, rp_body, &metrics, notes, refusals,
                    )
                };
                match compile(&mut notes, &mut refusals) {
                    Ok(v) => {
                        refused_parts(&v, &mut notes, &mut refusals);
                        Some(v)
                    }
                    Err(e) => {
                        refusals.push(e);
                        None
                    }
                }
            };
        for x in external.iter().filter(|_| fcs_nodes.is_empty()) {
            refusals.push(src.error(
                aero,
                &format!(
                    "the aerodynamics read {}, which {} sets; that is not read",
                    x.property, x.set_by
                ),
            ));
        }
        for s in surfaces.iter().filter(|_| fcs_nodes.is_empty()) {
            if let Some(base) = s.control.strip_suffix("_norm") {
                if surfaces.iter().any(|t| t.control == base) {
                    refusals.push(src.error(
                        aero,
                        &format!(
                            "the aerodynamics read both the {base} angle and its normalized \
                             position, which only the flight control system (not read) ties together"
                        ),
                    ));
                }
            }
        }
        refusals.sort_by_key(|e| match e {
            JsbsimError::Invalid { line, .. } => *line,
            JsbsimError::Read { .. } => 0,
        });
        Ok(Self {
            file: file.to_string(),
            name: root.attribute("name").unwrap_or("").to_string(),
            description,
            metrics,
            mass_balance,
            total,
            graph,
            summary,
            surfaces,
            external,
            notes,
            refusals,
            vehicle,
            aero_line: src.line(aero),
            mass_line: src.line(mass_node),
        })
    }

    /// The controls: elevator, aileron and rudder (rad), the throttle (0..1, which moves
    /// nothing while no engine is read) and the further surfaces the aerodynamics read.
    /// Their limits are the flight control system's, not read here: the angles are held
    /// within +-90 deg, the fractions within 0..1 (-1..1 for a normalized elevator,
    /// aileron or rudder).
    pub fn control_set(&self) -> ControlSet {
        let right = std::f64::consts::FRAC_PI_2;
        let surface = [-right, right];
        let mut set = ControlSet::standard(surface, surface, surface, [0.0, 1.0]);
        for s in &self.surfaces {
            if set.get(s.control).is_ok() {
                continue;
            }
            let limits = match (s.unit, s.control) {
                (ControlUnit::Angle, _) => [-right, right],
                (_, "elevator_norm" | "aileron_norm" | "rudder_norm") => [-1.0, 1.0],
                _ => [0.0, 1.0],
            };
            set.declare(s.control, s.unit, limits, None)
                .expect("at most eight further surfaces, distinct");
        }
        set
    }

    /// The aerodynamics alone as a force model, the surfaces the controls: the external
    /// properties are parameters named after them (0 until set), as is
    /// [`GROUND_ELEVATION`] (0 m). (The aircraft's, with its flight control system, is
    /// [`Airframe::aircraft`]'s.)
    pub fn aerodynamics(&self) -> Result<GraphAerodynamics, JsbsimError> {
        self.model(false)
    }

    /// The controls of the aircraft: with a flight control system the pilot's commands
    /// ([`namespace::COMMANDS`]: elevator, aileron, rudder -1..1 and throttle 0..1 as
    /// fractions, and the further commands the systems read, held at their setting),
    /// else the surfaces ([`Airframe::control_set`]).
    pub fn aircraft_controls(&self) -> Result<ControlSet, JsbsimError> {
        let Some(v) = &self.vehicle else {
            return Ok(self.control_set());
        };
        let error = |message: String| JsbsimError::Invalid {
            file: self.file.clone(),
            line: self.aero_line,
            element: "aerodynamics".into(),
            message,
        };
        let mut set = ControlSet::default();
        for role in ControlRole::ALL {
            let c = namespace::COMMANDS
                .iter()
                .find(|c| c.role == Some(role))
                .expect("every role has a command");
            set.declare(c.control, ControlUnit::Fraction, c.limits, Some(role))
                .map_err(|e| error(e.to_string()))?;
        }
        for c in v.commands.iter().filter(|c| c.role.is_none()) {
            set.declare(c.control, ControlUnit::Fraction, c.limits, None)
                .map_err(|e| error(e.to_string()))?;
            set.set(c.control, c.setting)
                .map_err(|e| error(e.to_string()))?;
        }
        Ok(set)
    }

    fn model(&self, with_fcs: bool) -> Result<GraphAerodynamics, JsbsimError> {
        let mut parameters: Vec<(&str, f64)> = self
            .external
            .iter()
            .map(|x| (x.property.as_str(), 0.0))
            .collect();
        if self.graph.input(GROUND_ELEVATION).is_ok() {
            parameters.push((GROUND_ELEVATION, 0.0));
        }
        let range = |names: &[(&str, f64)], default: [f64; 2]| -> [f64; 2] {
            let mut found: Option<[f64; 2]> = None;
            for (var, lo, hi) in &self.summary.spans {
                if let Some((_, f)) = names.iter().find(|(n, _)| n == var) {
                    let [a, b] = found.unwrap_or([f64::INFINITY, f64::NEG_INFINITY]);
                    found = Some([a.min(lo * f), b.max(hi * f)]);
                }
            }
            found.unwrap_or(default)
        };
        let deg = crate::units::DEGREE;
        let right = std::f64::consts::FRAC_PI_2;
        let data_range = DataRange {
            alpha: range(
                &[("aero/alpha-rad", 1.0), ("aero/alpha-deg", deg)],
                [-right, right],
            ),
            beta: range(
                &[
                    ("aero/beta-rad", 1.0),
                    ("aero/beta-deg", deg),
                    ("aero/mag-beta-rad", 1.0),
                ],
                [-right, right],
            ),
            mach: range(&[("velocities/mach", 1.0)], [0.0, 10.0]),
            alpha_extrapolation: 0.0,
        };
        let error = |message: String| JsbsimError::Invalid {
            file: self.file.clone(),
            line: self.aero_line,
            element: "aerodynamics".into(),
            message,
        };
        let mut fcs_lines = Vec::new();
        let model = match self.vehicle.as_ref().filter(|_| with_fcs) {
            None => GraphAerodynamics::with_controls(
                self.graph.clone(),
                GraphOutputs::BodyLoads,
                &parameters,
                data_range,
                Some(&self.control_set()),
            ),
            Some(v) => {
                let (graph, states) = v.pruned().map_err(|e| error(e.to_string()))?;
                let parameters: Vec<(&str, f64)> = v
                    .parameters
                    .iter()
                    .filter(|(n, _)| graph.input(n).is_ok())
                    .map(|(n, x)| (n.as_str(), *x))
                    .collect();
                fcs_lines.push(format!(
                    "  flight control: {} components; internal states the forces need: {} of {}",
                    v.components.len(),
                    states.len(),
                    v.dynamics.len()
                ));
                for c in &v.commands {
                    let all = if c.role == Some(ControlRole::Throttle)
                        || matches!(c.control, "mixture" | "advance" | "feather")
                    {
                        "[i] of every engine"
                    } else {
                        ""
                    };
                    fcs_lines.push(format!("  control {} = {}{all}", c.control, c.property));
                }
                // For people: the surfaces' positions and the engines' speeds and thrust.
                let mut observed: Vec<String> = [
                    "fcs/elevator-pos-rad",
                    "fcs/left-aileron-pos-rad",
                    "fcs/rudder-pos-rad",
                ]
                .map(String::from)
                .to_vec();
                for i in 0..v.engines {
                    for p in ["n1", "n2", "engine-rpm", "thrust-lbs"] {
                        observed.push(format!("propulsion/engine[{i}]/{p}"));
                    }
                }
                observed.retain(|n| graph.index(n).is_ok());
                let observed: Vec<&str> = observed.iter().map(String::as_str).collect();
                GraphAerodynamics::observing(
                    graph,
                    GraphOutputs::BodyLoads,
                    &parameters,
                    data_range,
                    Some(&self.aircraft_controls()?),
                    &states,
                    &observed,
                )
            }
        }
        .map_err(|e| error(e.to_string()))?;
        let total = &self.total;
        let sum = |x: &mut dyn Iterator<Item = f64>| x.fold(0.0, |a, b| a + b);
        let fuel = sum(&mut self.mass_balance.tanks.iter().map(|t| t.contents));
        let points = sum(&mut self.mass_balance.point_masses.iter().map(|p| p.mass));
        let frame = |f: Frame| match f {
            Frame::Body => "body",
            Frame::Wind => "wind",
            Frame::Stability => "stability",
            Frame::AxialNormal => "body (axial, normal)",
        };
        let mut lines = vec![
            format!(
                "aerodynamics: JSBSim <aerodynamics>, {} functions; forces in {} axes, \
                 moments in {} axes, taken to the CG",
                self.summary.functions,
                frame(self.summary.forces),
                frame(self.summary.moments)
            ),
            format!(
                "  mass: empty {:.1} kg, {} point masses {:.1} kg, fuel {:.1} kg in {} tanks; \
                 CG at x {:.4} m, y {:.4} m, z {:.4} m (structural frame: x aft, y right, z up)",
                self.mass_balance.empty_mass,
                self.mass_balance.point_masses.len(),
                points,
                fuel,
                self.mass_balance.tanks.len(),
                total.cg[0],
                total.cg[1],
                total.cg[2],
            ),
        ];
        lines.extend(fcs_lines);
        for (name, value) in model.parameters() {
            lines.push(format!("  parameter {name} = {value}"));
        }
        lines.extend(self.notes.iter().map(|n| format!("  note: {n}")));
        let symmetry = self.symmetry_notes().unwrap_or_default();
        lines.extend(symmetry.iter().map(|n| format!("  note: {n}")));
        Ok(model.described(
            lines,
            vec![(
                GROUND_ELEVATION.to_string(),
                "the ground's altitude, m: ground effect is taken at the height above it"
                    .to_string(),
            )],
        ))
    }

    /// The products of inertia out of the plane of symmetry that are left out, in notes:
    /// the equations of motion take the x-z plane as one, so up to 1 % of the smallest
    /// moment of inertia (a pilot or a tank off the centre line) they are dropped with a
    /// note, and larger ones refused (the message).
    fn symmetry_notes(&self) -> Result<Vec<String>, String> {
        let j = self.total.inertia;
        let least = j[0][0].min(j[1][1]).min(j[2][2]);
        let mut notes = Vec::new();
        for (name, value) in [("ixy", -j[0][1]), ("iyz", -j[1][2])] {
            if value.abs() > 1e-2 * least {
                return Err(format!(
                    "{name} = {value} kg m^2: the equations of motion take the x-z plane as a \
                     plane of symmetry (ixy = iyz = 0)"
                ));
            }
            if value != 0.0 {
                notes.push(format!(
                    "{}:{}: {name} = {value:.3} kg m^2 left out (the equations of motion take \
                     the x-z plane as a plane of symmetry), {:.1e} of the smallest moment of \
                     inertia",
                    self.file,
                    self.mass_line,
                    value.abs() / least
                ));
            }
        }
        Ok(notes)
    }

    /// The aircraft, where nothing refused stands in the way ([`Airframe::refusals`]).
    pub fn aircraft(&self) -> Result<Aircraft, JsbsimError> {
        if let Some(e) = self.refusals.first() {
            return Err(e.clone());
        }
        let j = self.total.inertia;
        let error = |message: String| JsbsimError::Invalid {
            file: self.file.clone(),
            line: self.mass_line,
            element: "mass_balance".into(),
            message,
        };
        self.symmetry_notes().map_err(error)?;
        let mass = MassProperties {
            mass: self.total.mass,
            ixx: j[0][0],
            iyy: j[1][1],
            izz: j[2][2],
            ixz: -j[0][2],
            rotor_momentum: [0.0; 3],
        };
        mass.check()
            .map_err(|(field, message)| error(format!("{field}: {message}")))?;
        let geometry = Geometry {
            wing_area: self.metrics.wing_area,
            span: self.metrics.span,
            chord: self.metrics.chord,
        };
        let environment = Environment::default();
        // Sea level, at the speed where the weight is a lift coefficient of 0.5.
        let rho0 = 1.225;
        let speed =
            (2.0 * mass.mass * environment.gravity / (rho0 * geometry.wing_area * 0.5)).sqrt();
        let stem = Path::new(&self.file)
            .file_stem()
            .map_or_else(|| self.name.clone(), |s| s.to_string_lossy().into_owned());
        Ok(Aircraft {
            name: stem,
            source: format!("JSBSim aircraft file {}", self.file),
            description: if self.description.is_empty() {
                self.name.clone()
            } else {
                format!("{}: {}", self.name, self.description)
            },
            mass,
            geometry,
            aerodynamics: Aerodynamics::Graph(self.model(true)?),
            propulsion: Propulsion::None,
            controls: self.aircraft_controls()?,
            environment,
            reference: ReferenceCondition {
                altitude: 0.0,
                speed,
                alpha: None,
                lift_coefficient: None,
            },
            class: None,
            adjustment: Default::default(),
        })
    }
}
