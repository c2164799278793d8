//! The request of a safe basin under parametric excitation: the ship in one
//! regular wave at one speed, its safe basin over the initial roll and roll
//! rate (φ0, φ̇0) at one crest phase, after a number of encounter periods
//! (`capsize waves --basin`, `Ship.parametric_basin`, the ship file's
//! `[waves.basin]`). The wave length, heading and the GZ surface's
//! settings (crests, heels, axis, panels, Smith) are the [`super::WavesSpec`]'s.

use crate::error::{CapsizeError, Result};
use serde::{Deserialize, Serialize};

/// Cells along each axis of a parametric basin by default.
pub const DEFAULT_CELLS: usize = 101;

/// Encounter periods each cell is followed for by default.
pub const DEFAULT_CYCLES: u32 = 16;

/// What [`crate::in_wave::basin::parametric_basin`] computes, with every
/// default. Angles in degrees, speeds in knots, heights in m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParamBasinSpec {
    /// The wave height H (m); `None` for the `[waves]` steepness times λ.
    pub height_m: Option<f64>,
    /// The ship speed U (kn, ≥ 0).
    pub speed_kn: f64,
    /// The crest phase θ0 = 2π·x_c0/λ at which every cell starts (deg; 0:
    /// the crest at x_c = 0, amidships).
    pub crest_phase_deg: f64,
    /// The initial roll window φ0 `[min, max]` (deg); `None` for ±φ_v, the
    /// vanishing angle of the mean GZ curve over the passage.
    pub roll_deg: Option<[f64; 2]>,
    /// The initial roll rate window φ̇0 `[min, max]` (deg/s); `None` for
    /// ±φ_v·ω0 (ω0 = √(W·GM̄/I) in the wave).
    pub roll_rate_deg_s: Option<[f64; 2]>,
    /// Cells along φ0.
    pub nx: usize,
    /// Cells along φ̇0.
    pub nv: usize,
    /// Encounter periods N each cell is followed for.
    pub cycles: u32,
    /// Fixed RK4 steps per encounter period.
    pub steps_per_cycle: usize,
}

impl Default for ParamBasinSpec {
    fn default() -> Self {
        Self {
            height_m: None,
            speed_kn: 0.0,
            crest_phase_deg: 0.0,
            roll_deg: None,
            roll_rate_deg_s: None,
            nx: DEFAULT_CELLS,
            nv: DEFAULT_CELLS,
            cycles: DEFAULT_CYCLES,
            steps_per_cycle: 64,
        }
    }
}

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

impl ParamBasinSpec {
    /// Checks every field that does not need the ship: H ≥ 0, U ≥ 0, the
    /// windows finite and increasing, 1..=2000 cells a side, 1..=100000
    /// cycles, 4..=100000 steps. (The wave itself, λ > 0 and H/λ ≤ 1/7, is
    /// checked with the ship's λ.)
    pub fn check(&self) -> Result<()> {
        if let Some(h) = self.height_m
            && !(h.is_finite() && h >= 0.0)
        {
            return Err(bad(
                "wave height H (m)",
                format!("must be finite and ≥ 0, got {h}"),
            ));
        }
        let u = self.speed_kn;
        if !(u.is_finite() && u >= 0.0) {
            return Err(bad(
                "ship speed (kn)",
                format!("must be finite and ≥ 0, got {u}"),
            ));
        }
        if !self.crest_phase_deg.is_finite() {
            return Err(bad(
                "crest phase (deg)",
                format!("must be finite, got {}", self.crest_phase_deg),
            ));
        }
        for (name, w) in [
            ("roll window (deg)", self.roll_deg),
            ("roll rate window (deg/s)", self.roll_rate_deg_s),
        ] {
            if let Some([a, b]) = w
                && !(a.is_finite() && b.is_finite() && a < b)
            {
                return Err(bad(
                    name,
                    format!("must be finite with min < max, got [{a}, {b}]"),
                ));
            }
        }
        for (name, n) in [
            ("cells along roll (nx)", self.nx),
            ("cells along roll rate (nv)", self.nv),
        ] {
            if !(1..=2000).contains(&n) {
                return Err(bad(name, format!("must be in 1..=2000, got {n}")));
            }
        }
        if !(1..=100_000).contains(&self.cycles) {
            return Err(bad(
                "encounter cycles",
                format!("must be in 1..=100000, got {}", self.cycles),
            ));
        }
        if !(4..=100_000).contains(&self.steps_per_cycle) {
            return Err(bad(
                "steps per cycle",
                format!("must be in 4..=100000, got {}", self.steps_per_cycle),
            ));
        }
        Ok(())
    }
}
