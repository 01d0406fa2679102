//! The nonlinear simulation beside the linear response, and their differences; the
//! amplitude study built on the same runs is [`super::linearity`].
//!
//! The nonlinear counterpart of a linear response is [`crate::simulate::simulate`] (RK4
//! at the same step) from the trim point with the same inputs added to the trim controls,
//! expressed in the linear model's states: velocities, rates and Euler angles in the
//! model's axes (the trim's stability axes for the small-disturbance models,
//! [`crate::linearize::state_in_stability_axes`]), `alpha` and `beta` as the aerodynamic
//! angles `atan2(w, u)` and `asin(v / V)` (to first order `w / u0` and `v / u0`, which is
//! what the linear models mean by them). The perturbation is taken from a second run
//! without the input: for a steady trim that run stays at the trim, so this is the
//! perturbation from trim with the trim's steady motion (heading in a turn, position,
//! altitude in a climb) and its residual drift subtracted exactly. The runs assume no
//! ground: a trim at a sea-level reference condition may dip below sea level.

use super::linear::{input_channels, linear_response};
use super::{check_model, ResponseError, ResponseOptions, TimeSeries};
use crate::aircraft::Aircraft;
use crate::linearize::{state_in_stability_axes, Axes};
use crate::lti::LinearModel;
use crate::simulate::stiffness::fastest_rate;
use crate::simulate::{
    clipped_controls, simulate_with_ground, Clip, Input, Method, Options, Sample, SimulationWarning,
};
use crate::state::Controls;
use crate::trim::{Condition, TrimPoint};

pub use crate::simulate::stiffness::RK4_STABILITY_LIMIT;

/// The largest difference between the linear and the nonlinear response of one state.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct StateDifference {
    /// The state.
    pub state: String,
    /// Its SI unit.
    pub unit: String,
    /// Largest `|linear - nonlinear|` over the run, in the state's unit.
    pub largest: f64,
    /// Time of the largest difference, s.
    pub time: f64,
    /// Peak `|nonlinear|` over the run, in the state's unit.
    pub peak: f64,
    /// `largest / peak`; `None` where the nonlinear response is identically zero.
    pub relative: Option<f64>,
}

/// A linear response and the nonlinear simulation of the same input beside it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ResponseComparison {
    /// The linear response.
    pub linear: TimeSeries,
    /// The nonlinear simulation in the same states, perturbations from trim.
    pub nonlinear: TimeSeries,
    /// The difference of each state, in the model's order.
    pub differences: Vec<StateDifference>,
    /// What the user should know: a control held at its limit, an instantaneous trim.
    pub notes: Vec<ResponseNote>,
    /// Where the simulation with the input left the aerodynamic data (the first time
    /// for each of alpha, beta and Mach): from there on it is extrapolation.
    pub warnings: Vec<SimulationWarning>,
}

/// What the user should know about a response comparison; `Display` gives it in words.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ResponseNote {
    /// The trim holds at one instant only (a pull-up or a steady roll): the reference run
    /// leaves it, and the linear model holds only near that instant.
    Instantaneous {
        /// The condition trimmed.
        condition: Condition,
    },
    /// An input drove a control past a limit: the simulation holds it there, the linear
    /// model does not.
    HeldAtLimit(Clip),
}

impl std::fmt::Display for ResponseNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ResponseNote::Instantaneous { condition } => write!(
                f,
                "the trim is a {} at one instant only: the reference run without the input \
                 leaves it, and the linear model holds only near that instant",
                condition.kind().replace('_', "-")
            ),
            ResponseNote::HeldAtLimit(clip) => write!(
                f,
                "{clip}: the simulation holds it at the limit, the linear model does not"
            ),
        }
    }
}

serialize_as_text!(ResponseNote);

impl ResponseComparison {
    /// The difference of one state, by name.
    pub fn difference(&self, state: &str) -> Option<&StateDifference> {
        self.differences.iter().find(|d| d.state == state)
    }
}

/// The nonlinear simulation of inputs from a trim point, in the states of a linear model
/// (linearized at that trim, its velocity and rate states in `axes`), perturbations from
/// trim (module docs).
pub fn nonlinear_response(
    aircraft: &Aircraft,
    point: &TrimPoint,
    model: &LinearModel,
    axes: Axes,
    inputs: &[Input],
    options: &ResponseOptions,
) -> Result<TimeSeries, ResponseError> {
    let setup = Setup::new(aircraft, point, model, axes, options)?;
    input_channels(model, inputs)?;
    setup.forced(inputs)?.map_err(Stop::into_error)
}

