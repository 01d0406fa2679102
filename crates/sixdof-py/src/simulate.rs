//! `Aircraft.simulate`: the nonlinear time history from a trim, with control inputs
//! given as the program's `--input` strings.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sixdof::simulate::stiffness::{fastest_rate, rk4_step_refusal};
use sixdof::simulate::{simulate, Input, Method, Options, Tolerances};

use crate::aircraft::PyAircraft;
use crate::convert;
use crate::errors::{input, SimulationError, ToPy};
use crate::trim::{solve, Asked, PyTrimPoint};

/// Simulates from a trim (the reference condition's when `trim` is None) for
/// `duration` s at output step `dt` s with `inputs` (`elevator:doublet:2deg:1s:1s`),
/// `method` `rk4` or `dp45`; the GIL released while it runs. The time history's
/// columns as a dict of numpy arrays, for `sixdof._results.History`.
pub fn run<'py>(
    py: Python<'py>,
    aircraft: &PyAircraft,
    duration: f64,
    dt: f64,
    trim: Option<&Bound<'py, PyTrimPoint>>,
    inputs: Vec<String>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let method = match method {
        "rk4" => Method::Rk4,
        "dp45" => Method::DormandPrince(Tolerances::default()),
        other => return Err(input(format!("method '{other}': give rk4 or dp45"))),
    };
    let a = aircraft.aircraft.clone();
    let inputs: Vec<Input> = inputs
        .iter()
        .map(|text| Input::parse_for(text, &a.controls).map_err(|e| input(e.to_string())))
        .collect::<PyResult<_>>()?;
    let point = match trim {
        Some(t) => {
            let t = t.get();
            if t.aircraft.aircraft.name != a.name {
                return Err(input(format!(
                    "the trim is of {}, not {}",
                    t.aircraft.aircraft.name, a.name
                )));
            }
            t.point.clone()
        }
        None => solve(py, aircraft, Asked::default())?.point,
    };
    let options = Options {
        duration,
        dt,
        method,
        inputs,
    };
    let history = py.detach(move || {
        if method == Method::Rk4 && dt > 0.0 && dt.is_finite() {
            let fastest = fastest_rate(&a, &point.state, &point.controls);
            if let Some(refusal) = rk4_step_refusal(fastest, dt) {
                return Err(SimulationError::new_err(refusal));
            }
        }
        simulate(&a, &point.state, &point.controls, &options).map_err(|e| e.to_py())
    })?;
    let (states, controls) = convert::names(&aircraft.aircraft);
    let columns = PyDict::new(py);
    let series = |f: &dyn Fn(&sixdof::simulate::Sample) -> f64| -> Vec<f64> {
        history.samples.iter().map(f).collect()
    };
    columns.set_item("time", PyArray1::from_vec(py, series(&|s| s.time)))?;
    for (i, name) in states.iter().enumerate() {
        let x: Vec<f64> = history
            .samples
            .iter()
            .map(|s| s.state.to_array()[i])
            .collect();
        columns.set_item(name, PyArray1::from_vec(py, x))?;
    }
    for (name, slot) in &controls {
        columns.set_item(
            name,
            PyArray1::from_vec(py, series(&|s| s.controls.slot(*slot))),
        )?;
    }
    for (name, f) in [
        (
            "alpha",
            (|s| s.outputs.alpha) as fn(&sixdof::simulate::Sample) -> f64,
        ),
        ("beta", |s| s.outputs.beta),
        ("airspeed", |s| s.outputs.airspeed),
        ("mach", |s| s.outputs.mach),
        ("dynamic_pressure", |s| s.outputs.dynamic_pressure),
        ("load_factor", |s| s.outputs.load_factor),
        ("lateral_load_factor", |s| s.outputs.lateral_load_factor),
    ] {
        columns.set_item(name, PyArray1::from_vec(py, series(&f)))?;
    }
    let warnings: Vec<String> = history.warnings.iter().map(|w| w.to_string()).collect();
    let stop = history.stop.as_ref().map(|s| s.to_string());
    let failed = history.stop.as_ref().is_some_and(|s| s.is_failure());
    let class = py.import("sixdof._results")?.getattr("History")?;
    class.call1((columns, warnings, stop, failed))
}
