//! Transfer functions and time responses: poles against the eigenvalues, static gains
//! against `-A^-1 B`, the transfer functions against the resolvent `(sI - A)^-1 B`, a
//! damped oscillator's closed-form responses, the exact discretization against a
//! fine-step RK4, and the linear responses of every built-in aircraft against the
//! nonlinear simulation.

use nalgebra::{Complex, DMatrix};
use sixdof::aircraft::builtin;
use sixdof::linearize::{full_model, linearize, Axes, Linearization};
use sixdof::lti::{eigenvalues, LinearModel};
use sixdof::response::{
    compare_responses, impulse_response, linear_response, linearity_check, transfer_function,
    transfer_functions, AmplitudeSteps, ResponseError, ResponseOptions,
};
use sixdof::simulate::integrators::rk4_step;
use sixdof::simulate::{Control, Input, Shape};
use sixdof::state::CONTROL_NAMES;
use sixdof::trim::{trim, Condition, TrimPoint, TrimSpec};
use sixdof::units::DEGREE;
use sixdof::Aircraft;

/// Trimmed wings-level at the reference speed, `climb` metres above the reference
/// altitude, and linearized in stability axes.
fn linearized(name: &str, climb: f64) -> (Aircraft, TrimPoint, Linearization) {
    let aircraft = builtin::get(name).unwrap();
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude + climb,
        airspeed: aircraft.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let point = trim(&aircraft, &spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    let lin = linearize(&aircraft, &point, Axes::Stability);
    (aircraft, point, lin)
}

/// The four small-disturbance models, and the lateral one with heading: a free
/// integrator (`psi' = r / cos(theta0)`, nothing depends on psi).
fn models(lin: &Linearization) -> Vec<LinearModel> {
    let mut all: Vec<LinearModel> = lin.models.all().into_iter().cloned().collect();
    all.push(
        lin.full
            .select(
                "lateral_psi",
                &["v", "p", "r", "phi", "psi"],
                &["aileron", "rudder"],
            )
            .unwrap(),
    );
    all
}

/// Largest distance from each of `a` to its nearest unused partner in `b`, relative to
/// `max(1, |a|)`.
fn match_roots(a: &[Complex<f64>], b: &[Complex<f64>]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    let mut used = vec![false; b.len()];
    let mut worst = 0.0f64;
    for x in a {
        let (k, d) = b
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, y)| (k, (x - y).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .unwrap();
        used[k] = true;
        worst = worst.max(d / x.norm().max(1.0));
    }
    worst
}

#[test]
fn the_poles_are_the_eigenvalues() {
    for name in builtin::names() {
        let (_, _, lin) = linearized(name, 0.0);
        for model in models(&lin) {
            let tfs = transfer_functions(&model).unwrap();
            assert_eq!(tfs.len(), model.states.len() * model.inputs.len());
            let eig = eigenvalues(&model.a);
            let error = match_roots(&tfs[0].poles, &eig);
            assert!(error < 1e-12, "{name} {}: {error:.1e}", model.name);
            for tf in &tfs {
                assert_eq!(tf.poles, tfs[0].poles);
                assert_eq!(tf.denominator.len(), model.states.len() + 1);
                assert_eq!(tf.denominator[0], 1.0);
            }
        }
        // The full model's heading, position and height modes put eigenvalues near 0
        // beside the roll mode's -8: the recursion would lose its small coefficients, and
        // says so rather than answer.
        let err = transfer_functions(&lin.full).unwrap_err();
        assert!(
            matches!(err, ResponseError::IllConditioned { .. }),
            "{name}: {err}"
        );
    }
}

#[test]
fn the_static_gain_is_minus_a_inverse_b() {
    for name in builtin::names() {
        let (_, _, lin) = linearized(name, 0.0);
        for model in lin.models.all() {
            let gain = -model.a.clone().try_inverse().unwrap() * &model.b;
            // Each gain relative to the size of its channel's response, |G(j 1 rad/s)|:
            // a gain that is zero but for tan(theta0) ~ 1e-15 in the model (p per aileron:
            // p = -tan(theta0) r in a steady turn) is 4e-13 in -A^-1 B and, below the
            // transfer function's rounding tolerance, exactly 0 in the transfer function.
            let size = resolvent(model, Complex::new(0.0, 1.0)).map(|g| g.norm());
            for (i, state) in model.states.iter().enumerate() {
                for (j, input) in model.inputs.iter().enumerate() {
                    let tf = transfer_function(model, state, input).unwrap();
                    assert_eq!(tf.name, format!("{state}/{input}"));
                    let got = tf.static_gain.expect("a finite gain");
                    let want = gain[(i, j)];
                    if got == want {
                        continue;
                    }
                    let error = (got - want).abs() / (want.abs() + size[(i, j)]);
                    assert!(
                        error < 1e-10,
                        "{name} {} {}: {got} vs {want} ({error:.1e})",
                        model.name,
                        tf.name
                    );
                }
            }
        }
        // With heading, the lateral model integrates: psi per rudder has a pole at 0 that
        // no zero cancels (an infinite gain); phi per aileron does not see it (a zero at 0
        // cancels the pole) and keeps the gain of the model without heading.
        let with_psi = &models(&lin)[4];
        let psi = transfer_function(with_psi, "psi", "rudder").unwrap();
        assert!(psi.poles.contains(&Complex::new(0.0, 0.0)));
        assert_eq!(psi.static_gain, None, "{name}");
        let phi = transfer_function(with_psi, "phi", "aileron").unwrap();
        assert!(phi.zeros.contains(&Complex::new(0.0, 0.0)));
        let without = transfer_function(&lin.models.lateral, "phi", "aileron").unwrap();
        let (a, b) = (phi.static_gain.unwrap(), without.static_gain.unwrap());
        assert!((a - b).abs() < 1e-9 * b.abs(), "{name}: {a} vs {b}");
    }
}

/// `(sI - A)^-1 B` by a complex LU solve.
fn resolvent(model: &LinearModel, s: Complex<f64>) -> DMatrix<Complex<f64>> {
    let n = model.states.len();
    let si_a = DMatrix::from_fn(n, n, |r, c| {
        let identity = if r == c { s } else { Complex::new(0.0, 0.0) };
        identity - model.a[(r, c)]
    });
    si_a.lu()
        .solve(&model.b.map(|x| Complex::new(x, 0.0)))
        .unwrap()
}

#[test]
fn transfer_functions_equal_the_resolvent_on_the_imaginary_axis() {
    for name in builtin::names() {
        let (_, _, lin) = linearized(name, 0.0);
        for model in models(&lin) {
            let tfs = transfer_functions(&model).unwrap();
            for omega in [0.03, 0.3, 1.0, 3.0, 20.0] {
                let s = Complex::new(0.0, omega);
                let g = resolvent(&model, s);
                for (k, tf) in tfs.iter().enumerate() {
                    let (i, j) = (k / model.inputs.len(), k % model.inputs.len());
                    let got = tf.evaluate(s).unwrap();
                    // Relative to the largest response of that output at this frequency.
                    let scale = (0..model.inputs.len())
                        .map(|c| g[(i, c)].norm())
                        .fold(f64::MIN_POSITIVE, f64::max);
                    let error = (got - g[(i, j)]).norm() / scale;
                    assert!(
                        error < 1e-8,
                        "{name} {} {} at {omega} rad/s: {got} vs {} ({error:.1e})",
                        model.name,
                        tf.name,
                        g[(i, j)]
                    );
                }
            }
        }
    }
}

/// `x1'' + 2 zeta w x1' + w^2 x1 = w^2 u`, states `[x1, x1']`.
fn oscillator(omega: f64, zeta: f64) -> LinearModel {
    LinearModel {
        name: "oscillator".into(),
        states: vec!["x".into(), "xdot".into()],
        state_units: vec!["rad".into(), "rad/s".into()],
        inputs: vec!["elevator".into()],
        input_units: vec!["rad".into()],
        a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -omega * omega, -2.0 * zeta * omega]),
        b: DMatrix::from_row_slice(2, 1, &[0.0, omega * omega]),
    }
}

