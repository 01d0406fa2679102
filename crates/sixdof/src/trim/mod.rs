//! Trim: steady flight conditions (theory.md, "Steady (trimmed) flight") solved for the
//! attitude, body rates and controls at once.
//!
//! The unknowns are the attitude, the body rates, the four controls with a role and the
//! turn or pitch rate, with the internal states the models leave open
//! ([`problem`](self) docs); the residuals the six accelerations and six constraints of
//! the condition (its kinematics, the flight-path angle, the sideslip rule, the given
//! bank, rate or load factor). They are solved by Levenberg-Marquardt iteration
//! (Marquardt 1963; Nocedal & Wright, *Numerical Optimization*, 10.3) on the exact
//! Jacobian from dual numbers, from a starting guess that balances lift and weight.
//! Controls without a role (flaps, gear) are held at the aircraft's settings
//! ([`crate::aircraft::ControlSet::set`]).
//!
//! With the throttle fixed ([`trim_at_throttle`]), or for an aircraft without
//! propulsion, the flight-path angle `gamma` takes the throttle's place among the
//! unknowns: the trim is the steady glide (or climb) at that throttle, where
//! `tan(gamma) = (T - D) / L` for thrust along the flight path.
//!
//! The solve is unconstrained; the limits of the controls and the data range of the
//! aerodynamic model are checked at the solution ([`limits`]), so that a trim that cannot
//! be met says which limit stops it and by how much. A residual or unknown that is not
//! finite at any iteration is refused, never taken for convergence.

mod condition;
pub mod earth;
pub mod limits;
mod problem;
mod solver;

pub use condition::{
    Condition, PullUpBy, Request, RequestError, Sideslip, TrimSpec, TurnBy, MIN_TRIM_AIRSPEED,
};
pub use earth::EarthFrame;
pub use limits::{LimitedQuantity, Side, Violation};

use condition::check_spec;
use limits::{alpha_data, alpha_violation, violations, within_limits};
use problem::{Problem, Vector, ALPHA, BASE};
use solver::{max_abs, solve, Weighting, CONVERGED};

use crate::aircraft::{Aircraft, ControlRole, ControlUnit};
use crate::eom::{flight_path_angles, state_derivative_and_dynamics, Outputs};
use crate::state::{Controls, State};

/// A trimmed flight condition.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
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
    /// What the user should know: instantaneous conditions, a held throttle, data ranges.
    pub notes: Vec<TrimNote>,
    /// `Some(throttle)` where the throttle was held and the flight-path angle solved
    /// (a glide or a climb at a given throttle, or an aircraft without propulsion, whose
    /// throttle is its lower limit); then `spec.condition` carries the solved gamma.
    pub fixed_throttle: Option<f64>,
}

/// Something the user should know about a trim point; `Display` gives it in words.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum TrimNote {
    /// The condition holds at one instant only (a pull-up or a steady roll): theta or phi
    /// changes as the aircraft rotates.
    Instantaneous {
        /// The condition trimmed.
        condition: Condition,
    },
    /// No propulsion: the steady glide, its flight-path angle `gamma` (rad) solved.
    Glide {
        /// The solved flight-path angle, rad.
        gamma: f64,
    },
    /// The throttle was held and the flight-path angle `gamma` (rad) solved.
    ThrottleHeld {
        /// The held throttle setting.
        throttle: f64,
        /// The solved flight-path angle, rad.
        gamma: f64,
    },
    /// Alpha, beta or Mach at the trim lies outside the aerodynamic data, in words.
    OutsideData(String),
}

impl std::fmt::Display for TrimNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TrimNote::Instantaneous { condition } => {
                let (name, angle) = match condition {
                    Condition::Roll { .. } => ("a steady roll", "phi"),
                    Condition::PullUp { .. } => ("a pull-up", "theta"),
                    _ => ("this condition", "the attitude"),
                };
                write!(
                    f,
                    "{name} is an instantaneous condition: {angle} changes as the aircraft \
                     {}, so gravity's components and the accelerations are zero at this \
                     instant only",
                    if angle == "phi" { "rolls" } else { "pitches" }
                )
            }
            TrimNote::Glide { gamma } => write!(
                f,
                "no propulsion: the steady glide, its flight-path angle {:.2} deg solved",
                gamma.to_degrees()
            ),
            TrimNote::ThrottleHeld { throttle, gamma } => write!(
                f,
                "throttle held at {throttle:.3}: the flight-path angle {:.2} deg is solved",
                gamma.to_degrees()
            ),
            TrimNote::OutsideData(text) => f.write_str(text),
        }
    }
}

serialize_as_text!(TrimNote);

