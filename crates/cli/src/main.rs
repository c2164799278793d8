//! `capsize`: the command-line tool. A thin layer over `capsize-hydro` and
//! `capsize-roll`: it parses arguments, calls the libraries, and writes JSON,
//! CSV and plots. No computation lives here.

mod args;
mod basin_cmds;
mod booklet_cmds;
mod conditions_cmds;
mod demo_cmds;
mod design_cmds;
mod diagram_cmds;
mod fit_cmds;
mod html;
mod hull_cmds;
mod loci_cmds;
mod output;
mod param_basin_cmds;
mod plot;
mod plot_param;
mod roll_cmds;
mod seas_cmds;
mod sgisc_cmds;
mod waves_cmds;

use clap::{Parser, Subcommand};

use std::process::ExitCode;

/// Hydrostatics of freely floating hulls and nonlinear capsize in beam seas.
///
/// Units are SI (m, m³, t, s); angles are in degrees. Ship axes: x forward,
/// y to port, z up; heel to port is positive.
#[derive(Parser)]
#[command(
    name = "capsize",
    version = concat!(env!("CARGO_PKG_VERSION"), " (commit ", env!("CAPSIZE_COMMIT"), ")"),
    about,
    long_about = None
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    #[command(flatten)]
    Hull(hull_cmds::HullCommand),
    /// Nonlinear roll dynamics: simulate, Poincaré maps, bifurcation sweeps.
    #[command(subcommand)]
    Roll(roll_cmds::RollCommand),
    #[command(flatten)]
    Basin(basin_cmds::BasinCommand),
    #[command(flatten)]
    Loci(loci_cmds::LociCommand),
    /// A ship's capsize diagram from its description file (TOML), in
    /// scaled units and in waves (period in s, height in m), with a report.
    Diagram(diagram_cmds::DiagramArgs),
    /// Fit a hull's (or a GZ table's) restoring curve to [SCT]'s
    /// seventh-order family (a1, a2) and to an odd polynomial.
    Fit(fit_cmds::FitArgs),
    /// [SCT]'s four capsize criteria over the seventh-order restoring
    /// curves (a1, a2): maps, optima and a report on whether they coincide.
    Design(design_cmds::DesignArgs),
    /// A ship's stability booklet from its description file (TOML): for
    /// each loading condition, the equilibrium, GZ with free trim and moving
    /// liquids, θf, the IS Code 2.2 and 2.3 criteria and KN cross curves.
    Booklet(booklet_cmds::BookletArgs),
    /// The second-generation intact stability criteria (MSC.1/Circ.1627)
    /// of a ship file: five failure modes at Levels 1 and 2 for each loading
    /// condition, and their limiting KG curves.
    Sgisc(sgisc_cmds::SgiscArgs),
    /// A ship file's loading conditions: summed (Δ, G, FSM), or exported
    /// as JSON or CSV, which a ship file imports with `conditions_files`.
    Conditions(conditions_cmds::ConditionsArgs),
    /// A ship in regular waves from its description file (TOML): GZ on the
    /// crest and in the trough, GM over a passage, the Ince–Strutt chart
    /// and the parametric roll amplitude.
    Waves(waves_cmds::WavesArgs),
    /// Run the built-in demo and write a small report with plots.
    Demo(demo_cmds::DemoArgs),
    /// Capsize rates in irregular beam seas (Monte Carlo, split-time, flux)
    /// for a ship file or the scaled model, with a report and plots.
    Seas(Box<seas_cmds::SeasArgs>),
}

/// The error type every command returns: printed as one line with its chain.
pub type CliResult = Result<(), Box<dyn std::error::Error + Send + Sync>>;

/// Every option takes values that start with a hyphen (`--kg -1`,
/// `--drafts -1:1:0.5`): the checks refuse what is out of range, not the
/// parser.
fn command() -> clap::Command {
    fn negative(c: clap::Command) -> clap::Command {
        c.allow_negative_numbers(true)
            .mut_args(|a| {
                if !a.is_positional() && a.get_action().takes_values() {
                    a.allow_hyphen_values(true)
                } else {
                    a
                }
            })
            .mut_subcommands(negative)
    }
    negative(<Cli as clap::CommandFactory>::command())
}

/// Help and version print as clap writes them; a usage error is one line
/// `capsize: error: ...` and exit code 1, like every other error.
fn usage_error(e: clap::Error) -> ! {
    use clap::error::ErrorKind;
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        e.exit()
    }
    // The message up to clap's first blank line (the usage and tips
    // follow it), joined into one line.
    let text = e.render().to_string();
    let msg: Vec<&str> = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    let msg = msg.join(" ");
    let msg = msg.strip_prefix("error: ").unwrap_or(&msg);
    eprintln!("capsize: error: {msg} (see --help)");
    std::process::exit(1)
}

fn main() -> ExitCode {
    let matches = command()
        .try_get_matches()
        .unwrap_or_else(|e| usage_error(e));
    let cli = match <Cli as clap::FromArgMatches>::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => usage_error(e),
    };
    let result = match cli.command {
        Command::Hull(c) => c.run(),
        Command::Roll(c) => c.run(),
        Command::Basin(c) => c.run(),
        Command::Loci(c) => c.run(),
        Command::Diagram(c) => c.run(),
        Command::Booklet(c) => c.run(),
        Command::Conditions(c) => c.run(),
        Command::Demo(c) => c.run(),
        Command::Fit(c) => c.run(),
        Command::Design(c) => c.run(),
        Command::Seas(c) => c.run(),
        Command::Waves(c) => c.run(),
        Command::Sgisc(c) => c.run(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let mut msg = format!("capsize: error: {e}");
            let mut src = e.source();
            while let Some(s) = src {
                msg.push_str(&format!(": {s}"));
                src = s.source();
            }
            eprintln!("{msg}");
            ExitCode::FAILURE
        }
    }
}