#[test]
fn a_damped_oscillator_has_its_closed_form_responses() {
    let (omega, zeta) = (2.0, 0.3);
    let model = oscillator(omega, zeta);
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    // Transfer function w^2 / (s^2 + 2 zeta w s + w^2), poles -zeta w +- i wd, gain 1.
    let tf = transfer_function(&model, "x", "elevator").unwrap();
    assert_eq!(tf.numerator, vec![omega * omega]);
    for (got, want) in tf
        .denominator
        .iter()
        .zip([1.0, 2.0 * zeta * omega, omega * omega])
    {
        assert!((got - want).abs() < 1e-15);
    }
    assert!(tf.zeros.is_empty());
    assert!((tf.poles[0] - Complex::new(-zeta * omega, -wd)).norm() < 1e-14);
    assert!((tf.poles[1] - Complex::new(-zeta * omega, wd)).norm() < 1e-14);
    assert!((tf.static_gain.unwrap() - 1.0).abs() < 1e-15);
    // xdot/elevator = w^2 s / den: one zero, at 0.
    let rate = transfer_function(&model, "xdot", "elevator").unwrap();
    assert_eq!(rate.zeros, vec![Complex::new(0.0, 0.0)]);
    assert_eq!(rate.static_gain, Some(0.0));

    // Unit step at t = 0 (Ogata, Modern Control Engineering, eq. 5-17).
    let step = |t: f64| {
        if t < 0.0 {
            return [0.0, 0.0];
        }
        let e = (-zeta * omega * t).exp();
        let (s, c) = (wd * t).sin_cos();
        [
            1.0 - e * (c + zeta / (1.0 - zeta * zeta).sqrt() * s),
            e * omega * omega / wd * s,
        ]
    };
    let options = ResponseOptions {
        duration: 10.0,
        dt: 0.01,
    };
    let input = |shape| Input {
        control: Control::Elevator,
        shape,
    };
    let response = linear_response(
        &model,
        &[input(Shape::Step {
            amplitude: 1.0,
            start: 0.0,
        })],
        &options,
    )
    .unwrap();
    assert_eq!(response.time.len(), 1001);
    for (k, &t) in response.time.iter().enumerate() {
        for (series, want) in response.values.iter().zip(step(t)) {
            assert!((series[k] - want).abs() < 1e-12, "t = {t}");
        }
    }
    // A doublet whose edges are on the sample grid is three steps, exactly.
    let (a, t0, w) = (0.5, 1.0, 1.5);
    let doublet = linear_response(
        &model,
        &[input(Shape::Doublet {
            amplitude: a,
            start: t0,
            width: w,
        })],
        &options,
    )
    .unwrap();
    for (k, &t) in doublet.time.iter().enumerate() {
        let (s1, s2, s3) = (step(t - t0), step(t - t0 - w), step(t - t0 - 2.0 * w));
        for i in 0..2 {
            let want = a * (s1[i] - 2.0 * s2[i] + s3[i]);
            assert!((doublet.values[i][k] - want).abs() < 1e-12, "t = {t}");
        }
    }
    // Unit impulse: x = (w^2 / wd) e^(-zeta w t) sin(wd t).
    let impulse = impulse_response(&model, "elevator", &options).unwrap();
    for (k, &t) in impulse.time.iter().enumerate() {
        let want = omega * omega / wd * (-zeta * omega * t).exp() * (wd * t).sin();
        assert!((impulse.values[0][k] - want).abs() < 1e-12, "t = {t}");
    }
}

