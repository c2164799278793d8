//! The booklet's request (`[booklet]` in the ship file) and the weather
//! criterion's particulars of the ship (`[weather]`).

use crate::error::{CapsizeError, Result};
use capsize_hydro::Axis;
use capsize_hydro::weather::Bilge;
use serde::{Deserialize, Serialize};

/// What the booklet computes (`[booklet]` in the ship file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BookletOptions {
    /// The reference axis of the free-trim GZ curves: x' by default, the
    /// vertical frame station ("engineering" trimming), which stays regular
    /// to 90° where the y axis' trim grows without bound.
    #[serde(default = "axis_x")]
    pub axis: Axis,
    /// The last heel of the GZ curves (deg).
    #[serde(default = "ninety")]
    pub max_heel_deg: f64,
    /// The heel step of the GZ curves (deg).
    #[serde(default = "one")]
    pub heel_step_deg: f64,
    /// The heels of the KN cross curves (deg).
    #[serde(default = "kn_heels")]
    pub kn_heels_deg: Vec<f64>,
    /// The displacements of the KN cross curves (t); by default seven from
    /// 0.7 of the lightest condition to 1.1 of the heaviest.
    #[serde(default)]
    pub kn_displacements_t: Option<Vec<f64>>,
}

fn axis_x() -> Axis {
    Axis::X
}
fn ninety() -> f64 {
    90.0
}
fn one() -> f64 {
    1.0
}
fn kn_heels() -> Vec<f64> {
    (1..=9).map(|k| f64::from(k) * 10.0).collect()
}

impl Default for BookletOptions {
    fn default() -> Self {
        Self {
            axis: axis_x(),
            max_heel_deg: ninety(),
            heel_step_deg: one(),
            kn_heels_deg: kn_heels(),
            kn_displacements_t: None,
        }
    }
}

impl BookletOptions {
    pub(crate) fn check(&self) -> Result<()> {
        let bad = |reason: String| CapsizeError::InvalidParameter {
            name: "booklet",
            reason,
        };
        if !(self.max_heel_deg.is_finite() && self.max_heel_deg > 0.0 && self.max_heel_deg <= 180.0)
        {
            return Err(bad(format!(
                "max_heel_deg must be in (0, 180], got {}",
                self.max_heel_deg
            )));
        }
        if !(self.heel_step_deg.is_finite()
            && self.heel_step_deg >= 0.05
            && self.heel_step_deg <= self.max_heel_deg)
        {
            return Err(bad(format!(
                "heel_step_deg must be in [0.05, max_heel_deg], got {}",
                self.heel_step_deg
            )));
        }
        capsize_hydro::gz::check_heels(&self.kn_heels_deg)?;
        if let Some(d) = &self.kn_displacements_t
            && (d.is_empty() || d.iter().any(|v| !(v.is_finite() && *v > 0.0)))
        {
            return Err(bad("kn_displacements_t must be positive masses (t)".into()));
        }
        Ok(())
    }

    /// The heels of the GZ curves: 0 to the last heel by the step.
    pub fn heels(&self) -> Vec<f64> {
        let n = (self.max_heel_deg / self.heel_step_deg).floor() as usize;
        let mut h: Vec<f64> = (0..=n).map(|k| k as f64 * self.heel_step_deg).collect();
        if self.max_heel_deg - h[n] > 1e-9 {
            h.push(self.max_heel_deg);
        }
        h
    }
}

/// The weather criterion's particulars of the ship (`[weather]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeatherSection {
    /// The bilge, which sets k.
    pub bilge: Bilge,
}
