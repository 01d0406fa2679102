//! The trim problem: its unknowns, its residuals and their exact Jacobian, and the
//! starting guesses.
//!
//! The unknowns are `z = [alpha, beta, phi, theta, p, q, r, elevator, aileron, rudder,
//! throttle, rate, internal...]`: `rate` is the turn rate (turn) or pitch rate (pull-up)
//! when the condition does not give it, and `internal...` one unknown for each internal
//! state. With the throttle held, gamma takes
//! the throttle's place. The residuals are the six accelerations `u' v' w' p' q' r'`,
//! six constraints of the condition (its kinematics, the flight-path angle, the sideslip
//! rule, the given bank, rate or load factor), and the internal states' rates (or, where
//! a model knows the value a state rests at, that value less the state). Each
//! internal state is its own unknown, started from the steady value its model gives in
//! closed form, or else solved alone at the start's flight and controls
//! ([`Problem::settled`]); controls without a role are held at their settings.

use nalgebra::SMatrix;
use num_dual::DualSVec64;

use super::earth::EarthFrame;
use super::{Condition, PullUpBy, Sideslip, TrimSpec, TurnBy};
use crate::aircraft::Aircraft;
use crate::eom::{
    flight_state, load_factor, state_derivative_and_dynamics,
    state_derivative_dynamics_and_residuals,
};
use crate::frames::{euler_to_dcm, mul_transpose};
use crate::scalar::Scalar;
use crate::state::{Controls, State, MAX_INTERNAL_STATES};

/// Index of each unknown in `z`.
pub(super) const ALPHA: usize = 0;
pub(super) const BETA: usize = 1;
pub(super) const PHI: usize = 2;
pub(super) const THETA: usize = 3;
pub(super) const P: usize = 4;
pub(super) const Q: usize = 5;
pub(super) const R: usize = 6;
pub(super) const CONTROLS0: usize = 7;
/// The throttle, or with the throttle fixed the flight-path angle gamma (rad).
pub(super) const THROTTLE: usize = 10;
pub(super) const RATE: usize = 11;
/// The unknowns every trim has; the internal states' follow.
pub(super) const BASE: usize = 12;
/// Room for the unknowns of any aircraft.
pub(super) const MAX_UNKNOWNS: usize = BASE + MAX_INTERNAL_STATES;
/// Columns of the trim's Jacobian taken in one evaluation on dual numbers
/// ([`Problem::linearized`]): as many as the unknowns without internal states, and few
/// enough that a dual number (112 bytes) is copied inline, where a 20-wide one's
/// copies are calls to `memmove` that took half of a JSBSim 737's trim.
const JACOBIAN_BLOCK: usize = BASE;

/// Unknowns (or residuals), padded with zeros to [`MAX_UNKNOWNS`].
pub(super) type Vector = [f64; MAX_UNKNOWNS];

/// Names of the first [`BASE`] unknowns.
const UNKNOWN_NAMES: [&str; BASE] = [
    "alpha", "beta", "phi", "theta", "p", "q", "r", "elevator", "aileron", "rudder", "throttle",
    "rate",
];
/// Names of the first [`BASE`] residuals.
const RESIDUAL_NAMES: [&str; BASE] = [
    "u'",
    "v'",
    "w'",
    "p'",
    "q'",
    "r'",
    "kinematic constraint 1",
    "kinematic constraint 2",
    "kinematic constraint 3",
    "kinematic constraint 4",
    "flight-path angle",
    "condition constraint",
];

/// The problem: aircraft and what to trim.
#[derive(Clone)]
pub(super) struct Problem<'a> {
    pub aircraft: &'a Aircraft,
    pub spec: TrimSpec,
    /// The throttle held fixed; the unknown `z[THROTTLE]` is then gamma.
    pub fixed_throttle: Option<f64>,
    /// The controls without a role, at their settings.
    held: Controls<f64>,
    /// Number of internal states, each an unknown.
    internal_count: usize,
    /// Over a round Earth, the local frame the trim is steady in.
    pub earth: Option<EarthFrame>,
    /// The first [`BASE`] unknowns held where they are (their residuals and their
    /// columns of the Jacobian zero): the internal states alone solved at a given
    /// flight and controls ([`Problem::settled`]).
    internal_only: bool,
}

impl<'a> Problem<'a> {
    pub fn new(aircraft: &'a Aircraft, spec: TrimSpec, fixed_throttle: Option<f64>) -> Self {
        Self {
            aircraft,
            spec,
            fixed_throttle,
            held: aircraft.controls.settings(),
            internal_count: aircraft.internal_count(),
            earth: None,
            internal_only: false,
        }
    }

    /// The same problem at another airspeed, m/s.
    pub fn at_airspeed(&self, airspeed: f64) -> Self {
        Self {
            spec: TrimSpec {
                airspeed,
                ..self.spec
            },
            ..self.clone()
        }
    }

    /// Number of unknowns (and residuals).
    pub fn unknowns(&self) -> usize {
        BASE + self.internal_count
    }

