//! `<turbine_engine>`: JSBSim's turbine (`FGTurbine`, 1.3.3) in its running phase, as
//! function-graph definitions of engine `i` with its spool speeds N1 and N2 (%) as
//! internal states.
//!
//! Thrust (lbf), with `T` = `fcs/throttle-pos-norm[i]`, the throttle `t = min(T, 1)`,
//! the afterburner command `a = max(T - 1, 0)` and `n2 = (N2 - idlen2) / (maxn2 - idlen2)`:
//!
//! ```text
//! idle = milthrust IdleThrust(mach, density altitude)
//! dry  = idle + (milthrust - idle) MilThrust(mach, density altitude) n2^2
//! augmethod 0:  dry (1 - bleed)                    (no afterburner, `augmented` or not)
//! augmethod 1:  A = t > 0.99 and N2 > 97 %
//!               augmented and A: maxthrust AugThrust;  else A: dry;  else dry (1 - bleed)
//! augmethod 2:  a > 0: dry + (maxthrust AugThrust - dry) min(a, 1);  else dry (1 - bleed)
//! ```
//!
//! JSBSim takes the bleed off only while the afterburner was off at the step before; at
//! a held throttle that is the afterburner now, as here (the first step of a change
//! differs).
//!
//! Spools: targets `N1* = idlen1 + t (maxn1 - idlen1)`, `N2* = idlen2 + t (maxn2 -
//! idlen2)`; JSBSim's `Seek` moves each toward its target at a rate (%/s) `r` up and
//! `k r` down, `r = 90 / (bypassratio + 3) / (1 + 3 (1 - n)^3 + (1 - sigma))`, `n =
//! min(1, n2 + 0.1)`, `sigma` the density ratio, `k` 3 for N2 and 2.4 for N1 (or the
//! file's `N1SpoolUp`, `N1SpoolDown`, `N2SpoolUp`, `N2SpoolDown` functions). Per step
//! of `dt`, `x += clamp(x* - x, -k r dt, r dt)`: exactly the explicit Euler step of
//!
//! ```text
//! dx/dt = clamp((x* - x) / tau, -k r, r),   tau = 1/120 s
//! ```
//!
//! at `dt = tau` (JSBSim's default step), which is the continuous form here: it slews
//! at JSBSim's rates and settles on the target with the time constant `tau` where
//! JSBSim lands on it in one step. At a held throttle, and in trim, each spool sits at
//! its target, as JSBSim's trim puts it (its `Trim()` takes `N2 = N2*`, and leaving
//! trim sets N1 and N2 to their targets). With a fixed-step integrator the step should
//! stay below `2.78 tau` (RK4's limit on the final approach).
//!
//! The engine runs from the start, as JSBSim's `propulsion/set-running` makes it:
//! the starter, spin-up, start, windmilling, stall and seizure phases are not modelled
//! (noted). The fuel flow (`tsfc`, `atsfc`) changes no force with the fuel frozen
//! (noted). Water injection thrusts only when commanded (`injection_cmd`), which this
//! reader does not (noted).

use std::path::Path;

use roxmltree::Node;

use super::engine::EngineModel;
use super::function::{Compiler, Resolver};
use super::units::LBF;
use super::xml::{self, elements, is_documentation, JsbsimError, Source};
use crate::aircraft::graph::GraphState;
use crate::graph::{Binary, Expr};

/// The time constant of a spool's approach to its target, s (module docs).
pub const SEEK_TIME: f64 = 1.0 / 120.0;

/// The spool functions a file may give in place of JSBSim's rates.
const SPOOL_FUNCTIONS: [&str; 4] = ["N1SpoolUp", "N1SpoolDown", "N2SpoolUp", "N2SpoolDown"];

fn c(x: f64) -> Expr {
    Expr::Const(x)
}

/// The parameters of a `<turbine_engine>` that change its thrust, in the file's units
/// (lbf, %).
#[derive(Debug, Clone, PartialEq)]
struct Parameters {
    mil_thrust: f64,
    max_thrust: f64,
    bypass_ratio: f64,
    bleed: f64,
    idle_n1: f64,
    idle_n2: f64,
    max_n1: f64,
    max_n2: f64,
    augmented: i64,
    aug_method: i64,
}

/// A thrust in lbf: `LBS` (the default) or `N`.
fn thrust_lbs(src: &Source, node: Node) -> Result<f64, JsbsimError> {
    let x = src.number(node)?;
    match node.attribute("unit").map(str::trim) {
        None | Some("LBS") => Ok(x),
        Some("N") => Ok(x / LBF),
        Some(other) => Err(src.error(
            node,
            &format!("unit '{other}' is not a unit of force (LBS, N)"),
        )),
    }
}

