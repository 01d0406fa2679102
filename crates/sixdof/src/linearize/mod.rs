//! Linearization by small-disturbance theory (theory.md, "Small-disturbance theory").
//!
//! At a trim point sixdof builds the linear model two ways and compares them:
//!
//! - exactly, as the Jacobians `A = df/dx`, `B = df/du` of the full nonlinear model
//!   (every state, every control) by dual numbers, in body axes or in the stability
//!   axes of the trim ([`full_model`]);
//! - from the dimensional stability and control derivatives ([`ledger`]), assembled into
//!   the seed's decoupled longitudinal and lateral-directional state-space models by the
//!   formulas of theory.md ([`small_disturbance`]).
//!
//! Where the seed's assumptions hold the two agree; where they do not, the difference is
//! what the small-disturbance model leaves out ([`small_disturbance::compare`],
//! [`coupling`]).

pub mod coupling;
pub mod file;
pub mod ledger;
pub mod small_disturbance;

use nalgebra::DMatrix;
use num_dual::DualSVec64;

use crate::aircraft::Aircraft;
use crate::eom::{euler_rates, state_derivative};
use crate::frames::{
    body_to_stability, dcm_to_euler, euler_to_dcm, matmul, stability_to_body,
    stability_to_body_dcm, transpose,
};
use crate::lti::LinearModel;
use crate::scalar::Scalar;
use crate::state::{Controls, State, RIGID_BODY_STATES, STATE_NAMES, STATE_UNITS};
use crate::trim::TrimPoint;

pub use coupling::{CouplingAudit, CouplingWarning};
pub use ledger::DimensionalDerivatives;
pub use small_disturbance::{Comparison, SmallDisturbanceModels};

/// The axes the velocity and angular-rate states of a linear model are components in.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Axes {
    /// The stability axes of the trim: body axes rotated about y by the trim alpha, so
    /// that `w0 = 0` as theory.md assumes. Euler angles are those of these axes.
    #[default]
    Stability,
    /// Body axes.
    Body,
}

impl Axes {
    /// `"stability"` or `"body"`.
    pub fn name(self) -> &'static str {
        match self {
            Axes::Stability => "stability",
            Axes::Body => "body",
        }
    }
}

/// Dual-number directions per evaluation of the full model's Jacobian: its columns are
/// taken this many at a time, so that the dual numbers are no wider than an aircraft's
/// states and controls need.
const CHUNK: usize = 8;

/// `x' = f(x, u)` with the velocity and rate states in the stability axes of a trim
/// alpha `alpha0` and the Euler angles of those axes. The stability axes are fixed in the
/// body, so they turn with the body's angular velocity and the Euler kinematics hold for
/// them as they are.
pub fn stability_state_derivative<T: Scalar>(
    aircraft: &Aircraft,
    alpha0: f64,
    xs: &State<T>,
    controls: &Controls<T>,
) -> State<T> {
    let a0 = T::cst(alpha0);
    let velocity = stability_to_body(a0, &[xs.u, xs.v, xs.w]);
    let omega = stability_to_body(a0, &[xs.p, xs.q, xs.r]);
    // C_bn = C_bs C_sn, C_bs the rotation stability -> body.
    let c_bn = matmul(
        &stability_to_body_dcm(a0),
        &euler_to_dcm(xs.phi, xs.theta, xs.psi),
    );
    let (phi, theta, psi) = dcm_to_euler(&c_bn);
    let body = State {
        u: velocity[0],
        v: velocity[1],
        w: velocity[2],
        p: omega[0],
        q: omega[1],
        r: omega[2],
        phi,
        theta,
        psi,
        ..*xs
    };
    let fb = state_derivative(aircraft, &body, controls);
    let velocity_dot = body_to_stability(a0, &[fb.u, fb.v, fb.w]);
    let omega_dot = body_to_stability(a0, &[fb.p, fb.q, fb.r]);
    let [phi_dot, theta_dot, psi_dot] = euler_rates(xs.phi, xs.theta, &[xs.p, xs.q, xs.r]);
    State {
        u: velocity_dot[0],
        v: velocity_dot[1],
        w: velocity_dot[2],
        p: omega_dot[0],
        q: omega_dot[1],
        r: omega_dot[2],
        phi: phi_dot,
        theta: theta_dot,
        psi: psi_dot,
        ..fb
    }
}

/// The trim state in the stability axes of its alpha (velocities and rates rotated,
/// Euler angles of the stability axes).
pub fn to_stability_axes(point: &TrimPoint) -> State<f64> {
    state_in_stability_axes(&point.state, point.outputs.alpha)
}

