//! Requests as data: serde + `Default` types that own every default, check
//! and derivation of a request, each with one `build()`. The CLI's options,
//! Python's keywords and the ship file (TOML) are three spellings of these
//! types, so the same request gives bitwise the same result from each.
//!
//! - [`HullSpec`]: the hull (spec or mesh file, units, scale, mirror,
//!   close-deck, weld tolerance), the water density ρ and the lost
//!   compartments; the ship file's `[hull]` table;
//! - [`ModelSpec`]: the scaled roll model (every restoring family, a fit of
//!   a table, damping, bias, forcing);
//! - [`FitKind`]: which polynomial is fitted to a ship's restoring curve;
//! - [`initial_trim_deg`]: the initial trim θ0 of free-trim curves;
//! - [`run`]: the roll runs: [`RunSpec`] (method, tolerances, RK4 steps
//!   per period, capsize stop) and one spec per command,
//!   [`SimulateSpec`], [`PoincareSpec`], [`FloquetSpec`], [`SweepSpec`],
//!   and the event names;
//! - [`basin`]: [`BasinSpec`], [`IntegritySpec`] and [`IntegrityMapSpec`],
//!   the safe basins and their integrity sweeps;
//! - [`read_pairs`]: tables of two numbers a row;
//! - [`booklet`]: the booklet's request and the ship's weather particulars.
//! - [`loci`]: the capsize thresholds on a roll model (Melnikov, the
//!   response curve, the wedge, the diagram, the two-parameter and
//!   one-harmonic loci); [`stability`]: the
//!   hull commands (hydrostatics, GZ, scan, KN, criteria).

pub mod basin;
pub mod booklet;
pub mod fit;
pub mod hull;
pub mod model;
pub mod pairs;
pub mod param_basin;
pub mod run;
pub mod seas;
pub mod sgisc;
pub mod trim;
pub mod waves;

pub use fit::FitKind;
pub use hull::HullSpec;
pub use model::{BuiltModel, ModelSpec, RestoringSpec};
pub use pairs::read_pairs;
pub use param_basin::ParamBasinSpec;
pub use seas::SeasSpec;
pub use trim::{MAX_INITIAL_TRIM_DEG, initial_trim_deg};
pub use waves::WavesSpec;
// The roll runs and the basins.
pub use basin::{BasinSpec, IntegrityMapSpec, IntegritySpec};
pub use run::{FloquetSpec, PoincareSpec, RunSpec, SimulateSpec, SweepSpec};

// The loci and hull-command requests (issue #19, specloci). The design
// study's request is `crate::design::DesignSpec`, beside the study it runs
// (the design module reads ship files, which read these specs).
pub mod loci;
pub mod stability;
pub use loci::{HbSpec, LociSpec, MelnikovSpec, OneHarmonicSpec, TwoParameterSpec, WedgeSpec};
pub use stability::{CriteriaSpec, GzSpec, HydrostaticsSpec, KnSpec, ScanSpec};
