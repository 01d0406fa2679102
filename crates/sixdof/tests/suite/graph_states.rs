//! Internal states of a function-graph model: a first-order lag integrated as its graph
//! says, feeding the loads, and the states a graph cannot have refused.

use sixdof::aircraft::graph::{GraphAerodynamics, GraphOutputs, GraphState};
use sixdof::aircraft::{Aerodynamics, DataRange};
use sixdof::graph::{Expr, GraphBuilder};
use sixdof::simulate::{pack_in, quaternion_derivative, simulate_in, Method, Options};
use sixdof::world::World;
use sixdof::{Aircraft, Controls, State};

use super::earth::sphere;

/// The sphere with an internal state `x` of its own, `x' = rate` (over the inputs
/// `elevator` and `x`), that feeds a body force `X = force_per x` (N).
fn sphere_with_a_state(
    rate: Expr,
    force_per: f64,
    initial: f64,
) -> Result<Aircraft, sixdof::aircraft::graph::GraphAerodynamicsError> {
    let mut g = GraphBuilder::new();
    g.input("elevator")
        .input("x")
        .define("x_rate", rate)
        .define("X", Expr::var("x") * force_per.into())
        .define("Y", 0.0.into())
        .define("Z", 0.0.into())
        .define("L", 0.0.into())
        .define("M", 0.0.into())
        .define("N", 0.0.into());
    let range = DataRange {
        alpha: [-1.0, 1.0],
        beta: [-1.0, 1.0],
        mach: [0.0, 1.0],
        alpha_extrapolation: 0.0,
    };
    let state = GraphState {
        name: "x".into(),
        input: "x".into(),
        unit: "rad".into(),
        initial,
        derivative: "x_rate".into(),
        steady: None,
    };
    let model = GraphAerodynamics::with_states(
        g.compile().unwrap(),
        GraphOutputs::BodyLoads,
        &[],
        range,
        None,
        &[state],
    )?;
    Ok(Aircraft {
        aerodynamics: Aerodynamics::Graph(model),
        ..sphere()
    })
}

/// A first-order lag, `x' = (elevator - x) / tau`, feeding `X = 100 x`: an actuator.
fn sphere_with_a_lag(
    tau: f64,
) -> Result<Aircraft, sixdof::aircraft::graph::GraphAerodynamicsError> {
    let v = Expr::var;
    sphere_with_a_state((v("elevator") - v("x")) * (1.0 / tau).into(), 100.0, 0.0)
}

#[test]
fn a_graph_state_is_integrated_as_its_derivative_says() {
    // x(t) = e (1 - exp(-t / tau)) for a held elevator e from x(0) = 0, whatever the body
    // does; RK4 at h = tau / 50 is good to about (h/tau)^4 / 120 of e.
    let tau = 0.5;
    let aircraft = sphere_with_a_lag(tau).unwrap();
    assert_eq!(aircraft.internal_count(), 1);
    let controls = Controls {
        elevator: 0.1,
        ..Controls::zero()
    };
    let start = State {
        altitude: 3000.0,
        ..State::zero()
    };
    let options = Options {
        duration: 2.0,
        dt: tau / 50.0,
        method: Method::Rk4,
        inputs: vec![],
    };
    let run = simulate_in(
        &aircraft,
        &World::default(),
        &start,
        &controls,
        &options,
        None,
    )
    .unwrap();
    for s in &run.samples {
        let exact = 0.1 * (1.0 - (-s.time / tau).exp());
        assert!((s.state.internal[0] - exact).abs() < 1e-9, "t {}", s.time);
    }
    // The state reaches the force: u' = X / m = 100 x / m along the level body x axis.
    let last = run.samples.last().unwrap();
    let m = aircraft.mass.mass;
    let y = pack_in(&World::default(), &last.state);
    let dy = quaternion_derivative(&aircraft, &World::default(), last.time, &y, &controls);
    let without = quaternion_derivative(&sphere(), &World::default(), last.time, &y, &controls);
    assert!(((dy[0] - without[0]) * m - 100.0 * last.state.internal[0]).abs() < 1e-9);
    // ... and its rate is the graph's, (e - x) / tau.
    assert!((dy[13] - (0.1 - last.state.internal[0]) / tau).abs() < 1e-12);
}

