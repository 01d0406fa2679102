//! Trim: steady conditions hold in simulation, satisfy their kinematics, and refusals
//! name the limit.

use approx::assert_relative_eq;
use sixdof::aircraft::builtin;
use sixdof::simulate::{simulate, Method, Options};
use sixdof::trim::{trim, Condition, PullUpBy, Sideslip, TrimError, TrimNote, TrimSpec, TurnBy};
use sixdof::units::DEGREE;
use sixdof::Aircraft;

fn reference(aircraft: &Aircraft, condition: Condition) -> TrimSpec {
    TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition,
    }
}

fn hold(
    aircraft: &Aircraft,
    point: &sixdof::trim::TrimPoint,
    seconds: f64,
) -> sixdof::simulate::TimeHistory {
    let options = Options {
        duration: seconds,
        dt: 0.01,
        method: Method::Rk4,
        inputs: vec![],
    };
    let history = simulate(aircraft, &point.state, &point.controls, &options).unwrap();
    assert!(history.stop.is_none(), "{:?}", history.stop);
    history
}

#[test]
fn wings_level_trims_hold_for_ten_seconds() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let point = trim(
            &aircraft,
            &reference(&aircraft, Condition::WingsLevel { gamma: 0.0 }),
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(point.residual < 1e-9, "{name}: residual {}", point.residual);
        let history = hold(&aircraft, &point, 10.0);
        let (first, last) = (&history.samples[0], history.samples.last().unwrap());
        let dv = (last.outputs.airspeed - first.outputs.airspeed).abs();
        let da = (last.outputs.alpha - first.outputs.alpha).abs();
        let dq = (last.state.q - first.state.q).abs();
        assert!(
            dv < 1e-6 && da < 1e-7 && dq < 1e-7,
            "{name}: dV {dv:.1e} dalpha {da:.1e} dq {dq:.1e}"
        );
    }
}

#[test]
fn climbs_and_descents_fly_their_flight_path_angle() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        for gamma in [-3.0 * DEGREE, 1.0 * DEGREE] {
            let point = trim(
                &aircraft,
                &reference(&aircraft, Condition::WingsLevel { gamma }),
            )
            .unwrap_or_else(|e| panic!("{name} gamma {gamma}: {e}"));
            let climb_rate = point.outputs.airspeed * gamma.sin();
            let xdot = sixdof::eom::state_derivative(&aircraft, &point.state, &point.controls);
            assert_relative_eq!(xdot.altitude, climb_rate, max_relative = 1e-9);
            assert_relative_eq!(
                point.state.theta,
                point.outputs.alpha + gamma,
                epsilon = 1e-9
            );
        }
    }
}

#[test]
fn a_level_turn_with_the_ball_centred_has_textbook_rate_and_load_factor() {
    // With zero lateral specific force the total force lies along -z of the wind axes,
    // so psi' = g tan(mu) / V and n = 1 / cos(mu) exactly, mu the bank of the lift
    // (the wind-axis roll angle; the Euler phi differs from it by terms in alpha).
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let g = aircraft.environment.gravity;
        let spec = reference(
            &aircraft,
            Condition::Turn {
                by: TurnBy::Bank(30.0 * DEGREE),
                gamma: 0.0,
                sideslip: Sideslip::ZeroLateralAcceleration,
            },
        );
        let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mu = point.flight_path_bank;
        let v = point.outputs.airspeed;
        assert_relative_eq!(point.turn_rate, g * mu.tan() / v, max_relative = 1e-9);
        assert_relative_eq!(
            point.outputs.load_factor,
            1.0 / mu.cos(),
            max_relative = 1e-9
        );
        assert_relative_eq!(point.state.phi, 30.0 * DEGREE, epsilon = 1e-12);
        // And keeps them for 10 s.
        let history = hold(&aircraft, &point, 10.0);
        let last = history.samples.last().unwrap();
        let psi_dot = sixdof::eom::state_derivative(&aircraft, &last.state, &last.controls).psi;
        assert_relative_eq!(psi_dot, point.turn_rate, max_relative = 1e-6);
        assert_relative_eq!(
            last.outputs.load_factor,
            point.outputs.load_factor,
            max_relative = 1e-6
        );
        assert_relative_eq!(last.state.altitude, point.state.altitude, epsilon = 1e-4);
    }
}

