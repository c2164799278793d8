//! `capsize melnikov`, `capsize hb`, `capsize loci`: capsize thresholds.

use crate::CliResult;
use crate::output::{csv, print_json, write_atomic};
use crate::plot::{LineChart, Series};
use crate::roll_cmds::ModelArgs;
use capsize_roll::Model;
use capsize_roll::locus::{LocusOptions, two_parameter_loci};
use capsize_roll::melnikov::Melnikov;
use capsize_roll::response::response_curve;
use capsize_roll::wedge::{LociOptions, Method, wedge};
use clap::{Args, Subcommand, ValueEnum};
use serde_json::json;
use std::path::{Path, PathBuf};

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
    fn omegas(&self) -> Result<Vec<f64>, String> {
        let ok =
            self.omega_min > 0.0 && self.omega_max > self.omega_min && self.omega_max.is_finite();
        if !ok {
            return Err(format!(
                "need 0 < --omega-min < --omega-max, got {} and {}",
                self.omega_min, self.omega_max
            ));
        }
        if self.points < 2 || self.points > 100_000 {
            return Err(format!("--points must be 2..=100000, got {}", self.points));
        }
        Ok((0..self.points)
            .map(|i| {
                self.omega_min
                    + (self.omega_max - self.omega_min) * i as f64 / (self.points - 1) as f64
            })
            .collect())
    }

    /// φ_v in radians ([`Model::phi_v_for_ak`] of `--phi-v`).
    fn phi_v(&self, model: &Model) -> Result<f64, capsize_roll::RollError> {
        model.phi_v_for_ak(self.phi_v)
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

/// Which quantity the capsize diagram plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Axis {
    /// The scaled forcing F.
    F,
    /// The wave slope Ak = F·φ_v/Ω².
    Ak,
}

/// Arguments of `capsize loci`.
#[derive(Args, Clone, Debug)]
pub struct LociArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    range: RangeArgs,
    /// Methods, comma-separated: hb, hb-N (e.g. hb-7), shooting.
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
    axis: Axis,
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
            Self::Loci(a) => print_json(&capsize_diagram(a)?),
        }
    }
}

