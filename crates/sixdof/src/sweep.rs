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
//! [`sweep`] collects the grid; [`sweep_each`] hands the points on in order as each
//! chunk of lines is done, holding at most [`held_points`] of them.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::aircraft::{Aerodynamics, Aircraft};
use crate::analysis::EnvelopePoint;
use crate::trim::{trim_from, Condition, Sideslip, TrimError, TrimPoint, TrimSpec, TurnBy};

/// A variable a sweep can vary.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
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
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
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
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// The condition at every point, before the axes' values are put in.
    pub base: TrimSpec,
    /// One to three axes.
    pub axes: Vec<Axis>,
}

/// Why a sweep could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The grid is not one to three axes of at least one value.
    #[error("{0}")]
    Grid(String),
}

/// One grid point.
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde", serde(bound = "A: serde::Serialize"))]
pub struct SweepPoint<A> {
    /// Index along each axis.
    pub index: Vec<usize>,
    /// The axes' values here (SI).
    pub values: Vec<f64>,
    /// The analysis of the trim, or why the trim could not be met (serialised as
    /// `{"analysis": ...}` or `{"error": "..."}`).
    #[cfg_attr(feature = "serde", serde(serialize_with = "serialize_outcome"))]
    pub outcome: Result<A, TrimError>,
}

/// A point's outcome as `{"analysis": ...}` or `{"error": "..."}` (with the `serde`
/// feature).
#[cfg(feature = "serde")]
pub(crate) fn serialize_outcome<A: serde::Serialize, E: std::fmt::Display, S: serde::Serializer>(
    outcome: &Result<A, E>,
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let mut m = s.serialize_map(Some(1))?;
    match outcome {
        Ok(a) => m.serialize_entry("analysis", a)?,
        Err(e) => m.serialize_entry("error", &e.to_string())?,
    }
    m.end()
}

/// A swept grid, points in row-major order of the axes (the last axis fastest).
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[derive(Debug, Clone)]
#[non_exhaustive]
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
            Variable::Xcg => aircraft
                .set("xcg", value)
                .map_err(|e| format!("the CG of '{}' cannot be swept: {e}", base.name))?,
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

/// `x` rounded to `digits` significant figures (the binary value nearest that decimal):
/// removes the last-bit noise of arithmetic, so `0.2 + 0.1` reads `0.3`.
pub fn significant(x: f64, digits: usize) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.*e}", digits - 1).parse().unwrap_or(x)
}

/// The values of a range `start..end` of `count` points as the program grids them:
/// `start + i (end - start) / (count - 1)`, rounded to 12 significant figures, so a
/// grid of round numbers reads round.
pub fn grid_values(start: f64, end: f64, count: usize) -> Vec<f64> {
    match count {
        0 => vec![],
        1 => vec![start],
        n => (0..n)
            .map(|i| significant(start + i as f64 * (end - start) / (n - 1) as f64, 12))
            .collect(),
    }
}

/// Refuses an aircraft without aerodynamics: a sweep trims every point.
pub fn trimmable(aircraft: &Aircraft) -> Result<(), String> {
    if aircraft.aerodynamics == Aerodynamics::None {
        return Err(format!(
            "{} has no aerodynamics: a sweep trims every point, and a rigid body under gravity has no trim",
            aircraft.name
        ));
    }
    Ok(())
}

/// The sweep of `axes` with the `fixed` values held: the aircraft with the fixed mass
/// and CG put in, and the grid, every point a steady turn where a bank or load factor
/// is given (else wings level), from the aircraft's reference condition.
pub fn plan(
    base: &Aircraft,
    fixed: &[(Variable, f64)],
    axes: Vec<Axis>,
) -> Result<(Aircraft, SweepSpec), String> {
    trimmable(base)?;
    let changes: Vec<(Variable, f64)> = fixed
        .iter()
        .copied()
        .filter(|(v, _)| v.changes_aircraft())
        .collect();
    let aircraft = build_aircraft(base, &changes)?;
    let turns = fixed
        .iter()
        .map(|(v, _)| *v)
        .chain(axes.iter().map(|a| a.variable))
        .any(|v| matches!(v, Variable::Bank | Variable::LoadFactor));
    let condition = if turns {
        Condition::Turn {
            by: TurnBy::Bank(0.0),
            gamma: 0.0,
            sideslip: Sideslip::Zero,
        }
    } else {
        Condition::WingsLevel { gamma: 0.0 }
    };
    let start = TrimSpec {
        altitude: aircraft.reference.altitude,
        airspeed: aircraft.reference.speed,
        condition,
    };
    let spec = SweepSpec {
        base: point_condition(&aircraft, &start, fixed),
        axes,
    };
    Ok((aircraft, spec))
}

