//! Flight-envelope sweeps: a grid of one to three variables (altitude, speed or Mach,
//! flight-path angle, bank angle or load factor, mass, CG position), each point trimmed
//! and analysed, in parallel.
//!
//! The grid is walked in lines along its speed (or Mach) axis, or its first axis when it
//! has none. Each line starts cold at the point nearest the aircraft's reference
//! condition and walks outwards, each point warm-started from its converged neighbour
//! (continuation, [`trim_from`]): near the stall or the thrust limit the neighbour's
//! solution is a far better start than any cold guess. Lines are independent, so they
//! run in parallel (rayon) and the result does not depend on the number of threads.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::aircraft::Aircraft;
use crate::trim::{trim_from, Condition, TrimError, TrimPoint, TrimSpec, TurnBy};

/// A variable a sweep can vary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// Altitude, m.
    Altitude,
    /// True airspeed, m/s.
    Speed,
    /// Mach number (the airspeed follows from the altitude's speed of sound).
    Mach,
    /// Flight-path angle, rad.
    Gamma,
    /// Bank angle of a steady turn (Euler phi), rad.
    Bank,
    /// Load factor of a steady turn.
    LoadFactor,
    /// Mass, kg; the inertias scale with it (the radii of gyration are kept).
    Mass,
    /// CG position, fraction of the mean chord (table-driven models only).
    Xcg,
}

impl Variable {
    /// The name used in output columns.
    pub fn name(self) -> &'static str {
        match self {
            Variable::Altitude => "altitude",
            Variable::Speed => "speed",
            Variable::Mach => "mach",
            Variable::Gamma => "gamma",
            Variable::Bank => "bank",
            Variable::LoadFactor => "load_factor",
            Variable::Mass => "mass",
            Variable::Xcg => "xcg",
        }
    }

    /// The SI unit of the values.
    pub fn unit(self) -> &'static str {
        match self {
            Variable::Altitude => "m",
            Variable::Speed => "m/s",
            Variable::Gamma | Variable::Bank => "rad",
            Variable::Mass => "kg",
            Variable::Mach | Variable::LoadFactor | Variable::Xcg => "1",
        }
    }

    /// True for the variables that change the aircraft itself, not the condition.
    pub fn changes_aircraft(self) -> bool {
        matches!(self, Variable::Mass | Variable::Xcg)
    }
}

/// One axis of the grid: a variable and its values (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// What varies.
    pub variable: Variable,
    /// Its values, in grid order.
    pub values: Vec<f64>,
}

