//! `capsize roll …`: simulate, poincare, sweep.

use crate::CliResult;
use clap::Subcommand;

/// Roll-dynamics commands.
#[derive(Subcommand)]
pub enum RollCommand {}

impl RollCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {}
    }
}