/// Reads the turbine engine file at `path` (size-capped) as engine `index`: the
/// properties it reads are resolved by `resolve` (module docs).
pub fn read_file(
    path: &Path,
    index: usize,
    resolve: &mut dyn FnMut(&str) -> Result<Expr, String>,
) -> Result<EngineModel, JsbsimError> {
    let file = path.display().to_string();
    let text = crate::io::read_capped(path).map_err(|e| JsbsimError::Read {
        path: file.clone(),
        reason: e.to_string(),
    })?;
    let doc = xml::parse(&text, &file)?;
    let src = Source {
        file: &file,
        doc: &doc,
    };
    let root = doc.root_element();
    if root.tag_name().name() != "turbine_engine" {
        return Err(src.error(
            root,
            "a turbine engine file's root element is turbine_engine",
        ));
    }
    read(&src, root, index, resolve)
}

/// Reads `<turbine_engine>` as engine `index` (module docs).
pub(crate) fn read(
    src: &Source,
    root: Node,
    index: usize,
    resolve: &mut Resolver<'_>,
) -> Result<EngineModel, JsbsimError> {
    let prop = |s: &str| format!("propulsion/engine[{index}]/{s}");
    let mut notes = Vec::new();
    let mut seen: Vec<&str> = Vec::new();
    let mut p = Parameters {
        mil_thrust: 10_000.0,
        max_thrust: 10_000.0,
        bypass_ratio: 0.0,
        bleed: 0.0,
        idle_n1: 30.0,
        idle_n2: 60.0,
        max_n1: 100.0,
        max_n2: 100.0,
        augmented: 0,
        aug_method: 0,
    };
    let mut injected = 0;
    let mut functions: Vec<(String, Node)> = Vec::new();
    for e in elements(root) {
        let tag = e.tag_name().name();
        if tag != "function" && !is_documentation(e) {
            if seen.contains(&tag) {
                return Err(src.error(e, &format!("<{tag}> is given twice")));
            }
            seen.push(tag);
        }
        // JSBSim reads the flags as numbers truncated to integers.
        let flag = || src.number(e).map(|x| x.trunc() as i64);
        match tag {
            "milthrust" => p.mil_thrust = thrust_lbs(src, e)?,
            "maxthrust" => p.max_thrust = thrust_lbs(src, e)?,
            "bypassratio" => p.bypass_ratio = src.number(e)?,
            "bleed" => p.bleed = src.number(e)?,
            "idlen1" => p.idle_n1 = src.number(e)?,
            "idlen2" => p.idle_n2 = src.number(e)?,
            "maxn1" => p.max_n1 = src.number(e)?,
            "maxn2" => p.max_n2 = src.number(e)?,
            "augmented" => p.augmented = flag()?,
            "augmethod" => p.aug_method = flag()?,
            "injected" => injected = flag()?,
            "tsfc" | "atsfc" => notes.push(format!(
                "{}: <{tag}> (fuel consumption) not read: the fuel is held fixed, so the fuel \
                 flow changes no force",
                src.place(e)
            )),
            "n1spinup" | "n2spinup" | "n1startrate" | "n2startrate" | "n1spindown"
            | "n2spindown" | "ignitionn1" | "ignitionn2" | "disable-windmill" => {
                notes.push(format!(
                    "{}: <{tag}> not read: it sets the engine's start or shutdown, and the \
                     engine runs throughout",
                    src.place(e)
                ))
            }
            "injection-time" | "injection-N1-inc" | "injection-N2-inc" => notes.push(format!(
                "{}: <{tag}> not read: water injection acts only when commanded, which is not read",
                src.place(e)
            )),
            "function" => {
                let name = e
                    .attribute("name")
                    .ok_or_else(|| src.error(e, "a function of an engine has a name"))?;
                functions.push((name.to_string(), e));
            }
            _ if is_documentation(e) => {}
            other => {
                return Err(src.error(
                    e,
                    &format!("'{other}' is not an element of <turbine_engine> that is read"),
                ))
            }
        }
    }
    let at_root = |m: &str| src.error(root, m);
    if p.max_n2 == p.idle_n2 {
        return Err(at_root("maxn2 equals idlen2: N2 has no range to move over"));
    }
    if p.bypass_ratio + 3.0 <= 0.0 {
        return Err(at_root(
            "bypassratio must be above -3 (the spool rate is 90 / (bypassratio + 3))",
        ));
    }
    if !(0..=2).contains(&p.aug_method) {
        return Err(at_root(&format!(
            "augmethod is 0, 1 or 2, got {}",
            p.aug_method
        )));
    }
    let has = |n: &str| functions.iter().any(|(f, _)| f == n);
    for needed in ["IdleThrust", "MilThrust"] {
        if !has(needed) {
            return Err(at_root(&format!("<function name=\"{needed}\"> is missing")));
        }
    }
    let afterburner = p.aug_method == 2 || (p.aug_method == 1 && p.augmented == 1);
    if afterburner && !has("AugThrust") {
        return Err(at_root(
            "the afterburner (augmethod 2, or augmented 1 with augmethod 1) needs <function name=\"AugThrust\">",
        ));
    }
    if p.augmented == 1 && p.aug_method == 0 {
        notes.push(format!(
            "{}: augmented 1 with augmethod 0: JSBSim never lights this afterburner",
            src.place(root)
        ));
    }
    if injected == 1 {
        notes.push(format!(
            "{}: water injection (injected 1) not read: it acts only when commanded \
             (propulsion/engine[{index}]/injection_cmd), which is not read",
            src.place(root)
        ));
    }
    notes.push(format!(
        "{}: engine {index} runs from the start (JSBSim's set-running): starting, \
         windmilling, stall and seizure are not modelled",
        src.place(root)
    ));

    let mut inner = |name: &str| resolve(name);
    let mut compiler = Compiler::new(src, &mut inner);
    let mut definitions: Vec<(String, Expr)> = Vec::new();
    for (name, node) in &functions {
        let expr = compiler.function(*node)?;
        let own = ["IdleThrust", "MilThrust", "AugThrust", "Injection"].contains(&name.as_str())
            || SPOOL_FUNCTIONS.contains(&name.as_str());
        let defined = if own {
            prop(name)
        } else {
            name.replace('#', &index.to_string())
        };
        if definitions.iter().any(|(d, _)| *d == defined) {
            return Err(src.error(*node, &format!("the function {defined} is given twice")));
        }
        definitions.push((defined, expr));
    }
    let throttle = compiler.read(&format!("fcs/throttle-pos-norm[{index}]"), root)?;
    let sigma = compiler.read("atmosphere/sigma", root)?;
    drop(compiler);

    let var = |s: &str| Expr::var(&prop(s));
    let t = throttle.clone().min(c(1.0));
    let aug = (throttle - c(1.0)).max(c(0.0));
    let (n1, n2) = (var("n1"), var("n2"));
    let n2_range = p.max_n2 - p.idle_n2;
    let n2norm = (n2.clone() - c(p.idle_n2)) * c(1.0 / n2_range);
    let idle = c(p.mil_thrust) * var("IdleThrust");
    // JSBSim's `N2norm^2`, as `N2norm |N2norm|`: the same where JSBSim runs (a running
    // engine's N2 is never below idle, its throttle never negative), and rising with
    // N2 below idle too, where trim's iterations may pass, rather than rising again as
    // the square of a negative N2norm would.
    let dry = idle.clone()
        + (c(p.mil_thrust) - idle) * var("MilThrust") * n2norm.clone() * n2norm.clone().abs();
    let bled = dry.clone() * c(1.0 - p.bleed);
    let augmented = || c(p.max_thrust) * var("AugThrust");
    let thrust = match p.aug_method {
        1 => {
            let lit = t
                .clone()
                .binary(Binary::Gt, c(0.99))
                .binary(Binary::And, n2.clone().binary(Binary::Gt, c(97.0)));
            let on = if p.augmented == 1 { augmented() } else { dry };
            Expr::piecewise(vec![(lit, on)], bled)
        }
        2 => {
            let on = dry.clone() + (augmented() - dry) * aug.clone().min(c(1.0));
            Expr::piecewise(vec![(aug.binary(Binary::Gt, c(0.0)), on)], bled)
        }
        _ => bled,
    };
    // JSBSim's rate, %/s, at `factor` times 90 / (bypassratio + 3).
    let n = (n2norm + c(0.1)).min(c(1.0));
    let lack = c(1.0) - n;
    let rate = |factor: f64| {
        c(factor * 90.0 / (p.bypass_ratio + 3.0))
            / (c(1.0)
                + c(3.0) * lack.clone() * lack.clone() * lack.clone()
                + (c(1.0) - sigma.clone()))
    };
    let spool = |name: &str, factor: f64| {
        if has(name) {
            var(name)
        } else {
            rate(factor)
        }
    };
    let seek = |x: Expr, target: Expr, up: Expr, down: Expr| {
        ((target - x) * c(1.0 / SEEK_TIME)).min(up).max(-down)
    };
    definitions.push((
        prop("n1-target"),
        c(p.idle_n1) + t.clone() * c(p.max_n1 - p.idle_n1),
    ));
    definitions.push((prop("n2-target"), c(p.idle_n2) + t * c(n2_range)));
    definitions.push((
        prop("n1-rate"),
        seek(
            n1,
            var("n1-target"),
            spool("N1SpoolUp", 1.0),
            spool("N1SpoolDown", 2.4),
        ),
    ));
    definitions.push((
        prop("n2-rate"),
        seek(
            n2,
            var("n2-target"),
            spool("N2SpoolUp", 1.0),
            spool("N2SpoolDown", 3.0),
        ),
    ));
    definitions.push((prop("thrust-lbs"), thrust));
    let state = |s: &str, initial: f64| GraphState {
        name: prop(s),
        input: prop(s),
        unit: "%".into(),
        initial,
        derivative: prop(&format!("{s}-rate")),
        steady: Some(prop(&format!("{s}-target"))),
    };
    // Started at half throttle's targets, where trim starts the throttle: trim's first
    // steps are then on the settling line, not the slew, whose rate is flat in the
    // throttle.
    let half = |idle: f64, max: f64| idle + 0.5 * (max - idle);
    Ok(EngineModel {
        definitions,
        states: vec![
            state("n1", half(p.idle_n1, p.max_n1)),
            state("n2", half(p.idle_n2, p.max_n2)),
        ],
        thrust: var("thrust-lbs") * c(LBF),
        torque: c(0.0),
        notes,
    })
}
