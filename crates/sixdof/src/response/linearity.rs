//! The linearity check: one input shape at increasing amplitudes ([`AmplitudeSteps`]),
//! the linear response beside the nonlinear simulation at each (the runs of
//! [`super::compare`]), and the amplitude at which the error of a watched state first
//! exceeds a fraction of its nonlinear peak, refined by bisection ([`Departure`]).
//!
//! The linear response is linear in the amplitude, so it is computed once for a unit
//! input and scaled; the error at amplitude `a` is
//! `max_t |a y_lin(t) - y_nl(t)| / max_t |y_nl(t)|`.

use super::compare::Setup;
use super::linear::linear_response;
use super::{ResponseError, ResponseOptions};
use crate::aircraft::Aircraft;
use crate::linearize::Axes;
use crate::lti::LinearModel;
use crate::simulate::{Input, Shape};
use crate::trim::TrimPoint;
use crate::units::DEGREE;

/// The amplitudes the linearity check steps through (`first`, `first * ratio`, ... up to
/// `largest`) and what it counts as a departure.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeSteps {
    /// The first (smallest) amplitude, rad (surfaces) or throttle units; positive.
    pub first: f64,
    /// Ratio between successive amplitudes, > 1.
    pub ratio: f64,
    /// The largest amplitude tried; `None` (or anything larger) means the largest the
    /// control's limits allow from the trim.
    pub largest: Option<f64>,
    /// The departure threshold: a fraction of the nonlinear response's peak.
    pub threshold: f64,
    /// The states watched. Empty: `alpha` (or `w`) and `q` for an elevator or throttle
    /// input, `beta` (or `v`) and `p` for an aileron or rudder input.
    pub states: Vec<String>,
}

impl Default for AmplitudeSteps {
    /// From 0.1 deg by factors of 1.5 to the control limit, 10 percent of the peak.
    fn default() -> Self {
        Self {
            first: 0.1 * DEGREE,
            ratio: 1.5,
            largest: None,
            threshold: 0.1,
            states: Vec::new(),
        }
    }
}

/// One amplitude of the linearity check.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct LinearityPoint {
    /// Input amplitude, rad or throttle units.
    pub amplitude: f64,
    /// Largest `|linear - nonlinear|` of each watched state relative to its nonlinear
    /// peak, in the order of [`LinearityCheck::states`].
    pub errors: Vec<f64>,
    /// The largest of `errors`.
    pub largest: f64,
    /// The watched state it belongs to.
    pub state: String,
}

/// Where the linear prediction departs from the nonlinear one.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct Departure {
    /// The smallest amplitude found whose error exceeds the threshold, rad or throttle
    /// units.
    pub amplitude: f64,
    /// The largest amplitude found below it whose error does not (`None` when the first
    /// amplitude already departs). The crossing is between the two; they
    /// are refined by bisection to within 0.5 percent.
    pub last_within: Option<f64>,
    /// The watched state that departs first.
    pub state: String,
    /// Its relative error at `amplitude`.
    pub error: f64,
}

/// A nonlinear simulation at one of the amplitudes that ended before the duration.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeStop {
    /// The amplitude, rad or throttle units.
    pub amplitude: f64,
    /// Time of the last good sample, s.
    pub time: f64,
    /// When and why, as the simulation says it.
    pub reason: String,
}

/// The linearity check of one input shape.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct LinearityCheck {
    /// The linear model's name.
    pub model: String,
    /// The input's control.
    pub control: String,
    /// Unit of the amplitudes: `rad` or `1` (throttle).
    pub unit: String,
    /// The states watched.
    pub states: Vec<String>,
    /// The departure threshold, a fraction of the peak.
    pub threshold: f64,
    /// The largest amplitude the control's limits allow from its trim value with this
    /// shape, rad or throttle units.
    pub limit: f64,
    /// The first departure, or `None` if the linear prediction stays within the
    /// threshold up to the largest amplitude tried.
    pub departure: Option<Departure>,
    /// A simulation that stopped early (the aircraft reached the ground, say); the
    /// amplitude steps end there.
    pub stopped: Option<AmplitudeStop>,
    /// The error against amplitude, amplitudes increasing: the amplitude steps and the
    /// bisection's points.
    pub curve: Vec<LinearityPoint>,
}