#[test]
fn a_coordinated_turn_has_zero_sideslip_and_its_given_rate() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let rate = 1.0 * DEGREE;
        let spec = reference(
            &aircraft,
            Condition::Turn {
                by: TurnBy::Rate(rate),
                gamma: 0.0,
                sideslip: Sideslip::Zero,
            },
        );
        let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(point.outputs.beta.abs() < 1e-12);
        assert_relative_eq!(point.turn_rate, rate, max_relative = 1e-9);
        // The side force of the rudder and yaw rate is small: the textbook relations hold
        // to the ratio of side force to weight.
        let g = aircraft.environment.gravity;
        let lateral = point.outputs.lateral_load_factor.abs();
        let textbook = g * point.flight_path_bank.tan() / point.outputs.airspeed;
        assert!(
            (point.turn_rate - textbook).abs()
                <= 2.0 * lateral * textbook.abs().max(g / point.outputs.airspeed)
        );
    }
}

#[test]
fn a_level_pull_up_has_n_equal_one_plus_v_q_over_g() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let g = aircraft.environment.gravity;
        let q = 0.3 * DEGREE;
        let spec = reference(
            &aircraft,
            Condition::PullUp {
                by: PullUpBy::Rate(q),
                gamma: 0.0,
            },
        );
        let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_relative_eq!(
            point.outputs.load_factor,
            1.0 + point.outputs.airspeed * q / g,
            max_relative = 1e-9
        );
        let note = point
            .notes
            .iter()
            .find(|n| {
                matches!(
                    n,
                    TrimNote::Instantaneous {
                        condition: Condition::PullUp { .. }
                    }
                )
            })
            .expect("a pull-up is instantaneous");
        assert!(note
            .to_string()
            .starts_with("a pull-up is an instantaneous condition: theta"));
        // By load factor: the same relation read the other way.
        let spec = reference(
            &aircraft,
            Condition::PullUp {
                by: PullUpBy::LoadFactor(1.1),
                gamma: 0.0,
            },
        );
        let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_relative_eq!(
            point.state.q,
            0.1 * g / point.outputs.airspeed,
            max_relative = 1e-9
        );
    }
}

#[test]
fn a_steady_roll_has_its_rate_and_no_angular_acceleration() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let rate = 5.0 * DEGREE;
        let spec = reference(&aircraft, Condition::Roll { rate, gamma: 0.0 });
        let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        let xdot = sixdof::eom::state_derivative(&aircraft, &point.state, &point.controls);
        assert_relative_eq!(xdot.phi, rate, max_relative = 1e-12);
        assert!(xdot.p.abs() < 1e-9 && xdot.q.abs() < 1e-9 && xdot.r.abs() < 1e-9);
        assert!(xdot.theta.abs() < 1e-12 && xdot.psi.abs() < 1e-12);
        let note = point
            .notes
            .iter()
            .find(|n| {
                matches!(
                    n,
                    TrimNote::Instantaneous {
                        condition: Condition::Roll { .. }
                    }
                )
            })
            .expect("a steady roll is instantaneous");
        assert!(note
            .to_string()
            .starts_with("a steady roll is an instantaneous condition: phi"));
    }
}

