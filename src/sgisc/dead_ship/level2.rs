//! Level 2 of the dead ship condition (MSC.1/Circ.1627 2.2.3, as recalled
//! and reconstructed; every line labelled).
//!
//! For each cell (Hs, Tz, W) of the scatter table:
//!
//! 1. the mean wind speed U_w = (Hs/0.06717)^(2/3) (m/s);
//! 2. the steady wind lever l_w(U) = lw1·(c_a·U²)/P, the file's lw1 at its
//!    pressure P rescaled to the pressure c_a·U² of the wind U, with
//!    c_a = 504/26² Pa/(m/s)² (the IS Code's 504 Pa is its 26 m/s wind,
//!    ½·ρ_air·C·U² with ρ_air·C/2 ≈ 0.746);
//! 3. the steady heel φ_S, the first intercept of l_w with GZ (the curve as
//!    the wind sees it: the booklet's, both sides, with the wind from the
//!    side that governs its weather criterion; a listed ship is not
//!    assessed again with the wind from the other side);
//! 4. the capsize angles φ_c+ (leeward: GZ − l_w turns negative again above
//!    φ_S) and φ_c− (windward: GZ − l_w turns positive again below φ_S),
//!    each within θf (as a magnitude) and the curve's range;
//! 5. the barriers V± = ∫_{φ_S}^{φ_c±} (GZ − l_w) dφ (m·rad, ≥ 0) and the
//!    equivalent linear angles φ_EL± = φ_S ± √(2·V±/GM): the heels a linear
//!    restoring of slope GM about φ_S reaches with the same energy (the
//!    Circular's φ_EL construction as reconstructed here);
//! 6. the roll response ([`super::super::roll_spectrum`]) to the effective
//!    wave slope and the Davenport gusts (κ = 0.003) with Ikeda's damping,
//!    σ_φ and T_z,φ;
//! 7. the rate of leaving (φ_EL−, φ_EL+), ν = (1/T_z,φ)·Σ± exp(−(φ_EL± −
//!    φ_S)²/(2σ_φ²)) (Rice, Gaussian about φ_S), and
//!    C_S = 1 − exp(−ν·T_exp), T_exp = 3600 s.
//!
//! C = Σ W·C_S (the cells in parallel, summed in order), against
//! R_DS0 = 0.06. A cell whose wind alone capsizes the ship (l_w never meets
//! GZ) has C_S = 1.

use super::super::roll_spectrum::{self, Grid};
use super::super::{Context, Intermediate, Level, LevelResult, Sense};
use super::WeatherCase;
use crate::error::Result;
use capsize_hydro::gz::{hermite_at, hermite_slopes, integral_at};
use rayon::prelude::*;
use serde::Serialize;

/// The exposure time T_exp (s).
pub const T_EXP_S: f64 = 3600.0;
/// The standard R_DS0.
pub const R_DS0: f64 = 0.06;
/// Hs = 0.06717·U_w^(3/2) (U_w in m/s), inverted for U_w.
pub const HS_WIND_COEFFICIENT: f64 = 0.06717;
/// c_a (Pa per (m/s)²): the wind pressure c_a·U², 504 Pa at 26 m/s.
pub const PRESSURE_PER_U2: f64 = capsize_hydro::wind::PRESSURE_PER_U2;
/// Davenport's surface drag coefficient κ.
pub const KAPPA: f64 = 0.003;
/// How many of the worst cells the level lists.
pub const WORST_CELLS: usize = 5;

const INDEX: &str = "C";

/// One cell of the scatter table at Level 2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellResult {
    /// Hs (m).
    pub hs_m: f64,
    /// Tz (s).
    pub tz_s: f64,
    /// The weight W (the cell's probability).
    pub weight: f64,
    /// U_w (m/s).
    pub wind_m_s: f64,
    /// l_w (m).
    pub lever_m: f64,
    /// φ_S (deg); none when the wind alone capsizes the ship.
    pub phi_s_deg: Option<f64>,
    /// φ_EL+ (deg).
    pub phi_el_plus_deg: Option<f64>,
    /// φ_EL− (deg).
    pub phi_el_minus_deg: Option<f64>,
    /// σ_φ (deg).
    pub sigma_deg: Option<f64>,
    /// T_z,φ (s).
    pub tz_roll_s: Option<f64>,
    /// The equivalent linear ζ.
    pub zeta: Option<f64>,
    /// ν (1/s).
    pub rate_per_s: Option<f64>,
    /// C_S.
    pub c_s: f64,
}

