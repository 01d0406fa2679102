//! The components of JSBSim's `<flight_control>`, `<system>` and `<autopilot>` channels
//! (the `FG*` classes of `models/flight_control/`) compiled into the vehicle's function
//! graph: each component defines the property it is named after (`Pitch Trim Sum` is
//! `fcs/pitch-trim-sum`; a name holding a `/` is the property) and every `<output>`.
//!
//! JSBSim runs the components once per step in file order, so a component reading one
//! defined further on sees the previous step's value; sixdof's graph is instantaneous
//! (the values of one evaluation are consistent), equal to JSBSim's wherever the inputs
//! hold still for a step. A loop of components with no state between is therefore
//! refused ([`crate::graph::GraphError::Cycle`]). Where two components write one
//! property, the last in file order is what the aerodynamics read (JSBSim's value at the
//! end of its step).
//!
//! Common elements: `<input>` (a leading `-` negates), `<clipto>` (`<min>` / `<max>`, a
//! number or a property, optionally negated), `<output>` (more properties set).
//! Static components, `y = clip(...)` with `u` the input:
//!
//! ```text
//! summer             y = sum(u_i) + bias
//! pure_gain          y = k u
//! scheduled_gain     y = k table(...) u
//! aerosurface_scale  zero_centered (the default): y = k (u / d_max) r_max for u > 0,
//!                    k (u / d_min) r_min for u < 0, 0 at 0; otherwise
//!                    y = k (r_min + (u - d_min) (r_max - r_min) / (d_max - d_min));
//!                    domain d -1..1 and range r 0..0 by default (FGGain); a domain
//!                    end at 0 scales its side by 0
//! switch             the value of the first <test> that holds, else <default>
//! fcs_function       y = the function (times the input, where there is one)
//! deadband           y = k (u + w/2 below -w/2, u - w/2 above w/2, else 0)
//! angle              y = the angle from <source_angle> to <target_angle>, in (-pi, pi]
//! ```
//!
//! Dynamic components are internal states (`x`), JSBSim's discrete laws at its step
//! `dt` read as the continuous laws they discretize:
//!
//! ```text
//! lag_filter c1/(s + c1)            x' = c1 (u - x), y = x   (Tustin in JSBSim)
//! washout_filter s/(s + c1)         x' = c1 (u - x), y = u - x
//! lead_lag_filter (c1 s + c2)/(c3 s + c4)
//!                                   x' = -(c4/c3) x + (c2/c3 - c1 c4/c3^2) u, y = (c1/c3) u + x
//! second_order_filter (c1 s^2 + c2 s + c3)/(c4 s^2 + c5 s + c6), with
//!     (b2, b1, b0) = (c1, c2, c3)/c4, (a1, a0) = (c5, c6)/c4, controllable form:
//!                                   x1' = x2, x2' = u - a1 x2 - a0 x1,
//!                                   y = (b0 - a0 b2) x1 + (b1 - a1 b2) x2 + b2 u
//! integrator c1/s                   x' = c1 u (0 while a <trigger> is non-zero);
//!                                   the clip acts on the output, not on x (FGFilter)
//!     the lag's, the washout's and the integrator's c1 may be a property (JSBSim
//!     recomputes its discrete coefficients each step): the same laws with c1 varying
//! actuator (FGActuator)             lag, then rate limit, deadband, hysteresis, bias, clip:
//!     with <lag> c:                 x' = clamp(c (u - x), -r_decr, r_incr)
//!     rate limit only:              x' = clamp((u - x) / dt, -r_decr, r_incr)
//!     hysteresis w (state h of v):  h' = (clamp(h, v - w/2, v + w/2) - h) / dt
//! sensor (FGSensor)                 <lag> c: x' = c (u - x); then gain, bias
//! kinematic (FGKinemat)             u scaled by the last <position> (unless <noscale/>)
//!     and held within the first and last positions; x' = clamp((u - x) / dt, -r, r)
//!     with r = (p_i - p_(i-1)) / t_i of the setting x lies in, in the direction it
//!     moves (a time of 0 is no limit); where an earlier component writes the
//!     kinematic's <output>, FGKinemat starts each step from that value, so its output
//!     is that value moved one step, o + clamp(u - o, -r dt, r dt), and it has no state
//! pid (FGPID, parallel)             y = kp u + I + kd u'; I' = ki u while the trigger is
//!     0, held while it is positive, I' = -I / dt (reset) while negative; u' is
//!     (u - w) / dt with w' = (u - w) / dt, JSBSim's backward difference
//! ```
//!
//! where `dt` is JSBSim's default step, 1/120 s ([`JSBSIM_DT`]): JSBSim moves a rate
//! limited output by at most `r dt` per step and reaches its input in the step where it
//! comes within `r dt`; the continuous form moves at `r` and makes the last `r dt` as a
//! lag of time constant `dt` (within `r dt` of JSBSim's, for a time of a few `dt`).
//! Trim: JSBSim's trim sets a kinematic's and an actuator's output to its input, and its
//! filters start at their input; the steady states above agree (`x = u`, the lag
//! filters' and the actuators' `x' = 0`). A hysteresis, an integrator or a PID's
//! integral has no unique steady state; trim solves it (JSBSim keeps its history).
//! Refused, with the reason: `<delay>` (a transport delay, no chosen aircraft needs
//! it), a sensor's `<noise>`, `<drift_rate>` and `<quantization>` (not deterministic,
//! or a staircase), a lead-lag's or second-order filter's coefficient given by a
//! property, `<waypoint_heading>` and `<waypoint_distance>` (JSBSim 1.3.3 solves the
//! geodesic on the ellipsoid), and the components sixdof has no model of.

