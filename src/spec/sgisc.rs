//! The `[sgisc]` table of a ship file: what the second-generation criteria
//! need beyond the hull and the loading condition.
//!
//! ```toml
//! [sgisc]
//! service_speed_kn = 15.0          # V_S, the service speed
//! length_m = 118.0                 # L (between perpendiculars); default L_WL
//! draught_full_m = 7.5             # d_full, the full-load draught; default the condition's d
//! passenger = false                # the ship type (standards of some modes)
//! sharp_bilge = false              # parametric roll Level 1's R_PR
//! scatter = "scatter.csv"          # a wave scatter table; default IACS Rec. 34
//! crew_locations = [[-50.0, 0.0, 24.0]]   # excessive acceleration: (x, y, z) m
//! resistance = [[0.0, 0.0], [4.0, 60.0], [8.0, 280.0]]   # calm-water R (kN) at u (m/s)
//! propeller = { diameter_m = 4.5, kt = [0.35, -0.30, -0.05], thrust_deduction = 0.2,
//!               wake_fraction = 0.25 }
//! direct_dead_ship = { cells = 10, hours = 300.0, seed = 1 }   # dead ship's direct
//!                                  # assessment (cells = 0: not run)
//! ```
//!
//! Each mode reports which of these it needed and lacked ("not assessed"),
//! never a pass for want of an input.

use crate::error::{CapsizeError, Result};
use serde::{Deserialize, Serialize};

/// The ship file's `[bilge_keels]` table: one keel a side, both of this
/// size (used by the simplified Ikeda damping and parametric roll's R_PR).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BilgeKeels {
    /// The length of one bilge keel l_BK (m).
    pub length_m: f64,
    /// The breadth (height) of one bilge keel b_BK (m).
    pub breadth_m: f64,
}

impl BilgeKeels {
    /// Checks both sizes are finite and > 0.
    pub fn check(&self) -> Result<()> {
        for (name, v) in [
            ("[bilge_keels] length_m", self.length_m),
            ("[bilge_keels] breadth_m", self.breadth_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(format!("{name} must be finite and > 0, got {v}")));
            }
        }
        Ok(())
    }

    /// A_k: the total projected area of the bilge keels, both sides (m²).
    pub fn total_area_m2(&self) -> f64 {
        2.0 * self.length_m * self.breadth_m
    }
}

/// The propeller: its open-water thrust coefficient K_T(J) as a polynomial
/// and the hull interaction factors, for the thrust T(u; n) of surf-riding.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Propeller {
    /// The propeller diameter D_P (m).
    pub diameter_m: f64,
    /// K_T(J) = kt[0] + kt[1]·J + kt[2]·J² + … (J = u·(1 − w_P)/(n·D_P)).
    pub kt: Vec<f64>,
    /// The thrust deduction factor t_P.
    pub thrust_deduction: f64,
    /// The wake fraction w_P.
    pub wake_fraction: f64,
}

