//! Level 2 of pure loss of stability: CR1 and CR2 over the wave cases (as
//! recalled; see [`super`]).
//!
//! In each wave case i (λ_i, H_i, a following sea) the crest is put at
//! x_G + j·λ_i/10, j = 0…9, and at each position the free-trim GZ curve in
//! the wave is computed every [`HEEL_STEP_DEG`] from 0 to [`HEEL_MAX_DEG`] (to the
//! side G leans to: port unless TCG < 0), then:
//!
//! - φ_v: the first heel where GZ falls through zero after being positive
//!   (0 when it is nowhere positive), refined on the exact in-wave curve;
//! - φ_s: the first heel where GZ reaches the heeling lever R_PL3, refined
//!   likewise.
//!
//! The case's φ_v,i is the least over the positions and its φ_s,i the
//! largest: the worst position decides, per criterion (a choice made here:
//! the Circular's wording on how the positions combine was not available).
//! Each refined angle starts from the cubic through the table's four
//! nearest points and is confirmed on the exact curve by one balanced run
//! over the estimate ± [`ROOT_TOL_DEG`]/2, warm-started at the table's
//! trim; the Illinois iteration on the exact curve takes over when that
//! run does not bracket the root.
//! C1_i = [φ_v,i < 30°], C2_i = [φ_s,i > R_PL2]; a lever that GZ does not
//! reach over the heels computed counts as φ_s beyond them, so C2_i = 1.
//! The (case, position) curves run in parallel and are collected in order;
//! the sums are serial, so the result is the same whatever the number of
//! threads.

use super::level1::orientation;
use super::{
    CRESTS, PHI_V_MIN_DEG, R_PL0, R_PL2_OTHER_DEG, R_PL2_PASSENGER_DEG, SOURCE, heeling_lever_m,
    not_assessed,
};
use crate::error::Result;
use crate::sgisc::wave_cases::{self, WaveCase};
use crate::sgisc::{Context, Intermediate, Level, LevelResult, Sense};
use capsize_hydro::free_trim::BalanceSolver;
use capsize_hydro::wave::{RegularWave, SurfaceFit, WaveOptions};
use capsize_hydro::{Axis, Hull, HydroError, Loading, Orientation};
use capsize_roll::numerics::illinois;
use rayon::prelude::*;
use serde::Serialize;

/// The heel step of the in-wave GZ tables (deg); the angles that decide
/// are refined on the exact curve between the steps.
pub const HEEL_STEP_DEG: f64 = 2.5;

/// The last heel of the in-wave GZ tables (deg): beyond both standards
/// (30° and R_PL2), so that every verdict is decided within the table; a
/// φ_v beyond it is reported as the lower bound 40°.
pub const HEEL_MAX_DEG: f64 = 40.0;

/// The tolerance of the refined angles φ_v and φ_s (deg).
pub const ROOT_TOL_DEG: f64 = 1e-3;

/// The panels per wavelength M of the piecewise-linear wave surface of
/// Level 2, mean-matched ([`SurfaceFit::Mean`]: every strip has the
/// sinusoid's mean elevation, so the cap's integrals converge at third
/// order in 1/M). At 32 it is more accurate on the values the criteria use
/// (GZ, φ_v, φ_s) than the interpolant ([`SurfaceFit::Nodes`]) at 128, at a
/// quarter of the strips (`tests/app/sgisc_pure_loss_fit.rs` compares both with
/// M = 2048); the default's 1e-6 of the volume needs hundreds of panels in
/// the short waves of the first cases and costs as many strips per
/// triangle.
pub const PANELS_PER_WAVELENGTH: usize = 32;

/// The wave options of Level 2: [`PANELS_PER_WAVELENGTH`] mean-matched
/// panels and the Krylov–Dargnies stepping along the heels (its balance is
/// converged on the same residuals as Newton's).
pub fn wave_options() -> WaveOptions {
    WaveOptions {
        panels_per_wavelength: Some(PANELS_PER_WAVELENGTH),
        solver: BalanceSolver::Krylov,
        smith: false,
        fit: SurfaceFit::Mean,
    }
}