use roxmltree::Node;

use super::function::Compiler;
use super::xml::{child, elements, is_documentation, text, JsbsimError};
use crate::aircraft::graph::GraphState;
use crate::graph::{Binary, Expr, Unary};

/// JSBSim's default time step, s: the step its rate limits and backward differences act
/// over (module docs).
pub const JSBSIM_DT: f64 = 1.0 / 120.0;

/// Below this magnitude JSBSim takes a PID's or integrator's trigger as zero.
const TRIGGER_ZERO: f64 = 1e-6;

/// One internal state of a component, with its value at rest.
#[derive(Debug, Clone)]
pub struct Dynamic {
    /// The state (its input and derivative are values of the graph).
    pub state: GraphState,
    /// The graph value where the state rests for inputs held still (the trim value JSBSim
    /// gives where it is unique; a hysteresis rests at its input, an integral at 0).
    pub steady: String,
}

/// What the components of the channels define.
#[derive(Debug, Clone, Default)]
pub struct Channels {
    /// `(property, expression)`, a later definition of a property replacing an earlier.
    pub definitions: Vec<(String, Expr)>,
    /// The internal states.
    pub dynamics: Vec<Dynamic>,
    /// The components read: `(property, component type)`, in file order.
    pub components: Vec<(String, String)>,
}

impl Channels {
    /// Defines `name`, replacing an earlier definition.
    pub fn define(&mut self, name: &str, expr: Expr) {
        match self.definitions.iter_mut().find(|(n, _)| n == name) {
            Some(d) => d.1 = expr,
            None => self.definitions.push((name.to_string(), expr)),
        }
    }

    fn state(&mut self, name: &str, unit: &str, rate: Expr, steady: Expr) -> Expr {
        let input = format!("{name}#state");
        let derivative = format!("{name}#rate");
        let rest = format!("{name}#steady");
        self.define(&derivative, rate);
        self.define(&rest, steady);
        self.dynamics.push(Dynamic {
            state: GraphState {
                name: name.to_string(),
                input: input.clone(),
                unit: unit.to_string(),
                initial: 0.0,
                derivative,
                steady: Some(rest.clone()),
            },
            steady: rest,
        });
        Expr::var(&input)
    }
}

/// The property a component's `name` attribute names (module docs).
pub fn property_name(name: &str) -> String {
    if name.contains('/') {
        name.trim_start_matches('/').to_string()
    } else {
        format!("fcs/{}", name.trim().to_lowercase().replace(' ', "-"))
    }
}

/// The properties a component defines: its name and its outputs (empty for an element
/// that is no component).
pub(crate) fn defines(node: Node) -> Vec<String> {
    let Some(name) = node.attribute("name") else {
        return Vec::new();
    };
    let mut out = vec![property_name(name)];
    for o in elements(node).filter(|o| o.tag_name().name() == "output") {
        out.push(text(o).trim_start_matches('/').to_string());
    }
    out
}

fn c(x: f64) -> Expr {
    Expr::Const(x)
}

