//! Level 1 of pure loss of stability: GM_min ≥ R_PL1 by method (a), the
//! waterplane at the lowered draught d_L, and method (b), the ship balanced
//! in the wave λ = L, H = L·S_W (as recalled; see [`super`]).

use super::{CRESTS, R_PL1_M, S_W, SOURCE, not_assessed};
use crate::error::{CapsizeError, Result};
use crate::sgisc::{Context, Intermediate, Level, LevelResult, Sense};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, SurfaceFit, WaveGm, WaveOptions};
use capsize_hydro::{Axis, Orientation, Waterplane};
use serde::Serialize;

/// Method (a): GM_min = KB + I_L/V − KG at the draught d_L, with the
/// admissibility ratio of the method.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimplifiedGm {
    /// d (m): the condition's draught at midships.
    pub draught_m: f64,
    /// d_full (m).
    pub draught_full_m: f64,
    /// L (m).
    pub length_m: f64,
    /// δd_L = min(d − 0.25·d_full, L·S_W/2) (m).
    pub delta_d_l_m: f64,
    /// d_L = d − δd_L (m).
    pub d_l_m: f64,
    /// V (m³): the volume below the waterplane at d_L.
    pub volume_m3: f64,
    /// KB (m): the height of B above z = 0 at d_L.
    pub kb_m: f64,
    /// I_L (m⁴): the transverse second moment of the waterplane at d_L
    /// about its centre of floatation.
    pub i_l_m4: f64,
    /// KG (m), solid.
    pub kg_m: f64,
    /// The free-surface correction of GM (m) at the condition's trim.
    pub free_surface_m: f64,
    /// GM_min (m) = I_L/V + (B − G)·n − free surfaces: KB + I_L/V − KG −
    /// FS at level trim.
    pub gm_min_m: f64,
    /// D (m): the depth.
    pub depth_m: f64,
    /// V_D (m³): the volume below the waterplane raised to the depth D.
    pub volume_to_depth_m3: f64,
    /// ∇ (m³): the condition's volume.
    pub volume_at_d_m3: f64,
    /// A_W (m²): the waterplane area at d.
    pub waterplane_area_m2: f64,
    /// (V_D − ∇)/(A_W·(D − d)).
    pub ratio: f64,
    /// Whether the ratio is ≥ 1, so that method (a) may be used.
    pub admissible: bool,
}

/// Method (b): GM at each crest position of the wave λ = L, H = L·S_W.
#[derive(Debug, Clone, Serialize)]
pub struct WaveGmMin {
    /// λ = L (m).
    pub wave_length_m: f64,
    /// H = L·S_W (m).
    pub wave_height_m: f64,
    /// GM (m) at the upright balance at each crest position x_G + j·λ/10.
    pub crests: Vec<WaveGm>,
    /// The least GM (m).
    pub gm_min_m: f64,
    /// The crest position of the least GM (m, ship x).
    pub crest_of_min_m: f64,
}

/// The wave options of the upright balances in a wave (Level 1 (b) here,
/// parametric roll's GM in waves): the mean-matched surface
/// ([`SurfaceFit::Mean`]) at its default resolution, the volume within
/// 1e-6 ([`capsize_hydro::wave::default_panels_mean`]), chosen explicitly
/// (the interpolant's default needs about eight times the panels for the
/// same bound).
pub(crate) fn gm_wave_options() -> WaveOptions {
    WaveOptions {
        fit: SurfaceFit::Mean,
        ..WaveOptions::default()
    }
}

