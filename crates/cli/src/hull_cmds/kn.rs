//! `capsize kn`: KN cross curves.

use crate::CliResult;
use crate::args::{FormatArgs, HullArgs};
use crate::output::{aligned_table, csv_rows, fixed, parse_range, print_json, print_text};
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
    #[arg(long, default_value = capsize::spec::stability::DEFAULT_KN_HEELS)]
    heels: String,
    #[command(flatten)]
    format: FormatArgs,
}

impl KnArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let table = capsize::spec::KnSpec {
            volumes_m3: self.volumes.as_deref().map(parse_range).transpose()?,
            masses_t: self.masses.as_deref().map(parse_range).transpose()?,
            heels_deg: parse_range(&self.heels)?,
            rho: self.hull.rho(),
        }
        .run(&hull)?;
        let heels = &table.heels_deg;
        if let Some(path) = &self.format.plot {
            let series = heels
                .iter()
                .enumerate()
                .map(|(j, h)| {
                    Series::nth(
                        format!("{h}°"),
                        table
                            .curves
                            .iter()
                            .map(|r| (r.displacement_t, r.kn_m[j]))
                            .collect(),
                        j,
                    )
                })
                .collect();
            // Room on the right for the legend, clear of the curves.
            let (d0, d1) = table
                .curves
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
                    (a.min(r.displacement_t), b.max(r.displacement_t))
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
            // A JSON object with its keys in order, as every command prints.
            return print_json(&serde_json::to_value(&table)?);
        }
        if self.format.csv {
            return print_text(&csv_rows(&table.rows())?);
        }
        // Readable: one row per displacement, KN (m) at each heel.
        let mut names = vec!["Δ".to_string(), "V".to_string()];
        names.extend(heels.iter().map(|h| format!("KN {h}°")));
        let mut units = vec!["t", "m3"];
        units.extend(heels.iter().map(|_| "m"));
        let rows: Vec<Vec<String>> = table
            .curves
            .iter()
            .map(|r| {
                [fixed(r.displacement_t, 2), fixed(r.volume_m3, 2)]
                    .into_iter()
                    .chain(r.kn_m.iter().map(|k| fixed(*k, 4)))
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
