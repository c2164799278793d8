//! Excessive acceleration (MSC.1/Circ.1627, 2.3): the lateral acceleration
//! at the crew and passenger locations (`[sgisc] crew_locations`) of a ship
//! rolling in beam seas at zero speed.
//!
//! - **Level 1**, at each location: a = φ·k_L·(g + 4π²·h_r/T_φ²) ≤ R_EA1 =
//!   4.64 m/s², with the roll amplitude φ = 4.43·r·s/√δ_φ (rad), r = 0.73 +
//!   0.6·OG/d (the IS Code's, OG = KG − d), s the dead ship condition's
//!   steepness at T_φ ([`super::dead_ship::S_TABLE`]), δ_φ = 0.085, k_L the
//!   factor of the location's station ([`k_l`]) and h_r its height above
//!   the assumed roll axis, midway between the waterline and G.
//! - **Level 2**, at each location: over every cell of the scatter table,
//!   σ_a² = ∫ k_L²·(g + h_r·ω²)²·S_φφ(ω) dω from the linear roll response
//!   to the effective wave slope ([`super::roll_spectrum`], Ikeda's
//!   damping, no wind), C_S = exp(−R_EA2'²/(2σ_a²)) with R_EA2' = 9.81 m/s²
//!   (the probability that a Rayleigh-distributed amplitude exceeds it), and
//!   C = Σ W·C_S ≤ R_EA2 = 0.00039.
//!
//! The mode applies to the locations higher than 0.7·B above the
//! waterline; a ship with none is not assessed (the reason says it does not
//! apply). The index of each level is the worst location's.
//!
//! **Sources.** Every formula and constant here is as recalled of the
//! Circular (2.3.2 and 2.3.3), none checked against its text; each is
//! labelled in [`LevelResult::unverified`]. The sum (g + h_r·ω²) adds the
//! gravity and tangential parts in phase, as Level 1's formula does: a
//! linear derivation in ship axes gives −(g·φ + h_r·φ̈) = −(g − h_r·ω²)·φ,
//! the two in antiphase, so the sum used is an upper bound of it.

use super::roll_spectrum::{self, Grid};
use super::{Context, FailureMode, G, Intermediate, Level, LevelResult, ModeResult, Sense};
use crate::error::Result;
use capsize_hydro::weather::interpolate;
use rayon::prelude::*;
use std::f64::consts::PI;

/// R_EA1 (m/s²).
pub const R_EA1: f64 = 4.64;
/// R_EA2' (m/s²): the acceleration whose exceedance Level 2 counts.
pub const R_EA2_LEVEL: f64 = 9.81;
/// R_EA2, the standard of Level 2.
pub const R_EA2: f64 = 0.00039;
/// δ_φ, the relative roll damping of Level 1.
pub const DELTA_PHI: f64 = 0.085;
/// The applicability: locations higher above the waterline than this
/// fraction of B.
pub const HEIGHT_FRACTION_OF_B: f64 = 0.7;

const L1_INDEX: &str = "a_max (m/s²)";
const L2_INDEX: &str = "C_max";

/// k_L of a station x measured forward from the aft perpendicular, on a
/// ship of length L: 1.125 − 0.625·x/L aft of 0.2·L, 1 to 0.65·L, 0.527 +
/// 0.727·x/L forward of it (continuous at both breaks to 4e-4).
pub fn k_l(x_from_ap_m: f64, length_m: f64) -> f64 {
    let q = x_from_ap_m / length_m;
    if q < 0.2 {
        1.125 - 0.625 * q
    } else if q <= 0.65 {
        1.0
    } else {
        0.527 + 0.727 * q
    }
}

/// One crew location as the levels see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Location {
    /// Its (x, y, z) (m, ship axes).
    pub point: [f64; 3],
    /// Its station from the aft perpendicular (m).
    pub x_from_ap_m: f64,
    /// k_L.
    pub k_l: f64,
    /// Its height above the waterline (m).
    pub height_above_waterline_m: f64,
    /// h_r: its height above the roll axis (m).
    pub h_r_m: f64,
}

