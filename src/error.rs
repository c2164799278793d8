//! The application layer's one error type: the hydrostatics' and the roll
//! dynamics' errors wrapped, plus the ship description's own.

use std::path::PathBuf;

/// Every error of the `capsize` operations.
#[derive(Debug, thiserror::Error)]
pub enum CapsizeError {
    /// From the hydrostatics (mesh, loading, equilibrium, GZ).
    #[error(transparent)]
    Hydro(#[from] capsize_hydro::HydroError),
    /// From the roll dynamics (model, integration, loci).
    #[error(transparent)]
    Roll(#[from] capsize_roll::RollError),
    /// A file could not be read. (The reason is in the message, not in
    /// the error chain, so that it is printed once.)
    #[error("cannot read {}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: std::io::Error,
    },
    /// A ship description file that does not parse: unknown keys, missing
    /// fields or bad values, with the line where it was found.
    #[error("{}: {message}", path.display())]
    ShipFile {
        /// The file.
        path: PathBuf,
        /// What is wrong, and where.
        message: String,
    },
    /// A parameter out of its range. Fix the value named.
    #[error("invalid {name}: {reason}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// What was expected and what was found.
        reason: String,
    },
}

/// The result of the `capsize` operations.
pub type Result<T> = std::result::Result<T, CapsizeError>;

/// `Ok` if `v` is finite and > 0, else an [`CapsizeError::InvalidParameter`].
pub(crate) fn positive(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CapsizeError::InvalidParameter {
            name,
            reason: format!("must be finite and > 0, got {v}"),
        })
    }
}

/// `Ok` if `v` is finite and ≥ 0.
pub(crate) fn non_negative(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(CapsizeError::InvalidParameter {
            name,
            reason: format!("must be finite and ≥ 0, got {v}"),
        })
    }
}

impl From<capsize_roll::seventh::Inadmissible> for CapsizeError {
    fn from(e: capsize_roll::seventh::Inadmissible) -> Self {
        CapsizeError::InvalidParameter {
            name: "restoring curve (a1, a2)",
            reason: e.to_string(),
        }
    }
}
