//! `capsize seas`: capsize rates in irregular beam seas for a ship (from its
//! ship file) or the scaled model. Parses, calls
//! [`capsize::spec::SeasSpec::run`] and writes seas.json, seas.csv, seas.md
//! and the plots.

use crate::CliResult;
use crate::args::ModelArgs;
use crate::output::{csv_rows, parse_range, write_atomic};
use crate::plot::{ContourMap, LineChart, Series};
use capsize::ShipFile;
use capsize::roll::seas::Synthesis;
use capsize::roll::seas::split_time::{Metric, TailModel};
use capsize::seas::{CellAnswer, SeasMethod};
use capsize::spec::seas::{SeasAnswer, SeasSpec, SeasTarget, SpectrumChoice};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// The spectrum family on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SpectrumArg {
    /// ITTC (Bretschneider) in Hs, Tz.
    Ittc,
    /// Pierson–Moskowitz in Hs.
    Pm,
    /// JONSWAP in Hs, Tp, γ.
    Jonswap,
}

/// The excitation's synthesis on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SynthesisArg {
    /// Rotating phasors at the jittered frequencies (exact).
    Phasors,
    /// One inverse FFT record per realisation.
    Fft,
}

/// The split-time distance on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum MetricArg {
    /// Energy with an exponential tail unless the data reject it, else
    /// roll-rate with a free GPD (the default).
    Auto,
    /// The kinetic-energy surplus (v·|v| − v_c²)/2.
    Energy,
    /// The roll-rate surplus v − v_c (as published).
    RollRate,
}

/// The split-time tail model on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TailArg {
    /// ξ = 0, with the exact interval.
    Exponential,
    /// ξ fitted, with the profile-likelihood interval (the default).
    Gpd,
}

/// A method on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum MethodArg {
    /// Direct Monte Carlo.
    BruteForce,
    /// The split-time method.
    SplitTime,
    /// The random-Melnikov flux.
    Flux,
}

