//! The whole design study: the map and every criterion's optimum, and its
//! report in words.

use super::band::OmegaBand;
use super::map::{DesignMap, design_map_with};
use super::optimum::{Optimum, optimise};
use super::options::{Constraint, DesignCriterion, DesignOptions};
use super::ship::ShipOnMap;
use crate::error::Result;
use serde::{Deserialize, Serialize};

/// The map and every criterion's optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// The map.
    pub map: DesignMap,
    /// The optimum of each criterion (in [`Criterion::enabled`] order; None
    /// where no design has a value).
    pub optima: Vec<Option<Optimum>>,
    /// A ship placed on the maps by its restoring curve's fit, if one was
    /// given ([`ShipOnMap`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ship: Option<ShipOnMap>,
}

/// Maps the criteria over the designs of `opts` and finds each optimum.
pub fn design(opts: &DesignOptions) -> Result<Design> {
    design_with(opts, crate::progress::NO_PROGRESS)
}

/// [`design`], reporting the map's designs scored to `progress`
/// ([`design_map_with`]).
pub fn design_with(
    opts: &DesignOptions,
    progress: crate::progress::Progress<'_>,
) -> Result<Design> {
    let map = design_map_with(opts, progress)?;
    let optima = DesignCriterion::enabled(opts)
        .into_iter()
        .map(|c| optimise(&map, c))
        .collect::<Result<Vec<_>>>()?;
    Ok(Design {
        map,
        optima,
        ship: None,
    })
}

impl Design {
    /// The distance in (a1, a2) between the optima of criteria `i` and `j`
    /// (indices into [`Criterion::enabled`]).
    /// `None` where either has no optimum or an index is out of range.
    pub fn distance(&self, i: usize, j: usize) -> Option<f64> {
        let (a, b) = (self.optima.get(i)?.as_ref()?, self.optima.get(j)?.as_ref()?);
        Some((a.point.0 - b.point.0).hypot(a.point.1 - b.point.1))
    }

