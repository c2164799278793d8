//! `capsize gz`: the righting-arm curve, fixed trim or free trim about
//! each reference axis.

use super::*;
use crate::CliResult;
use crate::args::{FormatArgs, HullArgs, LoadArgs};
use crate::outln;
use crate::output::{aligned_table, csv_rows, fixed, opt, parse_range, print_json, print_text};
use crate::plot::{Legend, LineChart, Series};
use capsize::spec::GzSpec;
use capsize::spec::stability::{DEFAULT_GZ_HEELS, HELD_AXIS, axes, axis_key, solver_key};
use capsize_hydro::{Axis, GzCurve};
use clap::Args;
use std::path::PathBuf;

/// `capsize gz`.
#[derive(Args)]
pub struct GzArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Heel angles (deg): `start:stop:step` or a list.
    #[arg(long, default_value = DEFAULT_GZ_HEELS, allow_hyphen_values = true)]
    heels: String,
    /// Reference axis: `fixed` (fixed trim), `x` (x', vertical frame
    /// station), `y` (plane of symmetry), `z` (z', initial waterplane: the
    /// curve of minimum stability), or `all`.
    #[arg(long, default_value = axis_key(HELD_AXIS))]
    axis: String,
    /// Initial trim θ0 (deg); by default the trim of the upright waterplane (heel 0, trim balanced).
    /// With `--axis fixed` this is the trim held.
    #[arg(long, alias = "trim", allow_hyphen_values = true)]
    initial_trim: Option<f64>,
    /// Azimuth ψ of the wind screen (deg).
    #[arg(long, default_value_t = GzSpec::default().azimuth_deg, allow_hyphen_values = true)]
    azimuth: f64,
    /// Free-trim solver: `newton` (iterative) or `krylov` (Krylov–Dargnies
    /// stepping about the axis of floatation).
    #[arg(long, default_value = solver_key(GzSpec::default().solver))]
    solver: String,
    /// Also plot the trim angle against heel to FILE.png|svg.
    #[arg(long, value_name = "FILE")]
    plot_trim: Option<PathBuf>,
    #[command(flatten)]
    format: FormatArgs,
}

impl GzArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let rho = self.hull.rho();
        let load = self.load.loading(rho)?;
        let axes = axes(&self.axis)?;
        let spec = GzSpec {
            heels_deg: parse_range(&self.heels)?,
            axis: axes[0],
            initial_trim_deg: self.initial_trim,
            azimuth_deg: self.azimuth,
            solver: self.solver.parse()?,
        };
        let theta0 = spec
            .theta0_deg(&hull, &load, rho)
            .map_err(trim_error(self.initial_trim))?;
        if axes == [Axis::Fixed] && self.plot_trim.is_none() {
            let curve = spec.fixed(&hull, &load, theta0)?;
            if let Some(path) = &self.format.plot {
                gz_chart(
                    &curve,
                    &format!("GZ curve, fixed trim {theta0:.3} deg: {}", self.hull.hull),
                )
                .save(path)?;
            }
            return print_curve(&curve, &self.format);
        }
        let curves = axes
            .iter()
            .map(|&axis| spec.free(&hull, &load, axis, theta0))
            .collect::<Result<Vec<_>, _>>()?;
        let series = |f: &dyn Fn(&capsize_hydro::FreeTrimPoint) -> Option<f64>| -> Vec<Series> {
            curves
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    Series::line(
                        axis_name(c.axis),
                        c.points
                            .iter()
                            .map(|p| (p.heel_deg, f(p).unwrap_or(f64::NAN)))
                            .collect(),
                        k,
                    )
                })
                .collect()
        };
        let bands: Vec<(f64, f64, String)> = curves
            .iter()
            .filter(|c| c.axis != Axis::Fixed)
            .flat_map(|c| {
                c.unbalanced_intervals_deg
                    .iter()
                    .map(move |g| (g[0], g[1], format!("unbalanced ({})", axis_name(c.axis))))
            })
            .collect();
        let title = |what: &str| {
            format!(
                "{what}: {} (θ0 = {theta0:.3}°, ψ = {}°)",
                self.hull.hull, self.azimuth
            )
        };
        if let Some(path) = &self.format.plot {
            LineChart {
                title: title("Free-trim GZ"),
                x_label: "heel η (deg)".into(),
                y_label: "GZ (m)".into(),
                series: series(&|p| p.gz_m),
                bands: bands.clone(),
                ..Default::default()
            }
            .save(path)?;
        }
        if let Some(path) = &self.plot_trim {
            LineChart {
                title: title("Trim against heel"),
                x_label: "heel η (deg)".into(),
                y_label: "trim or twist τ (deg)".into(),
                series: series(&|p| p.trim_deg),
                bands,
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            return if curves.len() == 1 {
                print_json(&curves[0])
            } else {
                print_json(&curves)
            };
        }
        if self.format.csv {
            // One table; with several axes the first column names the axis.
            let several = curves.len() > 1;
            let rows: Vec<_> = curves.iter().flat_map(|c| c.rows(several)).collect();
            return print_text(&csv_rows(&rows)?);
        }
        let mut out = String::new();
        for (k, c) in curves.iter().enumerate() {
            if k > 0 {
                out.push('\n');
            }
            let gaps: Vec<String> = c
                .unbalanced_intervals_deg
                .iter()
                .map(|g| format!("{}–{}°", g[0], g[1]))
                .collect();
            outln!(
                out,
                "{} (θ0 = {theta0:.4}°, ψ = {}°){}",
                axis_name(c.axis),
                self.azimuth,
                if gaps.is_empty() {
                    String::new()
                } else {
                    format!("; unbalanced: {}", gaps.join(", "))
                }
            );
            let rows: Vec<Vec<String>> = c
                .points
                .iter()
                .map(|p| {
                    vec![
                        format!("{}", p.heel_deg),
                        opt(p.gz_m, 5),
                        opt(p.trim_deg, 4),
                        opt(p.ld_mrad, 5),
                        format!("{:.2e}", p.le_m),
                        opt(p.hl_m, 4),
                        opt(p.chi_deg, 3),
                        if p.balanced { "yes" } else { "no" }.to_string(),
                    ]
                })
                .collect();
            out.push_str(&aligned_table(
                &["heel", "GZ", "trim", "l_d", "l_e", "H_L", "χ", "balanced"],
                &["deg", "m", "deg", "m.rad", "m", "m", "deg", ""],
                &rows,
            ));
        }
        print_text(&out)
    }
}