/// The locations of `ctx` with their factors, and the roll axis' height
/// (m, ship axes): midway between the waterline at midships and G. The aft
/// perpendicular lies L/2 aft of the middle of the hull's length.
pub fn locations(ctx: &Context) -> (Vec<Location>, f64) {
    let p = &ctx.particulars;
    let (lo, hi) = ctx.hull().bounds();
    let z_wl = lo.z + p.draught_m;
    let z_axis = 0.5 * (z_wl + p.kg_m);
    let x_ap = 0.5 * (lo.x + hi.x) - 0.5 * p.length_m;
    let l = ctx
        .inputs
        .crew_locations
        .iter()
        .map(|&pt| {
            let x = pt[0] - x_ap;
            Location {
                point: pt,
                x_from_ap_m: x,
                k_l: k_l(x, p.length_m),
                height_above_waterline_m: pt[2] - z_wl,
                h_r_m: pt[2] - z_axis,
            }
        })
        .collect();
    (l, z_axis)
}

fn common_unverified(l: LevelResult) -> LevelResult {
    l.unverified("applicability to locations higher than 0.7·B above the waterline: as recalled, not checked against the Circular's text")
        .unverified("k_L = 1.125 − 0.625·x/L (x < 0.2L), 1 (to 0.65L), 0.527 + 0.727·x/L (beyond), x from the aft perpendicular taken L/2 aft of the hull's mid-length: as recalled, not checked against the Circular's text")
        .unverified("the roll axis midway between the waterline and G (h_r above it): as recalled, not checked against the Circular's text")
        .unverified("the roll period T_r taken as the ship's own T_φ (its [roll] inertia at the upright GM), not the IS Code's 2·C·B/√GM: a choice made here, not checked against the Circular's text")
}

/// Both levels of excessive acceleration for the condition of `ctx`.
pub fn assess(ctx: &Context) -> Result<ModeResult> {
    Ok(ModeResult {
        mode: FailureMode::ExcessiveAcceleration,
        level1: level1(ctx)?,
        level2: level2(ctx)?,
        direct: None,
    })
}

/// One level (for the limiting KG curves).
pub fn assess_level(ctx: &Context, level: Level) -> Result<LevelResult> {
    match level {
        Level::One => level1(ctx),
        Level::Two => level2(ctx),
    }
}

/// What both levels need, or why a level cannot be assessed.
fn prerequisites(ctx: &Context) -> std::result::Result<(Vec<Location>, f64, f64), String> {
    let p = &ctx.particulars;
    if ctx.inputs.crew_locations.is_empty() {
        return Err("no [sgisc] crew_locations are given".into());
    }
    let t_phi = roll_spectrum::roll_period(ctx)?;
    let (all, z_axis) = locations(ctx);
    let applicable: Vec<Location> = all
        .into_iter()
        .filter(|l| l.height_above_waterline_m > HEIGHT_FRACTION_OF_B * p.breadth_m)
        .collect();
    if applicable.is_empty() {
        return Err(format!(
            "the mode does not apply: no crew location lies higher than 0.7·B = {:.3} m above the waterline",
            HEIGHT_FRACTION_OF_B * p.breadth_m
        ));
    }
    Ok((applicable, t_phi, z_axis))
}

