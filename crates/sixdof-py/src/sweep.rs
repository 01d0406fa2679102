//! `sixdof.sweep`: a grid over the flight envelope, each point trimmed and analysed in
//! parallel (rayon, the GIL released): the columns of the program's sweep CSV.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sixdof::analysis::analyze_envelope_point;
use sixdof::sweep::{
    build_aircraft, columns, grid_values, limiting, line_count, plan, status, sweep_each,
    sweep_lines, Axis, SweepError, SweepPoint, SweepSpec, Variable, COLUMNS,
};

use crate::aircraft::PyAircraft;
use crate::errors::{input, ToPy};
use crate::trim::options;

/// The most points along one axis (as the program).
const MAX_AXIS_POINTS: usize = 100_000;

/// A sweep variable by the name its column has.
fn variable(name: &str) -> PyResult<Variable> {
    Ok(match name {
        "altitude" => Variable::Altitude,
        "speed" => Variable::Speed,
        "mach" => Variable::Mach,
        "gamma" => Variable::Gamma,
        "bank" => Variable::Bank,
        "load_factor" => Variable::LoadFactor,
        "mass" => Variable::Mass,
        "xcg" => Variable::Xcg,
        other => {
            return Err(input(format!(
                "'{other}' is not a sweep variable (altitude, speed, mach, gamma, bank, load_factor, mass, xcg)"
            )))
        }
    })
}

/// The aircraft and grid of a sweep: axes `(name, start, end, count)` and fixed values
/// `(name, value)`, SI.
fn grid(
    aircraft: &PyAircraft,
    axes: &[(String, f64, f64, usize)],
    fixed: &[(String, f64)],
) -> PyResult<(sixdof::Aircraft, SweepSpec)> {
    sixdof::sweep::trimmable(&aircraft.aircraft).map_err(input)?;
    let mut grid_axes = Vec::new();
    for (name, start, end, count) in axes {
        let v = variable(name)?;
        if !(start.is_finite() && end.is_finite()) {
            return Err(input(format!("{name}: the range must be finite numbers")));
        }
        if *count < 1 {
            return Err(input(format!("{name}: a range has at least one point")));
        }
        if *count > MAX_AXIS_POINTS {
            return Err(input(format!(
                "{name}: {count} points is too many for one axis (at most {MAX_AXIS_POINTS})"
            )));
        }
        grid_axes.push(Axis {
            variable: v,
            values: grid_values(*start, *end, *count),
        });
    }
    let mut held = Vec::new();
    for (name, value) in fixed {
        if !value.is_finite() {
            return Err(input(format!(
                "{name} must be a finite number, got {value}"
            )));
        }
        held.push((variable(name)?, *value));
    }
    if grid_axes.is_empty() {
        return Err(input(
            "give one to three ranges to sweep, e.g. altitude=(0.0, 12000.0, 25), speed=(60.0, 260.0, 41)",
        ));
    }
    if held
        .iter()
        .any(|(v, _)| grid_axes.iter().any(|a| a.variable == *v))
    {
        return Err(input("a quantity is either swept or held, not both"));
    }
    let given = |of: [Variable; 2]| {
        held.iter()
            .map(|(v, _)| *v)
            .chain(grid_axes.iter().map(|a| a.variable))
            .filter(|v| of.contains(v))
            .count()
    };
    if given([Variable::Speed, Variable::Mach]) > 1 {
        return Err(input("give the speed or the Mach number, not both"));
    }
    if given([Variable::Bank, Variable::LoadFactor]) > 1 {
        return Err(input(
            "give the bank or the load factor of the turns, not both",
        ));
    }
    check_memory(&grid_axes)?;
    plan(&aircraft.aircraft, &held, grid_axes).map_err(input)
}

/// Refuses a sweep whose table (and the chunk of points held while it is computed)
/// would not fit in the memory available.
fn check_memory(axes: &[Axis]) -> PyResult<()> {
    let total: f64 = axes.iter().map(|a| a.values.len() as f64).product();
    let held = sixdof::sweep::held_points(axes).map_err(|e| e.to_py())? as f64;
    // A row: the index, the axes' values and the columns (8 bytes each), the status
    // and limiting, and the reason's text; a held point keeps its trim besides.
    let row = 8.0 * (1 + axes.len() + COLUMNS.len()) as f64 + 16.0 + 24.0 + 120.0;
    let point = std::mem::size_of::<sixdof::trim::TrimPoint>() as f64 + 512.0;
    let bytes = total * row + held * point;
    let available = sixdof::io::available_memory();
    if bytes > available {
        return Err(input(format!(
            "this sweep of {total} points would hold about {:.1} GB in memory, and {:.1} GB \
             is available: sweep fewer points",
            bytes / 1e9,
            available / 1e9
        )));
    }
    Ok(())
}

