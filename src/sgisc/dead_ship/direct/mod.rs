//! The direct assessment of the dead ship condition (issue 23, item 3):
//! the capsize rate of each sea state of Level 2 by the irregular-seas
//! machinery of issue 21 ([`crate::seas`]), the short-term probability in
//! Level 2's exposure and the long-term index C_direct = Σ W·C_S,direct
//! with an interval, beside the two levels.
//!
//! **The same ship, condition and seas as Level 2.** Per cell (Hs, Tz, W)
//! the roll equation is Level 2's, kept nonlinear:
//!
//! ```text
//! φ̈ + 2ζω0·φ̇ + ω0²·GZ(φ)/GM = ω0²·(l_w/GM + α(t) + δl(t)/GM)
//! ```
//!
//! with GZ the curve as the wind sees it (Level 2's Hermite interpolant of
//! the booklet's curve, [`super::level2`]), ω0 = 2π/T_φ, ζ the cell's
//! equivalent linear damping of Level 2 (Ikeda at its fixed point, or the
//! file's), l_w the cell's steady wind lever from U_w(Hs), and α + δl/GM
//! the effective wave slope and the gusts with Level 2's spectrum
//! S(ω) = r(ω)²·(ω²/g)²·S_ζζ(ω) + (2·l_w/(U·GM))²·S_u(ω) on its grid.
//! Scaled by x = φ/φ_s, τ = ω0·t (φ_s the curve's vanishing angle, or its
//! last heel): R(x) = GZ(φ_s·x)/(GM·φ_s), B = l_w/(GM·φ_s) and the forcing
//! spectrum S_F(Ω) = ω0·S(ω0·Ω)/φ_s² (one-sided, per unit Ω), tabulated on
//! Level 2's grid over the band holding all but [`BAND_TAIL`] of each
//! end's share of Level 2's linear roll variance. Capsize is the roll
//! leaving (φ_c−, φ_c+), the windward and leeward limits of Level 2 (the
//! intercepts of GZ with l_w beyond φ_S, or θf, or the curve's ends), not
//! Level 2's equivalent linear φ_EL±.
//!
//! **The rate.** Brute-force Monte Carlo ([`crate::seas::cell`]: jittered
//! components with Rayleigh amplitudes, so that the excitation is Gaussian
//! as Level 2's spectrum assumes (equal amplitudes give lighter tails and
//! too few capsizes), counter-based streams, exact Poisson intervals),
//! both sides;
//! where it sees fewer than [`MIN_EVENTS`] capsizes, the split-time method
//! on the same realisations (leeward side only: its intermediate angle lies
//! between φ_S and φ_c+; the windward barrier is the higher one under a
//! steady wind), unless it fails, when brute force's interval (an upper
//! bound if it saw none) stands. C_S = 1 − exp(−λ·T_exp), T_exp = 1 h.
//! A cell whose wind alone capsizes the ship has C_S = 1 exactly, as in
//! Level 2.
//!
//! **Affordable by default.** The cells are taken in decreasing order of
//! Level 2's W·C_S until they carry `coverage` of Level 2's C (excluding
//! the exact cells), at most `cells` of them; cells with Level 2's C_S
//! below [`FLOOR`] are never simulated (no simulation could observe them).
//! The cells not simulated enter C_direct at their Level 2 value and its
//! upper bound with it, its lower bound with 0; the method text says so.
//!
//! The work is split as Dask does it: [`plan`] (data, serde), one
//! [`run_cell`] per sea state (bitwise the same on any machine or thread
//! count) and [`combine`]; [`run`] does all three here.

use super::super::roll_spectrum;
use super::super::{DirectAssessment, FailureMode, LevelResult, SgiscPage, Verdict};
use super::WeatherCase;
use super::level2::{self, Curve, Level2Data, T_EXP_S};
use crate::error::{CapsizeError, Result};
use crate::seas::{self, BruteForce, CellLabel, CellSettings, SeasMethod, SplitTimeAnswer, Target};
use crate::sgisc::Context;
use crate::spec::sgisc::DirectDeadShipSettings;
use capsize_roll::seas::split_time::{Metric, TailModel};
use capsize_roll::seas::{Amplitudes, ForcingSpectrum, Synthesis};
use capsize_roll::{Damping, Forcing, Model, Restoring, TabulatedGz};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

