//! Parametric roll ([`FailureMode::ParametricRoll`]): Level 1 by the GM
//! variation in a wave of the ship's length, Level 2 by the 16 wave cases
//! (check 1) and by the roll simulation with a time-varying restoring over
//! speeds, headings and the scatter table's sea states (check 2), and the
//! direct assessment of the waves issue's simulated amplitudes beside them.
//!
//! # Sources
//!
//! The Circular's text (MSC.1/Circ.1627, section 3 on parametric roll, as
//! the lead recalls it) could not be read: the corpora searched (docs,
//! pages, code, issues: "parametric roll", "R_PR", "ΔGM1", "V_PR",
//! "SW = 0.0167", MSC.1/Circ.1627, Petacco & Gualeni 2020, Umeda 2013,
//! Peters et al. 2011) hold overviews only (Petacco & Gualeni, *J. Mar. Sci.
//! Eng.* 8(7) 494, 2020; Peters, Belenky et al., SNAME Trans. 2011; Umeda,
//! ISSW 2013; Bulian & Francescutto on a Level 1 for parametric roll), none
//! of the formulas. So every formula and number below is **as recalled**
//! and every output says so ([`LevelResult::unverified`]); what is derived
//! here (the resonance speed, the box's GM in a wave, the Mathieu
//! threshold of the tests) is derived in the doc comments.
//!
//! # The resonance speed V_PR (derived here)
//!
//! A regular wave of length λ has ω = √(2πg/λ) and phase speed
//! c = √(gλ/2π). A ship at speed U in head seas meets its crests at
//! ω_e = ω + kU (T_e = λ/(c + U)); in following seas at ω_e = ω − kU (T_e =
//! λ/|c − U|, the waves overtaking the ship for U < c, the ship the waves
//! for U > c). Principal parametric resonance is ω_e = 2ω_φ with the roll
//! frequency in that wave, ω_φ = (2π/T_φ)·√(GM_w/GM) (the mean GM in the
//! wave GM_w against the calm GM of T_φ), so λ/T_e = (2λ/T_φ)·√(GM_w/GM) =: a.
//! Head seas: c + U = a, U = a − c. Following seas overtaken: c − U = a,
//! U = c − a. Following seas overtaking: U − c = a, U = c + a. The first two
//! are one formula up to its sign, and exactly one of them is ≥ 0; the third
//! is always larger than |a − c|. So the least non-negative resonance speed
//! over both headings is
//!
//!   V_PR = |(2λ/T_φ)·√(GM_w/GM) − √(gλ/2π)|,
//!
//! and V_PR > V_S says that no speed in [0, V_S] is resonant in either
//! heading ([`resonance_speed`]).

mod direct;
pub mod level1;
pub mod level2;

pub use direct::direct_assessment;

use super::{Context, FailureMode, Level, LevelResult, ModeResult};
use crate::error::Result;
use crate::in_wave::roll_surface;
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_hydro::{Axis, HydroError, Orientation};
use capsize_roll::parametric::GzSurface;
use capsize_roll::parametric::chart::RollParticulars;
use capsize_roll::parametric::response::{OMEGA_E_MIN, ShipSteadyRoll, ship_steady_roll};
use capsize_roll::parametric::varying::{
    SteadyOptions, SurfaceRestoring, encounter_for_wavelength,
};
use capsize_roll::ship::ShipParticulars;
use serde::Serialize;

/// The wave steepness S_W = H/λ of Level 1 (recalled).
pub const S_W: f64 = 0.0167;

/// R_PR for a ship with a sharp bilge (recalled).
pub const R_PR_SHARP_BILGE: f64 = 1.87;

/// The roll amplitude (deg) above which a check 2 case counts (recalled).
pub const PHI_LIMIT_DEG: f64 = 25.0;

/// The crest positions per wavelength of Level 1 (b) and check 1 (the
/// Circular asks for at least 10, as recalled).
pub const LEVEL1_CRESTS: usize = 10;

