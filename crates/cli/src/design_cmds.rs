//! `capsize design`: the four criteria of [SCT] over the seventh-order
//! restoring curves (a1, a2), their optima, and the report answering the
//! [SCT] section 5 (computed by `capsize::design`).

use crate::CliResult;
use crate::args::PrintArgs;
use crate::output::{CsvError, aligned_table, bar, csv_records, fixed, reporter, write_atomic};
use crate::plot::{LineChart, Raster, Series};
use capsize::design::{Constraint, Design, DesignCriterion, HullFamily, feasible};
use capsize::design::{DesignMapOptions, DesignSpec};
use clap::Args;
use plotters::style::RGBColor;
use std::path::{Path, PathBuf};

/// The library's defaults of a design study, shown in the help.
fn dflt() -> DesignSpec {
    DesignSpec::default()
}

/// Arguments of `capsize design`.
#[derive(Args, Clone, Debug)]
pub struct DesignArgs {
    /// The folder to write into: design.json, design_map.csv, design.md and
    /// one PNG per criterion.
    #[arg(long)]
    out: PathBuf,
    /// Place this ship (a description file, TOML) on the maps: its
    /// restoring curve's seventh-order fit (a1, a2), as `capsize fit
    /// SHIP.toml` finds it; the bounds widen to hold it, and it is marked
    /// on every map.
    #[arg(long, value_name = "SHIP.toml")]
    ship: Option<PathBuf>,
    /// The ship file's loading condition (by default its `[loading]`, else
    /// its first condition).
    #[arg(long, requires = "ship")]
    condition: Option<String>,
    /// Map points per axis (41 for the full map).
    #[arg(long, default_value_t = dflt().map.grid)]
    grid: usize,
    /// Linear damping ratio ζ.
    #[arg(long, default_value_t = dflt().map.zeta)]
    zeta: f64,
    /// Angle of vanishing stability φ_v (deg) for Ak.
    #[arg(long, default_value_t = dflt().map.phi_v_deg)]
    phi_v: f64,
    /// Bounds of a1.
    #[arg(long, num_args = 2, value_names = ["LO", "HI"], default_values_t = [dflt().map.a1_range.0, dflt().map.a1_range.1])]
    a1: Vec<f64>,
    /// Bounds of a2.
    #[arg(long, num_args = 2, value_names = ["LO", "HI"], default_values_t = [dflt().map.a2_range.0, dflt().map.a2_range.1])]
    a2: Vec<f64>,
    /// Constraint (a): hold the energy to the vanishing angle
    /// (9 + 3·a1 − a2)/24 at this value. Without it: (c), no constraint.
    #[arg(long)]
    energy: Option<f64>,
    /// Ω1, the lowest Ω (and the area criteria's lower limit).
    #[arg(long, default_value_t = dflt().map.omega_min)]
    omega_min: f64,
    /// Ω2.
    #[arg(long, default_value_t = dflt().map.omega_max)]
    omega_max: f64,
    /// Points along Ω per design.
    #[arg(long, default_value_t = dflt().map.omega_points)]
    omega_points: usize,
    /// The wedge's method: hb-N or shooting.
    #[arg(long, default_value_t = dflt().map.method)]
    method: String,
    /// The largest F followed along each response.
    #[arg(long, default_value_t = dflt().map.f_max)]
    f_max: f64,
    /// Nelder–Mead iterations per optimum.
    #[arg(long, default_value_t = dflt().map.max_iters)]
    max_iters: u64,
    /// The area criteria's [Ω1, Ω2]: `given` (Ω_min..Ω_max) or `breaking`
    /// (per design, where each curve crosses the breaking-wave line).
    #[arg(long, default_value = dflt().map.omega_band.key())]
    omega_band: String,
    /// Constraint (b): fix GM (m) and φ_v (`--phi-v`) and keep the designs
    /// that meet the IS Code 2.2 criteria on GZ = GM·φ_v·R(φ/φ_v).
    #[arg(long, value_name = "GM", conflicts_with = "energy")]
    imo_gm: Option<f64>,
    /// Slices: the optima at each of these ζ (φ_v the base's; the base ζ
    /// added), on a `--slice-grid` map.
    #[arg(long, value_delimiter = ',', value_name = "ZETA,..")]
    slice_zetas: Vec<f64>,
    /// Slices: the optima at each of these φ_v (deg; ζ the base's).
    #[arg(long, value_delimiter = ',', value_name = "DEG,..")]
    slice_phi_v: Vec<f64>,
    /// Map points per axis of each slice (coarser than the main map).
    #[arg(long, default_value_t = dflt().slice_grid)]
    slice_grid: usize,
    /// Place a family of Wigley hulls (L = 100, B = 10, T = 6.25 m) on the
    /// maps through their GZ fit: these KGs (m; e.g. 4.8,4.9,5.0) ...
    #[arg(long, value_delimiter = ',', value_name = "KG,..")]
    family_kg: Vec<f64>,
    /// ... at these depths D (m) (default 7.5,8 when KGs are given).
    #[arg(long, value_delimiter = ',', value_name = "D,..")]
    family_depth: Vec<f64>,
    /// Skip the criteria on each hull's own tabulated curve.
    #[arg(long)]
    family_fit_only: bool,
    /// Also the integrity criterion: the forcing where the GIM falls
    /// through this threshold in (0, 1] (0.9 is the Dover cliff).
    #[arg(long, value_name = "THRESHOLD")]
    integrity: Option<f64>,
    /// Cells per side of the integrity criterion's basins.
    #[arg(long, default_value_t = dflt().integrity_grid)]
    integrity_grid: usize,
    /// Where along Ω the integrity criterion is taken: `melnikov` (the Ω of
    /// each design's Melnikov minimum) or `grid` (every Ω of the grid).
    #[arg(long, default_value = dflt().integrity_omegas.key())]
    integrity_omegas: String,
    #[command(flatten)]
    print: PrintArgs,
}