#[test]
fn the_exact_discretization_matches_a_fine_step_rk4() {
    // RK4 at 1/50 of the sample step, the input held over each sample step (the hold
    // the discretization assumes); RK4's error at h = 2e-4 s is near rounding.
    let options = ResponseOptions {
        duration: 10.0,
        dt: 0.01,
    };
    let substeps = 50;
    for name in builtin::names() {
        let (_, _, lin) = linearized(name, 0.0);
        for (model, control) in [
            (&lin.models.longitudinal_alpha, Control::Elevator),
            (&lin.models.lateral_beta, Control::Aileron),
            (&lin.models.lateral_beta, Control::Rudder),
        ] {
            let input = Input {
                control: control.clone(),
                shape: Shape::Doublet {
                    amplitude: DEGREE,
                    start: 0.5,
                    width: 1.0,
                },
            };
            let response = linear_response(model, std::slice::from_ref(&input), &options).unwrap();
            let j = model
                .inputs
                .iter()
                .position(|u| u == CONTROL_NAMES[control.index()])
                .unwrap();
            let (a, b) = (&model.a, &model.b);
            let mut x = [0.0; 4];
            let h = options.dt / substeps as f64;
            let mut worst = [0.0f64; 4];
            for k in 0..response.time.len() {
                for i in 0..4 {
                    worst[i] = worst[i].max((x[i] - response.values[i][k]).abs());
                }
                let u = input.shape.value(k as f64 * options.dt);
                let mut f = |_t: f64, x: &[f64; 4]| -> [f64; 4] {
                    std::array::from_fn(|r| {
                        (0..4).map(|c| a[(r, c)] * x[c]).sum::<f64>() + b[(r, j)] * u
                    })
                };
                for m in 0..substeps {
                    x = rk4_step(&mut f, m as f64 * h, &x, h);
                }
            }
            for (i, (series, worst)) in response.values.iter().zip(worst).enumerate() {
                let peak = series.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let error = worst / peak;
                eprintln!(
                    "{name} {} {control:?} {}: exact vs RK4 {error:.1e} of the peak",
                    model.name, model.states[i]
                );
                assert!(
                    error < 1e-9,
                    "{name} {} {}: {:.1e} of the peak",
                    model.name,
                    model.states[i],
                    error
                );
            }
        }
    }
}