/// Level 1 (see the module).
pub fn level1(ctx: &Context) -> Result<LevelResult> {
    let src = |l: LevelResult| {
        common_unverified(
            l.source("MSC.1/Circ.1627 2.3.2 (Level 1 of excessive acceleration), as recalled")
                .source("[IS 2.3]: r = 0.73 + 0.6·OG/d")
                .unverified("a = φ·k_L·(g + 4π²·h_r/T_φ²) ≤ R_EA1 = 4.64 m/s²: as recalled, not checked against the Circular's text")
                .unverified("φ = 4.43·r·s/√δ_φ taken in radians, δ_φ = 0.085: as recalled, not checked against the Circular's text (nor the unit of φ)")
                .unverified(super::dead_ship::S_TABLE_UNVERIFIED),
        )
    };
    let na = |r: String| {
        src(LevelResult::not_assessed(
            Level::One,
            L1_INDEX,
            R_EA1,
            Sense::AtMost,
            r,
        ))
    };
    let (locs, t_phi, z_axis) = match prerequisites(ctx) {
        Err(r) => return Ok(na(r)),
        Ok(v) => v,
    };
    let p = &ctx.particulars;
    let og = p.kg_m - p.draught_m;
    let r = 0.73 + 0.6 * og / p.draught_m;
    if r <= 0.0 {
        return Ok(na(format!(
            "r = 0.73 + 0.6·OG/d = {r:.4} ≤ 0 (G {:.3} m below the waterline)",
            -og
        )));
    }
    let s = interpolate(super::dead_ship::S_TABLE, t_phi);
    let phi = 4.43 * r * s / DELTA_PHI.sqrt();
    let tangential = 4.0 * PI * PI / (t_phi * t_phi);
    let accel: Vec<f64> = locs
        .iter()
        .map(|l| phi * l.k_l * (G + tangential * l.h_r_m))
        .collect();
    let worst = (0..locs.len())
        .max_by(|&a, &b| accel[a].total_cmp(&accel[b]))
        .unwrap_or(0);
    let mut l = LevelResult::assessed(Level::One, L1_INDEX, accel[worst], R_EA1, Sense::AtMost)
        .with(Intermediate::new("T_φ", t_phi, "s", "natural roll period"))
        .with(Intermediate::new(
            "OG",
            og,
            "m",
            "KG − d (the IS Code's sign)",
        ))
        .with(Intermediate::new("r", r, "", "0.73 + 0.6·OG/d"))
        .with(Intermediate::new(
            "s",
            s,
            "",
            "wave steepness at T_φ (the dead ship table)",
        ))
        .with(Intermediate::new(
            "δ_φ",
            DELTA_PHI,
            "",
            "relative roll damping",
        ))
        .with(Intermediate::new(
            "φ",
            phi.to_degrees(),
            "deg",
            "4.43·r·s/√δ_φ (rad, shown in deg)",
        ))
        .with(Intermediate::new(
            "z_r",
            z_axis,
            "m",
            "height of the roll axis (ship axes)",
        ))
        .with(Intermediate::new("L", p.length_m, "m", "length for k_L"));
    for (i, (loc, a)) in locs.iter().zip(&accel).enumerate() {
        let tag = format!(
            "location {} at ({}, {}, {}) m",
            i + 1,
            loc.point[0],
            loc.point[1],
            loc.point[2]
        );
        l = l
            .with(Intermediate::new(
                &format!("x_AP[{}]", i + 1),
                loc.x_from_ap_m,
                "m",
                &tag,
            ))
            .with(Intermediate::new(
                &format!("k_L[{}]", i + 1),
                loc.k_l,
                "",
                "longitudinal factor",
            ))
            .with(Intermediate::new(
                &format!("h_r[{}]", i + 1),
                loc.h_r_m,
                "m",
                "height above the roll axis",
            ))
            .with(Intermediate::new(
                &format!("a[{}]", i + 1),
                *a,
                "m/s²",
                "lateral acceleration",
            ));
    }
    Ok(src(l))
}

/// σ_a² at each location for the roll spectrum `phi` on `grid`.
fn sigma_a2(grid: &Grid, phi: &[f64], locs: &[Location]) -> Vec<f64> {
    locs.iter()
        .map(|l| {
            let f: Vec<f64> = phi
                .iter()
                .zip(&grid.omega)
                .map(|(s, w)| {
                    let a = l.k_l * (G + l.h_r_m * w * w);
                    a * a * s
                })
                .collect();
            grid.integrate(&f)
        })
        .collect()
}

