//! The roll-dynamics crate's integration tests: one test binary, one module
//! per area.

#[path = "support/wild.rs"]
mod wild;

mod adaptive_lanes;
mod basin_classification;
mod entry_points;
mod escape;
mod integrator;
mod integrity_gim;
mod loci_thresholds;
mod parametric_basin;
mod parametric_chart;
mod parametric_mathieu;
mod parametric_response;
mod parametric_steady;
mod parametric_varying;
mod seas_fft;
mod seas_fokker_planck;
mod seas_lanes;
mod seas_linear;
mod seas_wind;
mod separatrix_r0;
mod tabulated_gz;