/// Capsize rates in irregular beam seas: Monte Carlo, split-time and the
/// random-Melnikov flux for one sea state, a grid (Hs × Tz or Tp) or every
/// cell of a scatter table (CSV). A ship file's `[seas]` table gives the
/// defaults; options override it. Without SHIP, the scaled model of the
/// model options (with --omega0 and --phi-v, or --band).
#[derive(Args)]
pub struct SeasArgs {
    /// The ship description file (TOML); omit for the scaled model.
    ship: Option<PathBuf>,
    /// The output folder.
    #[arg(long, default_value = "seas")]
    out: PathBuf,
    /// Spectrum family.
    #[arg(long, value_enum)]
    spectrum: Option<SpectrumArg>,
    /// Hs (m): `v1,v2,…` or `a:b:step`.
    #[arg(long)]
    hs: Option<String>,
    /// Tz (s): `v1,v2,…` or `a:b:step`.
    #[arg(long)]
    tz: Option<String>,
    /// Tp (s) for JONSWAP: `v1,v2,…` or `a:b:step`.
    #[arg(long)]
    tp: Option<String>,
    /// JONSWAP γ.
    #[arg(long)]
    gamma: Option<f64>,
    /// A scatter table (CSV, the layout of examples/seas/rec34_north_atlantic.csv).
    #[arg(long)]
    scatter: Option<PathBuf>,
    /// Exposure time (h) of P(capsize within it).
    #[arg(long)]
    exposure: Option<f64>,
    /// Seed of the realisations.
    #[arg(long)]
    seed: Option<u64>,
    /// Realisations per sea state.
    #[arg(long)]
    realisations: Option<usize>,
    /// Components per realisation.
    #[arg(long)]
    components: Option<usize>,
    /// RK4 steps per natural period.
    #[arg(long)]
    steps_per_period: Option<usize>,
    /// The record per realisation after the transient (natural periods).
    #[arg(long)]
    record_periods: Option<f64>,
    /// The transient (natural periods).
    #[arg(long)]
    transient_periods: Option<f64>,
    /// Capsize angle (deg); default the angle of vanishing stability.
    #[arg(long)]
    angle: Option<f64>,
    /// Split-time intermediate angle as a fraction of the way from the
    /// equilibrium (the static heel under a wind) to the capsize angle.
    #[arg(long)]
    split_fraction: Option<f64>,
    /// Methods, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',')]
    methods: Vec<MethodArg>,
    /// Effective wave-slope coefficient r.
    #[arg(long)]
    r: Option<f64>,
    /// Scaled model: natural frequency ω0 (rad/s).
    #[arg(long)]
    omega0: Option<f64>,
    /// Scaled model: φ_v (deg).
    #[arg(long)]
    phi_v: Option<f64>,
    /// A resumable store of the finished sea states (JSON lines): run again
    /// with the same request to compute only the sea states missing.
    #[arg(long)]
    store: Option<PathBuf>,
    /// Scaled model: a flat forcing spectrum `Ωa,Ωb,S0` instead of a sea.
    #[arg(long, value_delimiter = ',')]
    band: Vec<f64>,
    /// The mean wind: `none`, `from_hs` (U10 of the fully developed
    /// Pierson–Moskowitz sea of each Hs) or a speed U10 in m/s; a ship heels
    /// under it by its [wind] windage.
    #[arg(long, allow_hyphen_values = true)]
    wind: Option<String>,
    /// The wind's gusts (Davenport) force the roll too.
    #[arg(long, conflicts_with = "no_gusts")]
    gusts: bool,
    /// No gusts (turns off the ship file's).
    #[arg(long)]
    no_gusts: bool,
    /// Davenport's surface drag coefficient κ of the gusts.
    #[arg(long, allow_hyphen_values = true)]
    gust_kappa: Option<f64>,
    /// The excitation's synthesis: phasors (exact, the default) or fft
    /// (one FFT record per realisation, frequencies on the record's grid).
    #[arg(long, value_enum)]
    synthesis: Option<SynthesisArg>,
    /// The split-time distance: auto (the default: energy with an
    /// exponential tail unless the data reject it, else roll-rate with a
    /// free GPD), energy or roll-rate.
    #[arg(long, value_enum)]
    split_metric: Option<MetricArg>,
    /// The split-time tail model: gpd (the default) or exponential.
    #[arg(long, value_enum)]
    split_tail: Option<TailArg>,
    #[command(flatten)]
    model: ModelArgs,
}

fn list(s: &Option<String>, what: &str) -> Result<Option<Vec<f64>>, String> {
    s.as_ref()
        .map(|v| parse_range(v).map_err(|e| format!("--{what}: {e}")))
        .transpose()
}

