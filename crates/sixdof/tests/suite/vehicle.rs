//! The open vehicle: further controls declared in a file, force models written outside
//! the crate, and internal states each trimmed to their own steady value.

use sixdof::aircraft::{
    builtin, file, Aircraft, CustomModel, FlightState, ForceModel, Geometry, InternalState, Loads,
    Propulsion,
};
use sixdof::eom::state_derivative;
use sixdof::linearize::{full_model, Axes};
use sixdof::simulate::{simulate, Input, Method, Options};
use sixdof::state::MAX_STATES;
use sixdof::trim::{trim, Condition, TrimSpec};
use sixdof::units::DEGREE;
use sixdof::{Controls, Scalar, State};

/// The Navion with flaps of the aircraft files' documentation.
fn navion_with_flaps() -> Aircraft {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/examples/navion-flaps.toml"
    );
    file::load(std::path::Path::new(path)).unwrap()
}

fn level(aircraft: &Aircraft) -> TrimSpec {
    TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    }
}

#[test]
fn a_further_control_has_its_own_column_of_b() {
    let a = navion_with_flaps();
    assert_eq!(
        a.controls.names(),
        ["elevator", "aileron", "rudder", "throttle", "flaps"]
    );
    let point = trim(&a, &level(&a)).unwrap();
    let full = full_model(&a, &point, Axes::Stability);
    assert_eq!(full.inputs.last().map(String::as_str), Some("flaps"));
    assert_eq!(full.input_units.last().map(String::as_str), Some("rad"));
    let column = full.inputs.len() - 1;
    let row = |s: &str| full.state_index(s).unwrap();
    // In the stability axes of the trim, lift is -Z and drag -X; the flaps add
    // C_L_df = 0.9, C_D_df = 0.08 and C_m_df = -0.15 per rad (the file).
    // The pitching moment also feels the flaps through alpha' = w'/V, by C_m_alpha_dot
    // = -4.36 per unit alpha' c/2V (C_L_alpha_dot is zero, so w' has no such term).
    let qs = point.outputs.dynamic_pressure * a.geometry.wing_area;
    let (m, v, c) = (a.mass.mass, point.outputs.airspeed, a.geometry.chord);
    let w_dot = -qs * 0.9 / m;
    let q_dot = qs * c * (-0.15 + -4.36 * c / (2.0 * v) * w_dot / v) / a.mass.iyy;
    let cases = [("w", w_dot), ("u", -qs * 0.08 / m), ("q", q_dot)];
    for (state, expected) in cases {
        let b = full.b[(row(state), column)];
        assert!(
            (b - expected).abs() <= 1e-12 * expected.abs(),
            "{state}: {b} vs {expected}"
        );
    }
    // The lateral rows do not see the flaps.
    for state in ["v", "p", "r"] {
        assert_eq!(full.b[(row(state), column)], 0.0, "{state}");
    }
}

#[test]
fn trim_holds_a_further_control_where_it_is_set() {
    let mut a = navion_with_flaps();
    let clean = trim(&a, &level(&a)).unwrap();
    a.set("flaps", 20.0 * DEGREE).unwrap();
    let p = trim(&a, &level(&a)).unwrap();
    let flaps = p.controls.other[0];
    assert_eq!(flaps, 20.0 * DEGREE);
    // The balance the trim must meet, by hand from the file's derivatives (stability
    // axes of the reference, q = 0, thrust along body x through the CG):
    // C_m = -0.683 alpha - 0.923 de - 0.15 df = 0, and lift plus the thrust's share
    // balance the weight, L + T sin(alpha) = W.
    let (alpha, de) = (p.outputs.alpha, p.controls.elevator);
    let c_m = -0.683 * alpha - 0.923 * de - 0.15 * flaps;
    assert!(c_m.abs() < 1e-12, "C_m {c_m}");
    let qs = p.outputs.dynamic_pressure * a.geometry.wing_area;
    let lift = qs * (0.41 + 4.44 * alpha + 0.355 * de + 0.9 * flaps);
    let thrust = p.controls.throttle * 2279.7;
    let balance = lift + thrust * alpha.sin() - a.weight();
    assert!(balance.abs() < 1e-9 * a.weight(), "{balance} N");
    // More lift from the flaps at the same speed: a lower alpha, more drag, more throttle.
    assert!(alpha < clean.outputs.alpha - 3.5 * DEGREE);
    assert!(p.controls.throttle > clean.controls.throttle);
    // A setting outside the travel, on a solved control, or of no such control is refused.
    assert!(a.set("flaps", 50.0 * DEGREE).is_err());
    assert!(a.set("elevator", 0.0).is_err());
    assert!(a.set("slats", 0.0).is_err());
}

