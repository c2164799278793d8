//! The Python exceptions of capsize, defined and mapped in one place.
//!
//! Three classes, each a subclass of the built-in exception it refines so
//! that `except ValueError` keeps working:
//! - `capsize.InputError(ValueError)`: bad input (invalid parameters,
//!   meshes, curves, files that do not parse), with the Rust message;
//! - `capsize.ComputationError(RuntimeError)`: a numerical failure (a
//!   solver that does not converge);
//! - `capsize.FileError(OSError)`: a file that cannot be read or written.
//!
//! An interruption raises `KeyboardInterrupt`.

use capsize_hydro::HydroError;
use capsize_roll::RollError;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    capsize,
    InputError,
    PyValueError,
    "Bad input to capsize: an invalid parameter, mesh, curve or file content (a ValueError)."
);
pyo3::create_exception!(
    capsize,
    ComputationError,
    PyRuntimeError,
    "A numerical failure in capsize, such as a solver that does not converge (a RuntimeError)."
);
pyo3::create_exception!(
    capsize,
    FileError,
    PyOSError,
    "A file capsize cannot read or write (an OSError)."
);

/// Converts a roll error to a Python exception (`FileError` for files, such
/// as a results store that cannot be opened or holds another sweep).
pub fn roll_err(e: RollError) -> PyErr {
    match e {
        RollError::Io { .. } => FileError::new_err(e.to_string()),
        RollError::InvalidParameter { .. } | RollError::InvalidCurve(_) => {
            InputError::new_err(e.to_string())
        }
        RollError::Interrupted => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => ComputationError::new_err(e.to_string()),
    }
}

/// Converts a hydrostatics error to a Python exception: `FileError` for
/// files that cannot be read, `ComputationError` when a solver does not
/// converge, `InputError` for everything else (bad meshes, specs,
/// parameters, loads).
pub fn hydro_err(e: HydroError) -> PyErr {
    match e {
        HydroError::Io { .. } => FileError::new_err(e.to_string()),
        HydroError::NoConvergence { .. } => ComputationError::new_err(e.to_string()),
        _ => InputError::new_err(e.to_string()),
    }
}

/// Converts an application-layer error: its hydro and roll parts as above,
/// unreadable files as `FileError`, everything else as `InputError`.
pub fn capsize_err(e: capsize::CapsizeError) -> PyErr {
    use capsize::CapsizeError as E;
    match e {
        E::Hydro(h) => hydro_err(h),
        E::Roll(r) => roll_err(r),
        E::Io { .. } => FileError::new_err(e.to_string()),
        _ => InputError::new_err(e.to_string()),
    }
}

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("ComputationError", py.get_type::<ComputationError>())?;
    m.add("FileError", py.get_type::<FileError>())
}