impl SeasArgs {
    fn spec(&self, base: Option<SeasSpec>) -> Result<SeasSpec, String> {
        let mut s = base.unwrap_or_default();
        if let Some(k) = self.spectrum {
            s.spectrum = match k {
                SpectrumArg::Ittc => SpectrumChoice::Ittc,
                SpectrumArg::Pm => SpectrumChoice::PiersonMoskowitz,
                SpectrumArg::Jonswap => SpectrumChoice::Jonswap,
            };
        }
        if let Some(v) = list(&self.hs, "hs")? {
            s.hs_m = v;
        }
        if let Some(v) = list(&self.tz, "tz")? {
            s.tz_s = v;
        }
        if let Some(v) = list(&self.tp, "tp")? {
            s.tp_s = v;
        }
        macro_rules! set {
            ($($f:ident => $g:ident),*) => { $( if let Some(v) = self.$f { s.$g = v; } )* };
        }
        set!(gamma => gamma, exposure => exposure_h, seed => seed, realisations => realisations,
             components => components, steps_per_period => steps_per_period,
             record_periods => record_periods, transient_periods => transient_periods,
             split_fraction => split_fraction);
        if self.scatter.is_some() {
            s.scatter = self.scatter.clone();
        }
        if self.angle.is_some() {
            s.angle_deg = self.angle;
        }
        if self.r.is_some() {
            s.wave_slope_coefficient = self.r;
        }
        if self.omega0.is_some() {
            s.omega0_rad_s = self.omega0;
        }
        if self.phi_v.is_some() {
            s.phi_v_deg = self.phi_v;
        }
        if let Some(w) = &self.wind {
            s.wind = w.parse().map_err(|e| format!("--wind: {e}"))?;
        }
        if self.gusts || self.no_gusts {
            s.gusts = self.gusts;
        }
        set!(gust_kappa => gust_kappa);
        if let Some(k) = self.synthesis {
            s.synthesis = match k {
                SynthesisArg::Phasors => Synthesis::Phasors,
                SynthesisArg::Fft => Synthesis::Fft,
            };
        }
        if let Some(m) = self.split_metric {
            s.split_metric = match m {
                MetricArg::Auto => Metric::Auto,
                MetricArg::Energy => Metric::Energy,
                MetricArg::RollRate => Metric::RollRate,
            };
        }
        if let Some(t) = self.split_tail {
            s.split_tail = match t {
                TailArg::Exponential => TailModel::Exponential,
                TailArg::Gpd => TailModel::Gpd,
            };
        }
        match self.band.as_slice() {
            [] => {}
            &[a, b, s0] => s.forcing_band = Some([a, b, s0]),
            _ => return Err("--band takes three numbers Ωa,Ωb,S0".into()),
        }
        if !self.methods.is_empty() {
            s.methods = self
                .methods
                .iter()
                .map(|m| match m {
                    MethodArg::BruteForce => SeasMethod::BruteForce,
                    MethodArg::SplitTime => SeasMethod::SplitTime,
                    MethodArg::Flux => SeasMethod::Flux,
                })
                .collect();
        }
        Ok(s)
    }

    /// Runs the command.
    pub fn run(self) -> CliResult {
        let cancel = cancel_flag();
        let pb = ProgressBar::new(1);
        pb.set_style(
            ProgressStyle::with_template("sea states [{bar:40}] {pos}/{len} {elapsed_precise}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        let progress = |done: usize, total: usize| {
            pb.set_length(total as u64);
            pb.set_position(done as u64);
        };
        let answer = match &self.ship {
            Some(path) => {
                let file = ShipFile::read(path)?;
                let base = path.parent().unwrap_or(Path::new("."));
                let spec = self.spec(file.seas.clone())?;
                let ship = file.ship(base)?;
                let roll = file.roll()?;
                let name = if file.name.is_empty() {
                    file.hull.source.clone()
                } else {
                    file.name.clone()
                };
                spec.plan(
                    SeasTarget::Ship {
                        name: &name,
                        ship: &ship,
                        axis: roll.axis,
                        r: roll.wave_slope_coefficient,
                        wind: file.wind.as_ref(),
                    },
                    Some(base),
                )?
                .run(self.store.as_deref(), Some(cancel), Some(&progress))?
            }
            None => {
                let spec = self.spec(None)?;
                let model = self.model.build()?;
                spec.plan(SeasTarget::Model(&model), None)?.run(
                    self.store.as_deref(),
                    Some(cancel),
                    Some(&progress),
                )?
            }
        };
        pb.finish_and_clear();
        write_all(&answer, &self.out)?;
        if answer.cancelled {
            eprintln!(
                "capsize: interrupted: {} finished sea state(s) written to {}",
                answer.cells.len(),
                self.out.display()
            );
        }
        Ok(())
    }
}

fn cancel_flag() -> &'static AtomicBool {
    static CANCEL: AtomicBool = AtomicBool::new(false);
    static ARMED: std::sync::Once = std::sync::Once::new();
    ARMED.call_once(|| {
        let _ = ctrlc::set_handler(|| CANCEL.store(true, Ordering::Relaxed));
    });
    &CANCEL
}

/// The CSV text of an answer (full precision).
pub fn seas_csv(a: &SeasAnswer) -> Result<String, crate::output::CsvError> {
    let mut s = String::new();
    if let Some(t) = &a.table {
        s.push_str(&format!("# scatter table: {}\n", t.name));
        if let Some(c) = &t.caveat {
            s.push_str(&format!("# caveat: {c}\n"));
        }
    }
    let rows: Vec<_> = a.cells.iter().map(CellAnswer::row).collect();
    s.push_str(&csv_rows(&rows)?);
    Ok(s)
}