#[test]
fn an_input_on_a_further_control_moves_it_and_the_aircraft() {
    let a = navion_with_flaps();
    let point = trim(&a, &level(&a)).unwrap();
    let input = Input::parse_for("flaps:step:10deg:1s", &a.controls).unwrap();
    assert!("flaps:step:10deg:1s".parse::<Input>().is_err());
    let options = Options {
        duration: 2.0,
        dt: 0.01,
        method: Method::Rk4,
        inputs: vec![input],
    };
    let history = simulate(&a, &point.state, &point.controls, &options).unwrap();
    let at = |t: f64| &history.samples[(t / 0.01).round() as usize];
    assert_eq!(at(0.5).controls.other[0], 0.0);
    assert!((at(1.5).controls.other[0] - 10.0 * DEGREE).abs() < 1e-15);
    // The step in lift pulls the aircraft up at once: load factor above one.
    assert!((at(0.5).outputs.load_factor - 1.0).abs() < 1e-9);
    assert!(at(1.02).outputs.load_factor > 1.05);
}

/// A user's engine with two internal states: the spool `n` follows the throttle with
/// time constant `TAU_SPOOL` (steady at the throttle, which the model says), and a
/// filtered angle of attack `alpha_f` follows alpha with `TAU_FILTER` (steady at alpha,
/// which the model leaves to trim). Thrust `n T_max` along body x; a pitching moment
/// `K (alpha - alpha_f)`, zero in steady flight, makes the filter matter in the dynamics.
#[derive(Debug)]
struct SpoolAndFilter;

const T_MAX: f64 = 2279.7;
const TAU_SPOOL: f64 = 1.5;
const TAU_FILTER: f64 = 0.4;
const K: f64 = -800.0;

impl ForceModel for SpoolAndFilter {
    fn internal_states(&self) -> &[InternalState] {
        static STATES: [InternalState; 2] = [
            InternalState::new("spool", "1", 0.0),
            InternalState::new("alpha_filtered", "rad", 0.0),
        ];
        &STATES
    }

    fn loads<T: Scalar>(
        &self,
        _geometry: &Geometry,
        flight: &FlightState<T>,
        _controls: &Controls<T>,
        internal: &[T],
    ) -> Loads<T> {
        Loads {
            force: [internal[0] * T_MAX, T::zero(), T::zero()],
            moment: [T::zero(), (flight.alpha - internal[1]) * K, T::zero()],
            ..Loads::zero()
        }
    }

    fn internal_derivatives<T: Scalar>(
        &self,
        _geometry: &Geometry,
        flight: &FlightState<T>,
        controls: &Controls<T>,
        internal: &[T],
        out: &mut [T],
    ) {
        out[0] = (controls.throttle - internal[0]) / TAU_SPOOL;
        out[1] = (flight.alpha - internal[1]) / TAU_FILTER;
    }

    fn internal_equilibrium<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        controls: &Controls<T>,
        out: &mut [T],
    ) -> bool {
        // Only the spool's steady value is the model's to give; the trim finds the filter's.
        out[0] = controls.throttle;
        false
    }
}

/// The Navion's aerodynamics with the user's engine.
fn navion_with_spool() -> Aircraft {
    Aircraft {
        propulsion: Propulsion::Custom(CustomModel::generic(SpoolAndFilter)),
        ..builtin::get("navion").unwrap()
    }
}

#[test]
fn two_internal_states_trim_each_to_its_own_steady_value() {
    let a = navion_with_spool();
    assert_eq!(
        a.internal_states(),
        [("spool", "1"), ("alpha_filtered", "rad")]
    );
    let spec = TrimSpec {
        condition: Condition::WingsLevel {
            gamma: 3.0 * DEGREE,
        },
        ..level(&a)
    };
    let p = trim(&a, &spec).unwrap();
    let [spool, filtered] = [p.state.internal[0], p.state.internal[1]];
    assert!((spool - p.controls.throttle).abs() < 1e-12, "{spool}");
    assert!((filtered - p.outputs.alpha).abs() < 1e-12, "{filtered}");
    // Two different values: one shared unknown could not hold both.
    assert!((spool - filtered).abs() > 0.1);
    // The same thrust as the built-in Navion's engine gives at the reference: the same trim.
    let builtin = trim(&builtin::get("navion").unwrap(), &spec).unwrap();
    assert!((p.controls.throttle - builtin.controls.throttle).abs() < 1e-9);
    assert!((p.outputs.alpha - builtin.outputs.alpha).abs() < 1e-9);
    // A state's rate: d(spool)/dt at the trim is zero.
    let rates = state_derivative(&a, &p.state, &p.controls);
    assert!(rates.internal[0].abs() < 1e-12 && rates.internal[1].abs() < 1e-12);
}