fn clamp(x: Expr, lo: Expr, hi: Expr) -> Expr {
    x.min(hi).max(lo)
}

/// Compiles one component at `node` into `out` (module docs).
pub(crate) fn component(
    compiler: &mut Compiler,
    node: Node,
    out: &mut Channels,
) -> Result<(), JsbsimError> {
    let src = compiler.src;
    let kind = node.tag_name().name();
    let Some(raw) = node.attribute("name") else {
        return Err(src.error(node, "a component has a name"));
    };
    let name = property_name(raw);
    let allowed: &[&str] = match kind {
        "summer" => &["bias"],
        "pure_gain" => &["gain"],
        "scheduled_gain" => &["gain", "table"],
        "aerosurface_scale" => &["gain", "domain", "range", "zero_centered"],
        "switch" => &["default", "test"],
        "fcs_function" => &["function"],
        "kinematic" => &["traverse", "noscale"],
        "actuator" => &[
            "lag",
            "rate_limit",
            "bias",
            "deadband_width",
            "hysteresis_width",
        ],
        "lag_filter" | "washout_filter" => &["c1"],
        "lead_lag_filter" => &["c1", "c2", "c3", "c4"],
        "second_order_filter" => &["c1", "c2", "c3", "c4", "c5", "c6"],
        "integrator" => &["c1", "trigger"],
        "deadband" => &["width", "gain"],
        "pid" => &["kp", "ki", "kd", "trigger", "pvdot"],
        "sensor" => &["lag", "bias", "gain"],
        "angle" => &["source_angle", "target_angle"],
        "waypoint_heading" | "waypoint_distance" => {
            return Err(src.error(
                node,
                &format!(
                    "<{kind}> is not read: JSBSim takes the geodesic on the WGS-84 ellipsoid \
                     (GeographicLib's inverse problem), which no closed form gives"
                ),
            ))
        }
        other => {
            return Err(src.error(
                node,
                &format!("<{other}> is not a flight control component sixdof reads"),
            ))
        }
    };
    let mut inputs = Vec::new();
    for e in elements(node) {
        let tag = e.tag_name().name();
        match tag {
            "input" => inputs.push(compiler.read(&text(e), e)?),
            "output" | "clipto" => {}
            "delay" => {
                return Err(src.error(
                    e,
                    "a transport delay is not read (no aircraft sixdof serves needs one)",
                ))
            }
            "noise" | "drift_rate" => {
                return Err(src.error(
                    e,
                    "sensor noise and drift are not read: the model would not be deterministic",
                ))
            }
            "quantization" => {
                return Err(src.error(
                    e,
                    "quantization is not read: a staircase has no rate of change",
                ))
            }
            _ if is_documentation(e) => {}
            _ if allowed.contains(&tag) => {}
            other => {
                return Err(src.error(
                    e,
                    &format!("<{other}> is not an element of <{kind}> sixdof reads"),
                ))
            }
        }
    }
    let wanted = match kind {
        "summer" | "fcs_function" => None,
        "switch" | "angle" => Some(0),
        _ => Some(1),
    };
    if kind == "fcs_function" && inputs.len() > 1 {
        return Err(src.error(
            node,
            &format!(
                "<fcs_function> takes at most 1 <input>, got {}",
                inputs.len()
            ),
        ));
    }
    if let Some(n) = wanted {
        if inputs.len() != n {
            return Err(src.error(
                node,
                &format!("<{kind}> takes {n} <input>, got {}", inputs.len()),
            ));
        }
    }
    let u = || inputs.first().cloned().unwrap_or(c(0.0));
    let param = |tag: &str, default: f64, compiler: &mut Compiler| -> Result<Expr, JsbsimError> {
        match child(node, tag) {
            None => Ok(c(default)),
            Some(e) => value(compiler, e),
        }
    };
    let y = match kind {
        "summer" => {
            let bias = param("bias", 0.0, compiler)?;
            Expr::Sum(inputs.clone()) + bias
        }
        "pure_gain" => param("gain", 1.0, compiler)? * u(),
        "scheduled_gain" => {
            let gain = param("gain", 1.0, compiler)?;
            let table = child(node, "table")
                .ok_or_else(|| src.error(node, "a scheduled_gain has a <table>"))?;
            gain * compiler.operand(table)? * u()
        }
        "aerosurface_scale" => aerosurface_scale(compiler, node, u())?,
        "switch" => switch(compiler, node)?,
        "fcs_function" => {
            let f = child(node, "function")
                .ok_or_else(|| src.error(node, "an fcs_function has a <function>"))?;
            // FGFCSFunction: the function's value, times the input where there is one.
            match inputs.first() {
                None => compiler.function(f)?,
                Some(u) => compiler.function(f)? * u.clone(),
            }
        }
        "deadband" => {
            let w = src_number(compiler, node, "width", 0.0)?;
            let gain = param("gain", 1.0, compiler)?;
            let x = u();
            gain * Expr::piecewise(
                vec![
                    (x.clone().lt(c(-w / 2.0)), x.clone() + c(w / 2.0)),
                    (c(w / 2.0).lt(x.clone()), x - c(w / 2.0)),
                ],
                c(0.0),
            )
        }
        "kinematic" => {
            // FGKinemat starts each step from its output property: where an earlier
            // component writes that property, it moves from that value, one step.
            let prior = defines(node).get(1).and_then(|o| {
                out.definitions
                    .iter()
                    .find(|(n, _)| n == o)
                    .map(|(_, e)| e.clone())
            });
            kinematic(compiler, node, &name, u(), prior, out)?
        }
        "actuator" => actuator(compiler, node, &name, u(), out)?,
        "sensor" => {
            let x = match child(node, "lag") {
                Some(e) => {
                    let lag = value(compiler, e)?;
                    let x = Expr::var(&format!("{name}#state"));
                    out.state(&name, "1", lag * (u() - x), u())
                }
                None => u(),
            };
            param("gain", 1.0, compiler)? * x + param("bias", 0.0, compiler)?
        }
        "lag_filter"
        | "washout_filter"
        | "lead_lag_filter"
        | "second_order_filter"
        | "integrator" => filter(compiler, node, kind, &name, u(), out)?,
        "pid" => pid(compiler, node, &name, u(), out)?,
        "angle" => angle(compiler, node)?,
        _ => unreachable!("refused above"),
    };
    let y = match child(node, "clipto") {
        None => y,
        Some(clip) => {
            if let Some(t) = clip.attribute("type") {
                return Err(src.error(clip, &format!("a clip of type \"{t}\" is not read")));
            }
            let bound = |tag: &str, compiler: &mut Compiler| -> Result<Expr, JsbsimError> {
                let e = child(clip, tag)
                    .ok_or_else(|| src.error(clip, &format!("<clipto> has a <{tag}>")))?;
                value(compiler, e)
            };
            let lo = bound("min", compiler)?;
            let hi = bound("max", compiler)?;
            // FGFCSComponent::Clip: above the maximum the maximum, else below the minimum
            // the minimum.
            Expr::piecewise(
                vec![
                    (hi.clone().lt(y.clone()), hi),
                    (y.clone().lt(lo.clone()), lo),
                ],
                y,
            )
        }
    };
    out.define(&name, y);
    for o in defines(node).into_iter().skip(1) {
        if o != name {
            out.define(&o, Expr::var(&name));
        }
    }
    out.components.push((name, kind.to_string()));
    Ok(())
}

