//! Capsize in irregular beam seas, the answers: for one roll equation (a
//! ship's or the scaled model's) in one sea state or many, the Monte Carlo
//! rate, the split-time estimate and the random-Melnikov flux side by side,
//! in hours, with P(capsize within the exposure) and a comparison in words.
//!
//! The engine is [`capsize_roll::seas`]; its module documentation holds the
//! convention of the forcing spectrum, S_F(Ω) = ω0·(Ω²/φ_v)²·S_α(ω0·Ω), the
//! regular-wave scaling F = Ak·Ω²/φ_v applied to each component. Time is
//! τ = ω0·t, so a rate λ per unit τ is λ·ω0·3600 per hour.
//!
//! The request is [`crate::spec::seas::SeasSpec`]; this module does the
//! work for one forcing spectrum ([`cell`]) and sums a scatter table's
//! long-term probability Σ p_cell·P_cell ([`LongTerm`]).

mod answer;
pub mod scatter;
pub mod wind;

pub use answer::{
    Best, BruteForce, CellAnswer, CellLabel, FluxAnswer, LongTerm, Sample, SeasRow,
    SplitTimeAnswer, Upcrossing,
};

use crate::error::{CapsizeError, Result};
use capsize_roll::Model;
use capsize_roll::seas::flux::{self, RandomMelnikov};
use capsize_roll::seas::monte_carlo::{self, MonteCarloResult, RealisationRecord};
use capsize_roll::seas::split_time::Excitation;
use capsize_roll::seas::split_time::{
    self, AUTO_P_MIN, AutoChoice, Metric, SplitTimeOptions, TailModel,
};
use capsize_roll::seas::stats::{linear_gain_squared, rice_rate};
use capsize_roll::seas::synthesis::RecordPlan;
use capsize_roll::seas::{
    Amplitudes, ForcingSpectrum, MonteCarloOptions, RateEstimate, Realisation, RealisationOptions,
    SampledRecord, Synthesis,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::sync::atomic::AtomicBool;

pub use scatter::{REC34_CAVEAT, ScatterCell, ScatterTable};
pub use wind::{CellWind, WindChoice};

/// A method of estimating the capsize rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeasMethod {
    /// Direct Monte Carlo: count the capsizes in the simulated exposure.
    BruteForce,
    /// The split-time method (upcrossings of an intermediate angle and the
    /// GPD tail of the distance to the critical roll rate).
    SplitTime,
    /// The random-Melnikov phase-space flux (a screening estimate).
    Flux,
}

impl SeasMethod {
    /// The method's name in reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::BruteForce => "brute force",
            Self::SplitTime => "split-time",
            Self::Flux => "flux",
        }
    }
}

/// The roll equation the answers are for, with its scales.
#[derive(Debug, Clone)]
pub struct Target {
    /// What it is, for reports (a ship's name or "scaled model").
    pub name: String,
    /// The scaled model with its regular forcing F = 0.
    pub model: Model,
    /// The natural frequency ω0 (rad/s): τ = ω0·t.
    pub omega0_rad_s: f64,
    /// The scale of the angle: φ = φ_v·x (rad); `None` when the model has
    /// none (angles are then reported in x).
    pub phi_v_rad: Option<f64>,
}

impl Target {
    /// x of an angle in degrees (or the value itself without φ_v).
    pub fn x_of_deg(&self, deg: f64) -> f64 {
        match self.phi_v_rad {
            Some(pv) => deg.to_radians() / pv,
            None => deg,
        }
    }

    /// The angle in degrees of x (or x itself without φ_v).
    pub fn deg_of_x(&self, x: f64) -> f64 {
        match self.phi_v_rad {
            Some(pv) => (x * pv).to_degrees(),
            None => x,
        }
    }

    /// Per unit τ to per hour.
    pub fn per_hour(&self) -> f64 {
        self.omega0_rad_s * 3600.0
    }
}