/// `x' = f(x, u)` of the full model's columns: every state, then the four controls.
fn rhs(a: &Aircraft, x: &[f64; MAX_STATES], u: &[f64; 4]) -> [f64; MAX_STATES] {
    state_derivative(a, &State::from_array(x), &Controls::from_array(u)).to_array()
}

#[test]
fn a_user_model_linearizes_exactly_through_the_object_safe_path() {
    let a = navion_with_spool();
    let p = trim(&a, &level(&a)).unwrap();
    let full = full_model(&a, &p, Axes::Body);
    let n = a.state_count();
    assert_eq!(n, 14);
    assert_eq!(full.states[12..], ["spool", "alpha_filtered"]);
    let (x0, u0) = (p.state.to_array(), p.controls.to_array());
    let mut worst = 0.0f64;
    for j in 0..n + 4 {
        let h = 1e-6 * if j < n { x0[j] } else { u0[j - n] }.abs().max(1.0);
        let shifted = |s: f64| {
            let (mut x, mut u) = (x0, u0);
            if j < n {
                x[j] += s * h;
            } else {
                u[j - n] += s * h;
            }
            rhs(&a, &x, &u)
        };
        let (plus, minus) = (shifted(1.0), shifted(-1.0));
        for i in 0..n {
            let central = (plus[i] - minus[i]) / (2.0 * h);
            let exact = if j < n {
                full.a[(i, j)]
            } else {
                full.b[(i, j - n)]
            };
            let scale = (0..n).fold(1e-6f64, |m, k| m.max(full.a[(i, k)].abs()));
            worst = worst.max((exact - central).abs() / scale);
        }
    }
    assert!(worst < 1e-6, "worst relative difference {worst:e}");
    // The model's own entries, by hand: d spool'/d throttle = 1/tau, d spool'/d spool =
    // -1/tau, d alpha_f'/d alpha_f = -1/tau_f.
    let (spool, filtered) = (12, 13);
    let throttle = full.inputs.iter().position(|i| i == "throttle").unwrap();
    assert!((full.b[(spool, throttle)] - 1.0 / TAU_SPOOL).abs() < 1e-12);
    assert!((full.a[(spool, spool)] + 1.0 / TAU_SPOOL).abs() < 1e-12);
    assert!((full.a[(filtered, filtered)] + 1.0 / TAU_FILTER).abs() < 1e-12);
}

#[test]
fn a_function_graph_reads_a_further_control_by_name() {
    use sixdof::aircraft::graph::{GraphAerodynamics, GraphOutputs};
    use sixdof::aircraft::{Aerodynamics, DataRange};
    use sixdof::graph::{Expr, GraphBuilder};
    let v = Expr::var;
    let mut g = GraphBuilder::new();
    g.input("alpha")
        .input("flaps")
        .define("CX", 0.0.into())
        .define("CY", 0.0.into())
        .define("CZ", -(v("alpha") * 4.44.into() + v("flaps") * 0.9.into()))
        .define("Cl", 0.0.into())
        .define("Cm", v("flaps") * (-0.15).into())
        .define("Cn", 0.0.into());
    let range = DataRange {
        alpha: [-0.2, 0.3],
        beta: [-0.3, 0.3],
        mach: [0.0, 0.9],
        alpha_extrapolation: 0.0,
    };
    let navion = navion_with_flaps();
    let graph = || g.compile().unwrap();
    // Without the aircraft's controls, `flaps` is no input the model knows.
    assert!(GraphAerodynamics::new(graph(), GraphOutputs::BodyCoefficients, &[], range).is_err());
    let model = GraphAerodynamics::with_controls(
        graph(),
        GraphOutputs::BodyCoefficients,
        &[],
        range,
        Some(&navion.controls),
    )
    .unwrap();
    let flight = sixdof::eom::flight_state(&navion, &[50.0, 0.0, 0.0], &[0.0; 3], 0.0, &[0.0; 3]);
    let mut controls = Controls::new(0.0, 0.0, 0.0, 0.5);
    controls.other[0] = 0.2;
    let loads = Aerodynamics::Graph(model).loads(&navion.geometry, &flight, &controls, &[]);
    let qs = flight.dynamic_pressure * navion.geometry.wing_area;
    assert!((loads.force[2] - qs * -0.9 * 0.2).abs() < 1e-9 * qs);
    let qsc = qs * navion.geometry.chord;
    assert!((loads.moment[1] - qsc * -0.15 * 0.2).abs() < 1e-9 * qsc);
}