/// The linearity check: the input's shape at increasing amplitudes (its amplitude
/// parameter, for a table its largest `|value|`, replaced by each), the linear response
/// beside the nonlinear one, and the amplitude at which the error of a watched state
/// exceeds the threshold.
pub fn linearity_check(
    aircraft: &Aircraft,
    point: &TrimPoint,
    model: &LinearModel,
    axes: Axes,
    input: &Input,
    options: &ResponseOptions,
    amplitudes: &AmplitudeSteps,
) -> Result<LinearityCheck, ResponseError> {
    check_steps(amplitudes)?;
    let control = input.control.name();
    let peak = shape_amplitude(&input.shape);
    if !(peak > 0.0 && peak.is_finite()) {
        return Err(ResponseError::Options(format!(
            "the {control} input has amplitude {peak}: the sweep needs a shape that moves"
        )));
    }
    let unit = Input {
        control: input.control.clone(),
        shape: scaled(&input.shape, 1.0 / peak),
    };
    let steps = options.steps()?;
    let limit = amplitude_limit(aircraft, point, &unit, options.dt, steps)?;
    let largest = amplitudes.largest.map_or(limit, |a| a.min(limit));
    if amplitudes.first > largest {
        return Err(ResponseError::Options(format!(
            "the first amplitude {:.4} exceeds the largest, {largest:.4} (the {control} limit \
             allows {limit:.4} from its trim value)",
            amplitudes.first
        )));
    }
    let watched = watched_states(model, input, amplitudes)?;
    // The linear response is linear in the amplitude: computed once, scaled.
    let linear = linear_response(model, std::slice::from_ref(&unit), options)?;
    let setup = Setup::new(aircraft, point, model, axes, options)?;
    let errors_at =
        |amplitude: f64| -> Result<Result<LinearityPoint, AmplitudeStop>, ResponseError> {
            let scaled_input = Input {
                control: input.control.clone(),
                shape: scaled(&unit.shape, amplitude),
            };
            let nonlinear = match setup.forced(std::slice::from_ref(&scaled_input))? {
                Ok(series) => series,
                Err(stop) => {
                    return Ok(Err(AmplitudeStop {
                        amplitude,
                        time: stop.time,
                        reason: stop.reason,
                    }))
                }
            };
            let mut errors = Vec::with_capacity(watched.len());
            for &i in &watched {
                let nl = &nonlinear.values[i];
                let peak = nl.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if peak == 0.0 {
                    return Err(ResponseError::NoResponse {
                        state: model.states[i].clone(),
                        control: control.to_string(),
                    });
                }
                let largest = linear.values[i]
                    .iter()
                    .zip(nl)
                    .fold(0.0f64, |m, (l, n)| m.max((amplitude * l - n).abs()));
                errors.push(largest / peak);
            }
            let (worst, largest) = errors.iter().enumerate().fold(
                (0, 0.0f64),
                |(k, m), (j, &e)| if e > m { (j, e) } else { (k, m) },
            );
            Ok(Ok(LinearityPoint {
                amplitude,
                errors,
                largest,
                state: model.states[watched[worst]].clone(),
            }))
        };

    let mut curve: Vec<LinearityPoint> = Vec::new();
    let mut stopped = None;
    let mut amplitude = amplitudes.first;
    loop {
        match errors_at(amplitude)? {
            Ok(p) => curve.push(p),
            Err(stop) => {
                stopped = Some(stop);
                break;
            }
        }
        if amplitude >= largest {
            break;
        }
        amplitude = (amplitude * amplitudes.ratio).min(largest);
    }

    let departure = match curve.iter().position(|p| p.largest > amplitudes.threshold) {
        None => None,
        Some(0) => Some(Departure {
            amplitude: curve[0].amplitude,
            last_within: None,
            state: curve[0].state.clone(),
            error: curve[0].largest,
        }),
        Some(k) => {
            // Bisect (geometrically) between the last amplitude within and the first
            // beyond the threshold.
            let mut within = curve[k - 1].amplitude;
            let mut beyond = curve[k].clone();
            while beyond.amplitude / within > 1.005 {
                let mid = (within * beyond.amplitude).sqrt();
                match errors_at(mid)? {
                    Ok(p) => {
                        if p.largest > amplitudes.threshold {
                            beyond = p.clone();
                        } else {
                            within = mid;
                        }
                        curve.push(p);
                    }
                    Err(stop) => {
                        stopped.get_or_insert(stop);
                        break;
                    }
                }
            }
            Some(Departure {
                amplitude: beyond.amplitude,
                last_within: Some(within),
                state: beyond.state,
                error: beyond.largest,
            })
        }
    };
    curve.sort_by(|a, b| a.amplitude.total_cmp(&b.amplitude));
    Ok(LinearityCheck {
        model: model.name.clone(),
        control: control.to_string(),
        unit: if control == "throttle" { "1" } else { "rad" }.to_string(),
        states: watched.iter().map(|&i| model.states[i].clone()).collect(),
        threshold: amplitudes.threshold,
        limit,
        curve,
        departure,
        stopped,
    })
}

