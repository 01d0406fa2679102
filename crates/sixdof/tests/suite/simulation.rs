//! Simulation against conservation laws and analytic solutions.

use approx::assert_relative_eq;
use sixdof::aircraft::MassProperties;
use sixdof::eom::state_derivative;
use sixdof::frames::{euler_to_dcm, mul_transpose};
use sixdof::simulate::integrators::rk4_step;
use sixdof::simulate::{simulate, Method, Options, SimulationWarning, StopReason, Tolerances};
use sixdof::{Controls, State};

use super::bodies::{inert_body, tumbling_mass};

const NO_CONTROLS: Controls<f64> = Controls {
    elevator: 0.0,
    aileron: 0.0,
    rudder: 0.0,
    throttle: 0.0,
    other: [0.0; sixdof::state::MAX_OTHER_CONTROLS],
};

fn options(duration: f64, dt: f64, method: Method) -> Options {
    Options {
        duration,
        dt,
        method,
        inputs: vec![],
    }
}

/// `(kinetic energy, inertial angular momentum)` of the tumbling body at a state.
fn energy_and_momentum(x: &State<f64>) -> (f64, [f64; 3]) {
    let m = tumbling_mass();
    let w = [x.p, x.q, x.r];
    let iw = [
        m.ixx * w[0] - m.ixz * w[2],
        m.iyy * w[1],
        -m.ixz * w[0] + m.izz * w[2],
    ];
    let v2 = x.u * x.u + x.v * x.v + x.w * x.w;
    // The rotor spins at constant speed relative to the body: its energy is constant
    // and left out; its momentum is part of H.
    let energy = 0.5 * (iw[0] * w[0] + iw[1] * w[1] + iw[2] * w[2]) + 0.5 * m.mass * v2;
    let h_body = [iw[0] + m.rotor_momentum[0], iw[1], iw[2]];
    let h_ned = mul_transpose(&euler_to_dcm(x.phi, x.theta, x.psi), &h_body);
    (energy, h_ned)
}

#[test]
fn torque_free_tumbling_conserves_energy_and_angular_momentum() {
    let body = inert_body(tumbling_mass(), 0.0);
    let x0 = State {
        u: 40.0,
        v: 5.0,
        w: -3.0,
        p: 0.8,
        q: -0.5,
        r: 1.1,
        phi: 0.3,
        theta: 0.2,
        psi: -0.7,
        altitude: 1000.0,
        ..State::zero()
    };
    let (e0, h0) = energy_and_momentum(&x0);
    for method in [
        Method::Rk4,
        Method::DormandPrince(Tolerances {
            rtol: 1e-12,
            atol: 1e-12,
        }),
    ] {
        let dt = if method == Method::Rk4 { 0.001 } else { 0.1 };
        let history = simulate(&body, &x0, &NO_CONTROLS, &options(100.0, dt, method)).unwrap();
        assert!(history.stop.is_none(), "{:?}", history.stop);
        let last = history.samples.last().unwrap();
        assert_relative_eq!(last.time, 100.0, epsilon = 1e-9);
        let (e, h) = energy_and_momentum(&last.state);
        let h_norm = (h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]).sqrt();
        assert!(
            ((e - e0) / e0).abs() < 1e-9,
            "{method:?}: energy {e} from {e0}"
        );
        for k in 0..3 {
            assert!(
                ((h[k] - h0[k]) / h_norm).abs() < 1e-9,
                "{method:?}: H[{k}] {} from {}",
                h[k],
                h0[k]
            );
        }
        // It really tumbles: the body rates changed a lot.
        assert!((last.state.p - x0.p).abs() > 0.05);
    }
}

