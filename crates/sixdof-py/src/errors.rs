//! The exceptions: one hierarchy under `sixdof.SixdofError`, each carrying the message
//! the program prints for the same error.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::PyErr;

create_exception!(
    sixdof,
    SixdofError,
    PyException,
    "Any error of sixdof; the message is the program's."
);
create_exception!(
    sixdof,
    FileError,
    SixdofError,
    "An aircraft (or input table) file that cannot be read or is invalid: names the file, line and field."
);
create_exception!(
    sixdof,
    InputError,
    SixdofError,
    "An argument that is not valid: a condition, a setting, an input, a grid."
);
create_exception!(
    sixdof,
    TrimError,
    SixdofError,
    "A trim that cannot be met: a limit, no convergence, or a condition that cannot be flown."
);
create_exception!(
    sixdof,
    ModesError,
    SixdofError,
    "Modes that cannot be computed from a linear model."
);
create_exception!(
    sixdof,
    SimulationError,
    SixdofError,
    "A simulation that cannot start."
);

/// An error of the library as its exception.
pub trait ToPy {
    /// The exception, with the error's message.
    fn to_py(&self) -> PyErr;
}

impl ToPy for sixdof::aircraft::builtin::LoadError {
    fn to_py(&self) -> PyErr {
        FileError::new_err(self.to_string())
    }
}

impl ToPy for sixdof::aircraft::file::FileError {
    fn to_py(&self) -> PyErr {
        FileError::new_err(self.to_string())
    }
}

impl ToPy for sixdof::trim::TrimError {
    fn to_py(&self) -> PyErr {
        TrimError::new_err(self.to_string())
    }
}

impl ToPy for sixdof::modes::ModesError {
    fn to_py(&self) -> PyErr {
        ModesError::new_err(self.to_string())
    }
}

impl ToPy for sixdof::simulate::SimulationError {
    fn to_py(&self) -> PyErr {
        SimulationError::new_err(self.to_string())
    }
}

impl ToPy for sixdof::sweep::SweepError {
    fn to_py(&self) -> PyErr {
        InputError::new_err(self.to_string())
    }
}

/// An argument's error, in words.
pub fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}
