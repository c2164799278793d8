//! `capsize roll …`: simulate, poincare, floquet, sweep. Each maps its
//! options onto its spec ([`capsize::spec::run`]), calls `run()` and
//! formats the result.

use crate::CliResult;
use crate::args::{ModelArgs, ModelKind};
use crate::output::{csv_rows, print_json, write_atomic};
use crate::plot::{LineChart, Series};
use capsize::spec::run::{
    DEFAULT_SWEEP_STEPS, FloquetSpec, PoincareSpec, RunSpec, SimulateSpec, SweepOrder, SweepSpec,
    SweptParameter,
};
use capsize_roll::poincare::Outcome;
use capsize_roll::solve::StopReason;
use capsize_roll::sweep;
use clap::{Args, Subcommand};
use serde_json::json;
use std::path::PathBuf;

/// Integration settings shared by the roll commands: a [`RunSpec`].
#[derive(Args, Clone, Debug)]
pub struct IntegratorArgs {
    /// Relative tolerance of the adaptive Dormand–Prince 5(4) integrator.
    #[arg(long, default_value_t = RunSpec::default().rtol)]
    pub rtol: f64,
    /// Absolute tolerance.
    #[arg(long, default_value_t = RunSpec::default().atol)]
    pub atol: f64,
    /// Use fixed-step RK4 with this many steps per forcing period instead.
    #[arg(long)]
    pub rk4_steps: Option<usize>,
    /// Capsize bound |x| ≥ x_cap (default: the hilltops of the potential,
    /// |x| = 1 for cubic/seventh, x = 1 for the escape equation).
    #[arg(long, conflicts_with = "no_capsize")]
    pub x_cap: Option<f64>,
    /// Do not stop at capsize.
    #[arg(long)]
    pub no_capsize: bool,
}

impl From<&IntegratorArgs> for RunSpec {
    fn from(a: &IntegratorArgs) -> Self {
        Self {
            rtol: a.rtol,
            atol: a.atol,
            rk4_steps: a.rk4_steps,
            capsize: !a.no_capsize,
            x_cap: a.x_cap,
        }
    }
}

/// Initial state and section phase.
#[derive(Args, Clone, Debug)]
pub struct StartArgs {
    /// Initial scaled roll x0 = φ0/φ_v.
    #[arg(long, default_value_t = SimulateSpec::default().y0[0], allow_hyphen_values = true)]
    pub x0: f64,
    /// Initial scaled roll velocity ẋ0.
    #[arg(long, default_value_t = SimulateSpec::default().y0[1], allow_hyphen_values = true)]
    pub v0: f64,
    /// Start time τ0 (scaled).
    #[arg(long, default_value_t = SimulateSpec::default().tau0, allow_hyphen_values = true)]
    pub tau0: f64,
}

impl StartArgs {
    fn y0(&self) -> [f64; 2] {
        [self.x0, self.v0]
    }
}

