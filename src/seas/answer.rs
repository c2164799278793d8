//! What a seas request answers per sea state: brute force, split-time and
//! flux side by side, the sample history, and the long-term sums over a
//! scatter table.

use super::*;

/// One roll angle's upcrossing rate: Monte Carlo and Rice's linear line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Upcrossing {
    /// The angle (deg, or x without φ_v).
    pub angle_deg: f64,
    /// Upcrossings counted.
    pub count: u64,
    /// The rate per hour (`None` when none was seen).
    pub rate_per_h: Option<f64>,
    /// Its exact Poisson 95% interval per hour.
    pub lower_per_h: f64,
    /// Upper end.
    pub upper_per_h: f64,
    /// Rice's formula for the roll linearised about its equilibrium (the
    /// level measured from it), per hour.
    pub rice_per_h: f64,
}

/// The brute-force (direct Monte Carlo) answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BruteForce {
    /// Realisations finished.
    pub realisations: usize,
    /// Capsizes counted after the transient.
    pub capsizes: u64,
    /// Capsizes in the transient (not counted).
    pub transient_capsizes: usize,
    /// Exposure simulated (h).
    pub exposure_h: f64,
    /// λ per hour (`None` with no capsize: then only `upper_per_h` bounds it).
    pub rate_per_h: Option<f64>,
    /// Exact Poisson (Gamma) 95% interval of λ per hour.
    pub lower_per_h: f64,
    /// Upper end.
    pub upper_per_h: f64,
    /// P(capsize within T_exp) at λ (`None` with no capsize).
    pub probability: Option<f64>,
    /// At the interval's ends.
    pub p_lower: f64,
    /// Upper end.
    pub p_upper: f64,
    /// The mean roll (deg, or x without φ_v), Monte Carlo: the static heel
    /// under a mean wind, 0 without.
    pub roll_mean: f64,
    /// Its 95% interval (between realisations).
    pub roll_mean_interval: (f64, f64),
    /// Roll variance (deg², or x² without φ_v), Monte Carlo.
    pub roll_variance: f64,
    /// Its 95% interval.
    pub roll_variance_interval: (f64, f64),
    /// The linear roll variance ∫ S_F |H|² dΩ, same units (linearised
    /// about the equilibrium x_e: stiffness R'(x_e)).
    pub linear_variance: f64,
    /// Upcrossing rates of the angles.
    pub upcrossings: Vec<Upcrossing>,
    /// Times to capsize after the transient (s), in realisation order.
    pub times_to_capsize_s: Vec<f64>,
    /// The edges of the roll-maxima histogram (deg, or x without φ_v;
    /// bins + 1): one maximum per cycle between upcrossings of the
    /// equilibrium, the largest roll in it.
    pub maxima_edges_deg: Vec<f64>,
    /// The roll maxima per bin (out of range: in the first or last bin).
    pub maxima_counts: Vec<u64>,
    /// Whether the run was cut short by a cancel.
    pub cancelled: bool,
}

/// The split-time answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SplitTimeAnswer {
    /// The intermediate angle (deg, or x).
    pub angle_deg: f64,
    /// Upcrossings of it.
    pub upcrossings: usize,
    /// Their rate per hour.
    pub upcrossing_rate_per_h: f64,
    /// P(capsize | upcrossing).
    pub p_capsize: f64,
    /// Its 95% interval.
    pub p_interval: (f64, f64),
    /// Capsizes seen in the non-rare runs.
    pub observed_capsizes: usize,
    /// λ per hour, capsize to either side (twice one side's for a
    /// symmetric model, one side's otherwise).
    pub rate_per_h: f64,
    /// Its 95% interval.
    pub lower_per_h: f64,
    /// Upper end.
    pub upper_per_h: f64,
    /// Whether `rate_per_h` counts both sides (symmetric model).
    pub both_sides: bool,
    /// P(capsize within T_exp).
    pub probability: f64,
    /// At the interval's ends.
    pub p_lower: f64,
    /// Upper end.
    pub p_upper: f64,
    /// The GPD threshold u, shape ξ and scale σ of the distance d, if a
    /// fit was made (ξ = 0 for the exponential tail).
    pub fit: Option<(f64, f64, f64)>,
    /// How d is measured (energy or roll rate; the one chosen when the
    /// metric was `auto`).
    pub metric: Metric,
    /// The tail model fitted (exponential or GPD).
    pub tail_model: TailModel,
    /// What the automatic metric saw and chose (none when the metric was
    /// given).
    pub auto: Option<AutoChoice>,
    /// The likelihood-ratio p-value of an exponential tail (ξ = 0) against
    /// a free shape: small when the data reject ξ = 0.
    pub exponential_p_value: Option<f64>,
    /// The distances d above the threshold (sorted, for the tail plot).
    pub tail: Vec<f64>,
    /// The number of distances in all.
    pub distances: usize,
}

