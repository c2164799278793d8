//! Mapping of the libraries' errors to Python exceptions, in one place.
//!
//! Bad input (invalid parameters, meshes, curves) raises `ValueError` with the
//! same message as in Rust; numerical failures raise `RuntimeError`;
//! an interruption raises `KeyboardInterrupt`; files that cannot be read or
//! written raise `OSError`.

use capsize_hydro::HydroError;
use capsize_roll::RollError;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyOSError, PyRuntimeError, PyValueError};

/// Converts a roll error to a Python exception (`OSError` for files, such
/// as a results store that cannot be opened or holds another sweep).
pub fn roll_err(e: RollError) -> PyErr {
    match e {
        RollError::Io { .. } => PyOSError::new_err(e.to_string()),
        RollError::InvalidParameter { .. } | RollError::InvalidCurve(_) => {
            PyValueError::new_err(e.to_string())
        }
        RollError::Interrupted => PyKeyboardInterrupt::new_err(e.to_string()),
        _ => PyRuntimeError::new_err(e.to_string()),
    }
}

/// Converts a hydrostatics error to a Python exception: `OSError` for files
/// that cannot be read, `RuntimeError` when a solver does not converge,
/// `ValueError` for everything else (bad meshes, specs, parameters, loads).
pub fn hydro_err(e: HydroError) -> PyErr {
    match e {
        HydroError::Io { .. } => PyOSError::new_err(e.to_string()),
        HydroError::NoConvergence { .. } => PyRuntimeError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// Converts an application-layer error: its hydro and roll parts as above,
/// unreadable files as `OSError`, everything else as `ValueError`.
pub fn capsize_err(e: capsize::CapsizeError) -> PyErr {
    use capsize::CapsizeError as E;
    match e {
        E::Hydro(h) => hydro_err(h),
        E::Roll(r) => roll_err(r),
        E::Io { .. } => PyOSError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}
