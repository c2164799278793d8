//! The request of `capsize seas`: a sea state (or a grid of them, or a
//! scatter table), the exposure, the numerical settings and the methods; the
//! ship file's `[seas]` table and Python's keywords are spellings of it.

use crate::error::{Result, positive};
use crate::seas::wind::{CellWind, DEFAULT_GUST_KAPPA, JobWind, ShipWindage, WindChoice};
use crate::seas::{
    self, CellAnswer, CellLabel, CellSettings, LongTerm, ScatterTable, SeasMethod, Target, invalid,
};
use crate::ship::Ship;
use capsize_hydro::Axis;
use capsize_hydro::wind::Wind;
use capsize_roll::Model;
use capsize_roll::seas::split_time::{Metric, TailModel};
use capsize_roll::seas::wind::{Davenport, GustForcing};
use capsize_roll::seas::{ForcingSpectrum, SeaSpectrum, SlopeCoefficient, Synthesis};
use capsize_roll::sweep_store::SweepStore;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

mod plan;
mod wind;

pub use plan::{SeasPlan, SeasStore};

/// The sea spectrum's family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumChoice {
    /// ITTC two-parameter (Bretschneider) in Hs and Tz.
    #[default]
    Ittc,
    /// Pierson–Moskowitz in Hs alone (its Tz follows from Hs).
    PiersonMoskowitz,
    /// JONSWAP in Hs, Tp and γ (σ = 0.07 / 0.09).
    Jonswap,
}

/// A sea state with its label.
type SeaCell = (CellLabel, SeaSpectrum);

/// The most sea states of one request.
pub const MAX_CELLS: usize = 10_000;

/// The request (every field has a default; see [`SeasSpec::default`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeasSpec {
    /// The spectrum's family.
    pub spectrum: SpectrumChoice,
    /// Significant wave heights Hs (m): one, or the rows of a grid.
    pub hs_m: Vec<f64>,
    /// Zero-upcrossing periods Tz (s) of ITTC: one, or the grid's columns.
    pub tz_s: Vec<f64>,
    /// Peak periods Tp (s) of JONSWAP: one, or the grid's columns.
    pub tp_s: Vec<f64>,
    /// JONSWAP's peak enhancement γ ≥ 1.
    pub gamma: f64,
    /// A scatter table (CSV, the Rec. 34 layout): every cell is run in ITTC
    /// with its (Hs, Tz), instead of `hs_m` × `tz_s`.
    pub scatter: Option<PathBuf>,
    /// The exposure time T_exp of P(capsize within T_exp) (h).
    pub exposure_h: f64,
    /// The seed of the realisations (realisation i is the same whatever
    /// the threads or the split).
    pub seed: u64,
    /// Realisations per sea state.
    pub realisations: usize,
    /// Components N per realisation.
    pub components: usize,
    /// RK4 steps per natural period.
    pub steps_per_period: usize,
    /// The transient discarded, in natural periods.
    pub transient_periods: f64,
    /// Each realisation's record after the transient, in natural periods.
    pub record_periods: f64,
    /// The capsize angle (deg); `None`: the angle of vanishing stability
    /// (the model's hilltop).
    pub angle_deg: Option<f64>,
    /// The split-time intermediate angle as a fraction of the way from the
    /// equilibrium (the upright, or the static heel under a mean wind) to
    /// the capsize angle, in (0, 1).
    pub split_fraction: f64,
    /// The methods.
    pub methods: Vec<SeasMethod>,
    /// The effective wave-slope coefficient r; `None`: the ship file's, or 1.
    pub wave_slope_coefficient: Option<f64>,
    /// The scaled model's natural frequency ω0 (rad/s), for hours (the
    /// ship's own is used for a ship).
    pub omega0_rad_s: Option<f64>,
    /// The scaled model's φ_v (deg), which scales a sea to S_F (a ship's
    /// own is used for a ship).
    pub phi_v_deg: Option<f64>,
    /// The scaled model's forcing spectrum given directly as a flat band
    /// [Ωa, Ωb, S0] instead of a sea.
    pub forcing_band: Option<[f64; 3]>,
    /// The mean wind ([`crate::seas::wind`]): `"none"`, `"from_hs"` (U10 of
    /// the fully developed Pierson–Moskowitz sea of each Hs) or a speed
    /// U10 in m/s. A ship heels under it by its `[wind]` windage; the
    /// scaled model's mean moment is its own bias B.
    pub wind: WindChoice,
    /// Whether the wind's gusts (Davenport's spectrum) force the roll too.
    pub gusts: bool,
    /// Davenport's surface drag coefficient κ of the gusts, in (0, 0.05].
    pub gust_kappa: f64,
    /// How each realisation's excitation is evaluated: `"phasors"` (the
    /// jittered frequencies exactly, the default) or `"fft"` (one inverse
    /// FFT record per realisation on the half-step grid, the frequencies
    /// rounded to the record's grid, several times faster; see
    /// [`capsize_roll::seas::synthesis`]).
    pub synthesis: Synthesis,
    /// The split-time distance: `"auto"` (the default: the energy one with
    /// an exponential tail where the data do not reject ξ = 0, else the
    /// roll-rate one with a free GPD, as published), `"roll_rate"`
    /// (v − v_c) or `"energy"` (the kinetic-energy surplus
    /// (v·|v| − v_c²)/2 at the intermediate angle); see
    /// [`capsize_roll::seas::split_time::Metric`].
    pub split_metric: Metric,
    /// The split-time tail model: `"gpd"` (ξ fitted, the profile-likelihood
    /// interval, the default) or `"exponential"` (ξ = 0 with its exact
    /// interval; not with `"auto"`, which chooses the tail itself); see
    /// [`capsize_roll::seas::split_time::TailModel`].
    pub split_tail: TailModel,
}

