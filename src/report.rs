//! Operations that take a ship description to its answers.

use crate::diagram::{CapsizeDiagram, DiagramOptions, DimensionalDiagram, capsize_diagram};
use crate::error::Result;
use crate::restoring::ShipRestoring;
use crate::ship::Ship;
use crate::ship_file::ShipFile;
use crate::waves::WaveScale;
use capsize_hydro::Axis;
use capsize_roll::Model;
use serde::Serialize;
use std::path::Path;

/// A ship's capsize diagram, scaled and in waves.
#[derive(Debug, Clone, Serialize)]
pub struct ShipDiagram {
    /// The ship's name.
    pub name: String,
    /// Displacement Δ (t).
    pub displacement_t: f64,
    /// The restoring curve (GZ table, R(x), GM).
    pub restoring: ShipRestoring,
    /// The scaled roll model (F = 0).
    pub model: Model,
    /// The diagram in (Ω, F) and Ak.
    pub diagram: CapsizeDiagram,
    /// The diagram in wave period and height.
    pub waves: DimensionalDiagram,
    /// Particulars that are implausible together.
    pub warnings: Vec<String>,
}

/// The capsize diagram of the ship in `file` (mesh paths relative to
/// `base`).
pub fn ship_diagram(file: &ShipFile, base: &Path) -> Result<ShipDiagram> {
    let ship = file.ship(base)?;
    let roll = file.roll()?;
    diagram_of(
        &ship,
        &file.name,
        roll.axis,
        &file.diagram,
        roll.wave_slope_coefficient,
    )
}

/// The capsize diagram of `ship` (which needs its roll particulars) about
/// the reference `axis`, with the effective wave-slope coefficient `r`.
pub fn diagram_of(
    ship: &Ship,
    name: &str,
    axis: Axis,
    opts: &DiagramOptions,
    r: f64,
) -> Result<ShipDiagram> {
    let restoring = ship.restoring(axis)?;
    let model = ship.model(&restoring, 0.0, 1.0)?;
    let particulars = ship.particulars(&restoring)?;
    let diagram = capsize_diagram(&model, opts)?;
    let scale = WaveScale::new(particulars.omega0(), diagram.phi_v_deg.to_radians(), r)?;
    let waves = diagram.dimensional(&scale);
    let warnings = ship.warnings(&restoring)?;
    Ok(ShipDiagram {
        name: name.to_string(),
        displacement_t: ship.displacement_t()?,
        restoring,
        model,
        diagram,
        waves,
        warnings,
    })
}
