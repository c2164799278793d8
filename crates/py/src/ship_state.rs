//! The pickled state of a Python `Ship` (its hull's state, loading, roll
//! particulars, tanks and seas defaults), so that a ship pickles bitwise.

use crate::hydro::HullState;
use capsize::ship_file::DiagramRequest;
use capsize::spec::WavesSpec;

/// The pickled state of a ship: its hull's state and its description.
#[derive(serde::Serialize, serde::Deserialize)]
pub(crate) struct ShipState {
    pub(crate) hull: HullState,
    pub(crate) hull_source: String,
    pub(crate) rho: f64,
    pub(crate) loading: capsize::ShipLoading,
    pub(crate) roll: Option<capsize::ship::RollParticulars>,
    /// The axis, r and options the diagram defaults to.
    #[serde(default)]
    pub(crate) request: DiagramRequest,
    /// What `seas()` defaults to.
    #[serde(default)]
    pub(crate) seas: crate::seas_defaults::SeasDefaults,
    /// The ship's name and loading condition, if from a file.
    #[serde(default)]
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) condition: Option<String>,
    /// The liquids in its tanks (their shapes, permeabilities, densities and
    /// volumes), whose weights were taken with the loading's mass.
    #[serde(default)]
    pub(crate) tanks: Vec<TankState>,
    /// The ship file's `[waves]`, what `in_wave` defaults to.
    #[serde(default)]
    pub(crate) waves: Option<WavesSpec>,
}

/// A tank's liquid, pickled: the tank and the liquid's exact volume.
#[derive(serde::Serialize, serde::Deserialize)]
pub(crate) struct TankState {
    pub(crate) name: String,
    pub(crate) shape: HullState,
    pub(crate) permeability: f64,
    pub(crate) density_t_m3: f64,
    pub(crate) volume_m3: f64,
}

impl TankState {
    pub(crate) fn of(t: &capsize::hydro::FilledTank) -> Self {
        Self {
            name: t.tank().name.clone(),
            shape: HullState::of(t.tank().shape()),
            permeability: t.tank().permeability(),
            density_t_m3: t.density,
            volume_m3: t.volume_m3,
        }
    }

    pub(crate) fn build(self) -> capsize::hydro::Result<capsize::hydro::FilledTank> {
        let tank = capsize::hydro::Tank::new(self.name, self.shape.build()?, self.permeability)?;
        tank.fill(
            capsize::hydro::Fill::Volume(self.volume_m3),
            self.density_t_m3,
        )
    }
}