mod combine;
pub use combine::{Conservatism, combine, comparison, conservatism};

/// Brute force decides a cell when it sees at least this many capsizes;
/// with fewer, split-time is run.
pub const MIN_EVENTS: u64 = 10;
/// Cells whose Level 2 C_S lies below this are never simulated.
pub const FLOOR: f64 = 1e-12;
/// Natural periods of each realisation after its transient (at most).
pub const RECORD_PERIODS: f64 = 400.0;
/// The transient discarded, natural periods.
pub const TRANSIENT_PERIODS: f64 = 20.0;
/// Split-time's intermediate angle: this fraction of the way from φ_S to
/// φ_c+.
pub const SPLIT_FRACTION: f64 = 0.5;
/// The share of Level 2's linear roll variance left out of the band at
/// each end.
pub const BAND_TAIL: f64 = 5e-4;

/// One sea state to simulate: Level 2's cell and what the roll equation
/// takes from it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellJob {
    /// The cell's index in the scatter table.
    pub cell: usize,
    /// Hs (m).
    pub hs_m: f64,
    /// Tz (s).
    pub tz_s: f64,
    /// W.
    pub weight: f64,
    /// Level 2's C_S.
    pub c_s_level2: f64,
    /// l_w (m).
    pub lever_m: f64,
    /// Level 2's equivalent linear ζ.
    pub zeta: f64,
    /// φ_S (rad).
    pub phi_s_rad: f64,
    /// φ_c− (rad): the windward capsize angle.
    pub phi_c_minus_rad: f64,
    /// φ_c+ (rad): the leeward capsize angle.
    pub phi_c_plus_rad: f64,
    /// ω (rad/s) of Level 2's grid over the band.
    pub omega_rad_s: Vec<f64>,
    /// S(ω) of α + δl/GM there (rad²·s).
    pub excitation: Vec<f64>,
    /// The share of Level 2's linear roll variance inside the band.
    pub band_variance_fraction: f64,
}

/// The cells the direct assessment does not simulate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NotRun {
    /// How many.
    pub cells: usize,
    /// How many of them lie below [`FLOOR`].
    pub below_floor: usize,
    /// Σ W·C_S of Level 2 over them.
    pub level2_sum: f64,
}

/// The direct assessment of one condition made ready: everything the
/// cells need, as data (a Dask task receives it as JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DirectPlan {
    /// The settings.
    pub settings: DirectDeadShipSettings,
    /// The curve's heels (rad, both sides).
    pub heels_rad: Vec<f64>,
    /// GZ there (m).
    pub gz_m: Vec<f64>,
    /// dGZ/dφ of the Hermite interpolant there (m/rad).
    pub slopes_m: Vec<f64>,
    /// GM (m).
    pub gm_m: f64,
    /// ω0 (rad/s).
    pub omega0_rad_s: f64,
    /// The angle scale φ_s of x = φ/φ_s (rad).
    pub phi_scale_rad: f64,
    /// The cells to simulate, in decreasing order of Level 2's W·C_S.
    pub jobs: Vec<CellJob>,
    /// The weights of the cells whose wind alone capsizes the ship (C_S = 1).
    pub exact_weights: Vec<f64>,
    /// The cells not simulated.
    pub not_run: NotRun,
    /// The cells of the table.
    pub table_cells: usize,
    /// Σ W·C_S of Level 2 over the cells that are not exact.
    pub level2_simulable: f64,
    /// Level 1's verdict: pass (true), fail (false), not assessed (none).
    pub level1_pass: Option<bool>,
    /// Level 2's C, when assessed.
    pub level2_index: Option<f64>,
    /// Whose damping, in words.
    pub damping: String,
}

