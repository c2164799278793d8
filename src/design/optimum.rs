//! Each criterion's optimum refined by Nelder–Mead (argmin) from the best
//! cell of the map.

use super::band::OmegaBand;
use super::family::{a2_max, admissible, design_model};
use super::map::{DesignMap, breaking_melnikov, breaking_wedge, design_scores, integrity_of};
use super::options::{Constraint, DesignCriterion, DesignOptions, DesignScores};
use crate::diagram::capsize_diagram;
use crate::error::{CapsizeError, Result};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The cost −criterion, penalised out of bounds and where inadmissible.
struct Objective<'a> {
    opts: &'a DesignOptions,
    criterion: DesignCriterion,
}

const PENALTY: f64 = 1e6;

impl Objective<'_> {
    fn value(&self, p: &[f64]) -> Option<(f64, DesignScores)> {
        let (a1, a2) = self.opts.point(p);
        if !self.opts.in_bounds(a1, a2) || admissible(a1, a2).is_err() {
            return None;
        }
        let s = design_scores(a1, a2, self.opts).ok()?;
        self.criterion.value(&s).map(|v| (v, s))
    }

    /// The criterion alone (the same numbers as [`design_scores`]'s, by
    /// the same route with only the diagram parts it needs).
    fn criterion(&self, p: &[f64]) -> Option<f64> {
        let (a1, a2) = self.opts.point(p);
        if !self.opts.in_bounds(a1, a2) {
            return None;
        }
        let model = design_model(a1, a2, self.opts.map.zeta).ok()?;
        let mut dopts = self.opts.diagram_options();
        dopts.methods.truncate(match self.criterion {
            DesignCriterion::MelnikovMin
            | DesignCriterion::MelnikovArea
            | DesignCriterion::IntegrityMin => 0,
            DesignCriterion::WedgeMin | DesignCriterion::WedgeArea => 1,
        });
        let d = capsize_diagram(&model, &dopts).ok()?;
        let breaking = self.opts.map.omega_band == OmegaBand::Breaking;
        match self.criterion {
            DesignCriterion::MelnikovMin => d.melnikov.map(|m| m.criterion1.ak_min),
            DesignCriterion::MelnikovArea if breaking => d
                .melnikov
                .as_ref()
                .and_then(|_| breaking_melnikov(&model, &d).ok().map(|b| b.1)),
            DesignCriterion::MelnikovArea => d.melnikov.map(|m| m.criterion2_area_ak),
            DesignCriterion::WedgeMin => d.wedges[0].lowest_point.map(|l| l.ak0),
            DesignCriterion::WedgeArea if breaking => Some(breaking_wedge(&d, 0).1),
            DesignCriterion::WedgeArea => Some(d.wedges[0].area_ak),
            DesignCriterion::IntegrityMin => {
                let m = d.melnikov?;
                integrity_of(
                    &model,
                    m.criterion1.omega_ak,
                    self.opts,
                    self.opts.integrity.as_ref()?,
                )
                .ok()?
                .0
            }
        }
    }
}

impl CostFunction for Objective<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Self::Param) -> std::result::Result<f64, argmin::core::Error> {
        Ok(self.criterion(p).map_or(PENALTY, |v| -v))
    }
}

/// One criterion's optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Optimum {
    /// The criterion.
    pub criterion: DesignCriterion,
    /// The best map point (a1, a2) and its value.
    pub map_point: (f64, f64),
    /// Its value.
    pub map_value: f64,
    /// The refined optimum (a1, a2).
    pub point: (f64, f64),
    /// Its value (≥ the map's).
    pub value: f64,
    /// All criteria there.
    pub scores: DesignScores,
    /// The best of a finer 3 × 3 (free, half a map cell apart) or 5-point
    /// (fixed energy, a quarter cell apart) grid centred on the refined
    /// optimum.
    pub local_grid_point: (f64, f64),
    /// Its value.
    pub local_grid_value: f64,
    /// Nelder–Mead iterations used.
    pub iterations: u64,
    /// Which edge the optimum lies on, if any (within half a map cell of
    /// the admissible region's edge, or within 1e-6 of a cell of a bound):
    /// there the criterion keeps improving beyond the designs allowed.
    pub edge: Option<String>,
}

