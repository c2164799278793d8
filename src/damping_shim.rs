//! TEMPORARY: stands in for `capsize_roll::ship::RollDamping` until it lands.

use capsize_roll::ship::ShipParticulars;
use capsize_roll::{Damping, Result};
use serde::{Deserialize, Serialize};

/// How a ship's roll damping is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RollDamping {
    /// Linear damping ratio ζ.
    Zeta {
        /// ζ.
        zeta: f64,
        /// d2.
        #[serde(default)]
        d2: f64,
        /// d3.
        #[serde(default)]
        d3: f64,
    },
}

/// Shim of `ShipParticulars::damping_model`.
pub fn damping_model(_p: &ShipParticulars, d: &RollDamping) -> Result<Damping> {
    match *d {
        RollDamping::Zeta { zeta, d2, d3 } => Ok(Damping {
            linear: 2.0 * zeta,
            quadratic: d2,
            cubic: d3,
        }),
    }
}