/// One simulated sea state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DirectCell {
    /// The cell's index in the scatter table.
    pub cell: usize,
    /// Hs (m).
    pub hs_m: f64,
    /// Tz (s).
    pub tz_s: f64,
    /// W.
    pub weight: f64,
    /// Level 2's C_S.
    pub c_s_level2: f64,
    /// Which estimate decides: brute force or split-time.
    pub method: SeasMethod,
    /// λ per hour (none: brute force saw no capsize and split-time gave
    /// none; then only the upper end bounds it).
    pub rate_per_h: Option<f64>,
    /// The 95% interval of λ per hour.
    pub lower_per_h: f64,
    /// Upper end.
    pub upper_per_h: f64,
    /// C_S,direct = 1 − exp(−λ·T_exp) (none with λ).
    pub c_s: Option<f64>,
    /// At the interval's lower end.
    pub c_s_lower: f64,
    /// At the upper end.
    pub c_s_upper: f64,
    /// The realisations.
    pub realisations: usize,
    /// The transient discarded (natural periods): [`TRANSIENT_PERIODS`],
    /// or 0 when nearly every realisation capsized within it.
    pub transient_periods: f64,
    /// The realisations' band [Ω_lo, Ω_hi].
    pub band: (f64, f64),
    /// The share of Level 2's linear roll variance in the band.
    pub band_variance_fraction: f64,
    /// The brute-force answer.
    pub brute_force: BruteForce,
    /// The split-time answer, when run and successful.
    pub split_time: Option<SplitTimeAnswer>,
    /// Why split-time gave none, when run.
    pub split_time_error: Option<String>,
    /// The comparison of the methods, in words.
    pub comparison: Vec<String>,
}