/// The balance's orientation in a wave: free trim about y from level trim.
pub(crate) fn orientation() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// Method (a) for the condition of `ctx`: the waterplane parallel to the
/// condition's upright waterplane, lowered by δd_L (so the midship draught
/// is d_L), and the same plane raised by D − d for V_D. At level trim
/// KB + I_L/V − KG is exactly the GM of that plane ([`capsize_hydro::Hydrostatics`],
/// with the loading's free surfaces).
pub fn gm_min_simplified(ctx: &Context) -> Result<SimplifiedGm> {
    let p = &ctx.particulars;
    let hull = ctx.hull();
    let load = ctx.ship.hydro_loading()?;
    let up = hull.upright(&load, ctx.ship.rho)?;
    let n = Vec3::from(up.normal);
    let c = Vec3::from(up.cof_m).dot(&n);
    let (d, d_full, l) = (p.draught_m, p.draught_full_m, p.length_m);
    let delta = (d - 0.25 * d_full).min(0.5 * l * S_W);
    let sub = hull.submerged(&Waterplane::new(n, c - delta)?);
    let hs = load.hydrostatics(&sub, ctx.ship.rho)?;
    let gm = hs
        .gmt_m
        .ok_or_else(|| bad("the loading has no centre of gravity".into()))?;
    if p.depth_m <= d {
        return Err(bad(format!(
            "the depth D = {} m does not exceed the draught d = {d} m",
            p.depth_m
        )));
    }
    let v_d = hull
        .submerged(&Waterplane::new(n, c + (p.depth_m - d))?)
        .volume;
    let ratio = (v_d - p.volume_m3) / (p.waterplane_area_m2 * (p.depth_m - d));
    Ok(SimplifiedGm {
        draught_m: d,
        draught_full_m: d_full,
        length_m: l,
        delta_d_l_m: delta,
        d_l_m: d - delta,
        volume_m3: sub.volume,
        kb_m: sub.cob.z,
        i_l_m4: sub.j_xi,
        kg_m: p.kg_m,
        free_surface_m: hs.free_surface_t_m,
        gm_min_m: gm,
        depth_m: p.depth_m,
        volume_to_depth_m3: v_d,
        volume_at_d_m3: p.volume_m3,
        waterplane_area_m2: p.waterplane_area_m2,
        ratio,
        admissible: ratio >= 1.0,
    })
}

fn bad(reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter {
        name: "pure loss of stability, Level 1 (a)",
        reason,
    }
}

/// Method (b) for the condition of `ctx`: GM_T at the upright balance in
/// heave and pitch ([`capsize_hydro::Hull::gm_in_wave`]) in the wave
/// λ = L, H = L·S_W of a following sea, the crest at x_G + j·λ/10,
/// j = 0…9 (the positions run in parallel and are collected in order).
pub fn gm_min_in_wave(ctx: &Context) -> Result<WaveGmMin> {
    let l = ctx.particulars.length_m;
    let load = ctx.ship.hydro_loading()?;
    let wave = RegularWave::new(l, l * S_W, 0.0).map_err(capsize_hydro::HydroError::from)?;
    let crests: Vec<f64> = (0..CRESTS)
        .map(|j| load.g.x + l * j as f64 / CRESTS as f64)
        .collect();
    let gm = ctx
        .hull()
        .gm_in_wave(&load, &orientation(), &wave, &crests, &gm_wave_options())?;
    let (mut gm_min, mut at) = (f64::INFINITY, f64::NAN);
    for g in &gm {
        if g.gm_m < gm_min {
            (gm_min, at) = (g.gm_m, g.crest_m);
        }
    }
    Ok(WaveGmMin {
        wave_length_m: l,
        wave_height_m: l * S_W,
        crests: gm,
        gm_min_m: gm_min,
        crest_of_min_m: at,
    })
}

const INDEX: &str = "GM_min (m)";