#[test]
fn a_graph_state_that_cannot_be_one_is_refused() {
    let v = Expr::var;
    let mut g = GraphBuilder::new();
    g.input("alpha_dot")
        .input("x")
        .define("x_rate", v("alpha_dot") - v("x"))
        .define("X", v("x"))
        .define("Y", 0.0.into())
        .define("Z", 0.0.into())
        .define("L", 0.0.into())
        .define("M", 0.0.into())
        .define("N", 0.0.into());
    let graph = g.compile().unwrap();
    let range = DataRange {
        alpha: [-1.0, 1.0],
        beta: [-1.0, 1.0],
        mach: [0.0, 1.0],
        alpha_extrapolation: 0.0,
    };
    let state = |name: &str, derivative: &str| GraphState {
        name: name.into(),
        input: name.into(),
        unit: "1".into(),
        initial: 0.0,
        derivative: derivative.into(),
        steady: None,
    };
    let refuse = |states: &[GraphState]| {
        GraphAerodynamics::with_states(
            graph.clone(),
            GraphOutputs::BodyLoads,
            &[],
            range,
            None,
            states,
        )
        .unwrap_err()
        .to_string()
    };
    assert!(refuse(&[state("x", "x_rate")]).contains("its derivative reads alpha_dot"));
    assert!(refuse(&[state("x", "y_rate")]).contains("'y_rate' is no value of the graph"));
    assert!(
        refuse(&[state("x", "X"), state("y", "X")]).contains("reads 'y', no input of the graph")
    );
    assert!(refuse(&[state("x", "X"), state("x", "X")]).contains("is declared twice"));
}

#[test]
fn an_affine_lag_settles_at_its_command_in_closed_form_and_an_integrator_does_not() {
    let flight =
        sixdof::eom::flight_state(&sphere(), &[50.0, 0.0, 0.0], &[0.0; 3], 1000.0, &[0.0; 3]);
    let controls = Controls {
        elevator: 0.07,
        ..Controls::zero()
    };
    let lag = sphere_with_a_lag(0.5).unwrap();
    let (steady, known) = lag.internal_equilibrium(&flight, &controls, &lag.initial_internal());
    assert!(known[0]);
    assert!((steady[0] - 0.07).abs() < 1e-15);
    // x' = elevator: no steady value (the rate does not depend on x), so trim solves x.
    let aircraft = sphere_with_a_state(Expr::var("elevator"), 1.0, 0.25).unwrap();
    let (held, known) =
        aircraft.internal_equilibrium(&flight, &controls, &aircraft.initial_internal());
    assert!(!known[0]);
    assert_eq!(held[0], 0.25);
}

#[test]
fn an_observed_value_is_read_back_at_a_flight_state() {
    // The lag's state x and the force X = 100 x it gives, observed at x = 0.25: 0.25 and
    // 25 N, whatever the flight; a name the graph lacks is refused.
    let aircraft = sphere_with_a_lag(0.5).unwrap();
    let Aerodynamics::Graph(model) = &aircraft.aerodynamics else {
        unreachable!("built as a graph")
    };
    let mut g = GraphBuilder::new();
    g.input("elevator")
        .input("x")
        .define("x_rate", Expr::var("elevator") - Expr::var("x"))
        .define("X", Expr::var("x") * 100.0.into());
    for out in ["Y", "Z", "L", "M", "N"] {
        g.define(out, 0.0.into());
    }
    let state = GraphState {
        name: "x".into(),
        input: "x".into(),
        unit: "rad".into(),
        initial: 0.0,
        derivative: "x_rate".into(),
        steady: None,
    };
    let observing = |names: &[&str]| {
        GraphAerodynamics::observing(
            g.compile().unwrap(),
            GraphOutputs::BodyLoads,
            &[],
            model.data_range(),
            None,
            std::slice::from_ref(&state),
            names,
        )
    };
    let observed = observing(&["X", "x_rate"]).unwrap();
    let flight =
        sixdof::eom::flight_state(&aircraft, &[50.0, 0.0, 2.0], &[0.0; 3], 1000.0, &[0.0; 3]);
    let controls = Controls {
        elevator: 0.1,
        ..Controls::zero()
    };
    let values = observed.observe(&aircraft.geometry, &flight, &controls, &[0.25]);
    assert_eq!(values, vec![("X", 25.0), ("x_rate", 0.1 - 0.25)]);
    assert!(observing(&["thrust"]).is_err());
}

