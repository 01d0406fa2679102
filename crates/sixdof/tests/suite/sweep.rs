//! Sweeps: the same trims as one at a time, continuation, failure reasons at the
//! envelope's edges, and independence from the number of threads.

use sixdof::aircraft::builtin;
use sixdof::sweep::{build_aircraft, linspace, sweep, Axis, SweepSpec, Variable};
use sixdof::trim::{trim, Condition, TrimError, TrimPoint, TrimSpec};

fn level(altitude: f64, airspeed: f64) -> TrimSpec {
    TrimSpec {
        altitude,
        airspeed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    }
}

fn run(name: &str, spec: &SweepSpec) -> sixdof::sweep::SweepResult<TrimPoint> {
    let base = builtin::get(name).unwrap();
    sweep(
        spec,
        |v| build_aircraft(&base, v),
        |_, p| p.clone(),
        |_, _| {},
    )
    .unwrap()
}

#[test]
fn a_sweeps_points_are_the_trims_of_each_point_alone() {
    let navion = builtin::get("navion").unwrap();
    let spec = SweepSpec {
        base: level(0.0, 53.6),
        axes: vec![
            Axis {
                variable: Variable::Altitude,
                values: linspace(0.0, 3000.0, 3),
            },
            Axis {
                variable: Variable::Speed,
                values: linspace(40.0, 70.0, 7),
            },
        ],
    };
    let result = run("navion", &spec);
    assert_eq!(result.points.len(), 21);
    let mut compared = 0;
    for point in &result.points {
        let alone = trim(&navion, &level(point.values[0], point.values[1]));
        match (&point.outcome, alone) {
            (Ok(swept), Ok(alone)) => {
                let (a, b) = (swept.state.to_array(), alone.state.to_array());
                for (x, y) in a.iter().zip(&b) {
                    assert!(
                        (x - y).abs() <= 1e-12 * x.abs().max(1.0),
                        "{:?}: {x} vs {y}",
                        point.values
                    );
                }
                for (x, y) in swept
                    .controls
                    .to_array()
                    .iter()
                    .zip(alone.controls.to_array())
                {
                    assert!((x - y).abs() <= 1e-12, "{:?}: {x} vs {y}", point.values);
                }
                compared += 1;
            }
            (Err(a), Err(b)) => assert_eq!(std::mem::discriminant(a), std::mem::discriminant(&b)),
            (a, b) => panic!(
                "{:?}: swept {:?}, alone {:?}",
                point.values,
                a.is_ok(),
                b.is_ok()
            ),
        }
    }
    assert!(compared >= 10);
}

#[test]
fn continuation_and_a_cold_start_name_the_limit_below_the_stall() {
    // The F-16 at 3000 m below its trim speed: alpha passes the tables' end. Walking down
    // from a trimmable speed converges at 30.6 m/s and names the limit that stops the
    // trim instead of giving up; so does a cold start (on its second weighting of the
    // engine's residual, trim::best_solution).
    let f16 = builtin::get("f16").unwrap();
    let cold = trim(&f16, &level(3000.0, 30.6));
    assert!(
        matches!(&cold, Err(TrimError::Limit { violations, .. }) if violations.iter().any(|v| v.quantity == "alpha")),
        "{cold:?}"
    );
    let spec = SweepSpec {
        base: level(3000.0, 150.0),
        axes: vec![Axis {
            variable: Variable::Speed,
            values: linspace(30.6, 150.0, 41),
        }],
    };
    let result = run("f16", &spec);
    match &result.points[0].outcome {
        Err(TrimError::Limit { violations, best }) => {
            assert!(best.residual < 1e-9);
            assert!(
                violations.iter().any(|v| v.quantity == "alpha"),
                "{violations:?}"
            );
        }
        other => panic!("{:?}", other.as_ref().map(|_| ())),
    }
}