/// The per-point columns of a sweep's table, SI units and radians: the trim, then the
/// modes of the seed's decoupled models, then the handling-quality level (worst
/// criterion) and the largest real part of the modes' eigenvalues (1/s).
pub const COLUMNS: [&str; 22] = [
    "alpha",
    "beta",
    "theta",
    "phi",
    "elevator",
    "aileron",
    "rudder",
    "throttle",
    "load_factor",
    "mach",
    "residual",
    "short_period_frequency",
    "short_period_damping",
    "phugoid_frequency",
    "phugoid_damping",
    "dutch_roll_frequency",
    "dutch_roll_damping",
    "roll_time_constant",
    "spiral_time_to_half",
    "spiral_time_to_double",
    "handling_level",
    "largest_real_part",
];

/// The values of [`COLUMNS`] at an analysed point (none where a mode is not there: a
/// split phugoid has no frequency).
pub fn columns(a: &EnvelopePoint) -> Vec<Option<f64>> {
    let t = &a.trim;
    let c = &t.controls;
    let modes = a.decoupled_modes();
    let mode = |name: &str| modes.iter().find(|m| m.name == name);
    let frequency = |name: &str| mode(name).and_then(|m| m.natural_frequency);
    let damping = |name: &str| mode(name).and_then(|m| m.damping_ratio);
    let largest_real = modes
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(None, |acc: Option<f64>, x| {
            Some(acc.map_or(x, |a| a.max(x)))
        });
    vec![
        Some(t.outputs.alpha),
        Some(t.outputs.beta),
        Some(t.state.theta),
        Some(t.state.phi),
        Some(c.elevator),
        Some(c.aileron),
        Some(c.rudder),
        Some(c.throttle),
        Some(t.outputs.load_factor),
        Some(t.outputs.mach),
        Some(t.residual),
        frequency("short_period"),
        damping("short_period"),
        frequency("phugoid"),
        damping("phugoid"),
        frequency("dutch_roll"),
        damping("dutch_roll"),
        mode("roll").and_then(|m| m.time_constant),
        mode("spiral").and_then(|m| m.time_to_half),
        mode("spiral").and_then(|m| m.time_to_double),
        a.handling
            .as_ref()
            .and_then(|h| h.level().number())
            .map(f64::from),
        largest_real,
    ]
}

/// A point's status, `ok`, `limit`, `no_convergence` or `invalid`, and the reason in
/// words.
pub fn status<A>(outcome: &Result<A, TrimError>) -> (&'static str, String) {
    match outcome {
        Ok(_) => ("ok", String::new()),
        Err(e @ TrimError::Limit { violations, .. }) => (
            "limit",
            violations
                .first()
                .map_or_else(|| e.to_string(), |v| v.to_string()),
        ),
        Err(e @ TrimError::NoConvergence { .. }) => ("no_convergence", e.to_string()),
        Err(e @ TrimError::Condition(_)) => ("invalid", e.to_string()),
    }
}

/// The quantity that stops a failed trim: a control, `alpha`, or empty.
pub fn limiting<A>(outcome: &Result<A, TrimError>) -> &'static str {
    match outcome {
        Err(TrimError::Limit { violations, .. }) => {
            violations.first().map_or("", |v| v.quantity.name())
        }
        Err(TrimError::NoConvergence {
            diagnosis: Some(_), ..
        }) => "alpha",
        _ => "",
    }
}

/// The number of lines of the grid (see the module's documentation): the units
/// [`sweep_lines`] splits a sweep into.
pub fn line_count(axes: &[Axis]) -> Result<usize, SweepError> {
    Ok(Lines::new(axes)?.count)
}

/// The points of lines `lines` of the grid (numbered as [`line_count`] counts them), in
/// row-major order, each line walked in parallel exactly as [`sweep`] walks it: the
/// points of a sweep split into ranges of lines equal those of the whole sweep.
pub fn sweep_lines<A, B, F>(
    spec: &SweepSpec,
    lines: std::ops::Range<usize>,
    build: B,
    analyze: F,
) -> Result<Vec<SweepPoint<A>>, SweepError>
where
    A: Send,
    B: Fn(&[(Variable, f64)]) -> Result<Aircraft, String> + Sync,
    F: Fn(&Aircraft, &TrimPoint) -> A + Sync,
{
    let grid = Lines::new(&spec.axes)?;
    if lines.end > grid.count {
        return Err(SweepError::Grid(format!(
            "lines {}..{} of a grid of {} lines",
            lines.start, lines.end, grid.count
        )));
    }
    let walked: Vec<Vec<SweepPoint<A>>> = lines
        .into_par_iter()
        .map(|line| walk_line(spec, &grid, line, &build, &analyze, &|| {}))
        .collect();
    let mut points: Vec<SweepPoint<A>> = walked.into_iter().flatten().collect();
    points.sort_by(|a, b| a.index.cmp(&b.index));
    Ok(points)
}

