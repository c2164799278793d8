//! The error type of the `roll` crate.

use thiserror::Error;

/// Everything that can go wrong in the roll crate.
///
/// Every variant says what was expected and what was found, so a caller can
/// show the message to a user as it is.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RollError {
    /// A model or solver parameter is out of its domain (NaN, infinite,
    /// negative where it must be positive, ...). Fix the named parameter.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// The parameter's name as the user knows it.
        name: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A tabulated restoring curve cannot be used (too few points, unsorted
    /// angles, no angle of vanishing stability, ...).
    #[error("invalid restoring curve: {0}")]
    InvalidCurve(String),
    /// The integrator could not keep the error within tolerance with a step
    /// larger than its minimum; usually the solution blew up.
    #[error(
        "step size underflow at tau = {tau}: h = {h:e} (tolerance too tight or the solution diverged)"
    )]
    StepSizeUnderflow {
        /// The time reached.
        tau: f64,
        /// The step size that failed.
        h: f64,
    },
    /// The integrator needed more steps than allowed.
    #[error("too many steps: {steps} steps reached tau = {tau} before the end")]
    TooManySteps {
        /// The steps taken.
        steps: usize,
        /// The time reached.
        tau: f64,
    },
    /// A state or derivative became NaN or infinite.
    #[error("non-finite state at tau = {tau}")]
    NonFinite {
        /// The time at which it happened.
        tau: f64,
    },
    /// An iterative method (Newton, continuation, root bracketing) failed.
    #[error("{method} did not converge: {reason}")]
    NoConvergence {
        /// Which method.
        method: &'static str,
        /// Why it stopped.
        reason: String,
    },
    /// The computation was interrupted by the caller (Ctrl-C).
    #[error("interrupted")]
    Interrupted,
    /// Reading or writing a results file failed (missing directory, no
    /// permission, a file of another sweep configuration, a corrupt line).
    #[error("results file {path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// What went wrong.
        reason: String,
    },
}

/// The result type of the `roll` crate.
pub type Result<T> = std::result::Result<T, RollError>;

/// Checks that `value` is finite, returning a typed error naming it otherwise.
#[inline]
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(not_finite(name, value))
    }
}

#[cold]
#[inline(never)]
fn not_finite(name: &'static str, value: f64) -> RollError {
    RollError::InvalidParameter {
        name,
        reason: format!("must be finite, got {value}"),
    }
}

/// Checks that `value` is finite and >= 0.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64> {
    finite(name, value)?;
    if value < 0.0 {
        return Err(RollError::InvalidParameter {
            name,
            reason: format!("must be >= 0, got {value}"),
        });
    }
    Ok(value)
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    finite(name, value)?;
    if value <= 0.0 {
        return Err(RollError::InvalidParameter {
            name,
            reason: format!("must be > 0, got {value}"),
        });
    }
    Ok(value)
}
