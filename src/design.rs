//! Designing against capsize ([SCT] sections 3–5): [SCT]'s four
//! criteria as functions of the seventh-order restoring curve (a1, a2), maps
//! of them over a box of designs under a stated constraint, and each
//! criterion's optimum refined by Nelder–Mead (argmin).
//!
//! R(x) = x + a1·x³ − a2·x⁵ + c·x⁷, c = −1 − a1 + a2, so R(±1) = 0. With
//! u = x², R(x)/x = P(u) = 1 + a1·u − a2·u² + c·u³ and P(1) = 0, hence
//!
//! ```text
//! P(u) = (1 − u)·Q(u),  Q(u) = 1 + (1 + a1)·u + (1 + a1 − a2)·u²,
//! R'(1) = 2·P'(1) = −2·Q(1) = −2·(3 + 2a1 − a2).
//! ```
//!
//! The curve is a capsize model (R > 0 on (0, 1), saddles exactly at ±1,
//! R'(1) < 0) iff Q > 0 on [0, 1]. Q(0) = 1; so iff Q(1) > 0 and Q has no
//! root in (0, 1). Minimising Q over u = 1/t, t ≥ 1, gives the boundary
//! a2 < a2_max(a1) = 3 + 2a1 (a1 ≥ −3), (1 + a1) − (1 + a1)²/4 (a1 < −3),
//! increasing in a1.
//!
//! The energy to the vanishing angle is ∫₀¹ R dx = 1/2 + a1/4 − a2/6 + c/8
//! = (9 + 3a1 − a2)/24 ([SCT appendix]).
//!
//! The criteria (larger is safer, so each is maximised): the Melnikov
//! minimum min Ak_M and its area ∫Ak_M dΩ over [Ω1, Ω2]; the wedge's lowest
//! point Ak0 and its area, by HB-7 (and by the one-harmonic balance `hb` for
//! comparison). All come from [`capsize_diagram`], the single-point route.

use crate::design_band::{Band, OmegaBand, melnikov_band, wedge_band};
use crate::design_integrity::{IntegrityOptions, criterion_omegas, integrity_criterion};
use crate::diagram::{CapsizeDiagram, DiagramOptions, capsize_diagram};
use crate::error::{CapsizeError, Result, positive};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use capsize_roll::Model;
use capsize_roll::model::{Damping, Forcing, Polynomial, Restoring};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Why a seventh-order curve (a1, a2) is not a capsize model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("(a1, a2) = ({a1}, {a2}) is not admissible: {reason}")]
pub struct Inadmissible {
    /// a1.
    pub a1: f64,
    /// a2.
    pub a2: f64,
    /// Why.
    pub reason: String,
}

impl From<Inadmissible> for CapsizeError {
    fn from(e: Inadmissible) -> Self {
        CapsizeError::InvalidParameter {
            name: "restoring curve (a1, a2)",
            reason: e.to_string(),
        }
    }
}

/// `Ok` if R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ is > 0 on (0, 1)
/// with R'(1) < 0 (exact: by the quadratic Q of the module doc).
pub fn admissible(a1: f64, a2: f64) -> std::result::Result<(), Inadmissible> {
    let bad = |reason: String| Err(Inadmissible { a1, a2, reason });
    if !(a1.is_finite() && a2.is_finite()) {
        return bad("a1 and a2 must be finite".into());
    }
    let (q1, q2) = (1.0 + a1, 1.0 + a1 - a2);
    let q_at_1 = 1.0 + q1 + q2;
    if q_at_1 <= 0.0 {
        return bad(format!(
            "R'(1) = {} ≥ 0, so x = 1 is not a saddle (need a2 < 3 + 2·a1)",
            0.0 - 2.0 * q_at_1 // +0, not −0, on the edge
        ));
    }
    // An interior minimum of Q on (0, 1) only when Q is convex with its
    // vertex inside.
    if q2 > 0.0 {
        let u = -q1 / (2.0 * q2);
        if u > 0.0 && u < 1.0 {
            let disc = q1 * q1 - 4.0 * q2;
            if disc >= 0.0 {
                let root = (-q1 - disc.sqrt()) / (2.0 * q2);
                return bad(format!(
                    "R has a zero at x = {:.6} inside (0, 1), before the vanishing angle",
                    root.max(0.0).sqrt()
                ));
            }
        }
    }
    Ok(())
}