/// The line every level using R_PR repeats.
pub const R_PR_UNVERIFIED: &str = "R_PR = 1.87 for a sharp bilge, else 0.17 + 0.425·(100·A_k/(L·B)) \
for C_M ≥ 0.96, 0.17 + (10.625·C_M − 9.775)·(100·A_k/(L·B)) for 0.94 < C_M < 0.96, 0.17 for \
C_M ≤ 0.94, with 100·A_k/(L·B) ≤ 4: as recalled, not checked against the Circular's text (as \
recalled it is continuous at C_M = 0.96 but jumps by 0.2125·(100·A_k/(L·B)) at 0.94; \
21.25·C_M − 19.975 would be continuous at both ends)";

/// R_PR, the damping-dependent standard of the GM variation (recalled, see
/// [`R_PR_UNVERIFIED`]): `sharp_bilge`, the midship coefficient C_M, the
/// total bilge keel area A_k (m², both sides; 0 without keels) and L, B (m).
pub fn r_pr(sharp_bilge: bool, c_m: f64, a_k_m2: f64, length_m: f64, breadth_m: f64) -> f64 {
    if sharp_bilge {
        return R_PR_SHARP_BILGE;
    }
    let ak = (100.0 * a_k_m2 / (length_m * breadth_m)).min(4.0);
    if c_m >= 0.96 {
        0.17 + 0.425 * ak
    } else if c_m > 0.94 {
        0.17 + (10.625 * c_m - 9.775) * ak
    } else {
        0.17
    }
}

/// V_PR (m/s), the least non-negative speed of principal parametric
/// resonance over head and following seas in a wave of length λ (m), for
/// the calm roll period T_φ (s), the mean GM in the wave GM_w and the calm
/// GM (m); derived in the module doc. NaN when GM_w/GM < 0.
pub fn resonance_speed(wavelength_m: f64, t_phi_s: f64, gm_wave_m: f64, gm_m: f64) -> f64 {
    let a = 2.0 * wavelength_m / t_phi_s * (gm_wave_m / gm_m).sqrt();
    (a - (super::G * wavelength_m / std::f64::consts::TAU).sqrt()).abs()
}

/// GM over one wave passage, the ship balanced in heave and pitch at each
/// crest position.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GmPassage {
    /// λ (m).
    pub wavelength_m: f64,
    /// H (m).
    pub height_m: f64,
    /// The crest positions x_c (m), evenly over λ from 0.
    pub crest_m: Vec<f64>,
    /// GM_T (m) at each ([`capsize_hydro::Hull::gm_in_wave`]).
    pub gm_m: Vec<f64>,
    /// The least GM (m).
    pub gm_min_m: f64,
    /// The largest GM (m).
    pub gm_max_m: f64,
    /// The mean GM over the crest positions (m), GM(H, λ) of check 1.
    pub gm_mean_m: f64,
    /// ΔGM = (GM_max − GM_min)/2 (m).
    pub delta_gm_m: f64,
}

/// GM of the condition of `ctx` over a passage of the wave (λ, H) in head
/// seas, at `n` crest positions (the balance of [`crate::in_wave`]: free
/// trim about y, the mean-matched surface at its default panels, no Smith
/// correction).
pub fn gm_passage(ctx: &Context, wavelength_m: f64, height_m: f64, n: usize) -> Result<GmPassage> {
    let wave =
        RegularWave::new(wavelength_m, height_m, 180.0).map_err(capsize_hydro::HydroError::from)?;
    let load = ctx.ship.hydro_loading()?;
    let crest_m: Vec<f64> = (0..n).map(|j| wavelength_m * j as f64 / n as f64).collect();
    let gm_m: Vec<f64> = ctx
        .hull()
        .gm_in_wave(
            &load,
            &orientation(),
            &wave,
            &crest_m,
            &super::pure_loss::level1::gm_wave_options(),
        )?
        .iter()
        .map(|g| g.gm_m)
        .collect();
    let gm_min_m = gm_m.iter().copied().fold(f64::INFINITY, f64::min);
    let gm_max_m = gm_m.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Ok(GmPassage {
        wavelength_m,
        height_m,
        gm_mean_m: gm_m.iter().sum::<f64>() / n as f64,
        delta_gm_m: 0.5 * (gm_max_m - gm_min_m),
        crest_m,
        gm_m,
        gm_min_m,
        gm_max_m,
    })
}