/// Sweeps a grid and collects every point. `build` gives the aircraft of a point from
/// the values of the axes that change the aircraft (mass, CG; empty when none does);
/// `analyze` turns a converged trim into the point's result; `progress` is called with
/// `(done, total)` as points finish, from any thread. The same points as [`sweep_each`],
/// held together.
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
    let mut points = Vec::new();
    sweep_each(spec, build, analyze, progress, |point| {
        points.push(point);
        Ok::<(), SweepError>(())
    })?;
    Ok(SweepResult {
        axes: spec.axes.clone(),
        points,
    })
}

/// Lines of the grid computed together (in parallel) before their points are handed on.
const LINES_PER_CHUNK: usize = 64;

/// Sweeps a grid and hands each point to `sink` in row-major order of the axes (the
/// last axis fastest), as soon as its part of the grid is done: the grid is computed in
/// chunks of whole slabs of the first axis, each chunk's lines in parallel, so at most
/// [`held_points`] points are held at a time. `build`, `analyze` and `progress` are as
/// for [`sweep`]; the points are the same. Stops at the first error of `sink`.
pub fn sweep_each<A, B, F, P, S, E>(
    spec: &SweepSpec,
    build: B,
    analyze: F,
    progress: P,
    mut sink: S,
) -> Result<(), E>
where
    A: Send,
    B: Fn(&[(Variable, f64)]) -> Result<Aircraft, String> + Sync,
    F: Fn(&Aircraft, &TrimPoint) -> A + Sync,
    P: Fn(usize, usize) + Sync,
    S: FnMut(SweepPoint<A>) -> Result<(), E>,
    E: From<SweepError>,
{
    let grid = Lines::new(&spec.axes)?;
    let done = AtomicUsize::new(0);
    let walk = |line: usize| {
        walk_line(spec, &grid, line, &build, &analyze, &|| {
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, grid.total)
        })
    };
    let chunk = grid.lines_per_chunk();
    for first in (0..grid.count).step_by(chunk) {
        let lines: Vec<Vec<SweepPoint<A>>> = (first..(first + chunk).min(grid.count))
            .into_par_iter()
            .map(&walk)
            .collect();
        let mut points: Vec<SweepPoint<A>> = lines.into_iter().flatten().collect();
        points.sort_by(|a, b| a.index.cmp(&b.index));
        for point in points {
            sink(point)?;
        }
    }
    Ok(())
}

/// How many points [`sweep_each`] holds at most at once for these axes (all of them
/// when the grid's lines run along its first axis and it has others, as a speed-by-gamma
/// grid does), or an error for a grid that cannot be swept.
pub fn held_points(axes: &[Axis]) -> Result<usize, SweepError> {
    let grid = Lines::new(axes)?;
    Ok((grid.lines_per_chunk() * grid.shape[grid.axis]).min(grid.total))
}

/// The grid as lines along one axis (speed or Mach, else the first): every combination
/// of the other axes' indices is one line, numbered in row-major order of those axes.
struct Lines<'a> {
    axes: &'a [Axis],
    /// The axis the lines run along.
    axis: usize,
    /// The other axes, in order.
    others: Vec<usize>,
    shape: Vec<usize>,
    /// Number of lines.
    count: usize,
    /// Number of points.
    total: usize,
}

impl<'a> Lines<'a> {
    fn new(axes: &'a [Axis]) -> Result<Self, SweepError> {
        check_axes(axes)?;
        let axis = axes
            .iter()
            .position(|a| matches!(a.variable, Variable::Speed | Variable::Mach))
            .unwrap_or(0);
        let shape: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
        let others: Vec<usize> = (0..axes.len()).filter(|&i| i != axis).collect();
        Ok(Self {
            axes,
            axis,
            count: others.iter().map(|&i| shape[i]).product(),
            total: shape.iter().product(),
            others,
            shape,
        })
    }

    /// Lines per chunk: whole slabs of the first axis (lines numbered with the first
    /// axis outermost hold one contiguous block of row-major points per slab), at least
    /// [`LINES_PER_CHUNK`] lines; the whole grid when the lines run along the first axis.
    fn lines_per_chunk(&self) -> usize {
        if self.axis == 0 {
            return self.count;
        }
        let per_slab = self.count / self.shape[0];
        per_slab * LINES_PER_CHUNK.div_ceil(per_slab)
    }