/// The seventh-order curve R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷,
/// refused by [`admissible`] if it is not a capsize model: the one check of
/// every (a1, a2) a user gives (the CLI's `--model seventh`, Python's
/// `Model.seventh_order`, the design commands).
pub fn seventh_order(a1: f64, a2: f64) -> std::result::Result<Polynomial, Inadmissible> {
    admissible(a1, a2)?;
    Ok(Polynomial::seventh_order(a1, a2))
}

/// The admissible region's edge: a2 < a2_max(a1) (increasing in a1).
pub fn a2_max(a1: f64) -> f64 {
    if a1 >= -3.0 {
        3.0 + 2.0 * a1
    } else {
        (1.0 + a1) - (1.0 + a1) * (1.0 + a1) / 4.0
    }
}

/// The energy to the vanishing angle, ∫₀¹ R dx = (9 + 3a1 − a2)/24.
pub fn energy_to_vanishing(a1: f64, a2: f64) -> f64 {
    (9.0 + 3.0 * a1 - a2) / 24.0
}

/// The seventh-order roll model with linear damping ratio ζ (F = 0, Ω = 1:
/// the criteria ignore the forcing), refused if inadmissible.
pub fn design_model(a1: f64, a2: f64, zeta: f64) -> Result<Model> {
    Ok(Model::new(
        Restoring::Polynomial(seventh_order(a1, a2)?),
        Damping::from_ratio(zeta, 0.0, 0.0),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )?)
}

/// The constraint the designs are compared under.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Constraint {
    /// (c) None: every admissible design in the bounds.
    Free,
    /// (a) The energy to the vanishing angle (9 + 3a1 − a2)/24 held fixed:
    /// a2 = 9 + 3a1 − 24·energy, a one-parameter family in a1.
    FixedEnergy {
        /// ∫₀¹ R dx.
        energy: f64,
    },
    /// (b) Fixed GM and φ_v with the IS Code 2.2 criteria met on
    /// GZ(φ) = GM·φ_v·R(φ/φ_v) ([`crate::design_ship`]); ζ as given. The
    /// designs are those of (c) that meet them.
    ImoAreas {
        /// GM (m): the ship's scale.
        gm_m: f64,
        /// φ_v (deg): must equal [`DesignOptions::phi_v_deg`].
        phi_v_deg: f64,
    },
}

impl Constraint {
    /// The constraint in words.
    pub fn describe(&self) -> String {
        match self {
            Self::Free => "(c) no constraint: every admissible (a1, a2) in the bounds".into(),
            Self::FixedEnergy { energy } => format!(
                "(a) fixed energy to the vanishing angle: (9 + 3·a1 − a2)/24 = {energy} (a2 = 9 + 3·a1 − 24·{energy})"
            ),
            Self::ImoAreas { gm_m, phi_v_deg } => {
                crate::design_ship::describe_imo(*gm_m, *phi_v_deg)
            }
        }
    }
}

/// The four criteria (each to be maximised).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// 1, transient: min over Ω of the Melnikov Ak.
    MelnikovMin,
    /// 2, transient: ∫ Ak_M dΩ over [Ω1, Ω2].
    MelnikovArea,
    /// 1, steady: the wedge's lowest point Ak0 (HB-7).
    WedgeMin,
    /// 2, steady: the area ∫ Ak_w dΩ under the wedge (HB-7).
    WedgeArea,
    /// Transient, from the basins: min over Ω of Ak_I, where the GIM falls
    /// through its threshold ([`crate::design_integrity`]; only when
    /// [`DesignOptions::integrity`] is set).
    IntegrityMin,
}

impl Criterion {
    /// All four, in the order of [SCT].
    pub const ALL: [Criterion; 4] = [
        Self::MelnikovMin,
        Self::MelnikovArea,
        Self::WedgeMin,
        Self::WedgeArea,
    ];

    /// The criteria `opts` computes: [`Criterion::ALL`], then
    /// [`Criterion::IntegrityMin`] when [`DesignOptions::integrity`] is set.
    pub fn enabled(opts: &DesignOptions) -> Vec<Criterion> {
        let mut v = Self::ALL.to_vec();
        if opts.integrity.is_some() {
            v.push(Self::IntegrityMin);
        }
        v
    }