/// `<angle>` (FGAngles): the angle from `<source_angle>` s to `<target_angle>` t in
/// (-pi, pi], `acos(cos s cos t + sin s sin t)`, negative where `sin(t - s) < 0`; an
/// input with `unit="DEG"` is scaled by FGAngles' 0.017453293, the output in the
/// component's `unit` (RAD, the default, or DEG).
fn angle(compiler: &mut Compiler, node: Node) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let mut input = |tag: &str| -> Result<Expr, JsbsimError> {
        let e =
            child(node, tag).ok_or_else(|| src.error(node, &format!("<angle> has a <{tag}>")))?;
        let scale = match e.attribute("unit") {
            None | Some("RAD") => 1.0,
            Some("DEG") => 0.017_453_293,
            Some(u) => return Err(src.error(e, &format!("unit is RAD or DEG, got '{u}'"))),
        };
        Ok(value(compiler, e)? * c(scale))
    };
    let s = input("source_angle")?;
    let t = input("target_angle")?;
    let scale = match node.attribute("unit") {
        None | Some("RAD") => 1.0,
        Some("DEG") => 180.0 / std::f64::consts::PI,
        Some(u) => return Err(src.error(node, &format!("unit is RAD or DEG, got '{u}'"))),
    };
    let (x1, y1) = (s.clone().unary(Unary::Cos), s.unary(Unary::Sin));
    let (x2, y2) = (t.clone().unary(Unary::Cos), t.unary(Unary::Sin));
    let cosine = (x1.clone() * x2.clone() + y1.clone() * y2.clone())
        .binary(Binary::Min, c(1.0))
        .binary(Binary::Max, c(-1.0));
    let between = cosine.unary(Unary::Acos);
    Ok(Expr::piecewise(
        vec![((x1 * y2).binary(Binary::Ge, x2 * y1), between.clone())],
        -between,
    ) * c(scale))
}

