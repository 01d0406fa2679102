//! The vehicle's one function graph: the aerodynamics reading what the flight control
//! system and systems compute from the pilot's commands and the flight, with the
//! components' internal states ([`super::fcs`], [`super::namespace`]).

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use roxmltree::Node;

use super::aero;
use super::fcs::{self, Channels, Dynamic};
use super::function::Compiler;
use super::metrics::{Metrics, Structural};
use super::namespace::{command_of, surface_form, tied_command, Command, Namespace};
use super::properties::{self, Property, Reference, GROUND_ELEVATION};
use super::units::LBF;
use super::xml::{elements, is_documentation, JsbsimError, Source};
use crate::aircraft::graph::GraphState;
use crate::graph::{Expr, Graph, GraphBuilder, GraphError};

/// A JSBSim aircraft's aerodynamics with its flight control system and systems.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// Every definition: the aerodynamics' functions and outputs `X Y Z L M N`, the
    /// components' properties, rates and steady values.
    pub definitions: Vec<(String, Expr)>,
    /// The graph inputs: flight quantities, controls, parameters, the states' inputs and
    /// the properties of refused components.
    pub inputs: Vec<String>,
    /// All of it compiled (every property a component defines is a value of it).
    pub graph: Graph,
    /// Every internal state the components have.
    pub dynamics: Vec<Dynamic>,
    /// The pilot's commands read, in first-use order.
    pub commands: Vec<&'static Command>,
    /// Declared properties nothing defines, and the ground's altitude: `(name, value)`.
    pub parameters: Vec<(String, f64)>,
    /// The components: `(property, type)`.
    pub components: Vec<(String, String)>,
    /// Properties of components that were refused: inputs of the graph, so what else
    /// the file holds can still be checked.
    pub unavailable: Vec<String>,
    /// The number of engines read.
    pub engines: usize,
    /// The components, channels and system functions that were refused, with what they
    /// define: they stop the load only where the forces need one of those properties.
    pub refused: Vec<Refused>,
}

/// A part of the flight control system or systems that was refused.
#[derive(Debug, Clone)]
pub struct Refused {
    /// Why, at its `file:line`.
    pub error: JsbsimError,
    /// The properties it defines.
    pub defines: Vec<String>,
}

/// The other spellings of a property JSBSim takes as the same: `x[0]` for `x` (at each
/// level of the path) and `x` for `x[0]`.
fn indexed_forms(name: &str) -> impl Iterator<Item = String> + '_ {
    let without = name.contains("[0]").then(|| name.replace("[0]", ""));
    let with = name
        .match_indices('/')
        .map(|(i, _)| i)
        .chain([name.len()])
        .filter(move |&i| !name[..i].ends_with(']'))
        .map(move |i| format!("{}[0]{}", &name[..i], &name[i..]));
    without.into_iter().chain(with)
}

/// The names an expression reads.
fn reads(e: &Expr, out: &mut Vec<String>) {
    match e {
        Expr::Const(_) => {}
        Expr::Var(n) => out.push(n.clone()),
        Expr::Unary(_, a) => reads(a, out),
        Expr::Binary(_, a, b) => {
            reads(a, out);
            reads(b, out);
        }
        Expr::Sum(v) | Expr::Product(v) | Expr::Table(_, v) => v.iter().for_each(|x| reads(x, out)),
        Expr::Piecewise { pieces, otherwise } => {
            for (c, v) in pieces {
                reads(c, out);
                reads(v, out);
            }
            reads(otherwise, out);
        }
    }
}

impl Vehicle {
    /// Compiles the definitions over the inputs.
    pub(crate) fn compile(
        definitions: &[(String, Expr)],
        inputs: &[String],
    ) -> Result<Graph, GraphError> {
        let mut b = GraphBuilder::new();
        for i in inputs {
            b.input(i);
        }
        for (n, e) in definitions {
            b.define(n, e.clone());
        }
        b.compile()
    }

