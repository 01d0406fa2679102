//! Aerodynamics as a function graph (`graph`, `aircraft::graph`): the Stevens & Lewis
//! F-16 built as a graph on the same tables reproduces the built-in F-16 to rounding,
//! its dual-number derivatives too, and the book's check case (Table 3.5-2); the
//! `alpha_dot` part of a graph's loads against a hand calculation.

use num_dual::Dual64;
use sixdof::aircraft::builtin::{self, F16Options};
use sixdof::aircraft::graph::{GraphAerodynamics, GraphAerodynamicsError, GraphOutputs};
use sixdof::aircraft::{Aerodynamics, DataRange, F16Aerodynamics, FlightState, ForceModel, Loads};
use sixdof::atmosphere::Atmosphere;
use sixdof::eom::state_derivative;
use sixdof::graph::{Expr, GraphBuilder};
use sixdof::sweep::{build_aircraft, Variable};
use sixdof::units::DEGREE;
use sixdof::{Aircraft, Controls, Scalar};

use super::f16::{book_derivatives, check_case, controls_from_book, state_from_air_data};

/// The nine variables the F-16's aerodynamics depend on: alpha, beta (rad), airspeed
/// (m/s), p, q, r (rad/s), elevator, aileron, rudder (rad).
type Point = [f64; 9];

/// The flight state and controls of a point at 3000 m in a fixed atmosphere (density
/// 0.909 kg/m^3, speed of sound 328.6 m/s; any values do, both models see the same).
fn condition<T: Scalar>(z: [T; 9]) -> (FlightState<T>, Controls<T>) {
    let [alpha, beta, airspeed, p, q, r, elevator, aileron, rudder] = z;
    let density = T::cst(0.909);
    let flight = FlightState {
        airspeed,
        alpha,
        beta,
        omega: [p, q, r],
        altitude: T::cst(3000.0),
        density,
        speed_of_sound: T::cst(328.6),
        dynamic_pressure: density * airspeed * airspeed * 0.5,
        attitude: [T::zero(); 3],
        place: sixdof::aircraft::Place::zero(),
    };
    let controls = Controls::new(elevator, aileron, rudder, T::cst(0.5));
    (flight, controls)
}

fn loads<T: Scalar>(model: &impl ForceModel, aircraft: &Aircraft, z: [T; 9]) -> Loads<T> {
    let (flight, controls) = condition(z);
    model.loads(&aircraft.geometry, &flight, &controls, &[])
}

fn six<T: Copy>(l: &Loads<T>) -> [T; 6] {
    let ([x, y, z], [l, m, n]) = (l.force, l.moment);
    [x, y, z, l, m, n]
}

/// A grid through the tables' cells, on their breakpoints (interior and end) and past
/// their ends, at both signs of sideslip and of every control, with and without rates.
fn grid() -> Vec<Point> {
    let alphas = [-12.0, -10.0, -3.7, 0.0, 7.3, 15.0, 32.5, 45.0, 48.0];
    let betas = [-33.0, -30.0, -7.5, -2.0, 0.0, 4.2, 30.0];
    let speeds = [80.0, 160.0, 310.0];
    let rates = [[0.0; 3], [0.7, -0.8, 0.9], [-0.3, 0.25, -0.1]];
    let surfaces = [
        [0.0; 3],
        [20.0, -15.0, -20.0],
        [-25.0, 21.5, 30.0],
        [-3.1, 2.3, -4.4],
    ];
    let mut points = Vec::new();
    for a in alphas {
        for b in betas {
            for v in speeds {
                for [p, q, r] in rates {
                    for [de, da, dr] in surfaces {
                        points.push([
                            a * DEGREE,
                            b * DEGREE,
                            v,
                            p,
                            q,
                            r,
                            de * DEGREE,
                            da * DEGREE,
                            dr * DEGREE,
                        ]);
                    }
                }
            }
        }
    }
    points
}

/// Relative difference, exact zeros required to match exactly.
fn relative(ours: f64, reference: f64) -> f64 {
    if ours == reference {
        0.0
    } else {
        (ours - reference).abs() / reference.abs()
    }
}

fn f16_aircraft(xcg: f64) -> (Aircraft, F16Aerodynamics) {
    let aircraft = builtin::f16(&F16Options {
        xcg,
        atmosphere: Atmosphere::StevensLewis,
    });
    let Aerodynamics::F16(a) = &aircraft.aerodynamics else {
        panic!("the f16 has table aerodynamics");
    };
    let a = a.clone();
    (aircraft, a)
}