/// A number, or a property (a leading `-` negates it).
fn value(compiler: &mut Compiler, e: Node) -> Result<Expr, JsbsimError> {
    let t = text(e);
    match t.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(c(x)),
        Ok(_) => Err(compiler
            .src
            .error(e, &format!("'{t}' is not a finite number"))),
        Err(_) if t.is_empty() => Err(compiler.src.error(e, "a number or a property is missing")),
        Err(_) => compiler.read(&t, e),
    }
}

fn src_number(
    compiler: &Compiler,
    node: Node,
    tag: &str,
    default: f64,
) -> Result<f64, JsbsimError> {
    match child(node, tag) {
        None => Ok(default),
        Some(e) => compiler.src.number(e),
    }
}

fn aerosurface_scale(compiler: &mut Compiler, node: Node, u: Expr) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let pair = |tag: &str, default: [f64; 2]| -> Result<[f64; 2], JsbsimError> {
        match child(node, tag) {
            None => Ok(default),
            Some(e) => Ok([
                src_number(compiler, e, "min", default[0])?,
                src_number(compiler, e, "max", default[1])?,
            ]),
        }
    };
    let [d_min, d_max] = pair("domain", [-1.0, 1.0])?;
    let [r_min, r_max] = pair("range", [0.0, 0.0])?;
    let zero_centered = match child(node, "zero_centered").map(text).as_deref() {
        None => true,
        Some("0" | "false" | "FALSE") => false,
        Some("1" | "true" | "TRUE") => true,
        Some(other) => {
            return Err(src.error(
                child(node, "zero_centered").expect("present"),
                &format!("zero_centered is true or false, got '{other}'"),
            ))
        }
    };
    let gain = match child(node, "gain") {
        None => c(1.0),
        Some(e) => value(compiler, e)?,
    };
    let y = if zero_centered {
        // An end of the domain at 0 scales nothing on its side (JSBSim divides by it).
        let scale = |r: f64, d: f64| if d == 0.0 { 0.0 } else { r / d };
        // At 0 both sides give 0; the slope there is the positive side's.
        Expr::piecewise(
            vec![(u.clone().lt(c(0.0)), u.clone() * c(scale(r_min, d_min)))],
            u * c(scale(r_max, d_max)),
        )
    } else {
        if d_max == d_min {
            return Err(src.error(node, "the domain's ends are equal"));
        }
        c(r_min) + (u - c(d_min)) * c((r_max - r_min) / (d_max - d_min))
    };
    Ok(gain * y)
}

/// `<switch>`: the value of the first test that holds, else the default (FGSwitch).
fn switch(compiler: &mut Compiler, node: Node) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let mut default = None;
    let mut tests = Vec::new();
    for e in elements(node) {
        match e.tag_name().name() {
            "default" => default = Some(attribute_value(compiler, e)?),
            "test" => {
                let holds = condition(compiler, e)?;
                tests.push((holds, attribute_value(compiler, e)?));
            }
            _ => {}
        }
    }
    let default = default.ok_or_else(|| {
        src.error(
            node,
            "a switch without a <default> keeps its previous value when no test holds (a \
             memory), which is not read",
        )
    })?;
    Ok(Expr::piecewise(
        tests
            .into_iter()
            .map(|(h, v)| (h.binary(Binary::Ne, c(0.0)), v))
            .collect(),
        default,
    ))
}

/// The `value` attribute: a number or a property (a leading `-` negates).
fn attribute_value(compiler: &mut Compiler, e: Node) -> Result<Expr, JsbsimError> {
    let Some(v) = e.attribute("value") else {
        return Err(compiler.src.error(e, "a value= is missing"));
    };
    let v = v.trim();
    match v.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(c(x)),
        Ok(_) => Err(compiler
            .src
            .error(e, &format!("'{v}' is not a finite number"))),
        Err(_) => compiler.read(v, e),
    }
}