    /// The name of unknown `i`.
    pub fn unknown_name(&self, i: usize) -> String {
        match i.checked_sub(BASE) {
            None => UNKNOWN_NAMES[i].to_string(),
            Some(k) => self.internal_name(k),
        }
    }

    /// The name of residual `i`.
    pub fn residual_name(&self, i: usize) -> String {
        match i.checked_sub(BASE) {
            None => RESIDUAL_NAMES[i].to_string(),
            Some(k) => format!("{}'", self.internal_name(k)),
        }
    }

    fn internal_name(&self, i: usize) -> String {
        self.aircraft
            .internal_state_defs()
            .nth(i)
            .map_or_else(|| format!("internal state {i}"), |s| s.name.to_string())
    }

    /// State and controls of the unknowns.
    pub fn state<T: Scalar>(&self, z: &[T]) -> (State<T>, Controls<T>) {
        let v = T::cst(self.spec.airspeed);
        let (sa, ca) = z[ALPHA].sin_cos();
        let (sb, cb) = z[BETA].sin_cos();
        let internal = std::array::from_fn(|i| {
            if i < self.internal_count {
                z[BASE + i]
            } else {
                T::zero()
            }
        });
        let x = State {
            u: v * ca * cb,
            v: v * sb,
            w: v * sa * cb,
            p: z[P],
            q: z[Q],
            r: z[R],
            phi: z[PHI],
            theta: z[THETA],
            psi: T::cst(self.earth.map_or(0.0, |e| e.heading)),
            north: T::zero(),
            east: T::zero(),
            altitude: T::cst(self.spec.altitude),
            internal,
        };
        let throttle = self.fixed_throttle.map_or(z[THROTTLE], T::cst);
        let c = Controls {
            other: self.held.other.map(T::cst),
            ..Controls::new(z[CONTROLS0], z[CONTROLS0 + 1], z[CONTROLS0 + 2], throttle)
        };
        (x, c)
    }

    /// The residuals (module docs), written to `out` (length [`Problem::unknowns`] or
    /// more: the rest pin the padding unknowns to zero).
    pub fn residuals<T: Scalar>(&self, z: &[T], out: &mut [T]) {
        match &self.earth {
            Some(earth) => self.residuals_over(earth, z, out),
            None => self.residuals_flat(z, out),
        }
        if self.internal_only {
            out[..BASE].fill(T::zero());
        }
    }

    fn residuals_flat<T: Scalar>(&self, z: &[T], out: &mut [T]) {
        let (x, c) = self.state(z);
        let (xdot, d, internal) = state_derivative_dynamics_and_residuals(self.aircraft, &x, &c);
        let v = self.spec.airspeed;
        let gamma = match self.fixed_throttle {
            Some(_) => z[THROTTLE],
            None => T::cst(self.spec.condition.gamma()),
        };
        let climb = xdot.altitude / v - gamma.sin();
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
        out[..6].copy_from_slice(&[xdot.u, xdot.v, xdot.w, xdot.p, xdot.q, xdot.r]);
        out[6..BASE].copy_from_slice(&constraints);
        out[BASE..self.unknowns()].copy_from_slice(&internal[..self.internal_count]);
        let n = self.unknowns();
        let end = out.len();
        out[n..].copy_from_slice(&z[n..end]);
    }

    /// The residuals over a round Earth ([`super::earth`]): the accelerations relative to
    /// the rotating Earth (`v' p' r'` replaced by `beta`, aileron and rudder for a
    /// longitudinal trim), and wings-level flight holding its attitude in the local frame
    /// (`phi = 0`, `[p, q, r]` the frame's rates, the flight-path angle, no turn).
    fn residuals_over<T: Scalar>(&self, earth: &EarthFrame, z: &[T], out: &mut [T]) {
        let (x, c) = self.state(z);
        let d = earth.accelerations(self.aircraft, &x, &c);
        let frame = earth.frame_rates(&x);
        let v_n = mul_transpose(&euler_to_dcm(x.phi, x.theta, x.psi), &[x.u, x.v, x.w]);
        let gamma = match self.fixed_throttle {
            Some(_) => z[THROTTLE],
            None => T::cst(self.spec.condition.gamma()),
        };
        let climb = -v_n[2] / self.spec.airspeed - gamma.sin();
        let constraints = [
            z[PHI],
            z[P] - frame[0],
            z[Q] - frame[1],
            z[R] - frame[2],
            climb,
            z[RATE],
        ];
        out[..3].copy_from_slice(&d.velocity_dot);
        out[3..6].copy_from_slice(&d.omega_dot);
        if earth.longitudinal_only {
            out[1] = z[BETA];
            out[3] = z[CONTROLS0 + 1];
            out[5] = z[CONTROLS0 + 2];
        }
        out[6..BASE].copy_from_slice(&constraints);
        let internal = self.aircraft.internal_residuals(&d.flight, &c, &x.internal);
        out[BASE..self.unknowns()].copy_from_slice(&internal[..self.internal_count]);
        let n = self.unknowns();
        let end = out.len();
        out[n..].copy_from_slice(&z[n..end]);
    }