/// The numerical settings shared by every cell (from the request).
#[derive(Debug, Clone, PartialEq)]
pub struct CellSettings {
    /// The exposure time T_exp of P(capsize within T_exp) (h).
    pub exposure_h: f64,
    /// The seed of the realisations.
    pub seed: u64,
    /// The number of realisations.
    pub realisations: usize,
    /// Components N per realisation.
    pub components: usize,
    /// RK4 steps per natural period.
    pub steps_per_period: usize,
    /// The transient discarded, natural periods.
    pub transient_periods: f64,
    /// The record after the transient, natural periods.
    pub record_periods: f64,
    /// Capsize when x leaves (lo, hi) (scaled): ±x_cap, or the angles
    /// under a mean wind ([`wind`]).
    pub bounds: (f64, f64),
    /// The split-time intermediate angle x_s (scaled).
    pub x_s: f64,
    /// The methods.
    pub methods: Vec<SeasMethod>,
    /// Keep a sample time history.
    pub sample: bool,
    /// How the realisations' excitation is evaluated (phasors or FFT
    /// records).
    pub synthesis: Synthesis,
    /// The split-time distance.
    pub split_metric: Metric,
    /// The split-time tail model.
    pub split_tail: TailModel,
    /// How the component amplitudes are drawn (deterministic, or Rayleigh
    /// for an exactly Gaussian excitation).
    pub amplitudes: Amplitudes,
}

fn p_within(rate_per_h: f64, t_h: f64) -> f64 {
    -(-rate_per_h * t_h).exp_m1()
}

fn rate_h(r: &RateEstimate, k: f64) -> (Option<f64>, f64, f64) {
    (r.rate.map(|v| v * k), r.lower * k, r.upper * k)
}

/// The realisations of a cell: N components over the forcing's band, the
/// request's seed.
fn realisation_options(forcing: &ForcingSpectrum, s: &CellSettings) -> Result<RealisationOptions> {
    let band = forcing.default_band()?;
    let mut ro = RealisationOptions::new(s.components, band)?;
    ro.seed = s.seed;
    ro.amplitudes = s.amplitudes;
    Ok(ro)
}

/// The brute-force Monte Carlo run of a cell: every realisation of the
/// request, capsize outside `bounds`, upcrossings of hi·i/10 (i = 1…9) for
/// `bounds` = (lo, hi).
pub fn mc_options(
    target: &Target,
    forcing: &ForcingSpectrum,
    s: &CellSettings,
) -> Result<MonteCarloOptions> {
    let mut o = MonteCarloOptions::new(
        realisation_options(forcing, s)?,
        s.realisations,
        s.record_periods,
    );
    o.steps_per_period = s.steps_per_period;
    o.transient_periods = s.transient_periods;
    o.bounds = Some(s.bounds);
    o.levels = (1..=9).map(|i| s.bounds.1 * i as f64 / 10.0).collect();
    o.omega0_rad_s = Some(target.omega0_rad_s);
    o.synthesis = s.synthesis;
    Ok(o)
}

/// The brute-force records of realisations `first .. first + count` of a
/// cell (a part of its run, for a run split across processes or machines):
/// [`cell_from_records`] with the records of every part is bitwise [`cell`].
pub fn brute_force_records(
    target: &Target,
    forcing: &ForcingSpectrum,
    s: &CellSettings,
    first: u64,
    count: usize,
    cancel: Option<&AtomicBool>,
) -> Result<Vec<RealisationRecord>> {
    let mut o = mc_options(target, forcing, s)?;
    if first.saturating_add(count as u64) > s.realisations as u64 {
        return Err(invalid(
            "realisations",
            format!(
                "the part {first}..{} is outside the run's {} realisations",
                first.saturating_add(count as u64),
                s.realisations
            ),
        ));
    }
    o.first = first;
    o.realisations = count;
    Ok(monte_carlo::records(
        &target.model,
        forcing,
        &o,
        cancel,
        None,
    )?)
}

/// Every answer of `settings.methods` for `target` in `forcing`.
pub fn cell(
    target: &Target,
    forcing: &ForcingSpectrum,
    label: CellLabel,
    s: &CellSettings,
    cancel: Option<&AtomicBool>,
) -> Result<CellAnswer> {
    cell_with(target, forcing, label, s, cancel, None)
}

/// [`cell`] with the brute-force run summarised from `records`, the
/// [`brute_force_records`] of its parts (every realisation once, any split).
pub fn cell_from_records(
    target: &Target,
    forcing: &ForcingSpectrum,
    label: CellLabel,
    s: &CellSettings,
    records: Vec<RealisationRecord>,
) -> Result<CellAnswer> {
    cell_with(target, forcing, label, s, None, Some(records))
}

