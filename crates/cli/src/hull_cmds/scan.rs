//! `capsize scan`: l_e, GZ and l_d against the trim at one heel.

use super::*;
use crate::CliResult;
use crate::args::{FormatArgs, HullArgs, LoadArgs};
use crate::outln;
use crate::output::{aligned_table, csv_columns, fixed, opt, print_json, print_text};
use crate::plot::{LineChart, Series};
use capsize::spec::ScanSpec;
use capsize::spec::stability::axis_key;
use clap::Args;

/// `capsize scan`.
#[derive(Args)]
pub struct ScanArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// The heel η (deg).
    #[arg(long, allow_hyphen_values = true)]
    heel: f64,
    /// Reference axis: x, y or z (z' scans the twist Ψ over the full circle).
    #[arg(long, default_value = axis_key(ScanSpec::default().axis))]
    axis: String,
    /// Initial trim θ0 (deg); by default the upright trim (heel 0, trim balanced).
    #[arg(long, allow_hyphen_values = true)]
    initial_trim: Option<f64>,
    /// Azimuth ψ (deg).
    #[arg(long, default_value_t = ScanSpec::default().azimuth_deg, allow_hyphen_values = true)]
    azimuth: f64,
    /// Scan steps over the range.
    #[arg(long, default_value_t = ScanSpec::default().steps)]
    steps: usize,
    #[command(flatten)]
    format: FormatArgs,
}

impl ScanArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho())?;
        let spec = ScanSpec {
            heel_deg: self.heel,
            axis: self.axis.parse()?,
            initial_trim_deg: self.initial_trim,
            azimuth_deg: self.azimuth,
            steps: self.steps,
        };
        let o = spec
            .orientation(&hull, &load, self.hull.rho())
            .map_err(trim_error(self.initial_trim))?;
        let scan = spec.scan(&hull, &load, &o)?;
        if let Some(path) = &self.format.plot {
            let pts = |v: &[f64]| {
                scan.trim_deg
                    .iter()
                    .copied()
                    .zip(v.iter().copied())
                    .collect::<Vec<_>>()
            };
            LineChart {
                title: format!(
                    "Scan at heel {}° ({}): {}",
                    self.heel,
                    axis_name(o.axis),
                    self.hull.hull
                ),
                x_label: "trim or twist τ (deg)".into(),
                y_label: "m, m·rad".into(),
                series: vec![
                    Series::line("l_e (m)", pts(&scan.le_m), 0),
                    Series::line("GZ (m)", pts(&scan.gz_m), 1),
                    Series::line("l_d (m·rad)", pts(&scan.ld_mrad), 2),
                ],
                markers: scan
                    .roots
                    .iter()
                    .map(|r| {
                        (
                            r.trim_deg,
                            0.0,
                            format!(
                                "{:?}{}",
                                r.kind,
                                if r.minimum_stability {
                                    " (min. stability)"
                                } else {
                                    ""
                                }
                            ),
                        )
                    })
                    .collect(),
                ..Default::default()
            }
            .save(path)?;
        }
        if self.format.json {
            return print_json(&scan);
        }
        if self.format.csv {
            print_text(&csv_columns(&scan, "trim_deg")?)?;
            return Ok(());
        }
        let mut out = String::new();
        outln!(
            out,
            "balance roots at heel {}° ({}):",
            self.heel,
            axis_name(o.axis)
        );
        let rows: Vec<Vec<String>> = scan
            .roots
            .iter()
            .map(|r| {
                vec![
                    fixed(r.trim_deg, 4),
                    fixed(r.gz_m, 5),
                    fixed(r.ld_mrad, 5),
                    opt(r.hl_m, 4),
                    format!(
                        "{:?}{}",
                        r.kind,
                        if r.minimum_stability {
                            " (minimum stability)"
                        } else {
                            ""
                        }
                    ),
                ]
            })
            .collect();
        out.push_str(&aligned_table(
            &["trim", "GZ", "l_d", "H_L", "kind"],
            &["deg", "m", "m.rad", "m", ""],
            &rows,
        ));
        print_text(&out)
    }
}