    /// The graph of what the six outputs need, with the states they need (directly or
    /// through another kept state's rate): components that change no force (a
    /// canopy, a hook) and their states are left out.
    pub fn pruned(&self) -> Result<(Graph, Vec<GraphState>), GraphError> {
        let mut roots: Vec<String> = ["X", "Y", "Z", "L", "M", "N"].map(String::from).to_vec();
        let mut needed: HashSet<String> = HashSet::new();
        let mut kept: Vec<GraphState> = Vec::new();
        loop {
            while let Some(n) = roots.pop() {
                if !needed.insert(n.clone()) {
                    continue;
                }
                if let Some((_, e)) = self.definitions.iter().find(|(d, _)| *d == n) {
                    let mut r = Vec::new();
                    reads(e, &mut r);
                    roots.extend(r);
                }
            }
            let more: Vec<&Dynamic> = self
                .dynamics
                .iter()
                .filter(|d| needed.contains(&d.state.input))
                .filter(|d| !kept.iter().any(|k| k.input == d.state.input))
                .collect();
            if more.is_empty() {
                break;
            }
            for d in more {
                roots.push(d.state.derivative.clone());
                // Its rest value too: trim asks `x = steady` of it.
                roots.extend(d.state.steady.clone());
                kept.push(d.state.clone());
            }
        }
        let definitions: Vec<(String, Expr)> = self
            .definitions
            .iter()
            .filter(|(n, _)| needed.contains(n))
            .cloned()
            .collect();
        let inputs: Vec<String> = self
            .inputs
            .iter()
            .filter(|n| needed.contains(*n))
            .cloned()
            .collect();
        // Kept in the order the components declare them.
        kept.sort_by_key(|s| self.dynamics.iter().position(|d| d.state.input == s.input));
        Ok((Self::compile(&definitions, &inputs)?, kept))
    }
}

/// The file a `<system file="name">` names, where JSBSim looks (FGFDMExec's system
/// paths): the aircraft's `Systems/` folder, the aircraft's folder, then the systems
/// folder, `ROOT/systems` of a JSBSim root where given, else `../../systems` from the
/// aircraft's; `.xml` is added to a name without it. Gives the places looked at otherwise.
pub(crate) fn system_file(dir: &Path, name: &str, root: Option<&Path>) -> Result<PathBuf, String> {
    let file = if name.ends_with(".xml") {
        name.to_string()
    } else {
        format!("{name}.xml")
    };
    let candidates = [
        dir.join("Systems").join(&file),
        dir.join(&file),
        root.map_or_else(|| dir.join("../../systems"), |r| r.join("systems"))
            .join(&file),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            candidates
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        })
}

/// Where FGFCS holds a surface position no component sets: the gear down (1), the
/// rest 0.
fn fcs_default(name: &str) -> f64 {
    if name == "gear/gear-pos-norm" {
        1.0
    } else {
        0.0
    }
}

/// `FGPropulsion`'s `forces/fbx-prop-lbs` ...: the engines' force along the body axes,
/// lbs.
const PROPULSION_FORCES: [&str; 3] = [
    "forces/fbx-prop-lbs",
    "forces/fby-prop-lbs",
    "forces/fbz-prop-lbs",
];