fn cell_with(
    target: &Target,
    forcing: &ForcingSpectrum,
    label: CellLabel,
    s: &CellSettings,
    cancel: Option<&AtomicBool>,
    records: Option<Vec<RealisationRecord>>,
) -> Result<CellAnswer> {
    crate::error::positive("exposure time (h)", s.exposure_h)?;
    let model = &target.model;
    let k_h = target.per_hour();
    let ro = realisation_options(forcing, s)?;
    let band = ro.band;
    let repeat_period_s = ro.repeat_period() / target.omega0_rad_s;
    let deg2 = target.deg_of_x(1.0).powi(2);

    let mut ans = CellAnswer {
        hs_m: label.hs_m,
        tz_s: label.tz_s,
        tp_s: label.tp_s,
        p_cell: label.p_cell,
        band,
        repeat_period_s,
        brute_force: None,
        split_time: None,
        split_time_error: None,
        flux: None,
        flux_error: None,
        best: None,
        comparison: Vec::new(),
        sample: None,
        wind: None,
    };

    if s.methods.contains(&SeasMethod::BruteForce) {
        let o = mc_options(target, forcing, s)?;
        let r = match records {
            Some(recs) => monte_carlo::from_records(model, forcing, &o, recs)?,
            None => monte_carlo::run(model, forcing, &o, cancel, None)?,
        };
        ans.brute_force = Some(brute_force(target, forcing, &r, s, deg2)?);
        if s.sample {
            ans.sample = Some(sample(target, forcing, &ro, &o, &r)?);
        }
    }
    if s.methods.contains(&SeasMethod::SplitTime) {
        match split(target, forcing, &ro, s) {
            Ok(a) => ans.split_time = Some(a),
            Err(e) => ans.split_time_error = Some(e.to_string()),
        }
    }
    if s.methods.contains(&SeasMethod::Flux) {
        let f = |w: f64| forcing.density(w);
        let spec = flux::BandDensity { density: &f, band };
        match RandomMelnikov::new(model).and_then(|m| m.flux_of(&spec)) {
            Ok(e) => {
                let rate = e.rate * k_h;
                ans.flux = Some(FluxAnswer {
                    sigma_m: e.sigma_m,
                    rate_per_h: rate,
                    probability: p_within(rate, s.exposure_h),
                });
            }
            Err(e) => ans.flux_error = Some(e.to_string()),
        }
    }
    ans.best = if let Some(st) = &ans.split_time {
        Some(Best {
            method: SeasMethod::SplitTime,
            probability: Some(st.probability),
            p_lower: st.p_lower,
            p_upper: st.p_upper,
        })
    } else {
        ans.brute_force.as_ref().map(|b| Best {
            method: SeasMethod::BruteForce,
            probability: b.probability,
            p_lower: b.p_lower,
            p_upper: b.p_upper,
        })
    };
    ans.comparison = compare(&ans);
    Ok(ans)
}

fn brute_force(
    target: &Target,
    forcing: &ForcingSpectrum,
    r: &MonteCarloResult,
    s: &CellSettings,
    deg2: f64,
) -> Result<BruteForce> {
    let k_h = target.per_hour();
    let (rate, lo, hi) = rate_h(&r.capsize, k_h);
    let p = |l: f64| p_within(l, s.exposure_h);
    // The linear response ẍ + c·ẋ + k·x = F about x_e: m0, m2 of x − x_e.
    let c = model_linear_damping(&target.model);
    let k = target.model.restoring.derivative(r.x_e);
    let (a, b) = r.band;
    let h2 = |w: f64| linear_gain_squared(w, c, k);
    let m0 = forcing.integrate(a, b, 0, &h2);
    let m2 = forcing.integrate(a, b, 2, &h2);
    let upcrossings = r
        .upcrossings
        .iter()
        .map(|u| {
            let (ur, ul, uh) = rate_h(&u.rate, k_h);
            Upcrossing {
                angle_deg: target.deg_of_x(u.level),
                count: u.rate.count,
                rate_per_h: ur,
                lower_per_h: ul,
                upper_per_h: uh,
                rice_per_h: rice_rate(u.level - r.x_e, m0, m2) * k_h,
            }
        })
        .collect();
    Ok(BruteForce {
        realisations: r.realisations,
        capsizes: r.capsize.count,
        transient_capsizes: r.transient_capsizes,
        exposure_h: r.capsize.exposure / k_h,
        rate_per_h: rate,
        lower_per_h: lo,
        upper_per_h: hi,
        probability: rate.map(p),
        p_lower: p(lo),
        p_upper: p(hi),
        roll_mean: target.deg_of_x(r.mean.value),
        roll_mean_interval: (target.deg_of_x(r.mean.lower), target.deg_of_x(r.mean.upper)),
        roll_variance: r.variance.value * deg2,
        roll_variance_interval: (r.variance.lower * deg2, r.variance.upper * deg2),
        linear_variance: m0 * deg2,
        upcrossings,
        times_to_capsize_s: r
            .times_to_capsize
            .iter()
            .map(|t| t.1 / target.omega0_rad_s)
            .collect(),
        maxima_edges_deg: r.maxima_edges.iter().map(|&x| target.deg_of_x(x)).collect(),
        maxima_counts: r.maxima_counts.clone(),
        cancelled: r.cancelled,
    })
}