/// One crest position of one wave case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrestResult {
    /// The crest position x_c (m, ship x).
    pub crest_m: f64,
    /// φ_v (deg): the first heel where GZ falls through zero after being
    /// positive; 0 when GZ is nowhere positive over the balanced heels;
    /// `None` when it is still positive at the last balanced heel.
    pub phi_v_deg: Option<f64>,
    /// φ_s (deg): the first heel where GZ reaches the heeling lever; `None`
    /// without a lever (no service speed) or when not reached by the last
    /// balanced heel.
    pub phi_s_deg: Option<f64>,
    /// The last heel of the balanced run from upright (deg):
    /// [`HEEL_MAX_DEG`] unless the hull stops balancing before.
    pub last_heel_deg: f64,
}

/// One wave case over its crest positions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    /// The case's number i (from 1).
    pub number: usize,
    /// Its weight, length and height.
    pub case: WaveCase,
    /// R_PL3 (m), when the service speed is known.
    pub lever_m: Option<f64>,
    /// Each crest position.
    pub crests: Vec<CrestResult>,
    /// φ_v,i (deg): the least over the positions; `None` when every
    /// position's is beyond its last heel.
    pub phi_v_deg: Option<f64>,
    /// The crest position of φ_v,i (m).
    pub phi_v_crest_m: f64,
    /// φ_s,i (deg): the largest over the positions; `None` when some
    /// position's lies beyond its last heel (or without a lever).
    pub phi_s_deg: Option<f64>,
    /// The crest position of φ_s,i (m).
    pub phi_s_crest_m: f64,
    /// C1_i = [φ_v,i < 30°].
    pub c1: bool,
    /// C2_i = [φ_s,i > R_PL2]; `None` without a lever.
    pub c2: Option<bool>,
}

/// R_PL2 (deg) for the ship type of `ctx`.
pub fn r_pl2_deg(ctx: &Context) -> f64 {
    if ctx.inputs.passenger {
        R_PL2_PASSENGER_DEG
    } else {
        R_PL2_OTHER_DEG
    }
}

/// The wave cases of `ctx` and the line on their source: the recalled
/// table with the default scatter table, else those built from the user's.
pub fn cases_of(ctx: &Context) -> (Vec<WaveCase>, String) {
    match &ctx.inputs.scatter {
        None => (wave_cases::wave_cases(), wave_cases::UNVERIFIED.into()),
        Some(_) => (
            wave_cases::wave_cases_of(&ctx.scatter),
            format!(
                "the wave cases are built from the scatter table {:?} by the rules that rebuild the Circular's recalled table from Rec. 34 (W = Tz marginal, λ = g(1.0866·Tz)²/2π, H = 1.4·E[Hs|Tz]): a reconstruction, not the Circular's text",
                ctx.scatter.name
            ),
        ),
    }
}

