//! `capsize melnikov`, `capsize hb`, `capsize loci`: capsize thresholds,
//! the options of [`MelnikovSpec`], [`HbSpec`] and [`LociSpec`].

use crate::CliResult;
use crate::args::ModelArgs;
use crate::diagram_cmds::{DiagramAxis, diagram_summary, write_diagram};
use crate::output::with_ext;
use crate::output::{csv_rows, print_json, write_atomic};
use crate::plot::{LineChart, Series};
use capsize::spec::read_pairs;
use capsize::spec::{HbSpec, LociSpec, MelnikovSpec};
use clap::{Args, Subcommand};
use serde_json::json;
use std::path::PathBuf;

/// Capsize-threshold commands.
#[derive(Subcommand)]
pub enum LociCommand {
    /// Melnikov threshold F_M(Ω) and Ak_min(Ω) of transient capsize, with
    /// criterion 1 (minimum) and criterion 2 (area between Ω1 and Ω2).
    Melnikov(MelnikovArgs),
    /// Harmonic-balance response curve x(Ω) at the fixed F of `--forcing`.
    Hb(HbArgs),
    /// Capsize diagram: the Melnikov curve and the steady-state wedge (fold
    /// and flip/symmetry-breaking loci) by one or more methods.
    Loci(LociArgs),
}

/// The defaults of the diagram, shown in the help.
fn dflt() -> LociSpec {
    LociSpec::default()
}

/// The Ω range and the angle of vanishing stability.
#[derive(Args, Clone, Debug)]
pub struct RangeArgs {
    /// Lowest Ω.
    #[arg(long, default_value_t = dflt().omega_min)]
    pub omega_min: f64,
    /// Highest Ω.
    #[arg(long, default_value_t = dflt().omega_max)]
    pub omega_max: f64,
    /// Points along Ω.
    #[arg(long, default_value_t = dflt().points)]
    pub points: usize,
    /// Angle of vanishing stability φ_v in degrees, for Ak = F·φ_v/Ω²
    /// (default: the GZ table's, else 50°).
    #[arg(long)]
    pub phi_v: Option<f64>,
}

impl RangeArgs {
    /// φ_v in degrees: `--phi-v`, or a fitted model's table's (known once
    /// the model is built).
    fn phi_v_deg(&self, model: &ModelArgs) -> Option<f64> {
        self.phi_v.or(model.phi_v_hint_deg())
    }
}

/// Arguments of `capsize melnikov`.
#[derive(Args, Clone, Debug)]
pub struct MelnikovArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    range: RangeArgs,
    /// Criterion 2's interval [Ω1, Ω2] (default: the whole range).
    #[arg(long, num_args = 2, value_names = ["OMEGA1", "OMEGA2"])]
    area: Option<Vec<f64>>,
    /// Output prefix: writes PREFIX.csv, PREFIX.json and PREFIX.png.
    #[arg(long)]
    out: Option<PathBuf>,
}

impl MelnikovArgs {
    /// The request, once the model is built (for a fitted table's φ_v).
    fn spec(&self) -> MelnikovSpec {
        MelnikovSpec {
            omega_min: self.range.omega_min,
            omega_max: self.range.omega_max,
            points: self.range.points,
            omegas: None,
            phi_v_deg: self.range.phi_v_deg(&self.model),
            area: self.area.as_deref().and_then(|v| match v {
                [a, b] => Some([*a, *b]),
                _ => None,
            }),
        }
    }
}

/// Arguments of `capsize hb`.
#[derive(Args, Clone, Debug)]
pub struct HbArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Number of harmonics N (1 = the one-harmonic balance).
    #[arg(long, default_value_t = HbSpec::default().harmonics)]
    harmonics: usize,
    /// Lowest Ω.
    #[arg(long, default_value_t = HbSpec::default().omega_min)]
    omega_min: f64,
    /// Highest Ω.
    #[arg(long, default_value_t = HbSpec::default().omega_max)]
    omega_max: f64,
    /// Stop when max |x| exceeds this.
    #[arg(long, default_value_t = HbSpec::default().max_amplitude)]
    max_amplitude: f64,
    /// Output prefix: writes PREFIX.csv, PREFIX.json and PREFIX.png.
    #[arg(long)]
    out: Option<PathBuf>,
}

impl From<&HbArgs> for HbSpec {
    fn from(a: &HbArgs) -> Self {
        Self {
            harmonics: a.harmonics,
            omega_min: a.omega_min,
            omega_max: a.omega_max,
            max_amplitude: a.max_amplitude,
        }
    }
}

/// Arguments of `capsize loci`.
#[derive(Args, Clone, Debug)]
pub struct LociArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    range: RangeArgs,
    /// Methods, comma-separated: hb, hb-N (e.g. hb-7), shooting, and
    /// simulation (the escape boundary of the motion followed from rest as
    /// F is raised, drawn beside the loci and compared with them).
    #[arg(long, value_delimiter = ',', default_value = capsize::spec::loci::DEFAULT_METHODS)]
    method: Vec<String>,
    /// The largest F followed along each response.
    #[arg(long, default_value_t = dflt().f_max)]
    f_max: f64,
    /// A response beyond this max |x| counts as escaped.
    #[arg(long, default_value_t = dflt().max_amplitude)]
    max_amplitude: f64,
    /// The plotted quantity.
    #[arg(long, value_enum, default_value = "f")]
    axis: DiagramAxis,
    /// A CSV of `omega,value` rows to overlay (e.g. an integrity contour); a
    /// header line is skipped.
    #[arg(long)]
    overlay: Option<PathBuf>,
    /// Also continue the fold and flip/pitchfork loci in two parameters
    /// (Ω, F) by the extended system, seeded at SEEDS evenly spaced Ω and
    /// at and beside the grid's lowest point, and report the wedge's lowest point
    /// on them.
    #[arg(long)]
    two_parameter: bool,
    /// The number of evenly spaced seeds of `--two-parameter`.
    #[arg(long, default_value_t = dflt().seeds)]
    seeds: usize,
    /// Output prefix: writes PREFIX.csv, PREFIX.json and PREFIX.png.
    #[arg(long)]
    out: Option<PathBuf>,
}