/// Evenly spaced values from `start` to `end`, `count` of them (both ends included).
pub fn linspace(start: f64, end: f64, count: usize) -> Vec<f64> {
    match count {
        0 => vec![],
        1 => vec![start],
        n => (0..n)
            .map(|i| start + (end - start) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// What to sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// The condition at every point, before the axes' values are put in.
    pub base: TrimSpec,
    /// One to three axes.
    pub axes: Vec<Axis>,
}

/// Why a sweep could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// The grid is not one to three axes of at least one value.
    #[error("{0}")]
    Grid(String),
}

/// One grid point.
#[derive(Debug, Clone)]
pub struct SweepPoint<A> {
    /// Index along each axis.
    pub index: Vec<usize>,
    /// The axes' values here (SI).
    pub values: Vec<f64>,
    /// The analysis of the trim, or why the trim could not be met.
    pub outcome: Result<A, TrimError>,
}

/// A swept grid, points in row-major order of the axes (the last axis fastest).
#[derive(Debug, Clone)]
pub struct SweepResult<A> {
    /// The axes.
    pub axes: Vec<Axis>,
    /// Every point.
    pub points: Vec<SweepPoint<A>>,
}

/// The trim specification of one grid point: the base with the axes' values put in.
/// A Mach number becomes the airspeed at the point's altitude in the aircraft's own
/// atmosphere.
pub fn point_condition(
    aircraft: &Aircraft,
    base: &TrimSpec,
    assignments: &[(Variable, f64)],
) -> TrimSpec {
    let mut spec = *base;
    let mut mach = None;
    for &(variable, value) in assignments {
        match variable {
            Variable::Altitude => spec.altitude = value,
            Variable::Speed => spec.airspeed = value,
            Variable::Mach => mach = Some(value),
            Variable::Gamma => match &mut spec.condition {
                Condition::WingsLevel { gamma }
                | Condition::Turn { gamma, .. }
                | Condition::PullUp { gamma, .. }
                | Condition::Roll { gamma, .. } => *gamma = value,
            },
            Variable::Bank => spec.condition = with_turn(spec.condition, TurnBy::Bank(value)),
            Variable::LoadFactor => {
                spec.condition = with_turn(spec.condition, TurnBy::LoadFactor(value))
            }
            Variable::Mass | Variable::Xcg => {}
        }
    }
    if let Some(mach) = mach {
        spec.airspeed = mach
            * aircraft
                .environment
                .atmosphere
                .at(spec.altitude)
                .speed_of_sound;
    }
    spec
}

/// The condition as a steady turn given by `by`, keeping its flight-path angle (and a
/// turn's sideslip rule).
fn with_turn(condition: Condition, by: TurnBy) -> Condition {
    let sideslip = match condition {
        Condition::Turn { sideslip, .. } => sideslip,
        _ => Default::default(),
    };
    Condition::Turn {
        by,
        gamma: condition.gamma(),
        sideslip,
    }
}

/// The aircraft of a grid point: the base aircraft with the swept mass (inertias scaled
/// with it) and CG position (table-driven models, whose moment data can be moved).
pub fn build_aircraft(base: &Aircraft, values: &[(Variable, f64)]) -> Result<Aircraft, String> {
    let mut aircraft = base.clone();
    for &(variable, value) in values {
        match variable {
            Variable::Mass => {
                if !(value > 0.0 && value.is_finite()) {
                    return Err(format!("mass must be positive, got {value} kg"));
                }
                aircraft = with_mass(&aircraft, value);
            }
            Variable::Xcg => match &mut aircraft.aerodynamics {
                crate::aircraft::Aerodynamics::F16(f16) => f16.xcg = value,
                crate::aircraft::Aerodynamics::Graph(g) => g
                    .set_parameter("xcg", value)
                    .map_err(|e| format!("the CG of '{}' cannot be swept: {e}", base.name))?,
                crate::aircraft::Aerodynamics::Derivatives(_) => {
                    return Err(format!(
                        "the CG of '{}' cannot be swept: its derivatives belong to one CG position",
                        base.name
                    ))
                }
            },
            _ => {}
        }
    }
    Ok(aircraft)
}

/// The aircraft with a swept mass (inertias scaled with it).
pub fn with_mass(aircraft: &Aircraft, mass: f64) -> Aircraft {
    let mut a = aircraft.clone();
    let k = mass / a.mass.mass;
    a.mass.mass = mass;
    a.mass.ixx *= k;
    a.mass.iyy *= k;
    a.mass.izz *= k;
    a.mass.ixz *= k;
    a
}

/// Sweeps a grid. `build` gives the aircraft of a point from the values of the axes that
/// change the aircraft (mass, CG; empty when none does); `analyze` turns a converged
/// trim into the point's result; `progress` is called with `(done, total)` as points
/// finish, from any thread.
pub fn sweep<A, B, F, P>(
    spec: &SweepSpec,
    build: B,
    analyze: F,
    progress: P,
) -> Result<SweepResult<A>, SweepError>
where
    A: Send,
    B: Fn(&[(Variable, f64)]) -> Result<Aircraft, String> + Sync,
    F: Fn(&Aircraft, &TrimPoint) -> A + Sync,
    P: Fn(usize, usize) + Sync,
{
    let axes = &spec.axes;
    if axes.is_empty() || axes.len() > 3 {
        return Err(SweepError::Grid(format!(
            "a sweep has one to three varying quantities, got {}",
            axes.len()
        )));
    }
    if let Some(a) = axes.iter().find(|a| a.values.is_empty()) {
        return Err(SweepError::Grid(format!(
            "{} has no values",
            a.variable.name()
        )));
    }
    for (i, a) in axes.iter().enumerate() {
        if axes[..i].iter().any(|b| b.variable == a.variable) {
            return Err(SweepError::Grid(format!(
                "{} is swept twice",
                a.variable.name()
            )));
        }
    }
    if axes.iter().any(|a| a.variable == Variable::Speed)
        && axes.iter().any(|a| a.variable == Variable::Mach)
    {
        return Err(SweepError::Grid("sweep speed or Mach, not both".into()));
    }
    let line_axis = axes
        .iter()
        .position(|a| matches!(a.variable, Variable::Speed | Variable::Mach))
        .unwrap_or(0);
    let shape: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
    let total: usize = shape.iter().product();
    // Every combination of the other axes is one line.
    let others: Vec<usize> = (0..axes.len()).filter(|&i| i != line_axis).collect();
    let line_count: usize = others.iter().map(|&i| shape[i]).product();
    let done = AtomicUsize::new(0);

    let lines: Vec<Vec<SweepPoint<A>>> = (0..line_count)
        .into_par_iter()
        .map(|line| {
            // The line's fixed indices.
            let mut index = vec![0; axes.len()];
            let mut rest = line;
            for &i in others.iter().rev() {
                index[i] = rest % shape[i];
                rest /= shape[i];
            }
            let fixed: Vec<(Variable, f64)> = others
                .iter()
                .map(|&i| (axes[i].variable, axes[i].values[index[i]]))
                .collect();
            let aircraft_values: Vec<(Variable, f64)> = fixed
                .iter()
                .copied()
                .chain(std::iter::once((axes[line_axis].variable, 0.0)))
                .filter(|(v, _)| v.changes_aircraft())
                .collect();
            let line_values = &axes[line_axis].values;
            let mut points: Vec<Option<SweepPoint<A>>> =
                (0..line_values.len()).map(|_| None).collect();
            // A line along an aircraft-changing axis rebuilds the aircraft per point.
            let line_changes_aircraft = axes[line_axis].variable.changes_aircraft();
            let shared = if line_changes_aircraft {
                None
            } else {
                Some(build(&aircraft_values))
            };
            let seed = seed_index(line_values, spec.base.airspeed, axes[line_axis].variable);
            let order = (seed..line_values.len()).chain((0..seed).rev());
            let mut previous: Option<TrimPoint> = None;
            let mut seed_solution: Option<TrimPoint> = None;
            for k in order {
                if k + 1 == seed {
                    // Walking down from the seed: start from the seed's solution again.
                    previous = seed_solution.clone();
                }
                let value = line_values[k];
                let mut assignments = fixed.clone();
                assignments.push((axes[line_axis].variable, value));
                let owned;
                let aircraft = match &shared {
                    Some(a) => a.as_ref(),
                    None => {
                        let values: Vec<(Variable, f64)> = assignments
                            .iter()
                            .copied()
                            .filter(|(v, _)| v.changes_aircraft())
                            .collect();
                        owned = build(&values);
                        owned.as_ref()
                    }
                };
                let mut point_index = index.clone();
                point_index[line_axis] = k;
                let values: Vec<f64> = (0..axes.len())
                    .map(|i| axes[i].values[point_index[i]])
                    .collect();
                let outcome = match aircraft {
                    Err(reason) => Err(TrimError::Condition(reason.clone())),
                    Ok(aircraft) => {
                        let point_spec = point_condition(aircraft, &spec.base, &assignments);
                        let result = trim_from(aircraft, &point_spec, previous.as_ref());
                        match &result {
                            Ok(p) => previous = Some(p.clone()),
                            Err(TrimError::Limit { best, .. }) => previous = Some((**best).clone()),
                            Err(_) => {}
                        }
                        result.map(|p| analyze(aircraft, &p))
                    }
                };
                if k == seed {
                    seed_solution = previous.clone();
                }
                points[k] = Some(SweepPoint {
                    index: point_index,
                    values,
                    outcome,
                });
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            }
            points
                .into_iter()
                .map(|p| p.expect("every point of the line is visited"))
                .collect()
        })
        .collect();

    // Row-major order of the axes.
    let mut points: Vec<SweepPoint<A>> = lines.into_iter().flatten().collect();
    points.sort_by(|a, b| a.index.cmp(&b.index));
    Ok(SweepResult {
        axes: axes.clone(),
        points,
    })
}

/// The index of the line's cold start: nearest the reference speed on a speed axis,
/// the middle of any other.
fn seed_index(values: &[f64], reference_speed: f64, variable: Variable) -> usize {
    match variable {
        Variable::Speed => values
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1 - reference_speed)
                    .abs()
                    .total_cmp(&(b.1 - reference_speed).abs())
            })
            .map_or(0, |(i, _)| i),
        _ => values.len() / 2,
    }
}
