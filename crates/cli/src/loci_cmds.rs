//! `capsize melnikov`, `capsize hb`, `capsize loci`: capsize thresholds.

use crate::CliResult;
use crate::args::ModelArgs;
use crate::diagram_cmds::{DiagramAxis, diagram_summary, write_diagram};
use crate::output::with_ext;
use crate::output::{csv, print_json, write_atomic};
use crate::plot::{LineChart, Series};
use capsize::diagram::omega_grid;
use capsize::spec::read_pairs;
use capsize::{DiagramOptions, capsize_diagram};
use capsize_roll::melnikov::Melnikov;
use capsize_roll::response::response_curve;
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

/// The Ω range and the angle of vanishing stability.
#[derive(Args, Clone, Debug)]
pub struct RangeArgs {
    /// Lowest Ω.
    #[arg(long, default_value_t = 0.5)]
    pub omega_min: f64,
    /// Highest Ω.
    #[arg(long, default_value_t = 1.3)]
    pub omega_max: f64,
    /// Points along Ω.
    #[arg(long, default_value_t = 81)]
    pub points: usize,
    /// Angle of vanishing stability φ_v in degrees, for Ak = F·φ_v/Ω²
    /// (default: the GZ table's, else 50°).
    #[arg(long)]
    pub phi_v: Option<f64>,
}

impl RangeArgs {
    fn omegas(&self) -> Result<Vec<f64>, capsize::CapsizeError> {
        omega_grid(self.omega_min, self.omega_max, self.points)
    }

    /// φ_v in degrees: `--phi-v`, or a fitted model's table's.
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

/// Arguments of `capsize hb`.
#[derive(Args, Clone, Debug)]
pub struct HbArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Number of harmonics N (1 = the one-harmonic balance).
    #[arg(long, default_value_t = 1)]
    harmonics: usize,
    /// Lowest Ω.
    #[arg(long, default_value_t = 0.4)]
    omega_min: f64,
    /// Highest Ω.
    #[arg(long, default_value_t = 1.5)]
    omega_max: f64,
    /// Stop when max |x| exceeds this.
    #[arg(long, default_value_t = 1.2)]
    max_amplitude: f64,
    /// Output prefix: writes PREFIX.csv, PREFIX.json and PREFIX.png.
    #[arg(long)]
    out: Option<PathBuf>,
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
    #[arg(long, value_delimiter = ',', default_value = "hb,hb-7,shooting")]
    method: Vec<String>,
    /// The largest F followed along each response.
    #[arg(long, default_value_t = 0.6)]
    f_max: f64,
    /// A response beyond this max |x| counts as escaped.
    #[arg(long, default_value_t = 1.2)]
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
    #[arg(long, default_value_t = 4)]
    seeds: usize,
    /// Output prefix: writes PREFIX.csv, PREFIX.json and PREFIX.png.
    #[arg(long)]
    out: Option<PathBuf>,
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
    let omegas = a.range.omegas()?;
    let phi_v = model.phi_v_for_ak(a.range.phi_v_deg(&a.model))?;
    let mel = Melnikov::new(&model)?;
    let curve = mel.curve(&omegas, phi_v)?;
    let (w1, w2) = match &a.area {
        Some(v) => (v[0], v[1]),
        None => (a.range.omega_min, a.range.omega_max),
    };
    let c1 = mel.criterion1(a.range.omega_min, a.range.omega_max, phi_v)?;
    let s = mel.criterion2(w1, w2, phi_v)?;
    let summary = json!({
        "separatrix": mel.separatrix.kind,
        "saddle_energy": mel.separatrix.energy,
        "integral_h2_sq": mel.i2,
        "integral_abs_h2_cubed": mel.i3,
        "integral_h2_fourth": mel.i4,
        "phi_v_deg": phi_v.to_degrees(),
        "criterion1": c1,
        "criterion2": {"omega1": w1, "omega2": w2, "area_S": s},
        "points": curve.len(),
    });
    if let Some(prefix) = &a.out {
        let rows = curve.iter().map(|p| vec![p.omega, p.f, p.ak]);
        write_atomic(
            &with_ext(prefix, "csv"),
            csv(&["omega", "F_M", "Ak_min"], rows).as_bytes(),
        )?;
        let mut full = summary.clone();
        full["curve"] = serde_json::to_value(&curve)?;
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
    let rc = response_curve(
        &model,
        a.harmonics,
        a.omega_min,
        a.omega_max,
        a.max_amplitude,
    )?;
    let summary = json!({
        "F": rc.f, "harmonics": rc.harmonics, "instability": rc.instability,
        "points": rc.points.len(), "events": rc.events,
    });
    if let Some(prefix) = &a.out {
        let rows = rc.points.iter().map(|p| {
            vec![
                p.omega,
                p.amplitude,
                p.half_range,
                p.mean,
                f64::from(u8::from(p.stable)),
            ]
        });
        write_atomic(
            &with_ext(prefix, "csv"),
            csv(
                &["omega", "max_abs_x", "half_range", "mean", "stable"],
                rows,
            )
            .as_bytes(),
        )?;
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
    let opts = DiagramOptions {
        omega_min: a.range.omega_min,
        omega_max: a.range.omega_max,
        points: a.range.points,
        methods: a.method.clone(),
        f_max: a.f_max,
        max_amplitude: a.max_amplitude,
        two_parameter: a.two_parameter,
        seeds: a.seeds,
        phi_v_deg: a.range.phi_v_deg(&a.model),
        ..DiagramOptions::default()
    };
    let overlay = match &a.overlay {
        Some(path) => {
            let (w, v) = read_pairs(path, "omega,value")?;
            Some(w.into_iter().zip(v).collect())
        }
        None => None,
    };
    let diagram = capsize_diagram(&model, &opts)?;
    if let Some(prefix) = &a.out {
        write_diagram(prefix, &diagram, a.axis, overlay)?;
    }
    print_json(&diagram_summary(&diagram))
}
