//! capsize: a ship from its hull and loading to answers in metres and
//! seconds. The application layer over [`hydro`] (hydrostatics of a freely
//! floating hull) and [`roll`] (nonlinear rolling and capsize in beam seas):
//! it is the only crate that sees both.
//!
//! - [`ship`]: a [`Ship`] (hull, loading, roll inertia and damping);
//! - [`restoring`]: the one bridge from hull to the roll equation's R(x);
//! - [`diagram`]: the [`CapsizeDiagram`] of a roll model;
//! - [`design`]: the criteria of [SCT] over restoring-curve designs, and their optima,
//!   with constraint (b) (IS Code 2.2 at a ship scale), slices in ζ and φ_v, and a hull family on the design maps;
//! - [`waves`]: from (Ω, F) to wave period and height;
//! - [`in_wave`]: a ship in regular waves: GZ on the crest and in the trough, GM
//!   over a passage, the Ince–Strutt chart and the parametric roll amplitude;
//! - [`spec`]: requests as data (hull, roll model, …), one `build()` each;
//! - [`ship_file`]: the TOML ship description;
//! - [`weather`]: θ1 of the weather criterion from the simulated roll.
//!
//! The command-line tool and the Python module call these operations and
//! only parse and format.
#![warn(missing_docs)]

pub use capsize_hydro as hydro;
pub use capsize_roll as roll;

pub mod booklet;
pub mod demo;
pub mod design;
pub mod diagram;
pub mod error;
pub mod fit;
pub mod in_wave;
pub mod intact;
pub mod loading;
pub mod particulars;
pub mod progress;
pub mod ranges;
pub mod report;
pub mod restoring;
pub mod seas;
pub mod sgisc;
pub mod ship;
pub mod ship_file;
pub mod spec;
pub mod waves;
pub mod weather;

pub use diagram::{CapsizeDiagram, DiagramOptions, capsize_diagram, capsize_diagram_with};
pub use error::{CapsizeError, Result};
pub use restoring::ShipRestoring;
pub use ship::{RollDamping, RollInertia, Ship, ShipLoading};
pub use ship_file::ShipFile;
pub use waves::WaveScale;
pub use weather::{SimulatedRoll, theta1_simulated};