impl DesignArgs {
    /// The request: these options mapped onto a [`DesignSpec`].
    fn spec(&self) -> Result<DesignSpec, capsize::CapsizeError> {
        Ok(DesignSpec {
            map: DesignMapOptions {
                zeta: self.zeta,
                phi_v_deg: self.phi_v,
                omega_min: self.omega_min,
                omega_max: self.omega_max,
                omega_points: self.omega_points,
                method: self.method.clone(),
                f_max: self.f_max,
                a1_range: (self.a1[0], self.a1[1]),
                a2_range: (self.a2[0], self.a2[1]),
                grid: self.grid,
                max_iters: self.max_iters,
                omega_band: self.omega_band.parse()?,
                ..DesignMapOptions::default()
            },
            energy: self.energy,
            imo_gm_m: self.imo_gm,
            integrity: self.integrity,
            integrity_grid: self.integrity_grid,
            integrity_omegas: self.integrity_omegas.parse()?,
            slice_zetas: self.slice_zetas.clone(),
            slice_phi_v_deg: self.slice_phi_v.clone(),
            slice_grid: self.slice_grid,
            family_kg_m: self.family_kg.clone(),
            family_depth_m: self.family_depth.clone(),
            family_fit_only: self.family_fit_only,
            ship: self.ship.clone(),
            condition: self.condition.clone(),
        })
    }

