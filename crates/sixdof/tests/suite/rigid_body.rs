//! A vehicle of mass alone (an aircraft file with `[mass]` and no `[aero]`), and zero
//! airspeed: the air angles defined at rest, a right-hand side that stays finite there,
//! and rigid-body motion against its analytic solutions.

use approx::assert_relative_eq;
use num_dual::{Dual64, DualSVec64};
use sixdof::aircraft::file::{parse, FileError};
use sixdof::aircraft::{builtin, Aerodynamics, Propulsion};
use sixdof::eom::state_derivative;
use sixdof::frames::air_angles;
use sixdof::simulate::stiffness::jacobian;
use sixdof::simulate::{simulate, Method, Options};
use sixdof::units::STANDARD_GRAVITY;
use sixdof::{Aircraft, Controls, State};

/// A mass-only aircraft file with these inertias (kg m^2) and a 1 kg mass.
fn body(ixx: f64, iyy: f64, izz: f64, ixz: f64) -> Aircraft {
    let text = format!(
        "name = \"body\"\nsource = \"test\"\n[mass]\nmass = 1.0\nixx = {ixx}\niyy = {iyy}\nizz = {izz}\nixz = {ixz}\n"
    );
    parse(&text, "body.toml").unwrap()
}

fn sphere() -> Aircraft {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/examples/sphere.toml"
    );
    sixdof::aircraft::file::load(std::path::Path::new(path)).unwrap()
}

fn rk4(duration: f64, dt: f64) -> Options {
    Options {
        duration,
        dt,
        method: Method::Rk4,
        inputs: vec![],
    }
}

fn at_rest(altitude: f64) -> State<f64> {
    State {
        altitude,
        ..State::zero()
    }
}

#[test]
fn a_file_with_mass_alone_is_a_rigid_body_under_gravity() {
    let sphere = sphere();
    assert_eq!(sphere.aerodynamics, Aerodynamics::None);
    assert_eq!(sphere.propulsion, Propulsion::None);
    assert!(sphere.controls.defs().is_empty());
    // 1 slug and 3.6 slug ft^2 (NASA TM-2015-218675, cannonball_inertia.dml).
    assert_relative_eq!(sphere.mass.mass, sixdof::units::SLUG, max_relative = 1e-12);
    assert_relative_eq!(
        sphere.mass.ixx,
        3.6 * sixdof::units::SLUG_FT2,
        max_relative = 1e-9
    );
    assert_eq!(sphere.mass.ixx, sphere.mass.izz);
    // No loads at any motion: only gravity accelerates it.
    let x = State {
        u: 40.0,
        v: -3.0,
        w: 5.0,
        p: 0.2,
        altitude: 500.0,
        ..State::zero()
    };
    let xdot = state_derivative(&sphere, &x, &Controls::zero());
    // u' = -g sin(theta) - q w + r v = 0 at theta = q = r = 0; w' = g cos(theta) + q u - p v.
    assert_eq!(xdot.u, 0.0);
    assert_relative_eq!(xdot.w, STANDARD_GRAVITY - 0.2 * -3.0, epsilon = 1e-12);
    assert_relative_eq!(xdot.v, 0.2 * 5.0, epsilon = 1e-12);
}