/// The GZ curve (rad, m) as the wind sees it, over both sides: heels x,
/// GZ y and the Hermite slopes m of its interpolant.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    pub(crate) x: Vec<f64>,
    pub(crate) y: Vec<f64>,
    pub(crate) m: Vec<f64>,
}

impl Curve {
    pub(crate) fn new(heels_deg: &[f64], gz: &[f64]) -> Self {
        let (mut x, mut y): (Vec<f64>, Vec<f64>) = (
            heels_deg.iter().map(|h| h.to_radians()).collect(),
            gz.to_vec(),
        );
        if heels_deg[0] >= 0.0 {
            // Extended by antisymmetry, as the weather criterion does.
            let nx: Vec<f64> = x[1..].iter().rev().map(|v| -v).collect();
            let ny: Vec<f64> = y[1..].iter().rev().map(|v| -v).collect();
            x = nx.into_iter().chain(x).collect();
            y = ny.into_iter().chain(y).collect();
        }
        let m = hermite_slopes(&x, &y);
        Self { x, y, m }
    }
    fn gz(&self, p: f64) -> f64 {
        hermite_at(&self.x, &self.y, &self.m, p)
    }
    fn area(&self, a: f64, b: f64) -> f64 {
        integral_at(&self.x, &self.y, b) - integral_at(&self.x, &self.y, a)
    }
    fn lo(&self) -> f64 {
        self.x[0]
    }
    fn hi(&self) -> f64 {
        self.x[self.x.len() - 1]
    }
    /// The first heel from `from` towards `to` where `f` changes sign to
    /// satisfy `hit`, refined by bisection; scanned at a tenth of a degree.
    fn first(
        &self,
        f: &impl Fn(f64) -> f64,
        from: f64,
        to: f64,
        hit: impl Fn(f64) -> bool,
    ) -> Option<f64> {
        let step = 0.1f64.to_radians() * (to - from).signum();
        let n = ((to - from) / step).floor() as usize;
        let mut a = from;
        for i in 1..=n + 1 {
            let b = if i > n { to } else { from + step * i as f64 };
            if hit(f(b)) {
                return Some(if hit(f(a)) {
                    a
                } else {
                    capsize_roll::numerics::bisect_root(f, a, b)
                });
            }
            a = b;
        }
        None
    }
}

/// The wind speed U_w (m/s) of a significant height (m).
pub fn wind_speed(hs_m: f64) -> f64 {
    (hs_m / HS_WIND_COEFFICIENT).powf(2.0 / 3.0)
}

/// Every cell of the scatter table at Level 2, in the table's order, for
/// the ship of `ctx` with the weather case `case` (see the module), or why
/// not (no roll period, GM ≤ 0).
pub fn cells(
    ctx: &Context,
    case: &WeatherCase,
) -> Result<std::result::Result<Vec<CellResult>, String>> {
    Ok(cells_with_damping(ctx, case)?.map(|(c, _, _)| c))
}

/// [`cells`] with the damping they were computed with and, when it is the
/// ship file's because the simplified Ikeda method refused the hull, the
/// note saying so ([`roll_spectrum::LinearDamping::with_fallback`]).
#[allow(clippy::type_complexity)]
pub fn cells_with_damping(
    ctx: &Context,
    case: &WeatherCase,
) -> Result<
    std::result::Result<
        (
            Vec<CellResult>,
            roll_spectrum::LinearDamping,
            Option<String>,
        ),
        String,
    >,
> {
    Ok(cells_with_grid(ctx, case)?.map(|(c, d, n, _)| (c, d, n)))
}

/// [`cells_with_damping`] with the frequency grid (r(ω) from the mesh) the
/// spectra were sampled on, for the direct assessment beside Level 2.
#[allow(clippy::type_complexity)]
pub(crate) fn cells_with_grid(
    ctx: &Context,
    case: &WeatherCase,
) -> Result<
    std::result::Result<
        (
            Vec<CellResult>,
            roll_spectrum::LinearDamping,
            Option<String>,
            Grid,
        ),
        String,
    >,