/// The `[sgisc]` table (see the module).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SgiscSection {
    /// The service speed V_S (kn).
    #[serde(default)]
    pub service_speed_kn: Option<f64>,
    /// The ship's length L (m): between perpendiculars. Default: the
    /// waterline length at the condition.
    #[serde(default)]
    pub length_m: Option<f64>,
    /// The full-load draught d_full (m). Default: the condition's draught.
    #[serde(default)]
    pub draught_full_m: Option<f64>,
    /// Whether the ship is a passenger ship.
    #[serde(default)]
    pub passenger: bool,
    /// Whether the ship has a sharp bilge (parametric roll Level 1).
    #[serde(default)]
    pub sharp_bilge: bool,
    /// A wave scatter table (CSV, relative to the ship file); default the
    /// bundled IACS Rec. 34 North Atlantic table.
    #[serde(default)]
    pub scatter: Option<String>,
    /// The crew and passenger locations (x, y, z) m checked for excessive
    /// acceleration.
    #[serde(default)]
    pub crew_locations: Vec<[f64; 3]>,
    /// The calm-water resistance curve: pairs [u (m/s), R (kN)], u
    /// increasing.
    #[serde(default)]
    pub resistance: Vec<[f64; 2]>,
    /// The propeller, for the thrust of surf-riding.
    #[serde(default)]
    pub propeller: Option<Propeller>,
    /// Whether the limiting KG curves are computed (default true).
    #[serde(default)]
    pub limiting_kg: Option<bool>,
    /// The displacements of the limiting KG curves (t); default
    /// [`LIMITING_POINTS`] from 0.7 of the lightest condition's to 1.1 of
    /// the heaviest's.
    #[serde(default)]
    pub limiting_displacements_t: Option<Vec<f64>>,
    /// The levels of the limiting KG curves, default [1] (Level 2's curves
    /// take a Level 2 assessment per bisection step: minutes on a real
    /// hull).
    #[serde(default)]
    pub limiting_levels: Option<Vec<u8>>,
    /// The limiting KG's tolerance (m), default [`LIMITING_TOLERANCE_M`].
    #[serde(default)]
    pub limiting_tolerance_m: Option<f64>,
    /// The size of dead ship's direct assessment (Monte Carlo and
    /// split-time per sea state); default [`DirectDeadShip::default`]'s.
    #[serde(default)]
    pub direct_dead_ship: Option<DirectDeadShip>,
}

/// `direct_dead_ship = { … }`: how much of the scatter table dead ship's
/// direct assessment simulates, and how long (every field optional).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectDeadShip {
    /// At most this many sea states are simulated (those carrying the most
    /// of Level 2's C first); 0: the direct assessment is not run. Default
    /// [`DIRECT_CELLS`].
    #[serde(default)]
    pub cells: Option<usize>,
    /// The cells carrying this fraction of Level 2's C are simulated (at
    /// most `cells` of them), in (0, 1]. Default [`DIRECT_COVERAGE`].
    #[serde(default)]
    pub coverage: Option<f64>,
    /// Simulated hours per sea state (> 0). Default [`DIRECT_HOURS`].
    #[serde(default)]
    pub hours: Option<f64>,
    /// The seed of the realisations. Default 1.
    #[serde(default)]
    pub seed: Option<u64>,
    /// Wave components per realisation (≥ 1; synthesised by one FFT per
    /// realisation, so many cost little). Default [`DIRECT_COMPONENTS`].
    #[serde(default)]
    pub components: Option<usize>,
    /// RK4 steps per natural roll period (8 to 1000). Default 40.
    #[serde(default)]
    pub steps_per_period: Option<usize>,
}

/// The default most sea states of the direct assessment.
pub const DIRECT_CELLS: usize = 10;
/// The default share of Level 2's C the simulated cells carry.
pub const DIRECT_COVERAGE: f64 = 0.99;
/// The default simulated hours per sea state.
pub const DIRECT_HOURS: f64 = 300.0;
/// The default wave components per realisation.
pub const DIRECT_COMPONENTS: usize = 2000;

/// [`DirectDeadShip`] with its defaults filled in and checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DirectDeadShipSettings {
    /// The most sea states simulated (0: none).
    pub cells: usize,
    /// The share of Level 2's C to cover.
    pub coverage: f64,
    /// Hours per sea state.
    pub hours: f64,
    /// The seed.
    pub seed: u64,
    /// Components per realisation.
    pub components: usize,
    /// RK4 steps per natural period.
    pub steps_per_period: usize,
}

