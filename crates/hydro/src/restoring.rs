//! The righting-arm table of a loading, taken from its equilibrium: GZ over
//! a range of heel with the trim held or balanced about a free-trim axis, and
//! GM_T there. It is what the roll equation's restoring term R(x) is built
//! from.

use crate::error::{HydroError, Result};
use crate::{Axis, Equilibrium, Hull, Loading, Orientation};
use serde::Serialize;

/// GZ at a list of heels from the equilibrium of a loading.
#[derive(Debug, Clone, Serialize)]
pub struct RightingTable {
    /// The reference axis (`Fixed`: the equilibrium trim held).
    pub axis: Axis,
    /// Heel angles φ (deg).
    pub heel_deg: Vec<f64>,
    /// GZ (m) at each heel.
    pub gz_m: Vec<f64>,
    /// The equilibrium the curve starts from; its trim is the initial trim.
    pub equilibrium: Equilibrium,
}

impl RightingTable {
    /// GM_T (m) at the equilibrium, if G was given.
    pub fn gm_m(&self) -> Option<f64> {
        self.equilibrium.hydrostatics.gmt_m
    }
}

impl Hull {
    /// GZ at `heels` from the equilibrium trim of `load`: held
    /// ([`Axis::Fixed`]) or balanced about a free-trim axis. A stretch of
    /// heel where the hull does not balance is [`HydroError::Unbalanced`].
    pub fn gz_from_equilibrium(
        &self,
        load: &Loading,
        rho: f64,
        heels: &[f64],
        axis: Axis,
    ) -> Result<RightingTable> {
        let equilibrium = self.equilibrium(load, rho)?;
        self.table_from(load, equilibrium, heels, axis)
    }

    fn table_from(
        &self,
        load: &Loading,
        equilibrium: Equilibrium,
        heels: &[f64],
        axis: Axis,
    ) -> Result<RightingTable> {
        let gz_m = self.gz_at_trim(load, heels, axis, equilibrium.trim_deg)?;
        Ok(RightingTable {
            axis,
            heel_deg: heels.to_vec(),
            gz_m,
            equilibrium,
        })
    }

    /// GZ at `heels` from the trim `trim_deg`: held ([`Axis::Fixed`]) or
    /// balanced about a free-trim axis; a stretch of heel where the hull
    /// does not balance is [`HydroError::Unbalanced`].
    pub(crate) fn gz_at_trim(
        &self,
        load: &Loading,
        heels: &[f64],
        axis: Axis,
        trim_deg: f64,
    ) -> Result<Vec<f64>> {
        if axis == Axis::Fixed {
            return Ok(self
                .gz_fixed_trim(load, heels, trim_deg)?
                .points
                .iter()
                .map(|p| p.gz_m)
                .collect());
        }
        let c = self.gz_free_trim(
            load,
            heels,
            &Orientation {
                axis,
                theta0: trim_deg.to_radians(),
                psi: 0.0,
            },
        )?;
        if let Some(g) = c.unbalanced_intervals_deg.first() {
            return Err(HydroError::Unbalanced {
                from_deg: g[0],
                to_deg: g[1],
            });
        }
        Ok(c.points
            .iter()
            .map(|p| p.gz_m.unwrap_or(f64::NAN))
            .collect())
    }

    /// The table a roll model is built on: GZ every degree over 0–180° from
    /// a stable upright equilibrium (GM_T > 0), for a hull symmetric about
    /// its centreplane (the curve is extended to negative heel as an odd
    /// function). Any other equilibrium is an
    /// [`HydroError::InvalidParameter`] on the loading.
    pub fn roll_table(&self, load: &Loading, rho: f64, axis: Axis) -> Result<RightingTable> {
        let heels: Vec<f64> = (0..=180).map(f64::from).collect();
        let eq = self.equilibrium(load, rho)?;
        let gm = eq.hydrostatics.gmt_m.unwrap_or(f64::NAN);
        if !eq.stable || eq.heel_deg.abs() > 1e-6 || gm.is_nan() || gm <= 0.0 {
            return Err(HydroError::InvalidParameter {
                name: "loading",
                reason: format!(
                    "a roll model needs a stable upright equilibrium, but this loading floats at heel {:.3}° with GM_T = {gm:.4} m",
                    eq.heel_deg
                ),
            });
        }
        self.table_from(load, eq, &heels, axis)
    }
}