impl Default for SeasSpec {
    fn default() -> Self {
        Self {
            spectrum: SpectrumChoice::Ittc,
            hs_m: vec![4.0],
            tz_s: vec![8.0],
            tp_s: vec![],
            gamma: 3.3,
            scatter: None,
            exposure_h: 3.0,
            seed: 1,
            realisations: 64,
            components: 100,
            steps_per_period: 40,
            transient_periods: 20.0,
            record_periods: 400.0,
            angle_deg: None,
            split_fraction: 0.5,
            methods: vec![
                SeasMethod::BruteForce,
                SeasMethod::SplitTime,
                SeasMethod::Flux,
            ],
            wave_slope_coefficient: None,
            omega0_rad_s: None,
            phi_v_deg: None,
            forcing_band: None,
            wind: WindChoice::None,
            gusts: false,
            gust_kappa: DEFAULT_GUST_KAPPA,
            synthesis: Synthesis::Phasors,
            split_metric: Metric::default(),
            split_tail: TailModel::default(),
        }
    }
}

/// What the answers are for.
pub enum SeasTarget<'a> {
    /// A ship with its roll particulars, GZ about `axis`; `r` the ship
    /// file's effective wave-slope coefficient (the spec's overrides it).
    Ship {
        /// The ship's name for reports.
        name: &'a str,
        /// The ship.
        ship: &'a Ship,
        /// The GZ axis.
        axis: Axis,
        /// r from the ship file.
        r: f64,
        /// The ship file's `[wind]` windage, if any (needed for a wind).
        wind: Option<&'a Wind>,
    },
    /// The scaled model (its regular forcing is replaced by the sea).
    Model(&'a Model),
}

/// The scatter table an answer used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableInfo {
    /// The table's name.
    pub name: String,
    /// Its caveat, repeated in every output.
    pub caveat: Option<String>,
    /// Σ p_cell·P_cell per method.
    pub long_term: Vec<LongTerm>,
}

/// Every answer of a request.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeasAnswer {
    /// What it is for.
    pub target: String,
    /// ω0 (rad/s).
    pub omega0_rad_s: f64,
    /// Natural period (s).
    pub natural_period_s: f64,
    /// φ_v (deg), if the model has one.
    pub phi_v_deg: Option<f64>,
    /// r.
    pub wave_slope_coefficient: f64,
    /// The capsize angle without wind (deg, or x without φ_v); under a mean
    /// wind each sea state's angles are in its `wind`.
    pub capsize_angle_deg: f64,
    /// The spectrum's family (`band` for a flat S_F).
    pub spectrum: String,
    /// The request.
    pub spec: SeasSpec,
    /// The sea states, in order (rows of Hs, then periods; or the table's).
    pub cells: Vec<CellAnswer>,
    /// The grid's axes when a grid of Hs × period was run.
    pub grid: Option<(Vec<f64>, Vec<f64>)>,
    /// The scatter table, if one was used.
    pub table: Option<TableInfo>,
    /// Whether a cancel cut the run short (the cells present are finished).
    pub cancelled: bool,
}