/// Any body-axis state (a simulated one, say) in the stability axes of a trim alpha
/// `alpha0`, rad: velocities and rates rotated about y by `alpha0`, Euler angles of those
/// axes, position and internal states as they are. The stability axes are fixed in the
/// body, so this is the same rotation at every instant.
pub fn state_in_stability_axes(x: &State<f64>, alpha0: f64) -> State<f64> {
    let velocity = body_to_stability(alpha0, &[x.u, x.v, x.w]);
    let omega = body_to_stability(alpha0, &[x.p, x.q, x.r]);
    // C_sn = C_sb C_bn.
    let c_sb = transpose(&stability_to_body_dcm(alpha0));
    let c_sn = matmul(&c_sb, &euler_to_dcm(x.phi, x.theta, x.psi));
    let (phi, theta, psi) = dcm_to_euler(&c_sn);
    State {
        u: velocity[0],
        v: velocity[1],
        w: velocity[2],
        p: omega[0],
        q: omega[1],
        r: omega[2],
        phi,
        theta,
        psi,
        ..*x
    }
}

/// The exact Jacobians of the full nonlinear model at a trim point: every rigid-body
/// state, the internal states, and every control the aircraft declares (one column of
/// `B` each, in declared order).
pub fn full_model(aircraft: &Aircraft, point: &TrimPoint, axes: Axes) -> LinearModel {
    let x0 = match axes {
        Axes::Body => point.state,
        Axes::Stability => to_stability_axes(point),
    };
    let alpha0 = point.outputs.alpha;
    let n = aircraft.state_count();
    let defs = aircraft.controls.defs();
    // Column j is state j for j < n, else the control defs[j - n].
    let columns = n + defs.len();
    let mut jac = vec![vec![0.0; columns]; n];
    for first in (0..columns).step_by(CHUNK) {
        type D = DualSVec64<CHUNK>;
        let mut xa = x0.to_array().map(D::from_re);
        let mut ua = point.controls.to_slots().map(D::from_re);
        for k in 0..CHUNK.min(columns - first) {
            let j = first + k;
            if j < n {
                xa[j] = xa[j].derivative(k);
            } else {
                let slot = defs[j - n].slot();
                ua[slot] = ua[slot].derivative(k);
            }
        }
        let x = State::from_array(&xa);
        let u = Controls::from_slots(&ua);
        let f = match axes {
            Axes::Body => state_derivative(aircraft, &x, &u),
            Axes::Stability => stability_state_derivative(aircraft, alpha0, &x, &u),
        }
        .to_array();
        for (row, fi) in jac.iter_mut().zip(&f) {
            if let Some(eps) = fi.eps.0.as_ref() {
                for k in 0..CHUNK.min(columns - first) {
                    row[first + k] = eps[k];
                }
            }
        }
    }
    let mut states: Vec<String> = STATE_NAMES.iter().map(|s| s.to_string()).collect();
    let mut units: Vec<String> = STATE_UNITS.iter().map(|s| s.to_string()).collect();
    for (name, unit) in aircraft.internal_states() {
        states.push(name.to_string());
        units.push(unit.to_string());
    }
    debug_assert_eq!(states.len(), n);
    LinearModel {
        name: "full".into(),
        states,
        state_units: units,
        inputs: defs.iter().map(|d| d.name.clone()).collect(),
        input_units: defs.iter().map(|d| d.unit.symbol().to_string()).collect(),
        a: DMatrix::from_fn(n, n, |r, c| jac[r][c]),
        b: DMatrix::from_fn(n, defs.len(), |r, c| jac[r][n + c]),
    }
}

/// Everything the linearization of a trim point gives.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Linearization {
    /// The trim point.
    pub trim: TrimPoint,
    /// Axes of the full model.
    pub axes: Axes,
    /// Dimensional stability and control derivatives (stability axes of the trim).
    pub derivatives: DimensionalDerivatives,
    /// The seed's four models assembled from the derivatives.
    pub models: SmallDisturbanceModels,
    /// The full model's Jacobians.
    pub full: LinearModel,
    /// Each small-disturbance model against the full model's matching block.
    pub comparisons: Vec<Comparison>,
    /// Size of the longitudinal-lateral coupling.
    pub coupling: CouplingAudit,
}

/// Linearizes an aircraft at a trim point: ledger, the four models, the full model
/// (in `axes`) and their comparison. The comparison is always made in stability axes.
pub fn linearize(aircraft: &Aircraft, point: &TrimPoint, axes: Axes) -> Linearization {
    let derivatives = DimensionalDerivatives::of_aircraft(aircraft, point);
    let models = SmallDisturbanceModels::assemble(&derivatives);
    let full_stability = full_model(aircraft, point, Axes::Stability);
    // The throttle acts through a lagged state (an engine's power) where its column of B
    // reaches an internal state's rate.
    let engine_lag = full_stability
        .inputs
        .iter()
        .position(|i| i == "throttle")
        .is_some_and(|c| {
            (RIGID_BODY_STATES..full_stability.states.len())
                .any(|r| full_stability.b[(r, c)] != 0.0)
        });
    let comparisons =
        small_disturbance::compare(&models, &full_stability, &derivatives, point, engine_lag);
    let coupling = CouplingAudit::of(
        &full_stability,
        &models,
        point,
        &aircraft.mass.rotor_momentum,
    );
    let full = match axes {
        Axes::Stability => full_stability,
        Axes::Body => full_model(aircraft, point, Axes::Body),
    };
    Linearization {
        trim: point.clone(),
        axes,
        derivatives,
        models,
        full,
        comparisons,
        coupling,
    }
}