/// Every wave case of `cases` at its [`CRESTS`] positions for the condition
/// of `ctx` (see the module). The inner `Err` says, in words, which case
/// and position could not be judged and why (the hull does not balance in
/// that wave, or stops balancing before the heels that decide); the outer
/// one is a failure of the ship itself.
pub fn wave_case_results(
    ctx: &Context,
    cases: &[WaveCase],
) -> Result<std::result::Result<Vec<CaseResult>, String>> {
    let hull = ctx.hull();
    let load = ctx.ship.hydro_loading()?;
    let side = if load.g.y < 0.0 { -1.0 } else { 1.0 };
    let fr = ctx.particulars.froude_number;
    let d_full = ctx.particulars.draught_full_m;
    let r_pl2 = r_pl2_deg(ctx);
    let o = orientation();
    let tasks: Vec<(usize, usize)> = (0..cases.len())
        .flat_map(|i| (0..CRESTS).map(move |j| (i, j)))
        .collect();
    let crest_of = |i: usize, j: usize| load.g.x + cases[i].length_m * j as f64 / CRESTS as f64;
    let lever_of = |c: &WaveCase| fr.map(|f| heeling_lever_m(c.height_m, c.length_m, d_full, f));
    let results: Vec<std::result::Result<CrestResult, String>> = tasks
        .par_iter()
        .map(|&(i, j)| {
            let c = &cases[i];
            let x_c = crest_of(i, j);
            let what = || {
                format!(
                    "wave case {} (λ = {:.3} m, H = {:.3} m), crest at x = {x_c:.3} m",
                    i + 1,
                    c.length_m,
                    c.height_m
                )
            };
            let wave = RegularWave::new(c.length_m, c.height_m, 0.0)
                .map_err(|e| format!("{}: {e}", what()))?;
            crest(hull, &load, &o, &wave, x_c, side, lever_of(c))
                .map_err(|e| format!("{}: {e}", what()))
        })
        .collect();
    let mut out = Vec::with_capacity(cases.len());
    let mut it = results.into_iter();
    for (i, c) in cases.iter().enumerate() {
        let mut crests = Vec::with_capacity(CRESTS);
        for _ in 0..CRESTS {
            match it.next() {
                Some(Ok(r)) => crests.push(r),
                Some(Err(reason)) => return Ok(Err(reason)),
                None => return Ok(Err("a crest position was not computed".into())),
            }
        }
        let lever = lever_of(c);
        // Undecided positions: the run stops before the standard is passed.
        for r in &crests {
            let place = || {
                format!(
                    "wave case {} (λ = {:.3} m, H = {:.3} m), crest at x = {:.3} m",
                    i + 1,
                    c.length_m,
                    c.height_m,
                    r.crest_m
                )
            };
            if r.phi_v_deg.is_none() && r.last_heel_deg < PHI_V_MIN_DEG {
                return Ok(Err(format!(
                    "{}: the hull balances only up to {} deg with GZ still positive, short of the {PHI_V_MIN_DEG} deg that C1 needs",
                    place(),
                    r.last_heel_deg
                )));
            }
            if lever.is_some() && r.phi_s_deg.is_none() && r.last_heel_deg <= r_pl2 {
                return Ok(Err(format!(
                    "{}: the hull balances only up to {} deg, GZ below R_PL3 there, short of R_PL2 = {r_pl2} deg that C2 needs",
                    place(),
                    r.last_heel_deg
                )));
            }
        }
        let (mut phi_v, mut phi_v_at) = (None::<f64>, crests[0].crest_m);
        for r in &crests {
            if let Some(v) = r.phi_v_deg
                && phi_v.is_none_or(|m| v < m)
            {
                (phi_v, phi_v_at) = (Some(v), r.crest_m);
            }
        }
        let (mut phi_s, mut phi_s_at) = (Some(f64::NEG_INFINITY), crests[0].crest_m);
        for r in &crests {
            match (r.phi_s_deg, phi_s) {
                (None, Some(_)) => (phi_s, phi_s_at) = (None, r.crest_m),
                (Some(s), Some(m)) if s > m => (phi_s, phi_s_at) = (Some(s), r.crest_m),
                _ => {}
            }
        }
        if lever.is_none() {
            phi_s = None;
        }
        out.push(CaseResult {
            number: i + 1,
            case: *c,
            lever_m: lever,
            c1: phi_v.is_some_and(|v| v < PHI_V_MIN_DEG),
            c2: lever.map(|_| phi_s.is_none_or(|s| s > r_pl2)),
            crests,
            phi_v_deg: phi_v,
            phi_v_crest_m: phi_v_at,
            phi_s_deg: phi_s,
            phi_s_crest_m: phi_s_at,
        });
    }
    Ok(Ok(out))
}

/// The balance's orientation started at the trim `trim_rad` (a warm
/// start from a neighbouring balanced heel; the balance itself is the
/// same, about the y axis).
fn started_at(trim_rad: f64) -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: trim_rad,
        psi: 0.0,
    }
}

/// GZ (m) seen from `side` at the heels `phi_deg` (increasing, ≥ 0) with
/// the crest at `x_c`: one balanced run, started at the trim `trim_rad`;
/// `None` when some heel does not balance.
#[allow(clippy::too_many_arguments)]
fn gz_run(
    hull: &Hull,
    load: &Loading,
    wave: &RegularWave,
    x_c: f64,
    side: f64,
    phi_deg: &[f64],
    trim_rad: f64,
) -> Result<Option<Vec<f64>>> {
    let asked: Vec<f64> = if side > 0.0 {
        phi_deg.to_vec()
    } else {
        phi_deg.iter().rev().map(|h| -h).collect()
    };
    let c = hull.gz_in_wave(
        load,
        &asked,
        &started_at(trim_rad),
        wave,
        x_c,
        &wave_options(),
    )?;
    let mut out = Vec::with_capacity(phi_deg.len());
    for k in 0..phi_deg.len() {
        let p = &c.points[if side > 0.0 { k } else { phi_deg.len() - 1 - k }];
        match (p.balanced, p.gz_m) {
            (true, Some(g)) => out.push(side * g),
            _ => return Ok(None),
        }
    }
    Ok(Some(out))
}

/// The in-wave GZ table of one crest position: heels (deg), GZ seen from
/// the side (m) and the balanced trims (rad) over the balanced run from
/// upright.
struct Table<'a> {
    heels: &'a [f64],
    gz: &'a [f64],
    trim: &'a [f64],
}

