//! The criteria of one design and their map over the box of designs.

use super::band::OmegaBand;
use super::band::{Band, melnikov_band, wedge_band};
use super::family::{a2_max, admissible, design_model, energy_to_vanishing};
use super::integrity::{IntegrityOptions, criterion_omegas, integrity_criterion};
use super::options::{Constraint, DesignCriterion, DesignOptions, DesignScores};
use crate::diagram::{CapsizeDiagram, capsize_diagram};
use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The criteria of the design (a1, a2), by the single-point route
/// [`capsize_diagram`].
pub fn design_scores(a1: f64, a2: f64, opts: &DesignOptions) -> Result<DesignScores> {
    let model = design_model(a1, a2, opts.map.zeta)?;
    let d = capsize_diagram(&model, &opts.diagram_options())?;
    let m = d.melnikov.as_ref().ok_or_else(|| CapsizeError::InvalidParameter {
        name: "restoring curve (a1, a2)",
        reason: format!(
            "no separatrix found for ({a1}, {a2}): too close to the admissible edge (a2_max = {})",
            a2_max(a1)
        ),
    })?;
    let w = &d.wedges[0];
    let oh = d.wedges.get(1);
    let integrity = match &opts.integrity {
        Some(io) => Some(integrity_of(&model, m.criterion1.omega_ak, opts, io)?),
        None => None,
    };
    let mut s = DesignScores {
        a1,
        a2,
        energy: energy_to_vanishing(a1, a2),
        melnikov_ak_min: m.criterion1.ak_min,
        melnikov_omega: m.criterion1.omega_ak,
        melnikov_area: m.criterion2_area_ak,
        wedge_ak0: w.lowest_point.map(|l| l.ak0),
        wedge_omega: w.lowest_point.map(|l| l.omega_ak),
        wedge_area: w.area_ak,
        one_harmonic_ak0: oh.and_then(|o| o.lowest_point.map(|l| l.ak0)),
        one_harmonic_area: oh.map(|o| o.area_ak),
        melnikov_band: None,
        wedge_band: None,
        one_harmonic_band: None,
        integrity_ak_min: integrity.and_then(|i| i.0),
        integrity_omega: integrity.and_then(|i| i.1),
    };
    if opts.map.omega_band == OmegaBand::Breaking {
        let (mb, ma) = breaking_melnikov(&model, &d)?;
        (s.melnikov_band, s.melnikov_area) = (Some(mb), ma);
        let (wb, wa) = breaking_wedge(&d, 0);
        (s.wedge_band, s.wedge_area) = (Some(wb), wa);
        if oh.is_some() {
            let (ob, oa) = breaking_wedge(&d, 1);
            (s.one_harmonic_band, s.one_harmonic_area) = (Some(ob), Some(oa));
        }
    }
    Ok(s)
}

/// The Melnikov area over its breaking band ([`melnikov_band`]).
pub(super) fn breaking_melnikov(model: &Model, d: &CapsizeDiagram) -> Result<(Band, f64)> {
    let mel = capsize_roll::melnikov::Melnikov::new(model)?;
    melnikov_band(&mel, &d.omegas, d.phi_v_deg.to_radians())
}

/// Wedge `k`'s area over its breaking band ([`wedge_band`]); the given
/// band and area without two boundary points.
pub(super) fn breaking_wedge(d: &CapsizeDiagram, k: usize) -> (Band, f64) {
    let w = &d.wedges[k];
    let (lo, hi) = (d.options.omega_min, d.options.omega_max);
    let pts: Vec<(f64, f64)> = w
        .points
        .iter()
        .filter_map(|p| p.f.map(|f| (p.omega, f)))
        .collect();
    wedge_band(&pts, lo, hi, d.phi_v_deg.to_radians())
        .ok()
        .flatten()
        .unwrap_or((
            Band {
                omega1: lo,
                omega2: hi,
                omega1_breaking: false,
                omega2_breaking: false,
            },
            w.area_ak,
        ))
}

/// The integrity criterion (min Ak_I, Ω there) of the design `model` whose
/// Melnikov minimum lies at `melnikov_omega`.
pub(super) fn integrity_of(
    model: &Model,
    melnikov_omega: f64,
    opts: &DesignOptions,
    io: &IntegrityOptions,
) -> Result<(Option<f64>, Option<f64>)> {
    let grid = opts.diagram_options().omegas()?;
    let omegas = criterion_omegas(io, melnikov_omega, &grid);
    let c = integrity_criterion(model, &omegas, opts.map.phi_v_deg.to_radians(), io)?;
    Ok((c.ak_min, c.omega))
}