/// Relative differences of every state of a comparison, for the log.
fn report(what: &str, c: &sixdof::response::ResponseComparison) {
    let parts: Vec<String> = c
        .differences
        .iter()
        .map(|d| format!("{} {:.2e}", d.state, d.relative.unwrap_or(0.0)))
        .collect();
    eprintln!("{what}: {}", parts.join(", "));
}

#[test]
fn linear_and_nonlinear_responses_to_a_small_doublet_agree() {
    // 0.1 deg doublets, 1 s each way from t = 1 s, 30 s at 0.01 s, on the trim at the
    // reference speed; the aircraft whose reference altitude is sea level (Navion,
    // Aerosonde, F-16) are trimmed 1000 m up so that the nonlinear run has room below.
    let options = ResponseOptions::default();
    let doublet = |control| Input {
        control,
        shape: Shape::Doublet {
            amplitude: 0.1 * DEGREE,
            start: 1.0,
            width: 1.0,
        },
    };
    for name in builtin::names() {
        let climb = if builtin::get(name).unwrap().reference.altitude < 1000.0 {
            1000.0
        } else {
            0.0
        };
        let (aircraft, point, lin) = linearized(name, climb);
        let compare = |model: &LinearModel, control: Control| {
            let c = compare_responses(
                &aircraft,
                &point,
                model,
                Axes::Stability,
                &[doublet(control.clone())],
                &options,
            )
            .unwrap_or_else(|e| panic!("{name}: {e}"));
            report(&format!("{name} {} {control:?}", model.name), &c);
            assert!(c.notes.is_empty(), "{:?}", c.notes);
            move |state: &str| c.difference(state).unwrap().relative.unwrap()
        };
        // Lateral: the seed's model, beta, p, r and phi within 1 percent.
        for control in [Control::Aileron, Control::Rudder] {
            let relative = compare(&lin.models.lateral_beta, control.clone());
            for state in ["beta", "p", "r", "phi"] {
                assert!(relative(state) < 0.01, "{name} {control:?} {state}");
            }
        }
        // Longitudinal with the altitude state (the density gradient): w, q and theta
        // within 1 percent.
        let with_altitude = lin
            .full
            .select(
                "longitudinal_altitude",
                &["u", "w", "q", "theta", "altitude"],
                &["elevator", "throttle"],
            )
            .unwrap();
        let relative = compare(&with_altitude, Control::Elevator);
        for state in ["w", "q", "theta"] {
            assert!(relative(state) < 0.01, "{name} elevator {state}");
        }
        // The seed's longitudinal model, without altitude: alpha and q within 1 percent,
        // except on the F-16. Its airframe is statically unstable at this trim (a real
        // eigenvalue near +0.11 1/s, no flight-control system), so the 30 s response
        // grows by e^3; the altitude state moves that eigenvalue by about 5 percent, which
        // compounds to a 15 percent difference by the end of the run. The difference is
        // the model's, not a nonlinearity: with altitude (above) it is gone.
        let relative = compare(&lin.models.longitudinal_alpha, Control::Elevator);
        for state in ["alpha", "q"] {
            if name == "f16" {
                assert!(relative(state) > 0.05, "{name} elevator {state}");
            } else {
                assert!(relative(state) < 0.01, "{name} elevator {state}");
            }
        }
    }
}