/// A `<test>` (FGCondition): its lines `property op value` and nested tests, joined by
/// `logic` (AND, the default, or OR); 1 where it holds, else 0.
pub(crate) fn condition(compiler: &mut Compiler, test: Node) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let logic = test.attribute("logic").unwrap_or("AND");
    let op = match logic {
        "AND" | "and" => Binary::And,
        "OR" | "or" => Binary::Or,
        other => return Err(src.error(test, &format!("logic is AND or OR, got '{other}'"))),
    };
    let mut terms = Vec::new();
    let first_line = src.line(test);
    for t in test.children() {
        if t.is_element() {
            if t.tag_name().name() == "test" {
                terms.push(condition(compiler, t)?);
            } else if !is_documentation(t) {
                return Err(src.error(
                    t,
                    &format!("<{}> is not an element of <test>", t.tag_name().name()),
                ));
            }
            continue;
        }
        let Some(body) = t.text().filter(|_| t.is_text()) else {
            continue;
        };
        let start = src.doc.text_pos_at(t.range().start).row;
        for (k, line) in body.lines().enumerate() {
            let words: Vec<&str> = line.split_whitespace().collect();
            if words.is_empty() {
                continue;
            }
            let at = start + k as u32;
            let [left, cmp, right] = words.as_slice() else {
                return Err(src.error_at(
                    test,
                    at.max(first_line),
                    &format!(
                        "a condition is 'property comparison value', got '{}'",
                        line.trim()
                    ),
                ));
            };
            let cmp = match *cmp {
                "lt" | "LT" | "<" => Binary::Lt,
                "le" | "LE" | "<=" => Binary::Le,
                "gt" | "GT" | ">" => Binary::Gt,
                "ge" | "GE" | ">=" => Binary::Ge,
                "eq" | "EQ" | "==" => Binary::Eq,
                "ne" | "NE" | "!=" => Binary::Ne,
                other => {
                    return Err(src.error_at(
                        test,
                        at,
                        &format!(
                            "'{other}' is not a comparison (lt le gt ge eq ne, < <= > >= == !=)"
                        ),
                    ))
                }
            };
            let l = compiler.read(left, test).map_err(|e| relocate(e, at))?;
            let r = match right.parse::<f64>() {
                Ok(x) if x.is_finite() => c(x),
                _ => compiler.read(right, test).map_err(|e| relocate(e, at))?,
            };
            terms.push(l.binary(cmp, r));
        }
    }
    let mut it = terms.into_iter();
    let first = it
        .next()
        .ok_or_else(|| src.error(test, "a test holds at least one condition"))?;
    Ok(it.fold(first, |a, b| a.binary(op, b)))
}

fn relocate(e: JsbsimError, line: u32) -> JsbsimError {
    match e {
        JsbsimError::Invalid {
            file,
            element,
            message,
            ..
        } => JsbsimError::Invalid {
            file,
            line,
            element,
            message,
        },
        other => other,
    }
}

/// `<kinematic>` (FGKinemat; module docs).
fn kinematic(
    compiler: &mut Compiler,
    node: Node,
    name: &str,
    u: Expr,
    prior: Option<Expr>,
    out: &mut Channels,
) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let traverse =
        child(node, "traverse").ok_or_else(|| src.error(node, "a kinematic has a <traverse>"))?;
    let mut settings = Vec::new();
    for s in elements(traverse).filter(|s| s.tag_name().name() == "setting") {
        let get = |tag: &str| {
            child(s, tag)
                .ok_or_else(|| src.error(s, &format!("a <setting> has a <{tag}>")))
                .and_then(|e| src.number(e))
        };
        settings.push((get("position")?, get("time")?));
    }
    if settings.len() < 2 {
        return Err(src.error(traverse, "a traverse has at least two settings"));
    }
    if settings.windows(2).any(|w| w[1].0 <= w[0].0) {
        return Err(src.error(traverse, "the positions of a traverse increase"));
    }
    let first = settings[0].0;
    let last = settings[settings.len() - 1].0;
    let scaled = if child(node, "noscale").is_some() {
        u
    } else {
        u * c(last)
    };
    let target = clamp(scaled, c(first), c(last));
    let rate = |i: usize| {
        let (p, t) = settings[i];
        if t <= 0.0 {
            f64::MAX
        } else {
            (p - settings[i - 1].0) / t
        }
    };
    let input = prior
        .clone()
        .unwrap_or_else(|| Expr::var(&format!("{name}#state")));
    // Moving up from x: the setting above x; moving down: the one at or above x.
    let n = settings.len();
    let up = Expr::piecewise(
        (1..n - 1)
            .map(|i| (input.clone().lt(c(settings[i].0)), c(rate(i))))
            .collect(),
        c(rate(n - 1)),
    );
    let down = Expr::piecewise(
        (1..n - 1)
            .map(|i| {
                (
                    input.clone().binary(Binary::Le, c(settings[i].0)),
                    c(rate(i)),
                )
            })
            .collect(),
        c(rate(n - 1)),
    );
    let gap = target.clone() - input.clone();
    if prior.is_some() {
        // One step of JSBSim's from the value written before it (static, dt-dependent).
        let step = clamp(gap, -down * c(JSBSIM_DT), up * c(JSBSIM_DT));
        return Ok(input + step);
    }
    let rate = clamp(gap * c(1.0 / JSBSIM_DT), -down, up);
    Ok(out.state(name, "1", rate, target))
}

