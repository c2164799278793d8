//! `capsize hydrostatics`, `equilibrium`, `gz`, `kn`, `demo`.

use crate::CliResult;
use clap::Subcommand;

/// Hull commands.
#[derive(Subcommand)]
pub enum HullCommand {}

impl HullCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {}
    }
}