/// Level 1: GM_min by method (b) when the ship balances in the wave (the
/// method admitted for every ship, as recalled), else by method (a) when
/// admissible; both reported.
pub(super) fn assess(ctx: &Context) -> Result<LevelResult> {
    let a = gm_min_simplified(ctx);
    let b = gm_min_in_wave(ctx);
    let level = match (&a, &b) {
        (_, Ok(b)) if b.gm_min_m.is_finite() => LevelResult::assessed(
            Level::One,
            INDEX,
            b.gm_min_m,
            R_PL1_M,
            Sense::AtLeast,
        )
        .source(format!(
            "{SOURCE}: Level 1 method (b), the least GM in the wave λ = L, H = L·S_W, decides"
        )),
        (Ok(a), _) if a.admissible && a.gm_min_m.is_finite() => {
            LevelResult::assessed(Level::One, INDEX, a.gm_min_m, R_PL1_M, Sense::AtLeast).source(
                format!("{SOURCE}: Level 1 method (a) decides (method (b) could not be computed)"),
            )
        }
        _ => {
            let why_a = match &a {
                Ok(a) if !a.admissible => format!(
                    "method (a) is not admissible: (V_D − ∇)/(A_W·(D − d)) = {:.4} < 1",
                    a.ratio
                ),
                Ok(a) => format!("method (a) gives GM_min = {}", a.gm_min_m),
                Err(e) => format!("method (a) failed: {e}"),
            };
            let why_b = match &b {
                Ok(b) => format!("method (b) gives GM_min = {}", b.gm_min_m),
                Err(e) => format!("method (b) failed in the wave λ = L, H = L·S_W: {e}"),
            };
            not_assessed(
                Level::One,
                INDEX,
                R_PL1_M,
                Sense::AtLeast,
                format!("{why_b}; {why_a}"),
            )
        }
    };
    let mut level = level
        .source(format!("{SOURCE}: R_PL1 = 0.05 m, S_W = 0.0334, d_L = d − δd_L, δd_L = min(d − 0.25·d_full, L·S_W/2), method (a) admissible when (V_D − ∇)/(A_W·(D − d)) ≥ 1"))
        .unverified("R_PL1 = 0.05 m, S_W = 0.0334 and δd_L = min(d − 0.25·d_full, L·S_W/2): as recalled, not checked against the Circular's text")
        .unverified("method (a)'s admissibility (V_D − ∇)/(A_W·(D − d)) ≥ 1 and the choice of method (b) to decide when both can be computed: as recalled and decided here, not checked against the Circular's text")
        .unverified("method (b)'s crest positions x_G + j·λ/10, j = 0…9, in a following sea, the ship balanced in heave and pitch: as recalled, not checked against the Circular's text")
        .unverified("method (a)'s waterplane keeps the condition's trim (lowered parallel to itself by δd_L); KB, I_L and V are taken there: a choice made here");
    if let Ok(a) = &a {
        for i in [
            Intermediate::new("d", a.draught_m, "m", "the draught at midships"),
            Intermediate::new(
                "d_full",
                a.draught_full_m,
                "m",
                "the full-load draught ([sgisc] draught_full_m, else d)",
            ),
            Intermediate::new("L", a.length_m, "m", "the length"),
            Intermediate::new("δd_L", a.delta_d_l_m, "m", "min(d − 0.25·d_full, L·S_W/2)"),
            Intermediate::new("d_L", a.d_l_m, "m", "d − δd_L, method (a)'s draught"),
            Intermediate::new("V", a.volume_m3, "m³", "the volume at d_L"),
            Intermediate::new("KB", a.kb_m, "m", "the centre of buoyancy's height at d_L"),
            Intermediate::new(
                "I_L",
                a.i_l_m4,
                "m⁴",
                "the waterplane's transverse second moment at d_L",
            ),
            Intermediate::new("BM", a.i_l_m4 / a.volume_m3, "m", "I_L/V"),
            Intermediate::new("KG", a.kg_m, "m", "the centre of gravity's height (solid)"),
            Intermediate::new(
                "FS",
                a.free_surface_m,
                "m",
                "the free-surface correction of GM",
            ),
            Intermediate::new(
                "GM_min(a)",
                a.gm_min_m,
                "m",
                "KB + I_L/V − KG − FS (method (a))",
            ),
            Intermediate::new("D", a.depth_m, "m", "the depth"),
            Intermediate::new(
                "V_D",
                a.volume_to_depth_m3,
                "m³",
                "the volume to the depth D",
            ),
            Intermediate::new("∇", a.volume_at_d_m3, "m³", "the condition's volume"),
            Intermediate::new(
                "A_W",
                a.waterplane_area_m2,
                "m²",
                "the waterplane area at d",
            ),
            Intermediate::new(
                "(V_D − ∇)/(A_W·(D − d))",
                a.ratio,
                "",
                "method (a) is admissible when ≥ 1",
            ),
        ] {
            level = level.with(i);
        }
    }
    if let Ok(b) = &b {
        level = level
            .with(Intermediate::new(
                "λ",
                b.wave_length_m,
                "m",
                "method (b)'s wave length, L",
            ))
            .with(Intermediate::new(
                "H",
                b.wave_height_m,
                "m",
                "method (b)'s wave height, L·S_W",
            ));
        for g in &b.crests {
            level = level.with(Intermediate::new(
                &format!("GM(x_c = {:.3} m)", g.crest_m),
                g.gm_m,
                "m",
                "GM at the upright balance with the crest at x_c (ship x)",
            ));
        }
        level = level
            .with(Intermediate::new(
                "GM_min(b)",
                b.gm_min_m,
                "m",
                "the least over the crest positions (method (b))",
            ))
            .with(Intermediate::new(
                "x_c(GM_min)",
                b.crest_of_min_m,
                "m",
                "the crest position of the least GM",
            ));
    }
    Ok(level)
}
