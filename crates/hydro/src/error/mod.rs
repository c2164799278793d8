//! The error type of the `hydro` crate.

mod opening;
mod wave;

pub use opening::OpeningError;
pub use wave::WaveError;

use crate::limits::{ENV_MAX_TRIANGLES, megabytes};
use thiserror::Error;

/// Everything that can go wrong in hydrostatics.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum HydroError {
    /// A file could not be read. Check the path and permissions.
    #[error("cannot read {path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's or the parser's message.
        reason: String,
    },
    /// A mesh file is not valid STL or OBJ, or has an unknown extension.
    #[error("cannot parse {path}: {reason}")]
    Parse {
        /// The file.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// The mesh is not a closed, 2-manifold, consistently oriented surface
    /// of positive volume. The message names the first offending place;
    /// repair the mesh in the CAD tool (close holes, remove duplicates).
    #[error("{0}")]
    InvalidMesh(String),
    /// A built-in hull spec such as `box:L=10,B=10,D=10` is malformed.
    #[error("invalid hull spec {spec:?}: {reason}")]
    InvalidSpec {
        /// The spec as given.
        spec: String,
        /// What is wrong.
        reason: String,
    },
    /// A parameter is out of its domain (NaN, non-positive length, ...).
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// The hull is entirely above the waterplane: nothing is submerged.
    #[error("hull is entirely out of the water at this waterplane")]
    OutOfWater,
    /// The hull is entirely below the waterplane: there is no waterplane.
    #[error("hull is entirely submerged at this waterplane")]
    FullySubmerged,
    /// The requested displacement is not between the least volume that
    /// floats the hull at a draught its rounding can resolve (a fixed
    /// fraction of its volume, `MIN_VOLUME_FRACTION` in `displacement`) and
    /// the hull's total volume.
    #[error(
        "displacement volume {requested_m3} m³ is outside [{least_m3:e}, {capacity_m3}) m³: the hull's total volume bounds it above, and below {least_m3:e} m³ the hull floats at a draught too small to resolve"
    )]
    DisplacementOutOfRange {
        /// The volume asked for.
        requested_m3: f64,
        /// The least volume accepted.
        least_m3: f64,
        /// The hull's total volume.
        capacity_m3: f64,
    },
    /// A free-trim curve does not balance over a stretch of heel.
    #[error("the hull does not balance {} about this axis: no trim brings B under G there", unbalanced_heels(*from_deg, *to_deg))]
    Unbalanced {
        /// Where the stretch begins (deg).
        from_deg: f64,
        /// Where it ends (deg).
        to_deg: f64,
    },
    /// Upright, the hull balances in trim only where the balance is
    /// unstable: G lies above every longitudinal metacentre.
    #[error(
        "upright, no trim is stable in pitch: the hull balances at {roots} trim(s), each with a negative longitudinal metacentric height (the largest H_L is {hl_m:.4} m): G lies above the longitudinal metacentre"
    )]
    UnstableInPitch {
        /// The balanced trims found.
        roots: usize,
        /// The largest (least negative) H_L among them (m).
        hl_m: f64,
    },
    /// A mesh would exceed the triangle budget (see [`crate::limits`]).
    #[error(
        "{what} would have {triangles} triangles (about {} MB), over the budget of {budget} triangles (about {} MB); use a coarser mesh, or raise the budget with the environment variable {}",
        megabytes(*triangles),
        megabytes(*budget),
        ENV_MAX_TRIANGLES
    )]
    TooLarge {
        /// What was asked for (a spec, a file).
        what: String,
        /// The estimated number of triangles.
        triangles: u64,
        /// The budget in force.
        budget: u64,
    },
    /// A downflooding opening is invalid (see [`crate::openings`]).
    #[error(transparent)]
    Opening(#[from] OpeningError),
    /// A wave is invalid or cannot float the hull (see [`crate::wave`]).
    #[error(transparent)]
    Wave(#[from] WaveError),
    /// An iterative solver did not converge.
    #[error("{method} did not converge: {reason}")]
    NoConvergence {
        /// Which solver.
        method: &'static str,
        /// Why it stopped.
        reason: String,
    },
}

/// The result type of the `hydro` crate.
pub type Result<T> = std::result::Result<T, HydroError>;

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(HydroError::InvalidParameter {
            name,
            reason: format!("must be finite, got {value}"),
        })
    }
}

/// Checks that `value` is finite and > 0.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    finite(name, value)?;
    if value <= 0.0 {
        return Err(HydroError::InvalidParameter {
            name,
            reason: format!("must be > 0, got {value}"),
        });
    }
    Ok(value)
}

/// The heels of an [`HydroError::Unbalanced`] in words: one heel, or a
/// stretch.
fn unbalanced_heels(from_deg: f64, to_deg: f64) -> String {
    if from_deg == to_deg {
        format!("at {from_deg}° of heel")
    } else {
        format!("between {from_deg}° and {to_deg}° of heel")
    }
}

/// Checks an estimated triangle count (computed in f64 so that it cannot
/// overflow) against `budget`.
pub(crate) fn check_triangles(what: impl Into<String>, triangles: f64, budget: u64) -> Result<()> {
    if triangles.is_finite() && triangles <= budget as f64 {
        return Ok(());
    }
    Err(HydroError::TooLarge {
        what: what.into(),
        triangles: if triangles.is_finite() && triangles < u64::MAX as f64 {
            triangles as u64
        } else {
            u64::MAX
        },
        budget,
    })
}