/// Why a trim could not be met.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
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
         best point alpha {:.2} deg, theta {:.2} deg, elevator {}, throttle {:.3}{}",
        best.outputs.alpha.to_degrees(), best.state.theta.to_degrees(), limits::shown(best.controls.elevator, *elevator_unit),
        best.controls.throttle, diagnosis.as_ref().map_or(String::new(), |d| format!(": {d}"))
    )]
    NoConvergence {
        /// What the best point says about why (for example: it sits past the model's
        /// alpha data, so the condition is below the stall speed).
        diagnosis: Option<String>,
        /// Name of the largest residual.
        residual_name: String,
        /// Its value.
        residual: f64,
        /// Iterations taken.
        iterations: usize,
        /// The best point reached.
        best: Box<TrimPoint>,
        /// The unit of the aircraft's elevator control (rad, or a fraction of travel).
        elevator_unit: ControlUnit,
    },
}

fn best_note(best: &TrimPoint) -> String {
    format!(
        " (the equations balance there to {:.1e}, at alpha {:.2} deg)",
        best.residual,
        best.outputs.alpha.to_degrees()
    )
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
    let fixed = match aircraft.controls.role(ControlRole::Throttle) {
        Some(_) if aircraft.has_thrust() => None,
        _ => Some(aircraft.controls.limits(ControlRole::Throttle)[0]),
    };
    trim_solve(aircraft, spec, start, fixed, None)
}

/// Trims straight and level flight (wings level, `gamma` of the condition) unaccelerated
/// relative to a round Earth, at the frame's point and heading ([`earth`]): the trim
/// NASA's check cases fly from. The state's velocity is relative to the Earth, its rates
/// relative to inertial space (the frame's), its `psi` the heading.
pub fn trim_over(
    aircraft: &Aircraft,
    spec: &TrimSpec,
    frame: &EarthFrame,
) -> Result<TrimPoint, TrimError> {
    if !matches!(spec.condition, Condition::WingsLevel { .. }) {
        return Err(TrimError::Condition(
            "over a round Earth, trim holds wings-level flight only".to_string(),
        ));
    }
    let fixed = match aircraft.controls.role(ControlRole::Throttle) {
        Some(_) if aircraft.has_thrust() => None,
        _ => Some(aircraft.controls.limits(ControlRole::Throttle)[0]),
    };
    trim_solve(aircraft, spec, None, fixed, Some(frame))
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
    if !aircraft.has_thrust() {
        return Err(TrimError::Condition(format!(
            "{} has no propulsion: it trims in its steady glide, and a throttle has no effect",
            aircraft.name
        )));
    }
    let [lo, hi] = aircraft.controls.limits(ControlRole::Throttle);
    if !(throttle >= lo && throttle <= hi) {
        return Err(TrimError::Condition(format!(
            "throttle {throttle} is outside its limits [{lo}, {hi}]"
        )));
    }
    trim_solve(aircraft, spec, start, Some(throttle), None)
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
    earth: Option<&EarthFrame>,
) -> Result<TrimPoint, TrimError> {
    check_spec(aircraft, spec, fixed_throttle)?;
    if let Err(message) = aircraft.check_shape() {
        return Err(TrimError::Condition(message));
    }
    if earth.is_none() {
        aircraft
            .check_round_earth_needs(crate::world::Planet::Flat)
            .map_err(TrimError::Condition)?;
    }
    let mut problem = Problem::new(
        aircraft,
        TrimSpec {
            condition: solved_condition(spec.condition),
            ..*spec
        },
        fixed_throttle,
    );
    problem.earth = earth.copied();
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
            residual_name: problem.residual_name(largest),
            residual: value,
            iterations: total_iterations,
            best: Box::new(point),
            elevator_unit: aircraft
                .controls
                .role(ControlRole::Elevator)
                .map_or(ControlUnit::Angle, |d| d.unit),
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
/// iterations: each start with the internal states' residuals as their models give
/// them ([`Weighting::Capped`]), then, where none converges and the aircraft has
/// internal states, each again with those residuals equilibrated
/// ([`Weighting::Equilibrated`]): the two weigh the same equations differently, and
/// where one's path stalls (the c172p's, on its drag's kink in sideslip) the other's
/// may not.
fn best_solution(problem: &Problem, start: Option<&TrimPoint>) -> (Vector, Vector, usize) {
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
    // A neighbour's point as it is; a cold start with its engines settled, once, when
    // first tried.
    let mut starts: Vec<(Vector, bool)> = start
        .map(|p| (problem.guess_from(p), true))
        .into_iter()
        .chain(cold.map(|z| (z, false)))
        .collect();
    let weightings: &[Weighting] = if problem.unknowns() > BASE {
        &[Weighting::Capped, Weighting::Equilibrated]
    } else {
        &[Weighting::Capped]
    };
    // The smallest residual of all starts, and of those within the limits.
    let mut best: Option<(Vector, Vector)> = None;
    let mut best_within: Option<(Vector, Vector)> = None;
    // The first start that converged past a limit: the answer unless another converges
    // within the limits (the c172r at its reference speed balances at throttle 0.66
    // and, past its throttle's travel, at 1.34).
    let mut converged_past_limits: Option<(Vector, Vector)> = None;
    let mut total_iterations = 0;
    // A residual at a non-finite point is no better than a non-finite residual.
    let size = |z: &Vector, r: &Vector| {
        if max_abs(z).is_finite() {
            max_abs(r)
        } else {
            f64::INFINITY
        }
    };
    'all: for &weighting in weightings {
        for (guess, settled) in starts.iter_mut() {
            if !*settled {
                *guess = problem.settled(*guess);
                *settled = true;
            }
            let (z, r, iterations) = solve(problem, *guess, weighting);
            total_iterations += iterations;
            let this = size(&z, &r);
            let smaller = |b: &Option<(Vector, Vector)>| {
                b.as_ref().is_none_or(|(zb, rb)| this < size(zb, rb))
            };
            let within = within_limits(problem, &z);
            if smaller(&best) {
                best = Some((z, r));
            }
            if within && smaller(&best_within) {
                best_within = Some((z, r));
            }
            if this <= 1e-12 {
                if within {
                    break 'all;
                }
                converged_past_limits.get_or_insert((z, r));
            }
        }
        let converged =
            |b: &Option<(Vector, Vector)>| b.as_ref().is_some_and(|(z, r)| size(z, r) <= CONVERGED);
        if converged(&best_within) {
            break;
        }
    }
    let within = best_within.filter(|(z, r)| size(z, r) <= CONVERGED);
    let (z, r) = within
        .or(converged_past_limits)
        .or(best)
        .expect("at least one start");
    (z, r, total_iterations)
}

