//! The command line's integration tests (they run the built `capsize`
//! binary): one test binary, one module per area.

mod common;

mod booklet_conditions;
mod booklet_trial;
mod cli_output;
mod csv_columns;
mod diagram_report;
mod edge_inputs;
mod hydrostatics_tables;
mod seas_cmd;
mod sgisc_cmd;
mod ship_frontends;
mod summaries;
mod waves_basin_cmd;
mod waves_cmd;
