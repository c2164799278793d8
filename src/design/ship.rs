//! A ship on the design maps: its restoring curve fitted to the
//! seventh-order family ([`crate::fit`]) gives its (a1, a2), the map's
//! bounds widen to hold it, and its criteria are scored there as any
//! design's.

use super::family::admissible;
use super::map::design_scores;
use super::options::{DesignOptions, DesignScores};
use super::study::{Design, design_with};
use crate::error::{CapsizeError, Result};
use crate::fit::RestoringFit;
use crate::progress::Progress;
use serde::{Deserialize, Serialize};

/// How far past a ship outside the bounds they widen: this fraction of the
/// widened span, so that the ship lies inside the map, not on its edge.
pub const SHIP_MARGIN: f64 = 0.1;

/// A ship placed on the (a1, a2) maps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShipOnMap {
    /// The ship's name (and condition).
    pub name: String,
    /// a1 of its seventh-order fit.
    pub a1: f64,
    /// a2 of its seventh-order fit.
    pub a2: f64,
    /// The fit's rms residual in R.
    pub rms_residual: f64,
    /// Its GM (m), the scale of its curve.
    pub gm_m: f64,
    /// Its own φ_v (deg); the map's Ak uses the options' φ_v.
    pub phi_v_deg: f64,
    /// Why (a1, a2) is not an admissible design, if it is not.
    pub inadmissible: Option<String>,
    /// Its criteria on the map's options (None where inadmissible or its
    /// diagram fails, as for any design of the map).
    pub scores: Option<DesignScores>,
}

impl ShipOnMap {
    /// The ship named `name` with the restoring fit `fit` (not yet scored).
    pub fn from_fit(name: impl Into<String>, fit: &RestoringFit) -> Result<Self> {
        let (a1, a2) = (fit.seventh.a1, fit.seventh.a2);
        if !(a1.is_finite() && a2.is_finite()) {
            return Err(CapsizeError::InvalidParameter {
                name: "ship on the design map",
                reason: format!("the seventh-order fit is not finite: a1 = {a1}, a2 = {a2}"),
            });
        }
        Ok(Self {
            name: name.into(),
            a1,
            a2,
            rms_residual: fit.seventh.rms_residual,
            gm_m: fit.gm_m,
            phi_v_deg: fit.phi_v_deg,
            inadmissible: admissible(a1, a2).err().map(|e| e.to_string()),
            scores: None,
        })
    }
}

impl ShipOnMap {
    /// The ship described in the file at `path` (TOML) in its loading
    /// condition `condition` (as [`crate::ShipFile::ship_in`]), placed by
    /// its seventh-order fit as `capsize fit SHIP.toml` finds it
    /// ([`crate::fit::fit_ship`]); named by the file's name (its hull's
    /// source without one) and the condition. What `capsize design --ship`
    /// and Python's `design(ship=...)` place on the maps.
    pub fn from_file(path: &std::path::Path, condition: Option<&str>) -> Result<Self> {
        let file = crate::ShipFile::read(path)?;
        let base = path.parent().unwrap_or(std::path::Path::new("."));
        let fit = crate::fit::fit_ship(&file, base, condition, None)?;
        let name = match (condition, file.name.is_empty()) {
            (None, true) => file.hull.source.clone(),
            (None, false) => file.name.clone(),
            (Some(c), true) => c.to_string(),
            (Some(c), false) => format!("{}, {c}", file.name),
        };
        Self::from_fit(name, &fit)
    }