    /// A short name (file names, tables).
    pub fn name(&self) -> &'static str {
        match self {
            Self::MelnikovMin => "melnikov_min",
            Self::MelnikovArea => "melnikov_area",
            Self::WedgeMin => "wedge_min",
            Self::WedgeArea => "wedge_area",
            Self::IntegrityMin => "integrity_min",
        }
    }

    /// The criterion's value in `s` (None: the wedge has no lowest point).
    pub fn value(&self, s: &DesignScores) -> Option<f64> {
        match self {
            Self::MelnikovMin => Some(s.melnikov_ak_min),
            Self::MelnikovArea => Some(s.melnikov_area),
            Self::WedgeMin => s.wedge_ak0,
            Self::WedgeArea => Some(s.wedge_area),
            Self::IntegrityMin => s.integrity_ak_min,
        }
    }
}

/// The criteria of one design (a1, a2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DesignScores {
    /// a1.
    pub a1: f64,
    /// a2.
    pub a2: f64,
    /// ∫₀¹ R dx.
    pub energy: f64,
    /// Melnikov criterion 1: min Ak_M over [Ω1, Ω2].
    pub melnikov_ak_min: f64,
    /// Ω there.
    pub melnikov_omega: f64,
    /// Melnikov criterion 2: ∫ Ak_M dΩ.
    pub melnikov_area: f64,
    /// The wedge's (HB-7) lowest Ak0 (None: no boundary on the grid).
    pub wedge_ak0: Option<f64>,
    /// Ω there.
    pub wedge_omega: Option<f64>,
    /// ∫ Ak_w dΩ under the wedge (HB-7; gaps skipped).
    pub wedge_area: f64,
    /// The one-harmonic balance's lowest Ak0 (comparison), if asked.
    pub one_harmonic_ak0: Option<f64>,
    /// The one-harmonic balance's wedge area, if asked.
    pub one_harmonic_area: Option<f64>,
    /// Under [`OmegaBand::Breaking`], the Melnikov area's [Ω1, Ω2] and
    /// which ends are breaking-line crossings (None: the given band).
    #[serde(default)]
    pub melnikov_band: Option<Band>,
    /// The same for the wedge's area.
    #[serde(default)]
    pub wedge_band: Option<Band>,
    /// The same for the one-harmonic wedge's area.
    #[serde(default)]
    pub one_harmonic_band: Option<Band>,
    /// The integrity criterion min Ak_I, if asked (None: not asked, or no
    /// cliff below its f_max).
    #[serde(default)]
    pub integrity_ak_min: Option<f64>,
    /// Ω there.
    #[serde(default)]
    pub integrity_omega: Option<f64>,
}

/// What to map and optimise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DesignOptions {
    /// The damping ratio ζ.
    pub zeta: f64,
    /// φ_v (deg) for Ak.
    pub phi_v_deg: f64,
    /// Ω1 (lowest Ω, and criterion 2's lower limit).
    pub omega_min: f64,
    /// Ω2.
    pub omega_max: f64,
    /// Points along Ω per design.
    pub omega_points: usize,
    /// The wedge's method (`hb-7` by default; `hb-N` or `shooting`).
    pub method: String,
    /// Also the one-harmonic balance (`hb`) for comparison.
    pub one_harmonic: bool,
    /// The largest F followed along each response.
    pub f_max: f64,
    /// The bounds of a1.
    pub a1_range: (f64, f64),
    /// The bounds of a2.
    pub a2_range: (f64, f64),
    /// Map points per axis (a1 and a2; along a1 under a fixed energy).
    pub grid: usize,
    /// The constraint.
    pub constraint: Constraint,
    /// Nelder–Mead iterations per optimum.
    pub max_iters: u64,
    /// Criterion 2's [Ω1, Ω2]: the given [Ω_min, Ω_max], or per design
    /// where each curve crosses the breaking-wave line
    /// ([`crate::design_band`]).
    pub omega_band: OmegaBand,
    /// The integrity criterion's settings (None, the default: not computed).
    pub integrity: Option<IntegrityOptions>,
}

impl Default for DesignOptions {
    fn default() -> Self {
        Self {
            zeta: 0.1,
            phi_v_deg: 50.0,
            omega_min: 0.5,
            omega_max: 1.3,
            omega_points: 21,
            method: "hb-7".into(),
            one_harmonic: true,
            f_max: 1.0,
            a1_range: (-2.0, 2.0),
            a2_range: (-2.0, 4.0),
            grid: 21,
            constraint: Constraint::Free,
            max_iters: 25,
            omega_band: OmegaBand::Given,
            integrity: None,
        }
    }
}

fn range(name: &'static str, (lo, hi): (f64, f64)) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo < hi {
        Ok(())
    } else {
        Err(CapsizeError::InvalidParameter {
            name,
            reason: format!("need finite lo < hi, got [{lo}, {hi}]"),
        })
    }
}