fn write_all(a: &SeasAnswer, out: &Path) -> CliResult {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    write_atomic(
        &out.join("seas.json"),
        serde_json::to_string_pretty(a)?.as_bytes(),
    )?;
    write_atomic(&out.join("seas.csv"), seas_csv(a)?.as_bytes())?;
    write_atomic(&out.join("seas.md"), report(a).as_bytes())?;
    if let Some(c) = a.cells.first() {
        if let Some(b) = &c.brute_force {
            upcrossing_chart(b).save(&out.join("upcrossings.png"))?;
        }
        if let Some(s) = &c.sample {
            let (lee, windward) = c
                .wind
                .map_or((a.capsize_angle_deg, -a.capsize_angle_deg), |w| {
                    (w.capsize_lee_deg, w.capsize_windward_deg)
                });
            sample_chart(s, lee, windward).save(&out.join("sample.png"))?;
        }
        if let Some(s) = &c.split_time
            && !s.tail.is_empty()
        {
            tail_chart(s).save(&out.join("split_time_tail.png"))?;
        }
    }
    if let Some(r) = rate_map(a) {
        r.save(&out.join("rate_map.png"))?;
    }
    Ok(())
}

fn pct(p: Option<f64>) -> String {
    p.map_or("—".into(), |v| format!("{v:.3e}"))
}