fn all_positive(name: &'static str, v: &[f64]) -> Result<()> {
    for &x in v {
        positive(name, x)?;
    }
    Ok(())
}

impl SeasSpec {
    /// Checks every field (the table is read in [`SeasSpec::run`]).
    pub fn validate(&self) -> Result<()> {
        all_positive("Hs (m)", &self.hs_m)?;
        all_positive("Tz (s)", &self.tz_s)?;
        all_positive("Tp (s)", &self.tp_s)?;
        if self.gamma.is_nan() || self.gamma < 1.0 {
            return Err(invalid(
                "gamma",
                format!("must be >= 1, got {}", self.gamma),
            ));
        }
        positive("exposure time (h)", self.exposure_h)?;
        if self.realisations == 0 {
            return Err(invalid("realisations", "must be >= 1"));
        }
        if self.components == 0 {
            return Err(invalid("components", "must be >= 1"));
        }
        positive("record (natural periods)", self.record_periods)?;
        if let Some(a) = self.angle_deg {
            positive("capsize angle (deg)", a)?;
        }
        if !(self.split_fraction > 0.0 && self.split_fraction < 1.0) {
            return Err(invalid(
                "split fraction",
                format!("must be in (0, 1), got {}", self.split_fraction),
            ));
        }
        if self.methods.is_empty() {
            return Err(invalid("methods", "give at least one"));
        }
        self.split_metric.check_tail(self.split_tail)?;
        if let Some(r) = self.wave_slope_coefficient {
            positive("wave slope coefficient r", r)?;
        }
        if let Some(w) = self.omega0_rad_s {
            positive("omega0 (rad/s)", w)?;
        }
        if let Some(p) = self.phi_v_deg {
            positive("phi_v (deg)", p)?;
        }
        if self.scatter.is_none() && self.forcing_band.is_none() {
            if self.hs_m.is_empty() {
                return Err(invalid("Hs (m)", "give at least one"));
            }
            match self.spectrum {
                SpectrumChoice::Ittc if self.tz_s.is_empty() => {
                    return Err(invalid("Tz (s)", "ITTC needs at least one Tz"));
                }
                SpectrumChoice::Jonswap if self.tp_s.is_empty() => {
                    return Err(invalid("Tp (s)", "JONSWAP needs at least one Tp"));
                }
                _ => {}
            }
            let n = self.hs_m.len() * self.periods().len().max(1);
            if n > MAX_CELLS {
                return Err(invalid(
                    "grid",
                    format!("{n} sea states exceed {MAX_CELLS}"),
                ));
            }
        }
        self.wind.validate()?;
        if self.gusts && !self.wind.is_some() {
            return Err(invalid(
                "gusts",
                "gusts need a mean wind: give wind = \"from_hs\" or a speed in m/s",
            ));
        }
        if !(self.gust_kappa > 0.0 && self.gust_kappa <= 0.05) {
            return Err(invalid(
                "gust kappa",
                format!(
                    "Davenport's surface drag coefficient must be in (0, 0.05], got {}",
                    self.gust_kappa
                ),
            ));
        }
        if self.scatter.is_some() && self.spectrum != SpectrumChoice::Ittc {
            return Err(invalid(
                "scatter",
                "a scatter table in (Hs, Tz) is run with the ITTC spectrum",
            ));
        }
        Ok(())
    }

    fn periods(&self) -> &[f64] {
        match self.spectrum {
            SpectrumChoice::Ittc => &self.tz_s,
            SpectrumChoice::Jonswap => &self.tp_s,
            SpectrumChoice::PiersonMoskowitz => &[],
        }
    }