#[test]
fn one_evaluation_gives_the_loads_and_the_rates_of_two() {
    // The combined evaluation the equations of motion use equals the loads and the rates
    // asked for apart: X = 100 x, x' = (elevator - x) / tau.
    let aircraft = sphere_with_a_lag(0.5).unwrap();
    let flight = sixdof::eom::flight_state(
        &aircraft,
        &[50.0, 1.0, 2.0],
        &[0.1, 0.0, 0.0],
        1000.0,
        &[0.0; 3],
    );
    let controls = Controls {
        elevator: 0.1,
        ..Controls::zero()
    };
    let mut internal = [0.0f64; sixdof::state::MAX_INTERNAL_STATES];
    internal[0] = 0.3;
    let (loads, rates) = aircraft.loads_and_internal_derivatives(&flight, &controls, &internal);
    assert_eq!(
        loads.force,
        aircraft.loads(&flight, &controls, &internal).force
    );
    assert_eq!(loads.force[0], 30.0);
    assert_eq!(
        rates,
        aircraft.internal_derivatives(&flight, &controls, &internal)
    );
    assert!((rates[0] - (0.1 - 0.3) / 0.5).abs() < 1e-15);
}

#[test]
fn one_evaluation_gives_the_loads_rates_and_trim_residuals() {
    // Trim's combined evaluation equals the three asked for apart, for a lag that names
    // its rest: X = 100 x, x' = (elevator - x) / tau, residual elevator - x.
    let lag = sphere_with_a_lag(0.5).unwrap();
    let Aerodynamics::Graph(model) = &lag.aerodynamics else {
        unreachable!("a graph model")
    };
    let state = GraphState {
        name: "x".into(),
        input: "x".into(),
        unit: "rad".into(),
        initial: 0.0,
        derivative: "x_rate".into(),
        steady: Some("elevator".into()),
    };
    let model = GraphAerodynamics::with_states(
        model.graph().clone(),
        GraphOutputs::BodyLoads,
        &[],
        model.data_range(),
        None,
        &[state],
    )
    .unwrap();
    let aircraft = Aircraft {
        aerodynamics: Aerodynamics::Graph(model),
        ..lag
    };
    let flight = sixdof::eom::flight_state(
        &aircraft,
        &[50.0, 1.0, 2.0],
        &[0.1, 0.0, 0.0],
        1000.0,
        &[0.0; 3],
    );
    let controls = Controls {
        elevator: 0.1,
        ..Controls::zero()
    };
    let mut internal = [0.0f64; sixdof::state::MAX_INTERNAL_STATES];
    internal[0] = 0.3;
    let (loads, rates, residuals) =
        aircraft.loads_internal_derivatives_and_residuals(&flight, &controls, &internal);
    assert_eq!(loads.force[0], 30.0);
    assert_eq!(
        loads.force,
        aircraft.loads(&flight, &controls, &internal).force
    );
    assert_eq!(
        rates,
        aircraft.internal_derivatives(&flight, &controls, &internal)
    );
    assert_eq!(
        residuals,
        aircraft.internal_residuals(&flight, &controls, &internal)
    );
    assert!((rates[0] - (0.1 - 0.3) / 0.5).abs() < 1e-15);
    assert!((residuals[0] - (0.1 - 0.3)).abs() < 1e-15);
}