/// The markdown report in words.
pub fn report(a: &SeasAnswer) -> String {
    let mut s = format!("# Capsize in irregular beam seas: {}\n\n", a.target);
    s.push_str(&format!(
        "Natural roll period {:.3} s (ω0 = {:.5} rad/s){}, capsize at {:.2}{}, r = {}. Spectrum {}. \
         Exposure time T_exp = {} h. {} realisations of {} components, {} RK4 steps per natural period, \
         {} natural periods each after a transient of {}, seed {}.\n\n",
        a.natural_period_s,
        a.omega0_rad_s,
        a.phi_v_deg.map_or(String::new(), |p| format!(", φ_v = {p:.2}°")),
        a.capsize_angle_deg,
        if a.phi_v_deg.is_some() { "°" } else { " (x)" },
        a.wave_slope_coefficient,
        a.spectrum,
        a.spec.exposure_h,
        a.spec.realisations,
        a.spec.components,
        a.spec.steps_per_period,
        a.spec.record_periods,
        a.spec.transient_periods,
        a.spec.seed
    ));
    if let Some(t) = &a.table {
        s.push_str(&format!("Scatter table: `{}`.", t.name));
        if let Some(c) = &t.caveat {
            s.push_str(&format!(" **Caveat:** {c}"));
        }
        s.push_str("\n\n");
        for lt in &t.long_term {
            s.push_str(&format!(
                "- long-term P(capsize within {} h) = Σ p_cell·P_cell by {}: {:.3e} (interval [{:.3e}, {:.3e}]), over cells of total probability {:.4}\n",
                a.spec.exposure_h,
                lt.method.name(),
                lt.probability,
                lt.lower,
                lt.upper,
                lt.p_covered
            ));
        }
        s.push('\n');
    }
    if a.spec.wind.is_some() {
        s.push_str(&wind_paragraph(a));
    }
    if a.cancelled {
        s.push_str("**Interrupted**: only the finished sea states are reported.\n\n");
    }
    for c in &a.cells {
        s.push_str(&format!(
            "## Hs = {} m, Tz = {} s, Tp = {} s{}\n\n",
            c.hs_m.map_or("—".into(), |v| format!("{v}")),
            c.tz_s.map_or("—".into(), |v| format!("{v:.3}")),
            c.tp_s.map_or("—".into(), |v| format!("{v:.3}")),
            c.p_cell
                .map_or(String::new(), |p| format!(", p_cell = {p:.4e}"))
        ));
        let t = a.spec.exposure_h;
        if let Some(best) = &c.best {
            let how = c
                .brute_force
                .as_ref()
                .filter(|_| best.method == SeasMethod::SplitTime)
                .map(|b| match b.rate_per_h {
                    Some(r) => format!(
                        "; brute force saw {} in {:.4e} h, rate {:.3e}/h",
                        b.capsizes, b.exposure_h, r
                    ),
                    None => format!(
                        "; brute force saw 0 in {:.4e} h, so below {:.3e}",
                        b.exposure_h, b.p_upper
                    ),
                })
                .unwrap_or_default();
            match best.probability {
                Some(p) => s.push_str(&format!(
                    "capsize within {t} h: probability {p:.3e}, 95% interval [{:.3e}, {:.3e}], by {}{how}.\n\n",
                    best.p_lower,
                    best.p_upper,
                    best.method.name()
                )),
                None => s.push_str(&format!(
                    "capsize within {t} h: brute force saw 0 capsizes, so the probability is below {:.3e} (95%).\n\n",
                    best.p_upper
                )),
            }
        }
        if let Some(w) = &c.wind {
            s.push_str(&wind_line(w, a.phi_v_deg.is_some()));
        }
        if let Some(b) = &c.brute_force {
            s.push_str(&format!(
                "- brute force: {} capsizes in {:.4e} h ({} realisations, {} in the transient, not counted): λ = {}/h, 95% [{:.3e}, {:.3e}]/h; P = {} [{:.3e}, {:.3e}]. Mean roll {:.4} [{:.4}, {:.4}], roll variance {:.4e} (linear theory {:.4e}).\n",
                b.capsizes,
                b.exposure_h,
                b.realisations,
                b.transient_capsizes,
                pct(b.rate_per_h),
                b.lower_per_h,
                b.upper_per_h,
                pct(b.probability),
                b.p_lower,
                b.p_upper,
                b.roll_mean,
                b.roll_mean_interval.0,
                b.roll_mean_interval.1,
                b.roll_variance,
                b.linear_variance
            ));
        }
        if let Some(st) = &c.split_time {
            s.push_str(&format!(
                "- split-time at {:.2}: {} upcrossings ({:.3e}/h), P(capsize | upcrossing) = {:.3e}; λ = {:.3e}/h, 95% [{:.3e}, {:.3e}]/h{}; P = {:.3e} [{:.3e}, {:.3e}]. Tail: {}.\n",
                st.angle_deg,
                st.upcrossings,
                st.upcrossing_rate_per_h,
                st.p_capsize,
                st.rate_per_h,
                st.lower_per_h,
                st.upper_per_h,
                if st.both_sides { " (both sides)" } else { "" },
                st.probability,
                st.p_lower,
                st.p_upper,
                st.tail_in_words()
            ));
        }
        if let Some(e) = &c.split_time_error {
            s.push_str(&format!("- split-time: no estimate ({e}).\n"));
        }
        if let Some(f) = &c.flux {
            s.push_str(&format!(
                "- flux: σ_M = {:.4e}, rate {:.3e}/h, P = {:.3e} (a screening upper estimate).\n",
                f.sigma_m, f.rate_per_h, f.probability
            ));
        }
        if let Some(e) = &c.flux_error {
            s.push_str(&format!("- flux: no estimate ({e}).\n"));
        }
        for line in &c.comparison {
            s.push_str(&format!("\n{line}\n"));
        }
        s.push('\n');
    }
    if let Some(t) = &a.table
        && let Some(c) = &t.caveat
    {
        s.push_str(&format!("Table `{}` caveat: {c}\n", t.name));
    }
    s
}