    /// Residuals (`N` of them) and their exact Jacobian at `z`, in blocks of
    /// [`JACOBIAN_BLOCK`] columns, one evaluation on dual numbers per block. Columns the
    /// problem holds (the rigid body, for [`Problem::settled`]) are zero; those past
    /// [`Problem::unknowns`], whose residuals are the pinned unknowns themselves, are
    /// the identity.
    pub fn linearized<const N: usize>(&self, z: &[f64; N]) -> ([f64; N], SMatrix<f64, N, N>) {
        let held = if self.internal_only { BASE } else { 0 };
        let unknowns = self.unknowns().min(N);
        let mut residuals = *z;
        let mut jacobian = SMatrix::<f64, N, N>::zeros();
        for i in unknowns..N {
            jacobian[(i, i)] = 1.0;
        }
        if held >= unknowns {
            self.residuals(z, &mut residuals);
        }
        for first in (held..unknowns).step_by(JACOBIAN_BLOCK) {
            let columns = first..(first + JACOBIAN_BLOCK).min(unknowns);
            let zd: [DualSVec64<JACOBIAN_BLOCK>; N] = std::array::from_fn(|i| {
                let x = DualSVec64::from_re(z[i]);
                if columns.contains(&i) {
                    x.derivative(i - first)
                } else {
                    x
                }
            });
            let mut r = [DualSVec64::from_re(0.0); N];
            self.residuals(&zd, &mut r);
            for (i, ri) in r.iter().enumerate().take(unknowns) {
                residuals[i] = ri.re;
                if let Some(eps) = ri.eps.0.as_ref() {
                    for j in columns.clone() {
                        jacobian[(i, j)] = eps[j - first];
                    }
                }
            }
        }
        (residuals, jacobian)
    }

    /// A starting point: wings at the bank the condition implies, alpha where lift
    /// balances the load, controls centred, half throttle, internal unknowns at their
    /// declared initial values.
    /// With the throttle fixed, `throttle` picks the starting gamma instead (a shallow
    /// glide for the middle of its range, steeper or level for the others).
    pub fn initial_guess(&self, alpha: f64, throttle: f64) -> Vector {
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
        let mut z = [0.0; MAX_UNKNOWNS];
        z[..BASE].copy_from_slice(&[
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
            rate,
        ]);
        // Internal states where their models put them in steady flight at these
        // controls, else at their declared initial values.
        let controls = Controls {
            other: self.held.other,
            ..Controls::new(0.0, 0.0, 0.0, self.fixed_throttle.unwrap_or(throttle))
        };
        let velocity = [v * alpha.cos(), 0.0, v * alpha.sin()];
        let flight = flight_state(
            self.aircraft,
            &velocity,
            &pqr,
            self.spec.altitude,
            &[0.0; 3],
        );
        let (steady, _) = self.aircraft.internal_equilibrium(
            &flight,
            &controls,
            &self.aircraft.initial_internal(),
        );
        z[BASE..self.unknowns()].copy_from_slice(&steady[..self.internal_count]);
        z
    }

    /// `z` with its internal states solved alone, the rest held, for their residuals'
    /// zero (unchanged where that does not converge): a start far from an engine's
    /// balance (a propeller at its starting speed against a manifold at ambient
    /// pressure, rates of thousands of rpm/s) sends the whole solve's first steps far
    /// from the trim, into a propeller turning backwards. A start whose internal
    /// states already balance ([`super::solver::CONVERGED`]) is returned as it is.
    pub fn settled(&self, z: Vector) -> Vector {
        if self.internal_count == 0 {
            return z;
        }
        let alone = Problem {
            internal_only: true,
            ..self.clone()
        };
        let mut r = z;
        alone.residuals(&z, &mut r);
        if super::solver::max_abs(&r) <= super::solver::CONVERGED {
            return z;
        }
        let (rest, r, _) = super::solver::solve(&alone, z, super::solver::Weighting::Capped);
        if !(super::solver::max_abs(&r) <= super::solver::CONVERGED
            && super::solver::max_abs(&rest).is_finite())
        {
            return z;
        }
        let mut out = z;
        out[BASE..self.unknowns()].copy_from_slice(&rest[BASE..self.unknowns()]);
        out
    }

    /// The unknowns of a converged trim point, as a starting point for a neighbour.
    pub fn guess_from(&self, p: &super::TrimPoint) -> Vector {
        let x = &p.state;
        let c = p.controls.to_array();
        let rate = match self.spec.condition {
            Condition::Turn { .. } => p.turn_rate,
            Condition::PullUp { .. } => x.q,
            _ => 0.0,
        };
        let mut z = [0.0; MAX_UNKNOWNS];
        z[..BASE].copy_from_slice(&[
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
            rate,
        ]);
        z[BASE..self.unknowns()].copy_from_slice(&x.internal[..self.internal_count]);
        z
    }

    /// The load factor the condition needs (for the starting alpha).
    pub fn guess_load_factor(&self) -> f64 {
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
    pub fn lift_peak(&self, lo: f64, hi: f64) -> Option<f64> {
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
    pub fn lift_alpha(&self, load: f64) -> Option<f64> {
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
