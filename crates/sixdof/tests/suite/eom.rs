//! The equations of motion against a hand calculation and against their own implicit
//! alpha-dot equation.

use approx::assert_relative_eq;
use sixdof::aircraft::builtin;
use sixdof::eom::state_derivative;
use sixdof::state::MAX_INTERNAL_STATES;
use sixdof::{Controls, State};

use super::bodies::pushed_body;

/// Computed independently (Python, general 3x3 inertia solve `I w' = M - w x (I w + h)`,
/// `C_bn = R1(phi) R2(theta) R3(psi)` from elementary rotations, Euler rates by solving
/// `[p q r] = E(phi, theta) [phi' theta' psi']`): see the comment in `pushed_body`.
const HAND: [(&str, f64); 12] = [
    ("u", 7.2262040370233676),
    ("v", -1.3998306361832231),
    ("w", -4.448276462758708),
    ("p", 0.5100330578512396),
    ("q", 1.634625),
    ("r", 1.1802644628099173),
    ("phi", 0.2846091429711923),
    ("theta", -0.2426249501468746),
    ("psi", 0.062209420880665806),
    ("north", -17.860405803531357),
    ("east", 54.42932979936206),
    ("altitude", -19.581980546549943),
];

#[test]
fn state_derivative_matches_a_hand_calculation() {
    let body = pushed_body();
    let x = State {
        u: 60.0,
        v: -4.0,
        w: 7.0,
        p: 0.3,
        q: -0.2,
        r: 0.15,
        phi: 0.4,
        theta: -0.25,
        psi: 2.0,
        north: 100.0,
        east: -50.0,
        altitude: 2000.0,
        internal: [0.0; MAX_INTERNAL_STATES],
    };
    let controls = Controls::new(0.0, 0.0, 0.0, 1.0);
    let xdot = state_derivative(&body, &x, &controls).to_array();
    for (i, (name, expected)) in HAND.iter().enumerate() {
        let error = (xdot[i] - expected).abs() / expected.abs();
        assert!(
            error < 1e-12,
            "{name}' = {} but by hand {expected}",
            xdot[i]
        );
    }
}

#[test]
fn alpha_dot_terms_are_solved_exactly_not_lagged() {
    // The 747 has large C_L_alpha_dot and C_m_alpha_dot. The returned u', w' must satisfy
    // alpha' = (u w' - w u') / (u^2 + w^2) with the alpha' the loads were computed with.
    let b747 = builtin::get("b747").unwrap();
    let x = State::<f64> {
        u: 230.0,
        w: 12.0,
        v: 3.0,
        q: 0.05,
        theta: 0.02,
        altitude: 12_000.0,
        ..State::zero()
    };
    let controls = Controls::<f64>::new(-0.05, 0.0, 0.0, 0.7);
    let d = sixdof::eom::dynamics(
        &b747,
        &b747.environment.atmosphere,
        &sixdof::eom::Motion::still_air(
            [x.u, x.v, x.w],
            [x.p, x.q, x.r],
            [-9.80665 * x.theta.sin(), 0.0, 9.80665 * x.theta.cos()],
            x.altitude,
            [x.phi, x.theta, x.psi],
        ),
        &x.internal,
        &controls,
    );
    let [ud, _, wd] = d.velocity_dot;
    let kinematic = (x.u * wd - x.w * ud) / (x.u * x.u + x.w * x.w);
    assert_relative_eq!(d.alpha_dot, kinematic, max_relative = 1e-12);
    let xdot = state_derivative(&b747, &x, &controls);
    assert_relative_eq!(xdot.w, wd, max_relative = 1e-14);
    // The alpha' derivatives matter here: without them the pitch acceleration differs.
    let mut quasi_steady = b747.clone();
    let sixdof::aircraft::Aerodynamics::Derivatives(aero) = &mut quasi_steady.aerodynamics else {
        unreachable!("the 747 is a derivative model")
    };
    aero.lift.alpha_dot = 0.0;
    aero.pitch.alpha_dot = 0.0;
    let without = state_derivative(&quasi_steady, &x, &controls);
    assert!((xdot.q - without.q).abs() > 0.01 * without.q.abs());
}