#[test]
fn the_f16_as_a_graph_gives_the_builtin_loads_to_rounding() {
    let mut worst: f64 = 0.0;
    for xcg in [0.3, 0.35, 0.4] {
        let (aircraft, builtin) = f16_aircraft(xcg);
        let graph = builtin.graph();
        // Small enough to be evaluated on the stack (no allocation per evaluation).
        let g = graph.graph();
        println!("{} values, {} table cells", g.value_count(), g.cell_count());
        assert!(g.value_count() <= 256 && g.cell_count() <= 256);
        for z in grid() {
            let (ours, reference) = (loads(&graph, &aircraft, z), loads(&builtin, &aircraft, z));
            for (k, (o, r)) in six(&ours).into_iter().zip(six(&reference)).enumerate() {
                let e = relative(o, r);
                assert!(e <= 1e-12, "xcg {xcg}, load {k} at {z:?}: {o} vs {r}");
                worst = worst.max(e);
            }
            assert_eq!(ours.force_per_alpha_dot, [0.0; 3]);
            assert_eq!(ours.moment_per_alpha_dot, [0.0; 3]);
        }
    }
    println!("largest relative difference {worst:.1e}");
}

#[test]
fn the_f16_graphs_dual_number_derivatives_are_the_builtins() {
    let (aircraft, builtin) = f16_aircraft(0.4);
    let graph = builtin.graph();
    let mut worst: f64 = 0.0;
    // Every ninth point of the grid (a few hundred), each of the nine directions.
    for z in grid().into_iter().step_by(9) {
        for k in 0..9 {
            let dual = std::array::from_fn(|i| Dual64::new(z[i], if i == k { 1.0 } else { 0.0 }));
            let (ours, reference) = (
                loads(&graph, &aircraft, dual),
                loads(&builtin, &aircraft, dual),
            );
            for (o, r) in six(&ours).into_iter().zip(six(&reference)) {
                let e = relative(o.eps, r.eps);
                assert!(e <= 1e-12, "d/dz{k} at {z:?}: {} vs {}", o.eps, r.eps);
                assert!(relative(o.re, r.re) <= 1e-12, "{} vs {}", o.re, r.re);
                worst = worst.max(e);
            }
        }
    }
    println!("largest relative difference of derivatives {worst:.1e}");
}

#[test]
fn the_books_check_case_holds_with_the_graph_aerodynamics() {
    use check_case::*;
    let (mut aircraft, builtin) = f16_aircraft(0.4);
    aircraft.aerodynamics = Aerodynamics::Graph(builtin.graph());
    let x = state_from_air_data(AIR, ATTITUDE, RATES, POSITION, POWER);
    let xd = state_derivative(&aircraft, &x, &controls_from_book(CONTROLS));
    let ours = book_derivatives(&x, &xd);
    for ((name, published), ours) in DERIVATIVES.iter().zip(ours) {
        // As in the built-in's test: p', q', r' differ by the book's rounded inertia
        // constants (shared README).
        let tolerance = if ["p'", "q'", "r'"].contains(name) {
            5e-4
        } else {
            1e-6
        };
        let error = (ours - published).abs() / published.abs();
        println!("{name:7} published {published:>12} ours {ours:>16.9} relative error {error:.2e}");
        assert!(error <= tolerance, "{name}: {ours} vs {published}");
    }
}

#[test]
fn sweeping_the_cg_moves_the_graphs_parameter() {
    let (mut aircraft, builtin) = f16_aircraft(0.35);
    aircraft.aerodynamics = Aerodynamics::Graph(builtin.graph());
    let moved = build_aircraft(&aircraft, &[(Variable::Xcg, 0.25)]).unwrap();
    let Aerodynamics::Graph(g) = &moved.aerodynamics else {
        panic!("still a graph");
    };
    assert_eq!(g.parameters().collect::<Vec<_>>(), [("xcg", 0.25)]);
    let (_, reference) = f16_aircraft(0.25);
    let z = [0.2, 0.05, 150.0, 0.1, 0.2, -0.1, -0.05, 0.02, 0.03];
    assert_eq!(
        six(&loads(g, &moved, z)),
        six(&loads(&reference, &moved, z))
    );
}