impl LociArgs {
    /// The request, once the model is built (for a fitted table's φ_v).
    fn spec(&self) -> LociSpec {
        LociSpec {
            omega_min: self.range.omega_min,
            omega_max: self.range.omega_max,
            points: self.range.points,
            methods: self.method.clone(),
            f_max: self.f_max,
            max_amplitude: self.max_amplitude,
            two_parameter: self.two_parameter,
            seeds: self.seeds,
            phi_v_deg: self.range.phi_v_deg(&self.model),
            ..LociSpec::default()
        }
    }
}

impl LociCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {
            Self::Melnikov(a) => run_melnikov(a),
            Self::Hb(a) => run_hb(a),
            Self::Loci(a) => run_loci(a),
        }
    }
}

fn run_melnikov(a: MelnikovArgs) -> CliResult {
    let model = a.model.build()?;
    let r = a.spec().run(&model)?;
    let (curve, c1) = (&r.curve, r.criterion1);
    let summary = json!({
        "separatrix": r.separatrix,
        "saddle_energy": r.saddle_energy,
        "integral_h2_sq": r.integral_h2_sq,
        "integral_abs_h2_cubed": r.integral_abs_h2_cubed,
        "integral_h2_fourth": r.integral_h2_fourth,
        "phi_v_deg": r.phi_v_deg,
        "criterion1": c1,
        "criterion2": {"omega1": r.area_omegas[0], "omega2": r.area_omegas[1], "area_S": r.area_s},
        "points": curve.len(),
    });
    if let Some(prefix) = &a.out {
        let rows: Vec<_> = curve.iter().map(|p| p.row()).collect();
        write_atomic(&with_ext(prefix, "csv"), csv_rows(&rows)?.as_bytes())?;
        let mut full = summary.clone();
        full["curve"] = serde_json::to_value(curve)?;
        write_atomic(
            &with_ext(prefix, "json"),
            serde_json::to_string_pretty(&full)?.as_bytes(),
        )?;
        let chart = LineChart {
            title: "Melnikov threshold of transient capsize".into(),
            x_label: "Ω = ω/ω0".into(),
            y_label: "F_M (scaled forcing)".into(),
            series: vec![Series::line(
                "F_M(Ω)",
                curve.iter().map(|p| (p.omega, p.f)).collect(),
                0,
            )],
            markers: vec![(
                c1.omega_f,
                c1.f_min,
                format!("min F_M = {:.4} at Ω = {:.3}", c1.f_min, c1.omega_f),
            )],
            ..Default::default()
        };
        chart.save(&with_ext(prefix, "png"))?;
    }
    print_json(&summary)
}

fn run_hb(a: HbArgs) -> CliResult {
    let model = a.model.build()?;
    let rc = HbSpec::from(&a).run(&model)?;
    let summary = json!({
        "F": rc.f, "harmonics": rc.harmonics, "instability": rc.instability,
        "points": rc.points.len(), "events": rc.events,
    });
    if let Some(prefix) = &a.out {
        let rows: Vec<_> = rc.points.iter().map(|p| p.row()).collect();
        write_atomic(&with_ext(prefix, "csv"), csv_rows(&rows)?.as_bytes())?;
        let mut full = summary.clone();
        full["curve"] = serde_json::to_value(&rc.points)?;
        write_atomic(
            &with_ext(prefix, "json"),
            serde_json::to_string_pretty(&full)?.as_bytes(),
        )?;
        let gap = |keep: bool| -> Vec<(f64, f64)> {
            rc.points
                .iter()
                .map(|p| {
                    (
                        p.omega,
                        if p.stable == keep {
                            p.amplitude
                        } else {
                            f64::NAN
                        },
                    )
                })
                .collect()
        };
        let chart = LineChart {
            title: format!(
                "Response curve, {}-harmonic balance, F = {}",
                rc.harmonics, rc.f
            ),
            x_label: "Ω = ω/ω0".into(),
            y_label: "max |x| (x = φ/φ_v)".into(),
            series: vec![
                Series::line("stable", gap(true), 0),
                Series::dashed("unstable", gap(false), 1),
            ],
            markers: rc
                .events
                .iter()
                .map(|e| (e.omega, e.amplitude, format!("{:?}", e.kind)))
                .collect(),
            ..Default::default()
        };
        chart.save(&with_ext(prefix, "png"))?;
    }
    print_json(&summary)
}

fn run_loci(a: LociArgs) -> CliResult {
    let model = a.model.build()?;
    let spec = a.spec();
    let overlay = match &a.overlay {
        Some(path) => {
            let (w, v) = read_pairs(path, "omega,value")?;
            Some(w.into_iter().zip(v).collect())
        }
        None => None,
    };
    let diagram = spec.run(&model)?;
    if let Some(prefix) = &a.out {
        write_diagram(prefix, &diagram, a.axis, overlay)?;
    }
    print_json(&diagram_summary(&diagram))
}
