//! The hydrostatics crate's integration tests: one test binary, one module
//! per area.

mod common;
#[path = "../../../roll/tests/roll/support/wild.rs"]
mod wild;

mod box_hull;
mod criteria;
mod cut;
mod damage;
mod degenerate;
mod entry_points;
mod equilibrium;
mod equilibrium_any_g;
mod exact_angles;
mod form;
mod free_trim;
mod froude_krylov;
mod mesh;
mod openings;
mod real_hulls;
mod robust;
mod shapes;
mod tanks;
mod wave_box;
mod wave_exact;
mod wave_fast;
mod wave_grim;
mod wave_mean_fit;
mod wave_props;
mod wave_smith;
mod wave_wigley;
mod weather;