/// The wind of the request and where each formula comes from.
fn wind_paragraph(a: &SeasAnswer) -> String {
    let mut s = format!(
        "Wind: {}{}. The wind heels the ship to port (positive heel, the lee side); capsize is \
         counted past the lee or the windward capsize angle under the mean wind (or ±{} when an \
         angle is given). Sources:\n\n",
        match a.spec.wind {
            capsize::seas::WindChoice::FromHs => {
                "U10 tied to each sea state's Hs (Pierson–Moskowitz)".to_string()
            }
            capsize::seas::WindChoice::Speed(u) => format!("U10 = {u} m/s in every sea state"),
            capsize::seas::WindChoice::None => "none".into(),
        },
        if a.spec.gusts {
            format!(", with Davenport's gusts (κ = {})", a.spec.gust_kappa)
        } else {
            ", no gusts".into()
        },
        a.spec
            .angle_deg
            .map_or("the angle".into(), |v| format!("{v}°")),
    );
    for line in capsize::seas::wind::SOURCES {
        s.push_str(&format!("- {line}\n"));
    }
    s.push('\n');
    s
}

/// A sea state's wind in one line.
fn wind_line(w: &capsize::seas::CellWind, deg: bool) -> String {
    let u = if deg { "°" } else { " (x)" };
    format!(
        "- wind: U10 = {:.3} m/s{}{}, B = {:.5}: static heel {:.3}{u}, capsize angles {:.3}{u} (lee) and {:.3}{u} (windward){}.\n",
        w.speed_m_s,
        w.speed_19_5_m_s
            .map_or(String::new(), |v| format!(" (U19.5 = {v:.3} m/s)")),
        match (w.pressure_pa, w.lever_m) {
            (Some(p), Some(l)) => format!(", P = {p:.2} Pa, l_w = {l:.5} m"),
            _ => String::new(),
        },
        w.bias,
        w.static_heel_deg,
        w.capsize_lee_deg,
        w.capsize_windward_deg,
        w.gust_std_m_s
            .map_or(String::new(), |g| format!(", gusts σ_u = {g:.3} m/s")),
    )
}

fn upcrossing_chart(b: &capsize::seas::BruteForce) -> LineChart {
    let mc: Vec<(f64, f64)> = b
        .upcrossings
        .iter()
        .filter_map(|u| u.rate_per_h.map(|r| (u.angle_deg, r.log10())))
        .collect();
    let lo: Vec<(f64, f64)> = b
        .upcrossings
        .iter()
        .filter(|u| u.lower_per_h > 0.0)
        .map(|u| (u.angle_deg, u.lower_per_h.log10()))
        .collect();
    let hi: Vec<(f64, f64)> = b
        .upcrossings
        .iter()
        .map(|u| (u.angle_deg, u.upper_per_h.log10()))
        .collect();
    let rice: Vec<(f64, f64)> = b
        .upcrossings
        .iter()
        .filter(|u| u.rice_per_h > 0.0)
        .map(|u| (u.angle_deg, u.rice_per_h.log10()))
        .collect();
    LineChart {
        title: "Upcrossing rate against angle (Monte Carlo and Rice's linear line)".into(),
        x_label: "roll angle (deg)".into(),
        y_label: "log10 upcrossings per hour".into(),
        series: vec![
            Series::points("Monte Carlo", mc, 0),
            Series::dashed("95% lower", lo, 0),
            Series::dashed("95% upper", hi, 0),
            Series::line("Rice (linear roll)", rice, 1),
        ],
        ..Default::default()
    }
}

fn sample_chart(s: &capsize::seas::Sample, cap: f64, windward: f64) -> LineChart {
    let pts: Vec<(f64, f64)> = s
        .t_s
        .iter()
        .copied()
        .zip(s.roll_deg.iter().copied())
        .collect();
    let t1 = s.t_s.last().copied().unwrap_or(1.0);
    LineChart {
        title: format!(
            "Realisation {}: {}",
            s.realisation,
            if s.capsized { "capsizes" } else { "no capsize" }
        ),
        x_label: "t (s)".into(),
        y_label: "roll (deg)".into(),
        series: vec![
            Series::line("roll", pts, 0),
            Series::dashed("capsize angle", vec![(0.0, cap), (t1, cap)], 1),
            Series::dashed("", vec![(0.0, windward), (t1, windward)], 1),
        ],
        ..Default::default()
    }
}