/// `<actuator>` (FGActuator; module docs).
fn actuator(
    compiler: &mut Compiler,
    node: Node,
    name: &str,
    u: Expr,
    out: &mut Channels,
) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    let mut incr = None;
    let mut decr = None;
    for e in elements(node).filter(|e| e.tag_name().name() == "rate_limit") {
        let r = value(compiler, e)?;
        match e.attribute("sense").map(|s| s.get(..4).unwrap_or(s)) {
            None => {
                incr = Some(r.clone());
                decr = Some(r);
            }
            Some("incr") => incr = Some(r),
            Some("decr") => decr = Some(r),
            Some(other) => {
                return Err(src.error(e, &format!("sense is incr or decr, got '{other}'")))
            }
        }
    }
    let lag = match child(node, "lag") {
        Some(e) => Some(value(compiler, e)?),
        None => None,
    };
    let mut v = if lag.is_some() || incr.is_some() || decr.is_some() {
        let x = Expr::var(&format!("{name}#state"));
        let pull = match lag {
            Some(lag) => lag * (u.clone() - x.clone()),
            None => (u.clone() - x.clone()) * c(1.0 / JSBSIM_DT),
        };
        let hi = incr.unwrap_or(c(f64::MAX));
        let lo = decr.map_or(c(-f64::MAX), |d| -d);
        out.state(name, "1", clamp(pull, lo, hi), u)
    } else {
        u
    };
    let w = src_number(compiler, node, "deadband_width", 0.0)?;
    if w != 0.0 {
        v = Expr::piecewise(
            vec![
                (v.clone().lt(c(-w / 2.0)), v.clone() + c(w / 2.0)),
                (c(w / 2.0).lt(v.clone()), v - c(w / 2.0)),
            ],
            c(0.0),
        );
    }
    let h = src_number(compiler, node, "hysteresis_width", 0.0)?;
    if h != 0.0 {
        let hname = format!("{name}/hysteresis");
        let x = Expr::var(&format!("{hname}#state"));
        let band = clamp(x.clone(), v.clone() - c(h / 2.0), v.clone() + c(h / 2.0));
        v = out.state(&hname, "1", (band - x) * c(1.0 / JSBSIM_DT), v);
    }
    let bias = src_number(compiler, node, "bias", 0.0)?;
    Ok(v + c(bias))
}

