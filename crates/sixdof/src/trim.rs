//! Trim: steady flight conditions (theory.md, "Steady (trimmed) flight") solved for the
//! attitude, body rates and controls at once.
//!
//! The unknowns are `z = [alpha, beta, phi, theta, p, q, r, elevator, aileron, rudder,
//! throttle, internal, rate]`, where `rate` is the turn rate (turn) or pitch rate
//! (pull-up) when the condition does not give it. The residuals are the six
//! accelerations `u' v' w' p' q' r'`, the internal-state rate, and six constraints of the
//! condition (its kinematics, the flight-path angle, the sideslip rule, the given bank,
//! rate or load factor). They are solved by Levenberg-Marquardt iteration (Marquardt
//! 1963; Nocedal & Wright, *Numerical Optimization*, 10.3) on the exact Jacobian from
//! dual numbers, from a starting guess that balances lift and weight.
//!
//! With the throttle fixed ([`trim_at_throttle`]), or for an aircraft without
//! propulsion, the flight-path angle `gamma` takes the throttle's place among the
//! unknowns: the trim is the steady glide (or climb) at that throttle, where
//! `tan(gamma) = (T - D) / L` for thrust along the flight path.
//!
//! The solve is unconstrained; the limits of the controls and the data range of the
//! aerodynamic model are checked at the solution, so that a trim that cannot be met
//! says which limit stops it and by how much. A residual or unknown that is not finite
//! at any iteration is refused, never taken for convergence.

use std::fmt;

use nalgebra::{SMatrix, SVector};
use num_dual::DualSVec64;

use crate::aircraft::{Aircraft, Propulsion};
use crate::atmosphere::{MAX_ALTITUDE, MIN_ALTITUDE};
use crate::eom::{flight_path_angles, load_factor, state_derivative_and_dynamics, Outputs};
use crate::scalar::Scalar;
use crate::state::{Controls, State, CONTROL_NAMES, MAX_INTERNAL_STATES};

/// Number of unknowns and residuals.
const N: usize = 13;
/// Index of each unknown in `z`.
const ALPHA: usize = 0;
const BETA: usize = 1;
const PHI: usize = 2;
const THETA: usize = 3;
const P: usize = 4;
const Q: usize = 5;
const R: usize = 6;
const CONTROLS0: usize = 7;
/// The throttle, or with the throttle fixed the flight-path angle gamma (rad).
const THROTTLE: usize = 10;
const INTERNAL: usize = 11;
const RATE: usize = 12;

/// Residual names, for the message of a trim that does not converge.
const RESIDUAL_NAMES: [&str; N] = [
    "u'",
    "v'",
    "w'",
    "p'",
    "q'",
    "r'",
    "internal state rate",
    "kinematic constraint 1",
    "kinematic constraint 2",
    "kinematic constraint 3",
    "kinematic constraint 4",
    "flight-path angle",
    "condition constraint",
];

/// The lowest airspeed trim accepts, m/s: below it the aerodynamic angles are not
/// defined (the simulation's [`crate::simulate::MIN_AIRSPEED`]).
pub const MIN_TRIM_AIRSPEED: f64 = crate::simulate::MIN_AIRSPEED;

/// How a turn is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TurnBy {
    /// Turn rate `psi'`, rad/s (positive to the right).
    Rate(f64),
    /// Roll angle `phi` (Euler), rad.
    Bank(f64),
    /// Normal load factor (> 1); turns to the right.
    LoadFactor(f64),
}

/// The sideslip rule of a turn.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Sideslip {
    /// Coordinated: zero sideslip.
    #[default]
    Zero,
    /// Zero lateral specific force (the ball centred).
    ZeroLateralAcceleration,
    /// A given sideslip angle, rad.
    Given(f64),
}

/// How a pull-up is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PullUpBy {
    /// Pitch rate `theta' = q`, rad/s.
    Rate(f64),
    /// Normal load factor.
    LoadFactor(f64),
}

/// A steady flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Condition {
    /// Wings level, straight, at flight-path angle `gamma` (rad; 0 is level).
    WingsLevel {
        /// Flight-path angle, rad, positive climbing.
        gamma: f64,
    },
    /// Steady turn: `phi' = theta' = 0`, `psi'` constant.
    Turn {
        /// Turn rate, bank or load factor.
        by: TurnBy,
        /// Flight-path angle, rad.
        gamma: f64,
        /// Sideslip rule.
        sideslip: Sideslip,
    },
    /// Steady pull-up at the instant the wings are level and the flight path has angle
    /// `gamma`: `phi = psi' = 0`, `theta' = q`.
    PullUp {
        /// Pitch rate or load factor.
        by: PullUpBy,
        /// Flight-path angle at the instant, rad.
        gamma: f64,
    },
    /// Steady roll at the instant the wings are level: `theta' = psi' = 0`, `phi' = p`.
    Roll {
        /// Roll rate, rad/s.
        rate: f64,
        /// Flight-path angle at the instant, rad.
        gamma: f64,
    },
}