impl SplitTimeAnswer {
    /// The tail fit in words: the metric, the model, its parameters and
    /// whether the data reject an exponential tail.
    pub fn tail_in_words(&self) -> String {
        let metric = match self.metric {
            Metric::Energy => "the energy distance d = (v·|v| − v_c²)/2",
            Metric::RollRate | Metric::Auto => "the roll-rate distance d = v − v_c",
        };
        let chosen = match self.auto {
            Some(AutoChoice {
                energy_p_value: Some(p),
                energy: true,
            }) => format!(
                " (chosen automatically: the energy distance's exponential tail is not rejected, likelihood-ratio p = {p:.2} ≥ {AUTO_P_MIN})"
            ),
            Some(AutoChoice {
                energy_p_value: Some(p),
                energy: false,
            }) => format!(
                " (chosen automatically: the data reject the energy distance's exponential tail, likelihood-ratio p = {p:.2e} < {AUTO_P_MIN}, so the published roll-rate distance with a free GPD)"
            ),
            _ => String::new(),
        };
        let metric = format!("{metric}{chosen}");
        let Some((u, xi, sigma)) = self.fit else {
            return format!("{metric}: capsize is not rare here, so P is the fraction with d > 0");
        };
        let model = match self.tail_model {
            TailModel::Exponential => format!("an exponential tail (ξ = 0), σ = {sigma:.4e}"),
            TailModel::Gpd => format!("a GPD tail, ξ = {xi:.4}, σ = {sigma:.4e}"),
        };
        let test = match self.exponential_p_value {
            Some(p) if p < 0.05 => format!(
                "; the data reject ξ = 0 (likelihood-ratio p = {p:.2e}){}",
                if self.tail_model == TailModel::Exponential {
                    ", so the exponential extrapolation may be biased: compare the GPD tail"
                } else {
                    ""
                }
            ),
            Some(p) => format!("; ξ = 0 is not rejected (likelihood-ratio p = {p:.2})"),
            None => String::new(),
        };
        format!("{metric} above u = {u:.4e}: {model}{test}")
    }
}

/// The flux answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FluxAnswer {
    /// σ_M of the random Melnikov function.
    pub sigma_m: f64,
    /// The mean phase-space flux over the safe area, per hour.
    pub rate_per_h: f64,
    /// 1 − exp(−rate·T_exp).
    pub probability: f64,
}

/// A sample time history (the first realisation that capsized, else the
/// first).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// The realisation.
    pub realisation: u64,
    /// t (s).
    pub t_s: Vec<f64>,
    /// Roll (deg, or x).
    pub roll_deg: Vec<f64>,
    /// Whether it capsized.
    pub capsized: bool,
}

/// Every answer for one forcing spectrum (one sea state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellAnswer {
    /// Hs (m), if a sea.
    pub hs_m: Option<f64>,
    /// Tz (s), if a sea.
    pub tz_s: Option<f64>,
    /// Tp (s), if a sea.
    pub tp_s: Option<f64>,
    /// The cell's probability in a scatter table.
    pub p_cell: Option<f64>,
    /// The band [Ω_lo, Ω_hi] of the realisations.
    pub band: (f64, f64),
    /// The record's repeat period (s).
    pub repeat_period_s: f64,
    /// Brute force.
    pub brute_force: Option<BruteForce>,
    /// Split-time.
    pub split_time: Option<SplitTimeAnswer>,
    /// Why split-time gave no estimate, if it did not.
    pub split_time_error: Option<String>,
    /// Flux.
    pub flux: Option<FluxAnswer>,
    /// Why the flux gave no estimate, if it did not.
    pub flux_error: Option<String>,
    /// The estimate reported first (split-time, else brute force).
    pub best: Option<Best>,
    /// The comparison in words.
    pub comparison: Vec<String>,
    /// A sample time history.
    pub sample: Option<Sample>,
    /// The mean wind and its gusts, if any ([`wind`]).
    #[serde(default)]
    pub wind: Option<CellWind>,
}