impl Table<'_> {
    /// The root in (heels[k−1], heels[k]) of the cubic through the table's
    /// four points of GZ − `lever` around it (three or two at the table's
    /// ends; the ends' values have opposite signs): the estimate the exact
    /// curve refines.
    fn estimate(&self, lever: f64, k: usize) -> Result<f64> {
        let n = self.gz.len();
        let hi = (k + 1).min(n - 1);
        let lo = hi.saturating_sub(3).min(k - 1);
        let (xs, ys): (Vec<f64>, Vec<f64>) = (lo..=hi)
            .map(|i| (self.heels[i], self.gz[i] - lever))
            .unzip();
        let p = |x: f64| {
            (0..xs.len())
                .map(|i| {
                    let w: f64 = (0..xs.len())
                        .filter(|&j| j != i)
                        .map(|j| (x - xs[j]) / (xs[i] - xs[j]))
                        .product();
                    w * ys[i]
                })
                .sum::<f64>()
        };
        let (a, b) = (
            (self.heels[k - 1], self.gz[k - 1] - lever),
            (self.heels[k], self.gz[k] - lever),
        );
        Ok(illinois(|x| Ok(Some((p(x), ()))), a, b, (), 1e-9, 100)?.root)
    }
}

/// The heel (deg) in (heels[k−1], heels[k]) where GZ − `lever` vanishes on
/// the exact in-wave curve, to [`ROOT_TOL_DEG`]: the table's cubic estimate
/// x̂ ([`Table::estimate`]), then the exact curve at x̂ ± tol/2 in one
/// balanced run warm-started at the nearer table heel's trim; when those
/// bracket the root, the end where |GZ − lever| is smaller; otherwise the
/// Illinois iteration on the exact curve over the part of the bracket left.
fn refine(
    table: &Table,
    lever: f64,
    k: usize,
    run: impl Fn(&[f64], f64) -> Result<Option<Vec<f64>>>,
) -> Result<f64> {
    let a = (table.heels[k - 1], table.gz[k - 1] - lever);
    let b = (table.heels[k], table.gz[k] - lever);
    let x = table.estimate(lever, k)?;
    let trim = table.trim[if x - a.0 <= b.0 - x { k - 1 } else { k }];
    let d = 0.5 * ROOT_TOL_DEG;
    let (xa, xb) = ((x - d).max(a.0), (x + d).min(b.0));
    let unbalanced = |h: f64| -> crate::error::CapsizeError {
        HydroError::Unbalanced {
            from_deg: h,
            to_deg: h,
        }
        .into()
    };
    let (a, b) = match run(&[xa, xb], trim)? {
        Some(g) => {
            let (fa, fb) = (g[0] - lever, g[1] - lever);
            if fa == 0.0 || fb == 0.0 || (fa < 0.0) != (fb < 0.0) {
                return Ok(if fa.abs() <= fb.abs() { xa } else { xb });
            }
            if (fa < 0.0) == (a.1 < 0.0) {
                ((xb, fb), b)
            } else {
                (a, (xa, fa))
            }
        }
        None => (a, b),
    };
    let mut failure = None;
    let r = illinois(
        |phi: f64| match run(&[phi.to_degrees()], trim) {
            Ok(Some(g)) => Ok(Some((g[0] - lever, ()))),
            Ok(None) => {
                failure = Some(unbalanced(phi.to_degrees()));
                Ok(None)
            }
            Err(e) => {
                failure = Some(e);
                Ok(None)
            }
        },
        (a.0.to_radians(), a.1),
        (b.0.to_radians(), b.1),
        (),
        ROOT_TOL_DEG.to_radians(),
        100,
    )?;
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(r.best_end().to_degrees())
}

