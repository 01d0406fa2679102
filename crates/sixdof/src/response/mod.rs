//! Transfer functions and time responses of the linear models, and the nonlinear
//! simulation beside them.
//!
//! - [`transfer`]: every output/input transfer function `num(s)/den(s)` of a
//!   [`LinearModel`] (its states are its outputs), with poles, zeros and static gain.
//! - [`linear`]: exact discretization `x_(k+1) = Ad x_k + Bd u_k` through the matrix
//!   exponential (zero-order hold), responses to any input shape of the simulate command
//!   ([`crate::simulate::Shape`]) and to a unit impulse.
//! - [`compare`]: the nonlinear simulation of the same input from the same trim point,
//!   in the linear model's states, and the largest difference.
//! - [`linearity`]: the linearity check: the input amplitude at which the linear
//!   prediction departs from the nonlinear one.
//!
//! Every response is a perturbation from the trim point, in SI units and radians.

pub mod compare;
pub mod linear;
pub mod linearity;
pub mod transfer;

use crate::lti::LinearModel;
use crate::simulate::SimulationError;

pub use compare::{
    compare_responses, nonlinear_response, ResponseComparison, ResponseNote, StateDifference,
};
pub use linear::{discretize, impulse_response, linear_response, Discretization};
pub use linearity::{
    linearity_check, AmplitudeSteps, AmplitudeStop, Departure, LinearityCheck, LinearityPoint,
};
pub use transfer::{transfer_function, transfer_functions, TransferFunction};

/// How long and how finely to compute a response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseOptions {
    /// Length of the response, s.
    pub duration: f64,
    /// Sample step (the discretization step of the linear model, and the RK4 step of the
    /// nonlinear simulation), s.
    pub dt: f64,
}

impl Default for ResponseOptions {
    /// 30 s at 0.01 s.
    fn default() -> Self {
        Self {
            duration: 30.0,
            dt: 0.01,
        }
    }
}

impl ResponseOptions {
    /// The number of steps after the initial sample, or why the options are refused.
    fn steps(&self) -> Result<usize, ResponseError> {
        if !(self.dt > 0.0 && self.dt.is_finite()) {
            return Err(ResponseError::Options(format!(
                "the time step must be positive, got {} s",
                self.dt
            )));
        }
        if !(self.duration >= 0.0 && self.duration.is_finite()) {
            return Err(ResponseError::Options(format!(
                "the duration must be zero or positive, got {} s",
                self.duration
            )));
        }
        let steps = (self.duration / self.dt).round();
        if steps > MAX_STEPS as f64 {
            return Err(ResponseError::Options(format!(
                "{steps} steps is too many (at most {MAX_STEPS}): use a larger step or a \
                 shorter duration"
            )));
        }
        Ok(steps as usize)
    }
}

/// The most steps a response may take.
pub const MAX_STEPS: usize = 10_000_000;

/// Time histories of the states of a linear model, in perturbation from the trim point.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    /// What computed it: the model's name, or `nonlinear` for the simulation.
    pub source: String,
    /// State names, the linear model's, in its order.
    pub states: Vec<String>,
    /// SI unit of each state.
    pub units: Vec<String>,
    /// Sample times, s, from 0 at the step of the options.
    pub time: Vec<f64>,
    /// `values[i][k]`: state `i` at `time[k]`, perturbation from trim, in `units[i]`.
    pub values: Vec<Vec<f64>>,
    /// Input names, the linear model's, in its order.
    pub inputs: Vec<String>,
    /// `input_values[j][k]`: input `j` at `time[k]`, perturbation from its trim value
    /// (rad, or throttle units): the value held over the step that starts there for the
    /// linear model, the value the simulation applied (after the control limits) for the
    /// nonlinear one. An impulse is at `t = 0` and not in these samples.
    pub input_values: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// The samples of one state, by name.
    pub fn series(&self, state: &str) -> Option<&[f64]> {
        let i = self.states.iter().position(|s| s == state)?;
        Some(&self.values[i])
    }
}