/// One sea state's answers as a row of the seas table: brute force
/// (`bf_`), split-time (`st_`), flux and the wind; empty where a method
/// gave no answer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeasRow {
    /// Hs (m).
    pub hs_m: Option<f64>,
    /// Tz (s).
    pub tz_s: Option<f64>,
    /// Tp (s).
    pub tp_s: Option<f64>,
    /// The cell's probability in the scatter table.
    pub p_cell: Option<f64>,
    /// Brute force: capsizes counted.
    pub bf_capsizes: Option<u64>,
    /// Brute force: hours simulated.
    pub bf_exposure_h: Option<f64>,
    /// Brute force: the rate per hour.
    pub bf_rate_per_h: Option<f64>,
    /// Its 95% interval's lower end.
    pub bf_rate_lower_per_h: Option<f64>,
    /// Upper end.
    pub bf_rate_upper_per_h: Option<f64>,
    /// Brute force: P(capsize within T_exp).
    pub bf_probability: Option<f64>,
    /// Its interval's lower end.
    pub bf_p_lower: Option<f64>,
    /// Upper end.
    pub bf_p_upper: Option<f64>,
    /// Split-time: the rate per hour.
    pub st_rate_per_h: Option<f64>,
    /// Its 95% interval's lower end.
    pub st_rate_lower_per_h: Option<f64>,
    /// Upper end.
    pub st_rate_upper_per_h: Option<f64>,
    /// Split-time: P(capsize within T_exp).
    pub st_probability: Option<f64>,
    /// Its interval's lower end.
    pub st_p_lower: Option<f64>,
    /// Upper end.
    pub st_p_upper: Option<f64>,
    /// Flux: the rate per hour.
    pub flux_rate_per_h: Option<f64>,
    /// Flux: P(capsize within T_exp).
    pub flux_probability: Option<f64>,
    /// Brute force: the roll variance (deg²).
    pub roll_variance_deg2: Option<f64>,
    /// Brute force: the mean roll (deg).
    pub roll_mean_deg: Option<f64>,
    /// The mean wind speed (m/s).
    pub wind_m_s: Option<f64>,
    /// The wind heeling lever (m).
    pub wind_lever_m: Option<f64>,
    /// The static heel under the mean wind (deg).
    pub static_heel_deg: Option<f64>,
    /// The capsize angle to lee (deg).
    pub capsize_lee_deg: Option<f64>,
    /// The capsize angle to windward (deg).
    pub capsize_windward_deg: Option<f64>,
}

impl CellAnswer {
    /// The answers as a row of the seas table.
    pub fn row(&self) -> SeasRow {
        let b = self.brute_force.as_ref();
        let s = self.split_time.as_ref();
        let f = self.flux.as_ref();
        let w = self.wind.as_ref();
        SeasRow {
            hs_m: self.hs_m,
            tz_s: self.tz_s,
            tp_s: self.tp_s,
            p_cell: self.p_cell,
            bf_capsizes: b.map(|b| b.capsizes),
            bf_exposure_h: b.map(|b| b.exposure_h),
            bf_rate_per_h: b.and_then(|b| b.rate_per_h),
            bf_rate_lower_per_h: b.map(|b| b.lower_per_h),
            bf_rate_upper_per_h: b.map(|b| b.upper_per_h),
            bf_probability: b.and_then(|b| b.probability),
            bf_p_lower: b.map(|b| b.p_lower),
            bf_p_upper: b.map(|b| b.p_upper),
            st_rate_per_h: s.map(|s| s.rate_per_h),
            st_rate_lower_per_h: s.map(|s| s.lower_per_h),
            st_rate_upper_per_h: s.map(|s| s.upper_per_h),
            st_probability: s.map(|s| s.probability),
            st_p_lower: s.map(|s| s.p_lower),
            st_p_upper: s.map(|s| s.p_upper),
            flux_rate_per_h: f.map(|f| f.rate_per_h),
            flux_probability: f.map(|f| f.probability),
            roll_variance_deg2: b.map(|b| b.roll_variance),
            roll_mean_deg: b.map(|b| b.roll_mean),
            wind_m_s: w.map(|w| w.speed_m_s),
            wind_lever_m: w.and_then(|w| w.lever_m),
            static_heel_deg: w.map(|w| w.static_heel_deg),
            capsize_lee_deg: w.map(|w| w.capsize_lee_deg),
            capsize_windward_deg: w.map(|w| w.capsize_windward_deg),
        }
    }
}

