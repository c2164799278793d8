//! `capsize fit`: a hull's (or a GZ table's) restoring curve as [SCT]'s
//! polynomials ([`capsize::fit`]), with the residuals and a plot of the
//! fits beside the GZ curve.

use crate::CliResult;
use crate::args::ModelArgs;
use crate::output::print_json;
use crate::plot::{Legend, LineChart, Series};
use capsize::fit::fit_restoring;
use clap::Args;
use std::path::PathBuf;

/// `capsize fit`.
#[derive(Args)]
pub struct FitArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Also fit an odd polynomial of this degree (odd, 3..=21).
    #[arg(long)]
    degree: Option<usize>,
    /// Draw GZ and its fits to FILE.png or FILE.svg.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

impl FitArgs {
    /// Runs the command: prints the fit as JSON.
    pub fn run(self) -> CliResult {
        let curve = self.model.table()?;
        let fit = fit_restoring(&curve, self.degree)?;
        if let Some(path) = &self.plot {
            let pts = |gz: &[f64]| {
                fit.heel_deg
                    .iter()
                    .copied()
                    .zip(gz.iter().copied())
                    .collect()
            };
            let mut series = vec![
                Series::line("GZ", pts(&fit.gz_m), 0),
                Series::dashed(
                    format!(
                        "seventh order: a1 = {:.4}, a2 = {:.4} (rms {:.2e})",
                        fit.seventh.a1, fit.seventh.a2, fit.seventh.rms_residual
                    ),
                    pts(&fit.gz_seventh_m),
                    1,
                ),
            ];
            if let (Some(o), Some(gz)) = (&fit.odd, &fit.gz_odd_m) {
                series.push(Series::dashed(
                    format!("odd degree {} (rms {:.2e})", o.degree, o.rms_residual),
                    pts(gz),
                    2,
                ));
            }
            LineChart {
                title: format!(
                    "Restoring curve and its polynomial fits (GM = {:.3} m, φ_v = {:.1}°)",
                    fit.gm_m, fit.phi_v_deg
                ),
                x_label: "heel φ (deg)".into(),
                y_label: "GZ (m)".into(),
                series,
                legend: Legend::UpperRight,
                ..Default::default()
            }
            .save(path)?;
        }
        print_json(&fit)
    }
}