fn print_curve(curve: &GzCurve, format: &FormatArgs) -> CliResult {
    if format.json {
        return print_json(curve);
    }
    if format.csv {
        print_text(&csv_rows(&curve.rows())?)?;
    } else {
        let rows: Vec<Vec<String>> = curve
            .points
            .iter()
            .map(|p| {
                vec![
                    format!("{}", p.heel_deg),
                    fixed(p.gz_m, 5),
                    fixed(p.trim_deg, 4),
                    fixed(p.ld_mrad, 5),
                    format!("{:.2e}", p.le_m),
                ]
            })
            .collect();
        let mut out = aligned_table(
            &["heel", "GZ", "trim", "l_d", "l_e"],
            &["deg", "m", "deg", "m.rad", "m"],
            &rows,
        );
        let s = &curve.summary;
        let opt = |v: Option<f64>| opt(v, 4);
        match &s.note {
            Some(note) if !s.positive_stability => outln!(out, "{note}"),
            _ => outln!(
                out,
                "GZ_max {:.4} m at {:.2}°; vanishing angle {}",
                s.gz_max_m,
                s.angle_gz_max_deg,
                s.angle_vanishing_deg
                    .map_or("beyond the curve".to_string(), |v| format!("{v:.2}°"))
            ),
        }
        outln!(
            out,
            "areas 0–30° {}, 0–40° {}, 30–40° {} m.rad; GM0 {} m (upright)",
            opt(s.area_0_30_mrad),
            opt(s.area_0_40_mrad),
            opt(s.area_30_40_mrad),
            opt(s.gm0_m)
        );
        print_text(&out)?;
    }
    Ok(())
}

/// The GZ chart: the curve, its areas to 30° and 30–40° shaded, GZ_max marked.
pub fn gz_chart(curve: &GzCurve, title: &str) -> LineChart {
    let pts: Vec<(f64, f64)> = curve.points.iter().map(|p| (p.heel_deg, p.gz_m)).collect();
    let within = |a: f64, b: f64| {
        pts.iter()
            .copied()
            .filter(|p| p.0 >= a && p.0 <= b)
            .collect::<Vec<_>>()
    };
    let s = &curve.summary;
    let mut markers = vec![];
    if s.positive_stability {
        markers.push((
            s.angle_gz_max_deg,
            s.gz_max_m,
            format!("GZ_max {:.3} m at {:.1}°", s.gz_max_m, s.angle_gz_max_deg),
        ));
    }
    if let Some(v) = s.angle_vanishing_deg {
        markers.push((v, 0.0, format!("vanishing {v:.1}°")));
    }
    let area_label = |a: Option<f64>, name: &str| {
        a.map_or(name.to_string(), |a| format!("{name}: {a:.4} m·rad"))
    };
    let title = match &s.note {
        Some(note) if !s.positive_stability => format!("{title} ({note})"),
        _ => title.to_string(),
    };
    LineChart {
        title,
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series: vec![Series::line("GZ", pts.clone(), 0)],
        areas: vec![
            (
                within(0.0, 30.0),
                2,
                area_label(s.area_0_30_mrad, "area 0-30°"),
            ),
            (
                within(30.0, 40.0),
                3,
                area_label(s.area_30_40_mrad, "area 30-40°"),
            ),
        ],
        markers,
        // The legend on the side away from GZ_max, clear of its label.
        legend: match pts.first().zip(pts.last()) {
            Some((a, b)) if s.angle_gz_max_deg < 0.5 * (a.0 + b.0) => Legend::UpperRight,
            _ => Legend::UpperLeft,
        },
        ..Default::default()
    }
}