fn tail_chart(s: &capsize::seas::SplitTimeAnswer) -> LineChart {
    // Empirical exceedance of the tail against the GPD's.
    let n = s.tail.len() as f64;
    let emp: Vec<(f64, f64)> = s
        .tail
        .iter()
        .enumerate()
        .map(|(i, &d)| (d, ((n - i as f64) / n).log10()))
        .collect();
    let (observed, unit) = match s.metric {
        Metric::Energy => ("observed d = (v·|v| − v_c²)/2", "scaled kinetic energy"),
        Metric::RollRate | Metric::Auto => ("observed d = v − v_c", "scaled roll rate"),
    };
    let mut series = vec![Series::points(observed, emp, 0)];
    if let Some((u, xi, sigma)) = s.fit {
        let d1 = s.tail.last().copied().unwrap_or(u).max(0.0);
        let pts = (0..=100)
            .filter_map(|k| {
                let d = u + (d1 - u) * k as f64 / 100.0;
                let z = 1.0 + xi * (d - u) / sigma;
                let p = if xi.abs() < 1e-12 {
                    (-(d - u) / sigma).exp()
                } else if z > 0.0 {
                    z.powf(-1.0 / xi)
                } else {
                    0.0
                };
                (p > 0.0).then(|| (d, p.log10()))
            })
            .collect();
        series.push(Series::line(
            match s.tail_model {
                TailModel::Exponential => format!("exponential (ξ = 0), σ = {sigma:.3e}"),
                TailModel::Gpd => format!("GPD ξ = {xi:.3}, σ = {sigma:.3e}"),
            },
            pts,
            1,
        ));
    }
    LineChart {
        title: format!(
            "Split-time tail at {:.2}: P(capsize | upcrossing) = {:.3e}",
            s.angle_deg, s.p_capsize
        ),
        x_label: format!("distance d ({unit})"),
        y_label: "log10 P(D > d | D > u)".into(),
        series,
        ..Default::default()
    }
}

/// The rate over (Hs, period) on a log scale: log10 of the headline rate
/// per hour (split-time, else brute force, else the flux), bilinear between
/// the sea states, with contour lines at every decade, labelled.
fn rate_map(a: &SeasAnswer) -> Option<ContourMap> {
    let (hs, per) = a.grid.as_ref()?;
    if hs.len() < 2 || per.len() < 2 {
        return None;
    }
    let rate = |c: &CellAnswer| -> Option<f64> {
        c.split_time
            .as_ref()
            .map(|s| s.rate_per_h)
            .or_else(|| c.brute_force.as_ref().and_then(|b| b.rate_per_h))
            .or_else(|| c.flux.as_ref().map(|f| f.rate_per_h))
            .filter(|r| *r > 0.0 && r.is_finite())
    };
    // The grid's axes must increase for the map; sort them with their cells.
    let order = |v: &[f64]| {
        let mut k: Vec<usize> = (0..v.len()).collect();
        k.sort_by(|&i, &j| v[i].total_cmp(&v[j]));
        k
    };
    let (oy, ox) = (order(hs), order(per));
    let nx = per.len();
    if a.cells.len() != hs.len() * nx {
        return None;
    }
    let z: Vec<Option<f64>> = oy
        .iter()
        .flat_map(|&i| ox.iter().map(move |&j| (i, j)))
        .map(|(i, j)| rate(&a.cells[i * nx + j]).map(f64::log10))
        .collect();
    let (lo, hi) = z
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let levels = if lo <= hi {
        (lo.ceil() as i32..=hi.floor() as i32)
            .map(|d| (f64::from(d), format!("1e{d}/h")))
            .collect()
    } else {
        Vec::new()
    };
    Some(ContourMap {
        title: format!("Capsize rate per hour: {}", a.target),
        x_label: if a.spectrum == "jonswap" {
            "Tp (s)".into()
        } else {
            "Tz (s)".into()
        },
        y_label: "Hs (m)".into(),
        z_label: "log10 rate per hour".into(),
        x: ox.iter().map(|&j| per[j]).collect(),
        y: oy.iter().map(|&i| hs[i]).collect(),
        z,
        levels,
    })
}