/// The linear response and the nonlinear simulation of the same inputs from the trim
/// point the model was linearized at, and their differences.
pub fn compare_responses(
    aircraft: &Aircraft,
    point: &TrimPoint,
    model: &LinearModel,
    axes: Axes,
    inputs: &[Input],
    options: &ResponseOptions,
) -> Result<ResponseComparison, ResponseError> {
    let linear = linear_response(model, inputs, options)?;
    let setup = Setup::new(aircraft, point, model, axes, options)?;
    let (nonlinear, warnings) = setup
        .forced_with_warnings(inputs)?
        .map_err(Stop::into_error)?;
    let differences = differences(&linear, &nonlinear);
    let mut notes = Vec::new();
    if point.spec.condition.is_instantaneous() {
        notes.push(ResponseNote::Instantaneous {
            condition: point.spec.condition,
        });
    }
    let clips = clipped_controls(aircraft, &point.controls, inputs, &linear.time);
    let warnings = warnings
        .into_iter()
        .filter(|w| !matches!(w, SimulationWarning::Clipped(clip) if clips.contains(clip)))
        .collect();
    notes.extend(clips.into_iter().map(ResponseNote::HeldAtLimit));
    Ok(ResponseComparison {
        warnings,
        linear,
        nonlinear,
        differences,
        notes,
    })
}

/// What a model state is in the simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Quantity {
    /// `u v w` (0..3) in the model's axes, m/s.
    Velocity(usize),
    /// `p q r` in the model's axes, rad/s.
    Rate(usize),
    /// `phi theta psi` of the model's axes, rad.
    Euler(usize),
    /// `north east altitude`, m.
    Position(usize),
    /// An internal state of the force models.
    Internal(usize),
    /// Angle of attack, rad.
    Alpha,
    /// Sideslip, rad.
    Beta,
}

impl Quantity {
    fn of(name: &str, internal: &[(&str, &str)]) -> Option<Self> {
        let find = |names: [&str; 3]| names.iter().position(|n| *n == name);
        if let Some(i) = find(["u", "v", "w"]) {
            return Some(Quantity::Velocity(i));
        }
        if let Some(i) = find(["p", "q", "r"]) {
            return Some(Quantity::Rate(i));
        }
        if let Some(i) = find(["phi", "theta", "psi"]) {
            return Some(Quantity::Euler(i));
        }
        if let Some(i) = find(["north", "east", "altitude"]) {
            return Some(Quantity::Position(i));
        }
        match name {
            "alpha" => Some(Quantity::Alpha),
            "beta" => Some(Quantity::Beta),
            _ => internal
                .iter()
                .position(|(n, _)| *n == name)
                .map(Quantity::Internal),
        }
    }

    fn is_angle(self) -> bool {
        matches!(self, Quantity::Euler(_) | Quantity::Alpha | Quantity::Beta)
    }
}

/// A nonlinear run that stopped early.
pub(super) struct Stop {
    run: &'static str,
    /// Time of the last good sample, s.
    pub(super) time: f64,
    /// When and why, as the simulation says it.
    pub(super) reason: String,
}

impl Stop {
    fn into_error(self) -> ResponseError {
        ResponseError::Stopped {
            run: self.run.to_string(),
            time: self.time,
            reason: self.reason,
        }
    }
}

/// A nonlinear run: the model's quantities at each sample (`[sample][state]`, absolute
/// values), the controls applied and the simulation's warnings.
type Run = (Vec<Vec<f64>>, Vec<Controls<f64>>, Vec<SimulationWarning>);

/// Everything the nonlinear runs of one trim point and model share, and the reference
/// run without input.
pub(super) struct Setup<'a> {
    aircraft: &'a Aircraft,
    point: &'a TrimPoint,
    model: &'a LinearModel,
    axes: Axes,
    options: &'a ResponseOptions,
    quantities: Vec<Quantity>,
    /// Control index of each model input.
    controls: Vec<usize>,
    /// The reference run in the model's quantities, `[sample][state]`.
    reference: Vec<Vec<f64>>,
}

