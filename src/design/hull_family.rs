//! A family of real hulls placed on the (a1, a2) maps through the GZ fit.

use super::family::{a2_max, admissible};
use super::imo::meets_imo;
use super::map::design_scores;
use super::options::{DesignCriterion, DesignOptions, DesignScores};
use super::study::Design;
use crate::diagram::capsize_diagram;
use crate::error::{CapsizeError, Result};
use crate::fit::fit_restoring;
use crate::ship::{Ship, ShipLoading};
use capsize_hydro::criteria::imo_general;
use capsize_hydro::{Axis, Hull, Waterplane};
use capsize_roll::Model;
use capsize_roll::model::{Damping, Forcing, Restoring};
use serde::{Deserialize, Serialize};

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
    pub fn value(&self, c: DesignCriterion) -> Option<f64> {
        match c {
            DesignCriterion::MelnikovMin => Some(self.melnikov_ak_min),
            DesignCriterion::MelnikovArea => Some(self.melnikov_area),
            DesignCriterion::WedgeMin => self.wedge_ak0,
            DesignCriterion::WedgeArea => Some(self.wedge_area),
            // Not computed on the hull's own curve.
            DesignCriterion::IntegrityMin => None,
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
        Damping::from_ratio(opts.map.zeta, 0.0, 0.0),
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
            at_hull.map.phi_v_deg = phi_v;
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
            d.map.options.map.zeta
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
            for c in DesignCriterion::ALL {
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
        for c in DesignCriterion::ALL {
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
            for (k, c) in DesignCriterion::ALL.iter().enumerate() {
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
