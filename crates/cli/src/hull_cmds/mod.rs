//! `capsize hydrostatics`, `equilibrium`, `gz`, `kn`, `criteria` and `scan`.

use crate::CliResult;
use capsize_hydro::Axis;
use clap::Subcommand;

mod criteria;
mod equilibrium;
mod gz;
mod hydrostatics;
mod kn;
mod scan;

pub use criteria::CriteriaArgs;
pub use equilibrium::EquilibriumArgs;
pub use gz::{GzArgs, gz_chart};
pub use hydrostatics::{HydrostaticsArgs, hydro_csv, hydrostatic_curves};
pub use kn::{KnArgs, gz_table_chart};
pub use scan::ScanArgs;

/// Hull commands.
#[derive(Subcommand)]
pub enum HullCommand {
    /// Hydrostatics at one waterplane, or a table over drafts.
    Hydrostatics(HydrostaticsArgs),
    /// The free-floating equilibrium: draft, heel and trim.
    Equilibrium(EquilibriumArgs),
    /// The righting-arm (GZ) curve.
    Gz(GzArgs),
    /// KN cross curves for a list of displacements.
    Kn(KnArgs),
    /// The IMO 2008 IS Code general stability criteria.
    Criteria(CriteriaArgs),
    /// Azimuth scan: l_e, GZ and l_d against the trim (twist) at one heel.
    Scan(ScanArgs),
}

impl HullCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {
            Self::Hydrostatics(a) => a.run(),
            Self::Equilibrium(a) => a.run(),
            Self::Gz(a) => a.run(),
            Self::Kn(a) => a.run(),
            Self::Criteria(a) => a.run(),
            Self::Scan(a) => a.run(),
        }
    }
}

/// An error of a request with `--initial-trim`: a refused initial trim
/// names the option.
fn trim_error(
    given: Option<f64>,
) -> impl Fn(capsize::CapsizeError) -> Box<dyn std::error::Error + Send + Sync> {
    move |e| match (given, &e) {
        (
            Some(_),
            capsize::CapsizeError::InvalidParameter {
                name: "initial trim",
                ..
            },
        ) => format!("--initial-trim: {e}").into(),
        _ => e.into(),
    }
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::Fixed => "fixed trim",
        Axis::X => "x' axis",
        Axis::Y => "y axis",
        Axis::Z => "z' axis (minimum stability)",
    }
}