#[test]
fn a_dragless_body_flies_the_parabola() {
    let g = 9.80665;
    let body = inert_body(tumbling_mass(), g);
    let (v0, climb, h0) = (50.0, 20.0, 3000.0);
    let x0 = State {
        u: v0,
        w: -climb,
        altitude: h0,
        psi: 0.5,
        ..State::zero()
    };
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(5.0, 0.01, Method::Rk4)).unwrap();
    for s in history.samples.iter().step_by(50) {
        let t = s.time;
        let along = v0 * t;
        assert_relative_eq!(s.state.north, along * 0.5f64.cos(), epsilon = 1e-9);
        assert_relative_eq!(s.state.east, along * 0.5f64.sin(), epsilon = 1e-9);
        assert_relative_eq!(
            s.state.altitude,
            h0 + climb * t - 0.5 * g * t * t,
            epsilon = 1e-9
        );
        // No moment: attitude stays; the body-axis velocity picks up g t downward.
        assert_relative_eq!(s.state.w, -climb + g * t, epsilon = 1e-9);
        assert_relative_eq!(s.state.theta, 0.0, epsilon = 1e-12);
    }
}

#[test]
fn euler_and_quaternion_propagation_agree() {
    // The same tumbling motion integrated in the Euler-angle form (state_derivative) and
    // in the simulator's quaternion form, away from theta = 90 deg.
    let body = inert_body(tumbling_mass(), 9.80665);
    let x0 = State {
        u: 60.0,
        p: 0.3,
        q: 0.1,
        r: -0.2,
        phi: 0.1,
        theta: 0.05,
        altitude: 5000.0,
        ..State::zero()
    };
    let dt = 0.002;
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(4.0, dt, Method::Rk4)).unwrap();
    let mut x = x0.to_array();
    let mut f = |_t: f64, y: &[f64; sixdof::state::MAX_STATES]| {
        state_derivative(&body, &State::from_array(y), &NO_CONTROLS).to_array()
    };
    for (i, sample) in history.samples.iter().enumerate().skip(1) {
        x = rk4_step(&mut f, (i - 1) as f64 * dt, &x, dt);
        let euler = State::from_array(&x);
        assert!(euler.theta.abs() < 1.2);
        for (a, b) in [
            (euler.phi, sample.state.phi),
            (euler.theta, sample.state.theta),
            (euler.psi, sample.state.psi),
            (euler.north, sample.state.north),
            (euler.altitude, sample.state.altitude),
        ] {
            assert_relative_eq!(a, b, epsilon = 1e-8);
        }
    }
}

#[test]
fn a_vertical_loop_passes_theta_90_degrees() {
    // Pitching at a constant rate with no forces and gravity turned off (no Ixz, no
    // rotor, so the spin about y is steady): theta passes +90 deg and the quaternion
    // carries the attitude through.
    let mass = MassProperties {
        ixz: 0.0,
        rotor_momentum: [0.0; 3],
        ..tumbling_mass()
    };
    let body = inert_body(mass, 0.0);
    let x0 = State {
        u: 50.0,
        q: 0.5,
        altitude: 2000.0,
        ..State::zero()
    };
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(8.0, 0.01, Method::Rk4)).unwrap();
    assert!(history.stop.is_none());
    let max_theta = history
        .samples
        .iter()
        .map(|s| s.state.theta)
        .fold(f64::MIN, f64::max);
    assert!(max_theta > 1.565, "max theta {max_theta}");
    // After pi rad of pitch (t = 2 pi s) it is upside down: phi = psi = 180 deg, theta ~ 0.
    let s = &history.samples[628];
    assert_relative_eq!(s.state.psi.abs(), std::f64::consts::PI, epsilon = 1e-3);
    assert!(s.state.theta.abs() < 2e-3);
    assert_relative_eq!(s.state.phi.abs(), std::f64::consts::PI, epsilon = 1e-3);
}

#[test]
fn a_falling_body_stops_at_the_ground_and_says_when() {
    let body = inert_body(tumbling_mass(), 9.80665);
    let x0 = State {
        u: 30.0,
        altitude: 100.0,
        ..State::zero()
    };
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(60.0, 0.01, Method::Rk4)).unwrap();
    let stop = history.stop.expect("it must hit the ground");
    assert_eq!(stop.reason, StopReason::Ground);
    // Free fall from 100 m: t = sqrt(2 h / g) = 4.516 s.
    assert_relative_eq!(stop.time, (200.0f64 / 9.80665).sqrt(), epsilon = 0.011);
    assert!(stop.to_string().contains("ground"));
}