#[test]
fn a_mass_only_file_refuses_what_it_cannot_act_through() {
    let head =
        "name = \"b\"\nsource = \"t\"\n[mass]\nmass = 1.0\nixx = 1.0\niyy = 1.0\nizz = 1.0\n";
    let refused = |extra: &str| match parse(&format!("{head}{extra}"), "b.toml") {
        Err(FileError::Invalid {
            line,
            field,
            message,
            ..
        }) => (line, field, message),
        other => panic!("{extra}: {other:?}"),
    };
    let (line, field, message) = refused("[propulsion]\nmax_thrust = 100.0\n");
    assert_eq!((line, field.as_str()), (9, "propulsion.max_thrust"));
    assert!(message.contains("[propulsion] needs [aero]"), "{message}");
    let (line, field, message) = refused("[controls]\nelevator = [-0.3, 0.3]\n");
    assert_eq!((line, field.as_str()), (9, "controls.elevator"));
    assert!(message.contains("[controls] needs [aero]"), "{message}");
    // With [aero], the geometry is still required.
    let navion = builtin::text("navion").unwrap();
    let start = navion.find("[geometry]").unwrap();
    let end = navion[start..].find("[aero]").unwrap() + start;
    let without = format!("{}{}", &navion[..start], &navion[end..]);
    match parse(&without, "n.toml") {
        Err(FileError::Invalid { field, message, .. }) => {
            assert_eq!(field, "geometry");
            assert!(message.contains("missing field `geometry`"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    // A geometry may be given without aerodynamics: it is kept, and nothing reads it.
    let with_geometry = parse(
        &format!("{head}[geometry]\nwing_area = 2.0\nspan = 3.0\nchord = 0.5\n"),
        "b.toml",
    )
    .unwrap();
    assert_eq!(with_geometry.geometry.span, 3.0);
}

#[test]
fn trim_refuses_a_body_without_aerodynamics() {
    let spec = sixdof::trim::TrimSpec {
        altitude: 1000.0,
        airspeed: 50.0,
        condition: sixdof::trim::Condition::WingsLevel { gamma: 0.0 },
    };
    let err = sixdof::trim::trim(&sphere(), &spec)
        .unwrap_err()
        .to_string();
    assert!(err.contains("sphere has no aerodynamics"), "{err}");
}

#[test]
fn a_body_dropped_from_rest_falls_g_t_squared_over_two() {
    let sphere = sphere();
    let h0 = 9144.0;
    let history = simulate(&sphere, &at_rest(h0), &Controls::zero(), &rk4(10.0, 0.01)).unwrap();
    assert!(history.stop.is_none());
    let g = sphere.environment.gravity;
    for s in &history.samples {
        let t = s.time;
        // RK4 integrates a quadratic exactly: only rounding remains.
        assert_relative_eq!(s.state.altitude, h0 - g * t * t / 2.0, epsilon = 1e-8);
        // Level attitude: body w is the down velocity.
        assert_relative_eq!(s.state.w, g * t, epsilon = 1e-9);
        assert_eq!(s.state.u, 0.0);
        assert_eq!(s.state.theta, 0.0);
        assert!(s.outputs.alpha.is_finite() && s.outputs.beta == 0.0);
    }
    // At rest the air angles are defined as 0; falling, the air comes from below.
    assert_eq!(history.samples[0].outputs.alpha, 0.0);
    assert_relative_eq!(
        history.samples[1].outputs.alpha,
        std::f64::consts::FRAC_PI_2,
        epsilon = 1e-12
    );
}

/// `(|H|, T)`: the angular momentum magnitude and rotational kinetic energy of a body
/// with `I = [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]]` turning at `[p, q, r]`.
fn momentum_and_energy(a: &Aircraft, x: &State<f64>) -> (f64, f64) {
    let m = &a.mass;
    let h = [
        m.ixx * x.p - m.ixz * x.r,
        m.iyy * x.q,
        m.izz * x.r - m.ixz * x.p,
    ];
    let energy = 0.5 * (h[0] * x.p + h[1] * x.q + h[2] * x.r);
    ((h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt(), energy)
}

#[test]
fn a_torque_free_asymmetric_body_keeps_its_angular_momentum_and_energy() {
    let body = body(1.0, 2.0, 3.0, 0.4);
    let start = State {
        p: 0.6,
        q: 1.1,
        r: -0.8,
        ..at_rest(9000.0)
    };
    let history = simulate(&body, &start, &Controls::zero(), &rk4(30.0, 0.01)).unwrap();
    assert!(history.stop.is_none());
    let (h0, e0) = momentum_and_energy(&body, &start);
    let mut moved = 0.0f64;
    for s in &history.samples {
        let (h, e) = momentum_and_energy(&body, &s.state);
        assert_relative_eq!(h, h0, max_relative = 1e-10);
        assert_relative_eq!(e, e0, max_relative = 1e-10);
        moved = moved.max((s.state.q - start.q).abs());
    }
    // The rates do change (an asymmetric body tumbles): the test is not of a still body.
    assert!(moved > 0.1, "{moved}");
}

#[test]
fn an_axisymmetric_body_precesses_at_the_euler_rate() {
    // Ixx = Iyy: r stays constant and (p, q) turn at Omega = (Izz - Ixx)/Ixx r:
    // p' = -Omega q, q' = Omega p.
    let (ixx, izz) = (2.0, 3.0);
    let body = body(ixx, ixx, izz, 0.0);
    let (p0, q0, r0) = (0.3, -0.2, 1.5);
    let start = State {
        p: p0,
        q: q0,
        r: r0,
        ..at_rest(9000.0)
    };
    let history = simulate(&body, &start, &Controls::zero(), &rk4(30.0, 0.01)).unwrap();
    let omega = (izz - ixx) / ixx * r0;
    // RK4's phase error, about (Omega dt)^5 / 120 a step, reaches some 1e-10 rad/s by 30 s.
    for s in &history.samples {
        let (sin, cos) = (omega * s.time).sin_cos();
        assert_relative_eq!(s.state.p, p0 * cos - q0 * sin, epsilon = 1e-9);
        assert_relative_eq!(s.state.q, q0 * cos + p0 * sin, epsilon = 1e-9);
        assert_relative_eq!(s.state.r, r0, epsilon = 1e-12);
    }
}

/// Every value and derivative part of `x` finite.
fn finite(x: DualSVec64<3>, parts: impl Fn(&DualSVec64<3>) -> Vec<f64>) -> bool {
    x.re.is_finite() && parts(&x).iter().all(|v| v.is_finite())
}

fn dual3(x: [f64; 3]) -> [DualSVec64<3>; 3] {
    std::array::from_fn(|i| DualSVec64::<3>::from_re(x[i]).derivative(i))
}

fn eps3(x: &DualSVec64<3>) -> Vec<f64> {
    x.eps
        .0
        .as_ref()
        .map_or(vec![0.0; 3], |e| e.iter().copied().collect())
}

#[test]
fn the_air_angles_are_defined_at_rest_and_at_tiny_speeds() {
    // At rest: zero, in f64 and with derivative parts (no NaN).
    assert_eq!(air_angles(0.0, 0.0, 0.0), (0.0, 0.0, 0.0));
    let [u, v, w] = dual3([0.0; 3]);
    let (va, a, b) = air_angles(u, v, w);
    for x in [va, a, b] {
        assert_eq!(x.re, 0.0);
        assert!(finite(x, eps3));
    }
    let d = Dual64::from_re(0.0).derivative();
    let (va, a, b) = air_angles(d, d, d);
    assert!([va, a, b].iter().all(|x| x.re == 0.0 && x.eps.is_finite()));

    // 1e-300 m/s: the angles of the direction, not 0/0.
    let tiny = 1e-300;
    let (va, a, b) = air_angles(tiny, tiny, tiny);
    assert_relative_eq!(va, 3f64.sqrt() * tiny, max_relative = 1e-15);
    assert_relative_eq!(a, std::f64::consts::FRAC_PI_4, epsilon = 1e-15);
    assert_relative_eq!(b, (1.0 / 3f64.sqrt()).asin(), epsilon = 1e-15);
    // d alpha / d w = u / (u^2 + w^2) = 1/(2 tiny), finite; dV/du = u/V = 1/sqrt(3).
    let [u, v, w] = dual3([tiny; 3]);
    let (va, a, b) = air_angles(u, v, w);
    assert!(finite(va, eps3) && finite(a, eps3) && finite(b, eps3));
    assert_relative_eq!(eps3(&va)[0], 1.0 / 3f64.sqrt(), max_relative = 1e-12);
    assert_relative_eq!(eps3(&a)[2], 0.5 / tiny, max_relative = 1e-12);
    let (va, a, b) = air_angles(
        Dual64::from_re(tiny).derivative(),
        Dual64::from_re(0.0),
        Dual64::from_re(0.0),
    );
    assert_eq!((va.re, a.re, b.re), (tiny, 0.0, 0.0));
    assert_relative_eq!(va.eps, 1.0, max_relative = 1e-15);

    // Sideways alone: alpha 0, beta +-90 deg, finite derivative parts.
    let [u, v, w] = dual3([0.0, -7.0, 0.0]);
    let (va, a, b) = air_angles(u, v, w);
    assert_eq!((va.re, a.re), (7.0, 0.0));
    assert_relative_eq!(b.re, -std::f64::consts::FRAC_PI_2);
    assert!(finite(a, eps3) && finite(b, eps3));

    // Ordinary speeds: the formulas of theory.md, exactly.
    let (u, v, w): (f64, f64, f64) = (60.0, -4.0, 7.0);
    let (va, a, b) = air_angles(u, v, w);
    let v_plain = (u * u + v * v + w * w).sqrt();
    assert_eq!((va, a, b), (v_plain, w.atan2(u), (v / v_plain).asin()));
}

/// Every state of the derivative and every entry of the Jacobian finite.
fn check_finite_at(aircraft: &Aircraft, x: &State<f64>, controls: &Controls<f64>) {
    let xdot = state_derivative(aircraft, x, controls).to_array();
    assert!(
        xdot.iter().all(|v| v.is_finite()),
        "{}: {xdot:?}",
        aircraft.name
    );
    let a = jacobian(aircraft, x, controls);
    assert!(
        a.iter().all(|v| v.is_finite()),
        "{} at u = w = {} m/s: {:?}",
        aircraft.name,
        x.u,
        a.column(0).as_slice()
    );
}

#[test]
fn the_right_hand_side_is_finite_at_zero_and_tiny_airspeed_for_every_builtin() {
    for name in builtin::names() {
        let aircraft = builtin::get(name).unwrap();
        let mut controls = aircraft.controls.settings();
        controls.throttle = 0.5;
        for speed in [0.0, 1e-300, 1e-8, 1e-5, 0.5] {
            let x = State {
                u: speed,
                w: speed,
                p: 0.2,
                q: -0.1,
                r: 0.3,
                altitude: 1000.0,
                internal: aircraft.initial_internal(),
                ..State::zero()
            };
            check_finite_at(&aircraft, &x, &controls);
        }
    }
}

#[test]
fn at_rest_the_aerodynamic_loads_vanish_and_the_propeller_holds_its_one_metre_per_second_thrust() {
    // The Navion at rest: qbar = 0, so no aerodynamic force or moment even with rates
    // (the rate terms p b/2V are 0 there). Its constant-power thrust T = throttle T_max
    // V_ref / V is held at V = 1 m/s: 0.5 * 2279.7 N * 53.6448 / 1.
    let navion = builtin::get("navion").unwrap();
    let x = State {
        p: 0.2,
        q: -0.1,
        r: 0.3,
        ..at_rest(0.0)
    };
    let controls = Controls {
        throttle: 0.5,
        ..Controls::zero()
    };
    let (_, d) = sixdof::eom::state_derivative_and_dynamics(&navion, &x, &controls);
    let thrust = 0.5 * 2279.7 * 53.6448;
    assert_relative_eq!(d.force[0], thrust, max_relative = 1e-12);
    assert_eq!(&d.force[1..], &[0.0, 0.0]);
    assert_eq!(d.moment, [0.0; 3]);
    assert_eq!(d.alpha_dot, 0.0);
}

#[test]
fn an_aircraft_that_needs_airflow_falls_from_rest_with_finite_states() {
    let navion = builtin::get("navion").unwrap();
    let history = simulate(
        &navion,
        &at_rest(1000.0),
        &Controls::zero(),
        &rk4(1.0, 0.01),
    )
    .unwrap();
    assert!(history.stop.is_none());
    for s in &history.samples {
        assert!(s.state.to_array().iter().all(|x| x.is_finite()));
    }
    let last = history.samples.last().unwrap();
    // It falls; lift and drag, growing with the speed, slow it below free fall.
    let free_fall = 0.5 * STANDARD_GRAVITY;
    let fallen = 1000.0 - last.state.altitude;
    assert!(fallen > 0.5 * free_fall && fallen < free_fall, "{fallen}");
}

#[test]
fn a_thrust_growing_with_a_fractional_power_of_the_speed_is_zero_at_rest_without_nan() {
    // T ~ (V / V_ref)^0.5: 0 at rest, where the slope of the power is infinite.
    let mut navion = builtin::get("navion").unwrap();
    let Propulsion::Thrust(thrust) = &mut navion.propulsion else {
        panic!("the Navion has a thrust model");
    };
    thrust.speed_exponent = 0.5;
    let controls = Controls {
        throttle: 1.0,
        ..Controls::zero()
    };
    let (_, d) = sixdof::eom::state_derivative_and_dynamics(&navion, &at_rest(0.0), &controls);
    assert_eq!(d.force, [0.0; 3]);
    check_finite_at(&navion, &at_rest(0.0), &controls);
    // At a quarter of the reference speed, half the full thrust.
    let x = State {
        u: 53.6448 / 4.0,
        ..at_rest(0.0)
    };
    let (_, d) = sixdof::eom::state_derivative_and_dynamics(&navion, &x, &controls);
    let (_, d_glide) = sixdof::eom::state_derivative_and_dynamics(&navion, &x, &Controls::zero());
    assert_relative_eq!(
        d.force[0] - d_glide.force[0],
        0.5 * 2279.7,
        max_relative = 1e-12
    );
}
