//! capsize: the facade over [`hydro`] (hydrostatics of a freely floating hull)
//! and [`roll`] (nonlinear rolling and capsize in beam seas).
//!
//! The root package holds the integration tests (`tests/`) and the criterion
//! benches (`benches/`); all logic lives in the two library crates.

pub use capsize_hydro as hydro;
pub use capsize_roll as roll;