#[test]
fn failure_reasons_are_right_on_either_side_of_the_stall_and_the_thrust_limit() {
    // The Navion at sea level from 25 to 90 m/s: too slow, the trim needs alpha past the
    // data (the stall); too fast, throttle past 1; in between it trims. The boundaries,
    // computed here from the model's formulas: the stall at C_L(alpha_max) = 0.41 + 4.44 *
    // 0.14 (plus the elevator's lift, about 1 percent), V = sqrt(2 W / (rho S C_L)); the
    // thrust limit where full constant-power thrust 2279.7 N * 53.6448 / V meets the drag.
    let navion = builtin::get("navion").unwrap();
    let speeds = linspace(25.0, 90.0, 66);
    let spec = SweepSpec {
        base: level(0.0, 53.6),
        axes: vec![Axis {
            variable: Variable::Speed,
            values: speeds.clone(),
        }],
    };
    let result = run("navion", &spec);
    let w = navion.weight();
    let (rho, s) = (1.225, navion.geometry.wing_area);
    let v_stall = (2.0 * w / (rho * s * (0.41 + 4.44 * 0.14))).sqrt();
    // Drag with alpha from lift = weight: C_D = 0.05 + 0.33 alpha, alpha = (C_L - 0.41) / 4.44.
    let excess = |v: f64| {
        let q = 0.5 * rho * v * v;
        let cl = w / (q * s);
        let alpha = (cl - 0.41) / 4.44;
        2279.7 * 53.6448 / v - q * s * (0.05 + 0.33 * alpha)
    };
    let (mut lo, mut hi) = (53.6, 90.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let v_max = lo;
    for point in &result.points {
        let v = point.values[0];
        let reason = match &point.outcome {
            Ok(_) => "ok",
            Err(TrimError::Limit { violations, .. }) => violations[0].quantity.name(),
            Err(e) => panic!("{v}: {e}"),
        };
        // Clear of the boundaries by a grid step (the elevator's small lift share moves them).
        if v < v_stall - 1.0 {
            assert_eq!(reason, "alpha", "{v} m/s (stall at {v_stall:.2})");
        } else if v > v_stall + 1.0 && v < v_max - 1.0 {
            assert_eq!(reason, "ok", "{v} m/s");
        } else if v > v_max + 1.0 {
            assert_eq!(reason, "throttle", "{v} m/s (thrust limit at {v_max:.2})");
        }
    }
}

#[test]
fn the_result_does_not_depend_on_the_number_of_threads() {
    let spec = SweepSpec {
        base: level(0.0, 53.6),
        axes: vec![
            Axis {
                variable: Variable::Altitude,
                values: linspace(0.0, 4000.0, 5),
            },
            Axis {
                variable: Variable::Speed,
                values: linspace(35.0, 80.0, 10),
            },
            Axis {
                variable: Variable::Mass,
                values: linspace(1000.0, 1300.0, 3),
            },
        ],
    };
    let with = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run("navion", &spec))
    };
    let (one, two) = (with(1), with(2));
    assert_eq!(one.points.len(), 150);
    for (a, b) in one.points.iter().zip(&two.points) {
        assert_eq!(a.index, b.index);
        match (&a.outcome, &b.outcome) {
            (Ok(x), Ok(y)) => assert_eq!(x.state.to_array(), y.state.to_array()),
            (Err(x), Err(y)) => assert_eq!(x.to_string(), y.to_string()),
            _ => panic!("{:?}", a.values),
        }
    }
}

#[test]
fn bad_grids_are_refused() {
    let base = builtin::get("navion").unwrap();
    let speed = Axis {
        variable: Variable::Speed,
        values: vec![50.0],
    };
    for (axes, needle) in [
        (vec![], "one to three"),
        (
            vec![
                speed.clone(),
                Axis {
                    variable: Variable::Mach,
                    values: vec![0.1],
                },
            ],
            "not both",
        ),
        (vec![speed.clone(), speed.clone()], "twice"),
        (
            vec![Axis {
                variable: Variable::Altitude,
                values: vec![],
            }],
            "no values",
        ),
    ] {
        let spec = SweepSpec {
            base: level(0.0, 50.0),
            axes,
        };
        let err = sweep(
            &spec,
            |v| build_aircraft(&base, v),
            |_, p| p.clone(),
            |_, _| {},
        )
        .unwrap_err();
        assert!(err.to_string().contains(needle), "{err}");
    }
    // A CG sweep of a derivative model fails at every point, saying why.
    let spec = SweepSpec {
        base: level(0.0, 50.0),
        axes: vec![Axis {
            variable: Variable::Xcg,
            values: vec![0.3],
        }],
    };
    let result = sweep(
        &spec,
        |v| build_aircraft(&base, v),
        |_, p| p.clone(),
        |_, _| {},
    )
    .unwrap();
    let message = result.points[0].outcome.as_ref().unwrap_err().to_string();
    assert!(message.contains("one CG position"), "{message}");
}