impl<'a> Setup<'a> {
    pub(super) fn new(
        aircraft: &'a Aircraft,
        point: &'a TrimPoint,
        model: &'a LinearModel,
        axes: Axes,
        options: &'a ResponseOptions,
    ) -> Result<Self, ResponseError> {
        check_model(model)?;
        options.steps()?;
        let internal = aircraft.internal_states();
        let quantities = model
            .states
            .iter()
            .map(|s| {
                Quantity::of(s, &internal).ok_or_else(|| ResponseError::NotSimulated {
                    model: model.name.clone(),
                    state: s.clone(),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let controls =
            model
                .inputs
                .iter()
                .map(|u| {
                    aircraft.controls.get(u).map(|d| d.slot()).map_err(|_| {
                        ResponseError::BadModel {
                            model: model.name.clone(),
                            reason: format!("input '{u}' is not a control of the aircraft"),
                        }
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
        let fastest = fastest_rate(aircraft, &point.state, &point.controls);
        if !fastest.is_finite() {
            return Err(ResponseError::NonFinite {
                what: "an eigenvalue of the full model at the trim".into(),
            });
        }
        if fastest * options.dt > RK4_STABILITY_LIMIT {
            return Err(ResponseError::TooStiff {
                fastest,
                dt: options.dt,
                limit: RK4_STABILITY_LIMIT,
            });
        }
        let mut setup = Self {
            aircraft,
            point,
            model,
            axes,
            options,
            quantities,
            controls,
            reference: Vec::new(),
        };
        let (reference, _, _) = setup
            .run(&[], "without the input")?
            .map_err(Stop::into_error)?;
        setup.reference = reference;
        Ok(setup)
    }

    /// The model's quantities at every sample and the controls applied, or why the run
    /// stopped early (the inner error), or why it could not start (the outer).
    fn run(
        &self,
        inputs: &[Input],
        name: &'static str,
    ) -> Result<Result<Run, Stop>, ResponseError> {
        let options = Options {
            duration: self.options.duration,
            dt: self.options.dt,
            method: Method::Rk4,
            inputs: inputs.to_vec(),
        };
        let history = simulate_with_ground(
            self.aircraft,
            &self.point.state,
            &self.point.controls,
            &options,
            None,
        )?;
        if let Some(stop) = history.stop {
            return Ok(Err(Stop {
                run: name,
                time: stop.time,
                reason: stop.to_string(),
            }));
        }
        let values = history.samples.iter().map(|s| self.values(s)).collect();
        let controls = history.samples.iter().map(|s| s.controls).collect();
        Ok(Ok((values, controls, history.warnings)))
    }

    /// The model's quantities at one sample (absolute values, not perturbations).
    fn values(&self, sample: &Sample) -> Vec<f64> {
        let x = match self.axes {
            Axes::Stability => state_in_stability_axes(&sample.state, self.point.outputs.alpha),
            Axes::Body => sample.state,
        };
        self.quantities
            .iter()
            .map(|q| match *q {
                Quantity::Velocity(i) => [x.u, x.v, x.w][i],
                Quantity::Rate(i) => [x.p, x.q, x.r][i],
                Quantity::Euler(i) => [x.phi, x.theta, x.psi][i],
                Quantity::Position(i) => [x.north, x.east, x.altitude][i],
                Quantity::Internal(i) => x.internal[i],
                Quantity::Alpha => sample.outputs.alpha,
                Quantity::Beta => sample.outputs.beta,
            })
            .collect()
    }

    /// The run with the inputs as a perturbation from the reference run, or why it
    /// stopped early (the inner error).
    pub(super) fn forced(
        &self,
        inputs: &[Input],
    ) -> Result<Result<TimeSeries, Stop>, ResponseError> {
        Ok(self.forced_with_warnings(inputs)?.map(|(series, _)| series))
    }

    /// [`Self::forced`], and the simulation's warnings.
    fn forced_with_warnings(
        &self,
        inputs: &[Input],
    ) -> Result<Result<(TimeSeries, Vec<SimulationWarning>), Stop>, ResponseError> {
        let (values, controls, warnings) = match self.run(inputs, "with the input")? {
            Ok(run) => run,
            Err(stop) => return Ok(Err(stop)),
        };
        let n = self.model.states.len();
        let trim = self.point.controls.to_slots();
        let mut series = vec![Vec::with_capacity(values.len()); n];
        for (sample, reference) in values.iter().zip(&self.reference) {
            for (i, q) in self.quantities.iter().enumerate() {
                let d = sample[i] - reference[i];
                series[i].push(if q.is_angle() { wrap(d) } else { d });
            }
        }
        let input_values = self
            .controls
            .iter()
            .map(|&c| controls.iter().map(|u| u.slot(c) - trim[c]).collect())
            .collect();
        Ok(Ok((
            TimeSeries {
                source: "nonlinear".into(),
                states: self.model.states.clone(),
                units: self.model.state_units.clone(),
                time: (0..values.len())
                    .map(|k| k as f64 * self.options.dt)
                    .collect(),
                values: series,
                inputs: self.model.inputs.clone(),
                input_values,
            },
            warnings,
        )))
    }
}

/// An angle difference in (-pi, pi].
fn wrap(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let a = angle.rem_euclid(TAU);
    if a > PI {
        a - TAU
    } else {
        a
    }
}

/// The largest difference of each state.
fn differences(linear: &TimeSeries, nonlinear: &TimeSeries) -> Vec<StateDifference> {
    (0..linear.states.len())
        .map(|i| {
            let (mut largest, mut k_largest) = (0.0f64, 0);
            let mut peak = 0.0f64;
            for (k, (l, n)) in linear.values[i]
                .iter()
                .zip(&nonlinear.values[i])
                .enumerate()
            {
                let d = (l - n).abs();
                if d > largest {
                    largest = d;
                    k_largest = k;
                }
                peak = peak.max(n.abs());
            }
            StateDifference {
                state: linear.states[i].clone(),
                unit: linear.units[i].clone(),
                largest,
                time: linear.time[k_largest],
                peak,
                relative: (peak > 0.0).then(|| largest / peak),
            }
        })
        .collect()
}