/// The balance of every wave computation here: free trim about y, heel 0.
fn orientation() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// The roll particulars of the condition for the roll engine: W = Δ·g, I
/// at the calm upright GM (a listed ship included: `capsize waves` itself
/// refuses one), the linear damping b1 and quadratic b2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollTerms {
    /// W, I and b1.
    pub particulars: RollParticulars,
    /// b2 (N·m·s²/rad²).
    pub b2: f64,
    /// Whether a cubic damping term was given (left out: the engine takes
    /// linear and quadratic damping).
    pub cubic_dropped: bool,
}

impl RollTerms {
    /// The terms of `ctx`'s ship with its `[roll]` particulars, φ_v (rad)
    /// the calm vanishing angle (it scales a ζ-form quadratic damping d2);
    /// `None` without roll particulars or with GM ≤ 0.
    pub fn of(ctx: &Context, phi_v: f64) -> Result<Option<Self>> {
        let (Some(roll), gm) = (&ctx.ship.roll, ctx.particulars.gm_m) else {
            return Ok(None);
        };
        if gm <= 0.0 {
            return Ok(None);
        }
        let mass = ctx.particulars.displacement_t;
        let inertia = roll.inertia.inertia_kg_m2(mass, gm)?;
        let p = ShipParticulars::new(mass * 1e3 * super::G, gm, inertia, 0.0, phi_v)?;
        let d = p.damping_model(&roll.damping)?;
        Ok(Some(Self {
            particulars: RollParticulars {
                weight_n: p.weight,
                inertia_kgm2: p.inertia,
                damping_nms: p.damping_for(d.linear),
            },
            b2: d.quadratic * p.inertia / p.phi_v,
            cubic_dropped: d.cubic != 0.0,
        }))
    }
}

/// GZ surfaces of the condition in head seas, and the same in following
/// seas by symmetry: the wave η = (H/2)·cos(k(s − x_c)) with s = x·cosβ
/// has η_180(x; x_c) = η_0(x; −x_c), so GZ_0(φ, x_c) = GZ_180(φ, −x_c) and
/// on the crest grid x_j = jλ/N the following-sea column j is the
/// head-sea column (N − j) mod N.
pub fn following_from_head(head: &GzSurface) -> GzSurface {
    let nc = head.crest_m.len();
    let nh = head.heel_deg.len();
    let mut gz_m = Vec::with_capacity(nh * nc);
    for i in 0..nh {
        for j in 0..nc {
            gz_m.push(head.gz_m[i * nc + (nc - j) % nc]);
        }
    }
    GzSurface {
        gz_m,
        ..head.clone()
    }
}

/// The heels of a surface: `one_side` (from 0, increasing), mirrored to
/// both sides when the ship has a transverse offset of G or the heading is
/// oblique (as `capsize waves` does).
pub(crate) fn surface_heels(ctx: &Context, one_side: &[f64], heading_deg: f64) -> Vec<f64> {
    let one = one_side.to_vec();
    if ctx.ship.loading.tcg_m == 0.0 && (heading_deg == 0.0 || heading_deg == 180.0) {
        one
    } else {
        let mut s: Vec<f64> = one.iter().skip(1).rev().map(|x| -x).collect();
        s.extend(one);
        s
    }
}