impl Condition {
    /// The condition's kind as the JSON output names it.
    pub fn kind(&self) -> &'static str {
        match self {
            Condition::WingsLevel { .. } => "wings_level",
            Condition::Turn { .. } => "turn",
            Condition::PullUp { .. } => "pull_up",
            Condition::Roll { .. } => "roll",
        }
    }

    /// True for the conditions whose accelerations are zero at one instant only.
    pub fn is_instantaneous(&self) -> bool {
        matches!(self, Condition::PullUp { .. } | Condition::Roll { .. })
    }

    /// The same condition at flight-path angle `gamma`, rad.
    pub fn with_gamma(self, gamma: f64) -> Self {
        match self {
            Condition::WingsLevel { .. } => Condition::WingsLevel { gamma },
            Condition::Turn { by, sideslip, .. } => Condition::Turn {
                by,
                gamma,
                sideslip,
            },
            Condition::PullUp { by, .. } => Condition::PullUp { by, gamma },
            Condition::Roll { rate, .. } => Condition::Roll { rate, gamma },
        }
    }

    /// The flight-path angle of the condition, rad.
    pub fn gamma(&self) -> f64 {
        match *self {
            Condition::WingsLevel { gamma }
            | Condition::Turn { gamma, .. }
            | Condition::PullUp { gamma, .. }
            | Condition::Roll { gamma, .. } => gamma,
        }
    }
}

/// What to trim: where, how fast, and the condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimSpec {
    /// Altitude, m.
    pub altitude: f64,
    /// True airspeed, m/s.
    pub airspeed: f64,
    /// The steady condition.
    pub condition: Condition,
}

/// A trimmed flight condition.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimPoint {
    /// What was trimmed.
    pub spec: TrimSpec,
    /// The trimmed state (heading 0, at the origin).
    pub state: State<f64>,
    /// The trimmed controls.
    pub controls: Controls<f64>,
    /// Air data and load factors at the trim.
    pub outputs: Outputs,
    /// Flight-path angle gamma, rad.
    pub flight_path_angle: f64,
    /// Bank angle of the lift (wind-axis roll angle mu), rad.
    pub flight_path_bank: f64,
    /// Turn rate `psi'`, rad/s.
    pub turn_rate: f64,
    /// Largest translational (m/s^2) or rotational (rad/s^2) acceleration left.
    pub residual: f64,
    /// Levenberg-Marquardt iterations taken.
    pub iterations: usize,
    /// What the user should know: instantaneous conditions, data ranges.
    pub notes: Vec<String>,
    /// `Some(throttle)` where the throttle was held and the flight-path angle solved
    /// (a glide or a climb at a given throttle, or an aircraft without propulsion, whose
    /// throttle is its lower limit); then `spec.condition` carries the solved gamma.
    pub fixed_throttle: Option<f64>,
}

/// Which side of a range a value fell off.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Below the minimum.
    Below,
    /// Above the maximum.
    Above,
}

/// One limit a trim solution would break.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The quantity: a control name or `alpha`.
    pub quantity: &'static str,
    /// Value the trim would need (rad or throttle units).
    pub needed: f64,
    /// The limit it would pass.
    pub limit: f64,
    /// Which side.
    pub side: Side,
    /// What it means physically.
    pub meaning: String,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let bound = match self.side {
            Side::Below => "minimum",
            Side::Above => "maximum",
        };
        let show = |x: f64| {
            if self.quantity == "throttle" {
                format!("{x:.3}")
            } else {
                format!("{:.2} deg", x.to_degrees())
            }
        };
        write!(
            f,
            "{} would need {}, its {bound} is {}: {}",
            self.quantity,
            show(self.needed),
            show(self.limit),
            self.meaning
        )
    }
}

/// Why a trim could not be met.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrimError {
    /// The condition itself is not valid.
    #[error("{0}")]
    Condition(String),
    /// The equations are solved only outside a control limit or the model's data.
    #[error("{}{}", .violations.iter().map(|v| v.to_string()).collect::<Vec<_>>().join("; "), best_note(.best))]
    Limit {
        /// Every limit the solution breaks, the worst first.
        violations: Vec<Violation>,
        /// The solution that breaks them (accelerations converged).
        best: Box<TrimPoint>,
    },
    /// The iteration did not converge.
    #[error(
        "trim did not converge after {iterations} iterations: the largest residual is {residual_name} = {residual:.3e}; \
         best point alpha {:.2} deg, theta {:.2} deg, elevator {:.2} deg, throttle {:.3}{}",
        best.outputs.alpha.to_degrees(), best.state.theta.to_degrees(), best.controls.elevator.to_degrees(),
        best.controls.throttle, diagnosis.as_ref().map_or(String::new(), |d| format!(": {d}"))
    )]
    NoConvergence {
        /// What the best point says about why (for example: it sits past the model's
        /// alpha data, so the condition is below the stall speed).
        diagnosis: Option<String>,
        /// Name of the largest residual.
        residual_name: &'static str,
        /// Its value.
        residual: f64,
        /// Iterations taken.
        iterations: usize,
        /// The best point reached.
        best: Box<TrimPoint>,
    },
}

fn best_note(best: &TrimPoint) -> String {
    format!(
        " (the equations balance there to {:.1e}, at alpha {:.2} deg)",
        best.residual,
        best.outputs.alpha.to_degrees()
    )
}

/// The problem: aircraft and what to trim.
struct Problem<'a> {
    aircraft: &'a Aircraft,
    spec: TrimSpec,
    internal_count: usize,
    /// The throttle held fixed; the unknown `z[THROTTLE]` is then gamma.
    fixed_throttle: Option<f64>,
}