impl CellAnswer {
    /// The headline estimate's ([`CellAnswer::best`]) rate per hour
    /// (`None`: an upper bound only) and its 95% interval.
    pub fn best_rate(&self) -> Option<(Option<f64>, f64, f64)> {
        match self.best.as_ref()?.method {
            SeasMethod::SplitTime => self
                .split_time
                .as_ref()
                .map(|s| (Some(s.rate_per_h), s.lower_per_h, s.upper_per_h)),
            SeasMethod::BruteForce => self
                .brute_force
                .as_ref()
                .map(|b| (b.rate_per_h, b.lower_per_h, b.upper_per_h)),
            SeasMethod::Flux => self
                .flux
                .as_ref()
                .map(|f| (Some(f.rate_per_h), f.rate_per_h, f.rate_per_h)),
        }
    }
}

/// The headline estimate of a cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Best {
    /// Which method.
    pub method: SeasMethod,
    /// P(capsize within T_exp): `None` for an upper bound only.
    pub probability: Option<f64>,
    /// Its interval.
    pub p_lower: f64,
    /// Upper end.
    pub p_upper: f64,
}

/// The long-term probability Σ p_cell·P_cell of a scatter table, per method.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LongTerm {
    /// The method.
    pub method: SeasMethod,
    /// Σ p·P over the cells that have this method's estimate.
    pub probability: f64,
    /// Σ p·P at the lower ends.
    pub lower: f64,
    /// Σ p·P at the upper ends (brute force: the upper bound where no
    /// capsize was seen).
    pub upper: f64,
    /// Σ p over the cells included.
    pub p_covered: f64,
}

impl LongTerm {
    /// Σ p_cell·P_cell by `method` over `cells` (each with its `p_cell`).
    pub fn of(cells: &[CellAnswer], method: SeasMethod) -> Option<Self> {
        let mut lt = Self {
            method,
            probability: 0.0,
            lower: 0.0,
            upper: 0.0,
            p_covered: 0.0,
        };
        let mut any = false;
        for c in cells {
            let p = c.p_cell.unwrap_or(0.0);
            let got = match method {
                SeasMethod::BruteForce => c
                    .brute_force
                    .as_ref()
                    .map(|b| (b.probability.unwrap_or(0.0), b.p_lower, b.p_upper)),
                SeasMethod::SplitTime => c
                    .split_time
                    .as_ref()
                    .map(|s| (s.probability, s.p_lower, s.p_upper)),
                SeasMethod::Flux => c
                    .flux
                    .as_ref()
                    .map(|f| (f.probability, f.probability, f.probability)),
            };
            if let Some((v, lo, hi)) = got {
                any = true;
                lt.probability += p * v;
                lt.lower += p * lo;
                lt.upper += p * hi;
                lt.p_covered += p;
            }
        }
        any.then_some(lt)
    }
}

/// What a cell is: its sea (if any) and its probability.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CellLabel {
    /// Hs (m).
    pub hs_m: Option<f64>,
    /// Tz (s).
    pub tz_s: Option<f64>,
    /// Tp (s).
    pub tp_s: Option<f64>,
    /// p_cell.
    pub p_cell: Option<f64>,
}