fn with_ext(prefix: &Path, ext: &str) -> PathBuf {
    let mut s = prefix.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

fn run_melnikov(a: MelnikovArgs) -> CliResult {
    let model = a.model.build()?;
    let omegas = a.range.omegas()?;
    let phi_v = a.range.phi_v(&model)?;
    let mel = Melnikov::new(&model)?;
    let curve = mel.curve(&omegas, phi_v)?;
    let (w1, w2) = match &a.area {
        Some(v) => (v[0], v[1]),
        None => (a.range.omega_min, a.range.omega_max),
    };
    let c1 = mel.criterion1(a.range.omega_min, a.range.omega_max, phi_v)?;
    let s = mel.criterion2(w1, w2, phi_v)?;
    let summary = json!({
        "separatrix": format!("{:?}", mel.separatrix.kind),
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

fn read_overlay(path: &Path) -> Result<Vec<(f64, f64)>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() < 2 {
            continue;
        }
        match (cells[0].parse::<f64>(), cells[1].parse::<f64>()) {
            (Ok(w), Ok(v)) => out.push((w, v)),
            _ if i == 0 => {}
            _ => {
                return Err(format!(
                    "{}: line {}: expected omega,value",
                    path.display(),
                    i + 1
                ));
            }
        }
    }
    Ok(out)
}

/// Parses the arguments of `capsize loci` (without the command name), for
/// callers that run the same diagram, such as the demo.
pub(crate) fn loci_args<I, T>(args: I) -> Result<LociArgs, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    #[derive(clap::Parser)]
    struct Loci {
        #[command(flatten)]
        a: LociArgs,
    }
    let argv = std::iter::once(std::ffi::OsString::from("capsize loci"))
        .chain(args.into_iter().map(Into::into));
    Ok(<Loci as clap::Parser>::try_parse_from(argv)?.a)
}

/// `capsize loci`: computes the capsize diagram, writes PREFIX.{csv,json,png}
/// if `--out` is given, and returns the summary (Melnikov criteria, each
/// method's lowest point and area).
pub(crate) fn capsize_diagram(
    a: LociArgs,
) -> Result<serde_json::Value, Box<dyn std::error::Error + Send + Sync>> {
    let model = a.model.build()?;
    let omegas = a.range.omegas()?;
    let phi_v = a.range.phi_v(&model)?;
    let methods: Vec<Method> = a
        .method
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let opts = LociOptions {
        f_max: a.f_max,
        max_amplitude: a.max_amplitude,
        ..LociOptions::default()
    };
    let to_y = |w: f64, f: f64| match a.axis {
        Axis::F => f,
        Axis::Ak => f * phi_v / (w * w),
    };
    let mut series = Vec::new();
    let mut markers = Vec::new();
    let mut rows = Vec::new();
    let mut per_method = Vec::new();
    let mut y_max: f64 = 0.0;
    // Melnikov first (a restoring curve without saddles has none: skipped).
    let melnikov = Melnikov::new(&model).ok();
    if let Some(mel) = &melnikov {
        let curve = mel.curve(&omegas, phi_v)?;
        series.push(Series::dashed(
            "Melnikov",
            curve
                .iter()
                .map(|p| (p.omega, to_y(p.omega, p.f)))
                .collect(),
            6,
        ));
        for p in &curve {
            rows.push(vec![0.0, p.omega, f64::NAN, f64::NAN, p.f, p.ak]);
        }
    }
    for (k, &method) in methods.iter().enumerate() {
        let wg = wedge(&model, method, &omegas, &opts)?;
        let low = wg.lowest_point(&model, phi_v, &opts)?;
        let color = [0usize, 1, 2, 3, 4, 5, 7][k % 7];
        let fold: Vec<(f64, f64)> = wg
            .points
            .iter()
            .map(|p| (p.omega, p.f_fold.map_or(f64::NAN, |f| to_y(p.omega, f))))
            .collect();
        let inst: Vec<(f64, f64)> = wg
            .points
            .iter()
            .map(|p| {
                (
                    p.omega,
                    p.f_instability.map_or(f64::NAN, |f| to_y(p.omega, f)),
                )
            })
            .collect();
        let bound: Vec<(f64, f64)> = wg
            .points
            .iter()
            .map(|p| (p.omega, p.f.map_or(f64::NAN, |f| to_y(p.omega, f))))
            .collect();
        y_max = bound
            .iter()
            .map(|p| p.1)
            .filter(|v| v.is_finite())
            .fold(y_max, f64::max);
        let low_txt = match (&low, a.axis) {
            (Some(l), Axis::F) => format!(", lowest ({:.3}, {:.4})", l.omega_f, l.f0),
            (Some(l), Axis::Ak) => format!(", lowest ({:.3}, {:.4})", l.omega_ak, l.ak0),
            (None, _) => String::new(),
        };
        series.push(Series::line(format!("{method}: fold"), fold, color));
        series.push(Series::dashed(
            format!("{method}: {:?}", wg.instability).to_lowercase(),
            inst,
            color,
        ));
        series.push(Series::points(
            format!("{method}: wedge{low_txt}"),
            bound,
            color,
        ));
        if let Some(l) = low {
            let (x, y) = match a.axis {
                Axis::F => (l.omega_f, l.f0),
                Axis::Ak => (l.omega_ak, l.ak0),
            };
            markers.push((x, y, String::new()));
        }
        let m_id = (k + 1) as f64;
        for p in &wg.points {
            let f = p.f.unwrap_or(f64::NAN);
            rows.push(vec![
                m_id,
                p.omega,
                p.f_fold.unwrap_or(f64::NAN),
                p.f_instability.unwrap_or(f64::NAN),
                f,
                f * phi_v / (p.omega * p.omega),
            ]);
        }
        let area = wg.area(a.range.omega_min, a.range.omega_max, phi_v)?;
        let two = if a.two_parameter {
            if a.seeds > 100 {
                return Err(format!("--seeds must be 0..=100, got {}", a.seeds).into());
            }
            let (lo, hi) = (a.range.omega_min, a.range.omega_max);
            let mut seeds: Vec<f64> = (1..=a.seeds)
                .map(|i| lo + (hi - lo) * i as f64 / (a.seeds + 1) as f64)
                .collect();
            // At and beside the grid's lowest point: the boundary jumps there,
            // and its events may sit at a turn of a locus.
            seeds.extend(low.iter().flat_map(|l| {
                let d = 0.005 * (hi - lo);
                [l.omega_f - d, l.omega_f, l.omega_f + d]
            }));
            let lopts = LocusOptions {
                omega_min: lo,
                omega_max: hi,
                h_max: 0.02,
                max_steps: 400,
            };
            let l2 = two_parameter_loci(&model, method, &seeds, &opts, &lopts)?;
            let corner_txt = match (l2.corner, a.axis) {
                (Some(c), Axis::F) => format!(", lowest ({:.4}, {:.5})", c.omega, c.f),
                (Some(c), Axis::Ak) => {
                    format!(", lowest ({:.4}, {:.5})", c.omega, to_y(c.omega, c.f))
                }
                (None, _) => String::new(),
            };
            for (i, l) in l2.loci.iter().enumerate() {
                let label = if i == 0 {
                    format!("{method}: two-parameter loci{corner_txt}")
                } else {
                    String::new()
                };
                series.push(Series::dashed(
                    label,
                    l.omega
                        .iter()
                        .zip(&l.f)
                        .map(|(&w, &f)| (w, to_y(w, f)))
                        .collect(),
                    color,
                ));
            }
            if let Some(c) = l2.corner {
                markers.push((c.omega, to_y(c.omega, c.f), String::new()));
            }
            let corner = l2.corner.map(|c| {
                json!({"omega": c.omega, "F": c.f, "Ak": c.f * phi_v / (c.omega * c.omega), "amplitude": c.amplitude})
            });
            json!({"lowest_point": corner, "loci": l2.loci})
        } else {
            serde_json::Value::Null
        };
        per_method.push(json!({
            "method": method.to_string(), "method_id": m_id, "instability": wg.instability,
            "lowest_point": low, "area_Ak": area, "points": wg.points,
            "two_parameter": two,
        }));
    }
    if let Some(path) = &a.overlay {
        series.push(Series::line("overlay", read_overlay(path)?, 4));
    }
    let mel_json = match &melnikov {
        Some(mel) => json!({
            "separatrix": format!("{:?}", mel.separatrix.kind),
            "criterion1": mel.criterion1(a.range.omega_min, a.range.omega_max, phi_v)?,
            "criterion2_area_S": mel.criterion2(a.range.omega_min, a.range.omega_max, phi_v)?,
        }),
        None => serde_json::Value::Null,
    };
    let summary = json!({
        "phi_v_deg": phi_v.to_degrees(),
        "melnikov": mel_json,
        "methods": per_method.iter().map(|m| {
            let mut j = json!({"method": m["method"], "lowest_point": m["lowest_point"], "area_Ak": m["area_Ak"]});
            if !m["two_parameter"].is_null() {
                j["two_parameter_lowest_point"] = m["two_parameter"]["lowest_point"].clone();
            }
            j
        }).collect::<Vec<_>>(),
    });
    if let Some(prefix) = &a.out {
        let header = [
            "method_id",
            "omega",
            "F_fold",
            "F_instability",
            "F_boundary",
            "Ak_boundary",
        ];
        write_atomic(&with_ext(prefix, "csv"), csv(&header, rows).as_bytes())?;
        let full = json!({"summary": summary, "method_ids": "0 = Melnikov (F_boundary = F_M), then the methods in order", "methods": per_method});
        write_atomic(
            &with_ext(prefix, "json"),
            serde_json::to_string_pretty(&full)?.as_bytes(),
        )?;
        let y_label = match a.axis {
            Axis::F => "F (scaled forcing)".to_string(),
            Axis::Ak => format!("Ak (wave slope, φ_v = {:.1}°)", phi_v.to_degrees()),
        };
        let n_labels = series.iter().filter(|s| !s.name.is_empty()).count() as f64;
        let chart = LineChart {
            title: "Capsize diagram: Melnikov curve and steady-state wedge".into(),
            x_label: "Ω = ω/ω0".into(),
            y_label,
            series,
            markers,
            // Head room above the curves for the legend, a line per series.
            y_range: (y_max > 0.0).then_some((0.0, (1.25 + 0.05 * n_labels) * y_max)),
            x_range: Some((a.range.omega_min, a.range.omega_max)),
            ..Default::default()
        };
        chart.save(&with_ext(prefix, "png"))?;
    }
    Ok(summary)
}