> {
    let p = &ctx.particulars;
    let t_phi = match roll_spectrum::roll_period(ctx) {
        Ok(t) => t,
        Err(r) => return Ok(Err(r)),
    };
    if p.gm_m <= 0.0 {
        return Ok(Err(format!("GM = {:.4} m ≤ 0: no linear roll", p.gm_m)));
    }
    let omega0 = std::f64::consts::TAU / t_phi;
    let grid = ctx.grid()?.clone();
    let inputs = &case.page.inputs;
    let curve = Curve::new(&inputs.heels_deg, &inputs.gz_m);
    let lw_per_u2 = case.page.wind.lw1_m * PRESSURE_PER_U2 / case.page.wind.pressure_pa;
    let theta_f = case.flooding_angle_deg.map(f64::to_radians);
    let gm = p.gm_m;
    let out = roll_spectrum::LinearDamping::with_fallback(ctx, |damping| {
        ctx.scatter
            .cells
            .par_iter()
            .map(|c| {
                cell(
                    ctx, &grid, &curve, damping, omega0, gm, lw_per_u2, theta_f, c,
                )
            })
            .collect::<Result<Vec<_>>>()
            .map(|v| v.into_iter().collect())
    })?;
    Ok(out.map(|(c, d, n)| (c, d, n, grid)))
}

#[allow(clippy::too_many_arguments)]
fn cell(
    ctx: &Context,
    grid: &Grid,
    curve: &Curve,
    damping: &roll_spectrum::LinearDamping,
    omega0: f64,
    gm: f64,
    lw_per_u2: f64,
    theta_f: Option<f64>,
    c: &crate::seas::ScatterCell,
) -> Result<std::result::Result<CellResult, String>> {
    let u = wind_speed(c.hs_m);
    let lw = lw_per_u2 * u * u;
    let mut out = CellResult {
        hs_m: c.hs_m,
        tz_s: c.tz_s,
        weight: c.p,
        wind_m_s: u,
        lever_m: lw,
        phi_s_deg: None,
        phi_el_plus_deg: None,
        phi_el_minus_deg: None,
        sigma_deg: None,
        tz_roll_s: None,
        zeta: None,
        rate_per_s: None,
        c_s: 1.0,
    };
    let Some(angles) = capsize_angles(curve, lw, gm, theta_f) else {
        return Ok(Ok(out));
    };
    let (phi_s, a_plus, a_minus) = (angles.phi_s, angles.a_plus, angles.a_minus);
    let mut s = grid.wave_slope_spectrum(c.hs_m, c.tz_s)?;
    let gust = grid.gust_spectrum(u, KAPPA, lw, gm)?;
    for (a, b) in s.iter_mut().zip(&gust) {
        *a += b;
    }
    let resp = match roll_spectrum::equivalent_response(grid, &s, omega0, |amp| {
        damping.zeta(ctx, amp, omega0)
    }) {
        Ok(r) => r,
        Err(reason) => return Ok(Err(reason)),
    };
    let rate = roll_spectrum::exit_rate(&resp.moments, a_plus, a_minus);
    out.phi_s_deg = Some(phi_s.to_degrees());
    out.phi_el_plus_deg = Some((phi_s + a_plus).to_degrees());
    out.phi_el_minus_deg = Some((phi_s - a_minus).to_degrees());
    out.sigma_deg = Some(resp.moments.sigma().to_degrees());
    out.tz_roll_s = Some(resp.moments.tz());
    out.zeta = Some(resp.zeta);
    out.rate_per_s = Some(rate);
    out.c_s = roll_spectrum::probability_within(rate, T_EXP_S);
    Ok(Ok(out))
}

/// The steady heel and the capsize angles of a wind lever on a curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CapsizeAngles {
    /// φ_S (rad).
    pub phi_s: f64,
    /// φ_c+ (rad): the leeward limit (unstable intercept, θf or the curve's end).
    pub phi_c_plus: f64,
    /// φ_c− (rad): the windward limit.
    pub phi_c_minus: f64,
    /// φ_EL+ − φ_S = √(2·V+/GM) (rad).
    pub a_plus: f64,
    /// φ_S − φ_EL− = √(2·V−/GM) (rad).
    pub a_minus: f64,
}