    /// The map's cell diagonal: optima closer than this coincide at the
    /// map's resolution.
    pub fn cell(&self) -> f64 {
        let o = &self.map.options;
        // A map of one point (or a hand-made one of none) has no cell: its
        // extent is the whole range.
        let steps = o.map.grid.saturating_sub(1).max(1) as f64;
        let h1 = (o.map.a1_range.1 - o.map.a1_range.0) / steps;
        match o.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => {
                h1.hypot((o.map.a2_range.1 - o.map.a2_range.0) / steps)
            }
            // Along the line a2 = 9 + 3a1 − 24E a step h1 in a1 moves 3h1 in a2.
            Constraint::FixedEnergy { .. } => h1 * 10f64.sqrt(),
        }
    }

    /// The report in markdown: the optima, how each scores on the others,
    /// how far apart they are, and the answer to [SCT] section 5.
    pub fn report(&self, command: &str) -> String {
        let o = &self.map.options;
        let all = DesignCriterion::enabled(o);
        let nc = all.len();
        let fmt = |v: Option<f64>| v.map_or("–".to_string(), |v| format!("{v:.5}"));
        let mut s = String::new();
        s.push_str("# Designing against capsize: the four criteria of [SCT] over (a1, a2)\n\n");
        s.push_str(&format!("Command: `{command}`\n\n"));
        s.push_str(&format!("Constraint: {}.\n\n", self.map.constraint));
        s.push_str(&format!(
            "R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ with a1 in [{}, {}], a2 in [{}, {}]; ζ = {}, φ_v = {}°, Ω in [{}, {}] ({} points), wedge by {} (f_max = {}); map {} points per axis, {} admissible designs scored of {}. Every criterion is a wave slope Ak (larger is safer), maximised.\n\n",
            o.map.a1_range.0, o.map.a1_range.1, o.map.a2_range.0, o.map.a2_range.1, o.map.zeta, o.map.phi_v_deg,
            o.map.omega_min, o.map.omega_max, o.map.omega_points, o.map.method, o.map.f_max, o.map.grid,
            self.map.scores.iter().flatten().count(), self.map.points.len()
        ));
        if o.map.omega_band == OmegaBand::Breaking {
            s.push_str("The area criteria integrate, per design and per curve, over [Ω1, Ω2] where the curve crosses the breaking-wave line Ak = π/7 (H/λ = 1/7, r = 1) nearest its lowest point; a side with no crossing in the given range keeps the given limit (the scores' bands say which).\n\n");
        }
        if let Some(io) = &o.integrity {
            s.push_str(&format!(
                "integrity_min: min over Ω ({}) of Ak_I = F_I·φ_v/Ω², F_I where the GIM of a {}² basin (x in [{}, {}], ẋ in [{}, {}], {} cycles, {} steps a cycle) falls through {}: bracketed from the Melnikov threshold by factors {}, bisected {} times, interpolated.\n\n",
                match &io.omegas {
                    crate::design::integrity::IntegrityOmegas::MelnikovMin => "at the design's Melnikov-minimum Ω only".to_string(),
                    crate::design::integrity::IntegrityOmegas::Grid => "every Ω of the grid".to_string(),
                    crate::design::integrity::IntegrityOmegas::List(w) => format!("Ω = {w:?}"),
                },
                io.grid, io.x_range.0, io.x_range.1, io.v_range.0, io.v_range.1,
                io.cycles, io.steps_per_cycle, io.threshold, io.growth, io.bisections
            ));
        }
        s.push_str("## Optima\n\n| criterion | map best (a1, a2) | value | refined (a1, a2) | value | finer local grid best | Nelder–Mead iterations |\n|---|---|---|---|---|---|---|\n");
        for (c, opt) in all.iter().zip(&self.optima) {
            match opt {
                Some(p) => s.push_str(&format!(
                    "| {} | ({:.4}, {:.4}) | {:.5} | ({:.4}, {:.4}) | {:.5} | {:.5} at ({:.4}, {:.4}) | {} |\n",
                    c.name(), p.map_point.0, p.map_point.1, p.map_value, p.point.0, p.point.1,
                    p.value, p.local_grid_value, p.local_grid_point.0, p.local_grid_point.1, p.iterations
                )),
                None => s.push_str(&format!("| {} | – | – | – | – | – | – |\n", c.name())),
            }
        }
        s.push_str("\n## How each optimum scores on the other criteria\n\nRows: the curve optimal for a criterion; columns: its score on each criterion (in brackets, the fraction of that column's optimum).\n\n| optimal for | energy ∫R | melnikov_min | melnikov_area | wedge_min (Ak0) | wedge_area |");
        if nc > 4 {
            s.push_str(" integrity_min (Ak_I) |");
        }
        s.push_str(" one-harmonic Ak0 |\n|---|---|");
        s.push_str(&"---|".repeat(nc + 1));
        s.push('\n');
        for (c, opt) in all.iter().zip(&self.optima) {
            let Some(p) = opt else { continue };
            let mut row = format!("| {} | {:.4} |", c.name(), p.scores.energy);
            for (k, d) in all.iter().enumerate() {
                let v = d.value(&p.scores);
                let best = self.optima.get(k).and_then(Option::as_ref).map(|b| b.value);
                match (v, best) {
                    (Some(v), Some(b)) => {
                        row.push_str(&format!(" {v:.5} ({:.0}%) |", 100.0 * v / b))
                    }
                    _ => row.push_str(&format!(" {} |", fmt(v))),
                }
            }
            row.push_str(&format!(" {} |\n", fmt(p.scores.one_harmonic_ak0)));
            s.push_str(&row);
        }
        s.push_str("\n## Distances between the optima in (a1, a2)\n\n| | ");
        s.push_str(&all.iter().map(|c| c.name()).collect::<Vec<_>>().join(" | "));
        s.push_str(" |\n|---|");
        s.push_str(&"---|".repeat(nc));
        s.push('\n');
        for (i, c) in all.iter().enumerate() {
            s.push_str(&format!("| {} |", c.name()));
            for j in 0..nc {
                s.push_str(&format!(
                    " {} |",
                    self.distance(i, j)
                        .map_or("–".into(), |d| format!("{d:.4}"))
                ));
            }
            s.push('\n');
        }
        s.push_str("\n## The answer to section 5\n\n");
        let cell = self.cell();
        let pairs: Vec<(usize, usize, f64)> = (0..nc)
            .flat_map(|i| (i + 1..nc).map(move |j| (i, j)))
            .filter_map(|(i, j)| self.distance(i, j).map(|d| (i, j, d)))
            .collect();
        let far = pairs
            .iter()
            .copied()
            .fold(None, |m: Option<(usize, usize, f64)>, p| match m {
                Some(m) if m.2 >= p.2 => Some(m),
                _ => Some(p),
            });
        if let Some((i, j, d)) = far {
            let all_close = pairs.iter().all(|p| p.2 <= cell);
            s.push_str(&format!(
                "- Do the optima coincide? {}. The farthest apart are {} and {}: {:.4} apart in (a1, a2), against a map cell of {:.4}.\n",
                if all_close { "Yes, within one map cell" } else { "No" },
                all[i].name(), all[j].name(), d, cell
            ));
        }
        let mut pairs = vec![(0usize, 2usize), (1, 3)];
        if nc > 4 {
            pairs.push((4, 2));
        }
        for (tr, st) in pairs {
            let optimum = |k: usize| self.optima.get(k).and_then(Option::as_ref);
            if let (Some(t), Some(w), Some(&ct), Some(&cs)) =
                (optimum(tr), optimum(st), all.get(tr), all.get(st))
            {
                s.push_str(&format!(
                    "- Transient {} vs steady {}: the {}-optimal curve ({:.4}, {:.4}) scores {} on {}, against {:.5} for the {}-optimal curve ({:.4}, {:.4}); and {} on {} against {:.5}. The two optima are {:.4} apart.\n",
                    ct.name(), cs.name(), ct.name(), t.point.0, t.point.1,
                    fmt(cs.value(&t.scores)), cs.name(), w.value, cs.name(), w.point.0, w.point.1,
                    fmt(ct.value(&w.scores)), ct.name(), t.value,
                    self.distance(tr, st).unwrap_or(f64::NAN)
                ));
            }
        }
        for p in self.optima.iter().flatten() {
            if let Some(e) = &p.edge {
                s.push_str(&format!(
                    "- The {} optimum lies on {e}: the criterion keeps improving beyond the designs allowed, so this optimum is set by the bounds, not by the criterion.\n",
                    p.criterion.name()
                ));
            }
        }
        if let Some(ship) = &self.ship {
            s.push_str(&ship.report(self));
        }
        s
    }
}
