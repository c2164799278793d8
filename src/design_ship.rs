//! Designing against capsize at a ship's scale (issue #14, with
//! [`crate::design`]): constraint (b), the IS Code 2.2 criteria met at a
//! fixed GM and φ_v; slices of the optima in ζ and φ_v; and a family of real
//! hulls placed on the (a1, a2) maps through the GZ fit.
//!
//! # Constraint (b)
//!
//! With x = φ/φ_v and R(x) = GZ(φ_v·x)/(GM·φ_v), the seventh-order design's
//! curve in metres is GZ(φ) = GM·φ_v·R(φ/φ_v) (φ_v in rad), so GZ'(0) = GM.
//! Its area to φ is
//!
//! ```text
//! A(φ) = GM·φ_v²·E(φ/φ_v),
//! E(x) = x²/2 − x⁸/8 + a1·(x⁴/4 − x⁸/8) + a2·(x⁸/8 − x⁶/6),
//! ```
//!
//! linear in (a1, a2). The IS Code 2.2 conditions become, with
//! x30 = 30°/φ_v, x40 = 40°/φ_v:
//!
//! - A(30°) ≥ 0.055 m·rad, A(40°) ≥ 0.090 m·rad, A(40°) − A(30°) ≥ 0.030
//!   m·rad: three half-planes in (a1, a2) (the a1 coefficient is > 0 and
//!   the a2 one < 0 for 0 < x < 1, so each is a2 ≤ a line rising in a1);
//! - GM·φ_v·max R over [x30, 1] ≥ 0.20 m and the angle of max R over
//!   [0, 1] ≥ 25°/φ_v;
//! - GM ≥ 0.15 m.
//!
//! The curve is the model's from 0 to φ_v (R is the capsize model only
//! there), so φ_v < 40° leaves the 0–40° areas unreached and fails. The
//! criteria are judged by the one implementation,
//! [`capsize_hydro::criteria::imo_general`], on GZ sampled from the
//! polynomial every ≤ [`IMO_STEP_DEG`]°. The constraint fixes GM and φ_v;
//! ζ (which includes GM in the scaling of [SCT], 2ζ = b/√(W·GM·I)) is the
//! options' ζ, as given.
//!
//! # Slices
//!
//! Every criterion is a wave slope Ak = F·φ_v/Ω², with the scaled forcing F
//! independent of φ_v: at fixed (a1, a2, ζ) each criterion is proportional
//! to φ_v, so under (a) and (c) the optima do not move with φ_v (only their
//! values scale), and under (b) they move only as the feasible region does.
//! The Melnikov threshold F is proportional to ζ [SCT eq. 10], so the Melnikov
//! optima do not move with ζ either; the wedge's do.

use crate::design::{
    Constraint, Criterion, Design, DesignOptions, DesignScores, Optimum, a2_max, admissible,
    design, design_scores,
};
use crate::diagram::capsize_diagram;
use crate::error::{CapsizeError, Result, positive};
use crate::fit::fit_restoring;
use crate::ship::{Ship, ShipLoading};
use capsize_hydro::criteria::{Criterion as ImoCriterion, imo_general};
use capsize_hydro::{Axis, Hull, Waterplane};
use capsize_roll::Model;
use capsize_roll::model::{Damping, Forcing, Polynomial, Restoring};
use serde::{Deserialize, Serialize};

/// The largest heel step (deg) at which a design's GZ is sampled for the
/// IS Code criteria.
pub const IMO_STEP_DEG: f64 = 0.25;