pub(super) fn invalid(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

/// The settings of `ctx`'s `[sgisc] direct_dead_ship` (defaults if absent).
pub fn settings(ctx: &Context) -> Result<DirectDeadShipSettings> {
    ctx.inputs
        .direct_dead_ship
        .clone()
        .unwrap_or_default()
        .settings()
}

/// The angle scale of a curve: its first vanishing angle to leeward, else
/// its last heel (rad).
fn phi_scale(curve: &Curve) -> f64 {
    for (x, y) in curve.x.windows(2).zip(curve.y.windows(2)) {
        if x[0] > 0.0 && y[0] > 0.0 && y[1] <= 0.0 {
            return x[0] + (x[1] - x[0]) * y[0] / (y[0] - y[1]);
        }
    }
    curve.x[curve.x.len() - 1]
}

/// The plan of the direct assessment beside `level1` and `level2` (with
/// the cells and grid Level 2 computed, `data`), or why there is none: the
/// assessment turned off (`cells = 0`), or Level 2 not assessed.
pub(crate) fn plan(
    ctx: &Context,
    case: &std::result::Result<WeatherCase, String>,
    level1: &LevelResult,
    level2: &LevelResult,
    data: Option<&Level2Data>,
) -> Result<std::result::Result<DirectPlan, String>> {
    let s = settings(ctx)?;
    if s.cells == 0 {
        return Ok(Err(
            "not run: [sgisc] direct_dead_ship.cells = 0 turns it off".into(),
        ));
    }
    let (Ok(case), Some(data), Some(c2)) = (case, data, level2.index) else {
        return Ok(Err(format!(
            "not run: Level 2 was not assessed ({})",
            level2.reason.as_deref().unwrap_or("no reason given")
        )));
    };
    let t_phi = match roll_spectrum::roll_period(ctx) {
        Ok(t) => t,
        Err(r) => return Ok(Err(format!("not run: {r}"))),
    };
    let omega0 = std::f64::consts::TAU / t_phi;
    let gm = ctx.particulars.gm_m;
    let inputs = &case.page.inputs;
    let curve = Curve::new(&inputs.heels_deg, &inputs.gz_m);
    let theta_f = case.flooding_angle_deg.map(f64::to_radians);
    let grid = &data.grid;
    let cells = &data.cells;
    let mut exact_weights = vec![];
    let mut order: Vec<usize> = vec![];
    for (i, c) in cells.iter().enumerate() {
        match (c.phi_s_deg, c.zeta) {
            (Some(_), Some(_)) => order.push(i),
            _ => exact_weights.push(c.weight),
        }
    }
    let contribution = |i: usize| cells[i].weight * cells[i].c_s;
    // Decreasing contribution, ties in the table's order.
    order.sort_by(|&a, &b| contribution(b).total_cmp(&contribution(a)).then(a.cmp(&b)));
    let simulable: f64 = order.iter().map(|&i| contribution(i)).sum();
    let target = s.coverage * simulable;
    let mut jobs = vec![];
    let mut not_run = NotRun {
        cells: 0,
        below_floor: 0,
        level2_sum: 0.0,
    };
    let mut covered = 0.0;
    for &i in &order {
        let c = &cells[i];
        let below = c.c_s < FLOOR;
        if below || jobs.len() >= s.cells || covered >= target {
            not_run.cells += 1;
            not_run.below_floor += usize::from(below);
            not_run.level2_sum += contribution(i);
            continue;
        }
        covered += contribution(i);
        let zeta = c.zeta.unwrap_or_default();
        let Some(angles) = level2::capsize_angles(&curve, c.lever_m, gm, theta_f) else {
            return Ok(Err(format!(
                "not run: cell Hs {} m, Tz {} s has no steady heel on the curve",
                c.hs_m, c.tz_s
            )));
        };
        let mut sp = grid.wave_slope_spectrum(c.hs_m, c.tz_s)?;
        let gust = grid.gust_spectrum(c.wind_m_s, level2::KAPPA, c.lever_m, gm)?;
        for (a, b) in sp.iter_mut().zip(&gust) {
            *a += b;
        }
        let resp = roll_spectrum::response_spectrum(grid, &sp, omega0, zeta);
        let h = grid.omega[1] - grid.omega[0];
        let mut cum = vec![0.0; resp.len()];
        for k in 1..resp.len() {
            cum[k] = cum[k - 1] + 0.5 * h * (resp[k - 1] + resp[k]);
        }
        let total = cum[cum.len() - 1];
        if !(total.is_finite() && total > 0.0) {
            return Ok(Err(format!(
                "not run: cell Hs {} m, Tz {} s has no roll variance ({total})",
                c.hs_m, c.tz_s
            )));
        }
        let lo = cum
            .iter()
            .position(|&v| v >= BAND_TAIL * total)
            .unwrap_or(0)
            .saturating_sub(1);
        let hi = (cum
            .iter()
            .position(|&v| v >= (1.0 - BAND_TAIL) * total)
            .unwrap_or(cum.len() - 1)
            + 1)
        .min(cum.len() - 1)
        .max(lo + 1);
        jobs.push(CellJob {
            cell: i,
            hs_m: c.hs_m,
            tz_s: c.tz_s,
            weight: c.weight,
            c_s_level2: c.c_s,
            lever_m: c.lever_m,
            zeta,
            phi_s_rad: angles.phi_s,
            phi_c_minus_rad: angles.phi_c_minus,
            phi_c_plus_rad: angles.phi_c_plus,
            omega_rad_s: grid.omega[lo..=hi].to_vec(),
            excitation: sp[lo..=hi].to_vec(),
            band_variance_fraction: (cum[hi] - cum[lo]) / total,
        });
    }
    Ok(Ok(DirectPlan {
        settings: s,
        heels_rad: curve.x.clone(),
        gz_m: curve.y.clone(),
        slopes_m: curve.m.clone(),
        gm_m: gm,
        omega0_rad_s: omega0,
        phi_scale_rad: phi_scale(&curve),
        jobs,
        exact_weights,
        not_run,
        table_cells: cells.len(),
        level2_simulable: simulable,
        level1_pass: match level1.verdict {
            Verdict::Pass => Some(true),
            Verdict::Fail => Some(false),
            Verdict::NotAssessed => None,
        },
        level2_index: Some(c2),
        damping: level2
            .intermediates
            .iter()
            .find(|i| i.symbol == "ζ[1]")
            .map_or_else(|| "Level 2's".into(), |i| i.note.clone()),
    }))
}

impl DirectPlan {
    /// The scaled roll equation of job `k` (F = 0: the sea is the forcing).
    pub fn model(&self, k: usize) -> Result<Model> {
        let job = self.job(k)?;
        let s = self.phi_scale_rad;
        let gm = self.gm_m;
        // R(x) = GZ(s·x)/(GM·s) with dR/dx = GZ'(s·x)/GM: Level 2's Hermite
        // interpolant itself, in the stored form of a tabulated curve.
        let table = serde_json::json!({
            "x": self.heels_rad.iter().map(|p| p / s).collect::<Vec<f64>>(),
            "r": self.gz_m.iter().map(|g| g / (gm * s)).collect::<Vec<f64>>(),
            "m": self.slopes_m.iter().map(|m| m / gm).collect::<Vec<f64>>(),
            "phi_v": s,
            "gm": gm,
        });
        let t: TabulatedGz = serde_json::from_value(table)
            .map_err(|e| invalid("direct dead ship curve", e.to_string()))?;
        Ok(Model::new(
            Restoring::Tabulated(t),
            Damping::linear_ratio(job.zeta),
            job.lever_m / (gm * s),
            Forcing {
                f: 0.0,
                omega: 1.0,
                psi0: 0.0,
            },
        )?)
    }

    fn job(&self, k: usize) -> Result<&CellJob> {
        self.jobs.get(k).ok_or_else(|| {
            invalid(
                "dead ship direct cell",
                format!("index {k} is past the plan's {} cells", self.jobs.len()),
            )
        })
    }

    /// The forcing spectrum S_F(Ω) = ω0·S(ω0·Ω)/φ_s² of job `k`.
    pub fn forcing(&self, k: usize) -> Result<ForcingSpectrum> {
        let job = self.job(k)?;
        let (w0, s) = (self.omega0_rad_s, self.phi_scale_rad);
        Ok(ForcingSpectrum::table(
            job.omega_rad_s.iter().map(|w| w / w0).collect(),
            job.excitation.iter().map(|v| w0 * v / (s * s)).collect(),
        )?)
    }

    /// The seas settings of job `k` with `methods`.
    pub fn cell_settings(&self, k: usize, methods: Vec<SeasMethod>) -> Result<CellSettings> {
        let job = self.job(k)?;
        let st = &self.settings;
        let s = self.phi_scale_rad;
        let t_phi = std::f64::consts::TAU / self.omega0_rad_s;
        let periods = st.hours * 3600.0 / t_phi;
        let record = RECORD_PERIODS.min(0.5 * periods);
        let realisations = ((periods / record).ceil() as usize).max(2);
        let (x_e, lo, hi) = (
            job.phi_s_rad / s,
            job.phi_c_minus_rad / s,
            job.phi_c_plus_rad / s,
        );
        Ok(CellSettings {
            exposure_h: T_EXP_S / 3600.0,
            seed: st.seed,
            realisations,
            components: st.components,
            steps_per_period: st.steps_per_period,
            transient_periods: TRANSIENT_PERIODS,
            record_periods: record,
            bounds: (lo, hi),
            x_s: x_e + SPLIT_FRACTION * (hi - x_e),
            methods,
            sample: false,
            // One inverse FFT per realisation: the cost does not grow with
            // the (many) components.
            synthesis: Synthesis::Fft,
            // The split-time defaults (the metric chosen from the data: the
            // energy tail unless rejected, else roll rate and a free GPD).
            split_metric: Metric::default(),
            split_tail: TailModel::default(),
            // Gaussian, as Level 2's spectrum (equal amplitudes make the
            // tails lighter: too few capsizes).
            amplitudes: Amplitudes::Rayleigh,
        })
    }
}

/// Simulates job `k` of `plan` (see the module): bitwise the same whatever
/// the threads, the process or the machine.
pub fn run_cell(plan: &DirectPlan, k: usize) -> Result<DirectCell> {
    let job = plan.job(k)?;
    let target = Target {
        name: format!("dead ship, Hs {} m, Tz {} s", job.hs_m, job.tz_s),
        model: plan.model(k)?,
        omega0_rad_s: plan.omega0_rad_s,
        phi_v_rad: Some(plan.phi_scale_rad),
    };
    let forcing = plan.forcing(k)?;
    let label = CellLabel {
        hs_m: Some(job.hs_m),
        tz_s: Some(job.tz_s),
        tp_s: None,
        p_cell: Some(job.weight),
    };
    let mut s = plan.cell_settings(k, vec![SeasMethod::BruteForce])?;
    let realisations = s.realisations;
    // A sea so severe that nearly every realisation capsizes within the
    // transient has no intervals: then run from rest with no transient
    // (every capsize counted, the build-up from rest included: λ on the
    // low side), and say so.
    let a = match seas::cell(&target, &forcing, label, &s, None) {
        Ok(a) => a,
        Err(first) => {
            s.transient_periods = 0.0;
            seas::cell(&target, &forcing, label, &s, None).map_err(|_| first)?
        }
    };
    let transient_periods = s.transient_periods;
    let bf = a
        .brute_force
        .ok_or_else(|| invalid("dead ship direct cell", "brute force gave no answer".into()))?;
    let (mut split_time, mut split_time_error, mut comparison) = (None, None, vec![]);
    if transient_periods == 0.0 {
        comparison.push(format!(
            "fewer than two realisations outlived the {TRANSIENT_PERIODS}-period transient: run \
             from rest with none, the build-up from rest counted in the exposure (λ on the low \
             side)"
        ));
    }
    if bf.capsizes < MIN_EVENTS {
        s.methods = vec![SeasMethod::SplitTime];
        let mut b = seas::cell(&target, &forcing, label, &s, None)?;
        b.brute_force = Some(bf.clone());
        comparison.extend(seas::compare(&b));
        split_time = b.split_time;
        split_time_error = b.split_time_error;
    }
    let (method, rate, lower, upper) = match (&split_time, bf.capsizes >= MIN_EVENTS) {
        (_, true) | (None, false) => (
            SeasMethod::BruteForce,
            bf.rate_per_h,
            bf.lower_per_h,
            bf.upper_per_h,
        ),
        (Some(st), false) => (
            SeasMethod::SplitTime,
            Some(st.rate_per_h),
            st.lower_per_h,
            st.upper_per_h,
        ),
    };
    // λ per hour over T_exp in hours.
    let p = |l: f64| roll_spectrum::probability_within(l, T_EXP_S / 3600.0);
    Ok(DirectCell {
        cell: job.cell,
        hs_m: job.hs_m,
        tz_s: job.tz_s,
        weight: job.weight,
        c_s_level2: job.c_s_level2,
        method,
        rate_per_h: rate,
        lower_per_h: lower,
        upper_per_h: upper,
        c_s: rate.map(p),
        c_s_lower: p(lower),
        c_s_upper: p(upper),
        realisations,
        transient_periods,
        band: a.band,
        band_variance_fraction: job.band_variance_fraction,
        brute_force: bf,
        split_time,
        split_time_error,
        comparison,
    })
}

/// Every cell of `plan` here, in parallel, collected in order.
pub fn run_cells(plan: &DirectPlan) -> Result<Vec<DirectCell>> {
    (0..plan.jobs.len())
        .into_par_iter()
        .map(|k| run_cell(plan, k))
        .collect()
}

/// Every cell of `plan` here, combined.
pub fn run(plan: &DirectPlan) -> Result<DirectAssessment> {
    combine(plan, &run_cells(plan)?)
}

/// Puts the direct assessment of `plan` and its `cells` into dead ship's
/// entry of `page`.
pub fn fill(page: &mut SgiscPage, plan: &DirectPlan, cells: &[DirectCell]) -> Result<()> {
    let d = combine(plan, cells)?;
    for m in &mut page.modes {
        if m.mode == FailureMode::DeadShip {
            m.direct = Some(d.clone());
        }
    }
    Ok(())
}

/// [`fill`] on a page already serialised (a JSON value, as a Dask task
/// hands it on): the same value as serialising the filled page.
pub fn fill_value(
    page: &mut serde_json::Value,
    plan: &DirectPlan,
    cells: &[DirectCell],
) -> Result<()> {
    let d = serde_json::to_value(combine(plan, cells)?)
        .map_err(|e| invalid("dead ship direct", e.to_string()))?;
    let modes = page
        .get_mut("modes")
        .and_then(|m| m.as_array_mut())
        .ok_or_else(|| invalid("sgisc page", "it has no modes".into()))?;
    for m in modes {
        if m.get("mode").and_then(|v| v.as_str()) == Some("dead_ship")
            && let Some(o) = m.as_object_mut()
        {
            o.insert("direct".into(), d.clone());
        }
    }
    Ok(())
}