/// φ_v and φ_s at one crest position (see the module).
fn crest(
    hull: &Hull,
    load: &Loading,
    o: &Orientation,
    wave: &RegularWave,
    x_c: f64,
    side: f64,
    lever: Option<f64>,
) -> Result<CrestResult> {
    let n = (HEEL_MAX_DEG / HEEL_STEP_DEG).round() as usize;
    let heels: Vec<f64> = (0..=n).map(|k| k as f64 * HEEL_STEP_DEG).collect();
    let asked: Vec<f64> = if side > 0.0 {
        heels.clone()
    } else {
        heels.iter().rev().map(|h| -h).collect()
    };
    let curve = hull.gz_in_wave(load, &asked, o, wave, x_c, &wave_options())?;
    let mut g = Vec::with_capacity(n + 1);
    let mut trim = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let p = &curve.points[if side > 0.0 { k } else { n - k }];
        match (p.balanced, p.gz_m) {
            (true, Some(v)) => {
                g.push(side * v);
                trim.push(o.theta0 + p.trim_deg.unwrap_or(0.0).to_radians());
            }
            _ => break,
        }
    }
    if g.is_empty() {
        return Err(HydroError::Unbalanced {
            from_deg: 0.0,
            to_deg: 0.0,
        }
        .into());
    }
    let last = heels[g.len() - 1];
    let table = Table {
        heels: &heels,
        gz: &g,
        trim: &trim,
    };
    let run = |phi: &[f64], t: f64| gz_run(hull, load, wave, x_c, side, phi, t);
    // φ_v: the first fall through zero after GZ has been positive.
    let mut phi_v = None;
    let mut positive = false;
    for k in 0..g.len() {
        if g[k] > 0.0 {
            positive = true;
        } else if positive {
            phi_v = Some(if g[k] == 0.0 {
                heels[k]
            } else {
                refine(&table, 0.0, k, run)?
            });
            break;
        }
    }
    if !positive {
        if g.len() <= n {
            // Nowhere positive, but the run stops short: undecided.
            return Err(HydroError::Unbalanced {
                from_deg: side * (last + HEEL_STEP_DEG),
                to_deg: side * HEEL_MAX_DEG,
            }
            .into());
        }
        phi_v = Some(0.0);
    }
    // φ_s: the first heel where GZ reaches the lever.
    let phi_s = match lever {
        None => None,
        Some(l) => match g.iter().position(|&v| v >= l) {
            None => None,
            Some(0) => Some(0.0),
            Some(k) if g[k] == l => Some(heels[k]),
            Some(k) => Some(refine(&table, l, k, run)?),
        },
    };
    Ok(CrestResult {
        crest_m: x_c,
        phi_v_deg: phi_v,
        phi_s_deg: phi_s,
        last_heel_deg: last,
    })
}

const INDEX: &str = "max(CR1, CR2)";

