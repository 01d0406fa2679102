//! Aircraft made of DAVE-ML components: an aircraft file (TOML) with a `[daveml]` table
//! names the files and maps their input and output variables to sixdof's quantities,
//! so the mapping is data (`docs/daveml.md` documents the format). The components are
//! compiled into one function graph whose outputs are the body-axis forces and the
//! moments about the CG ([`GraphAerodynamics`] with [`GraphOutputs::BodyLoads`]):
//!
//! ```text
//! F = qbar S [CX, CY, CZ] + [X, Y, Z]
//! M = qbar S [b Cl, c Cm, b Cn] + [L, M, N] - d x F
//! ```
//!
//! summed over the components, with every moment taken about the moment reference
//! centre and `d = [cg_x, cg_y, cg_z]` the CG's position from it (body axes), where a
//! component gives it. Each mapped value is converted between the variable's declared
//! unit and SI where it crosses ([`crate::daveml::units`]); the dimensions must agree.
//! Reference geometry and mass properties come from component outputs that depend on
//! no input (evaluated once), or from the file's `[geometry]` table.

use std::collections::HashMap;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::file::{
    aircraft_class, control_set, invalid, reference_condition, FileError, Interval, Line, Ordered,
    RawControls, RawGeometry, RawHandling, RawReference, SpanError,
};
use super::graph::{GraphAerodynamics, GraphOutputs, GraphState};
use super::{
    Aerodynamics, Aircraft, ControlSet, ControlUnit, DataRange, Environment, Geometry,
    MassProperties, Propulsion,
};
use crate::daveml::units::{self, Dimension};
use crate::daveml::{DaveError, DaveModel};
use crate::graph::{Expr, GraphBuilder};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVehicle {
    name: Line,
    source: Line,
    #[serde(default)]
    description: Line,
    reference: RawReference,
    controls: Option<RawControls>,
    handling: Option<RawHandling>,
    geometry: Option<RawGeometry>,
    #[serde(default)]
    parameters: Ordered<Spanned<RawParameter>>,
    range: Option<RawRange>,
    daveml: Ordered<Spanned<RawComponent>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawParameter {
    value: f64,
    #[serde(default)]
    description: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRange {
    alpha: Interval,
    beta: Interval,
    mach: Interval,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawComponent {
    file: Spanned<String>,
    #[serde(default)]
    inputs: Ordered<Spanned<RawInput>>,
    #[serde(default)]
    outputs: Ordered<Spanned<String>>,
    /// The component's states the vehicle integrates: a state variable's varID (an
    /// `isState` input) and the varID of its time derivative.
    #[serde(default)]
    states: Ordered<Spanned<String>>,
}

/// Where a component input takes its value: a quantity (in the variable's declared
/// unit), a quantity expressed in `unit` and multiplied by `scale` (a gearing or a sign
/// between conventions: `{ quantity = "elevator", unit = "deg", scale = -0.04 }`), or a
/// number in the variable's own units.
#[derive(Deserialize)]
#[serde(untagged)]
enum RawInput {
    Quantity(String),
    Scaled(RawScaled),
    /// Held at this value, in the variable's own units.
    Constant(f64),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScaled {
    quantity: String,
    unit: String,
    scale: f64,
}

/// The flight quantities a component input can read: name, dimension, and the graph
/// expression of the value in SI (over the standard graph inputs).
fn flight_quantity(name: &str) -> Option<(Dimension, Expr)> {
    let input = || Expr::var(name);
    Some(match name {
        "alpha" | "beta" | "elevator" | "aileron" | "rudder" | "phi" | "theta" | "psi"
        | "latitude" | "longitude" => (units::ANGLE, input()),
        "p" | "q" | "r" | "alpha_dot" => (units::ANGULAR_RATE, input()),
        "airspeed" | "speed_of_sound" => (units::SPEED, input()),
        "altitude" | "span" | "chord" | "north" | "east" => (units::LENGTH, input()),
        "mach" | "p_hat" | "q_hat" | "r_hat" | "throttle" => (units::NUMBER, input()),
        "qbar" => (units::PRESSURE, input()),
        "density" => (units::DENSITY, input()),
        "wing_area" => (units::AREA, input()),
        // EAS = V sqrt(rho / rho_0), rho_0 = 1.225 kg/m^3.
        "equivalent_airspeed" => (
            units::SPEED,
            Expr::var("airspeed")
                * (Expr::var("density") / Expr::Const(1.225)).unary(crate::graph::Unary::Sqrt),
        ),
        _ => return None,
    })
}

/// The standard graph inputs a flight quantity's expression reads.
fn standard_inputs(name: &str) -> Vec<&str> {
    match name {
        "equivalent_airspeed" => vec!["airspeed", "density"],
        _ => vec![name],
    }
}

/// What a component output can be: name and dimension.
const TARGETS: [(&str, Dimension); 27] = [
    ("CX", units::NUMBER),
    ("CD", units::NUMBER),
    ("CL", units::NUMBER),
    ("CY", units::NUMBER),
    ("CZ", units::NUMBER),
    ("Cl", units::NUMBER),
    ("Cm", units::NUMBER),
    ("Cn", units::NUMBER),
    ("X", units::FORCE),
    ("Y", units::FORCE),
    ("Z", units::FORCE),
    ("L", units::MOMENT),
    ("M", units::MOMENT),
    ("N", units::MOMENT),
    ("wing_area", units::AREA),
    ("span", units::LENGTH),
    ("chord", units::LENGTH),
    ("mass", units::MASS),
    ("ixx", units::INERTIA),
    ("iyy", units::INERTIA),
    ("izz", units::INERTIA),
    ("ixz", units::INERTIA),
    ("ixy", units::INERTIA),
    ("iyz", units::INERTIA),
    ("cg_x", units::LENGTH),
    ("cg_y", units::LENGTH),
    ("cg_z", units::LENGTH),
];

/// Reads the DAVE-ML file a component names: its text and the name to show for it.
pub type Resolver<'a> = dyn Fn(&str) -> Result<(String, String), String> + 'a;

/// A component, read.
struct Component {
    name: String,
    model: DaveModel,
}

/// Parses an aircraft file with a `[daveml]` table; `resolve` reads the files it names.
pub fn parse(text: &str, file: &str, resolve: &Resolver) -> Result<Aircraft, FileError> {
    let raw: RawVehicle = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        invalid(text, file, span, e.message().trim())
    })?;
    build(&raw, resolve).map_err(|e| match e {
        Failure::Span(span, message) => invalid(text, file, span, &message),
        Failure::Dave(e) => FileError::Component(e),
    })
}

enum Failure {
    Span(Range<usize>, String),
    Dave(DaveError),
}

impl From<SpanError> for Failure {
    fn from((span, message): SpanError) -> Self {
        Failure::Span(span, message)
    }
}

fn at<T>(spanned: &Spanned<T>, message: String) -> Failure {
    Failure::Span(spanned.span(), message)
}

/// A mapping key naming no variable of the component's model.
fn no_variable(var: &Spanned<String>, model: &DaveModel) -> Failure {
    at(
        var,
        format!(
            "{} has no variable with varID '{}'",
            model.file,
            var.get_ref()
        ),
    )
}

fn build(raw: &RawVehicle, resolve: &Resolver) -> Result<Aircraft, Failure> {
    // Errors about the vehicle as a whole are placed at its first component.
    let whole = raw.daveml.0.first().map_or(0..0, |(key, _)| key.span());
    let controls = control_set(raw.controls.as_ref())?;
    let mut parameters: Vec<(String, f64, String)> = Vec::new();
    for (key, p) in &raw.parameters.0 {
        let name = key.get_ref();
        if flight_quantity(name).is_some() || controls.get(name).is_ok() {
            return Err(at(
                key,
                format!("'{name}' is a flight quantity or a control, not a parameter"),
            ));
        }
        if !p.get_ref().value.is_finite() {
            return Err(at(p, format!("parameter {name} must be a finite number")));
        }
        parameters.push((
            name.clone(),
            p.get_ref().value,
            p.get_ref().description.clone(),
        ));
    }
    // Read every component first: inputs may refer to any component's variables.
    let mut components = Vec::new();
    for (key, c) in &raw.daveml.0 {
        let name = key.get_ref().clone();
        if name.is_empty() || name.contains('.') {
            return Err(at(
                key,
                format!("a component's name is a word without dots, got '{name}'"),
            ));
        }
        let (text, shown) =
            resolve(c.get_ref().file.get_ref()).map_err(|reason| at(&c.get_ref().file, reason))?;
        let model = DaveModel::parse(&text, &shown).map_err(Failure::Dave)?;
        components.push(Component { name, model });
    }
    if components.is_empty() {
        return Err(Failure::Span(
            whole.clone(),
            "[daveml] names no component".into(),
        ));
    }
    let mut builder = GraphBuilder::new();
    let mut graph_inputs: Vec<String> = Vec::new();
    let use_input = |name: &str, inputs: &mut Vec<String>| {
        if !inputs.iter().any(|i| i == name) {
            inputs.push(name.to_string());
        }
    };
    let mut held = Vec::new();
    let mut states: Vec<GraphState> = Vec::new();
    let mut rates: Vec<String> = Vec::new();
    for ((_, raw_c), c) in raw.daveml.0.iter().zip(&components) {
        let mapping = &raw_c.get_ref().inputs.0;
        let integrated = &raw_c.get_ref().states.0;
        for (var, derivative) in integrated {
            let (state, scale) = state_of(var, derivative, mapping, c)?;
            let rate = Expr::var(&format!("{}.{}", c.name, derivative.get_ref()));
            builder.define(&state.derivative, rate * Expr::Const(scale));
            use_input(&state.input, &mut graph_inputs);
            states.push(state);
            rates.push(format!("{}.{}", c.name, derivative.get_ref()));
        }
        for (var, _) in mapping {
            match c.model.variable(var.get_ref()) {
                Some(v) if v.is_input => {}
                Some(_) => {
                    return Err(at(
                        var,
                        format!("'{}' is not an input of {}", var.get_ref(), c.model.file),
                    ))
                }
                None => return Err(no_variable(var, &c.model)),
            }
        }
        let mut error = None;
        let prefix = format!("{}.", c.name);
        let mut input = |v: &crate::daveml::Variable| -> Option<Expr> {
            let Some((_, source)) = mapping.iter().find(|(k, _)| k.get_ref() == &v.id) else {
                if integrated.iter().any(|(k, _)| k.get_ref() == &v.id) {
                    return Some(Expr::var(&state_input(&c.name, &v.id)));
                }
                if v.is_state {
                    error.get_or_insert_with(|| {
                        Failure::Span(
                            whole.clone(),
                            format!(
                                "{}.{} is a state of its model (isState): integrate it \
                                 (states = {{ {} = \"DERIVATIVE\" }}) or map it to the \
                                 quantity it is",
                                c.name, v.id, v.id
                            ),
                        )
                    });
                    return None;
                }
                held.push(format!(
                    "{}.{} = {} {}",
                    c.name,
                    v.id,
                    v.initial.unwrap_or(0.0),
                    v.units
                ));
                return None;
            };
            let found = match source.get_ref() {
                RawInput::Quantity(q) => source_expr(q, v, &components, &controls, &parameters),
                RawInput::Scaled(s) => scaled_expr(s, &controls, &parameters),
                RawInput::Constant(x) if x.is_finite() => Ok((Expr::Const(*x), Vec::new())),
                RawInput::Constant(x) => Err(format!("{x} is not a finite number")),
            };
            match found {
                Ok((expr, reads)) => {
                    for r in reads {
                        use_input(&r, &mut graph_inputs);
                    }
                    Some(expr)
                }
                Err(message) => {
                    error.get_or_insert_with(|| at(source, message));
                    Some(Expr::Const(0.0))
                }
            }
        };
        c.model
            .define(&mut builder, &prefix, &mut input)
            .map_err(Failure::Dave)?;
        if let Some(e) = error {
            return Err(e);
        }
    }
    // The outputs, summed per target in SI.
    let mut sums: HashMap<&str, Vec<Expr>> = HashMap::new();
    for ((_, raw_c), c) in raw.daveml.0.iter().zip(&components) {
        for (var, target) in &raw_c.get_ref().outputs.0 {
            let Some(v) = c.model.variable(var.get_ref()) else {
                return Err(no_variable(var, &c.model));
            };
            let Some(&(name, dimension)) = TARGETS.iter().find(|(n, _)| n == target.get_ref())
            else {
                let names: Vec<&str> = TARGETS.iter().map(|(n, _)| *n).collect();
                return Err(at(
                    target,
                    format!(
                        "'{}' is not a quantity a component gives (one of {})",
                        target.get_ref(),
                        names.join(", ")
                    ),
                ));
            };
            let unit = units::parse(&v.units).map_err(|e| at(var, format!("{}: {e}", v.id)))?;
            if unit.dimension != dimension {
                return Err(at(
                    target,
                    format!(
                        "{} is in {}, which is not a unit of {} ({})",
                        v.id,
                        v.units,
                        target.get_ref(),
                        units::si_name(dimension)
                    ),
                ));
            }
            sums.entry(name)
                .or_default()
                .push(Expr::var(&format!("{}.{}", c.name, v.id)) * Expr::Const(unit.factor));
        }
    }
    let sum = |name: &str| -> Expr {
        match sums.get(name) {
            None => Expr::Const(0.0),
            Some(terms) => Expr::Sum(terms.clone()),
        }
    };
    for (name, _) in TARGETS {
        builder.define(&format!("out.{name}"), sum(name));
    }
    for i in ["qbar", "wing_area", "span", "chord"] {
        use_input(i, &mut graph_inputs);
    }
    let v = |n: &str| Expr::var(n);
    let o = |n: &str| Expr::var(&format!("out.{n}"));
    let qs = v("qbar") * v("wing_area");
    // Drag and lift along the wind axes' -x and -z, in body axes:
    // -CD [cos a cos b, sin b, sin a cos b] + CL [sin a, 0, -cos a].
    let body = [o("CX"), o("CY"), o("CZ")];
    let [cx, cy, cz] = if sums.contains_key("CD") || sums.contains_key("CL") {
        for i in ["alpha", "beta"] {
            use_input(i, &mut graph_inputs);
        }
        let (sin, cos) = (crate::graph::Unary::Sin, crate::graph::Unary::Cos);
        let (sa, ca) = (v("alpha").unary(sin), v("alpha").unary(cos));
        let (sb, cb) = (v("beta").unary(sin), v("beta").unary(cos));
        let [x, y, z] = body;
        [
            x + o("CL") * sa.clone() - o("CD") * ca.clone() * cb.clone(),
            y - o("CD") * sb,
            z - o("CD") * sa * cb - o("CL") * ca,
        ]
    } else {
        body
    };
    builder.define("F.x", qs.clone() * cx + o("X"));
    builder.define("F.y", qs.clone() * cy + o("Y"));
    builder.define("F.z", qs.clone() * cz + o("Z"));
    builder.define("X", v("F.x"));
    builder.define("Y", v("F.y"));
    builder.define("Z", v("F.z"));
    // M about the CG = M about the reference - d x F.
    builder.define(
        "L",
        qs.clone() * v("span") * o("Cl") + o("L") - (o("cg_y") * v("F.z") - o("cg_z") * v("F.y")),
    );
    builder.define(
        "M",
        qs.clone() * v("chord") * o("Cm") + o("M") - (o("cg_z") * v("F.x") - o("cg_x") * v("F.z")),
    );
    builder.define(
        "N",
        qs * v("span") * o("Cn") + o("N") - (o("cg_x") * v("F.y") - o("cg_y") * v("F.x")),
    );
    for name in &graph_inputs {
        builder.input(name);
    }
    let graph = builder.compile().map_err(|e| {
        let dave = components
            .iter()
            .find_map(|c| c.model.graph_error(&format!("{}.", c.name), &e));
        match dave {
            Some(d) => Failure::Dave(d),
            None => Failure::Span(whole.clone(), e.to_string()),
        }
    })?;
    // Constants: geometry and mass properties, evaluated once.
    let mut values: Vec<f64> = graph
        .inputs()
        .iter()
        .map(|n| {
            parameters
                .iter()
                .find(|(p, _, _)| p == n)
                .map_or(0.0, |(_, x, _)| *x)
        })
        .collect();
    let constant = |name: &str, values: &[f64]| -> Result<Option<f64>, Failure> {
        if !sums.contains_key(name) {
            return Ok(None);
        }
        let slot = graph.index(&format!("out.{name}")).expect("defined");
        if let Some(i) = (0..graph.inputs().len()).find(|&i| graph.depends_on(i, slot)) {
            return Err(Failure::Span(
                whole.clone(),
                format!(
                    "{name} must be a constant of the model, but it depends on {}",
                    graph.inputs()[i]
                ),
            ));
        }
        let mut work = graph.workspace::<f64>();
        graph.eval(values, &mut work);
        Ok(Some(work.value(slot)))
    };
    let geometry = match (&raw.geometry, constant("wing_area", &values)?, constant("span", &values)?, constant("chord", &values)?) {
        (_, Some(wing_area), Some(span), Some(chord)) => Geometry { wing_area, span, chord },
        (Some(g), None, None, None) => Geometry { wing_area: g.wing_area.0, span: g.span.0, chord: g.chord.0 },
        _ => return Err(Failure::Span(whole.clone(), "give the reference geometry either as component outputs wing_area, span and chord, or as a [geometry] table".into())),
    };
    for (i, name) in graph.inputs().iter().enumerate() {
        match name.as_str() {
            "wing_area" => values[i] = geometry.wing_area,
            "span" => values[i] = geometry.span,
            "chord" => values[i] = geometry.chord,
            _ => {}
        }
    }
    let mass_of = |name: &str| -> Result<f64, Failure> {
        constant(name, &values)?.ok_or_else(|| {
            Failure::Span(
                whole.clone(),
                format!("no component gives {name}: map an inertia model's output to it"),
            )
        })
    };
    let mass = MassProperties {
        mass: mass_of("mass")?,
        ixx: mass_of("ixx")?,
        iyy: mass_of("iyy")?,
        izz: mass_of("izz")?,
        ixz: mass_of("ixz")?,
        rotor_momentum: [0.0; 3],
    };
    for product in ["ixy", "iyz"] {
        if let Some(x) = constant(product, &values)? {
            if x != 0.0 {
                return Err(Failure::Span(whole.clone(), format!("{product} = {x} kg m^2: the equations of motion take the x-z plane as a plane of symmetry (ixy = iyz = 0)")));
            }
        }
    }
    mass.check()
        .map_err(|(field, message)| Failure::Span(whole.clone(), format!("{field}: {message}")))?;
    let data_range = match &raw.range {
        Some(r) => DataRange {
            alpha: r.alpha.0,
            beta: r.beta.0,
            mach: r.mach.0,
            alpha_extrapolation: 0.0,
        },
        None => DataRange {
            alpha: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
            beta: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
            mach: [0.0, 10.0],
            alpha_extrapolation: 0.0,
        },
    };
    let parameter_values: Vec<(&str, f64)> = parameters
        .iter()
        .filter(|(n, _, _)| graph.input(n).is_ok())
        .map(|(n, x, _)| (n.as_str(), *x))
        .collect();
    let mut lines = vec![
        "aerodynamics and propulsion: DAVE-ML components (forces and moments about the CG)"
            .to_string(),
    ];
    for c in &components {
        lines.push(format!("  {}: {}", c.name, c.model.provenance()));
    }
    for h in &held {
        lines.push(format!("  input held at its initial value: {h}"));
    }
    for (s, rate) in states.iter().zip(&rates) {
        lines.push(format!(
            "  internal state {} ({}), the integral of {rate}, from {}",
            s.name, s.unit, s.initial
        ));
    }
    let aero = GraphAerodynamics::with_states(
        graph,
        GraphOutputs::BodyLoads,
        &parameter_values,
        data_range,
        Some(&controls),
        &states,
    )
    .map_err(|e| Failure::Span(whole.clone(), e.to_string()))?
    .described(
        lines,
        parameters
            .iter()
            .map(|(n, _, d)| (n.clone(), d.clone()))
            .collect(),
    );
    let reference = reference_condition(Some(&raw.reference), raw.reference.speed.0)?;
    Ok(Aircraft {
        name: raw.name.0.clone(),
        source: raw.source.0.clone(),
        description: raw.description.0.clone(),
        mass,
        geometry,
        aerodynamics: Aerodynamics::Graph(aero),
        propulsion: Propulsion::None,
        controls,
        environment: Environment::default(),
        reference,
        class: aircraft_class(raw.handling.as_ref())?,
        adjustment: Default::default(),
    })
}

/// The graph input that holds a component's integrated state.
fn state_input(component: &str, var: &str) -> String {
    format!("{component}.{var}.state")
}

/// The internal state of a component's variable `var` whose time derivative is the
/// variable `derivative`, and the factor that takes the derivative's value to the state's
/// unit per second: the state is kept in the variable's own unit (`deg` and `deg_s`, or
/// `ft` and `ft_s`, whose factor is 1).
fn state_of(
    var: &Spanned<String>,
    derivative: &Spanned<String>,
    mapping: &[(Spanned<String>, Spanned<RawInput>)],
    c: &Component,
) -> Result<(GraphState, f64), Failure> {
    let model = &c.model;
    let Some(v) = model.variable(var.get_ref()) else {
        return Err(no_variable(var, model));
    };
    if !v.is_input {
        return Err(at(
            var,
            format!(
                "'{}' is not an input of {}: a state is one",
                v.id, model.file
            ),
        ));
    }
    if mapping.iter().any(|(k, _)| k.get_ref() == var.get_ref()) {
        return Err(at(
            var,
            format!(
                "{} is mapped to an input too: a state takes its value from its rate",
                v.id
            ),
        ));
    }
    let Some(d) = model.variable(derivative.get_ref()) else {
        return Err(no_variable(derivative, model));
    };
    let unit = |v: &crate::daveml::Variable, place: &Spanned<String>| {
        units::parse(&v.units).map_err(|e| at(place, format!("{}: {e}", v.id)))
    };
    let (x, dx) = (unit(v, var)?, unit(d, derivative)?);
    let mut per_second = x.dimension;
    per_second[2] -= 1;
    if dx.dimension != per_second {
        return Err(at(
            derivative,
            format!(
                "{} is in {}, which is not a rate of {}'s {} (per second)",
                d.id, d.units, v.id, v.units
            ),
        ));
    }
    let state = GraphState {
        name: format!("{}.{}", c.name, v.id),
        input: state_input(&c.name, &v.id),
        unit: v.units.clone(),
        initial: v.initial.unwrap_or(0.0),
        derivative: format!("{}.{}.rate", c.name, v.id),
        steady: None,
    };
    Ok((state, dx.factor / x.factor))
}

/// The expression of a scaled input: the quantity in `unit`, times `scale`.
fn scaled_expr(
    s: &RawScaled,
    controls: &ControlSet,
    parameters: &[(String, f64, String)],
) -> Result<(Expr, Vec<String>), String> {
    if !s.scale.is_finite() {
        return Err(format!("scale {} is not a finite number", s.scale));
    }
    let (dimension, expr, reads) = quantity(&s.quantity, controls, parameters)?;
    let unit = units::parse(&s.unit).map_err(|e| e.to_string())?;
    if unit.dimension != dimension {
        return Err(format!(
            "{} is not a unit of {} ({})",
            s.unit,
            s.quantity,
            units::si_name(dimension)
        ));
    }
    Ok((expr * Expr::Const(s.scale / unit.factor), reads))
}

/// A flight quantity, control or parameter: its dimension, its SI expression and the
/// graph inputs it reads.
fn quantity(
    source: &str,
    controls: &ControlSet,
    parameters: &[(String, f64, String)],
) -> Result<(Dimension, Expr, Vec<String>), String> {
    if let Some((d, e)) = flight_quantity(source) {
        let reads = standard_inputs(source)
            .into_iter()
            .map(str::to_string)
            .collect();
        Ok((d, e, reads))
    } else if let Ok(def) = controls.get(source) {
        let d = match def.unit {
            ControlUnit::Angle => units::ANGLE,
            ControlUnit::Fraction => units::NUMBER,
            ControlUnit::Length => units::LENGTH,
            ControlUnit::Speed => units::SPEED,
        };
        Ok((d, Expr::var(source), vec![source.to_string()]))
    } else if parameters.iter().any(|(p, _, _)| p == source) {
        Ok((units::NUMBER, Expr::var(source), vec![source.to_string()]))
    } else {
        Err(format!(
            "'{source}' is neither a flight quantity, a control, a parameter nor COMPONENT.varID"
        ))
    }
}

/// The expression a component input takes from `source` (a flight quantity, a control,
/// a parameter, or `component.varID`), in the input variable's units, and the graph
/// inputs it reads.
fn source_expr(
    source: &str,
    v: &crate::daveml::Variable,
    components: &[Component],
    controls: &ControlSet,
    parameters: &[(String, f64, String)],
) -> Result<(Expr, Vec<String>), String> {
    if let Some((component, id)) = source.split_once('.') {
        let c = components
            .iter()
            .find(|c| c.name == component)
            .ok_or_else(|| format!("no component is named '{component}'"))?;
        let w = c
            .model
            .variable(id)
            .ok_or_else(|| format!("{} has no variable with varID '{id}'", c.model.file))?;
        let expr = Expr::var(&format!("{component}.{id}"));
        if w.units == v.units {
            return Ok((expr, Vec::new()));
        }
        let from = units::parse(&w.units).map_err(|e| format!("{id}: {e}"))?;
        let to = units::parse(&v.units).map_err(|e| format!("{}: {e}", v.id))?;
        if from.dimension != to.dimension {
            return Err(format!(
                "{source} is in {} and {} in {}: not the same kind of quantity",
                w.units, v.id, v.units
            ));
        }
        return Ok((expr * Expr::Const(from.factor / to.factor), Vec::new()));
    }
    let (dimension, expr, reads) = quantity(source, controls, parameters)?;
    let to = units::parse(&v.units).map_err(|e| format!("{}: {e}", v.id))?;
    if to.dimension != dimension {
        return Err(format!(
            "{} is in {}, which is not a unit of {source} ({})",
            v.id,
            v.units,
            units::si_name(dimension)
        ));
    }
    Ok((expr * Expr::Const(1.0 / to.factor), reads))
}