/// Roll-dynamics commands.
#[derive(Subcommand)]
pub enum RollCommand {
    /// Integrate the scaled roll equation: time series (CSV/JSON) and plots
    /// of x(τ) and the phase portrait; a JSON summary goes to stdout.
    Simulate {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        integ: IntegratorArgs,
        #[command(flatten)]
        start: StartArgs,
        /// Duration in forcing periods T = 2π/Ω.
        #[arg(long, default_value_t = SimulateSpec::default().periods)]
        periods: f64,
        /// End at this τ instead of τ0 + periods·T.
        #[arg(long, allow_hyphen_values = true)]
        tau_end: Option<f64>,
        /// Output samples per forcing period (interpolated); 0 = every step.
        #[arg(long, default_value_t = SimulateSpec::default().samples_per_period)]
        samples_per_period: usize,
        /// Sample at the exact times τ0 + k·T instead (stroboscopic).
        #[arg(long)]
        stroboscopic: bool,
        /// Record the zero crossings of x.
        #[arg(long)]
        zero_crossings: bool,
        /// Record crossings of x through these values (repeatable).
        #[arg(long, allow_hyphen_values = true)]
        threshold: Vec<f64>,
        /// Write the time series as CSV (tau,x,xdot).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Write the time series as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Plot x(τ) to this PNG/SVG.
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Plot the phase portrait (x, ẋ) to this PNG/SVG.
        #[arg(long)]
        phase_plot: Option<PathBuf>,
    },
    /// Iterate the stroboscopic (Poincaré) map: period-n detection (n ≤ 16),
    /// escape, transient length, Floquet multipliers; JSON to stdout.
    Poincare {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        integ: IntegratorArgs,
        #[command(flatten)]
        start: StartArgs,
        /// The most map iterations (forcing periods).
        #[arg(long, default_value_t = PoincareSpec::default().iterations)]
        iterations: usize,
        /// The largest period looked for.
        #[arg(long, default_value_t = PoincareSpec::default().max_period)]
        max_period: usize,
        /// Distance (max-norm) under which section points coincide.
        #[arg(long, default_value_t = PoincareSpec::default().convergence)]
        convergence: f64,
        /// Keep iterating to `--iterations` (e.g. to draw a chaotic section).
        #[arg(long)]
        no_stop: bool,
        /// Do not refine a detected orbit (no Floquet multipliers).
        #[arg(long)]
        no_refine: bool,
        /// Write the section points as CSV (k,x,xdot).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Plot the section to this PNG/SVG.
        #[arg(long)]
        plot: Option<PathBuf>,
    },
    /// The Floquet multipliers (each `[re, im]`) and monodromy matrix of the
    /// orbit through (x0, ẋ0) at phase τ0 over n forcing periods (the point
    /// not refined); JSON to stdout.
    Floquet {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        start: StartArgs,
        /// The forcing periods of the orbit.
        #[arg(long, default_value_t = FloquetSpec::default().n)]
        n: usize,
        /// Relative tolerance of the integration.
        #[arg(long, default_value_t = FloquetSpec::default().rtol)]
        rtol: f64,
        /// Absolute tolerance.
        #[arg(long, default_value_t = FloquetSpec::default().atol)]
        atol: f64,
    },
    /// Sweep Ω or F up and/or down reusing the last state: steady-state
    /// amplitude, periods and Poincaré points (a bifurcation diagram).
    Sweep {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        integ: IntegratorArgs,
        #[command(flatten)]
        start: StartArgs,
        /// The swept parameter: `forcing` or `omega`.
        #[arg(long, default_value_t = SweepSpec::default().parameter)]
        param: SweptParameter,
        /// First value.
        #[arg(long, allow_hyphen_values = true)]
        from: f64,
        /// Last value.
        #[arg(long, allow_hyphen_values = true)]
        to: f64,
        /// Number of values.
        #[arg(long, default_value_t = DEFAULT_SWEEP_STEPS)]
        steps: usize,
        /// Sweep direction: `up`, `down` or `both` (independently).
        #[arg(long, default_value_t = SweepSpec::default().direction)]
        direction: SweepOrder,
        /// The most transient periods per value.
        #[arg(long, default_value_t = SweepSpec::default().transient)]
        transient: usize,
        /// Periods recorded per value when no period ≤ --max-period is found.
        #[arg(long, default_value_t = SweepSpec::default().record)]
        record: usize,
        /// The largest period looked for.
        #[arg(long, default_value_t = SweepSpec::default().max_period)]
        max_period: usize,
        /// Distance (max-norm) under which section points coincide.
        #[arg(long, default_value_t = SweepSpec::default().convergence)]
        convergence: f64,
        /// Write one row per Poincaré point as CSV.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Write the full result as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Plot the bifurcation diagram (Poincaré x vs parameter).
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Plot the amplitude (x_max − x_min)/2 vs parameter.
        #[arg(long)]
        amplitude_plot: Option<PathBuf>,
    },
}

fn stop_json(stop: StopReason) -> serde_json::Value {
    match stop {
        StopReason::EndTime => json!("end_time"),
        StopReason::Event { index } => json!({ "event": index }),
    }
}

fn model_label(m: &ModelArgs) -> String {
    let fam = match m.model {
        ModelKind::Escape => "escape".to_string(),
        ModelKind::Cubic => "cubic".to_string(),
        ModelKind::Seventh => format!("seventh a1={} a2={}", m.a1, m.a2),
        ModelKind::Poly => "polynomial".to_string(),
        ModelKind::Gz => "GZ curve".to_string(),
        ModelKind::Hull => format!("hull {}", m.hull.as_deref().unwrap_or("?")),
    };
    format!("{fam}, ζ={}, F={}, Ω={}", m.zeta, m.forcing, m.omega)
}

/// The model label without the swept parameter.
fn sweep_label(m: &ModelArgs, param: SweptParameter) -> String {
    let full = model_label(m);
    let drop = match param {
        SweptParameter::Omega => format!(", Ω={}", m.omega),
        SweptParameter::Forcing => format!(", F={}", m.forcing),
    };
    full.replace(&drop, "")
}