#[test]
fn a_diverging_simulation_names_the_state_and_time() {
    // A huge step: RK4 on a fast spin blows up.
    let body = inert_body(tumbling_mass(), 0.0);
    let x0 = State {
        u: 30.0,
        p: 1e150,
        r: 1e150,
        altitude: 1000.0,
        ..State::zero()
    };
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(10.0, 1.0, Method::Rk4)).unwrap();
    let stop = history.stop.expect("it must diverge");
    assert!(stop.is_failure());
    let message = stop.to_string();
    assert!(
        message.contains("diverged") && message.contains("t = 0.000 s"),
        "{message}"
    );
}

#[test]
fn bad_options_are_refused() {
    let body = inert_body(tumbling_mass(), 0.0);
    let x0 = State {
        u: 30.0,
        altitude: 1000.0,
        ..State::zero()
    };
    let err = simulate(&body, &x0, &NO_CONTROLS, &options(10.0, 0.0, Method::Rk4)).unwrap_err();
    assert!(err.to_string().contains("time step"));
    // A start at rest is no bad option: it is flown, and without gravity stays at rest.
    let x0 = State { u: 0.0, ..x0 };
    let history = simulate(&body, &x0, &NO_CONTROLS, &options(10.0, 0.1, Method::Rk4)).unwrap();
    assert_eq!(history.samples.last().unwrap().state, x0);
}

#[test]
fn leaving_the_aerodynamic_data_is_reported_with_its_time() {
    // A hard pull on the F-16 takes alpha past its tables' 45 deg.
    let f16 = sixdof::aircraft::builtin::get("f16").unwrap();
    let spec = sixdof::trim::TrimSpec {
        altitude: 3000.0,
        airspeed: 120.0,
        condition: sixdof::trim::Condition::WingsLevel { gamma: 0.0 },
    };
    let point = sixdof::trim::trim(&f16, &spec).unwrap();
    let options = Options {
        inputs: vec!["elevator:step:-20deg:0.5s".parse().unwrap()],
        ..options(6.0, 0.01, Method::Rk4)
    };
    let history = simulate(&f16, &point.state, &point.controls, &options).unwrap();
    let warning = history
        .warnings
        .iter()
        .find(
            |w| matches!(w, SimulationWarning::OutsideData { what, .. } if what.contains("alpha")),
        )
        .expect("alpha leaves the data")
        .to_string();
    assert!(
        warning.starts_with("at t = ") && warning.contains("extrapolated"),
        "{warning}"
    );
    let t: f64 = warning["at t = ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let first = history
        .samples
        .iter()
        .find(|s| s.outputs.alpha > 45f64.to_radians())
        .unwrap();
    assert!((first.time - t).abs() < 1e-9);
}

// ---- The ground, the step, clipped controls, table units, unstable trims ----

use sixdof::aircraft::builtin;
use sixdof::linearize::{full_model, Axes};
use sixdof::lti::eigenvalues;
use sixdof::simulate::stiffness::{fastest_rate, jacobian, unstable_roots};
use sixdof::simulate::{clipped_controls, simulate_with_ground, Input, Shape};
use sixdof::trim::{trim, Condition, TrimSpec, TurnBy};
use sixdof::units::DEGREE;

fn reference_trim(name: &str, condition: Condition) -> (sixdof::Aircraft, sixdof::trim::TrimPoint) {
    let aircraft = builtin::get(name).unwrap();
    let spec = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition,
    };
    let point = trim(&aircraft, &spec).unwrap();
    (aircraft, point)
}