/// Level 2 for the condition of `ctx`.
pub(super) fn assess(ctx: &Context) -> Result<LevelResult> {
    let (cases, table_line) = cases_of(ctx);
    let r_pl2 = r_pl2_deg(ctx);
    let sources = |l: LevelResult| {
        l.source(format!("{SOURCE}: Level 2, CR1 = Σ W_i·C1_i (C1_i = 1 when φ_v < 30°), CR2 = Σ W_i·C2_i (C2_i = 1 when φ_s under R_PL3 = 8·(H_i/λ_i)·d_full·Fn² exceeds R_PL2 = 15° for a passenger ship, 25° otherwise), not vulnerable when max(CR1, CR2) < R_PL0 = 0.06"))
            .source("the wave cases: crate::sgisc::wave_cases")
            .unverified(table_line.clone())
            .unverified("R_PL0 = 0.06, the 30° of C1 and R_PL2 = 15°/25°: as recalled, not checked against the Circular's text")
            .unverified("R_PL3 = 8·(H_i/λ_i)·d_full·Fn²: as recalled and uncertain (the Froude number's power and whether H_i/λ_i or H_i/L), not checked against the Circular's text")
            .unverified("the crest positions x_G + j·λ_i/10, j = 0…9, a following sea, and the worst position deciding per criterion (least φ_v, largest φ_s): as recalled and decided here, not checked against the Circular's text")
            .unverified(format!("the wave surface is resolved by {PANELS_PER_WAVELENGTH} mean-matched panels per wavelength (each strip with the sinusoid's mean elevation; pointwise error ≤ {:.1e} of the amplitude): a choice made here for speed", SurfaceFit::Mean.max_error(PANELS_PER_WAVELENGTH)))
            .unverified("a lever that GZ does not reach over the heels computed (0–40°) counts as φ_s > R_PL2 (C2_i = 1): a choice made here")
    };
    let results = match wave_case_results(ctx, &cases)? {
        Ok(r) => r,
        Err(reason) => {
            return Ok(sources(not_assessed(
                Level::Two,
                INDEX,
                R_PL0,
                Sense::AtMost,
                format!("the hull could not be judged in a wave case: {reason}"),
            )));
        }
    };
    // Serial sums, in the cases' order.
    let mut cr1 = 0.0;
    let mut cr2 = Some(0.0);
    for r in &results {
        if r.c1 {
            cr1 += r.case.weight;
        }
        cr2 = match (cr2, r.c2) {
            (Some(s), Some(true)) => Some(s + r.case.weight),
            (Some(s), Some(false)) => Some(s),
            _ => None,
        };
    }
    let mut level = match cr2 {
        Some(cr2) => LevelResult::assessed(Level::Two, INDEX, cr1.max(cr2), R_PL0, Sense::AtMost),
        None if cr1 >= R_PL0 => {
            let mut l = LevelResult::assessed(Level::Two, INDEX, cr1, R_PL0, Sense::AtMost);
            l.reason = Some(format!(
                "CR2 is not computed without the service speed (R_PL3 needs Fn); CR1 = {cr1:.6} ≥ R_PL0 = {R_PL0} alone makes max(CR1, CR2) ≥ R_PL0: the index shown is CR1, a lower bound"
            ));
            l
        }
        None => not_assessed(
            Level::Two,
            INDEX,
            R_PL0,
            Sense::AtMost,
            format!(
                "CR2 needs the service speed ([sgisc] service_speed_kn: R_PL3 needs Fn); CR1 = {cr1:.6} < R_PL0 = {R_PL0} alone does not decide"
            ),
        ),
    };
    level = sources(level).with(Intermediate::new("CR1", cr1, "", "Σ W_i·C1_i"));
    if let Some(cr2) = cr2 {
        level = level.with(Intermediate::new("CR2", cr2, "", "Σ W_i·C2_i"));
    }
    level = level
        .with(Intermediate::new(
            "R_PL2",
            r_pl2,
            "deg",
            if ctx.inputs.passenger {
                "passenger ship"
            } else {
                "not a passenger ship"
            },
        ))
        .with(Intermediate::new(
            "d_full",
            ctx.particulars.draught_full_m,
            "m",
            "the full-load draught in R_PL3",
        ));
    for r in &results {
        let i = r.number;
        level = level
            .with(Intermediate::new(
                &format!("W_{i}"),
                r.case.weight,
                "",
                "the wave case's weight",
            ))
            .with(Intermediate::new(
                &format!("λ_{i}"),
                r.case.length_m,
                "m",
                "its wave length",
            ))
            .with(Intermediate::new(
                &format!("H_{i}"),
                r.case.height_m,
                "m",
                "its wave height",
            ));
        if let Some(l) = r.lever_m {
            level = level.with(Intermediate::new(
                &format!("R_PL3,{i}"),
                l,
                "m",
                "8·(H_i/λ_i)·d_full·Fn²",
            ));
        }
        let last = r
            .crests
            .iter()
            .map(|c| c.last_heel_deg)
            .fold(f64::INFINITY, f64::min);
        level = match r.phi_v_deg {
            Some(v) => level.with(Intermediate::new(&format!("φ_v,{i}"), v, "deg", "the least angle of vanishing stability over the crest positions")),
            None => level.with(Intermediate::new(&format!("φ_v,{i}"), last, "deg", "a lower bound: GZ is still positive at this last heel computed, at every crest position")),
        };
        level = level.with(Intermediate::new(
            &format!("x_c(φ_v,{i})"),
            r.phi_v_crest_m,
            "m",
            "its crest position",
        ));
        if r.lever_m.is_some() {
            level = match r.phi_s_deg {
                Some(s) => level.with(Intermediate::new(&format!("φ_s,{i}"), s, "deg", "the largest angle of heel under R_PL3 over the crest positions")),
                None => level.with(Intermediate::new(&format!("φ_s,{i}"), last, "deg", "a lower bound: GZ stays below R_PL3 up to this last heel computed at some crest position")),
            };
            level = level.with(Intermediate::new(
                &format!("x_c(φ_s,{i})"),
                r.phi_s_crest_m,
                "m",
                "its crest position",
            ));
        }
        level = level.with(Intermediate::new(
            &format!("C1_{i}"),
            f64::from(u8::from(r.c1)),
            "",
            "1 when φ_v,i < 30°",
        ));
        if let Some(c2) = r.c2 {
            level = level.with(Intermediate::new(
                &format!("C2_{i}"),
                f64::from(u8::from(c2)),
                "",
                "1 when φ_s,i > R_PL2",
            ));
        }
    }
    Ok(level)
}