/// The filters of FGFilter (module docs).
fn filter(
    compiler: &mut Compiler,
    node: Node,
    kind: &str,
    name: &str,
    u: Expr,
    out: &mut Channels,
) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    // The coefficients: numbers, or (for the lag, the washout and the integrator, whose
    // c1 only scales the rate) a property, which JSBSim reads each step.
    let mut k = [0.0; 7];
    let mut c1 = c(0.0);
    for (i, slot) in k.iter_mut().enumerate().skip(1) {
        let Some(e) = child(node, &format!("c{i}")) else {
            continue;
        };
        match src.number(e) {
            Ok(x) => {
                *slot = x;
                if i == 1 {
                    c1 = c(x);
                }
            }
            Err(_) if i == 1 && matches!(kind, "lag_filter" | "washout_filter" | "integrator") => {
                c1 = compiler.read(&text(e), e)?;
            }
            Err(_) => {
                return Err(src.error(
                    e,
                    &format!("a {kind}'s coefficient c{i} given by a property is not read"),
                ))
            }
        }
    }
    let x = Expr::var(&format!("{name}#state"));
    Ok(match kind {
        "lag_filter" => out.state(name, "1", c1 * (u.clone() - x), u),
        "washout_filter" => {
            let x = out.state(name, "1", c1 * (u.clone() - x), u.clone());
            u - x
        }
        "lead_lag_filter" => {
            if k[3] == 0.0 || k[4] == 0.0 {
                return Err(src.error(node, "a lead-lag filter needs c3 and c4 non-zero"));
            }
            let a = k[4] / k[3];
            let b = k[2] / k[3] - k[1] * k[4] / (k[3] * k[3]);
            let rate = c(b) * u.clone() - c(a) * x;
            let x = out.state(name, "1", rate, u.clone() * c(b / a));
            c(k[1] / k[3]) * u + x
        }
        "second_order_filter" => {
            if k[4] == 0.0 || k[6] == 0.0 {
                return Err(src.error(node, "a second-order filter needs c4 and c6 non-zero"));
            }
            let (b2, b1, b0) = (k[1] / k[4], k[2] / k[4], k[3] / k[4]);
            let (a1, a0) = (k[5] / k[4], k[6] / k[4]);
            let n1 = format!("{name}/x1");
            let n2 = format!("{name}/x2");
            let x2 = Expr::var(&format!("{n2}#state"));
            let x1 = out.state(&n1, "1", x2.clone(), u.clone() * c(1.0 / a0));
            let rate2 = u.clone() - c(a1) * x2 - c(a0) * x1.clone();
            let x2 = out.state(&n2, "1", rate2, c(0.0));
            c(b0 - a0 * b2) * x1 + c(b1 - a1 * b2) * x2 + c(b2) * u
        }
        _ => {
            // The integrator.
            let gate = match child(node, "trigger") {
                None => c(1.0),
                Some(t) => {
                    let trig = compiler.read(&text(t), t)?;
                    trig.abs().lt(c(TRIGGER_ZERO))
                }
            };
            out.state(name, "1", c1 * u * gate, c(0.0))
        }
    })
}

/// `<pid>` (FGPID; module docs).
fn pid(
    compiler: &mut Compiler,
    node: Node,
    name: &str,
    u: Expr,
    out: &mut Channels,
) -> Result<Expr, JsbsimError> {
    let src = compiler.src;
    if let Some(t) = node.attribute("type").filter(|t| *t != "parallel") {
        return Err(src.error(node, &format!("a pid of type \"{t}\" is not read")));
    }
    let gain = |tag: &str, compiler: &mut Compiler| -> Result<Expr, JsbsimError> {
        match child(node, tag) {
            None => Ok(c(0.0)),
            Some(e) => value(compiler, e),
        }
    };
    let kp = gain("kp", compiler)?;
    let ki = gain("ki", compiler)?;
    let kd = gain("kd", compiler)?;
    let mut y = kp * u.clone();
    if ki != c(0.0) {
        let i = Expr::var(&format!("{name}/integral#state"));
        let rate = match child(node, "trigger") {
            None => ki * u.clone(),
            Some(t) => {
                let trig = compiler.read(&text(t), t)?;
                Expr::piecewise(
                    vec![
                        (trig.clone().abs().lt(c(TRIGGER_ZERO)), ki * u.clone()),
                        (trig.lt(c(0.0)), -i * c(1.0 / JSBSIM_DT)),
                    ],
                    c(0.0),
                )
            }
        };
        y = y + out.state(&format!("{name}/integral"), "1", rate, c(0.0));
    }
    if kd != c(0.0) {
        let derivative = match child(node, "pvdot") {
            Some(e) => compiler.read(&text(e), e)?,
            None => {
                let dname = format!("{name}/previous");
                let w = Expr::var(&format!("{dname}#state"));
                let rate = (u.clone() - w) * c(1.0 / JSBSIM_DT);
                out.define(&format!("{name}/derivative"), rate.clone());
                out.state(&dname, "1", rate, u);
                Expr::var(&format!("{name}/derivative"))
            }
        };
        y = y + kd * derivative;
    }
    Ok(y)
}