#[test]
fn a_sea_level_trim_is_not_a_crash_but_a_set_ground_is() {
    let (navion, point) = reference_trim("navion", Condition::WingsLevel { gamma: 0.0 });
    assert_eq!(point.state.altitude, 0.0);
    let options = Options {
        inputs: vec!["elevator:doublet:2deg:1s:1s".parse().unwrap()],
        ..options(20.0, 0.01, Method::Rk4)
    };
    let history = simulate(&navion, &point.state, &point.controls, &options).unwrap();
    assert!(history.stop.is_none(), "{:?}", history.stop);
    let lowest = history
        .samples
        .iter()
        .map(|s| s.state.altitude)
        .fold(f64::INFINITY, f64::min);
    // The nose-down half of the doublet takes it below sea level, in sea-level air.
    assert!(lowest < -1.0, "lowest {lowest}");
    // With the ground at sea level given, the same run stops there, at the first sample
    // below it.
    let grounded =
        simulate_with_ground(&navion, &point.state, &point.controls, &options, Some(0.0)).unwrap();
    let stop = grounded.stop.expect("it reaches the ground");
    assert_eq!(stop.reason, StopReason::Ground);
    let first_below = history
        .samples
        .iter()
        .find(|s| s.state.altitude < -1e-3)
        .unwrap();
    assert_relative_eq!(stop.time + 0.01, first_below.time, epsilon = 1e-9);
    // A start below a given ground is refused.
    let err = simulate_with_ground(
        &navion,
        &point.state,
        &point.controls,
        &options,
        Some(100.0),
    )
    .unwrap_err();
    assert!(err.to_string().contains("below the ground"), "{err}");
}

#[test]
fn a_step_longer_than_the_run_or_not_dividing_it_is_refused() {
    let body = inert_body(tumbling_mass(), 0.0);
    let x0 = State {
        u: 30.0,
        altitude: 1000.0,
        ..State::zero()
    };
    let err = simulate(&body, &x0, &NO_CONTROLS, &options(5.0, 10.0, Method::Rk4)).unwrap_err();
    assert!(
        err.to_string().contains("longer than the duration"),
        "{err}"
    );
    let err = simulate(&body, &x0, &NO_CONTROLS, &options(1.0, 0.3, Method::Rk4)).unwrap_err();
    assert!(err.to_string().contains("whole number"), "{err}");
}

#[test]
fn the_rk4_stability_limit_comes_from_the_fastest_root_of_the_jacobian() {
    // Two independent Jacobians of the same equations: the simulation's and the
    // linearization's full model (body axes) agree, and so their fastest roots.
    let (f16, point) = reference_trim("f16", Condition::WingsLevel { gamma: 0.0 });
    let a = jacobian(&f16, &point.state, &point.controls);
    let full = full_model(&f16, &point, Axes::Body).a;
    assert_eq!(a.shape(), full.shape());
    for (x, y) in a.iter().zip(full.iter()) {
        assert_relative_eq!(x, y, epsilon = 1e-12, max_relative = 1e-12);
    }
    let fastest = eigenvalues(&full)
        .iter()
        .fold(0.0f64, |m, l| m.max(l.norm()));
    assert_relative_eq!(
        fastest_rate(&f16, &point.state, &point.controls),
        fastest,
        max_relative = 1e-12
    );
    assert!(sixdof::simulate::stiffness::rk4_step_refusal(fastest, 2.4 / fastest).is_none());
    let refusal = sixdof::simulate::stiffness::rk4_step_refusal(fastest, 2.6 / fastest).unwrap();
    assert!(refusal.contains("too stiff"), "{refusal}");
}

