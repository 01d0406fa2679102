//! `sixdof._sixdof`: the extension module of the `sixdof` Python package. The Python
//! package (`python/sixdof`) re-exports it; results that are plain data (linear
//! models, modes, handling qualities, time histories, sweep tables) are built as its
//! Python classes (`sixdof._results`).

mod aircraft;
mod convert;
mod errors;
mod montecarlo;
mod simulate;
mod sweep;
mod trim;

use pyo3::prelude::*;

/// Flight dynamics of an aircraft: trim, linearization, modes, handling qualities,
/// simulation and envelope sweeps (SI units, radians).
#[pymodule]
#[pyo3(name = "_sixdof")]
fn sixdof_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<aircraft::PyAircraft>()?;
    m.add_class::<trim::PyTrimPoint>()?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(montecarlo::montecarlo, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_size, m)?)?;
    m.add_function(wrap_pyfunction!(trim::rust_trim_seconds, m)?)?;
    m.add("SixdofError", py.get_type::<errors::SixdofError>())?;
    m.add("FileError", py.get_type::<errors::FileError>())?;
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("TrimError", py.get_type::<errors::TrimError>())?;
    m.add("ModesError", py.get_type::<errors::ModesError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    m.add(
        "BUILTIN",
        sixdof::aircraft::builtin::names()
            .into_iter()
            .map(String::from)
            .collect::<Vec<_>>(),
    )?;
    Ok(())
}
