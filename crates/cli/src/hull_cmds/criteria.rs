//! `capsize criteria`: the IS Code 2.2 general criteria.

use super::*;
use crate::CliResult;
use crate::args::{HullArgs, LoadArgs};
use crate::outln;
use crate::output::{opt, print_json, print_text};
use capsize::spec::CriteriaSpec;
use capsize::spec::stability::axis_key;
use clap::Args;

/// `capsize criteria`.
#[derive(Args)]
pub struct CriteriaArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Reference axis of the GZ curve: fixed, x, y or z.
    #[arg(long, default_value = axis_key(CriteriaSpec::default().axis))]
    axis: String,
    /// Downflooding angle θf (deg).
    #[arg(long)]
    flooding_angle: Option<f64>,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

impl CriteriaArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho())?;
        let spec = CriteriaSpec {
            axis: self.axis.parse()?,
            flooding_angle_deg: self.flooding_angle,
        };
        let axis = spec.axis;
        let report = spec
            .run(&hull, &load, self.hull.rho())
            .map_err(|e| match e {
                capsize::CapsizeError::Hydro(capsize_hydro::HydroError::Unbalanced { .. }) => {
                    format!("{e}: criteria need a whole curve")
                }
                e => e.to_string(),
            })?;
        let result = &report.criteria;
        if self.json {
            return print_json(&report);
        }
        let mut out = String::new();
        outln!(out, "IMO 2008 IS Code, Part A 2.2 ({}):", axis_name(axis));
        if let Some(loll) = report.angle_of_loll_deg {
            outln!(
                out,
                "  angle of loll {loll:.3} deg: the upright is unstable (GM0 = {:.4} m)",
                report.gm0_m
            );
        }
        for c in result {
            let actual = opt(c.actual, 4);
            outln!(
                out,
                "  {:<32} required >= {:<6} {:<6} found {:>9}  {}",
                c.name,
                c.required,
                c.unit,
                actual,
                if c.pass { "PASS" } else { "FAIL" }
            );
        }
        outln!(
            out,
            "overall: {}",
            if result.iter().all(|c| c.pass) {
                "PASS"
            } else {
                "FAIL"
            }
        );
        print_text(&out)
    }
}
