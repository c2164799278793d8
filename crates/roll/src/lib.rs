//! Nonlinear rolling and capsize of a ship in regular beam seas.
//!
//! The scaled roll equation (Spyrou, Cotton & Thompson, eq. 1) is
//!
//! ```text
//! ẍ + D(ẋ) + R(x) = B + F cos(Ωτ + ψ0)
//! ```
//!
//! with x = φ/φ_v the roll angle scaled by the angle of vanishing stability,
//! τ = ω0·t the time scaled by the natural frequency and Ω = ω/ω0 the
//! frequency ratio. See [`model`] for the terms.
#![warn(missing_docs)]

pub mod error;
pub mod model;

pub use error::{Result, RollError};
pub use model::{Damping, Forcing, Model, Polynomial, Restoring, TabulatedGz};