    /// Runs the command.
    pub fn run(self) -> CliResult {
        let spec = self.spec()?;
        spec.options()?;
        std::fs::create_dir_all(&self.out).map_err(|e| format!("{}: {e}", self.out.display()))?;
        let pb = bar("design map", self.print.quiet);
        let run = spec.run_with(&reporter(&pb))?;
        pb.finish_and_clear();
        let d = &run.design;
        let [seconds, slice_seconds, family_seconds] = run.seconds;
        let (slices, family) = (&run.slices, &run.family);
        // The options of the map as computed (the bounds widened to a ship).
        let opts = d.map.options.clone();
        let criteria = DesignCriterion::enabled(&opts);
        let out = &self.out;
        write_atomic(
            &out.join("design.json"),
            serde_json::to_string_pretty(d)?.as_bytes(),
        )?;
        write_atomic(&out.join("design_map.csv"), map_csv(d)?.as_bytes())?;
        for (k, c) in criteria.iter().enumerate() {
            let path = out.join(format!("{}.png", c.name()));
            match opts.constraint {
                Constraint::Free | Constraint::ImoAreas { .. } => {
                    heat_map(d, k, family.as_ref()).save(&path)?
                }
                Constraint::FixedEnergy { .. } => line_chart(d, k).save(&path)?,
            }
        }
        if let Some(sl) = slices {
            // Each slice's heat maps, the optima marked.
            for s in &sl.slices {
                if !matches!(opts.constraint, Constraint::FixedEnergy { .. }) {
                    let sd = Design {
                        map: s.map.clone(),
                        optima: s.optima.clone(),
                        ship: d.ship.clone(),
                    };
                    let tag = match s.parameter {
                        capsize::design::SliceParameter::Zeta => "zeta",
                        capsize::design::SliceParameter::PhiV => "phi_v",
                    };
                    for (k, c) in criteria.iter().enumerate() {
                        let path = out.join(format!("slice_{tag}_{}_{}.png", s.value, c.name()));
                        heat_map(&sd, k, None).save(&path)?;
                    }
                }
            }
        }
        let mut report = d.report(&command_line());
        if let Some(sl) = slices {
            write_atomic(
                &out.join("design_slices.json"),
                serde_json::to_string_pretty(sl)?.as_bytes(),
            )?;
            report.push('\n');
            report.push_str(&sl.report());
            report.push_str(&format!("Slices computed in {slice_seconds:.1} s.\n"));
        }
        if let Some(f) = family {
            write_atomic(
                &out.join("design_family.json"),
                serde_json::to_string_pretty(f)?.as_bytes(),
            )?;
            report.push('\n');
            report.push_str(&f.report(d));
            report.push_str(&format!(
                "The family computed in {family_seconds:.1} s; its hulls are marked on the maps (`D/KG`).\n"
            ));
        }
        report.push_str(&format!(
            "\nComputed in {seconds:.1} s.\n\n## Maps\n\n{}",
            criteria
                .iter()
                .map(|c| format!("![{0}]({0}.png)\n", c.name()))
                .collect::<String>()
        ));
        write_atomic(&out.join("design.md"), report.as_bytes())?;
        self.print
            .print(d, || map_csv(d), || summary(d, out, seconds))
    }
}

/// The optima (and the ship) as a readable table.
fn summary(d: &Design, out: &Path, seconds: f64) -> String {
    let mut s = format!(
        "Design maps over (a1, a2) in {} ({:.1} s): {}\n",
        out.display(),
        seconds,
        d.map.constraint
    );
    let o = &d.map.options;
    s.push_str(&format!(
        "a1 in [{}, {}], a2 in [{}, {}], {} points per axis\n\n",
        fixed(o.map.a1_range.0, 4),
        fixed(o.map.a1_range.1, 4),
        fixed(o.map.a2_range.0, 4),
        fixed(o.map.a2_range.1, 4),
        o.map.grid
    ));
    let mut rows: Vec<Vec<String>> = DesignCriterion::enabled(o)
        .iter()
        .zip(&d.optima)
        .map(|(c, p)| match p {
            Some(p) => vec![
                format!("max {}", c.name()),
                fixed(p.point.0, 4),
                fixed(p.point.1, 4),
                fixed(p.value, 5),
            ],
            None => vec![
                format!("max {}", c.name()),
                "-".into(),
                "-".into(),
                "-".into(),
            ],
        })
        .collect();
    if let Some(sh) = &d.ship {
        rows.push(vec![
            format!("ship: {}", sh.name),
            fixed(sh.a1, 4),
            fixed(sh.a2, 4),
            String::new(),
        ]);
    }
    s.push_str(&aligned_table(&["", "a1", "a2", "value (Ak)"], &[], &rows));
    s
}

/// The command as typed, for the report.
fn command_line() -> String {
    let args: Vec<String> = std::env::args().skip(1).collect();
    format!("capsize {}", args.join(" "))
}

/// One row per design of the map: a1, a2, whether admissible, and its
/// scores (the fields of `DesignScores`, empty where not computed).
fn map_csv(d: &Design) -> Result<String, CsvError> {
    #[derive(serde::Serialize)]
    struct Row<'a> {
        a1: f64,
        a2: f64,
        admissible: bool,
        #[serde(flatten)]
        scores: Option<&'a capsize::design::DesignScores>,
    }
    let rows: Vec<Row> = d
        .map
        .points
        .iter()
        .zip(&d.map.scores)
        .map(|(&(a1, a2), s)| Row {
            a1,
            a2,
            admissible: capsize::design::admissible(a1, a2).is_ok(),
            scores: s.as_ref(),
        })
        .collect();
    csv_records(&rows, &["a1", "a2", "admissible"])
}