impl DirectDeadShip {
    /// The settings with their defaults, each checked.
    pub fn settings(&self) -> Result<DirectDeadShipSettings> {
        let s = DirectDeadShipSettings {
            cells: self.cells.unwrap_or(DIRECT_CELLS),
            coverage: self.coverage.unwrap_or(DIRECT_COVERAGE),
            hours: self.hours.unwrap_or(DIRECT_HOURS),
            seed: self.seed.unwrap_or(1),
            components: self.components.unwrap_or(DIRECT_COMPONENTS),
            steps_per_period: self.steps_per_period.unwrap_or(40),
        };
        if !(s.coverage > 0.0 && s.coverage <= 1.0) {
            return Err(bad(format!(
                "direct_dead_ship.coverage must lie in (0, 1], got {}",
                s.coverage
            )));
        }
        if !(s.hours.is_finite() && s.hours > 0.0 && s.hours <= 1e7) {
            return Err(bad(format!(
                "direct_dead_ship.hours must be finite, > 0 and at most 1e7, got {}",
                s.hours
            )));
        }
        if s.components == 0 || s.components > 100_000 {
            return Err(bad(format!(
                "direct_dead_ship.components must be in 1..=100000, got {}",
                s.components
            )));
        }
        if !(8..=1000).contains(&s.steps_per_period) {
            return Err(bad(format!(
                "direct_dead_ship.steps_per_period must be in 8..=1000, got {}",
                s.steps_per_period
            )));
        }
        Ok(s)
    }
}

/// The default number of displacements of the limiting KG curves.
pub const LIMITING_POINTS: usize = 3;

/// The default tolerance of the limiting KG curves (m).
pub const LIMITING_TOLERANCE_M: f64 = 0.02;

pub(crate) fn bad(reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter {
        name: "[sgisc]",
        reason,
    }
}

impl SgiscSection {
    /// Checks every given value: finite, positive where it must be, the
    /// resistance curve's speeds increasing.
    pub fn check(&self) -> Result<()> {
        let positive = |name: &str, v: Option<f64>| match v {
            Some(v) if !(v.is_finite() && v > 0.0) => {
                Err(bad(format!("{name} must be finite and > 0, got {v}")))
            }
            _ => Ok(()),
        };
        positive("service_speed_kn", self.service_speed_kn)?;
        positive("length_m", self.length_m)?;
        positive("draught_full_m", self.draught_full_m)?;
        positive("limiting_tolerance_m", self.limiting_tolerance_m)?;
        self.levels_of_limiting()?;
        self.direct_dead_ship
            .clone()
            .unwrap_or_default()
            .settings()?;
        for &m in self.limiting_displacements_t.iter().flatten() {
            positive("limiting_displacements_t", Some(m))?;
        }
        for (i, p) in self.crew_locations.iter().enumerate() {
            if p.iter().any(|c| !c.is_finite()) {
                return Err(bad(format!("crew_locations[{i}] is not finite: {p:?}")));
            }
        }
        for (i, w) in self.resistance.windows(2).enumerate() {
            if w[1][0] <= w[0][0] {
                return Err(bad(format!(
                    "resistance speeds must increase: point {} has u = {} m/s after {} m/s",
                    i + 1,
                    w[1][0],
                    w[0][0]
                )));
            }
        }
        for (i, p) in self.resistance.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite() && p[0] >= 0.0 && p[1] >= 0.0) {
                return Err(bad(format!(
                    "resistance point {i} must have finite u ≥ 0 and R ≥ 0, got {p:?}"
                )));
            }
        }
        if let Some(p) = &self.propeller {
            positive("propeller.diameter_m", Some(p.diameter_m))?;
            if p.kt.is_empty() || p.kt.iter().any(|c| !c.is_finite()) {
                return Err(bad(format!(
                    "propeller.kt needs finite coefficients, got {:?}",
                    p.kt
                )));
            }
            for (name, v) in [
                ("propeller.thrust_deduction", p.thrust_deduction),
                ("propeller.wake_fraction", p.wake_fraction),
            ] {
                if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                    return Err(bad(format!("{name} must lie in [0, 1), got {v}")));
                }
            }
        }
        Ok(())
    }
}