/// Body loads `Z = -2 qbar alpha_dot`, `M = 3 alpha_dot + 100 q`, `X = 10 alpha`, and
/// `Y = L = N = 0`: the `alpha_dot` parts by hand.
fn alpha_dot_graph(z: Expr) -> GraphBuilder {
    let v = Expr::var;
    let mut g = GraphBuilder::new();
    g.input("alpha")
        .input("alpha_dot")
        .input("qbar")
        .input("q")
        .define("X", v("alpha") * 10.0.into())
        .define("Y", 0.0.into())
        .define("Z", z)
        .define("L", 0.0.into())
        .define("M", v("alpha_dot") * 3.0.into() + v("q") * 100.0.into())
        .define("N", 0.0.into());
    g
}

fn range() -> DataRange {
    DataRange {
        alpha: [-0.2, 0.3],
        beta: [-0.3, 0.3],
        mach: [0.0, 0.9],
        alpha_extrapolation: 0.0,
    }
}

#[test]
fn alpha_dot_enters_the_loads_through_its_own_part() {
    let v = Expr::var;
    let graph = alpha_dot_graph(-(v("qbar") * v("alpha_dot") * 2.0.into()))
        .compile()
        .unwrap();
    let model = GraphAerodynamics::new(graph, GraphOutputs::BodyLoads, &[], range()).unwrap();
    let (aircraft, _) = f16_aircraft(0.35);
    let z = [0.1, 0.0, 100.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.0];
    let l = loads(&model, &aircraft, z);
    let qbar = 0.909 * 100.0 * 100.0 * 0.5;
    assert_eq!(l.force, [1.0, 0.0, 0.0]);
    assert_eq!(l.moment, [0.0, 20.0, 0.0]);
    assert_eq!(l.force_per_alpha_dot, [0.0, 0.0, -2.0 * qbar]);
    assert_eq!(l.moment_per_alpha_dot, [0.0, 3.0, 0.0]);
    // The alpha_dot part carries its derivative: d(-2 qbar)/dV = -2 rho V.
    let mut dual = z.map(Dual64::from);
    dual[2] = Dual64::new(100.0, 1.0);
    let l = loads(&model, &aircraft, dual);
    assert!((l.force_per_alpha_dot[2].eps + 2.0 * 0.909 * 100.0).abs() < 1e-12);
}

#[test]
fn a_graph_that_cannot_be_a_force_model_is_refused_by_name() {
    let v = Expr::var;
    let new = |g: &GraphBuilder, parameters: &[(&str, f64)]| {
        GraphAerodynamics::new(
            g.compile().unwrap(),
            GraphOutputs::BodyLoads,
            parameters,
            range(),
        )
        .unwrap_err()
        .to_string()
    };
    let squared = alpha_dot_graph(v("alpha_dot") * v("alpha_dot"));
    assert_eq!(
        new(&squared, &[]),
        "output 'Z' is not affine in alpha_dot (it may enter only through sums, products with \
         factors free of it, and quotients by terms free of it)"
    );
    let mut gear = alpha_dot_graph(v("gear") * 5.0.into());
    gear.input("gear");
    assert!(new(&gear, &[]).starts_with(
        "input 'gear' is neither a flight variable, a control, the geometry nor a parameter"
    ));
    assert_eq!(
        new(&gear, &[("gear", 1.0), ("flap", 0.0)]),
        "parameter 'flap': the graph has no such input"
    );
    assert_eq!(
        new(&gear, &[("gear", f64::NAN)]),
        "parameter 'gear': NaN is not a finite number"
    );
    assert_eq!(
        new(&gear, &[("alpha", 1.0)]),
        "parameter 'alpha': is a standard input, not a parameter"
    );
    let ok = GraphAerodynamics::new(
        gear.compile().unwrap(),
        GraphOutputs::BodyLoads,
        &[("gear", 1.0)],
        range(),
    );
    let mut ok = ok.unwrap();
    assert!(matches!(
        ok.set_parameter("flap", 1.0),
        Err(GraphAerodynamicsError::Parameter { .. })
    ));
    ok.set_parameter("gear", 0.5).unwrap();
    assert_eq!(ok.parameters().collect::<Vec<_>>(), [("gear", 0.5)]);
    let coefficients = GraphAerodynamics::new(
        squared.compile().unwrap(),
        GraphOutputs::BodyCoefficients,
        &[],
        range(),
    )
    .unwrap_err();
    assert_eq!(coefficients.to_string(), "the graph has no output 'CX'");
}