/// Every optimum as a marker, and the ship, on whichever map.
fn markers(d: &Design) -> Vec<(f64, f64, String)> {
    let mut m: Vec<(f64, f64, String)> = d
        .optima
        .iter()
        .flatten()
        .map(|o| (o.point.0, o.point.1, format!("max {}", o.criterion.name())))
        .collect();
    if let Some(s) = &d.ship {
        m.push((s.a1, s.a2, format!("ship: {}", s.name)));
    }
    m
}

/// The heat map of criterion `k` over (a1, a2): ten bands from the map's
/// lowest to its highest value, inadmissible designs grey.
fn heat_map(d: &Design, k: usize, family: Option<&HullFamily>) -> Raster {
    let c = DesignCriterion::enabled(&d.map.options)[k];
    let m = &d.map;
    let (nx, ny) = (m.a1s.len(), m.a2s.len());
    let values: Vec<Option<f64>> = m
        .scores
        .iter()
        .map(|s| s.as_ref().and_then(|s| c.value(s)))
        .collect();
    let (lo, hi) = values
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let bands = 10usize;
    let span = if hi > lo { hi - lo } else { 1.0 };
    let meets = feasible(&m.options, &m.points);
    let cells = m
        .points
        .iter()
        .zip(&values)
        .zip(&meets)
        .map(|((&(a1, a2), v), &ok)| match v {
            Some(v) => (((v - lo) / span * bands as f64).floor() as usize).min(bands - 1) as u8,
            None if capsize::design::admissible(a1, a2).is_err() => bands as u8,
            None if !ok => bands as u8 + 2,
            None => bands as u8 + 1,
        })
        .collect();
    let mut colors: Vec<RGBColor> = (0..bands)
        .map(|b| {
            // Dark red (least safe) to pale green (safest).
            let t = (b as f64 + 0.5) / bands as f64;
            let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
            RGBColor(lerp(140.0, 200.0), lerp(20.0, 240.0), lerp(30.0, 170.0))
        })
        .collect();
    colors.push(RGBColor(170, 170, 170));
    colors.push(RGBColor(255, 255, 255));
    colors.push(RGBColor(120, 150, 210));
    let mut labels: Vec<String> = (0..bands)
        .map(|b| {
            let a = lo + span * b as f64 / bands as f64;
            format!("{a:.4}–{:.4}", a + span / bands as f64)
        })
        .collect();
    labels.push("inadmissible".into());
    labels.push("no value".into());
    labels.push("fails IS Code 2.2".into());
    let mut marks = markers(d);
    if let Some(f) = family {
        marks.extend(
            f.members
                .iter()
                .map(|h| (h.a1, h.a2, format!("{}/{}", h.depth_m, h.kg_m))),
        );
    }
    let half = |v: &[f64]| 0.5 * (v[1] - v[0]);
    Raster {
        legend: crate::plot::Legend::UpperRight,
        title: format!("{} over (a1, a2): {}", c.name(), m.constraint),
        x_label: "a1".into(),
        y_label: "a2".into(),
        nx,
        ny,
        x_range: (m.a1s[0] - half(&m.a1s), m.a1s[nx - 1] + half(&m.a1s)),
        y_range: (m.a2s[0] - half(&m.a2s), m.a2s[ny - 1] + half(&m.a2s)),
        cells,
        colors,
        labels,
        markers: marks,
    }
}

/// Criterion `k` along a1 on the fixed-energy line, every optimum marked.
fn line_chart(d: &Design, k: usize) -> LineChart {
    let c = DesignCriterion::enabled(&d.map.options)[k];
    let m = &d.map;
    let pts: Vec<(f64, f64)> = m
        .points
        .iter()
        .zip(&m.scores)
        .map(|(&(a1, _), s)| (a1, s.as_ref().and_then(|s| c.value(s)).unwrap_or(f64::NAN)))
        .collect();
    LineChart {
        title: format!("{} along {}", c.name(), m.constraint),
        x_label: "a1 (a2 on the constraint)".into(),
        y_label: format!("{} (Ak)", c.name()),
        series: vec![Series::line(c.name(), pts, 0)],
        markers: d
            .optima
            .iter()
            .flatten()
            .filter_map(|o| {
                c.value(&o.scores)
                    .map(|v| (o.point.0, v, format!("max {}", o.criterion.name())))
            })
            .chain(d.ship.iter().filter_map(|s| {
                let v = s.scores.as_ref().and_then(|sc| c.value(sc))?;
                Some((s.a1, v, format!("ship: {}", s.name)))
            }))
            .collect(),
        ..Default::default()
    }
}
