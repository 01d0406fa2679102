//! The F-16 of Stevens & Lewis (`aircraft::f16`, `builtin::f16`) against the book's
//! published check case, and its exact Jacobian against central differences.

use nalgebra::SVector;
use num_dual::{jacobian, DualSVec64};
use sixdof::aircraft::builtin::{self, F16Options};
use sixdof::aircraft::{Aerodynamics, ForceModel, Propulsion};
use sixdof::atmosphere::Atmosphere;
use sixdof::eom::state_derivative;
use sixdof::state::padded;
use sixdof::state::{Controls, State, MAX_STATES};
use sixdof::units::{DEGREE, FOOT};

/// The book's check case: Stevens & Lewis (2003), Table 3.5-2, as given in the shared
/// data README (`aircraft/f16/README.md` cites it).
pub(super) mod check_case {
    /// VT ft/s, alpha rad, beta rad.
    pub const AIR: [f64; 3] = [500.0, 0.5, -0.2];
    /// phi, theta, psi, rad.
    pub const ATTITUDE: [f64; 3] = [-1.0, 1.0, -1.0];
    /// p, q, r, rad/s.
    pub const RATES: [f64; 3] = [0.7, -0.8, 0.9];
    /// north, east, altitude, ft.
    pub const POSITION: [f64; 3] = [1000.0, 900.0, 10_000.0];
    /// Power, percent.
    pub const POWER: f64 = 90.0;
    /// Throttle, then de, da, dr in degrees.
    pub const CONTROLS: [f64; 4] = [0.9, 20.0, -15.0, -20.0];
    /// The published derivatives, in the book's order: VT' (ft/s^2), alpha', beta'
    /// (rad/s), phi', theta', psi' (rad/s), p', q', r' (rad/s^2), north', east', h'
    /// (ft/s), P' (percent/s).
    pub const DERIVATIVES: [(&str, f64); 13] = [
        ("VT'", -75.23724),
        ("alpha'", -0.8813491),
        ("beta'", -0.4759990),
        ("phi'", 2.505734),
        ("theta'", 0.3250820),
        ("psi'", 2.145926),
        ("p'", 12.62679),
        ("q'", 0.9649671),
        ("r'", 0.5809759),
        ("north'", 342.4439),
        ("east'", -266.7707),
        ("h'", 248.1241),
        ("P'", -58.68999),
    ];
}

/// sixdof's state from the book's `VT alpha beta` (ft/s, rad) and the rest.
pub(super) fn state_from_air_data(
    [vt_ft, alpha, beta]: [f64; 3],
    [phi, theta, psi]: [f64; 3],
    [p, q, r]: [f64; 3],
    [north_ft, east_ft, altitude_ft]: [f64; 3],
    power: f64,
) -> State<f64> {
    let vt = vt_ft * FOOT;
    State {
        u: vt * alpha.cos() * beta.cos(),
        v: vt * beta.sin(),
        w: vt * alpha.sin() * beta.cos(),
        p,
        q,
        r,
        phi,
        theta,
        psi,
        north: north_ft * FOOT,
        east: east_ft * FOOT,
        altitude: altitude_ft * FOOT,
        internal: padded(&[power]),
    }
}

/// sixdof's controls from the book's throttle and `de da dr` in degrees: the same signs
/// (see `aircraft::f16`).
pub(super) fn controls_from_book([throttle, de, da, dr]: [f64; 4]) -> Controls<f64> {
    Controls::new(de * DEGREE, da * DEGREE, dr * DEGREE, throttle)
}