impl Problem<'_> {
    /// State and controls of the unknowns.
    fn state<T: Scalar>(&self, z: &[T; N]) -> (State<T>, Controls<T>) {
        let v = T::cst(self.spec.airspeed);
        let (sa, ca) = z[ALPHA].sin_cos();
        let (sb, cb) = z[BETA].sin_cos();
        let mut internal = [T::zero(); MAX_INTERNAL_STATES];
        internal[..self.internal_count].fill(z[INTERNAL]);
        let x = State {
            u: v * ca * cb,
            v: v * sb,
            w: v * sa * cb,
            p: z[P],
            q: z[Q],
            r: z[R],
            phi: z[PHI],
            theta: z[THETA],
            psi: T::zero(),
            north: T::zero(),
            east: T::zero(),
            altitude: T::cst(self.spec.altitude),
            internal,
        };
        let throttle = self.fixed_throttle.map_or(z[THROTTLE], T::cst);
        let c = Controls::from_array(&[z[CONTROLS0], z[CONTROLS0 + 1], z[CONTROLS0 + 2], throttle]);
        (x, c)
    }

    /// The residuals (module docs).
    fn residuals<T: Scalar>(&self, z: &[T; N]) -> [T; N] {
        let (x, c) = self.state(z);
        let (xdot, d) = state_derivative_and_dynamics(self.aircraft, &x, &c);
        let v = self.spec.airspeed;
        let gamma = match self.fixed_throttle {
            Some(_) => z[THROTTLE],
            None => T::cst(self.spec.condition.gamma()),
        };
        let climb = xdot.altitude / v - gamma.sin();
        let internal = if self.internal_count > 0 {
            xdot.internal[0]
        } else {
            z[INTERNAL]
        };
        let rate = z[RATE];
        let (sf, cf) = z[PHI].sin_cos();
        let (st, ct) = z[THETA].sin_cos();
        let n = || load_factor(self.aircraft, &d);
        let constraints: [T; 6] = match self.spec.condition {
            Condition::WingsLevel { .. } => [z[PHI], z[P], z[Q], z[R], climb, rate],
            Condition::Turn { by, sideslip, .. } => {
                // p = -psi' sin(theta), q = psi' sin(phi) cos(theta), r = psi' cos(phi) cos(theta).
                let slip = match sideslip {
                    Sideslip::Zero => z[BETA],
                    Sideslip::ZeroLateralAcceleration => d.force[1] / self.aircraft.weight(),
                    Sideslip::Given(beta) => z[BETA] - beta,
                };
                let given = match by {
                    TurnBy::Rate(omega) => rate - omega,
                    TurnBy::Bank(phi) => z[PHI] - phi,
                    TurnBy::LoadFactor(load) => n() - load,
                };
                [
                    z[P] + rate * st,
                    z[Q] - rate * sf * ct,
                    z[R] - rate * cf * ct,
                    climb,
                    slip,
                    given,
                ]
            }
            Condition::PullUp { by, .. } => {
                let given = match by {
                    PullUpBy::Rate(q) => rate - q,
                    PullUpBy::LoadFactor(load) => n() - load,
                };
                [z[PHI], z[P], z[R], z[Q] - rate, climb, given]
            }
            Condition::Roll { rate: roll, .. } => [z[PHI], z[P] - roll, z[Q], z[R], climb, rate],
        };
        [
            xdot.u,
            xdot.v,
            xdot.w,
            xdot.p,
            xdot.q,
            xdot.r,
            internal,
            constraints[0],
            constraints[1],
            constraints[2],
            constraints[3],
            constraints[4],
            constraints[5],
        ]
    }

    /// Residuals and their exact Jacobian.
    fn linearized(&self, z: &[f64; N]) -> ([f64; N], SMatrix<f64, N, N>) {
        let zd: [DualSVec64<N>; N] =
            std::array::from_fn(|i| DualSVec64::<N>::from_re(z[i]).derivative(i));
        let r = self.residuals(&zd);
        let mut jacobian = SMatrix::<f64, N, N>::zeros();
        for (i, ri) in r.iter().enumerate() {
            if let Some(eps) = ri.eps.0.as_ref() {
                for j in 0..N {
                    jacobian[(i, j)] = eps[j];
                }
            }
        }
        (r.map(|ri| ri.re), jacobian)
    }

    /// A starting point: wings at the bank the condition implies, alpha where lift
    /// balances the load, controls centred, half throttle.
    /// With the throttle fixed, `throttle` picks the starting gamma instead (a shallow
    /// glide for the middle of its range, steeper or level for the others).
    fn initial_guess(&self, alpha: f64, throttle: f64) -> [f64; N] {
        let g = self.aircraft.environment.gravity;
        let v = self.spec.airspeed;
        let gamma = match self.fixed_throttle {
            Some(_) => 0.2 * (throttle - 0.75),
            None => self.spec.condition.gamma(),
        };
        let (phi, rate, pqr) = match self.spec.condition {
            Condition::WingsLevel { .. } => (0.0, 0.0, [0.0; 3]),
            Condition::Turn { by, .. } => {
                let bank = match by {
                    TurnBy::Rate(omega) => (omega * v / g).atan(),
                    TurnBy::Bank(phi) => phi,
                    TurnBy::LoadFactor(n) => (1.0 / n.max(1.0)).acos(),
                };
                let omega = match by {
                    TurnBy::Rate(omega) => omega,
                    _ => g * bank.tan() / v,
                };
                let theta = alpha + gamma;
                (
                    bank,
                    omega,
                    [
                        -omega * theta.sin(),
                        omega * bank.sin() * theta.cos(),
                        omega * bank.cos() * theta.cos(),
                    ],
                )
            }
            Condition::PullUp { by, .. } => {
                let q = match by {
                    PullUpBy::Rate(q) => q,
                    PullUpBy::LoadFactor(n) => (n - gamma.cos()) * g / v,
                };
                (0.0, q, [0.0, q, 0.0])
            }
            Condition::Roll { rate, .. } => (0.0, 0.0, [rate, 0.0, 0.0]),
        };
        let controls = Controls {
            elevator: 0.0,
            aileron: 0.0,
            rudder: 0.0,
            throttle: self.fixed_throttle.unwrap_or(throttle),
        };
        let internal = self.aircraft.internal_equilibrium(&controls);
        [
            alpha,
            0.0,
            phi,
            alpha + gamma,
            pqr[0],
            pqr[1],
            pqr[2],
            0.0,
            0.0,
            0.0,
            if self.fixed_throttle.is_some() {
                gamma
            } else {
                throttle
            },
            if self.internal_count > 0 {
                internal[0]
            } else {
                0.0
            },
            rate,
        ]
    }

    /// The unknowns of a converged trim point, as a starting point for a neighbour.
    fn guess_from(&self, p: &TrimPoint) -> [f64; N] {
        let x = &p.state;
        let c = p.controls.to_array();
        let rate = match self.spec.condition {
            Condition::Turn { .. } => p.turn_rate,
            Condition::PullUp { .. } => x.q,
            _ => 0.0,
        };
        [
            p.outputs.alpha,
            p.outputs.beta,
            x.phi,
            x.theta,
            x.p,
            x.q,
            x.r,
            c[0],
            c[1],
            c[2],
            if self.fixed_throttle.is_some() {
                p.flight_path_angle
            } else {
                c[3]
            },
            x.internal[0],
            rate,
        ]
    }

    /// The load factor the condition needs (for the starting alpha).
    fn guess_load_factor(&self) -> f64 {
        let g = self.aircraft.environment.gravity;
        let gamma = self.spec.condition.gamma();
        match self.spec.condition {
            Condition::WingsLevel { .. } | Condition::Roll { .. } => gamma.cos(),
            Condition::Turn { by, .. } => match by {
                TurnBy::Rate(omega) => {
                    (1.0 + (omega * self.spec.airspeed / g).powi(2)).sqrt() * gamma.cos()
                }
                TurnBy::Bank(phi) => gamma.cos() / phi.cos().max(0.05),
                TurnBy::LoadFactor(n) => n,
            },
            Condition::PullUp { by, .. } => match by {
                PullUpBy::Rate(q) => gamma.cos() + self.spec.airspeed * q / g,
                PullUpBy::LoadFactor(n) => n,
            },
        }
    }

    /// The load factor the aerodynamic and thrust forces give at `alpha`, wings level,
    /// no rates, controls centred.
    fn lift_load(&self, alpha: f64) -> f64 {
        let mut z = self.initial_guess(alpha, 0.5);
        z[P] = 0.0;
        z[Q] = 0.0;
        z[R] = 0.0;
        z[PHI] = 0.0;
        let (x, c) = self.state(&z);
        let (_, d) = state_derivative_and_dynamics(self.aircraft, &x, &c);
        load_factor(self.aircraft, &d)
    }

    /// The alpha (rad) where the lift curve peaks inside `[lo, hi]`, if it does (a
    /// stall the model describes), sampled every 1/48 of the range.
    fn lift_peak(&self, lo: f64, hi: f64) -> Option<f64> {
        const SAMPLES: usize = 48;
        let alphas: Vec<f64> = (0..=SAMPLES)
            .map(|k| lo + (hi - lo) * k as f64 / SAMPLES as f64)
            .collect();
        let loads: Vec<f64> = alphas.iter().map(|&a| self.lift_load(a)).collect();
        let peak = (0..=SAMPLES).max_by(|&i, &j| loads[i].total_cmp(&loads[j]))?;
        (peak < SAMPLES - 1 && loads[peak] > loads[SAMPLES]).then(|| alphas[peak])
    }

    /// The alpha at which lift (controls centred) carries `load` times the weight,
    /// found by secant iteration; `None` if the lift curve never gets there.
    fn lift_alpha(&self, load: f64) -> Option<f64> {
        let excess = |alpha: f64| self.lift_load(alpha) - load;
        let (mut a0, mut a1) = (0.0, 0.1);
        let (mut f0, mut f1) = (excess(a0), excess(a1));
        for _ in 0..30 {
            if (f1 - f0).abs() < 1e-14 {
                break;
            }
            let a2 = (a1 - f1 * (a1 - a0) / (f1 - f0)).clamp(-0.6, 0.9);
            (a0, f0) = (a1, f1);
            a1 = a2;
            f1 = excess(a1);
            if f1.abs() < 1e-6 {
                return Some(a1);
            }
        }
        (f1.abs() < 1e-3).then_some(a1)
    }
}