fn model_linear_damping(m: &Model) -> f64 {
    m.damping.linear
}

fn sample(
    target: &Target,
    forcing: &ForcingSpectrum,
    ro: &RealisationOptions,
    o: &MonteCarloOptions,
    r: &MonteCarloResult,
) -> Result<Sample> {
    let (index, capsized) = match r.times_to_capsize.first() {
        Some(t) => (t.0, true),
        None => (o.first, false),
    };
    let real = Realisation::draw(forcing, ro, index)?;
    let h = o.step();
    let periods = o.transient_periods + o.exposure_periods;
    let steps = ((periods * o.steps_per_period as f64).round() as usize).min(200_000);
    let tr = monte_carlo::trajectory_synthesised(
        &target.model,
        &real,
        o.synthesis,
        h,
        steps,
        [r.x_e, 0.0],
        o.bounds.unwrap_or((f64::NEG_INFINITY, f64::INFINITY)),
    )?;
    Ok(Sample {
        realisation: index,
        t_s: tr.tau.iter().map(|t| t / target.omega0_rad_s).collect(),
        roll_deg: tr.x.iter().map(|&x| target.deg_of_x(x)).collect(),
        capsized,
    })
}

fn split(
    target: &Target,
    forcing: &ForcingSpectrum,
    ro: &RealisationOptions,
    s: &CellSettings,
) -> Result<SplitTimeAnswer> {
    let model = &target.model;
    let mut o = SplitTimeOptions::new(model, s.x_s, s.record_periods * TAU)?;
    o.step = TAU / s.steps_per_period as f64;
    o.transient = s.transient_periods * TAU;
    o.bounds = s.bounds;
    o.metric = s.split_metric;
    o.tail = s.split_tail;
    o.validate()?;
    let reals = (0..s.realisations as u64)
        .map(|i| Realisation::draw(forcing, ro, i))
        .collect::<capsize_roll::Result<Vec<_>>>()?;
    let st = match s.synthesis {
        Synthesis::Phasors => split_time::split_time(
            model,
            |i: usize| {
                let r = &reals[i];
                move |t: f64| r.eval(t)
            },
            s.realisations,
            &o,
        )?,
        Synthesis::Fft => {
            // One record per realisation on the half-step grid, made when
            // the realisation is visited: the rare problem then reads the
            // excitation only at multiples of h/2 (RareStart::StepEnd).
            o.start = split_time::RareStart::StepEnd;
            let hh = 0.5 * o.step;
            let samples = ((o.transient + o.duration + o.horizon) / hh).ceil() as usize + 1;
            let plan = RecordPlan::new(hh, samples)?;
            // Every frequency below the grid's Nyquist frequency, so that
            // no record can fail below.
            let grids = reals
                .iter()
                .map(|r| plan.on_grid(r))
                .collect::<capsize_roll::Result<Vec<_>>>()?;
            split_time::split_time(
                model,
                |i: usize| match plan.record(&reals[i]) {
                    Ok(rec) => FftOrGrid::Record(rec),
                    Err(_) => FftOrGrid::Grid(&grids[i]),
                },
                s.realisations,
                &o,
            )?
        }
    };
    let both = capsize_roll::harmonic_balance::is_symmetric(model);
    let sides = if both { 2.0 } else { 1.0 };
    let k_h = target.per_hour() * sides;
    let (rate, lo, hi) = (
        st.tail.rate * k_h,
        st.tail.rate_interval.0 * k_h,
        st.tail.rate_interval.1 * k_h,
    );
    let p = |l: f64| p_within(l, s.exposure_h);
    let mut tail: Vec<f64> = match &st.tail.fit {
        Some(f) => st
            .distances
            .iter()
            .copied()
            .filter(|&d| d > f.threshold)
            .collect(),
        None => Vec::new(),
    };
    tail.sort_by(f64::total_cmp);
    Ok(SplitTimeAnswer {
        angle_deg: target.deg_of_x(s.x_s),
        upcrossings: st.upcrossings,
        upcrossing_rate_per_h: st.upcrossing_rate * target.per_hour(),
        p_capsize: st.tail.p_capsize,
        p_interval: st.tail.p_interval,
        observed_capsizes: st.observed_capsizes,
        rate_per_h: rate,
        lower_per_h: lo,
        upper_per_h: hi,
        both_sides: both,
        probability: p(rate),
        p_lower: p(lo),
        p_upper: p(hi),
        fit: st.tail.fit.as_ref().map(|f| (f.threshold, f.xi, f.sigma)),
        metric: st.options.metric,
        tail_model: st.options.tail,
        exponential_p_value: st.tail.exponential_p_value,
        auto: st.auto,
        tail,
        distances: st.distances.len(),
    })
}