impl DesignOptions {
    /// The options of the single-point route ([`capsize_diagram`], as
    /// `capsize loci` builds them).
    pub fn diagram_options(&self) -> DiagramOptions {
        let mut methods = vec![self.method.clone()];
        if self.one_harmonic {
            methods.push("hb".into());
        }
        DiagramOptions {
            omega_min: self.omega_min,
            omega_max: self.omega_max,
            points: self.omega_points,
            methods,
            f_max: self.f_max,
            phi_v_deg: Some(self.phi_v_deg),
            ..DiagramOptions::default()
        }
    }

    /// Checks the bounds, and that the admissible region and the constraint
    /// leave some design inside them.
    pub fn check(&self) -> Result<()> {
        positive("zeta", self.zeta)?;
        range("a1 bounds", self.a1_range)?;
        range("a2 bounds", self.a2_range)?;
        if !(2..=401).contains(&self.grid) {
            return Err(CapsizeError::InvalidParameter {
                name: "grid",
                reason: format!("must be 2..=401, got {}", self.grid),
            });
        }
        let (l1, h1) = self.a1_range;
        let (l2, h2) = self.a2_range;
        // a2_max increases with a1: the box meets the region iff its
        // lowest a2 lies below the edge at its largest a1.
        if l2 >= a2_max(h1) {
            return Err(CapsizeError::InvalidParameter {
                name: "a1, a2 bounds",
                reason: format!(
                    "a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] exclude the whole admissible region (a2 < a2_max(a1) = {} at a1 = {h1})",
                    a2_max(h1)
                ),
            });
        }
        if let Constraint::FixedEnergy { energy } = self.constraint {
            if !energy.is_finite() {
                return Err(CapsizeError::InvalidParameter {
                    name: "energy",
                    reason: format!("must be finite, got {energy}"),
                });
            }
            // The line a2 = 9 + 3a1 − 24E inside the box: an a1 interval.
            let line = |a1: f64| 9.0 + 3.0 * a1 - 24.0 * energy;
            let lo = l1.max((l2 - 9.0 + 24.0 * energy) / 3.0);
            let hi = h1.min((h2 - 9.0 + 24.0 * energy) / 3.0);
            // a2_max − line is concave with its maximum at a1 = −5.
            let feasible = lo <= hi && {
                let a = (-5.0f64).clamp(lo, hi);
                a2_max(a) > line(a)
            };
            if !feasible {
                return Err(CapsizeError::InvalidParameter {
                    name: "energy",
                    reason: format!(
                        "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] has (9 + 3·a1 − a2)/24 = {energy}"
                    ),
                });
            }
        }
        self.diagram_options().omegas()?;
        self.method
            .parse::<capsize_roll::wedge::Method>()
            .map_err(|e| CapsizeError::InvalidParameter {
                name: "method",
                reason: e.to_string(),
            })?;
        positive("f_max", self.f_max)?;
        positive("phi_v", self.phi_v_deg)?;
        if let Some(i) = &self.integrity {
            i.check()?;
        }
        crate::design_ship::check_imo(self)
    }

    /// The design's point from the optimiser's parameters.
    fn point(&self, p: &[f64]) -> (f64, f64) {
        match self.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => (p[0], p[1]),
            Constraint::FixedEnergy { energy } => (p[0], 9.0 + 3.0 * p[0] - 24.0 * energy),
        }
    }

    fn in_bounds(&self, a1: f64, a2: f64) -> bool {
        let (l1, h1) = self.a1_range;
        let (l2, h2) = self.a2_range;
        a1 >= l1
            && a1 <= h1
            && a2 >= l2
            && a2 <= h2
            && match self.constraint {
                Constraint::ImoAreas { gm_m, phi_v_deg } => {
                    crate::design_ship::meets_imo(a1, a2, gm_m, phi_v_deg)
                }
                _ => true,
            }
    }
}