/// Refuses amplitude steps that would not end or mean nothing.
fn check_steps(amplitudes: &AmplitudeSteps) -> Result<(), ResponseError> {
    let positive = |x: f64| x > 0.0 && x.is_finite();
    if !positive(amplitudes.first) {
        return Err(ResponseError::Options(format!(
            "the first amplitude must be positive, got {}",
            amplitudes.first
        )));
    }
    if !(amplitudes.ratio > 1.0 && amplitudes.ratio.is_finite()) {
        return Err(ResponseError::Options(format!(
            "the amplitude ratio must be greater than 1, got {}",
            amplitudes.ratio
        )));
    }
    if let Some(largest) = amplitudes.largest.filter(|&a| !positive(a)) {
        return Err(ResponseError::Options(format!(
            "the largest amplitude must be positive, got {largest}"
        )));
    }
    if !positive(amplitudes.threshold) {
        return Err(ResponseError::Options(format!(
            "the threshold must be positive, got {}",
            amplitudes.threshold
        )));
    }
    Ok(())
}

/// The watched states' indices in the model.
fn watched_states(
    model: &LinearModel,
    input: &Input,
    amplitudes: &AmplitudeSteps,
) -> Result<Vec<usize>, ResponseError> {
    let unknown = |state: &str| ResponseError::UnknownState {
        model: model.name.clone(),
        state: state.to_string(),
        states: model.states.clone(),
    };
    if !amplitudes.states.is_empty() {
        return amplitudes
            .states
            .iter()
            .map(|s| model.state_index(s).ok_or_else(|| unknown(s)))
            .collect();
    }
    use crate::simulate::Control;
    let wanted: [&[&str]; 2] = match input.control {
        Control::Elevator | Control::Throttle | Control::Other { .. } => [&["alpha", "w"], &["q"]],
        Control::Aileron | Control::Rudder => [&["beta", "v"], &["p"]],
    };
    wanted
        .iter()
        .map(|names| {
            names
                .iter()
                .find_map(|s| model.state_index(s))
                .ok_or_else(|| unknown(names[0]))
        })
        .collect()
}

/// The shape's amplitude parameter (a table's largest `|value|`), positive.
fn shape_amplitude(shape: &Shape) -> f64 {
    match *shape {
        Shape::Step { amplitude, .. }
        | Shape::Pulse { amplitude, .. }
        | Shape::Doublet { amplitude, .. }
        | Shape::Ramp { amplitude, .. }
        | Shape::Sine { amplitude, .. } => amplitude.abs(),
        Shape::Table(ref points) => points.iter().fold(0.0f64, |m, &(_, v)| m.max(v.abs())),
    }
}

/// The shape with its values multiplied by `factor`.
fn scaled(shape: &Shape, factor: f64) -> Shape {
    match shape.clone() {
        Shape::Step { amplitude, start } => Shape::Step {
            amplitude: amplitude * factor,
            start,
        },
        Shape::Pulse {
            amplitude,
            start,
            width,
        } => Shape::Pulse {
            amplitude: amplitude * factor,
            start,
            width,
        },
        Shape::Doublet {
            amplitude,
            start,
            width,
        } => Shape::Doublet {
            amplitude: amplitude * factor,
            start,
            width,
        },
        Shape::Ramp {
            amplitude,
            start,
            duration,
        } => Shape::Ramp {
            amplitude: amplitude * factor,
            start,
            duration,
        },
        Shape::Sine {
            amplitude,
            period,
            start,
        } => Shape::Sine {
            amplitude: amplitude * factor,
            period,
            start,
        },
        Shape::Table(points) => {
            Shape::Table(points.into_iter().map(|(t, v)| (t, v * factor)).collect())
        }
    }
}

/// The largest amplitude of a unit-amplitude input the control's limits allow from its
/// trim value, over the times the simulation evaluates it (every half step).
fn amplitude_limit(
    aircraft: &Aircraft,
    point: &TrimPoint,
    unit: &Input,
    dt: f64,
    steps: usize,
) -> Result<f64, ResponseError> {
    let c = unit.control.index();
    let name = unit.control.name();
    let [lo, hi] = aircraft
        .controls
        .defs()
        .iter()
        .find(|d| d.slot() == c)
        .map_or([0.0; 2], |d| d.limits);
    let trim = point.controls.slot(c);
    let (mut up, mut down) = (0.0f64, 0.0f64);
    for k in 0..=2 * steps {
        let v = unit.shape.value(k as f64 * 0.5 * dt);
        up = up.max(v);
        down = down.max(-v);
    }
    let mut limit = f64::INFINITY;
    if up > 0.0 {
        limit = limit.min((hi - trim) / up);
    }
    if down > 0.0 {
        limit = limit.min((trim - lo) / down);
    }
    if !limit.is_finite() {
        return Err(ResponseError::Options(format!(
            "the {name} input is zero over the whole duration"
        )));
    }
    if limit <= 0.0 {
        return Err(ResponseError::Options(format!(
            "the trim {name} {trim:.4} is at its limit [{lo:.4}, {hi:.4}]: no input of this \
             shape fits"
        )));
    }
    Ok(limit)
}
