//! Slices of the optima in ζ and φ_v.
//!
//! Every criterion is a wave slope Ak = F·φ_v/Ω², with the scaled forcing F
//! independent of φ_v: at fixed (a1, a2, ζ) each criterion is proportional
//! to φ_v, so under (a) and (c) the optima do not move with φ_v (only their
//! values scale), and under (b) they move only as the feasible region does.
//! The Melnikov threshold F is proportional to ζ [SCT eq. 10], so the Melnikov
//! optima do not move with ζ either; the wedge's do.

use super::imo::check_scale;
use super::optimum::Optimum;
use super::options::{Constraint, DesignCriterion, DesignOptions};
use super::study::design;
use crate::error::{Result, positive};
use serde::{Deserialize, Serialize};

/// The parameter a slice varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SliceParameter {
    /// The damping ratio ζ.
    Zeta,
    /// The angle of vanishing stability φ_v (deg).
    PhiV,
}

impl SliceParameter {
    /// Its symbol.
    pub fn symbol(&self) -> &'static str {
        match self {
            Self::Zeta => "ζ",
            Self::PhiV => "φ_v (deg)",
        }
    }
}

/// The optima at one value of ζ or φ_v (the other at the base's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Slice {
    /// What varies.
    pub parameter: SliceParameter,
    /// Its value here.
    pub value: f64,
    /// The options of the slice's run (the base's, with the value, the
    /// slice grid and, under (b), the constraint's φ_v).
    pub options: DesignOptions,
    /// The designs scored on the slice's map.
    pub scored: usize,
    /// The optimum of each criterion (in [`Criterion::enabled`] order).
    pub optima: Vec<Option<Optimum>>,
    /// The slice's map, for its heat maps.
    pub map: crate::design::DesignMap,
}

/// The optima of each criterion along slices in ζ and φ_v.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignSlices {
    /// Map points per axis of every slice (coarser than the base map).
    pub grid: usize,
    /// The ζ slices (the base ζ among them), then the φ_v ones.
    pub slices: Vec<Slice>,
}

fn sorted_with(values: &[f64], base: f64) -> Vec<f64> {
    let mut v: Vec<f64> = values.to_vec();
    if !v.contains(&base) {
        v.push(base);
    }
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The map points per axis of a slice by default (coarser than the main
/// map's).
pub const DEFAULT_SLICE_GRID: usize = 9;

/// The optima of `base`'s problem ([`design`]) at each ζ in `zetas` (φ_v
/// the base's) and each φ_v (deg) in `phi_vs_deg` (ζ the base's), the base
/// value added to each list, on a `grid`² map (or `grid` points along a1
/// under (a)). Under (b) a φ_v slice moves the constraint's φ_v too. The
/// base point is computed once and shared by both lists.
pub fn design_slices(
    base: &DesignOptions,
    zetas: &[f64],
    phi_vs_deg: &[f64],
    grid: usize,
) -> Result<DesignSlices> {
    let mut at = base.clone();
    at.map.grid = grid;
    at.check()?;
    for &z in zetas {
        positive("zeta slice", z)?;
    }
    for &p in phi_vs_deg {
        check_scale(1.0, p)?;
    }
    let run = |o: DesignOptions, parameter, value| -> Result<Slice> {
        let d = design(&o)?;
        Ok(Slice {
            parameter,
            value,
            scored: d.map.scores.iter().flatten().count(),
            optima: d.optima,
            map: d.map,
            options: o,
        })
    };
    let zs = sorted_with(zetas, base.map.zeta);
    let ps = sorted_with(phi_vs_deg, base.map.phi_v_deg);
    let mut base_slice: Option<Slice> = None;
    let mut slices = Vec::new();
    for &z in &zs {
        let mut o = at.clone();
        o.map.zeta = z;
        let s = run(o, SliceParameter::Zeta, z)?;
        if z == base.map.zeta {
            base_slice = Some(s.clone());
        }
        slices.push(s);
    }
    for &p in &ps {
        if p == base.map.phi_v_deg
            && let Some(b) = &base_slice
        {
            let mut s = b.clone();
            s.parameter = SliceParameter::PhiV;
            s.value = p;
            slices.push(s);
            continue;
        }
        let mut o = at.clone();
        o.map.phi_v_deg = p;
        if let Constraint::ImoAreas { gm_m, .. } = o.constraint {
            o.constraint = Constraint::ImoAreas { gm_m, phi_v_deg: p };
        }
        slices.push(run(o, SliceParameter::PhiV, p)?);
    }
    Ok(DesignSlices { grid, slices })
}

impl DesignSlices {
    /// The report's section: per slice parameter, a table of each
    /// criterion's optimum (a1, a2) and value at each value, and how far
    /// each optimum moves over the slice.
    pub fn report(&self) -> String {
        let mut s = format!(
            "## How the optima move with ζ and φ_v\n\nEach slice is a {0}×{0} map (coarser than the main map; a {0}-point line under (a)) refined by Nelder–Mead as the main run. Every criterion is Ak = F·φ_v/Ω² with F independent of φ_v, so at a fixed design each criterion is proportional to φ_v and the optima move with φ_v only through the constraint; and the Melnikov threshold F is proportional to ζ [SCT eq. 10], so the Melnikov optima do not move with ζ.\n\n",
            self.grid
        );
        for param in [SliceParameter::Zeta, SliceParameter::PhiV] {
            let rows: Vec<&Slice> = self
                .slices
                .iter()
                .filter(|x| x.parameter == param)
                .collect();
            if rows.is_empty() {
                continue;
            }
            s.push_str(&format!(
                "### Slices in {}\n\n| {} | designs scored |",
                param.symbol(),
                param.symbol()
            ));
            for c in DesignCriterion::ALL {
                s.push_str(&format!(" {} optimum (a1, a2) | value |", c.name()));
            }
            s.push_str("\n|---|---|");
            s.push_str(&"---|---|".repeat(4));
            s.push('\n');
            for r in &rows {
                s.push_str(&format!("| {} | {} |", r.value, r.scored));
                for o in &r.optima {
                    match o {
                        Some(o) => s.push_str(&format!(
                            " ({:.4}, {:.4}){} | {:.5} |",
                            o.point.0,
                            o.point.1,
                            if o.edge.is_some() { " (edge)" } else { "" },
                            o.value
                        )),
                        None => s.push_str(" – | – |"),
                    }
                }
                s.push('\n');
            }
            s.push_str("\nHow far each optimum moves in (a1, a2) over the slice (largest distance from its position at the first value), and its value at the last over the first:\n\n");
            for (k, c) in DesignCriterion::ALL.iter().enumerate() {
                let pts: Vec<&Optimum> = rows.iter().filter_map(|r| r.optima[k].as_ref()).collect();
                if let (Some(first), Some(last)) = (pts.first(), pts.last()) {
                    let moved = pts
                        .iter()
                        .map(|o| (o.point.0 - first.point.0).hypot(o.point.1 - first.point.1))
                        .fold(0.0, f64::max);
                    s.push_str(&format!(
                        "- {}: moves {:.4} from ({:.4}, {:.4}) to ({:.4}, {:.4}); value × {:.4}.\n",
                        c.name(),
                        moved,
                        first.point.0,
                        first.point.1,
                        last.point.0,
                        last.point.1,
                        last.value / first.value
                    ));
                }
            }
            s.push('\n');
        }
        s
    }
}