/// A model declaring more internal states than a state has room for.
#[derive(Debug)]
struct TooManyStates;

impl ForceModel for TooManyStates {
    fn internal_states(&self) -> &[InternalState] {
        const N: usize = sixdof::state::MAX_INTERNAL_STATES + 1;
        static STATES: [InternalState; N] = [const { InternalState::new("x", "1", 0.0) }; N];
        &STATES
    }

    fn loads<T: Scalar>(
        &self,
        _geometry: &Geometry,
        _flight: &FlightState<T>,
        _controls: &Controls<T>,
        _internal: &[T],
    ) -> Loads<T> {
        Loads::zero()
    }
}

#[test]
fn more_internal_states_than_there_is_room_for_are_refused_not_a_panic() {
    let a = Aircraft {
        propulsion: Propulsion::Custom(CustomModel::generic(TooManyStates)),
        ..builtin::get("navion").unwrap()
    };
    let message = trim(&a, &level(&a)).unwrap_err().to_string();
    let max = sixdof::state::MAX_INTERNAL_STATES;
    assert!(
        message.contains(&format!("{} internal states; at most {max}", max + 1)),
        "{message}"
    );
    let x = State {
        u: 50.0,
        altitude: 1000.0,
        ..State::zero()
    };
    let options = Options {
        duration: 1.0,
        dt: 0.01,
        method: Method::Rk4,
        inputs: vec![],
    };
    let error = simulate(&a, &x, &Controls::zero(), &options).unwrap_err();
    assert!(
        error.to_string().contains(&format!("at most {max}")),
        "{error}"
    );
}

#[test]
fn a_further_control_in_the_lateral_tables_rolls_the_aircraft() {
    // The Navion with a spoiler that rolls it, C_l,spoiler = -0.05 per unit, in the
    // stability axes of the current alpha (the file's lateral axes).
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/navion.toml"
    ))
    .unwrap()
    .replace(
        "[controls]\n",
        "[controls]\nspoiler = { limits = [0.0, 1.0], unit = \"1\" }\n",
    )
    .replace(
        "roll  = { beta = -0.074,",
        "roll  = { spoiler = -0.05, beta = -0.074,",
    );
    let a = file::parse(&text, "navion-spoiler.toml").unwrap();
    let p = trim(&a, &level(&a)).unwrap();
    let full = full_model(&a, &p, Axes::Body);
    let column = full.inputs.iter().position(|i| i == "spoiler").unwrap();
    assert_eq!(full.input_units[column], "1");
    // Body axes, Ixz = 0: p' = L_b / Ixx, r' = N_b / Izz, with the stability-axis rolling
    // moment L_s turned by the trim alpha: L_b = L_s cos(alpha), N_b = L_s sin(alpha).
    let l_s = p.outputs.dynamic_pressure * a.geometry.wing_area * a.geometry.span * -0.05;
    let alpha = p.outputs.alpha;
    let row = |s: &str| full.state_index(s).unwrap();
    let expected_p = l_s * alpha.cos() / a.mass.ixx;
    let expected_r = l_s * alpha.sin() / a.mass.izz;
    let (bp, br) = (full.b[(row("p"), column)], full.b[(row("r"), column)]);
    assert!(
        (bp - expected_p).abs() < 1e-12 * expected_p.abs(),
        "{bp} vs {expected_p}"
    );
    assert!(
        (br - expected_r).abs() < 1e-9 * expected_p.abs(),
        "{br} vs {expected_r}"
    );
    // A further control may not take a coefficient's own key as its name.
    let clash = text.replace("spoiler = {", "alpha = {");
    let message = file::parse(&clash, "clash.toml").unwrap_err().to_string();
    assert!(message.contains("cannot be named 'alpha'"), "{message}");
}