/// The GZ surface GZ(φ, x_c) of the condition in the wave (λ, H) at
/// heading β on `heels` and `n` crest positions (one, replicated, in calm
/// water), as the roll engine's table. A final stretch of heels that does
/// not balance at some crest position is cut off (as in `capsize waves`)
/// when it starts beyond 20°.
pub(crate) fn wave_surface(
    ctx: &Context,
    wavelength_m: f64,
    height_m: f64,
    heading_deg: f64,
    heels: &[f64],
    n: usize,
) -> Result<GzSurface> {
    let wave = RegularWave::new(wavelength_m, height_m, heading_deg)
        .map_err(capsize_hydro::HydroError::from)?;
    let load = ctx.ship.hydro_loading()?;
    let crests: Vec<f64> = if height_m == 0.0 {
        vec![0.0]
    } else {
        (0..n).map(|j| wavelength_m * j as f64 / n as f64).collect()
    };
    let mut heel = heels.to_vec();
    let s = loop {
        match ctx.hull().gz_surface(
            &load,
            &heel,
            &crests,
            &orientation(),
            &wave,
            // Krylov–Dargnies stepping along the heels: the same balance
            // residuals as Newton's, in a fraction of the wave surfaces.
            // The mean-matched surface at its default resolution (the
            // volume within 1e-6), chosen explicitly.
            &WaveOptions {
                solver: capsize_hydro::free_trim::BalanceSolver::Krylov,
                fit: capsize_hydro::wave::SurfaceFit::Mean,
                ..WaveOptions::default()
            },
        ) {
            Err(HydroError::Unbalanced { from_deg, .. }) if from_deg.abs() > 20.0 => {
                heel.retain(|h| h.abs() < from_deg.abs());
            }
            r => break r?,
        }
    };
    let mut r = roll_surface(&s);
    if height_m == 0.0 {
        // Calm water: every crest position is the same column.
        r.crest_m = (0..n).map(|j| wavelength_m * j as f64 / n as f64).collect();
        r.gz_m = r
            .gz_m
            .iter()
            .flat_map(|&g| std::iter::repeat_n(g, n))
            .collect();
    }
    Ok(r)
}

/// Keeps the heels every surface has (the shortest table's: all are
/// prefixes by |φ| of one list, cut where the hull stops balancing).
pub(crate) fn common_heels(s: &mut [GzSurface]) {
    let max = s
        .iter()
        .map(|x| x.heel_deg.iter().fold(0.0f64, |a, h| a.max(h.abs())))
        .fold(f64::INFINITY, f64::min);
    for x in s.iter_mut() {
        let nc = x.crest_m.len();
        let keep: Vec<usize> = (0..x.heel_deg.len())
            .filter(|&i| x.heel_deg[i].abs() <= max)
            .collect();
        x.gz_m = keep
            .iter()
            .flat_map(|&i| x.gz_m[i * nc..(i + 1) * nc].to_vec())
            .collect();
        x.heel_deg = keep.iter().map(|&i| x.heel_deg[i]).collect();
    }
}

/// The heel (deg) added beyond a table's last to close it.
pub const CLOSING_STEP_DEG: f64 = 10.0;

/// Closes a surface whose GZ does not fall to zero within its heels (the
/// roll engine scales by the vanishing angle and takes it as the capsize
/// bound): a row at |φ_end| + 10° (at most 180°) on each end given, GZ the
/// end row's with its sign turned, so each curve crosses zero within the
/// added 10°. It stands for "capsized past the table's last balanced
/// heel"; the roll below that heel is the table's (the spline's end
/// conditions aside).
pub(crate) fn close_surface(s: &GzSurface) -> GzSurface {
    let nc = s.crest_m.len();
    let nh = s.heel_deg.len();
    let last = s.heel_deg[nh - 1];
    let add = (last + CLOSING_STEP_DEG).min(180.0);
    let mut heel_deg = s.heel_deg.clone();
    let mut gz_m = s.gz_m.clone();
    if add > last {
        heel_deg.push(add);
        gz_m.extend(s.gz_m[(nh - 1) * nc..].iter().map(|g| -g));
    }
    if s.heel_deg[0] < 0.0 && -add < s.heel_deg[0] {
        heel_deg.insert(0, -add);
        let first: Vec<f64> = s.gz_m[..nc].iter().map(|g| -g).collect();
        gz_m.splice(0..0, first);
    }
    GzSurface {
        heel_deg,
        gz_m,
        ..s.clone()
    }
}

