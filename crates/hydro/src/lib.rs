//! Exact hydrostatics of freely floating hulls given as closed triangle meshes.
//!
//! The submerged volume, its centroid and the wetted surface come from the
//! triangles clipped by the waterplane (divergence theorem, with the
//! waterplane cap closed analytically); the waterplane's area, centre of
//! floatation and second moments come from the cut segments by Green's
//! theorem. Both are exact for polyhedra, including planes through vertices,
//! along edges and containing faces.
//!
//! Conventions (see the README): SI units; ship axes x forward, y to port,
//! z up; heel to port and trim by the bow are positive; angles are degrees at
//! the interface, radians inside.
#![warn(missing_docs)]

pub mod builtin;
pub mod clip;
pub mod criteria;
pub mod cut;
pub mod displacement;
pub mod equilibrium;
pub mod error;
pub mod exact;
pub mod form;
pub mod free_trim;
pub mod froude_krylov;
pub mod gz;
pub mod hull;
pub mod hydrostatics;
pub mod io;
pub mod limits;
pub mod math;
pub mod mesh;
pub mod moments;
pub mod openings;
pub mod repair;
pub mod restoring;
pub mod spec;
pub mod submerged;
pub mod tank;
pub mod waterplane;
pub mod wave;
pub mod weather;
pub mod wind;

pub use equilibrium::{Alternative, Condition, Equilibrium, Loading};
pub use error::{HydroError, Result};
pub use form::{FormCoefficients, Stiffness};
pub use free_trim::{Axis, BalanceStart, FreeTrimCurve, FreeTrimPoint, FreeTrimRow, Orientation};
pub use gz::{GzCurve, GzPoint, GzRow, GzSummary};
pub use hull::Hull;
pub use hydrostatics::{Hydrostatics, HydrostaticsRow};
pub use io::MeshOptions;
pub use openings::{Flooding, Opening, OpeningError, check_openings};
pub use repair::Units;
pub use restoring::RightingTable;
pub use tank::{Fill, FilledTank, Liquids, SoundingRow, SoundingTable, Tank};
pub use waterplane::Waterplane;
pub use weather::{Bilge, WeatherInputs, WeatherReport, weather_criterion};
pub use wind::{Wind, WindLever, WindLevers, WindProfile};

/// Standard gravity g (m/s²), as everywhere in the project.
pub const G: f64 = 9.80665;

/// The default density of sea water, t/m³.
pub const RHO_SEA: f64 = 1.025;