/// The criteria of the design (a1, a2), by the single-point route
/// [`capsize_diagram`].
pub fn design_scores(a1: f64, a2: f64, opts: &DesignOptions) -> Result<DesignScores> {
    let model = design_model(a1, a2, opts.zeta)?;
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
    if opts.omega_band == OmegaBand::Breaking {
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
fn breaking_melnikov(model: &Model, d: &CapsizeDiagram) -> Result<(Band, f64)> {
    let mel = capsize_roll::melnikov::Melnikov::new(model)?;
    melnikov_band(&mel, &d.omegas, d.phi_v_deg.to_radians())
}

/// Wedge `k`'s area over its breaking band ([`wedge_band`]); the given
/// band and area without two boundary points.
fn breaking_wedge(d: &CapsizeDiagram, k: usize) -> (Band, f64) {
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
fn integrity_of(
    model: &Model,
    melnikov_omega: f64,
    opts: &DesignOptions,
    io: &IntegrityOptions,
) -> Result<(Option<f64>, Option<f64>)> {
    let grid = opts.diagram_options().omegas()?;
    let omegas = criterion_omegas(io, melnikov_omega, &grid);
    let c = integrity_criterion(model, &omegas, opts.phi_v_deg.to_radians(), io)?;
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
    let mut map = DesignMap::unscored(opts)?;
    let all: Vec<usize> = (0..map.points.len()).collect();
    map.scores = map.score(&all)?;
    Ok(map)
}

impl DesignMap {
    /// The map of `opts` (checked) with its designs laid out and none
    /// scored yet: a1s along the columns; under (c) the a2s of the rows and
    /// the points row-major from the lowest a2, under (a) one point per a1
    /// on the line a2 = 9 + 3a1 − 24E.
    pub fn unscored(opts: &DesignOptions) -> Result<Self> {
        opts.check()?;
        let a1s = axis(opts.a1_range, opts.grid);
        let (a2s, points): (Vec<f64>, Vec<(f64, f64)>) = match opts.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => {
                let a2s = axis(opts.a2_range, opts.grid);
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
    pub fn best(&self, c: Criterion) -> Option<(usize, f64)> {
        self.scores
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.as_ref().and_then(|s| c.value(s)).map(|v| (i, v)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)))
    }
}

/// The cost −criterion, penalised out of bounds and where inadmissible.
struct Objective<'a> {
    opts: &'a DesignOptions,
    criterion: Criterion,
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
        let model = design_model(a1, a2, self.opts.zeta).ok()?;
        let mut dopts = self.opts.diagram_options();
        dopts.methods.truncate(match self.criterion {
            Criterion::MelnikovMin | Criterion::MelnikovArea | Criterion::IntegrityMin => 0,
            Criterion::WedgeMin | Criterion::WedgeArea => 1,
        });
        let d = capsize_diagram(&model, &dopts).ok()?;
        let breaking = self.opts.omega_band == OmegaBand::Breaking;
        match self.criterion {
            Criterion::MelnikovMin => d.melnikov.map(|m| m.criterion1.ak_min),
            Criterion::MelnikovArea if breaking => d
                .melnikov
                .as_ref()
                .and_then(|_| breaking_melnikov(&model, &d).ok().map(|b| b.1)),
            Criterion::MelnikovArea => d.melnikov.map(|m| m.criterion2_area_ak),
            Criterion::WedgeMin => d.wedges[0].lowest_point.map(|l| l.ak0),
            Criterion::WedgeArea if breaking => Some(breaking_wedge(&d, 0).1),
            Criterion::WedgeArea => Some(d.wedges[0].area_ak),
            Criterion::IntegrityMin => {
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
    pub criterion: Criterion,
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
    let h1 = (opts.a1_range.1 - opts.a1_range.0) / (opts.grid - 1) as f64;
    let h2 = (opts.a2_range.1 - opts.a2_range.0) / (opts.grid - 1) as f64;
    let mut out = Vec::new();
    for (name, v, (lo, hi), h) in [("a1", a1, opts.a1_range, h1), ("a2", a2, opts.a2_range, h2)] {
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
    out.extend(crate::design_ship::imo_edge(opts, (a1, a2)));
    (!out.is_empty()).then(|| out.join(", "))
}

/// The optimum of `c`: the best map point refined by bounded Nelder–Mead,
/// then checked on a finer local grid (None: no map point has a value).
pub fn optimise(map: &DesignMap, c: Criterion) -> Result<Option<Optimum>> {
    let opts = &map.options;
    let Some((i, map_value)) = map.best(c) else {
        return Ok(None);
    };
    let map_point = map.points[i];
    let obj = Objective { opts, criterion: c };
    let h1 = (opts.a1_range.1 - opts.a1_range.0) / (opts.grid - 1) as f64;
    let h2 = (opts.a2_range.1 - opts.a2_range.0) / (opts.grid - 1) as f64;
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
        .configure(|s| s.max_iters(opts.max_iters))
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

/// The map and every criterion's optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// The map.
    pub map: DesignMap,
    /// The optimum of each criterion (in [`Criterion::enabled`] order; None
    /// where no design has a value).
    pub optima: Vec<Option<Optimum>>,
}

/// Maps the criteria over the designs of `opts` and finds each optimum.
pub fn design(opts: &DesignOptions) -> Result<Design> {
    let map = design_map(opts)?;
    let optima = Criterion::enabled(opts)
        .into_iter()
        .map(|c| optimise(&map, c))
        .collect::<Result<Vec<_>>>()?;
    Ok(Design { map, optima })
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
        let steps = o.grid.saturating_sub(1).max(1) as f64;
        let h1 = (o.a1_range.1 - o.a1_range.0) / steps;
        match o.constraint {
            Constraint::Free | Constraint::ImoAreas { .. } => {
                h1.hypot((o.a2_range.1 - o.a2_range.0) / steps)
            }
            // Along the line a2 = 9 + 3a1 − 24E a step h1 in a1 moves 3h1 in a2.
            Constraint::FixedEnergy { .. } => h1 * 10f64.sqrt(),
        }
    }

    /// The report in markdown: the optima, how each scores on the others,
    /// how far apart they are, and the answer to [SCT] section 5.
    pub fn report(&self, command: &str) -> String {
        let o = &self.map.options;
        let all = Criterion::enabled(o);
        let nc = all.len();
        let fmt = |v: Option<f64>| v.map_or("–".to_string(), |v| format!("{v:.5}"));
        let mut s = String::new();
        s.push_str("# Designing against capsize: the four criteria of [SCT] over (a1, a2)\n\n");
        s.push_str(&format!("Command: `{command}`\n\n"));
        s.push_str(&format!("Constraint: {}.\n\n", self.map.constraint));
        s.push_str(&format!(
            "R(x) = x + a1·x³ − a2·x⁵ + (−1 − a1 + a2)·x⁷ with a1 in [{}, {}], a2 in [{}, {}]; ζ = {}, φ_v = {}°, Ω in [{}, {}] ({} points), wedge by {} (f_max = {}); map {} points per axis, {} admissible designs scored of {}. Every criterion is a wave slope Ak (larger is safer), maximised.\n\n",
            o.a1_range.0, o.a1_range.1, o.a2_range.0, o.a2_range.1, o.zeta, o.phi_v_deg,
            o.omega_min, o.omega_max, o.omega_points, o.method, o.f_max, o.grid,
            self.map.scores.iter().flatten().count(), self.map.points.len()
        ));
        if o.omega_band == OmegaBand::Breaking {
            s.push_str("The area criteria integrate, per design and per curve, over [Ω1, Ω2] where the curve crosses the breaking-wave line Ak = π/7 (H/λ = 1/7, r = 1) nearest its lowest point; a side with no crossing in the given range keeps the given limit (the scores' bands say which).\n\n");
        }
        if let Some(io) = &o.integrity {
            s.push_str(&format!(
                "integrity_min: min over Ω ({}) of Ak_I = F_I·φ_v/Ω², F_I where the GIM of a {}² basin (x in [{}, {}], ẋ in [{}, {}], {} cycles, {} steps a cycle) falls through {}: bracketed from the Melnikov threshold by factors {}, bisected {} times, interpolated.\n\n",
                match &io.omegas {
                    crate::design_integrity::IntegrityOmegas::MelnikovMin => "at the design's Melnikov-minimum Ω only".to_string(),
                    crate::design_integrity::IntegrityOmegas::Grid => "every Ω of the grid".to_string(),
                    crate::design_integrity::IntegrityOmegas::List(w) => format!("Ω = {w:?}"),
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
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_is_the_integral_of_r() {
        // Simpson on 2000 intervals (exact for a degree-7 polynomial up to
        // the O(h⁴) error, ~1e-14 here).
        for (a1, a2) in [(1.5, 1.0), (-1.0, 0.0), (0.3, -0.7)] {
            let p = Polynomial::seventh_order(a1, a2);
            let n = 2000;
            let h = 1.0 / n as f64;
            let s: f64 = (0..=n)
                .map(|i| {
                    let w = if i == 0 || i == n {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    w * p.eval(i as f64 * h)
                })
                .sum::<f64>()
                * h
                / 3.0;
            assert!((s - energy_to_vanishing(a1, a2)).abs() < 1e-12, "{s}");
        }
    }
}