/// Why a transfer function or response could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// The model's matrices do not fit its names, or are not square.
    #[error("model '{model}': {reason}")]
    BadModel {
        /// The model's name.
        model: String,
        /// What is wrong.
        reason: String,
    },
    /// A number that must be finite is not.
    #[error("{what} is not finite")]
    NonFinite {
        /// What it is.
        what: String,
    },
    /// A state name the model does not have.
    #[error("model '{model}' has no state '{state}' (its states: {})", states.join(", "))]
    UnknownState {
        /// The model's name.
        model: String,
        /// The name asked for.
        state: String,
        /// The model's states.
        states: Vec<String>,
    },
    /// An input the model does not have (throttle for the lateral model, say).
    #[error("model '{model}' has no input '{input}' (its inputs: {})", inputs.join(", "))]
    UnknownInput {
        /// The model's name.
        model: String,
        /// The input asked for.
        input: String,
        /// The model's inputs.
        inputs: Vec<String>,
    },
    /// The Faddeev-LeVerrier recursion cannot give this model's coefficients accurately.
    #[error(
        "the transfer functions of model '{model}' cannot be computed accurately: a \
         coefficient's estimated relative error is {error:.1e} (its eigenvalues are spread too \
         widely for the recursion; take a smaller model, such as a small-disturbance one)"
    )]
    IllConditioned {
        /// The model's name.
        model: String,
        /// Largest estimated relative error of a coefficient.
        error: f64,
    },
    /// Duration, step or amplitude-step options out of range.
    #[error("{0}")]
    Options(String),
    /// The linear response overflowed: an unstable mode grew beyond the range of `f64`.
    #[error(
        "the linear response of model '{model}' overflowed after t = {time:.3} s: state \
         '{state}' is no longer finite (an unstable mode; try a shorter duration)"
    )]
    Diverged {
        /// The model's name.
        model: String,
        /// Time of the last finite sample, s.
        time: f64,
        /// The first state that overflowed.
        state: String,
    },
    /// The nonlinear simulation's RK4 step is outside its stability region for the
    /// fastest mode of the aircraft.
    #[error("{}", crate::simulate::stiffness::rk4_step_refusal(*fastest, *dt).unwrap_or_default())]
    TooStiff {
        /// Largest eigenvalue magnitude of the full model at the trim, 1/s.
        fastest: f64,
        /// The step asked for, s.
        dt: f64,
        /// The largest `|lambda| dt` accepted.
        limit: f64,
    },
    /// A model state the nonlinear simulation has no value for.
    #[error(
        "state '{state}' of model '{model}' is not a state of the simulation (known: u v w p q \
         r phi theta psi north east altitude alpha beta and the aircraft's internal states)"
    )]
    NotSimulated {
        /// The model's name.
        model: String,
        /// The state.
        state: String,
    },
    /// The simulation could not start.
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    /// The nonlinear simulation ended before the duration.
    #[error("the nonlinear simulation {run} stopped early: {reason}")]
    Stopped {
        /// `with the input` or `without the input` (the reference run).
        run: String,
        /// Time of the last good sample, s.
        time: f64,
        /// When and why, as the simulation says it.
        reason: String,
    },
    /// A watched state of the linearity check does not respond to the input at all.
    #[error(
        "state '{state}' does not respond to the {control} input in the nonlinear simulation: \
         watch a state it moves"
    )]
    NoResponse {
        /// The state.
        state: String,
        /// The input's control.
        control: String,
    },
}

/// The model's matrices are square, fit its names and are finite.
fn check_model(model: &LinearModel) -> Result<(), ResponseError> {
    let n = model.states.len();
    let m = model.inputs.len();
    let bad = |reason: String| ResponseError::BadModel {
        model: model.name.clone(),
        reason,
    };
    if model.a.shape() != (n, n) {
        return Err(bad(format!(
            "A is {}x{}, but the model has {n} states",
            model.a.nrows(),
            model.a.ncols()
        )));
    }
    if model.b.shape() != (n, m) {
        return Err(bad(format!(
            "B is {}x{}, but the model has {n} states and {m} inputs",
            model.b.nrows(),
            model.b.ncols()
        )));
    }
    if model.state_units.len() != n || model.input_units.len() != m {
        return Err(bad("there is not one unit per state and per input".into()));
    }
    for (matrix, name) in [(&model.a, "A"), (&model.b, "B")] {
        if let Some(k) = matrix.iter().position(|x| !x.is_finite()) {
            let (r, c) = (k % matrix.nrows(), k / matrix.nrows());
            return Err(bad(format!("{name}[{r}, {c}] is {}", matrix[(r, c)])));
        }
    }
    Ok(())
}

/// Index of a model input by name.
fn input_index(model: &LinearModel, input: &str) -> Result<usize, ResponseError> {
    model
        .inputs
        .iter()
        .position(|u| u == input)
        .ok_or_else(|| ResponseError::UnknownInput {
            model: model.name.clone(),
            input: input.to_string(),
            inputs: model.inputs.clone(),
        })
}
