//! Designing against capsize ([SCT] sections 3–5): [SCT]'s four
//! criteria as functions of the seventh-order restoring curve (a1, a2), maps
//! of them over a box of designs under a stated constraint, and each
//! criterion's optimum refined by Nelder–Mead (argmin).
//!//!
//! The seventh-order family and its admissibility are in [`family`]; the
//! request in [`options`]; one design's criteria and the map in [`map`];
//! the optima in [`optimum`]; the whole study and its report in [`study`];
//! constraint (b) at a ship's scale in [`imo`], slices in ζ and φ_v in
//! [`slices`], a family of real hulls in [`hull_family`]; the Melnikov and
//! wedge bands in [`band`] and the integrity criterion in [`integrity`].

pub mod band;
pub mod family;
pub mod hull_family;
pub mod imo;
pub mod integrity;
pub mod map;
pub mod optimum;
pub mod options;
pub mod request;
pub mod ship;
pub mod slices;
pub mod study;

pub use family::{
    Inadmissible, a2_max, admissible, design_model, energy_to_vanishing, seventh_order,
};
pub use hull_family::{
    FamilyMember, HullFamily, HullFamilyOptions, TabulatedScores, hull_family, tabulated_scores,
};
pub use imo::{IMO_STEP_DEG, describe_imo, design_gz, imo_criteria, meets_imo};
pub use map::{DesignMap, design_map, design_map_with, design_scores};
pub use optimum::{Optimum, optimise};
pub use options::{
    Constraint, DesignCriterion, DesignMapOptions, DesignOptions, DesignScores, IMO_CHECK_GRID,
    check_imo, feasible, imo_edge,
};
pub use request::DesignSpec;
pub use ship::{SHIP_MARGIN, ShipOnMap, design_with_ship};
pub use slices::{DEFAULT_SLICE_GRID, DesignSlices, Slice, SliceParameter, design_slices};
pub use study::{Design, design, design_with};