    /// The sea states: the table's cells, or Hs × period.
    fn cells(&self, base: Option<&Path>) -> Result<(Vec<SeaCell>, Option<ScatterTable>)> {
        if let Some(p) = &self.scatter {
            let path = match base {
                Some(b) if p.is_relative() => b.join(p),
                _ => p.clone(),
            };
            let t = ScatterTable::read(&path)?;
            let cells = t
                .cells
                .iter()
                .map(|c| {
                    Ok((
                        CellLabel {
                            hs_m: Some(c.hs_m),
                            tz_s: Some(c.tz_s),
                            tp_s: None,
                            p_cell: Some(c.p),
                        },
                        SeaSpectrum::bretschneider_tz(c.hs_m, c.tz_s)?,
                    ))
                })
                .collect::<Result<Vec<_>>>()?;
            return Ok((cells, Some(t)));
        }
        let mut out = Vec::new();
        for &hs in &self.hs_m {
            match self.spectrum {
                SpectrumChoice::PiersonMoskowitz => {
                    let s = SeaSpectrum::pierson_moskowitz_hs(hs)?;
                    let m = s.moments();
                    out.push((
                        CellLabel {
                            hs_m: Some(hs),
                            tz_s: Some(m.tz_s),
                            tp_s: Some(m.tp_s),
                            p_cell: None,
                        },
                        s,
                    ));
                }
                SpectrumChoice::Ittc => {
                    for &tz in &self.tz_s {
                        let s = SeaSpectrum::bretschneider_tz(hs, tz)?;
                        out.push((
                            CellLabel {
                                hs_m: Some(hs),
                                tz_s: Some(tz),
                                tp_s: None,
                                p_cell: None,
                            },
                            s,
                        ));
                    }
                }
                SpectrumChoice::Jonswap => {
                    for &tp in &self.tp_s {
                        let s = SeaSpectrum::jonswap(hs, tp, self.gamma)?;
                        out.push((
                            CellLabel {
                                hs_m: Some(hs),
                                tz_s: None,
                                tp_s: Some(tp),
                                p_cell: None,
                            },
                            s,
                        ));
                    }
                }
            }
        }
        Ok((out, None))
    }

    /// Runs the request for `target`; a relative scatter path is read from
    /// `base`. `cancel`, when set, stops after the sea state running (the
    /// answer keeps the finished ones); `progress` is called with (sea
    /// states done, total).
    pub fn run(
        &self,
        target: SeasTarget<'_>,
        base: Option<&Path>,
        cancel: Option<&AtomicBool>,
        progress: Option<&dyn Fn(usize, usize)>,
    ) -> Result<SeasAnswer> {
        self.plan(target, base)?.run(None, cancel, progress)
    }

    /// [`SeasSpec::run`] with the finished sea states kept in the resumable
    /// store at `store` (JSON lines, [`capsize_roll::sweep_store`]): a run
    /// stopped (cancelled, killed) and started again with the same request
    /// and target computes only the sea states missing, and its answer is
    /// bitwise the answer of a run in one go.
    pub fn run_stored(
        &self,
        target: SeasTarget<'_>,
        base: Option<&Path>,
        store: &Path,
        cancel: Option<&AtomicBool>,
        progress: Option<&dyn Fn(usize, usize)>,
    ) -> Result<SeasAnswer> {
        self.plan(target, base)?.run(Some(store), cancel, progress)
    }

