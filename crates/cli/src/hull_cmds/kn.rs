//! `capsize kn`: KN cross curves.

use crate::CliResult;
use crate::args::{FormatArgs, HullArgs};
use crate::output::{aligned_table, csv, fixed, parse_range, print_json, print_text};
use crate::plot::{Legend, LineChart, Series};
use clap::Args;

/// `capsize kn`.
#[derive(Args)]
pub struct KnArgs {
    #[command(flatten)]
    hull: HullArgs,
    /// Displacement volumes (m³): `start:stop:step` or a list.
    #[arg(long, conflicts_with = "masses")]
    volumes: Option<String>,
    /// Displacement masses (t): `start:stop:step` or a list.
    #[arg(long)]
    masses: Option<String>,
    /// Heel angles (deg).
    #[arg(long, default_value = "0:90:10")]
    heels: String,
    #[command(flatten)]
    format: FormatArgs,
}

impl KnArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let volumes: Vec<f64> = match (&self.volumes, &self.masses) {
            (Some(v), _) => parse_range(v)?,
            (None, Some(m)) => parse_range(m)?
                .into_iter()
                .map(|m| m / self.hull.rho())
                .collect(),
            (None, None) => return Err("give --volumes (m³) or --masses (t)".into()),
        };
        let heels = parse_range(&self.heels)?;
        let kn = hull.kn_curves(&volumes, &heels)?;
        if let Some(path) = &self.format.plot {
            let series = heels
                .iter()
                .enumerate()
                .map(|(j, h)| {
                    Series::nth(
                        format!("{h}°"),
                        volumes
                            .iter()
                            .zip(&kn)
                            .map(|(v, row)| (v * self.hull.rho(), row[j]))
                            .collect(),
                        j,
                    )
                })
                .collect();
            // Room on the right for the legend, clear of the curves.
            let (d0, d1) = volumes
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v * self.hull.rho()), b.max(v * self.hull.rho()))
                });
            let span = if d1 > d0 { d1 - d0 } else { d0.abs().max(1.0) };
            LineChart {
                title: format!("KN cross curves: {}", self.hull.hull),
                x_label: "displacement (t)".into(),
                y_label: "KN (m)".into(),
                series,
                x_range: Some((d0 - 0.02 * span, d1 + 0.3 * span)),
                legend: Legend::UpperRight,
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            let rows: Vec<_> = volumes
                .iter()
                .zip(&kn)
                .map(|(v, row)| serde_json::json!({"volume_m3": v, "displacement_t": v * self.hull.rho(), "kn_m": row}))
                .collect();
            return print_json(&serde_json::json!({"heels_deg": heels, "curves": rows}));
        }
        if self.format.csv {
            let mut header = vec!["volume_m3".to_string()];
            header.extend(heels.iter().map(|h| format!("kn_{h}_deg_m")));
            let header: Vec<&str> = header.iter().map(String::as_str).collect();
            let rows = volumes
                .iter()
                .zip(&kn)
                .map(|(v, row)| std::iter::once(*v).chain(row.iter().copied()).collect());
            return print_text(&csv(&header, rows));
        }
        // Readable: one row per displacement, KN (m) at each heel.
        let mut names = vec!["Δ".to_string(), "V".to_string()];
        names.extend(heels.iter().map(|h| format!("KN {h}°")));
        let mut units = vec!["t", "m3"];
        units.extend(heels.iter().map(|_| "m"));
        let rows: Vec<Vec<String>> = volumes
            .iter()
            .zip(&kn)
            .map(|(v, row)| {
                [fixed(v * self.hull.rho(), 2), fixed(*v, 2)]
                    .into_iter()
                    .chain(row.iter().map(|k| fixed(*k, 4)))
                    .collect()
            })
            .collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        print_text(&aligned_table(&names, &units, &rows))
    }
}

/// A ship's restoring curve: GZ from the upright equilibrium, the GM_T
/// tangent GZ = GM·φ, and φ_v.
pub fn gz_table_chart(r: &capsize::ShipRestoring, name: &str) -> LineChart {
    let t = &r.table;
    let pts: Vec<(f64, f64)> = t
        .heel_deg
        .iter()
        .copied()
        .zip(t.gz_m.iter().copied())
        .collect();
    let gz_max = t.gz_m.iter().copied().fold(0.0, f64::max);
    let tangent_end = (gz_max / r.gm_m).to_degrees().min(90.0);
    let phi_v = r.phi_v_deg();
    LineChart {
        title: format!("GZ of {name} ({:?} trim axis)", t.axis)
            .replace("Fixed trim axis", "trim held"),
        x_label: "heel φ (deg)".into(),
        y_label: "GZ (m)".into(),
        series: vec![
            Series::line("GZ", pts, 0),
            Series::dashed(
                format!("GM_T = {:.3} m (tangent)", r.gm_m),
                vec![(0.0, 0.0), (tangent_end, r.gm_m * tangent_end.to_radians())],
                6,
            ),
        ],
        markers: vec![(phi_v, 0.0, format!("φ_v {phi_v:.1}°"))],
        legend: Legend::UpperRight,
        ..Default::default()
    }
}