/// φ_S, φ_c± and the equivalent linear distances a± of the wind lever
/// `lw` (m) on the curve (see the module), GM (m), θf (rad, a magnitude
/// on both sides); none when l_w never meets GZ (the wind alone capsizes
/// the ship).
pub(crate) fn capsize_angles(
    curve: &Curve,
    lw: f64,
    gm: f64,
    theta_f: Option<f64>,
) -> Option<CapsizeAngles> {
    let f = |ph: f64| curve.gz(ph) - lw;
    let phi_s = if f(0.0) <= 0.0 {
        curve.first(&f, 0.0, curve.hi(), |v| v >= 0.0)
    } else {
        curve.first(&f, 0.0, curve.lo(), |v| v <= 0.0)
    }?;
    let hi = theta_f.map_or(curve.hi(), |t| t.min(curve.hi()));
    let lo = theta_f.map_or(curve.lo(), |t| (-t).max(curve.lo()));
    let phi_cp = if phi_s >= hi {
        phi_s
    } else {
        curve.first(&f, phi_s + 1e-9, hi, |v| v < 0.0).unwrap_or(hi)
    };
    let phi_cm = if phi_s <= lo {
        phi_s
    } else {
        curve.first(&f, phi_s - 1e-9, lo, |v| v > 0.0).unwrap_or(lo)
    };
    let v_plus = (curve.area(phi_s, phi_cp) - lw * (phi_cp - phi_s)).max(0.0);
    // V− = ∫_{φ_S}^{φ_c−}(GZ − l_w) dφ = −∫_{φ_c−}^{φ_S}(GZ − l_w) dφ ≥ 0.
    let v_minus = (lw * (phi_s - phi_cm) - curve.area(phi_cm, phi_s)).max(0.0);
    Some(CapsizeAngles {
        phi_s,
        phi_c_plus: phi_cp,
        phi_c_minus: phi_cm,
        a_plus: (2.0 * v_plus / gm).sqrt(),
        a_minus: (2.0 * v_minus / gm).sqrt(),
    })
}

/// [`CapsizeAngles`] of the wind lever `lw_m` on the GZ table (heels in
/// deg from 0, or over both sides; GZ in m) as the wind sees it, with GM
/// (m) and θf (deg).
pub fn capsize_angles_of(
    heels_deg: &[f64],
    gz_m: &[f64],
    lw_m: f64,
    gm_m: f64,
    flooding_angle_deg: Option<f64>,
) -> Option<CapsizeAngles> {
    capsize_angles(
        &Curve::new(heels_deg, gz_m),
        lw_m,
        gm_m,
        flooding_angle_deg.map(f64::to_radians),
    )
}

fn sources(l: LevelResult) -> LevelResult {
    l.source("MSC.1/Circ.1627 2.2.3 (Level 2 of the dead ship condition), as recalled: C = Σ W·C_S ≤ R_DS0 over the scatter table")
        .source("[KMI]: the simplified Ikeda roll damping (capsize_roll::ikeda)")
        .source("Davenport (1961): the gust spectrum (capsize_roll::seas::wind)")
        .source("the hull's Froude–Krylov effective wave slope r(ω) (capsize_hydro::froude_krylov)")
        .source("Rice: the mean crossing rate of a Gaussian process")
        .unverified("R_DS0 = 0.06 and T_exp = 3600 s: as recalled, not checked against the Circular's text")
        .unverified("U_w = (Hs/0.06717)^(2/3) m/s: as recalled, not checked against the Circular's text")
        .unverified("the wind pressure at U taken as (504 Pa/(26 m/s)²)·U² and the lever rescaled from the file's lw1 at its pressure: a reconstruction, not the Circular's text")
        .unverified("the gusts by Davenport's spectrum with κ = 0.003, linearised δl = 2·l_w·u/U: as recalled, not checked against the Circular's text")
        .unverified("the capsize angles φ_EL± = φ_S ± √(2·V±/GM) (equal energy under a linear restoring of slope GM about φ_S, V± the barriers of GZ − l_w up to its unstable intercepts or θf): this project's reconstruction of the Circular's φ_EL, not its text")
        .unverified("the Ikeda damping linearised at φ_a = 2σ_φ (the significant amplitude) and ω0, iterated to a fixed point: a choice made here, not checked against the Circular's text")
        .unverified("the wave spectrum taken as Bretschneider (ITTC two-parameter) in (Hs, Tz): as recalled, not checked against the Circular's text")
}

/// Level 2 (see the module).
pub fn level2(
    ctx: &Context,
    case: &std::result::Result<WeatherCase, String>,
) -> Result<LevelResult> {
    Ok(level2_with_data(ctx, case)?.0)
}

/// What Level 2 computed, for the direct assessment beside it: every cell,
/// in the table's order, and the frequency grid of their spectra.
#[derive(Debug, Clone)]
pub(crate) struct Level2Data {
    pub(crate) cells: Vec<CellResult>,
    pub(crate) grid: Grid,
}