impl RollCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {
            Self::Simulate {
                model,
                integ,
                start,
                periods,
                tau_end,
                samples_per_period,
                stroboscopic,
                zero_crossings,
                threshold,
                csv: csv_path,
                json: json_path,
                plot,
                phase_plot,
            } => {
                let m = model.build()?;
                let spec = SimulateSpec {
                    run: (&integ).into(),
                    y0: start.y0(),
                    tau0: start.tau0,
                    periods,
                    tau_end,
                    samples_per_period,
                    stroboscopic,
                    zero_crossings,
                    thresholds: threshold,
                };
                let run = spec.run(&m)?;
                let sol = &run.solution;
                let names = &run.event_names;
                if let Some(p) = &csv_path {
                    write_atomic(p, csv_rows(&sol.samples())?.as_bytes())?;
                }
                if let Some(p) = &json_path {
                    let v = json!({
                        "tau": sol.t,
                        "x": sol.y.iter().map(|y| y[0]).collect::<Vec<_>>(),
                        "xdot": sol.y.iter().map(|y| y[1]).collect::<Vec<_>>(),
                    });
                    write_atomic(p, serde_json::to_string(&v)?.as_bytes())?;
                }
                let title = model_label(&model);
                if let Some(p) = &plot {
                    let pts: Vec<(f64, f64)> =
                        sol.t.iter().zip(&sol.y).map(|(t, y)| (*t, y[0])).collect();
                    LineChart {
                        title: format!("Roll x(τ): {title}"),
                        x_label: "τ = ω0·t".into(),
                        y_label: "x = φ/φ_v".into(),
                        series: vec![Series::line("x(τ)", pts, 0)],
                        ..LineChart::default()
                    }
                    .save(p)?;
                }
                if let Some(p) = &phase_plot {
                    let pts: Vec<(f64, f64)> = sol.y.iter().map(|y| (y[0], y[1])).collect();
                    LineChart {
                        title: format!("Phase portrait: {title}"),
                        x_label: "x = φ/φ_v".into(),
                        y_label: "dx/dτ".into(),
                        series: vec![Series::line("trajectory", pts, 0)],
                        ..LineChart::default()
                    }
                    .save(p)?;
                }
                print_json(&json!({
                    "stop": stop_json(sol.stop),
                    "capsized": run.capsized(),
                    "tau_final": sol.t_final,
                    "x_final": sol.y_final[0],
                    "xdot_final": sol.y_final[1],
                    "samples": sol.t.len(),
                    "events": sol.events.iter().map(|e| json!({
                        "event": names[e.index], "tau": e.t, "x": e.y[0], "xdot": e.y[1]
                    })).collect::<Vec<_>>(),
                    "steps_accepted": sol.stats.accepted,
                    "steps_rejected": sol.stats.rejected,
                    "rhs_evaluations": sol.stats.evaluations,
                }))
            }
            Self::Poincare {
                model,
                integ,
                start,
                iterations,
                max_period,
                convergence,
                no_stop,
                no_refine,
                csv: csv_path,
                plot,
            } => {
                let m = model.build()?;
                let spec = PoincareSpec {
                    run: (&integ).into(),
                    y0: start.y0(),
                    tau0: start.tau0,
                    iterations,
                    max_period,
                    convergence,
                    refine: !no_refine,
                    stop: !no_stop,
                };
                let r = spec.run(&m)?;
                if let Some(p) = &csv_path {
                    write_atomic(p, csv_rows(&r.section_points())?.as_bytes())?;
                }
                let (outcome, keep) = match &r.outcome {
                    Outcome::Periodic {
                        period,
                        transient,
                        orbit,
                    } => (
                        json!({
                            "kind": "periodic",
                            "period": period,
                            "transient": transient,
                            "orbit": orbit,
                            "stable": orbit.as_ref().map(|o| o.is_stable()),
                        }),
                        r.points.len() - transient,
                    ),
                    Outcome::Escaped { iteration, tau } => (
                        json!({ "kind": "escaped", "iteration": iteration, "tau": tau }),
                        0,
                    ),
                    Outcome::NotConverged => {
                        (json!({ "kind": "not_converged" }), r.points.len() / 2)
                    }
                };
                if let Some(p) = &plot {
                    let split = r.points.len() - keep;
                    let tr: Vec<(f64, f64)> =
                        r.points[..split].iter().map(|y| (y[0], y[1])).collect();
                    let at: Vec<(f64, f64)> =
                        r.points[split..].iter().map(|y| (y[0], y[1])).collect();
                    let mut series = vec![Series::points("transient", tr, 6)];
                    if !at.is_empty() {
                        series.push(Series::points("steady state", at, 1));
                    }
                    LineChart {
                        title: format!(
                            "Poincaré section at τ0 = {}: {}",
                            start.tau0,
                            model_label(&model)
                        ),
                        x_label: "x = φ/φ_v".into(),
                        y_label: "dx/dτ".into(),
                        series,
                        ..LineChart::default()
                    }
                    .save(p)?;
                }
                print_json(&json!({
                    "tau0": r.tau0,
                    "forcing_period": r.period_t,
                    "iterations": r.points.len() - 1,
                    "outcome": outcome,
                    "last_point": r.points.last(),
                }))
            }
            Self::Floquet {
                model,
                start,
                n,
                rtol,
                atol,
            } => {
                let m = model.build()?;
                let spec = FloquetSpec {
                    y0: start.y0(),
                    tau0: start.tau0,
                    n,
                    rtol,
                    atol,
                };
                let (mu, monodromy) = spec.run(&m)?;
                print_json(&json!({
                    "tau0": spec.tau0,
                    "y0": spec.y0,
                    "periods": spec.n,
                    "multipliers": mu,
                    "monodromy": monodromy,
                }))
            }
            Self::Sweep {
                model,
                integ,
                start,
                param,
                from,
                to,
                steps,
                direction,
                transient,
                record,
                max_period,
                convergence,
                csv: csv_path,
                json: json_path,
                plot,
                amplitude_plot,
            } => {
                let m = model.build()?;
                let spec = SweepSpec {
                    run: (&integ).into(),
                    y0: start.y0(),
                    parameter: param,
                    values: SweepSpec::linspace(from, to, steps)?,
                    direction,
                    transient,
                    record,
                    max_period,
                    convergence,
                };
                let values = &spec.values;
                let r = spec.run(&m)?;
                if let Some(p) = &csv_path {
                    write_atomic(p, csv_rows(&r.rows())?.as_bytes())?;
                }
                if let Some(p) = &json_path {
                    write_atomic(p, serde_json::to_string(&r)?.as_bytes())?;
                }
                let pname = match param {
                    SweptParameter::Omega => "Ω = ω/ω0",
                    SweptParameter::Forcing => "F",
                };
                let by_dir = |up: bool,
                              f: &dyn Fn(&sweep::SweepPoint) -> Vec<(f64, f64)>|
                 -> Vec<(f64, f64)> {
                    r.points.iter().filter(|p| p.up == up).flat_map(f).collect()
                };
                let mut escaped_at: Vec<(f64, f64)> = Vec::new();
                for sp in r.points.iter().filter(|p| p.escaped) {
                    escaped_at.push((sp.value, 0.0));
                }
                // One chart per requested plot: up and down sweeps as points.
                let chart = |path: &std::path::Path,
                             title: &str,
                             y_label: &str,
                             pick: &dyn Fn(&sweep::SweepPoint) -> Vec<(f64, f64)>|
                 -> CliResult {
                    let mut series = Vec::new();
                    for (up, name, c) in [(true, "sweep up", 0), (false, "sweep down", 1)] {
                        let s = by_dir(up, pick);
                        if !s.is_empty() {
                            series.push(Series::points(name, s, c));
                        }
                    }
                    LineChart {
                        title: format!("{title}: {}", sweep_label(&model, param)),
                        x_label: pname.into(),
                        y_label: y_label.into(),
                        series,
                        ..LineChart::default()
                    }
                    .save(path)
                };
                if let Some(p) = &plot {
                    chart(
                        p,
                        "Bifurcation diagram",
                        "x on the Poincaré section",
                        &|sp| sp.points.iter().map(|y| (sp.value, y[0])).collect(),
                    )?;
                }
                if let Some(p) = &amplitude_plot {
                    chart(p, "Steady amplitude", "(x_max − x_min)/2", &|sp| {
                        vec![(sp.value, sp.amplitude)]
                    })?;
                }
                let escaped_first = |up: bool| {
                    r.points
                        .iter()
                        .filter(|p| p.up == up && p.escaped)
                        .map(|p| p.value)
                        .next()
                };
                let mut periods_seen: Vec<usize> =
                    r.points.iter().filter_map(|p| p.period).collect();
                periods_seen.sort_unstable();
                periods_seen.dedup();
                print_json(&json!({
                    "parameter": pname,
                    "values": values.len(),
                    "first_escape_up": escaped_first(true),
                    "first_escape_down": escaped_first(false),
                    "periods_seen": periods_seen,
                    "escaped_values": escaped_at.len(),
                }))
            }
        }
    }
}
