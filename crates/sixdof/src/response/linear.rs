//! Linear time responses by exact discretization.
//!
//! With the input held constant over each step (zero-order hold), `x' = A x + B u`
//! integrates exactly to `x_(k+1) = Ad x_k + Bd u_k`, where
//!
//! ```text
//! exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]],   Ad = exp(A dt),   Bd = int_0^dt exp(A s) ds B
//! ```
//!
//! (Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans. Autom.
//! Control 23(3), 1978; Franklin, Powell & Workman, *Digital Control of Dynamic Systems*,
//! sec. 4.3). The exponential is nalgebra's (scaling and squaring with Pade
//! approximants, Al-Mohy & Higham 2009). The hold samples the input at the start of each
//! step, `u_k = u(t_k)`: inputs that change at multiples of the step (a doublet whose
//! start and width are multiples of `dt`) are then reproduced exactly, others to within
//! one step.

use nalgebra::{DMatrix, DVector};

use super::{check_model, input_index, ResponseError, ResponseOptions, TimeSeries};
use crate::lti::LinearModel;
use crate::simulate::Input;

/// A linear model discretized with a zero-order hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretization {
    /// The step, s.
    pub dt: f64,
    /// `Ad = exp(A dt)`.
    pub ad: DMatrix<f64>,
    /// `Bd = int_0^dt exp(A s) ds B`.
    pub bd: DMatrix<f64>,
}

impl Discretization {
    /// One step: `Ad x + Bd u`.
    pub fn step(&self, x: &DVector<f64>, u: &DVector<f64>) -> DVector<f64> {
        &self.ad * x + &self.bd * u
    }
}

/// The exact zero-order-hold discretization of a model at step `dt` (module docs).
pub fn discretize(model: &LinearModel, dt: f64) -> Result<Discretization, ResponseError> {
    check_model(model)?;
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(ResponseError::Options(format!(
            "the time step must be positive, got {dt} s"
        )));
    }
    let n = model.states.len();
    let m = model.inputs.len();
    let augmented = DMatrix::from_fn(n + m, n + m, |r, c| {
        if r >= n {
            0.0
        } else if c < n {
            model.a[(r, c)] * dt
        } else {
            model.b[(r, c - n)] * dt
        }
    });
    let e = augmented.exp();
    if e.iter().any(|x| !x.is_finite()) {
        return Err(ResponseError::NonFinite {
            what: format!(
                "exp(A dt) of model '{}' at dt = {dt} s (a mode grows beyond the range of f64 \
                 in one step)",
                model.name
            ),
        });
    }
    Ok(Discretization {
        dt,
        ad: e.view((0, 0), (n, n)).into_owned(),
        bd: e.view((0, n), (n, m)).into_owned(),
    })
}

/// The response of a model from its trim (`x(0) = 0`) to inputs added to the trim
/// controls, each input's control one of the model's inputs; inputs on the same control
/// add. States are perturbations from trim in the model's units.
pub fn linear_response(
    model: &LinearModel,
    inputs: &[Input],
    options: &ResponseOptions,
) -> Result<TimeSeries, ResponseError> {
    let steps = options.steps()?;
    let d = discretize(model, options.dt)?;
    let channels = input_channels(model, inputs)?;
    let input_at = |t: f64| {
        let mut u = DVector::zeros(model.inputs.len());
        for (j, input) in channels.iter().zip(inputs) {
            u[*j] += input.shape.value(t);
        }
        u
    };
    run(
        model,
        &d,
        DVector::zeros(model.states.len()),
        steps,
        input_at,
    )
}

/// The response to a unit impulse in one input (1 rad s, or 1 s of full throttle): the
/// impulse at `t = 0` sets `x(0+) = B e_j`, the free response follows. The first sample
/// is `x(0+)`.
pub fn impulse_response(
    model: &LinearModel,
    input: &str,
    options: &ResponseOptions,
) -> Result<TimeSeries, ResponseError> {
    let steps = options.steps()?;
    let d = discretize(model, options.dt)?;
    let j = input_index(model, input)?;
    let x0 = model.b.column(j).into_owned();
    let m = model.inputs.len();
    run(model, &d, x0, steps, |_| DVector::zeros(m))
}

/// The model input each input drives.
pub(super) fn input_channels(
    model: &LinearModel,
    inputs: &[Input],
) -> Result<Vec<usize>, ResponseError> {
    inputs
        .iter()
        .map(|input| input_index(model, input.control.name()))
        .collect()
}

/// `steps` steps of the discretization from `x0` with the input `u(t_k)` held over each.
fn run(
    model: &LinearModel,
    d: &Discretization,
    x0: DVector<f64>,
    steps: usize,
    input_at: impl Fn(f64) -> DVector<f64>,
) -> Result<TimeSeries, ResponseError> {
    let n = model.states.len();
    let m = model.inputs.len();
    let mut time = Vec::with_capacity(steps + 1);
    let mut values = vec![Vec::with_capacity(steps + 1); n];
    let mut input_values = vec![Vec::with_capacity(steps + 1); m];
    let mut x = x0;
    for k in 0..=steps {
        let t = k as f64 * d.dt;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(ResponseError::Diverged {
                model: model.name.clone(),
                time: time.last().copied().unwrap_or(0.0),
                state: model.states[i].clone(),
            });
        }
        let u = input_at(t);
        if u.iter().any(|v| !v.is_finite()) {
            return Err(ResponseError::NonFinite {
                what: format!("the input at t = {t} s"),
            });
        }
        time.push(t);
        for (series, v) in values.iter_mut().zip(x.iter()) {
            series.push(*v);
        }
        for (series, v) in input_values.iter_mut().zip(u.iter()) {
            series.push(*v);
        }
        if k < steps {
            x = d.step(&x, &u);
        }
    }
    Ok(TimeSeries {
        source: model.name.clone(),
        states: model.states.clone(),
        units: model.state_units.clone(),
        time,
        values,
        inputs: model.inputs.clone(),
        input_values,
    })
}
