//! `sixdof.montecarlo`: a Monte Carlo study, its runs (or a range of them) computed in
//! parallel (rayon, the GIL released): the columns of the program's `montecarlo --out`.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sixdof::montecarlo::{check_memory, columns, rows, Dispersion, Flight, Study};
use sixdof::simulate::{default_ground, Input, Method, Options};
use sixdof::trim::Request;
use sixdof::world::{Intensity, Turbulence, TurbulenceModel};

use crate::aircraft::PyAircraft;
use crate::errors::input;
use crate::trim::options;

/// A turbulence intensity from Python: `"light"`, `"moderate"`, `"severe"` or an RMS
/// speed, m/s.
fn intensity(value: &Bound<'_, PyAny>) -> PyResult<Intensity> {
    if let Ok(text) = value.extract::<String>() {
        return match text.as_str() {
            "light" => Ok(Intensity::Light),
            "moderate" => Ok(Intensity::Moderate),
            "severe" => Ok(Intensity::Severe),
            _ => Err(input(format!(
                "turbulence '{text}': give light, moderate, severe or an RMS speed (m/s)"
            ))),
        };
    }
    match value.extract::<f64>() {
        Ok(sigma) if sigma.is_finite() && sigma >= 0.0 => Ok(Intensity::Sigma(sigma)),
        _ => Err(input(
            "turbulence takes light, moderate, severe or an RMS speed (m/s) at least 0",
        )),
    }
}

/// The study of the keywords of `sixdof.montecarlo`.
#[allow(clippy::too_many_arguments)]
fn study(
    aircraft: &PyAircraft,
    runs: usize,
    seed: u64,
    disperse: &[String],
    request: Request,
    aircraft_class: Option<&str>,
    category: &str,
    duration: Option<f64>,
    dt: f64,
    inputs: &[String],
    turbulence: Option<&Bound<'_, PyAny>>,
    turbulence_model: &str,
) -> PyResult<Study> {
    let a = (*aircraft.aircraft).clone();
    sixdof::sweep::trimmable(&a).map_err(input)?;
    let condition = request.spec(&a).map_err(|e| input(e.message))?;
    let dispersions = disperse
        .iter()
        .map(|t| Dispersion::parse(t, &a).map_err(input))
        .collect::<PyResult<Vec<_>>>()?;
    let flight = match duration {
        None if !inputs.is_empty() || turbulence.is_some() => {
            return Err(input(
                "inputs and turbulence are those of a simulation: give its duration",
            ))
        }
        None => None,
        Some(duration) => {
            let inputs = inputs
                .iter()
                .map(|t| Input::parse_for(t, &a.controls).map_err(|e| input(e.to_string())))
                .collect::<PyResult<Vec<_>>>()?;
            let mut world = a.world();
            if let Some(value) = turbulence {
                let model = match turbulence_model {
                    "dryden" => TurbulenceModel::Dryden,
                    "von-karman" => TurbulenceModel::VonKarman,
                    other => {
                        return Err(input(format!(
                            "turbulence_model '{other}': give dryden or von-karman"
                        )))
                    }
                };
                let ground = default_ground(condition.altitude).unwrap_or(0.0);
                let t = Turbulence::new(model, intensity(value)?, 0)
                    .and_then(|t| t.over_ground(ground))
                    .map_err(|e| input(format!("turbulence: {e}")))?;
                world = world.with_turbulence(t);
            }
            Some(Flight {
                options: Options {
                    duration,
                    dt,
                    method: Method::Rk4,
                    inputs,
                },
                world,
            })
        }
    };
    let study = Study {
        aircraft: a,
        condition,
        dispersions,
        runs,
        seed,
        analysis: options(aircraft_class, category)?,
        flight,
    };
    study.check().map_err(input)?;
    Ok(study)
}

/// Runs a study (or only its runs `start..end`), the GIL released: a dict of columns,
/// `run`, `turbulence_seed` (-1 without turbulence), the dispersed values, the sweep's
/// and the flight's columns (NaN where a value is not there), `status` and `reason`.
#[pyfunction]
#[pyo3(signature = (aircraft, runs, seed, disperse, altitude=None, speed=None, mach=None, gamma=0.0, aircraft_class=None, category="B", duration=None, dt=0.01, inputs=Vec::new(), turbulence=None, turbulence_model="dryden", range=None))]
#[allow(clippy::too_many_arguments)]
pub fn montecarlo<'py>(
    py: Python<'py>,
    aircraft: &PyAircraft,
    runs: usize,
    seed: u64,
    disperse: Vec<String>,
    altitude: Option<f64>,
    speed: Option<f64>,
    mach: Option<f64>,
    gamma: f64,
    aircraft_class: Option<&str>,
    category: &str,
    duration: Option<f64>,
    dt: f64,
    inputs: Vec<String>,
    turbulence: Option<&Bound<'py, PyAny>>,
    turbulence_model: &str,
    range: Option<(usize, usize)>,
) -> PyResult<Bound<'py, PyDict>> {
    for (name, value) in [
        ("altitude", altitude),
        ("speed", speed),
        ("mach", mach),
        ("gamma", Some(gamma)),
    ] {
        if value.is_some_and(|x| !x.is_finite()) {
            return Err(input(format!(
                "{name} must be a finite number, got {}",
                value.unwrap_or_default()
            )));
        }
    }
    let request = Request {
        altitude,
        speed,
        mach,
        gamma,
        ..Request::default()
    };
    let study = study(
        aircraft,
        runs,
        seed,
        &disperse,
        request,
        aircraft_class,
        category,
        duration,
        dt,
        &inputs,
        turbulence,
        turbulence_model,
    )?;
    let (start, end) = range.unwrap_or((0, study.runs));
    if start > end || end > study.runs {
        return Err(input(format!(
            "the runs {start}..{end} are not within the study's 0..{}",
            study.runs
        )));
    }
    let names = columns(&study);
    check_memory(&study, end - start).map_err(input)?;
    let (index, seeds, numbers, status, reason) = py.detach(|| {
        let count = end - start;
        let mut numbers = vec![Vec::with_capacity(count); names.len()];
        let mut status = Vec::with_capacity(count);
        let mut reason = Vec::with_capacity(count);
        let mut index: Vec<u64> = Vec::with_capacity(count);
        let mut seeds: Vec<i128> = Vec::with_capacity(count);
        rows(&study, start..end, |r, values, s, why| {
            for (column, v) in numbers.iter_mut().zip(values) {
                column.push(v.unwrap_or(f64::NAN));
            }
            status.push(s);
            reason.push(why);
            index.push(r.index as u64);
            seeds.push(r.turbulence_seed.map_or(-1, i128::from));
        });
        (index, seeds, numbers, status, reason)
    });
    let d = PyDict::new(py);
    d.set_item("run", PyArray1::from_vec(py, index))?;
    d.set_item("turbulence_seed", seeds)?;
    for (name, values) in names.iter().zip(numbers) {
        d.set_item(name, PyArray1::from_vec(py, values))?;
    }
    d.set_item("status", status)?;
    d.set_item("reason", reason)?;
    Ok(d)
}