/// The head-sea surfaces of the condition at `heights_m` (λ, `n` crest
/// positions) on the heels `one_side` (mirrored as [`surface_heels`]
/// says), in parallel, cut to common heels ([`common_heels`]); when the
/// roll engine cannot scale one of them (its mean GZ does not vanish
/// within the heels: the hull stops balancing before, or the table ends),
/// all are closed ([`close_surface`]) so that they still share their
/// heels. Also whether they were closed.
pub(crate) fn head_surfaces(
    ctx: &Context,
    wavelength_m: f64,
    heights_m: &[f64],
    one_side: &[f64],
    n: usize,
) -> Result<(Vec<GzSurface>, bool)> {
    use rayon::prelude::*;
    let heels = surface_heels(ctx, one_side, 180.0);
    let mut s: Vec<GzSurface> = heights_m
        .par_iter()
        .map(|&h| wave_surface(ctx, wavelength_m, h, 180.0, &heels, n))
        .collect::<Result<_>>()?;
    common_heels(&mut s);
    if s.iter().all(|x| SurfaceRestoring::new(x).is_ok()) {
        return Ok((s, false));
    }
    Ok((s.iter().map(close_surface).collect(), true))
}

/// The steady roll (deg) of the ship of `terms` on `surface` (λ its
/// wavelength) at speed U (m/s) and heading β (deg), from an initial heel
/// `x0_deg`: the roll engine of `capsize waves`
/// ([`capsize_roll::parametric::response::ship_steady_roll`]). `None` when
/// the crest stands still relative to the ship (|ω_e/ω0| below
/// [`OMEGA_E_MIN`]: no parametric excitation).
pub fn case_roll(
    terms: &RollTerms,
    surface: &GzSurface,
    speed_m_s: f64,
    heading_deg: f64,
    x0_deg: f64,
    transient_periods: usize,
    measure_periods: usize,
) -> Result<Option<ShipSteadyRoll>> {
    let e = encounter_for_wavelength(surface.wavelength_m, speed_m_s, heading_deg)?;
    let r = SurfaceRestoring::new(surface)?;
    let omega0 = (terms.particulars.weight_n * r.gm_mean / terms.particulars.inertia_kgm2).sqrt();
    if (e.omega_e / omega0).abs() < OMEGA_E_MIN {
        return Ok(None);
    }
    let opts = SteadyOptions {
        x0: x0_deg.to_radians() / r.phi_v,
        transient_periods,
        measure_periods,
        ..SteadyOptions::default()
    };
    Ok(Some(ship_steady_roll(
        &terms.particulars,
        surface,
        e.omega_e,
        terms.b2,
        &opts,
    )?))
}

/// Both levels of parametric roll for the condition of `ctx`, without the
/// direct assessment (for the limiting KG curves: the direct simulation
/// is most of the mode's time).
pub fn assess_levels(ctx: &Context) -> Result<(LevelResult, LevelResult)> {
    Ok((level1::assess(ctx)?.level, level2::assess(ctx)?))
}

/// One level, without the direct assessment (for the limiting KG curves).
pub fn assess_level(ctx: &Context, level: Level) -> Result<LevelResult> {
    match level {
        Level::One => Ok(level1::assess(ctx)?.level),
        Level::Two => level2::assess(ctx),
    }
}

/// Both levels of parametric roll for the condition of `ctx`, and the
/// direct assessment when the ship has roll particulars.
pub fn assess(ctx: &Context) -> Result<ModeResult> {
    let l1 = level1::assess(ctx)?;
    let l2 = level2::assess(ctx)?;
    let direct = direct_assessment(ctx, &l1.level, &l2)?;
    Ok(ModeResult {
        mode: FailureMode::ParametricRoll,
        level1: l1.level,
        level2: l2,
        direct,
    })
}
