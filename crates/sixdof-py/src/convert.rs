//! Conversions of the library's results to Python values: dicts keyed by the names the
//! program's JSON uses, numpy arrays for matrices and series.

use nalgebra::DMatrix;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyComplex, PyDict, PyList};
use sixdof::lti::eigen::Complex;
use sixdof::lti::LinearModel;
use sixdof::modes::Mode;
use sixdof::Aircraft;

/// A matrix as a 2-D numpy array (row-major).
pub fn matrix<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let (rows, cols) = m.shape();
    let data: Vec<f64> = (0..rows)
        .flat_map(|i| (0..cols).map(move |j| m[(i, j)]))
        .collect();
    PyArray1::from_vec(py, data)
        .reshape([rows, cols])
        .expect("rows x cols elements reshape to rows x cols")
}

/// A complex number.
pub fn complex(py: Python<'_>, z: Complex) -> Bound<'_, PyComplex> {
    PyComplex::from_doubles(py, z.re, z.im)
}

/// A linear model: name, states, inputs, their units, `A`, `B` and the eigenvalues of
/// `A`.
pub fn model<'py>(py: Python<'py>, m: &LinearModel) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &m.name)?;
    d.set_item("states", &m.states)?;
    d.set_item("state_units", &m.state_units)?;
    d.set_item("inputs", &m.inputs)?;
    d.set_item("input_units", &m.input_units)?;
    d.set_item("A", matrix(py, &m.a))?;
    d.set_item("B", matrix(py, &m.b))?;
    let eig = PyList::empty(py);
    for z in sixdof::lti::eigenvalues(&m.a) {
        eig.append(complex(py, z))?;
    }
    d.set_item("eigenvalues", eig)?;
    Ok(d)
}

/// A mode: its name, model, eigenvalue and the characteristics it has (None where it
/// has not: a real root has no period).
pub fn mode<'py>(py: Python<'py>, m: &Mode) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &m.name)?;
    d.set_item("model", &m.model)?;
    d.set_item("kind", m.kind.name())?;
    d.set_item("eigenvalue", complex(py, m.eigenvalue))?;
    d.set_item("oscillatory", m.oscillatory)?;
    d.set_item("split", m.split)?;
    d.set_item("wn", m.natural_frequency)?;
    d.set_item("zeta", m.damping_ratio)?;
    d.set_item("damped_frequency", m.damped_frequency)?;
    d.set_item("period", m.period)?;
    d.set_item("time_constant", m.time_constant)?;
    d.set_item("t_half", m.time_to_half)?;
    d.set_item("t_double", m.time_to_double)?;
    d.set_item("cycles_to_half", m.cycles_to_half)?;
    d.set_item("cycles_to_double", m.cycles_to_double)?;
    let shape = PyList::empty(py);
    for c in &m.shape {
        let s = PyDict::new(py);
        s.set_item("state", &c.state)?;
        s.set_item("unit", &c.unit)?;
        s.set_item("magnitude", c.magnitude)?;
        s.set_item("phase", c.phase)?;
        s.set_item("energy", c.energy)?;
        shape.append(s)?;
    }
    d.set_item("shape", shape)?;
    Ok(d)
}

/// The names of the states (rigid body, then internal) and of the controls.
pub fn names(aircraft: &Aircraft) -> (Vec<String>, Vec<(String, usize)>) {
    let states = sixdof::state::STATE_NAMES
        .iter()
        .map(|s| s.to_string())
        .chain(
            aircraft
                .internal_states()
                .iter()
                .map(|(n, _)| n.to_string()),
        )
        .collect();
    let controls = aircraft
        .controls
        .defs()
        .iter()
        .map(|d| (d.name.clone(), d.slot()))
        .collect();
    (states, controls)
}