/// The edges of the bounds and of the admissible region near `(a1, a2)`.
fn edges(opts: &DesignOptions, (a1, a2): (f64, f64)) -> Option<String> {
    let h1 = (opts.map.a1_range.1 - opts.map.a1_range.0) / (opts.map.grid - 1) as f64;
    let h2 = (opts.map.a2_range.1 - opts.map.a2_range.0) / (opts.map.grid - 1) as f64;
    let mut out = Vec::new();
    for (name, v, (lo, hi), h) in [
        ("a1", a1, opts.map.a1_range, h1),
        ("a2", a2, opts.map.a2_range, h2),
    ] {
        if (v - lo).abs() <= 1e-6 * h {
            out.push(format!("{name} = {lo} (lower bound)"));
        }
        if (hi - v).abs() <= 1e-6 * h {
            out.push(format!("{name} = {hi} (upper bound)"));
        }
    }
    if a2_max(a1) - a2 < 0.5 * h2 {
        out.push(format!(
            "the admissible edge a2 < a2_max(a1) = {:.4}",
            a2_max(a1)
        ));
    }
    out.extend(crate::design::imo_edge(opts, (a1, a2)));
    (!out.is_empty()).then(|| out.join(", "))
}

/// The optimum of `c`: the best map point refined by bounded Nelder–Mead,
/// then checked on a finer local grid (None: no map point has a value).
pub fn optimise(map: &DesignMap, c: DesignCriterion) -> Result<Option<Optimum>> {
    let opts = &map.options;
    let Some((i, map_value)) = map.best(c) else {
        return Ok(None);
    };
    let map_point = map.points[i];
    let obj = Objective { opts, criterion: c };
    let h1 = (opts.map.a1_range.1 - opts.map.a1_range.0) / (opts.map.grid - 1) as f64;
    let h2 = (opts.map.a2_range.1 - opts.map.a2_range.0) / (opts.map.grid - 1) as f64;
    let start: Vec<f64> = match opts.constraint {
        Constraint::Free | Constraint::ImoAreas { .. } => vec![map_point.0, map_point.1],
        Constraint::FixedEnergy { .. } => vec![map_point.0],
    };
    // The simplex: the start and a half cell along each axis, inward.
    let mut simplex = vec![start.clone()];
    for (k, h) in [h1, h2].iter().take(start.len()).enumerate() {
        let mut p = start.clone();
        let step = 0.5 * h;
        p[k] += step;
        if obj.value(&p).is_none() {
            p[k] -= 2.0 * step;
        }
        simplex.push(p);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-10)
        .map_err(|e| nm_error(&e))?;
    let res = Executor::new(obj, solver)
        .configure(|s| s.max_iters(opts.map.max_iters))
        .timer(false)
        .run()
        .map_err(|e| nm_error(&e))?;
    let obj = Objective { opts, criterion: c };
    let best = res
        .state()
        .get_best_param()
        .cloned()
        .unwrap_or(start.clone());
    let iterations = res.state().get_iter();
    let (value, scores, point) = match obj.value(&best) {
        Some((v, s)) if v >= map_value => (v, s, opts.point(&best)),
        _ => {
            let (v, s) = obj
                .value(&start)
                .ok_or_else(|| nm_error(&"map point lost"))?;
            (v, s, map_point)
        }
    };
    // The finer local grid around the optimum.
    let local: Vec<Vec<f64>> = match opts.constraint {
        Constraint::Free | Constraint::ImoAreas { .. } => (-1..=1)
            .flat_map(|j| {
                (-1..=1).map(move |i| {
                    vec![point.0 + 0.5 * h1 * i as f64, point.1 + 0.5 * h2 * j as f64]
                })
            })
            .collect(),
        Constraint::FixedEnergy { .. } => (-2..=2)
            .map(|i| vec![point.0 + 0.25 * h1 * i as f64])
            .collect(),
    };
    let (local_grid_point, local_grid_value) = local
        .par_iter()
        .map(|p| (opts.point(p), obj.criterion(p)))
        .collect::<Vec<_>>()
        .into_iter()
        .filter_map(|(pt, v)| v.map(|v| (pt, v)))
        .fold((point, value), |b, x| if x.1 > b.1 { x } else { b });
    Ok(Some(Optimum {
        criterion: c,
        map_point,
        map_value,
        point,
        value,
        scores,
        local_grid_point,
        local_grid_value,
        iterations,
        edge: edges(opts, point),
    }))
}

fn nm_error(e: &dyn std::fmt::Display) -> CapsizeError {
    CapsizeError::InvalidParameter {
        name: "optimiser",
        reason: format!("Nelder-Mead failed: {e}"),
    }
}