/// The design's GZ curve at a ship's scale: heels (deg) from 0 to φ_v every
/// ≤ [`IMO_STEP_DEG`] and GZ = GM·φ_v·R(φ/φ_v) (m).
pub fn design_gz(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> (Vec<f64>, Vec<f64>) {
    let n = ((phi_v_deg / IMO_STEP_DEG).ceil() as usize).max(2);
    let p = Polynomial::seventh_order(a1, a2);
    let scale = gm_m * phi_v_deg.to_radians();
    (0..=n)
        .map(|i| {
            let x = i as f64 / n as f64;
            (phi_v_deg * x, scale * p.eval(x))
        })
        .unzip()
}

fn check_scale(gm_m: f64, phi_v_deg: f64) -> Result<()> {
    positive("GM (m)", gm_m)?;
    if !(phi_v_deg.is_finite() && phi_v_deg > 0.0 && phi_v_deg <= 180.0) {
        return Err(CapsizeError::InvalidParameter {
            name: "phi_v",
            reason: format!("φ_v must be in (0, 180] deg, got {phi_v_deg}"),
        });
    }
    Ok(())
}

/// The IS Code 2.2 criteria of the design (a1, a2) at GM (m) and φ_v (deg),
/// by [`imo_general`] on [`design_gz`] (no downflooding angle).
pub fn imo_criteria(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> Result<Vec<ImoCriterion>> {
    check_scale(gm_m, phi_v_deg)?;
    if !(a1.is_finite() && a2.is_finite()) {
        return Err(CapsizeError::InvalidParameter {
            name: "restoring curve (a1, a2)",
            reason: "a1 and a2 must be finite".into(),
        });
    }
    let (heels, gz) = design_gz(a1, a2, gm_m, phi_v_deg);
    Ok(imo_general(&heels, &gz, gm_m, None)?)
}

/// Whether the design (a1, a2) meets every IS Code 2.2 criterion at GM and
/// φ_v (false on bad input).
pub fn meets_imo(a1: f64, a2: f64, gm_m: f64, phi_v_deg: f64) -> bool {
    imo_criteria(a1, a2, gm_m, phi_v_deg).is_ok_and(|c| c.iter().all(|c| c.pass))
}

/// Constraint (b) in words.
pub fn describe_imo(gm_m: f64, phi_v_deg: f64) -> String {
    format!(
        "(b) fixed GM = {gm_m} m and φ_v = {phi_v_deg}°, with the IS Code 2.2 criteria met on GZ(φ) = GM·φ_v·R(φ/φ_v) from 0 to φ_v (areas 0–30° ≥ 0.055, 0–40° ≥ 0.090, 30–40° ≥ 0.030 m·rad; GZ ≥ 0.20 m at ≥ 30°; GZ_max at ≥ 25°; GM0 ≥ 0.15 m); ζ as given"
    )
}

/// The number of points per axis on which [`check_imo`] looks for a
/// feasible design (at least the map's).
pub const IMO_CHECK_GRID: usize = 101;

/// Checks constraint (b) of `opts`: GM and φ_v valid, φ_v the options' own,
/// and some admissible design on an [`IMO_CHECK_GRID`]² (or the map's, if
/// finer) grid of the bounds meeting IS Code 2.2; otherwise an error naming
/// the criteria that fail at the design closest to passing (the largest
/// least relative margin).
pub fn check_imo(opts: &DesignOptions) -> Result<()> {
    let Constraint::ImoAreas { gm_m, phi_v_deg } = opts.constraint else {
        return Ok(());
    };
    check_scale(gm_m, phi_v_deg)?;
    if phi_v_deg != opts.phi_v_deg {
        return Err(CapsizeError::InvalidParameter {
            name: "phi_v",
            reason: format!(
                "constraint (b) fixes φ_v = {phi_v_deg}° but the options' φ_v is {}°: give one",
                opts.phi_v_deg
            ),
        });
    }
    let n = IMO_CHECK_GRID.max(opts.grid);
    let ax = |(lo, hi): (f64, f64), i: usize| lo + (hi - lo) * i as f64 / (n - 1) as f64;
    // The design closest to passing: the largest worst relative margin.
    let mut best: Option<(f64, f64, f64, String)> = None;
    for j in 0..n {
        for i in 0..n {
            let (a1, a2) = (ax(opts.a1_range, i), ax(opts.a2_range, j));
            if admissible(a1, a2).is_err() {
                continue;
            }
            let c = imo_criteria(a1, a2, gm_m, phi_v_deg)?;
            if c.iter().all(|c| c.pass) {
                return Ok(());
            }
            let worst = c
                .iter()
                .map(|c| c.margin.map_or(f64::NEG_INFINITY, |m| m / c.required))
                .fold(f64::INFINITY, f64::min);
            let failing: Vec<String> = c
                .iter()
                .filter(|c| !c.pass)
                .map(|c| match c.actual {
                    Some(a) => format!("{} = {a:.4} {} < {}", c.name, c.unit, c.required),
                    None => format!("{} not reached (the curve ends at φ_v)", c.name),
                })
                .collect();
            let name = failing.join("; ");
            if best.as_ref().is_none_or(|b| worst > b.2) {
                best = Some((a1, a2, worst, name));
            }
        }
    }
    let (l1, h1) = opts.a1_range;
    let (l2, h2) = opts.a2_range;
    Err(CapsizeError::InvalidParameter {
        name: "constraint (b)",
        reason: match best {
            Some((a1, a2, _, why)) => format!(
                "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] meets IS Code 2.2 at GM = {gm_m} m, φ_v = {phi_v_deg}° (searched a {n}×{n} grid); the closest, ({a1:.4}, {a2:.4}), fails {why}"
            ),
            None => format!(
                "no admissible curve with a1 in [{l1}, {h1}], a2 in [{l2}, {h2}] at all (searched a {n}×{n} grid)"
            ),
        },
    })
}

/// Under constraint (b), the IS Code criteria that fail half a map cell
/// away from `(a1, a2)` along a1 or a2 (the optimum lies on the boundary of
/// the feasible region), in words; None otherwise.
pub fn imo_edge(opts: &DesignOptions, (a1, a2): (f64, f64)) -> Option<String> {
    let Constraint::ImoAreas { gm_m, phi_v_deg } = opts.constraint else {
        return None;
    };
    let h1 = 0.5 * (opts.a1_range.1 - opts.a1_range.0) / (opts.grid - 1) as f64;
    let h2 = 0.5 * (opts.a2_range.1 - opts.a2_range.0) / (opts.grid - 1) as f64;
    let mut names: Vec<String> = Vec::new();
    for (d1, d2) in [(h1, 0.0), (-h1, 0.0), (0.0, h2), (0.0, -h2)] {
        let Ok(c) = imo_criteria(a1 + d1, a2 + d2, gm_m, phi_v_deg) else {
            continue;
        };
        for c in c.iter().filter(|c| !c.pass) {
            if !names.contains(&c.name) {
                names.push(c.name.clone());
            }
        }
    }
    (!names.is_empty()).then(|| {
        format!(
            "the IS Code 2.2 boundary ({} fails half a cell away)",
            names.join("; ")
        )
    })
}

/// The map's designs that meet the constraint (true for all under (a) and
/// (c)), in the order of `points`.
pub fn feasible(opts: &DesignOptions, points: &[(f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(a1, a2)| match opts.constraint {
            Constraint::ImoAreas { gm_m, phi_v_deg } => meets_imo(a1, a2, gm_m, phi_v_deg),
            _ => true,
        })
        .collect()
}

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
    at.grid = grid;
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
    let zs = sorted_with(zetas, base.zeta);
    let ps = sorted_with(phi_vs_deg, base.phi_v_deg);
    let mut base_slice: Option<Slice> = None;
    let mut slices = Vec::new();
    for &z in &zs {
        let mut o = at.clone();
        o.zeta = z;
        let s = run(o, SliceParameter::Zeta, z)?;
        if z == base.zeta {
            base_slice = Some(s.clone());
        }
        slices.push(s);
    }
    for &p in &ps {
        if p == base.phi_v_deg
            && let Some(b) = &base_slice
        {
            let mut s = b.clone();
            s.parameter = SliceParameter::PhiV;
            s.value = p;
            slices.push(s);
            continue;
        }
        let mut o = at.clone();
        o.phi_v_deg = p;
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
            for c in Criterion::ALL {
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
            for (k, c) in Criterion::ALL.iter().enumerate() {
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

/// The family of Wigley hulls y = ±(B/2)(1 − ξ²)(1 − ζ²) floating at draught
/// T, at each depth D and KG.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HullFamilyOptions {
    /// Length L (m).
    pub length_m: f64,
    /// Beam B (m).
    pub beam_m: f64,
    /// Draught T (m): the displacement is the hull's at T, upright.
    pub draught_m: f64,
    /// Depths D (m).
    pub depths_m: Vec<f64>,
    /// KGs (m).
    pub kgs_m: Vec<f64>,
    /// Panels along the length.
    pub nx: usize,
    /// Panel rows below the waterline.
    pub nz_below: usize,
    /// Panel rows above it.
    pub nz_above: usize,
    /// Also the criteria on each hull's own tabulated curve (slower).
    pub tabulated: bool,
}

impl Default for HullFamilyOptions {
    fn default() -> Self {
        Self {
            length_m: 100.0,
            beam_m: 10.0,
            draught_m: 6.25,
            depths_m: vec![7.5, 8.0],
            kgs_m: vec![4.8, 4.9, 5.0],
            nx: 40,
            nz_below: 8,
            nz_above: 4,
            tabulated: true,
        }
    }
}

/// The criteria on a hull's own tabulated restoring curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TabulatedScores {
    /// min Ak_M over [Ω1, Ω2].
    pub melnikov_ak_min: f64,
    /// ∫ Ak_M dΩ.
    pub melnikov_area: f64,
    /// The wedge's lowest Ak0.
    pub wedge_ak0: Option<f64>,
    /// ∫ Ak_w dΩ.
    pub wedge_area: f64,
}

impl TabulatedScores {
    /// The value of criterion `c`.
    pub fn value(&self, c: Criterion) -> Option<f64> {
        match c {
            Criterion::MelnikovMin => Some(self.melnikov_ak_min),
            Criterion::MelnikovArea => Some(self.melnikov_area),
            Criterion::WedgeMin => self.wedge_ak0,
            Criterion::WedgeArea => Some(self.wedge_area),
            // Not computed on the hull's own curve.
            Criterion::IntegrityMin => None,
        }
    }
}

/// One hull of the family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FamilyMember {
    /// The hull's spec.
    pub hull: String,
    /// Depth D (m).
    pub depth_m: f64,
    /// KG (m).
    pub kg_m: f64,
    /// Displacement volume ∇ (m³).
    pub volume_m3: f64,
    /// GM_T upright (m).
    pub gm_m: f64,
    /// φ_v (deg).
    pub phi_v_deg: f64,
    /// The seventh-order fit's a1.
    pub a1: f64,
    /// Its a2.
    pub a2: f64,
    /// The fit's rms residual in R.
    pub fit_rms: f64,
    /// Why the fitted (a1, a2) is not a capsize model, if it is not.
    pub inadmissible: Option<String>,
    /// Whether the hull's own GZ (0–180°) meets IS Code 2.2.
    pub imo_pass_hull: bool,
    /// Whether the fitted curve at the hull's GM and φ_v meets it.
    pub imo_pass_fit: bool,
    /// The criteria on the fitted (a1, a2) at the hull's φ_v (ζ the
    /// options').
    pub fitted: Option<DesignScores>,
    /// The criteria on the fitted (a1, a2) at the map's φ_v, to compare with
    /// the map's optima.
    pub on_map: Option<DesignScores>,
    /// The criteria on the hull's own tabulated curve at its φ_v, if asked.
    pub tabulated: Option<TabulatedScores>,
    /// Why a score is missing, if one is.
    pub note: Option<String>,
}

/// The hull family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HullFamily {
    /// The family's options.
    pub options: HullFamilyOptions,
    /// The hulls, by depth then KG.
    pub members: Vec<FamilyMember>,
}

/// The criteria on a tabulated restoring curve, by the single-point route
/// [`capsize_diagram`] with the options of `opts` (φ_v the curve's).
pub fn tabulated_scores(
    curve: &capsize_roll::TabulatedGz,
    opts: &DesignOptions,
) -> Result<TabulatedScores> {
    let model = Model::new(
        Restoring::Tabulated(curve.clone()),
        Damping::from_ratio(opts.zeta, 0.0, 0.0),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )?;
    let mut d = opts.diagram_options();
    d.methods.truncate(1);
    d.phi_v_deg = Some(curve.phi_v.to_degrees());
    let r = capsize_diagram(&model, &d)?;
    let m = r.melnikov.ok_or_else(|| CapsizeError::InvalidParameter {
        name: "restoring curve",
        reason: "no separatrix found on the tabulated curve".into(),
    })?;
    let w = &r.wedges[0];
    Ok(TabulatedScores {
        melnikov_ak_min: m.criterion1.ak_min,
        melnikov_area: m.criterion2_area_ak,
        wedge_ak0: w.lowest_point.map(|l| l.ak0),
        wedge_area: w.area_ak,
    })
}

/// The hull family of `fam`, each hull's restoring curve about the fixed
/// trim axis ([`Ship::restoring`]), its seventh-order fit, and the criteria
/// with the options `opts` (ζ, Ω range, method) on the fit and, if asked,
/// on the hull's own curve. A hull whose loading is not upright and stable,
/// or whose curve does not vanish, is an error naming it.
pub fn hull_family(opts: &DesignOptions, fam: &HullFamilyOptions) -> Result<HullFamily> {
    opts.check()?;
    if fam.depths_m.is_empty() || fam.kgs_m.is_empty() {
        return Err(CapsizeError::InvalidParameter {
            name: "hull family",
            reason: "give at least one depth and one KG".into(),
        });
    }
    let mut members = Vec::new();
    for &depth in &fam.depths_m {
        let spec = format!(
            "wigley:L={},B={},T={},D={depth},nx={},nz_below={},nz_above={}",
            fam.length_m, fam.beam_m, fam.draught_m, fam.nx, fam.nz_below, fam.nz_above
        );
        let hull = Hull::from_spec_or_path(&spec)?;
        let volume = hull
            .hydrostatics(
                &Waterplane::from_draft_heel_trim(fam.draught_m, 0.0, 0.0)?,
                capsize_hydro::RHO_SEA,
                None,
            )?
            .volume_m3;
        for &kg in &fam.kgs_m {
            let ctx = |e: CapsizeError| CapsizeError::InvalidParameter {
                name: "hull family",
                reason: format!("{spec} at KG = {kg} m: {e}"),
            };
            let ship = Ship::new(
                hull.clone(),
                spec.clone(),
                capsize_hydro::RHO_SEA,
                ShipLoading {
                    mass_t: None,
                    volume_m3: Some(volume),
                    kg_m: kg,
                    lcg_m: 0.0,
                    tcg_m: 0.0,
                },
            )
            .map_err(ctx)?;
            let r = ship.restoring(Axis::Fixed).map_err(ctx)?;
            let fit = fit_restoring(&r.curve, None).map_err(ctx)?;
            let (a1, a2) = (fit.seventh.a1, fit.seventh.a2);
            let phi_v = r.phi_v_deg();
            let imo_hull = imo_general(&r.table.heel_deg, &r.table.gz_m, r.gm_m, None)
                .map(|c| c.iter().all(|c| c.pass))
                .unwrap_or(false);
            let inadmissible = admissible(a1, a2).err().map(|e| e.reason);
            let mut at_hull = opts.clone();
            at_hull.phi_v_deg = phi_v;
            let mut note = Vec::new();
            let (fitted, on_map) = if inadmissible.is_none() {
                let f = design_scores(a1, a2, &at_hull);
                let m = design_scores(a1, a2, opts);
                if let Err(e) = &f {
                    note.push(format!("fit: {e}"));
                }
                (f.ok(), m.ok())
            } else {
                (None, None)
            };
            let tabulated = if fam.tabulated {
                match tabulated_scores(&r.curve, &at_hull) {
                    Ok(t) => Some(t),
                    Err(e) => {
                        note.push(format!("tabulated: {e}"));
                        None
                    }
                }
            } else {
                None
            };
            members.push(FamilyMember {
                hull: spec.clone(),
                depth_m: depth,
                kg_m: kg,
                volume_m3: volume,
                gm_m: r.gm_m,
                phi_v_deg: phi_v,
                a1,
                a2,
                fit_rms: fit.seventh.rms_residual,
                inadmissible,
                imo_pass_hull: imo_hull,
                imo_pass_fit: meets_imo(a1, a2, r.gm_m, phi_v),
                fitted,
                on_map,
                tabulated,
                note: (!note.is_empty()).then(|| note.join("; ")),
            });
        }
    }
    Ok(HullFamily {
        options: fam.clone(),
        members,
    })
}

impl HullFamily {
    /// The report's section: each hull's GM, φ_v, fit and criteria (fit and
    /// own curve, with the fit's error), and where it lies relative to each
    /// optimum of `d` (distance in (a1, a2) and the fraction of the
    /// optimum's value, both at the map's φ_v and ζ).
    pub fn report(&self, d: &Design) -> String {
        let f = |v: Option<f64>| v.map_or("–".to_string(), |v| format!("{v:.5}"));
        let o = &self.options;
        let mut s = format!(
            "## A family of real hulls through the GZ fit\n\nWigley hulls L = {} m, B = {} m at draught T = {} m (mesh nx = {}, nz = {} + {}), depths D = {:?} m, KG = {:?} m; GZ every degree 0–180° at fixed trim, R(x) = GZ(φ_v·x)/(GM·φ_v) fitted on 0 ≤ x ≤ 1 to the seventh-order family; the criteria at ζ = {} (the same for every hull: [SCT]'s ζ includes GM, which this family does not rescale) and each hull's own φ_v.\n\n",
            o.length_m,
            o.beam_m,
            o.draught_m,
            o.nx,
            o.nz_below,
            o.nz_above,
            o.depths_m,
            o.kgs_m,
            d.map.options.zeta
        );
        s.push_str("| D (m) | KG (m) | GM (m) | φ_v (°) | a1 | a2 | fit rms | admissible | IS 2.2 hull / fit | melnikov_min fit / hull | melnikov_area fit / hull | wedge_min fit / hull | wedge_area fit / hull |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for m in &self.members {
            s.push_str(&format!(
                "| {} | {} | {:.4} | {:.2} | {:.4} | {:.4} | {:.2e} | {} | {} / {} |",
                m.depth_m,
                m.kg_m,
                m.gm_m,
                m.phi_v_deg,
                m.a1,
                m.a2,
                m.fit_rms,
                if m.inadmissible.is_none() {
                    "yes"
                } else {
                    "no"
                },
                if m.imo_pass_hull { "pass" } else { "fail" },
                if m.imo_pass_fit { "pass" } else { "fail" },
            ));
            for c in Criterion::ALL {
                let fit = m.fitted.as_ref().and_then(|x| c.value(x));
                let tab = m.tabulated.as_ref().and_then(|x| x.value(c));
                let err = match (fit, tab) {
                    (Some(a), Some(b)) if b != 0.0 => format!(" ({:+.1}%)", 100.0 * (a - b) / b),
                    _ => String::new(),
                };
                s.push_str(&format!(" {} / {}{} |", f(fit), f(tab), err));
            }
            s.push('\n');
        }
        s.push_str("\nIn brackets: the fit's error on the criterion, (fit − hull)/hull.\n\n### Where the hulls lie relative to the optima\n\nAt the map's φ_v and ζ: the distance in (a1, a2) from each criterion's optimum, and the hull's value as a fraction of the optimum's.\n\n| D (m) | KG (m) | (a1, a2) |");
        for c in Criterion::ALL {
            s.push_str(&format!(" {} distance | fraction |", c.name()));
        }
        s.push_str("\n|---|---|---|");
        s.push_str(&"---|---|".repeat(4));
        s.push('\n');
        for m in &self.members {
            s.push_str(&format!(
                "| {} | {} | ({:.4}, {:.4}) |",
                m.depth_m, m.kg_m, m.a1, m.a2
            ));
            for (k, c) in Criterion::ALL.iter().enumerate() {
                match &d.optima[k] {
                    Some(op) => {
                        let dist = (m.a1 - op.point.0).hypot(m.a2 - op.point.1);
                        let frac = m
                            .on_map
                            .as_ref()
                            .and_then(|x| c.value(x))
                            .map_or("–".into(), |v| format!("{:.0}%", 100.0 * v / op.value));
                        s.push_str(&format!(" {dist:.4} | {frac} |"));
                    }
                    None => s.push_str(" – | – |"),
                }
            }
            s.push('\n');
        }
        let edge_note: Vec<String> = self
            .members
            .iter()
            .filter(|m| m.a2 >= a2_max(m.a1) || m.inadmissible.is_some())
            .map(|m| {
                format!(
                    "- D = {} m, KG = {} m: {}\n",
                    m.depth_m,
                    m.kg_m,
                    m.inadmissible.clone().unwrap_or_default()
                )
            })
            .collect();
        if !edge_note.is_empty() {
            s.push_str("\nNot capsize models as fitted:\n\n");
            s.push_str(&edge_note.concat());
        }
        for m in self.members.iter().filter(|m| m.note.is_some()) {
            s.push_str(&format!(
                "- D = {} m, KG = {} m: {}\n",
                m.depth_m,
                m.kg_m,
                m.note.clone().unwrap_or_default()
            ));
        }
        s.push('\n');
        s
    }
}