#[test]
fn a_large_doublet_departs_from_the_linear_prediction() {
    let options = ResponseOptions {
        duration: 10.0,
        dt: 0.01,
    };
    let (aircraft, point, lin) = linearized("navion", 1000.0);
    let input = Input {
        control: Control::Elevator,
        shape: Shape::Doublet {
            amplitude: 1.0,
            start: 1.0,
            width: 1.0,
        },
    };
    let check = linearity_check(
        &aircraft,
        &point,
        &lin.models.longitudinal_alpha,
        Axes::Stability,
        &input,
        &options,
        &AmplitudeSteps::default(),
    )
    .unwrap();
    eprintln!(
        "navion elevator doublet: limit {:.2} deg, departure {:?}, stop {:?}",
        check.limit / DEGREE,
        check.departure,
        check.stopped
    );
    for p in &check.curve {
        eprintln!("  {:.3} deg: {:?}", p.amplitude / DEGREE, p.errors);
    }
    assert_eq!(check.states, ["alpha", "q"]);
    let departure = check
        .departure
        .expect("a departure below the elevator limit");
    assert!(departure.error > 0.1);
    let within = departure.last_within.unwrap();
    assert!(departure.amplitude / within <= 1.005 + 1e-12);
    assert!(departure.amplitude <= check.limit);
    // The smallest amplitude is well within; the curve is increasing in amplitude.
    assert!(check.curve[0].largest < 0.01);
    assert!(check
        .curve
        .windows(2)
        .all(|w| w[0].amplitude < w[1].amplitude));
}

#[test]
fn bad_requests_are_refused_with_their_reason() {
    let (aircraft, point, lin) = linearized("navion", 1000.0);
    let throttle = Input {
        control: Control::Throttle,
        shape: Shape::Step {
            amplitude: 0.1,
            start: 0.0,
        },
    };
    let options = ResponseOptions::default();
    let err = linear_response(&lin.models.lateral_beta, &[throttle], &options).unwrap_err();
    assert!(matches!(err, ResponseError::UnknownInput { .. }), "{err}");
    assert!(err.to_string().contains("aileron, rudder"), "{err}");
    let bad_step = ResponseOptions {
        duration: 1.0,
        dt: 0.0,
    };
    let err = linear_response(&lin.models.lateral_beta, &[], &bad_step).unwrap_err();
    assert!(err.to_string().contains("time step"), "{err}");
    // A 1 s RK4 step is outside RK4's stability region for the Navion's roll mode.
    let coarse = ResponseOptions {
        duration: 10.0,
        dt: 1.0,
    };
    let err = compare_responses(
        &aircraft,
        &point,
        &lin.models.lateral_beta,
        Axes::Stability,
        &[],
        &coarse,
    )
    .unwrap_err();
    assert!(matches!(err, ResponseError::TooStiff { .. }), "{err}");
    let err = transfer_function(&lin.models.lateral_beta, "q", "aileron").unwrap_err();
    assert!(err.to_string().contains("no state 'q'"), "{err}");
    let body = full_model(&aircraft, &point, Axes::Body);
    let err = transfer_functions(&body).unwrap_err();
    assert!(err.to_string().contains("small-disturbance"), "{err}");
}