#[test]
fn the_f16_turn_at_0_3_rad_per_s_has_its_unstable_root_and_departs_on_time() {
    let (f16, point) = reference_trim(
        "f16",
        Condition::Turn {
            by: TurnBy::Rate(0.3),
            gamma: 0.0,
            sideslip: sixdof::trim::Sideslip::Zero,
        },
    );
    let roots = unstable_roots(&f16, &point.state, &point.controls);
    let root = roots.first().expect("the turn is unstable");
    assert!(root.root.im.abs() < 1e-9, "a real root: {}", root.root);
    // The figure, +0.576 1/s, against the linearization's own eigenvalues.
    assert_relative_eq!(root.root.re, 0.576, epsilon = 5e-4);
    let largest = eigenvalues(&full_model(&f16, &point, Axes::Body).a)
        .iter()
        .fold(f64::NEG_INFINITY, |m, l| m.max(l.re));
    assert_relative_eq!(root.root.re, largest, max_relative = 1e-12);
    assert_relative_eq!(root.time_to_double, 2f64.ln() / root.root.re);
    assert_relative_eq!(root.time_to_visible, 1e13f64.ln() / root.root.re);
    // Held with no input, it leaves the trim (by 1 deg of alpha) within a few doubling
    // times of the predicted visible time, and not long before it.
    let history = simulate(
        &f16,
        &point.state,
        &point.controls,
        &options(80.0, 0.01, Method::Rk4),
    )
    .unwrap();
    let departure = history
        .samples
        .iter()
        .find(|s| (s.outputs.alpha - point.outputs.alpha).abs() > DEGREE)
        .map(|s| s.time)
        .expect("it departs within 80 s");
    assert!(
        departure > 0.5 * root.time_to_visible
            && departure < root.time_to_visible + 10.0 * root.time_to_double,
        "departure at {departure} s, predicted visible at {} s",
        root.time_to_visible
    );
}

#[test]
fn clipped_controls_say_which_when_and_by_how_much() {
    let (navion, point) = reference_trim("navion", Condition::WingsLevel { gamma: 0.0 });
    let [_, hi] = navion
        .controls
        .limits(sixdof::aircraft::ControlRole::Elevator);
    let input = Input {
        control: sixdof::simulate::Control::Elevator,
        shape: Shape::Pulse {
            amplitude: hi + 5.0 * DEGREE,
            start: 1.0,
            width: 2.0,
        },
    };
    let times: Vec<f64> = (0..=500).map(|k| k as f64 * 0.01).collect();
    let clips = clipped_controls(
        &navion,
        &point.controls,
        std::slice::from_ref(&input),
        &times,
    );
    assert_eq!(clips.len(), 1);
    let clip = &clips[0];
    assert_eq!((clip.control.as_str(), clip.bound), ("elevator", "maximum"));
    assert_relative_eq!(clip.first, 1.0, epsilon = 1e-12);
    assert_relative_eq!(clip.last, 2.99, epsilon = 1e-9);
    assert_relative_eq!(
        clip.excess,
        point.controls.elevator + 5.0 * DEGREE,
        epsilon = 1e-12
    );
    // The simulation reports it among its warnings.
    let options = Options {
        inputs: vec![input],
        ..options(5.0, 0.01, Method::Rk4)
    };
    let history = simulate(&navion, &point.state, &point.controls, &options).unwrap();
    assert!(
        history.warnings.iter().any(
            |w| matches!(w, SimulationWarning::Clipped(c) if c.control == "elevator")
                && w.to_string().contains("elevator input was clipped")
        ),
        "{:?}",
        history.warnings
    );
}

#[test]
fn a_table_input_is_read_in_the_unit_it_states() {
    let dir = std::env::temp_dir().join(format!("sixdof-table-{}", std::process::id()));
    // A directory left by an earlier run with the same process id holds its files.
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let value = |text: &str| match text.parse::<Input>().unwrap().shape {
        Shape::Table(points) => points[1].1,
        other => panic!("{other:?}"),
    };
    let deg = write("deg.csv", "time,elevator (deg)\n0,0\n1,2\n");
    let plain = write("plain.csv", "0,0\n1,2\n");
    assert_relative_eq!(value(&format!("elevator:table:{deg}")), 2.0 * DEGREE);
    assert_relative_eq!(value(&format!("elevator:table:{plain}:deg")), 2.0 * DEGREE);
    assert_relative_eq!(value(&format!("elevator:table:{plain}")), 2.0);
    let err = format!("elevator:table:{deg}:rad")
        .parse::<Input>()
        .unwrap_err();
    assert!(err.to_string().contains("another unit"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}