#[test]
fn too_fast_for_the_engine_names_the_throttle() {
    let aircraft = builtin::get("navion").unwrap();
    let spec = TrimSpec {
        altitude: 0.0,
        airspeed: 80.0,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let err = trim(&aircraft, &spec).unwrap_err();
    let message = err.to_string();
    assert!(
        message.contains("throttle would need") && message.contains("its maximum is 1.000"),
        "{message}"
    );
    assert!(message.contains("too fast"), "{message}");
    let TrimError::Limit { violations, best } = err else {
        panic!("{message}")
    };
    assert_eq!(violations[0].quantity, "throttle");
    assert!(violations[0].needed > 1.0 && best.residual < 1e-9);
}

#[test]
fn a_steep_climb_is_refused_by_the_throttle() {
    let aircraft = builtin::get("b747").unwrap();
    let spec = reference(
        &aircraft,
        Condition::WingsLevel {
            gamma: 10.0 * DEGREE,
        },
    );
    let message = trim(&aircraft, &spec).unwrap_err().to_string();
    assert!(
        message.contains("throttle would need") && message.contains("climb"),
        "{message}"
    );
}

#[test]
fn too_slow_is_refused_by_alpha_past_the_data() {
    let aircraft = builtin::get("navion").unwrap();
    let spec = TrimSpec {
        altitude: 0.0,
        airspeed: 30.0,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let message = trim(&aircraft, &spec).unwrap_err().to_string();
    assert!(
        message.contains("alpha would need") && message.contains("stall"),
        "{message}"
    );
}

#[test]
fn a_steep_descent_is_refused_by_idle_thrust() {
    let aircraft = builtin::get("navion").unwrap();
    let spec = reference(
        &aircraft,
        Condition::WingsLevel {
            gamma: 3.0 * DEGREE,
        },
    );
    assert!(trim(&aircraft, &spec).is_ok());
    let spec = reference(&aircraft, Condition::WingsLevel { gamma: -DEGREE });
    let point = trim(&aircraft, &spec).unwrap();
    assert!(point.controls.throttle > 0.0);
    let spec = reference(
        &aircraft,
        Condition::WingsLevel {
            gamma: -15.0 * DEGREE,
        },
    );
    let message = trim(&aircraft, &spec).unwrap_err().to_string();
    assert!(
        message.contains("throttle would need")
            && message.contains("minimum is 0.000")
            && message.contains("descent"),
        "{message}"
    );
}

#[test]
fn impossible_conditions_are_refused_before_solving() {
    let aircraft = builtin::get("navion").unwrap();
    for (spec, needle) in [
        (
            TrimSpec {
                altitude: 90_000.0,
                airspeed: 50.0,
                condition: Condition::WingsLevel { gamma: 0.0 },
            },
            "atmosphere",
        ),
        (
            TrimSpec {
                altitude: 0.0,
                airspeed: -5.0,
                condition: Condition::WingsLevel { gamma: 0.0 },
            },
            "positive",
        ),
        (
            TrimSpec {
                altitude: 0.0,
                airspeed: 50.0,
                condition: Condition::Turn {
                    by: TurnBy::LoadFactor(0.5),
                    gamma: 0.0,
                    sideslip: Sideslip::Zero,
                },
            },
            "above 1",
        ),
        (
            TrimSpec {
                altitude: 0.0,
                airspeed: 50.0,
                condition: Condition::Turn {
                    by: TurnBy::Bank(85.0 * DEGREE),
                    gamma: 0.0,
                    sideslip: Sideslip::Zero,
                },
            },
            "too steep",
        ),
        (
            TrimSpec {
                altitude: 0.0,
                airspeed: 400.0,
                condition: Condition::WingsLevel { gamma: 0.0 },
            },
            "Mach",
        ),
    ] {
        let message = trim(&aircraft, &spec).unwrap_err().to_string();
        assert!(message.contains(needle), "{message}");
    }
}

#[test]
fn the_f16_low_speed_trim_extrapolates_past_its_tables_and_says_so() {
    // The data README (Stevens & Lewis): "the low-speed trims reach alpha = 45.6 deg, past
    // the last breakpoint" (130 ft/s at sea level, xcg 0.35, by linear extrapolation).
    let f16 = builtin::get("f16").unwrap();
    let spec = TrimSpec {
        altitude: 0.0,
        airspeed: 130.0 * sixdof::units::FOOT,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = trim(&f16, &spec).unwrap();
    assert!(
        (point.outputs.alpha.to_degrees() - 45.6).abs() < 0.05,
        "{}",
        point.outputs.alpha.to_degrees()
    );
    assert!(
        point
            .notes
            .iter()
            .any(|n| matches!(n, TrimNote::OutsideData(t)
                if t.contains("outside the model's data") && t.contains("extrapolated"))),
        "{:?}",
        point.notes
    );
    // Far below that speed the trim would need alpha far past the tables: refused.
    let spec = TrimSpec {
        airspeed: 100.0 * sixdof::units::FOOT,
        ..spec
    };
    let message = trim(&f16, &spec).unwrap_err().to_string();
    assert!(
        message.contains("alpha would need") && message.contains("beyond the model's data"),
        "{message}"
    );
}

// ---- Glides, load factor 1, limit diagnosis, non-finite points ----

use sixdof::aircraft::{Aerodynamics, Propulsion};
use sixdof::trim::{trim_at_throttle, MIN_TRIM_AIRSPEED};

/// The Navion without its engine, with a parabolic polar `C_D = cd0 + k C_L^2`.
fn navion_glider(cd0: f64, k: f64) -> Aircraft {
    let mut glider = builtin::get("navion").unwrap();
    glider.propulsion = Propulsion::None;
    let Aerodynamics::Derivatives(d) = &mut glider.aerodynamics else {
        unreachable!("the Navion is a derivative aircraft")
    };
    d.drag.zero = cd0;
    d.drag.alpha = 0.0;
    d.drag.k = k;
    glider
}

/// Lift and drag coefficients of a derivative aircraft at a steady, wings-level point
/// with no pitch rate, from the file's coefficients (not from the equations of motion).
fn lift_and_drag(aircraft: &Aircraft, point: &sixdof::trim::TrimPoint) -> (f64, f64) {
    let Aerodynamics::Derivatives(d) = &aircraft.aerodynamics else {
        unreachable!()
    };
    let alpha = point.outputs.alpha;
    let dv = (point.outputs.airspeed - d.reference_speed) / d.reference_speed;
    let cl = d.lift.zero
        + d.lift.alpha * alpha
        + d.lift.elevator * point.controls.elevator
        + d.lift.u * dv;
    let cd = d.drag.zero + d.drag.alpha * alpha + d.drag.k * cl * cl + d.drag.u * dv;
    (cl, cd)
}

#[test]
fn an_aircraft_without_propulsion_trims_in_a_glide_with_tan_gamma_minus_d_over_l() {
    let glider = navion_glider(0.03, 0.05);
    let point = trim(
        &glider,
        &reference(&glider, Condition::WingsLevel { gamma: 0.0 }),
    )
    .unwrap();
    assert!(point.residual < 1e-9);
    assert_eq!(point.fixed_throttle, Some(0.0));
    let gamma = point.flight_path_angle;
    assert!(gamma < 0.0, "a glider descends: gamma {gamma}");
    assert_eq!(point.spec.condition.gamma(), gamma);
    let (cl, cd) = lift_and_drag(&glider, &point);
    assert_relative_eq!(gamma.tan(), -cd / cl, max_relative = 1e-9);
    // Lift carries the weight's component normal to the path: L = W cos(gamma).
    let lift = cl * point.outputs.dynamic_pressure * glider.geometry.wing_area;
    assert_relative_eq!(lift, glider.weight() * gamma.cos(), max_relative = 1e-9);
    // Asking a glider for a flight-path angle is refused, not ignored.
    let err = trim(
        &glider,
        &reference(&glider, Condition::WingsLevel { gamma: -0.05 }),
    )
    .unwrap_err();
    assert!(err.to_string().contains("no propulsion"), "{err}");
}

#[test]
fn the_best_glide_of_a_parabolic_polar_is_at_cl_sqrt_cd0_over_k() {
    let (cd0, k) = (0.03, 0.05);
    let glider = navion_glider(cd0, k);
    let gamma_at = |v: f64| {
        let spec = TrimSpec {
            airspeed: v,
            ..reference(&glider, Condition::WingsLevel { gamma: 0.0 })
        };
        trim(&glider, &spec).unwrap().flight_path_angle
    };
    // Golden-section search for the shallowest glide (largest gamma) over airspeed.
    let (mut a, mut b) = (30.0, 60.0);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (c, d) = (b - ratio * (b - a), a + ratio * (b - a));
        if gamma_at(c) > gamma_at(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let spec = TrimSpec {
        airspeed: 0.5 * (a + b),
        ..reference(&glider, Condition::WingsLevel { gamma: 0.0 })
    };
    let best = trim(&glider, &spec).unwrap();
    let (cl, cd) = lift_and_drag(&glider, &best);
    assert_relative_eq!(cl, (cd0 / k).sqrt(), max_relative = 1e-4);
    // And the glide ratio there is 1 / (2 sqrt(cd0 k)).
    assert_relative_eq!(cl / cd, 0.5 / (cd0 * k).sqrt(), max_relative = 1e-6);
}

#[test]
fn trim_at_the_level_throttle_is_level_and_more_throttle_climbs() {
    let navion = builtin::get("navion").unwrap();
    let spec = reference(&navion, Condition::WingsLevel { gamma: 0.0 });
    let level = trim(&navion, &spec).unwrap();
    let held = trim_at_throttle(&navion, &spec, level.controls.throttle, None).unwrap();
    assert!(
        held.flight_path_angle.abs() < 1e-9,
        "{}",
        held.flight_path_angle
    );
    assert_relative_eq!(held.outputs.alpha, level.outputs.alpha, epsilon = 1e-9);
    assert_eq!(held.fixed_throttle, Some(level.controls.throttle));
    let more = trim_at_throttle(&navion, &spec, level.controls.throttle + 0.1, None).unwrap();
    let less = trim_at_throttle(&navion, &spec, level.controls.throttle - 0.1, None).unwrap();
    assert!(more.flight_path_angle > 0.0 && less.flight_path_angle < 0.0);
    // Along the path, the extra thrust lifts the weight: W sin(gamma) = T - D, with the
    // thrust along body x at alpha to the path.
    let Propulsion::Thrust(thrust) = &navion.propulsion else {
        unreachable!()
    };
    for p in [&more, &less] {
        let (cl, cd) = lift_and_drag(&navion, p);
        let qs = p.outputs.dynamic_pressure * navion.geometry.wing_area;
        let rho = navion.environment.atmosphere.at(0.0).density;
        let t = p.controls.throttle
            * thrust.max_thrust
            * (rho / thrust.sea_level_density).powf(thrust.density_exponent)
            * (p.outputs.airspeed / thrust.reference_speed).powf(thrust.speed_exponent);
        let along = t * p.outputs.alpha.cos() - cd * qs;
        assert_relative_eq!(
            navion.weight() * p.flight_path_angle.sin(),
            along,
            max_relative = 1e-6
        );
        assert!(cl > 0.0);
    }
    // A held throttle outside its limits is refused.
    assert!(trim_at_throttle(&navion, &spec, 1.5, None).is_err());
}

#[test]
fn load_factor_one_is_level_flight() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let level = trim(
            &aircraft,
            &reference(&aircraft, Condition::WingsLevel { gamma: 0.0 }),
        )
        .unwrap();
        let turn = trim(
            &aircraft,
            &reference(
                &aircraft,
                Condition::Turn {
                    by: TurnBy::LoadFactor(1.0),
                    gamma: 0.0,
                    sideslip: Sideslip::Zero,
                },
            ),
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_relative_eq!(turn.outputs.alpha, level.outputs.alpha, epsilon = 1e-9);
        assert!(turn.state.phi.abs() < 1e-9 && turn.turn_rate.abs() < 1e-9);
        assert_relative_eq!(turn.outputs.load_factor, 1.0, epsilon = 1e-9);
    }
}

#[test]
fn above_the_ceiling_the_throttle_limit_says_so() {
    // The Navion's thrust lapses with density; at 7000 m no airspeed within its data
    // trims with full throttle. Checked here by trimming a range of airspeeds: every one
    // that balances needs a throttle above 1.
    let navion = builtin::get("navion").unwrap();
    let at = |v: f64| TrimSpec {
        altitude: 7000.0,
        airspeed: v,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    for v in [50.0, 60.0, 70.0, 80.0] {
        match trim(&navion, &at(v)) {
            Err(TrimError::Limit { best, .. }) => {
                assert!(
                    best.controls.throttle > 1.0,
                    "{v} m/s: {}",
                    best.controls.throttle
                )
            }
            other => panic!("{v} m/s: {other:?}"),
        }
    }
    let err = trim(&navion, &at(60.0)).unwrap_err().to_string();
    assert!(
        err.contains("above the ceiling") && !err.contains("too fast"),
        "{err}"
    );
    // At sea level, past the top speed, it is too fast.
    let err = trim(
        &navion,
        &TrimSpec {
            altitude: 0.0,
            ..at(85.0)
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("too fast") && !err.contains("ceiling"),
        "{err}"
    );
}

#[test]
fn alpha_past_the_data_is_a_stall_only_where_the_lift_curve_peaks() {
    // The Navion's linear lift never peaks: slow flight runs out of data, not into a stall.
    let navion = builtin::get("navion").unwrap();
    let spec = TrimSpec {
        airspeed: 25.0,
        ..reference(&navion, Condition::WingsLevel { gamma: 0.0 })
    };
    let err = trim(&navion, &spec).unwrap_err().to_string();
    assert!(
        err.contains("past the data's alpha range") && !err.contains("stall speed"),
        "{err}"
    );
    // The F-16's normal force coefficient peaks inside its tables (C_Z is most negative
    // at alpha 40 deg in Stevens & Lewis's table): there it is the stall. (At 130 ft/s
    // it still trims, at alpha 45.6 deg; at 100 ft/s it cannot.)
    let f16 = builtin::get("f16").unwrap();
    let spec = TrimSpec {
        airspeed: 100.0 * sixdof::units::FOOT,
        ..reference(&f16, Condition::WingsLevel { gamma: 0.0 })
    };
    let err = trim(&f16, &spec).unwrap_err().to_string();
    assert!(err.contains("stall"), "{err}");
}

#[test]
fn non_finite_points_and_vanishing_airspeeds_are_refused() {
    let navion = builtin::get("navion").unwrap();
    let spec = TrimSpec {
        airspeed: 0.5 * MIN_TRIM_AIRSPEED,
        ..reference(&navion, Condition::WingsLevel { gamma: 0.0 })
    };
    let err = trim(&navion, &spec).unwrap_err().to_string();
    assert!(err.contains("below the 1 m/s"), "{err}");
    // Coefficients so large the forces overflow: never a converged trim.
    let mut huge = builtin::get("navion").unwrap();
    let Aerodynamics::Derivatives(d) = &mut huge.aerodynamics else {
        unreachable!()
    };
    d.lift.alpha = 1e154;
    d.drag.k = 1e154;
    let result = trim(
        &huge,
        &reference(&huge, Condition::WingsLevel { gamma: 0.0 }),
    );
    match result {
        Ok(p) => panic!("converged on a non-finite model: {p:?}"),
        Err(e) => {
            let text = e.to_string();
            assert!(!text.contains("NaN deg"), "{text}");
        }
    }
}