    /// The index of the line's first point (its index along the line axis is 0).
    fn start(&self, line: usize) -> Vec<usize> {
        let mut index = vec![0; self.axes.len()];
        let mut rest = line;
        for &i in self.others.iter().rev() {
            index[i] = rest % self.shape[i];
            rest /= self.shape[i];
        }
        index
    }
}

/// Checks that the grid is one to three distinct axes of at least one value each, not
/// both speed and Mach.
fn check_axes(axes: &[Axis]) -> Result<(), SweepError> {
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
    Ok(())
}

/// Trims and analyses one line of the grid, from its seed outwards with continuation;
/// its points in order along the line. `tick` is called after each point.
fn walk_line<A, B, F>(
    spec: &SweepSpec,
    grid: &Lines,
    line: usize,
    build: &B,
    analyze: &F,
    tick: &(dyn Fn() + Sync),
) -> Vec<SweepPoint<A>>
where
    B: Fn(&[(Variable, f64)]) -> Result<Aircraft, String> + Sync,
    F: Fn(&Aircraft, &TrimPoint) -> A + Sync,
{
    let axes = grid.axes;
    let line_axis = grid.axis;
    let index = grid.start(line);
    let fixed: Vec<(Variable, f64)> = grid
        .others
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
    let mut points: Vec<Option<SweepPoint<A>>> = (0..line_values.len()).map(|_| None).collect();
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
        tick();
    }
    points
        .into_iter()
        .map(|p| p.expect("every point of the line is visited"))
        .collect()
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::builtin;

    fn spec(axes: Vec<Axis>) -> SweepSpec {
        SweepSpec {
            base: TrimSpec {
                altitude: 0.0,
                airspeed: 53.6,
                condition: Condition::WingsLevel { gamma: 0.0 },
            },
            axes,
        }
    }

    fn axis(variable: Variable, start: f64, end: f64, count: usize) -> Axis {
        Axis {
            variable,
            values: linspace(start, end, count),
        }
    }

    #[test]
    fn streamed_points_come_in_row_major_order_and_equal_the_collected_ones() {
        // 5 altitudes x 10 speeds x 20 masses: 100 lines along speed, 20 to a slab of
        // altitude, so 80 lines (800 points) to a chunk and two chunks.
        let navion = builtin::get("navion").unwrap();
        let spec = spec(vec![
            axis(Variable::Altitude, 0.0, 4000.0, 5),
            axis(Variable::Speed, 35.0, 80.0, 10),
            axis(Variable::Mass, 1000.0, 1300.0, 20),
        ]);
        assert_eq!(held_points(&spec.axes).unwrap(), 800);
        let build = |v: &[(Variable, f64)]| build_aircraft(&navion, v);
        let state = |_: &Aircraft, p: &TrimPoint| p.state.to_array();
        let collected = sweep(&spec, build, state, |_, _| {}).unwrap();
        let mut streamed = Vec::new();
        sweep_each(
            &spec,
            build,
            state,
            |_, _| {},
            |p| {
                streamed.push(p);
                Ok::<(), SweepError>(())
            },
        )
        .unwrap();
        assert_eq!(streamed.len(), 1000);
        for (k, (s, c)) in streamed.iter().zip(&collected.points).enumerate() {
            // Row-major: the last axis fastest.
            assert_eq!(s.index, vec![k / 200, (k / 20) % 10, k % 20]);
            assert_eq!(s.index, c.index);
            assert_eq!(s.values, c.values);
            match (&s.outcome, &c.outcome) {
                (Ok(a), Ok(b)) => assert_eq!(a, b),
                (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                _ => panic!("{:?}", s.values),
            }
        }
    }

    #[test]
    fn a_grid_with_lines_along_its_first_axis_is_held_whole_and_a_sink_error_stops_it() {
        let navion = builtin::get("navion").unwrap();
        let grid = spec(vec![
            axis(Variable::Speed, 40.0, 70.0, 4),
            axis(Variable::Gamma, -0.05, 0.05, 3),
        ]);
        assert_eq!(held_points(&grid.axes).unwrap(), 12);
        let one = spec(vec![axis(Variable::Speed, 40.0, 70.0, 7)]);
        assert_eq!(held_points(&one.axes).unwrap(), 7);
        assert!(held_points(&[]).is_err());
        let mut seen = 0;
        let result = sweep_each(
            &grid,
            |v| build_aircraft(&navion, v),
            |_, _| (),
            |_, _| {},
            |_| {
                seen += 1;
                if seen == 3 {
                    Err(SweepError::Grid("stop".into()))
                } else {
                    Ok(())
                }
            },
        );
        assert_eq!(result, Err(SweepError::Grid("stop".into())));
        assert_eq!(seen, 3);
    }
}
