//! How fast the equations of motion move at a state: the eigenvalues of their exact
//! Jacobian `A = df/dx` (body axes, controls held). The fastest, `max |lambda|`, bounds
//! the step of RK4 (its stability region reaches `|lambda| h = 2.785` on the negative
//! real axis, 2.828 on the imaginary); the unstable ones (`Re lambda > 0`) say how soon
//! a trim departs on its own.

use nalgebra::DMatrix;
use num_dual::DualSVec64;

use crate::aircraft::Aircraft;
use crate::eom::state_derivative;
use crate::lti::{eigenvalues, Complex};
use crate::state::{Controls, State, MAX_STATES};

/// The largest `|lambda| dt` of the aircraft's fastest mode that an RK4 simulation
/// accepts: inside RK4's stability region (module docs), though its error in that mode
/// is small only for `|lambda| dt` well below 1.
pub const RK4_STABILITY_LIMIT: f64 = 2.5;

/// Relative size of rounding in a trimmed state, about `f64::EPSILON`.
pub const ROUNDING: f64 = 1e-16;

/// Relative size at which a departure from trim becomes visible in the output.
pub const VISIBLE: f64 = 1e-3;

/// The Jacobian `df/dx` of the state derivative at a state (body axes; the aircraft's
/// states, internal ones last), by dual numbers.
pub fn jacobian(aircraft: &Aircraft, x: &State<f64>, controls: &Controls<f64>) -> DMatrix<f64> {
    let xa = x.to_array();
    let z: [DualSVec64<MAX_STATES>; MAX_STATES] =
        std::array::from_fn(|i| DualSVec64::<MAX_STATES>::from_re(xa[i]).derivative(i));
    let u = Controls::from_array(&controls.to_array().map(DualSVec64::<MAX_STATES>::from_re));
    let f = state_derivative(aircraft, &State::from_array(&z), &u).to_array();
    let n = aircraft.state_count();
    DMatrix::from_fn(n, n, |r, c| f[r].eps.0.as_ref().map_or(0.0, |eps| eps[c]))
}

/// The largest eigenvalue magnitude `|lambda|` (1/s) of the equations at a state; NaN
/// where the Jacobian is not finite.
pub fn fastest_rate(aircraft: &Aircraft, x: &State<f64>, controls: &Controls<f64>) -> f64 {
    let a = jacobian(aircraft, x, controls);
    if a.iter().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    eigenvalues(&a).iter().fold(0.0f64, |m, l| m.max(l.norm()))
}

/// The refusal of an RK4 step `dt` (s) for a fastest mode `fastest` (1/s), if the step
/// is beyond [`RK4_STABILITY_LIMIT`].
pub fn rk4_step_refusal(fastest: f64, dt: f64) -> Option<String> {
    if fastest.is_finite() && fastest * dt <= RK4_STABILITY_LIMIT {
        return None;
    }
    if !fastest.is_finite() {
        return Some(
            "the equations of motion have no finite Jacobian at the start: their fastest mode, \
             and so the largest stable RK4 step, cannot be found"
                .into(),
        );
    }
    Some(format!(
        "the aircraft is too stiff for RK4 at dt = {dt} s: its fastest mode has |lambda| = \
         {fastest:.4} 1/s, and |lambda| dt = {:.3} exceeds {RK4_STABILITY_LIMIT} (RK4's \
         stability region); use dt below {:.4} s",
        fastest * dt,
        RK4_STABILITY_LIMIT / fastest
    ))
}

/// An unstable root of the linearization: growth rate, time to double, and the time
/// rounding alone takes to grow to a visible departure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnstableRoot {
    /// The eigenvalue, 1/s (of a complex pair, the one with positive imaginary part).
    pub root: Complex,
    /// Time to double, `ln 2 / sigma`, s.
    pub time_to_double: f64,
    /// `ln(VISIBLE / ROUNDING) / sigma`, s: when a rounding-sized perturbation of the
    /// trim (relative 1e-16) has grown to 1e-3, so the departure shows without any input.
    pub time_to_visible: f64,
}

impl std::fmt::Display for UnstableRoot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let l = self.root;
        let root = if l.im.abs() > 0.0 {
            format!("{:+.4} +- {:.4}i 1/s", l.re, l.im.abs())
        } else {
            format!("{:+.4} 1/s", l.re)
        };
        write!(
            f,
            "the trim is unstable: its linearization has the root {root}, which doubles a \
             disturbance every {:.1} s; with no input, rounding alone (1e-16) grows to a visible \
             departure (1e-3) in about {:.0} s",
            self.time_to_double, self.time_to_visible
        )
    }
}

/// The unstable roots of the equations at a state (growth rate above `1e-6` 1/s, so
/// that the rounding of the zero roots of heading and position is not taken for one),
/// the fastest first; of a complex pair, one.
pub fn unstable_roots(
    aircraft: &Aircraft,
    x: &State<f64>,
    controls: &Controls<f64>,
) -> Vec<UnstableRoot> {
    let a = jacobian(aircraft, x, controls);
    if a.iter().any(|v| !v.is_finite()) {
        return Vec::new();
    }
    let mut roots: Vec<UnstableRoot> = eigenvalues(&a)
        .into_iter()
        .filter(|l| l.re > 1e-6 && l.im >= 0.0)
        .map(|root| UnstableRoot {
            root,
            time_to_double: std::f64::consts::LN_2 / root.re,
            time_to_visible: (VISIBLE / ROUNDING).ln() / root.re,
        })
        .collect();
    roots.sort_by(|a, b| b.root.re.total_cmp(&a.root.re));
    roots
}