    /// The work of the request for `target`, sea state by sea state (for a
    /// front end that runs the sea states, or the parts of their brute-force
    /// runs, elsewhere: [`SeasPlan::cell`], [`SeasPlan::records`],
    /// [`SeasPlan::cell_from_records`] and [`SeasPlan::answer`]).
    pub fn plan(&self, target: SeasTarget<'_>, base: Option<&Path>) -> Result<SeasPlan> {
        self.validate()?;
        let (t, r, windage) = match target {
            SeasTarget::Ship {
                name,
                ship,
                axis,
                r,
                wind,
            } => {
                let restoring = ship.restoring(axis)?;
                let p = ship.particulars(&restoring)?;
                let mut model = ship.model(&restoring, 0.0, 1.0)?;
                model.forcing.f = 0.0;
                let windage = match (self.wind.is_some(), wind) {
                    (false, _) => None,
                    (true, None) => {
                        return Err(invalid(
                            "wind",
                            "the ship has no windage: a mean wind needs the ship file's [wind] table",
                        ));
                    }
                    (true, Some(w)) => Some((
                        ShipWindage::of(ship, &restoring, w)?,
                        restoring.gm_m * restoring.curve.phi_v,
                    )),
                };
                (
                    Target {
                        name: name.to_string(),
                        model,
                        omega0_rad_s: p.omega0(),
                        phi_v_rad: Some(restoring.curve.phi_v),
                    },
                    self.wave_slope_coefficient.unwrap_or(r),
                    windage,
                )
            }
            SeasTarget::Model(m) => {
                let w0 = self.omega0_rad_s.ok_or_else(|| {
                    invalid(
                        "omega0 (rad/s)",
                        "the scaled model needs its natural frequency omega0 for rates per hour",
                    )
                })?;
                if self.wind.is_some() && !self.gusts {
                    return Err(invalid(
                        "wind",
                        "the scaled model has no windage: its mean wind moment is its bias B, and \
                         a wind speed only scales its gusts (give gusts = true, or no wind)",
                    ));
                }
                if self.gusts && m.bias <= 0.0 {
                    return Err(invalid(
                        "gusts",
                        format!(
                            "the scaled model's gusts act through its mean wind moment, the bias B \
                             (> 0, heeling to positive x): got B = {}",
                            m.bias
                        ),
                    ));
                }
                let mut model = m.clone();
                model.forcing.f = 0.0;
                (
                    Target {
                        name: "scaled model".into(),
                        model,
                        omega0_rad_s: w0,
                        phi_v_rad: self.phi_v_deg.map(f64::to_radians),
                    },
                    self.wave_slope_coefficient.unwrap_or(1.0),
                    None,
                )
            }
        };
        let (lo, hi) = capsize_roll::events::hilltops(&t.model);
        let x_cap = match self.angle_deg {
            Some(a) => {
                if t.phi_v_rad.is_none() {
                    return Err(invalid(
                        "capsize angle (deg)",
                        "the scaled model needs phi_v_deg to take an angle in degrees",
                    ));
                }
                t.x_of_deg(a)
            }
            None => match (lo, hi) {
                (Some(l), Some(h)) => h.min(-l),
                (None, Some(h)) => h,
                (Some(l), None) => -l,
                (None, None) => {
                    return Err(invalid(
                        "capsize angle (deg)",
                        "the restoring curve has no hilltop: give angle_deg",
                    ));
                }
            },
        };
        let settings = CellSettings {
            exposure_h: self.exposure_h,
            seed: self.seed,
            realisations: self.realisations,
            components: self.components,
            steps_per_period: self.steps_per_period,
            transient_periods: self.transient_periods,
            record_periods: self.record_periods,
            bounds: (-x_cap, x_cap),
            x_s: self.split_fraction * x_cap,
            methods: self.methods.clone(),
            sample: true,
            synthesis: self.synthesis,
            split_metric: self.split_metric,
            split_tail: self.split_tail,
            amplitudes: capsize_roll::seas::Amplitudes::Deterministic,
        };
        let r_coef = SlopeCoefficient::constant(r)?;
        let mut jobs: Vec<(CellLabel, ForcingSpectrum)> = Vec::new();
        let (table, grid, spectrum) = if let Some([a, b, s0]) = self.forcing_band {
            jobs.push((CellLabel::default(), ForcingSpectrum::band(a, b, s0)?));
            (None, None, "band".to_string())
        } else {
            let phi_v = t.phi_v_rad.ok_or_else(|| {
                invalid(
                    "phi_v (deg)",
                    "the scaled model in a sea needs phi_v_deg (or give forcing_band)",
                )
            })?;
            let (cells, table) = self.cells(base)?;
            for (label, sea) in cells {
                jobs.push((
                    label,
                    ForcingSpectrum::from_sea(sea, t.omega0_rad_s, phi_v, r_coef.clone())?,
                ));
            }
            let grid = (table.is_none() && jobs.len() > 1).then(|| {
                (
                    self.hs_m.clone(),
                    match self.spectrum {
                        SpectrumChoice::PiersonMoskowitz => vec![],
                        _ => self.periods().to_vec(),
                    },
                )
            });
            let name = match (&table, self.spectrum) {
                (Some(_), _) | (None, SpectrumChoice::Ittc) => "ittc",
                (None, SpectrumChoice::PiersonMoskowitz) => "pierson_moskowitz",
                (None, SpectrumChoice::Jonswap) => "jonswap",
            };
            (table, grid, name.to_string())
        };
        let mut winds = Vec::with_capacity(jobs.len());
        for (label, forcing) in &mut jobs {
            let w = self.cell_wind(&t, windage.as_ref(), label.hs_m)?;
            if let (Some(w), true) = (&w, self.gusts) {
                let gusts = GustForcing::new(
                    Davenport::new(w.report.speed_m_s, self.gust_kappa)?,
                    w.report.bias,
                    t.omega0_rad_s,
                )?;
                *forcing = forcing.clone().with_gusts(gusts);
            }
            winds.push(w);
        }
        Ok(SeasPlan {
            spec: self.clone(),
            target: t,
            r,
            x_cap,
            settings,
            jobs,
            winds,
            table,
            grid,
            spectrum,
        })
    }
}