/// Why a solution is not a number, if it is not: a residual or unknown that is not
/// finite (the aircraft's data overflow, or give no forces, there).
fn non_finite(problem: &Problem, z: &Vector, r: &Vector) -> Option<String> {
    let where_ = format!(
        "at {:.0} m, {} m/s",
        problem.spec.altitude, problem.spec.airspeed
    );
    if let Some(i) = z.iter().position(|x| !x.is_finite()) {
        return Some(format!(
            "trim failed: the unknown {} is {} {where_}: the aircraft's equations cannot be solved there",
            problem.unknown_name(i), z[i]
        ));
    }
    r.iter().position(|x| !x.is_finite()).map(|i| {
        format!(
            "trim failed: the residual {} is {} {where_} (alpha {:.2} deg): the aircraft's \
             forces or moments are not finite there; check its data",
            problem.residual_name(i),
            r[i],
            z[ALPHA].to_degrees()
        )
    })
}

fn trim_point(problem: &Problem, z: &Vector, r: &Vector, iterations: usize) -> TrimPoint {
    let (state, controls) = problem.state(z);
    let (xdot, d) = state_derivative_and_dynamics(problem.aircraft, &state, &controls);
    // Over a round Earth the outputs are those of its equations, and the attitude is
    // held in the local frame: no turn.
    let (d, turn_rate) = match &problem.earth {
        Some(earth) => (
            earth.accelerations(problem.aircraft, &state, &controls),
            0.0,
        ),
        None => (d, xdot.psi),
    };
    let outputs = crate::eom::outputs(problem.aircraft, &d);
    let (gamma, _, mu) = flight_path_angles(&state);
    let mut notes = Vec::new();
    if problem.spec.condition.is_instantaneous() {
        notes.push(TrimNote::Instantaneous {
            condition: problem.spec.condition,
        });
    }
    match problem.fixed_throttle {
        Some(_) if !problem.aircraft.has_thrust() => notes.push(TrimNote::Glide { gamma }),
        Some(throttle) => notes.push(TrimNote::ThrottleHeld { throttle, gamma }),
        None => {}
    }
    notes.extend(
        problem
            .aircraft
            .aerodynamics
            .data_range()
            .violations(outputs.alpha, outputs.beta, outputs.mach)
            .into_iter()
            .map(TrimNote::OutsideData),
    );
    TrimPoint {
        spec: problem.spec,
        state,
        controls,
        outputs,
        flight_path_angle: gamma,
        flight_path_bank: mu,
        turn_rate,
        residual: max_abs(&r[..6]),
        iterations,
        notes,
        fixed_throttle: problem.fixed_throttle,
    }
}
