//! The application layer's integration tests (the root crate `capsize`): one
//! test binary, one module per area.

mod common;
#[path = "../../crates/roll/tests/roll/support/wild.rs"]
mod wild;

mod booklet;
mod booklet_conditions;
mod booklet_limiting_kg;
mod booklet_tables;
mod booklet_trial;
mod design;
mod design_integrity;
mod design_ship;
mod diagram_escape;
mod diagram_headline;
mod entry_points;
mod entry_points_more;
mod in_wave_basin;
mod in_wave_ship;
mod loci_hull;
mod roll_table_axis_z;
mod seas_ship;
mod seas_store;
mod seas_wind;
mod sgisc;
mod sgisc_acceleration;
mod sgisc_dead_ship;
mod sgisc_dead_ship_direct;
mod sgisc_parametric_roll;
mod sgisc_pure_loss;
mod sgisc_pure_loss_fit;
mod sgisc_surf_riding;
mod ship;
mod ship_file_ikeda;
mod weather_roll;