/// The table of a sweep, a column at a time.
struct Table {
    shape: Vec<usize>,
    index: Vec<u64>,
    values: Vec<Vec<f64>>,
    status: Vec<&'static str>,
    reason: Vec<String>,
    limiting: Vec<&'static str>,
    columns: Vec<Vec<f64>>,
}

impl Table {
    fn new(spec: &SweepSpec) -> Self {
        Self {
            shape: spec.axes.iter().map(|a| a.values.len()).collect(),
            index: Vec::new(),
            values: vec![Vec::new(); spec.axes.len()],
            status: Vec::new(),
            reason: Vec::new(),
            limiting: Vec::new(),
            columns: vec![Vec::new(); COLUMNS.len()],
        }
    }

    fn push(&mut self, point: SweepPoint<Vec<Option<f64>>>) {
        let flat = point
            .index
            .iter()
            .zip(&self.shape)
            .fold(0u64, |acc, (&i, &n)| acc * n as u64 + i as u64);
        self.index.push(flat);
        for (column, v) in self.values.iter_mut().zip(&point.values) {
            column.push(*v);
        }
        let (status, reason) = status(&point.outcome);
        self.status.push(status);
        self.reason.push(reason);
        self.limiting.push(limiting(&point.outcome));
        let row = match &point.outcome {
            Ok(row) => row.clone(),
            Err(_) => vec![None; COLUMNS.len()],
        };
        for (column, v) in self.columns.iter_mut().zip(row) {
            column.push(v.unwrap_or(f64::NAN));
        }
    }

    /// The columns, in the order of the program's CSV, after `index`.
    fn into_dict<'py>(self, py: Python<'py>, spec: &SweepSpec) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("index", PyArray1::from_vec(py, self.index))?;
        for (axis, values) in spec.axes.iter().zip(self.values) {
            d.set_item(axis.variable.name(), PyArray1::from_vec(py, values))?;
        }
        d.set_item("status", self.status)?;
        d.set_item("reason", self.reason)?;
        d.set_item("limiting", self.limiting)?;
        for (name, values) in COLUMNS.iter().zip(self.columns) {
            d.set_item(*name, PyArray1::from_vec(py, values))?;
        }
        Ok(d)
    }
}

/// The number of lines of a sweep's grid (the units it is split into) and of points.
#[pyfunction]
pub fn sweep_size(
    aircraft: &PyAircraft,
    axes: Vec<(String, f64, f64, usize)>,
    fixed: Vec<(String, f64)>,
) -> PyResult<(usize, usize)> {
    let (_, spec) = grid(aircraft, &axes, &fixed)?;
    let lines = line_count(&spec.axes).map_err(|e| e.to_py())?;
    let points = spec.axes.iter().map(|a| a.values.len()).product();
    Ok((lines, points))
}

/// Sweeps the grid (or only its lines `start..end`), the GIL released: a dict of
/// columns, `index` (the point's row-major number) first, then the axes, `status`,
/// `reason`, `limiting` and the program's columns (NaN where a value is not there).
#[pyfunction]
#[pyo3(signature = (aircraft, axes, fixed, aircraft_class=None, category="B", lines=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    aircraft: &PyAircraft,
    axes: Vec<(String, f64, f64, usize)>,
    fixed: Vec<(String, f64)>,
    aircraft_class: Option<&str>,
    category: &str,
    lines: Option<(usize, usize)>,
) -> PyResult<Bound<'py, PyDict>> {
    let options = options(aircraft_class, category)?;
    let (base, spec) = grid(aircraft, &axes, &fixed)?;
    let table = py
        .detach(|| -> Result<Table, SweepError> {
            let build = |v: &[(Variable, f64)]| build_aircraft(&base, v);
            let analyze = |a: &sixdof::Aircraft, p: &sixdof::trim::TrimPoint| {
                columns(&analyze_envelope_point(a, p, &options))
            };
            let mut table = Table::new(&spec);
            match lines {
                Some((start, end)) => {
                    for point in sweep_lines(&spec, start..end, build, analyze)? {
                        table.push(point);
                    }
                }
                None => sweep_each(
                    &spec,
                    build,
                    analyze,
                    |_, _| {},
                    |point| {
                        table.push(point);
                        Ok::<(), SweepError>(())
                    },
                )?,
            }
            Ok(table)
        })
        .map_err(|e| e.to_py())?;
    table.into_dict(py, &spec)
}
