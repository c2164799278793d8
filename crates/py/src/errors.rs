//! Mapping of the libraries' errors to Python exceptions, in one place.
//!
//! Bad input (invalid parameters, meshes, curves) raises `ValueError` with the
//! same message as in Rust; numerical failures raise `RuntimeError`;
//! an interruption raises `KeyboardInterrupt`.

use capsize_roll::RollError;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};

/// Converts a roll error to a Python exception.
pub fn roll_err(e: RollError) -> PyErr {
    match e {
        RollError::InvalidParameter { .. } | RollError::InvalidCurve(_) => PyValueError::new_err(e.to_string()),
        RollError::Interrupted => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => PyRuntimeError::new_err(e.to_string()),
    }
}