/// How far apart two rates are, in words.
/// A realisation's FFT record, or (never reached once its frequencies
/// are checked on the grid) the same grid components summed directly.
enum FftOrGrid<'a> {
    Record(SampledRecord),
    Grid(&'a Realisation),
}

impl Excitation for FftOrGrid<'_> {
    fn eval(&self, tau: f64) -> f64 {
        match self {
            Self::Record(r) => r.eval(tau),
            Self::Grid(g) => g.eval(tau),
        }
    }
}

fn factor(a: f64, b: f64) -> String {
    if a > 0.0 && b > 0.0 {
        let r = a / b;
        if r >= 1.0 {
            format!("{r:.3} times")
        } else {
            format!("1/{:.3} times", 1.0 / r)
        }
    } else {
        "not comparable (one is 0)".into()
    }
}

/// The comparison of the methods in words: where they differ, by how much
/// and why.
pub fn compare(c: &CellAnswer) -> Vec<String> {
    let mut out = Vec::new();
    if let (Some(b), Some(st)) = (&c.brute_force, &c.split_time) {
        match b.rate_per_h {
            Some(bf) => {
                let overlap = st.lower_per_h <= b.upper_per_h && b.lower_per_h <= st.upper_per_h;
                out.push(format!(
                    "split-time {:.3e}/h is {} brute force {:.3e}/h; their 95% intervals {}.",
                    st.rate_per_h,
                    factor(st.rate_per_h, bf),
                    bf,
                    if overlap {
                        "overlap, so they agree within the sampling error"
                    } else {
                        "do not overlap: the GPD extrapolation of the distance tail (or too few \
                         upcrossings of the intermediate angle) is the likely cause"
                    }
                ));
            }
            None => out.push(format!(
                "brute force saw no capsize in {:.4e} h, so λ < {:.3e}/h; split-time {:.3e}/h is {} that bound{}.",
                b.exposure_h,
                b.upper_per_h,
                st.rate_per_h,
                if st.rate_per_h <= b.upper_per_h {
                    "within"
                } else {
                    "above"
                },
                if st.rate_per_h <= b.upper_per_h {
                    ""
                } else {
                    " (they disagree: the tail fit overestimates, or the exposure is too short for the bound to be tight)"
                }
            )),
        }
    }
    if let Some(fl) = &c.flux {
        let reference = c
            .split_time
            .as_ref()
            .map(|s| ("split-time", s.rate_per_h))
            .or_else(|| {
                c.brute_force
                    .as_ref()
                    .and_then(|b| b.rate_per_h.map(|r| ("brute force", r)))
            });
        match reference {
            Some((name, r)) => out.push(format!(
                "the flux {:.3e}/h is {} {name}: the flux is a screening upper estimate of the \
                 phase-space transport out of the safe region (first order in the forcing and \
                 the damping, over the whole safe area), not a rate of capsize from rest, so it \
                 is expected to lie above the capsize rate, often by orders of magnitude.",
                fl.rate_per_h,
                factor(fl.rate_per_h, r)
            )),
            None => out.push(format!(
                "the flux {:.3e}/h is a screening upper estimate of phase-space transport, not \
                 a rate of capsize from rest; no other method gave a rate to compare with.",
                fl.rate_per_h
            )),
        }
    }
    out
}

/// The error of a bad request.
pub(crate) fn invalid(name: &'static str, reason: impl Into<String>) -> CapsizeError {
    CapsizeError::InvalidParameter {
        name,
        reason: reason.into(),
    }
}