/// Level 2 (see the module).
pub fn level2(ctx: &Context) -> Result<LevelResult> {
    let src = |l: LevelResult| {
        common_unverified(
            l.source("MSC.1/Circ.1627 2.3.3 (Level 2 of excessive acceleration), as recalled")
                .source("[KMI]: the simplified Ikeda roll damping (capsize_roll::ikeda)")
                .source("the hull's Froude–Krylov effective wave slope r(ω) (capsize_hydro::froude_krylov)")
                .unverified("σ_a² = ∫ k_L²·(g + h_r·ω²)²·S_φφ dω, C_S = exp(−R_EA2'²/(2σ_a²)), R_EA2' = 9.81 m/s², C = Σ W·C_S ≤ R_EA2 = 0.00039: as recalled, not checked against the Circular's text")
                .unverified("the Ikeda damping linearised at φ_a = 2σ_φ and ω0, iterated; Bretschneider waves in (Hs, Tz); zero speed, beam seas, no wind: choices made here, not checked against the Circular's text"),
        )
    };
    let na = |r: String| {
        src(LevelResult::not_assessed(
            Level::Two,
            L2_INDEX,
            R_EA2,
            Sense::AtMost,
            r,
        ))
    };
    let (locs, t_phi, _) = match prerequisites(ctx) {
        Err(r) => return Ok(na(r)),
        Ok(v) => v,
    };
    if ctx.particulars.gm_m <= 0.0 {
        return Ok(na(format!(
            "GM = {:.4} m ≤ 0: no linear roll",
            ctx.particulars.gm_m
        )));
    }
    let omega0 = std::f64::consts::TAU / t_phi;
    let grid = ctx.grid()?;
    let r2 = R_EA2_LEVEL * R_EA2_LEVEL;
    // Per cell: (W, σ_φ, ζ, C_S at each location).
    let run = |damping: &roll_spectrum::LinearDamping| {
        Ok(ctx
            .scatter
            .cells
            .par_iter()
            .map(|c| {
                let s = grid.wave_slope_spectrum(c.hs_m, c.tz_s)?;
                let resp = match roll_spectrum::equivalent_response(grid, &s, omega0, |amp| {
                    damping.zeta(ctx, amp, omega0)
                }) {
                    Ok(r) => r,
                    Err(reason) => return Ok(Err(reason)),
                };
                let phi = roll_spectrum::response_spectrum(grid, &s, omega0, resp.zeta);
                let cs: Vec<f64> = sigma_a2(grid, &phi, &locs)
                    .into_iter()
                    .map(|v| {
                        if v > 0.0 {
                            (-r2 / (2.0 * v)).exp()
                        } else {
                            0.0
                        }
                    })
                    .collect();
                Ok(Ok((c.p, resp, cs)))
            })
            .collect::<Result<Vec<_>>>()?
            .into_iter()
            .collect::<std::result::Result<Vec<_>, String>>())
    };
    let (per_cell, damping, damping_note) =
        match roll_spectrum::LinearDamping::with_fallback(ctx, run)? {
            Ok((v, ..)) if v.is_empty() => return Ok(na("the scatter table has no cells".into())),
            Ok(v) => v,
            Err(reason) => return Ok(na(reason)),
        };
    // Summed in the table's order.
    let c_loc: Vec<f64> = (0..locs.len())
        .map(|i| per_cell.iter().map(|(w, _, cs)| w * cs[i]).sum())
        .collect();
    let worst = (0..locs.len())
        .max_by(|&a, &b| c_loc[a].total_cmp(&c_loc[b]))
        .unwrap_or(0);
    let mut l = LevelResult::assessed(Level::Two, L2_INDEX, c_loc[worst], R_EA2, Sense::AtMost)
        .with(Intermediate::new(
            "cells",
            per_cell.len() as f64,
            "",
            &format!("the cells of the scatter table {}", ctx.scatter.name),
        ))
        .with(Intermediate::new("T_φ", t_phi, "s", "natural roll period"))
        .with(Intermediate::new(
            "R_EA2'",
            R_EA2_LEVEL,
            "m/s²",
            "the acceleration level counted",
        ));
    if let Some(note) = &damping_note {
        l.reason = Some(format!("note: {note}"));
    } else {
        let warnings = roll_spectrum::ikeda_warnings(ctx, per_cell[0].1.amplitude_deg, omega0);
        if !warnings.is_empty() {
            l.reason = Some(format!("note: {}", warnings.join("; ")));
        }
    }
    let zeta_note = format!("its equivalent linear damping ({})", damping.words());
    for (i, (loc, c)) in locs.iter().zip(&c_loc).enumerate() {
        l = l
            .with(Intermediate::new(
                &format!("k_L[{}]", i + 1),
                loc.k_l,
                "",
                &format!(
                    "location {} at ({}, {}, {}) m",
                    i + 1,
                    loc.point[0],
                    loc.point[1],
                    loc.point[2]
                ),
            ))
            .with(Intermediate::new(
                &format!("h_r[{}]", i + 1),
                loc.h_r_m,
                "m",
                "height above the roll axis",
            ))
            .with(Intermediate::new(
                &format!("C[{}]", i + 1),
                *c,
                "",
                "Σ W·C_S at this location",
            ));
    }
    // The cell that adds most at the worst location.
    let add = |i: usize| per_cell[i].0 * per_cell[i].2[worst];
    if let Some(i) = (0..per_cell.len()).max_by(|&a, &b| add(a).total_cmp(&add(b))) {
        let (c, (w, resp, cs)) = (&ctx.scatter.cells[i], &per_cell[i]);
        l = l
            .with(Intermediate::new(
                "Hs*",
                c.hs_m,
                "m",
                "the cell adding most at the worst location",
            ))
            .with(Intermediate::new("Tz*", c.tz_s, "s", "its Tz"))
            .with(Intermediate::new("W*", *w, "", "its weight"))
            .with(Intermediate::new(
                "σ_φ*",
                resp.moments.sigma().to_degrees(),
                "deg",
                "its roll standard deviation",
            ))
            .with(Intermediate::new("ζ*", resp.zeta, "", &zeta_note))
            .with(Intermediate::new(
                "C_S*",
                cs[worst],
                "",
                "its short-term probability",
            ));
    }
    Ok(src(l))
}