    /// The ship's section of the design report: where it lies, and its
    /// criteria against each optimum of `design`.
    pub fn report(&self, design: &Design) -> String {
        let o = &design.map.options;
        let mut s = format!(
            "\n## The ship on the maps\n\n{} fits the seventh-order family at a1 = {:.4}, a2 = {:.4} (rms residual {:.2e}; its GM {:.4} m, φ_v {:.2}°; the maps' Ak use φ_v = {}°). The bounds hold it (a1 in [{:.4}, {:.4}], a2 in [{:.4}, {:.4}]), and it is marked `ship` on every map.\n\n",
            self.name,
            self.a1,
            self.a2,
            self.rms_residual,
            self.gm_m,
            self.phi_v_deg,
            o.map.phi_v_deg,
            o.map.a1_range.0,
            o.map.a1_range.1,
            o.map.a2_range.0,
            o.map.a2_range.1
        );
        if let Some(why) = &self.inadmissible {
            s.push_str(&format!(
                "Its (a1, a2) is not an admissible design ({why}), so it has no scores.\n"
            ));
            return s;
        }
        let Some(sc) = &self.scores else {
            s.push_str(
                "Its criteria could not be computed (its diagram failed), so it has no scores.\n",
            );
            return s;
        };
        s.push_str("| criterion | the ship | the optimum | the ship's fraction of it |\n|---|---|---|---|\n");
        let all = super::options::DesignCriterion::enabled(o);
        for (c, opt) in all.iter().zip(&design.optima) {
            let v = c.value(sc);
            let best = opt.as_ref().map(|b| b.value);
            let f = |x: Option<f64>| x.map_or("–".to_string(), |x| format!("{x:.5}"));
            let frac = match (v, best) {
                (Some(v), Some(b)) if b != 0.0 => format!("{:.0}%", 100.0 * v / b),
                _ => "–".into(),
            };
            s.push_str(&format!(
                "| {} | {} | {} | {frac} |\n",
                c.name(),
                f(v),
                f(best)
            ));
        }
        s
    }
}

/// `lo..hi` widened to hold `v` with [`SHIP_MARGIN`] to spare.
fn widen((lo, hi): (f64, f64), v: f64) -> (f64, f64) {
    if v > hi {
        (lo, v + SHIP_MARGIN / (1.0 - SHIP_MARGIN) * (v - lo))
    } else if v < lo {
        (v - SHIP_MARGIN / (1.0 - SHIP_MARGIN) * (hi - v), hi)
    } else {
        (lo, hi)
    }
}

impl DesignOptions {
    /// These options with the bounds widened, where needed, to hold
    /// (a1, a2) inside: a bound the point is past moves past it by
    /// [`SHIP_MARGIN`] of the new span; bounds that hold it stay.
    pub fn including(&self, a1: f64, a2: f64) -> Self {
        let mut o = self.clone();
        o.map.a1_range = widen(self.map.a1_range, a1);
        o.map.a2_range = widen(self.map.a2_range, a2);
        o
    }
}

/// The design study of `opts` with `ship` on it: the bounds widened to
/// hold the ship ([`DesignOptions::including`]), the map and optima
/// ([`design_with`], progress reported), and the ship scored at its own
/// (a1, a2).
pub fn design_with_ship(
    opts: &DesignOptions,
    mut ship: ShipOnMap,
    progress: Progress<'_>,
) -> Result<Design> {
    let opts = opts.including(ship.a1, ship.a2);
    let mut d = design_with(&opts, progress)?;
    ship.scores = if ship.inadmissible.is_none() {
        design_scores(ship.a1, ship.a2, &opts).ok()
    } else {
        None
    };
    d.ship = Some(ship);
    Ok(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widened_bounds_hold_the_point_with_the_margin_to_spare() {
        let o = DesignOptions::default();
        let w = o.including(2.94, 9.04);
        let (l1, h1) = w.map.a1_range;
        let (l2, h2) = w.map.a2_range;
        // The lower bounds stay; the upper ones move past the point.
        assert_eq!((l1, l2), (o.map.a1_range.0, o.map.a2_range.0));
        assert!(l1 < 2.94 && 2.94 < h1 && l2 < 9.04 && 9.04 < h2);
        // The point sits SHIP_MARGIN of the new span inside the new edge.
        assert!(((h1 - 2.94) / (h1 - l1) - SHIP_MARGIN).abs() < 1e-12);
        assert!(((h2 - 9.04) / (h2 - l2) - SHIP_MARGIN).abs() < 1e-12);
        // Below the bounds the lower edge moves; inside them nothing does.
        let below = o.including(-3.0, 0.0);
        assert!(below.map.a1_range.0 < -3.0 && below.map.a1_range.1 == o.map.a1_range.1);
        assert_eq!(o.including(0.0, 1.0), o);
    }
}