/// The largest surface deflection the solver searches, rad (60 deg).
const SURFACE_SEARCH_LIMIT: f64 = 1.0471975511965976;
/// Convergence: every residual below this (SI units). Near it the iteration converges
/// quadratically, so stopping this low leaves the solution at rounding level, the same
/// from any start (a sweep's warm starts and a cold trim agree to 1e-12).
const TOLERANCE: f64 = 1e-14;
const MAX_ITERATIONS: usize = 100;
/// A trim is converged when every residual is below this (SI units).
const CONVERGED: f64 = 1e-9;

/// The largest `|x|`, infinite where any `x` is not finite: a NaN never reads as small.
fn max_abs(r: &[f64]) -> f64 {
    r.iter().fold(0.0f64, |m, x| {
        if x.is_finite() {
            m.max(x.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Levenberg-Marquardt from `z`: returns the best point, its residuals and the
/// iterations used. It stops at once on a non-finite start, and accepts only finite
/// steps.
fn solve(problem: &Problem, mut z: [f64; N]) -> ([f64; N], [f64; N], usize) {
    let sum_sq = |r: &[f64; N]| r.iter().map(|x| x * x).sum::<f64>();
    let (mut r, mut jac) = problem.linearized(&z);
    let mut lambda = 1e-8;
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS && max_abs(&r).is_finite() && max_abs(&r) > TOLERANCE {
        iterations += 1;
        let rv = SVector::<f64, N>::from_column_slice(&r);
        let jt = jac.transpose();
        let jtj = jt * jac;
        let gradient = jt * rv;
        let mut accepted = false;
        for _ in 0..30 {
            let mut damped = jtj;
            for i in 0..N {
                damped[(i, i)] += lambda * jtj[(i, i)].max(1e-12);
            }
            let Some(step) = damped.lu().solve(&(-gradient)) else {
                lambda *= 10.0;
                continue;
            };
            // Keep angles where the equations make sense.
            let mut trial = z;
            for i in 0..N {
                trial[i] += step[i];
            }
            trial[ALPHA] = trial[ALPHA].clamp(-1.4, 1.4);
            trial[BETA] = trial[BETA].clamp(-1.4, 1.4);
            trial[THETA] = trial[THETA].clamp(-1.55, 1.55);
            if problem.fixed_throttle.is_some() {
                trial[THROTTLE] = trial[THROTTLE].clamp(-1.4, 1.4);
            }
            // Surfaces stay within twice their travel (and 60 deg): beyond that the
            // tables' extrapolation has no meaning, and a limit is reported instead.
            for (i, [lo, hi]) in problem.aircraft.limits.to_array()[..3].iter().enumerate() {
                let reach = (2.0 * lo.abs().max(hi.abs())).min(SURFACE_SEARCH_LIMIT);
                trial[CONTROLS0 + i] = trial[CONTROLS0 + i].clamp(-reach, reach);
            }
            let r_trial = problem.residuals(&trial);
            if max_abs(&trial).is_finite()
                && max_abs(&r_trial).is_finite()
                && sum_sq(&r_trial) < sum_sq(&r)
            {
                z = trial;
                lambda = (lambda * 0.1).max(1e-15);
                accepted = true;
                break;
            }
            lambda *= 10.0;
        }
        if !accepted {
            break;
        }
        (r, jac) = problem.linearized(&z);
    }
    (z, r, iterations)
}

/// Trims an aircraft for a steady flight condition. An aircraft without propulsion
/// trims in its steady glide: the flight-path angle is solved, and the condition's
/// `gamma` must be 0 (see [`trim_at_throttle`]).
///
/// ```
/// use sixdof::aircraft::builtin;
/// use sixdof::trim::{trim, Condition, TrimSpec};
/// let navion = builtin::get("navion").unwrap();
/// let spec = TrimSpec { altitude: 0.0, airspeed: 53.6448, condition: Condition::WingsLevel { gamma: 0.0 } };
/// let point = trim(&navion, &spec).unwrap();
/// assert!(point.residual < 1e-9);
/// assert!(point.outputs.alpha.abs() < 0.01); // the data are in its stability axes
/// ```
pub fn trim(aircraft: &Aircraft, spec: &TrimSpec) -> Result<TrimPoint, TrimError> {
    trim_from(aircraft, spec, None)
}

/// [`trim`], starting from a converged neighbour first (continuation: a sweep walks a
/// grid this way, reaching conditions near the stall or the thrust limit that the cold
/// starts miss), then from the cold starts if that fails.
pub fn trim_from(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    start: Option<&TrimPoint>,
) -> Result<TrimPoint, TrimError> {
    let fixed = match aircraft.propulsion {
        Propulsion::None => Some(aircraft.limits.throttle[0]),
        _ => None,
    };
    trim_solve(aircraft, spec, start, fixed)
}

/// Trims at a given throttle (0..1), solving the flight-path angle in its place: the
/// steady glide, or climb, at that throttle. The condition's `gamma` must be 0 (it is
/// the unknown); the returned point's `spec.condition` carries the solved gamma.
pub fn trim_at_throttle(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    throttle: f64,
    start: Option<&TrimPoint>,
) -> Result<TrimPoint, TrimError> {
    if matches!(aircraft.propulsion, Propulsion::None) {
        return Err(TrimError::Condition(format!(
            "{} has no propulsion: it trims in its steady glide, and a throttle has no effect",
            aircraft.name
        )));
    }
    let [lo, hi] = aircraft.limits.throttle;
    if !(throttle >= lo && throttle <= hi) {
        return Err(TrimError::Condition(format!(
            "throttle {throttle} is outside its limits [{lo}, {hi}]"
        )));
    }
    trim_solve(aircraft, spec, start, Some(throttle))
}

/// The condition the equations are solved for: a turn at load factor `cos(gamma)` (1 in
/// level flight) is the turn at zero bank, wings level, whose equations stay regular.
fn solved_condition(condition: Condition) -> Condition {
    match condition {
        Condition::Turn {
            by: TurnBy::LoadFactor(n),
            gamma,
            sideslip,
        } if (n - gamma.cos()).abs() < 1e-9 => Condition::Turn {
            by: TurnBy::Bank(0.0),
            gamma,
            sideslip,
        },
        other => other,
    }
}

fn trim_solve(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    start: Option<&TrimPoint>,
    fixed_throttle: Option<f64>,
) -> Result<TrimPoint, TrimError> {
    check_spec(aircraft, spec, fixed_throttle)?;
    let problem = Problem {
        aircraft,
        spec: TrimSpec {
            condition: solved_condition(spec.condition),
            ..*spec
        },
        internal_count: aircraft.internal_states().len(),
        fixed_throttle,
    };
    let (z, r, total_iterations) = best_solution(&problem, start);
    if let Some(message) = non_finite(&problem, &z, &r) {
        return Err(TrimError::Condition(message));
    }
    let mut point = trim_point(&problem, &z, &r, total_iterations);
    point.spec = TrimSpec {
        condition: match fixed_throttle {
            Some(_) => spec.condition.with_gamma(point.flight_path_angle),
            None => spec.condition,
        },
        ..*spec
    };
    let (largest, value) =
        r.iter().enumerate().fold(
            (0, 0.0f64),
            |(i, m), (j, x)| if x.abs() > m { (j, x.abs()) } else { (i, m) },
        );
    if value > CONVERGED {
        let [lo, hi] = alpha_data(aircraft);
        let diagnosis = alpha_violation(&problem, &point)
            .map(|v| {
                format!(
                    "no trim exists inside the model's alpha data: the search ends at alpha {:.1} deg ({})",
                    v.needed.to_degrees(),
                    v.meaning
                )
            })
            .or_else(|| {
                // The search stops at the peak of the lift curve: below the stall speed.
                let peak = problem.lift_peak(lo, hi)?;
                (point.outputs.alpha > peak - 3f64.to_radians()).then(|| {
                    format!(
                        "below the stall speed for this load factor: the model's lift peaks at \
                         alpha {:.1} deg, where the search ends",
                        peak.to_degrees()
                    )
                })
            });
        return Err(TrimError::NoConvergence {
            diagnosis,
            residual_name: RESIDUAL_NAMES[largest],
            residual: value,
            iterations: total_iterations,
            best: Box::new(point),
        });
    }
    let violations = violations(&problem, &point);
    if !violations.is_empty() {
        return Err(TrimError::Limit {
            violations,
            best: Box::new(point),
        });
    }
    Ok(point)
}

/// The best solution from the neighbour `start` and the cold starts, and the total
/// iterations.
fn best_solution(problem: &Problem, start: Option<&TrimPoint>) -> ([f64; N], [f64; N], usize) {
    let [alpha_min, alpha_max] = problem.aircraft.aerodynamics.data_range().alpha;
    let alpha0 = problem
        .lift_alpha(problem.guess_load_factor())
        .unwrap_or(0.05)
        .clamp(alpha_min, alpha_max);
    let cold = [
        (alpha0, 0.5),
        (alpha0, 0.9),
        (alpha0, 0.1),
        (0.0, 0.5),
        (0.15, 0.5),
        (0.3, 0.8),
    ]
    .map(|(alpha, throttle)| problem.initial_guess(alpha, throttle));
    let starts = start.map(|p| problem.guess_from(p)).into_iter().chain(cold);
    let mut best: Option<([f64; N], [f64; N])> = None;
    let mut total_iterations = 0;
    for guess in starts {
        let (z, r, iterations) = solve(problem, guess);
        total_iterations += iterations;
        // A residual at a non-finite point is no better than a non-finite residual.
        let size = |z: &[f64; N], r: &[f64; N]| {
            if max_abs(z).is_finite() {
                max_abs(r)
            } else {
                f64::INFINITY
            }
        };
        let this = size(&z, &r);
        if best.as_ref().is_none_or(|(zb, rb)| this < size(zb, rb)) {
            best = Some((z, r));
        }
        if this <= 1e-12 {
            break;
        }
    }
    let (z, r) = best.expect("at least one start");
    (z, r, total_iterations)
}

/// Why a solution is not a number, if it is not: a residual or unknown that is not
/// finite (the aircraft's data overflow, or give no forces, there).
fn non_finite(problem: &Problem, z: &[f64; N], r: &[f64; N]) -> Option<String> {
    const UNKNOWNS: [&str; N] = [
        "alpha",
        "beta",
        "phi",
        "theta",
        "p",
        "q",
        "r",
        "elevator",
        "aileron",
        "rudder",
        "throttle",
        "internal state",
        "rate",
    ];
    let where_ = format!(
        "at {:.0} m, {} m/s",
        problem.spec.altitude, problem.spec.airspeed
    );
    if let Some(i) = z.iter().position(|x| !x.is_finite()) {
        return Some(format!(
            "trim failed: the unknown {} is {} {where_}: the aircraft's equations cannot be solved there",
            UNKNOWNS[i], z[i]
        ));
    }
    r.iter().position(|x| !x.is_finite()).map(|i| {
        format!(
            "trim failed: the residual {} is {} {where_} (alpha {:.2} deg): the aircraft's \
             forces or moments are not finite there; check its data",
            RESIDUAL_NAMES[i],
            r[i],
            z[ALPHA].to_degrees()
        )
    })
}

fn trim_point(problem: &Problem, z: &[f64; N], r: &[f64; N], iterations: usize) -> TrimPoint {
    let (state, controls) = problem.state(z);
    let (xdot, d) = state_derivative_and_dynamics(problem.aircraft, &state, &controls);
    let outputs = crate::eom::outputs(problem.aircraft, &d);
    let (gamma, _, mu) = flight_path_angles(&state);
    let mut notes = Vec::new();
    match problem.spec.condition {
        Condition::PullUp { .. } => notes.push(
            "a pull-up is an instantaneous condition: theta changes as the aircraft pitches, so \
             gravity's components and the accelerations are zero at this instant only"
                .to_string(),
        ),
        Condition::Roll { .. } => notes.push(
            "a steady roll is an instantaneous condition: phi changes as the aircraft rolls, so \
             gravity's components and the accelerations are zero at this instant only"
                .to_string(),
        ),
        _ => {}
    }
    match (problem.fixed_throttle, &problem.aircraft.propulsion) {
        (Some(_), Propulsion::None) => notes.push(format!(
            "no propulsion: the steady glide, its flight-path angle {:.2} deg solved",
            gamma.to_degrees()
        )),
        (Some(throttle), _) => notes.push(format!(
            "throttle held at {throttle:.3}: the flight-path angle {:.2} deg is solved",
            gamma.to_degrees()
        )),
        (None, _) => {}
    }
    notes.extend(problem.aircraft.aerodynamics.data_range().violations(
        outputs.alpha,
        outputs.beta,
        outputs.mach,
    ));
    TrimPoint {
        spec: problem.spec,
        state,
        controls,
        outputs,
        flight_path_angle: gamma,
        flight_path_bank: mu,
        turn_rate: xdot.psi,
        residual: max_abs(&r[..6]),
        iterations,
        notes,
        fixed_throttle: problem.fixed_throttle,
    }
}

/// Every control limit and data range the point breaks, worst (relative) first.
fn violations(problem: &Problem, point: &TrimPoint) -> Vec<Violation> {
    let aircraft = problem.aircraft;
    let controls = point.controls.to_array();
    let meanings: [[&'static str; 2]; 3] = [
        [
            "the elevator cannot raise the nose enough (too slow, too much load factor, or the CG too far forward)",
            "the elevator cannot push the nose down enough (the aircraft pitches up: CG too far aft, or alpha too high)",
        ],
        [
            "not enough roll control for this condition",
            "not enough roll control for this condition",
        ],
        [
            "not enough yaw control for this condition",
            "not enough yaw control for this condition",
        ],
    ];
    let mut out: Vec<(f64, Violation)> = Vec::new();
    for (i, [lo, hi]) in aircraft.limits.to_array().into_iter().enumerate() {
        let span = (hi - lo).max(1e-12);
        let value = controls[i];
        let tolerance = 1e-12 * span;
        let meaning = |side: usize| {
            match i {
            3 if side == 0 => {
                "even idle gives too much thrust: too slow, or too steep a descent, for this altitude"
                    .to_string()
            }
            3 => throttle_meaning(problem, point, hi),
            _ => meanings[i][side].to_string(),
        }
        };
        if value < lo - tolerance {
            out.push((
                (lo - value) / span,
                Violation {
                    quantity: CONTROL_NAMES[i],
                    needed: value,
                    limit: lo,
                    side: Side::Below,
                    meaning: meaning(0),
                },
            ));
        } else if value > hi + tolerance {
            out.push((
                (value - hi) / span,
                Violation {
                    quantity: CONTROL_NAMES[i],
                    needed: value,
                    limit: hi,
                    side: Side::Above,
                    meaning: meaning(1),
                },
            ));
        }
    }
    if let Some(v) = alpha_violation(problem, point) {
        let range = aircraft.aerodynamics.data_range();
        let span = range.alpha[1] - range.alpha[0] + 2.0 * range.alpha_extrapolation;
        out.push(((v.needed - v.limit).abs() / span, v));
    }
    out.sort_by(|a, b| b.0.total_cmp(&a.0));
    out.into_iter().map(|(_, v)| v).collect()
}

/// The model's alpha data (with its extrapolation), as `[lo, hi]`, rad.
fn alpha_data(aircraft: &Aircraft) -> [f64; 2] {
    let range = aircraft.aerodynamics.data_range();
    let [lo, hi] = range.alpha;
    [
        lo - range.alpha_extrapolation,
        hi + range.alpha_extrapolation,
    ]
}

/// The point's alpha outside the model's data, if it is: past the stall where the lift
/// curve peaks inside the data, else past the data themselves.
fn alpha_violation(problem: &Problem, point: &TrimPoint) -> Option<Violation> {
    let [lo, hi] = alpha_data(problem.aircraft);
    let alpha = point.outputs.alpha;
    if alpha > hi {
        let meaning = match problem.lift_peak(lo, hi) {
            Some(peak) => format!(
                "beyond the model's data: below the stall speed for this load factor (the \
                 model's lift peaks at alpha {:.1} deg)",
                peak.to_degrees()
            ),
            None => format!(
                "beyond the model's data: the lift this condition needs is past the data's alpha \
                 range (up to {:.1} deg), which does not say where the wing stalls",
                hi.to_degrees()
            ),
        };
        Some(Violation {
            quantity: "alpha",
            needed: alpha,
            limit: hi,
            side: Side::Above,
            meaning,
        })
    } else if alpha < lo {
        Some(Violation {
            quantity: "alpha",
            needed: alpha,
            limit: lo,
            side: Side::Below,
            meaning: format!(
                "beyond the model's data: past the data's alpha range (down to {:.1} deg), too \
                 fast for this load factor",
                lo.to_degrees()
            ),
        })
    } else {
        None
    }
}

/// What a throttle above its maximum means, from the same condition trimmed at other
/// airspeeds (10 percent steps from the point, within the alpha and Mach data, each side
/// until the throttle needed rises): above
/// the ceiling where no airspeed needs less than the maximum, else too fast or too slow
/// (the back side of the power curve) for the altitude.
fn throttle_meaning(problem: &Problem, point: &TrimPoint, max: f64) -> String {
    let spec = problem.spec;
    let climb = if spec.condition.gamma() > 0.0 {
        ", or too steep a climb"
    } else {
        ""
    };
    let [lo, hi] = alpha_data(problem.aircraft);
    let sound = problem
        .aircraft
        .environment
        .atmosphere
        .at(spec.altitude)
        .speed_of_sound;
    let [_, mach_max] = problem.aircraft.aerodynamics.data_range().mach;
    // (airspeed, throttle needed) along each side, from the point outwards.
    let walk = |step: f64| {
        let mut out = vec![(spec.airspeed, point.controls.throttle)];
        let mut previous = point.clone();
        for k in 1..=12 {
            let airspeed = spec.airspeed * (1.0 + step * k as f64);
            if airspeed < MIN_TRIM_AIRSPEED.max(0.3 * spec.airspeed) || airspeed / sound > mach_max
            {
                break;
            }
            let sub = Problem {
                spec: TrimSpec { airspeed, ..spec },
                ..*problem
            };
            let (z, r, _) = solve(&sub, sub.guess_from(&previous));
            if max_abs(&r) > CONVERGED {
                break;
            }
            let p = trim_point(&sub, &z, &r, 0);
            if !(lo..=hi).contains(&p.outputs.alpha) {
                break;
            }
            let rising = out.last().is_some_and(|&(_, t)| p.controls.throttle > t);
            out.push((airspeed, p.controls.throttle));
            // The throttle needed is least at one airspeed (the bottom of the power
            // curve): once it rises walking away, it rises on.
            if rising {
                break;
            }
            previous = p;
        }
        out
    };
    let slower = walk(-0.1);
    let faster = walk(0.1);
    let (v_min, t_min) =
        slower
            .iter()
            .chain(&faster)
            .copied()
            .fold((spec.airspeed, f64::INFINITY), |b, p| {
                if p.1 < b.1 {
                    p
                } else {
                    b
                }
            });
    let at = format!("{:.0} m", spec.altitude);
    if t_min > max {
        return format!(
            "above the ceiling for this weight{climb}: at {at} no airspeed within the model's data \
             trims at full throttle (the least throttle needed is {t_min:.3}, at {v_min:.0} m/s)"
        );
    }
    // The airspeed where the throttle needed crosses the maximum, between two trims.
    let crossing = |side: &[(f64, f64)]| {
        side.windows(2)
            .find(|w| w[1].1 <= max)
            .map(|w| w[0].0 + (max - w[0].1) * (w[1].0 - w[0].0) / (w[1].1 - w[0].1))
    };
    if v_min < spec.airspeed {
        let limit = crossing(&slower).unwrap_or(v_min);
        format!("too fast{climb} at {at}: the throttle's maximum holds this condition up to about {limit:.0} m/s")
    } else {
        let limit = crossing(&faster).unwrap_or(v_min);
        format!(
            "too slow{climb} at {at}, on the back side of the power curve: the throttle's maximum \
             holds this condition from about {limit:.0} m/s"
        )
    }
}

fn check_spec(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    fixed_throttle: Option<f64>,
) -> Result<(), TrimError> {
    let fail = |m: String| Err(TrimError::Condition(m));
    if !(MIN_ALTITUDE..=MAX_ALTITUDE).contains(&spec.altitude) {
        return fail(format!(
            "altitude {} m is outside the atmosphere model ({MIN_ALTITUDE} to {MAX_ALTITUDE} m)",
            spec.altitude
        ));
    }
    if !(spec.airspeed > 0.0 && spec.airspeed.is_finite()) {
        return fail(format!(
            "airspeed must be positive, got {} m/s",
            spec.airspeed
        ));
    }
    if spec.airspeed < MIN_TRIM_AIRSPEED {
        return fail(format!(
            "airspeed {} m/s is below the {MIN_TRIM_AIRSPEED} m/s trim needs: the aerodynamic \
             angles are not defined slower",
            spec.airspeed
        ));
    }
    let mach = spec.airspeed
        / aircraft
            .environment
            .atmosphere
            .at(spec.altitude)
            .speed_of_sound;
    let [_, mach_max] = aircraft.aerodynamics.data_range().mach;
    if mach > mach_max {
        return fail(format!(
            "Mach {mach:.3} is beyond the model's data (Mach {mach_max} at most)"
        ));
    }
    let gamma = spec.condition.gamma();
    if gamma.is_nan() || gamma.abs() >= 1.4 {
        return fail(format!(
            "flight-path angle {:.1} deg is not a steady condition sixdof trims (|gamma| < 80 deg)",
            gamma.to_degrees()
        ));
    }
    if fixed_throttle.is_some() && gamma != 0.0 {
        let why = match aircraft.propulsion {
            Propulsion::None => format!("{} has no propulsion", aircraft.name),
            _ => "the throttle is held".to_string(),
        };
        return fail(format!(
            "{why}: the flight-path angle is solved, not given (leave gamma at 0, got {:.2} deg)",
            gamma.to_degrees()
        ));
    }
    match spec.condition {
        Condition::Turn { by, .. } => match by {
            TurnBy::Bank(phi) if phi.is_nan() || phi.abs() >= 1.4 => fail(format!(
                "bank angle {:.1} deg is too steep for a steady turn (|phi| < 80 deg)",
                phi.to_degrees()
            )),
            TurnBy::LoadFactor(n) if !(n >= gamma.cos() - 1e-9 && n < 15.0) => fail(format!(
                "a steady turn needs a load factor above 1 (exactly 1 is level flight; in a climb \
                 or descent at least cos(gamma) = {:.3}), got {n}",
                gamma.cos()
            )),
            TurnBy::Rate(w) if !w.is_finite() => fail("the turn rate must be finite".into()),
            _ => Ok(()),
        },
        Condition::PullUp {
            by: PullUpBy::LoadFactor(n),
            ..
        } if !(n.is_finite() && n.abs() < 15.0) => fail(format!("load factor {n} is out of range")),
        _ => Ok(()),
    }
}