/// Compiles the aerodynamics with the flight control system and systems (module docs;
/// the namespace of [`super::namespace`]). A refused component, channel or system
/// function is kept in [`Vehicle::refused`] and its properties become inputs of the
/// graph; what else stands in the way is reported in `refusals`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn vehicle_of(
    src: &Source,
    aero: Node,
    named: &[(String, Node)],
    reference: &Reference,
    declared_aero: &[(String, f64)],
    hysteresis: Option<Node>,
    propulsion: Option<(Node, &Path, Structural)>,
    ns: &Namespace,
    sections: &[(Source, Node)],
    rp_body: [f64; 3],
    metrics: &Metrics,
    notes: &mut Vec<String>,
    refusals: &mut Vec<JsbsimError>,
) -> Result<Vehicle, JsbsimError> {
    let mut inputs: Vec<String> = ["alpha", "beta", "qbar"].map(String::from).to_vec();
    let mut commands: Vec<&'static Command> = Vec::new();
    let mut parameters: Vec<(String, f64)> = Vec::new();
    let mut zero: Vec<String> = Vec::new();
    let engines = propulsion.is_some();
    // The stall hysteresis' upper angle of attack, rad (`<hysteresis_limits>`).
    let stall_limit = match hysteresis {
        None => None,
        Some(h) => {
            let f = super::units::factor(h.attribute("unit"), "RAD", super::units::Quantity::Angle)
                .map_err(|m| src.error(h, &m))?;
            let max = super::xml::child(h, "max")
                .ok_or_else(|| src.error(h, "<max> of <hysteresis_limits> is missing"))?;
            let min = super::xml::child(h, "min")
                .ok_or_else(|| src.error(h, "<min> of <hysteresis_limits> is missing"))?;
            let (lo, hi) = (src.number(min)? * f, src.number(max)? * f);
            notes.push(format!(
                "{}: the stall hysteresis (aero/stall-hyst-norm) is taken as 1 above alpha \
                 {:.2} deg and 0 below it: JSBSim's holds 1 after a stall until alpha falls \
                 below {:.2} deg, a memory of the flight that is not kept",
                src.place(h),
                hi.to_degrees(),
                lo.to_degrees()
            ));
            Some(hi)
        }
    };
    let mut delayed: Vec<(String, Expr)> = Vec::new();
    let mut resolve = |name: &str| -> Result<Expr, String> {
        let name = name.trim_start_matches('/');
        if named.iter().any(|(n, _)| n == name)
            || name == "aero/cl-squared"
            || ns.defined.contains_key(name)
        {
            return Ok(Expr::var(name));
        }
        // JSBSim's property `x` is `x[0]`: `fcs/throttle-pos-norm` is engine 0's.
        if let Some(same) = indexed_forms(name).find(|n| ns.defined.contains_key(n)) {
            return Ok(Expr::var(&same));
        }
        if let Some(v) = ns.declared(name) {
            if !parameters.iter().any(|(n, _)| n == name) {
                parameters.push((name.to_string(), v));
            }
            return Ok(Expr::var(name));
        }
        if let Some(cmd) = command_of(name).or_else(|| tied_command(name)) {
            if !commands.iter().any(|c| c.control == cmd.control) {
                commands.push(cmd);
            }
            return Ok(Expr::var(cmd.control));
        }
        if let Some((p, f, magnitude)) = surface_form(name, &|p: &str| ns.defined.contains_key(p)) {
            let e = Expr::var(&p) * Expr::Const(f);
            return Ok(if magnitude { e.abs() } else { e });
        }
        if name == "aero/stall-hyst-norm" {
            // JSBSim's latch: 1 once alpha passes the upper limit, 0 again once it falls
            // below the lower; taken as 1 above the upper limit and 0 below it (below).
            return Ok(match stall_limit {
                None => Expr::Const(0.0),
                Some(max) => Expr::piecewise(
                    vec![(
                        Expr::var("alpha").binary(crate::graph::Binary::Gt, Expr::Const(max)),
                        Expr::Const(1.0),
                    )],
                    Expr::Const(0.0),
                ),
            });
        }
        if let Some((_, v)) = declared_aero.iter().find(|(n, _)| n == name) {
            return Ok(Expr::Const(*v));
        }
        // The accelerations read the loads (X ... N) and the body rates, as JSBSim's
        // flight control system reads them: from the step before (below).
        if let Some(e) = properties::acceleration(name, reference) {
            for r in ["p", "q", "r"] {
                if !inputs.iter().any(|i| i == r) {
                    inputs.push(r.to_string());
                }
            }
            if !delayed.iter().any(|(n, _)| n == name) {
                delayed.push((name.to_string(), e));
            }
            return Ok(Expr::var(&format!("{name}#state")));
        }
        match properties::standard(name, reference) {
            Some(Property::Flight(e, reads)) => {
                for r in reads {
                    if !inputs.iter().any(|i| i == r) {
                        inputs.push(r.to_string());
                    }
                }
                Ok(e)
            }
            Some(Property::Surface(..)) => {
                if !zero.iter().any(|z| z == name) {
                    zero.push(name.to_string());
                }
                Ok(Expr::Const(fcs_default(name)))
            }
            Some(Property::Refused(why)) => Err(format!("{name}: {why}")),
            // The engines' body forces, lbs (`FGPropulsion`'s), defined below.
            None if PROPULSION_FORCES.contains(&name) && engines => Ok(Expr::var(name)),
            // What an engine defines is checked when the graph is compiled.
            None if name.starts_with("propulsion/engine") && engines => Ok(Expr::var(
                &name.replacen("propulsion/engine/", "propulsion/engine[0]/", 1),
            )),
            None => Err(format!(
                "a property no component defines: '{name}' is set by no component, function \
                 or declaration of the file's systems, is no pilot's command, and is no \
                 quantity of the flight this reader knows (docs/jsbsim.md lists them)"
            )),
        }
    };
    let mut builder = GraphBuilder::new();
    let mut compiler = Compiler::new(src, &mut resolve);
    aero::define(
        &mut compiler,
        aero,
        &mut builder,
        rp_body,
        metrics.chord,
        metrics.wing_area,
        &mut Vec::new(),
    )?;
    drop(compiler);
    let mut channels = Channels::default();
    let mut refused: Vec<Refused> = Vec::new();
    for (s, section) in sections {
        let mut compiler = Compiler::new(s, &mut resolve);
        for ch in elements(*section) {
            match ch.tag_name().name() {
                "channel" => {
                    let components = || elements(ch).filter(|c| !is_documentation(*c));
                    if let Some(r) = ch.attribute("execrate").filter(|r| r.trim() != "1") {
                        refused.push(Refused {
                            error: s.error(
                                ch,
                                &format!(
                                    "execrate=\"{r}\" (the channel run every {r} steps) is not read"
                                ),
                            ),
                            defines: components().flat_map(fcs::defines).collect(),
                        });
                    }
                    for comp in components() {
                        if let Err(error) = fcs::component(&mut compiler, comp, &mut channels) {
                            refused.push(Refused {
                                error,
                                defines: fcs::defines(comp),
                            });
                        }
                    }
                }
                "function" => {
                    let Some(n) = ch.attribute("name") else {
                        refusals.push(s.error(ch, "a system's function has a name"));
                        continue;
                    };
                    match compiler.function(ch) {
                        Ok(e) => channels.define(n.trim_start_matches('/'), e),
                        Err(error) => refused.push(Refused {
                            error,
                            defines: vec![n.trim_start_matches('/').to_string()],
                        }),
                    }
                }
                "property" => {}
                _ if is_documentation(ch) => {}
                other => refusals.push(s.error(
                    ch,
                    &format!("<{other}> of <{}> is not read", section.tag_name().name()),
                )),
            }
        }
    }
    let mut definitions = builder.definitions().to_vec();
    definitions.extend(channels.definitions);
    definitions.extend(ns.engine_definitions.iter().cloned());
    let mut dynamics = channels.dynamics;
    dynamics.extend(ns.engine_states.iter().cloned());
    let mut engine_models = Vec::new();
    if let Some((node, dir, cg)) = propulsion {
        match super::propulsion::read(src, node, dir, cg, &mut resolve) {
            Ok(p) => {
                for (name, force) in PROPULSION_FORCES.iter().zip(&p.loads) {
                    definitions.push((name.to_string(), force.clone() * Expr::Const(1.0 / LBF)));
                }
                for (output, load) in ["X", "Y", "Z", "L", "M", "N"].iter().zip(p.loads) {
                    if let Some((_, e)) = definitions.iter_mut().find(|(n, _)| n == output) {
                        *e = Expr::Sum(vec![e.clone(), load]);
                    }
                }
                for m in &p.engines {
                    definitions.extend(m.definitions.iter().cloned());
                    // An engine's state rests where its rate is zero; trim solves it.
                    dynamics.extend(m.states.iter().map(|s| Dynamic {
                        state: s.clone(),
                        steady: s.input.clone(),
                    }));
                }
                notes.extend(p.notes);
                engine_models = p.engines;
            }
            Err(e) => refusals.push(e),
        }
    }
    if let Some(node) = aero
        .parent()
        .and_then(|r| super::xml::child(r, "external_reactions"))
    {
        match super::external::read(src, node, reference.cg, &mut resolve) {
            Ok(x) => {
                for (output, load) in ["X", "Y", "Z", "L", "M", "N"].iter().zip(x.loads) {
                    if let Some((_, e)) = definitions.iter_mut().find(|(n, _)| n == output) {
                        *e = Expr::Sum(vec![e.clone(), load]);
                    }
                }
                notes.extend(x.notes);
            }
            Err(e) => refusals.push(e),
        }
    }
    // JSBSim runs its flight control system before the forces of the step: it reads
    // the accelerations of the step before, a delay of one step dt. Its continuous
    // form is a state x' = (a - x) / dt resting at a, which also stands between the
    // surfaces and the loads they move (the f16's rudder reads its side force).
    for (name, e) in delayed {
        let now = format!("{name}#steady");
        let rate = format!("{name}#rate");
        let x = Expr::var(&format!("{name}#state"));
        definitions.push((
            rate.clone(),
            (Expr::var(&now) - x) * Expr::Const(1.0 / fcs::JSBSIM_DT),
        ));
        definitions.push((now.clone(), e));
        dynamics.push(Dynamic {
            state: GraphState {
                name: name.clone(),
                input: format!("{name}#state"),
                unit: if name.ends_with("ft_sec2") {
                    "ft/s^2"
                } else {
                    "1"
                }
                .to_string(),
                initial: 0.0,
                derivative: rate,
                steady: Some(now.clone()),
            },
            steady: now,
        });
    }
    let mut unavailable: Vec<String> = Vec::new();
    for f in refused.iter().flat_map(|r| &r.defines) {
        if !definitions.iter().any(|(n, _)| n == f) && !unavailable.contains(f) {
            unavailable.push(f.clone());
        }
    }
    let mut all: Vec<String> = Vec::new();
    for i in inputs {
        if i == GROUND_ELEVATION {
            parameters.push((i, 0.0));
        } else {
            all.push(i);
        }
    }
    for c in &commands {
        if !all.iter().any(|a| a == c.control) {
            all.push(c.control.to_string());
        }
    }
    all.extend(parameters.iter().map(|(n, _)| n.clone()));
    all.extend(dynamics.iter().map(|d| d.state.input.clone()));
    all.extend(unavailable.iter().cloned());
    for z in &zero {
        notes.push(format!(
            "{}: the aerodynamics read {z}, which no component sets: FGFCS holds it at {}",
            src.place(aero),
            fcs_default(z)
        ));
    }
    let graph = Vehicle::compile(&definitions, &all).map_err(|e| match &e {
        GraphError::Cycle { cycle } => {
            let message = format!(
                "the components read one another in a loop with no state between: {}",
                cycle.join(" -> ")
            );
            match cycle.iter().find_map(|n| ns.sites.get(n)) {
                Some(site) => site.error(message),
                None => src.error(aero, &message),
            }
        }
        other => src.error(aero, &other.to_string()),
    })?;
    // Each state starts at rest for the commands at their settings (the flight at
    // zero): where trim starts it and a simulation starts it without one. A rate-limited
    // state started far from rest would give trim a rate that does not change with it.
    let mut x: Vec<f64> = all
        .iter()
        .map(|n| {
            commands
                .iter()
                .find(|c| c.control == n)
                .map(|c| c.setting)
                .or_else(|| parameters.iter().find(|(p, _)| p == n).map(|(_, v)| *v))
                // A state without a rest of its own (an engine's, an integral) keeps the
                // start its model gives it (a propeller turning, not at rest).
                .or_else(|| {
                    dynamics
                        .iter()
                        .find(|d| d.state.input == *n)
                        .map(|d| d.state.initial)
                })
                .unwrap_or(0.0)
        })
        .collect();
    let mut w = graph.workspace::<f64>();
    for _ in 0..=dynamics.len() {
        graph.eval(&x, &mut w);
        for d in &dynamics {
            let (Ok(k), Ok(rest)) = (graph.input(&d.state.input), graph.index(&d.steady)) else {
                continue;
            };
            x[k] = Some(w.value(rest)).filter(|v| v.is_finite()).unwrap_or(0.0);
        }
    }
    for d in &mut dynamics {
        if let Ok(k) = graph.input(&d.state.input) {
            d.state.initial = x[k];
        }
    }
    Ok(Vehicle {
        engines: engine_models.len(),
        definitions,
        inputs: all,
        graph,
        dynamics,
        commands,
        parameters,
        components: channels.components,
        unavailable,
        refused,
    })
}
