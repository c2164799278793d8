//! `capsize equilibrium`: the free-floating equilibrium.

use super::hydrostatics::hydrostatics_block;
use crate::CliResult;
use crate::args::{HullArgs, LoadArgs};
use crate::outln;
use crate::output::{print_json, print_text};
use clap::Args;

/// `capsize equilibrium`.
#[derive(Args)]
pub struct EquilibriumArgs {
    #[command(flatten)]
    hull: HullArgs,
    #[command(flatten)]
    load: LoadArgs,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

impl EquilibriumArgs {
    pub fn run(self) -> CliResult {
        let hull = self.hull.load()?;
        let load = self.load.loading(self.hull.rho())?;
        let e = hull.equilibrium(&load, self.hull.rho())?;
        if self.json {
            return print_json(&e);
        }
        // Equilibrium::draft_m is the water's height on the z axis: the
        // draught only while |heel| < 90°.
        let draft = match e.draft_m {
            Some(t) if e.heel_deg.abs() < 90.0 => format!("draft T0 {t:.5} m"),
            Some(t) => format!("water at z = {t:.5} m on the ship's z axis (inverted: no draught)"),
            None => "no draft T0: the waterplane is parallel to the z axis".to_string(),
        };
        let mut out = String::new();
        outln!(
            out,
            "{draft}   heel {:.5} deg   trim {:.5} deg   ({} iterations, residual arm {:.2e} m, {})",
            e.heel_deg,
            e.trim_deg,
            e.iterations,
            e.residual_arm_m,
            if e.stable { "stable" } else { "UNSTABLE" }
        );
        outln!(out, "{}", e.note);
        out.push_str(&hydrostatics_block(&e.hydrostatics));
        print_text(&out)
    }
}
