//! `capsize melnikov`, `capsize hb`, `capsize loci`.

use crate::CliResult;
use clap::Subcommand;

/// Capsize-threshold commands.
#[derive(Subcommand)]
pub enum LociCommand {}

impl LociCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {}
    }
}