/// The book's derivatives from sixdof's: `VT' = (u u' + v v' + w w')/VT`,
/// `alpha' = (u w' - w u')/(u^2 + w^2)`, `beta' = (VT v' - v VT')/(VT^2 cos beta)`,
/// lengths back in feet.
pub(super) fn book_derivatives(x: &State<f64>, xd: &State<f64>) -> [f64; 13] {
    let vt = (x.u * x.u + x.v * x.v + x.w * x.w).sqrt();
    let vt_dot = (x.u * xd.u + x.v * xd.v + x.w * xd.w) / vt;
    let alpha_dot = (x.u * xd.w - x.w * xd.u) / (x.u * x.u + x.w * x.w);
    let beta = (x.v / vt).asin();
    let beta_dot = (vt * xd.v - x.v * vt_dot) / (vt * vt * beta.cos());
    [
        vt_dot / FOOT,
        alpha_dot,
        beta_dot,
        xd.phi,
        xd.theta,
        xd.psi,
        xd.p,
        xd.q,
        xd.r,
        xd.north / FOOT,
        xd.east / FOOT,
        xd.altitude / FOOT,
        xd.internal[0],
    ]
}

#[test]
fn the_books_check_case_is_reproduced() {
    use check_case::*;
    let f16 = builtin::f16(&F16Options {
        xcg: 0.4,
        atmosphere: Atmosphere::StevensLewis,
    });
    let x = state_from_air_data(AIR, ATTITUDE, RATES, POSITION, POWER);
    let xd = state_derivative(&f16, &x, &controls_from_book(CONTROLS));
    let ours = book_derivatives(&x, &xd);
    let mut failures = Vec::new();
    for ((name, published), ours) in DERIVATIVES.iter().zip(ours) {
        // The book computes p', q', r' with inertia constants rounded to four digits;
        // from the inertia tensor they differ by up to 2e-4 (shared README).
        let tolerance = if ["p'", "q'", "r'"].contains(name) {
            5e-4
        } else {
            1e-6
        };
        let error = (ours - published).abs() / published.abs();
        println!("{name:7} published {published:>12} ours {ours:>16.9} relative error {error:.2e}");
        if error > tolerance {
            failures.push(format!(
                "{name}: {ours} vs {published}, {error:.2e} > {tolerance:e}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Inputs of the Jacobian: the states, then the 4 controls.
const N: usize = MAX_STATES + 4;

/// `x' = f(x, u)` as a function of the inputs (states, then controls).
fn rhs<T: sixdof::Scalar>(aircraft: &sixdof::Aircraft, z: &[T; N]) -> [T; MAX_STATES] {
    let mut x = [T::zero(); MAX_STATES];
    x.copy_from_slice(&z[..MAX_STATES]);
    let c = Controls::new(
        z[MAX_STATES],
        z[MAX_STATES + 1],
        z[MAX_STATES + 2],
        z[MAX_STATES + 3],
    );
    state_derivative(aircraft, &State::from_array(&x), &c).to_array()
}

/// Exact (dual-number) and central-difference Jacobians at `z`, compared entry by
/// entry; returns the largest error relative to the entry's own size, or, for entries
/// much smaller than the largest of their row, to 1e-3 of that (central differences
/// cannot resolve an entry below the row's rounding noise).
fn jacobian_error(aircraft: &sixdof::Aircraft, z: [f64; N]) -> f64 {
    let (_, exact) = jacobian(
        |v: SVector<DualSVec64<N>, N>| {
            let z: [DualSVec64<N>; N] = std::array::from_fn(|i| v[i]);
            SVector::<DualSVec64<N>, MAX_STATES>::from(rhs(aircraft, &z))
        },
        &SVector::<f64, N>::from(z),
    );
    let mut worst: f64 = 0.0;
    let mut numeric = [[0.0; N]; MAX_STATES];
    for j in 0..N {
        let h = 1e-5 * z[j].abs().max(1.0);
        let (mut plus, mut minus) = (z, z);
        plus[j] += h;
        minus[j] -= h;
        let (fp, fm) = (rhs(aircraft, &plus), rhs(aircraft, &minus));
        for i in 0..MAX_STATES {
            numeric[i][j] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    for (i, row) in numeric.iter().enumerate() {
        let scale = (0..N).fold(0.0_f64, |m, j| m.max(exact[(i, j)].abs()));
        for (j, &fd) in row.iter().enumerate() {
            let e = exact[(i, j)];
            let error = (e - fd).abs() / e.abs().max(1e-3 * scale).max(1e-12);
            if error > 1e-6 {
                println!("d x'[{i}] / d z[{j}]: exact {e:e}, central {fd:e}, {error:.1e}");
            }
            worst = worst.max(error);
        }
    }
    worst
}

/// A state whose alpha, beta, surfaces, Mach and altitude all lie strictly inside
/// table cells, at a power above 50 % (or below, with the lag's `rtau` in its
/// sloping part).
fn inside_cells(power: f64, throttle: f64) -> [f64; N] {
    let x = state_from_air_data(
        [430.0, 7.3 * DEGREE, 3.7 * DEGREE],
        [0.2, 0.15, 0.3],
        [0.1, -0.05, 0.08],
        [120.0, -340.0, 12_345.0],
        power,
    );
    let c = controls_from_book([throttle, -3.1, 2.3, -4.4]);
    let mut z = [0.0; N];
    z[..MAX_STATES].copy_from_slice(&x.to_array());
    z[MAX_STATES..].copy_from_slice(&c.to_array());
    z
}

#[test]
fn the_exact_jacobian_agrees_with_central_differences_inside_the_cells() {
    let f16 = builtin::f16(&F16Options {
        xcg: 0.3,
        atmosphere: Atmosphere::StevensLewis,
    });
    for (power, throttle) in [(63.7, 0.8), (30.0, 0.9), (20.0, 0.4)] {
        let error = jacobian_error(&f16, inside_cells(power, throttle));
        println!("power {power}, throttle {throttle}: worst relative error {error:.2e}");
        assert!(error < 1e-6, "power {power}: {error:e}");
    }
}

#[test]
fn the_daveml_f16s_exact_jacobian_agrees_with_central_differences_inside_the_cells() {
    // The same state on NASA's DAVE-ML F-16, its engine below and above military power
    // (it has no power state: the state's power is ignored).
    let nasa = builtin::get("f16-nesc").unwrap();
    for throttle in [0.4, 0.8] {
        let error = jacobian_error(&nasa, inside_cells(0.0, throttle));
        assert!(error < 1e-6, "throttle {throttle}: {error:e}");
    }
}

#[test]
fn at_a_breakpoint_the_exact_derivative_is_the_right_hand_one() {
    let f16 = builtin::f16(&F16Options::default());
    // Zero elevator is a breakpoint of CX(alpha, de) and Cm(alpha, de).
    let mut z = inside_cells(63.7, 0.8);
    z[MAX_STATES] = 0.0;
    let (_, exact) = jacobian(
        |v: SVector<DualSVec64<N>, N>| {
            let z: [DualSVec64<N>; N] = std::array::from_fn(|i| v[i]);
            SVector::<DualSVec64<N>, MAX_STATES>::from(rhs(&f16, &z))
        },
        &SVector::<f64, N>::from(z),
    );
    let q_dot = |de: f64| {
        let mut z = z;
        z[MAX_STATES] = de;
        rhs(&f16, &z)[4]
    };
    let h = 1e-7;
    let right = (q_dot(h) - q_dot(0.0)) / h;
    let left = (q_dot(0.0) - q_dot(-h)) / h;
    let exact = exact[(4, MAX_STATES)];
    println!("dq'/d elevator at 0: exact {exact}, right {right}, left {left}");
    assert!((exact - right).abs() < 1e-6 * exact.abs());
    assert!((exact - left).abs() > 1e-3 * exact.abs());
}

#[test]
fn table_lookups_at_breakpoints_return_the_table_values() {
    let f16 = builtin::f16(&F16Options::default());
    let Aerodynamics::F16(a) = &f16.aerodynamics else {
        panic!("the f16 has table aerodynamics");
    };
    let Propulsion::F16Engine(e) = &f16.propulsion else {
        panic!("the f16 has its engine");
    };
    let two_d = [
        &a.cx, &a.cm, &a.cl, &a.cn, &a.dlda, &a.dldr, &a.dnda, &a.dndr, &e.idle, &e.mil, &e.max,
    ];
    for t in two_d {
        for (i, &r) in t.rows().iter().enumerate() {
            for (j, &c) in t.columns().iter().enumerate() {
                assert_eq!(t.eval(r, c), t.value(i, j), "{} at ({r}, {c})", t.name());
            }
        }
    }
    let d = &a.damping;
    for t in [
        &a.cz, &d.cxq, &d.cyr, &d.cyp, &d.czq, &d.clr, &d.clp, &d.cmq, &d.cnr, &d.cnp,
    ] {
        for (&x, &y) in t.breakpoints().iter().zip(t.values()) {
            assert_eq!(t.eval(x), y, "{} at {x}", t.name());
        }
    }
    // Orientation: entries read off the files (rows de or beta, columns alpha there).
    assert_eq!(a.cx.eval(-10.0, -24.0), -0.099);
    assert_eq!(a.cm.eval(45.0, 24.0), -0.005);
    assert_eq!(a.dnda.eval(-5.0, -30.0), -0.027);
    assert_eq!(a.cz.eval(45.0), -2.229);
    assert_eq!(d.cnp.eval(25.0), 0.15);
    assert_eq!(e.max.eval(1.0, 50_000.0), 5057.0);
}

#[test]
fn the_f16_is_a_builtin_with_the_books_constants() {
    assert!(builtin::names().contains(&"f16"));
    let f16 = builtin::get("f16").expect("f16 is built in");
    assert_eq!(f16, builtin::load("f16").unwrap());
    assert_eq!(f16, builtin::f16(&F16Options::default()));
    assert_eq!(f16.name, "f16");
    assert_eq!(f16.class.as_deref(), Some("IV"));
    assert_eq!(f16.internal_states(), [("power", "percent")]);
    assert_eq!(f16.environment.atmosphere, Atmosphere::Us1976);
    assert!((f16.environment.gravity - 32.17 * FOOT).abs() < 1e-12);
    assert!(f16.mass.check().is_ok());
    // The weight of the check case, 20 490.4459 lbf (mass 636.94 slug at 32.17 ft/s^2).
    let weight_lbf = f16.weight() / sixdof::units::POUND_FORCE;
    assert!((weight_lbf - 20_490.445_9).abs() < 1e-7, "{weight_lbf}");
    assert!((f16.mass.mass / sixdof::units::SLUG - 636.94).abs() < 0.005);
    let range = f16.aerodynamics.data_range();
    assert_eq!(range.alpha, [-10.0 * DEGREE, 45.0 * DEGREE]);
    assert_eq!(range.beta, [-30.0 * DEGREE, 30.0 * DEGREE]);
    assert_eq!(range.mach, [0.0, 1.0]);
    // In equilibrium the power is the commanded power, and does not move.
    let c = controls_from_book([0.6, 0.0, 0.0, 0.0]);
    let flight = sixdof::eom::flight_state(&f16, &[150.0, 0.0, 0.0], &[0.0; 3], 1000.0, &[0.0; 3]);
    let power = f16
        .internal_equilibrium(&flight, &c, &[0.0; sixdof::state::MAX_INTERNAL_STATES])
        .0[0];
    assert!((power - 0.6 * 64.94).abs() < 1e-12);
    let x = State {
        u: 150.0,
        altitude: 1000.0,
        internal: padded(&[power]),
        ..State::zero()
    };
    assert_eq!(state_derivative(&f16, &x, &c).internal[0], 0.0);
    // Thrust along body x only: no moment from the engine at zero rates.
    let flight = sixdof::eom::flight_state(&f16, &[150.0, 0.0, 0.0], &[0.0; 3], 1000.0, &[0.0; 3]);
    let loads = f16.propulsion.loads(&f16.geometry, &flight, &c, &[power]);
    assert!(loads.force[0] > 0.0);
    assert_eq!((loads.force[1], loads.force[2]), (0.0, 0.0));
    assert_eq!(loads.moment, [0.0; 3]);
}

/// The F-16's trims: stable with the CG forward, statically unstable at the data's
/// CG (0.35 cbar) at its reference speed, and the instability shows as a positive real
/// root of the modes and as the growth rate of a small disturbance in simulation.
#[test]
fn a_stable_trim_holds_and_an_unstable_one_diverges_at_its_root() {
    use sixdof::analysis::{analyze_point, AnalysisOptions};
    use sixdof::simulate::{simulate, Method, Options};
    use sixdof::trim::{trim, Condition, TrimSpec};
    let level = |a: &sixdof::Aircraft| TrimSpec {
        altitude: 3000.0,
        airspeed: a.reference.speed,
        condition: Condition::WingsLevel { gamma: 0.0 },
    };
    let options = Options {
        duration: 10.0,
        dt: 0.01,
        method: Method::Rk4,
        inputs: vec![],
    };
    let largest_real = |a: &sixdof::Aircraft, p: &sixdof::trim::TrimPoint| {
        analyze_point(a, p, &AnalysisOptions::default())
            .decoupled_modes()
            .iter()
            .filter(|m| m.model == "longitudinal")
            .map(|m| m.eigenvalue.re)
            .fold(f64::MIN, f64::max)
    };

    // CG forward at 0.25 cbar: every longitudinal root is stable and the trim holds.
    let forward = builtin::f16(&F16Options {
        xcg: 0.25,
        ..Default::default()
    });
    let point = trim(&forward, &level(&forward)).unwrap();
    assert!(largest_real(&forward, &point) < 0.0);
    let mut start = point.state;
    start.w += 1e-3;
    let history = simulate(&forward, &start, &point.controls, &options).unwrap();
    let last = history.samples.last().unwrap();
    assert!(
        (last.state.w - point.state.w).abs() < 1e-3,
        "a stable trim damps a disturbance"
    );

    // At 0.35 cbar the short period has split into real roots, one positive.
    let reference = builtin::f16(&F16Options::default());
    let point = trim(&reference, &level(&reference)).unwrap();
    let analysis = analyze_point(&reference, &point, &AnalysisOptions::default());
    let unstable = analysis
        .decoupled_modes()
        .into_iter()
        .find(|m| m.model == "longitudinal" && m.eigenvalue.re > 0.0)
        .expect("a divergent root");
    assert_eq!(unstable.eigenvalue.im, 0.0);
    assert!(
        unstable.name.starts_with("short_period"),
        "{}",
        unstable.name
    );
    // A small disturbance grows at the full model's divergent rate once the other modes
    // have died out (the phugoid, period about 45 s, takes a while): the log slope of
    // |w - w0| between 30 s and 40 s. The full model's root includes the engine lag and
    // altitude, which the 4-state model leaves out.
    let full = analysis.model_modes("full").unwrap();
    let lambda = full
        .modes
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(f64::MIN, f64::max);
    assert!((lambda - unstable.eigenvalue.re).abs() < 0.1 * lambda);
    let mut start = point.state;
    start.w += 1e-6 * point.outputs.airspeed;
    let long = Options {
        duration: 40.0,
        ..options
    };
    let history = simulate(&reference, &start, &point.controls, &long).unwrap();
    let deviation = |t: f64| {
        let s = history
            .samples
            .iter()
            .find(|s| (s.time - t).abs() < 1e-9)
            .unwrap();
        (s.state.w - point.state.w).abs()
    };
    let rate = (deviation(40.0) / deviation(30.0)).ln() / 10.0;
    assert!(
        (rate - lambda).abs() < 0.05 * lambda,
        "grows at {rate:.4} 1/s, the root is {lambda:.4}"
    );
}
