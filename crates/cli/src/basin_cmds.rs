//! `capsize basin`, `capsize integrity`, `capsize integrity-map`.

use crate::CliResult;
use clap::Subcommand;

/// Safe-basin and integrity commands.
#[derive(Subcommand)]
pub enum BasinCommand {}

impl BasinCommand {
    /// Runs the command.
    pub fn run(self) -> CliResult {
        match self {}
    }
}