/// [`level2`] with its cells and grid when it was assessed.
pub(crate) fn level2_with_data(
    ctx: &Context,
    case: &std::result::Result<WeatherCase, String>,
) -> Result<(LevelResult, Option<Level2Data>)> {
    let na = |reason: String| {
        sources(LevelResult::not_assessed(
            Level::Two,
            INDEX,
            R_DS0,
            Sense::AtMost,
            reason,
        ))
    };
    let case = match case {
        Err(r) => return Ok((na(r.clone()), None)),
        Ok(c) => c,
    };
    let (all, damping, damping_note, grid) = match cells_with_grid(ctx, case)? {
        Err(r) => return Ok((na(r), None)),
        Ok((c, ..)) if c.is_empty() => {
            return Ok((na("the scatter table has no cells".into()), None));
        }
        Ok(c) => c,
    };
    // Summed in the table's order, whatever the threads.
    let c: f64 = all.iter().map(|c| c.weight * c.c_s).sum();
    let w: f64 = all.iter().map(|c| c.weight).sum();
    let mut l = LevelResult::assessed(Level::Two, INDEX, c, R_DS0, Sense::AtMost)
        .with(Intermediate::new(
            "cells",
            all.len() as f64,
            "",
            &format!("the cells of the scatter table {}", ctx.scatter.name),
        ))
        .with(Intermediate::new("ΣW", w, "", "the cells' weights' sum"))
        .with(Intermediate::new(
            "T_exp",
            T_EXP_S,
            "s",
            "exposure time of each sea state",
        ))
        .with(Intermediate::new(
            "T_φ",
            ctx.particulars.roll_period_s.unwrap_or_default(),
            "s",
            "natural roll period",
        ))
        .with(Intermediate::new(
            "GM",
            ctx.particulars.gm_m,
            "m",
            "upright GM (free surfaces corrected)",
        ))
        .with(Intermediate::new(
            "lw1",
            case.page.wind.lw1_m,
            "m",
            &format!(
                "the file's wind lever at P = {} Pa",
                case.page.wind.pressure_pa
            ),
        ));
    if let Some(note) = &damping_note {
        l.reason = Some(format!("note: {note}"));
    } else if let Some(t) = ctx.particulars.roll_period_s {
        let w = roll_spectrum::ikeda_warnings(ctx, 10.0, std::f64::consts::TAU / t);
        if !w.is_empty() {
            l.reason = Some(format!("note: {}", w.join("; ")));
        }
    }
    let zeta_note = format!("equivalent linear damping ratio ({})", damping.words());
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by(|&a, &b| (all[b].weight * all[b].c_s).total_cmp(&(all[a].weight * all[a].c_s)));
    for (rank, &i) in order.iter().take(WORST_CELLS).enumerate() {
        let k = all[i];
        let tag = format!("cell {} (Hs {} m, Tz {} s)", rank + 1, k.hs_m, k.tz_s);
        let n = rank + 1;
        let rows: [(String, Option<f64>, &str, &str); 11] = [
            (format!("W[{n}]"), Some(k.weight), "", &tag),
            (
                format!("C_S[{n}]"),
                Some(k.c_s),
                "",
                "short-term capsize probability in T_exp (1 when the wind alone capsizes the ship)",
            ),
            (
                format!("U_w[{n}]"),
                Some(k.wind_m_s),
                "m/s",
                "mean wind speed",
            ),
            (
                format!("l_w[{n}]"),
                Some(k.lever_m),
                "m",
                "steady wind lever",
            ),
            (format!("φ_S[{n}]"), k.phi_s_deg, "deg", "steady wind heel"),
            (
                format!("φ_EL+[{n}]"),
                k.phi_el_plus_deg,
                "deg",
                "leeward capsize angle, equivalent linear",
            ),
            (
                format!("φ_EL−[{n}]"),
                k.phi_el_minus_deg,
                "deg",
                "windward capsize angle, equivalent linear",
            ),
            (
                format!("σ_φ[{n}]"),
                k.sigma_deg,
                "deg",
                "roll standard deviation",
            ),
            (
                format!("T_z,φ[{n}]"),
                k.tz_roll_s,
                "s",
                "roll zero-upcrossing period",
            ),
            (format!("ζ[{n}]"), k.zeta, "", &zeta_note),
            (
                format!("ν[{n}]"),
                k.rate_per_s,
                "1/s",
                "rate of leaving (φ_EL−, φ_EL+)",
            ),
        ];
        for (symbol, v, unit, note) in rows {
            if let Some(v) = v {
                l = l.with(Intermediate::new(&symbol, v, unit, note));
            }
        }
    }
    Ok((sources(l), Some(Level2Data { cells: all, grid })))
}