/// The criteria over the map's designs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignMap {
    /// The options.
    pub options: DesignOptions,
    /// The constraint in words.
    pub constraint: String,
    /// The a1 of the columns.
    pub a1s: Vec<f64>,
    /// The a2 of the rows (free), or of each a1 on the constraint's line.
    pub a2s: Vec<f64>,
    /// The designs: row-major from the lowest a2 (free), or along a1.
    pub points: Vec<(f64, f64)>,
    /// Their scores (None: inadmissible, out of bounds, or not computed).
    pub scores: Vec<Option<DesignScores>>,
}

fn axis((lo, hi): (f64, f64), n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The criteria over the grid of `opts` (in parallel, in a fixed order):
/// [`DesignMap::unscored`] with every design scored by
/// [`DesignMap::score`], so a map computed in pieces holds the same bits.
pub fn design_map(opts: &DesignOptions) -> Result<DesignMap> {
    design_map_with(opts, crate::progress::NO_PROGRESS)
}

/// [`design_map`], reporting the designs scored to `progress` (row by row
/// of the map: one a2 with all its a1, or under a fixed energy a run of
/// as many points). Each design is scored on its own, so the map is the
/// same bits as [`design_map`]'s.
pub fn design_map_with(
    opts: &DesignOptions,
    progress: crate::progress::Progress<'_>,
) -> Result<DesignMap> {
    let mut map = DesignMap::unscored(opts)?;
    let n = map.points.len();
    let parts = crate::progress::Counter::new(n, progress);
    // A row of the map, or a tenth of a fixed-energy line.
    let row = if n > map.a1s.len() {
        map.a1s.len()
    } else {
        (n / 10).max(1)
    };
    let mut scores = Vec::with_capacity(n);
    for start in (0..n).step_by(row) {
        let chunk: Vec<usize> = (start..(start + row).min(n)).collect();
        scores.extend(map.score(&chunk)?);
        parts.add(chunk.len());
    }
    map.scores = scores;
    Ok(map)
}

impl DesignMap {
    /// The map of `opts` (checked) with its designs laid out and none
    /// scored yet: a1s along the columns; under (c) the a2s of the rows and
    /// the points row-major from the lowest a2, under (a) one point per a1
    /// on the line a2 = 9 + 3a1 − 24E.
    pub fn unscored(opts: &DesignOptions) -> Result<Self> {
        opts.check()?;
        let a1s = axis(opts.map.a1_range, opts.map.grid);
        let (a2s, points): (Vec<f64>, Vec<(f64, f64)>) = match opts.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => {
                let a2s = axis(opts.map.a2_range, opts.map.grid);
                let pts = a2s
                    .iter()
                    .flat_map(|&a2| a1s.iter().map(move |&a1| (a1, a2)))
                    .collect();
                (a2s, pts)
            }
            Constraint::FixedEnergy { .. } => {
                let pts: Vec<(f64, f64)> = a1s.iter().map(|&a1| opts.point(&[a1])).collect();
                (pts.iter().map(|p| p.1).collect(), pts)
            }
        };
        let scores = vec![None; points.len()];
        Ok(Self {
            options: opts.clone(),
            constraint: opts.constraint.describe(),
            a1s,
            a2s,
            points,
            scores,
        })
    }

    /// The scores of the designs `points[k]` for `indices` (in parallel,
    /// in that order): None where inadmissible, out of the bounds, or
    /// where the design's diagram fails. The one route of every map score.
    pub fn score(&self, indices: &[usize]) -> Result<Vec<Option<DesignScores>>> {
        let opts = &self.options;
        let points = indices
            .iter()
            .map(|&k| {
                self.points
                    .get(k)
                    .copied()
                    .ok_or_else(|| CapsizeError::InvalidParameter {
                        name: "design index",
                        reason: format!("{k} is not below the map's {} designs", self.points.len()),
                    })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(points
            .par_iter()
            .map(|&(a1, a2)| {
                if !opts.in_bounds(a1, a2) || admissible(a1, a2).is_err() {
                    return None;
                }
                // The options were checked: a failure here is this design's
                // (no separatrix found next to the edge, a response not
                // followed), and the design gets no value.
                design_scores(a1, a2, opts).ok()
            })
            .collect())
    }

    /// The best map point of `c`: (index, value).
    pub fn best(&self, c: DesignCriterion) -> Option<(usize, f64)> {
        self.scores
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.as_ref().and_then(|s| c.value(s)).map(|v| (i, v)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)))
    }
}
