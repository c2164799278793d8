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
    /// Why the table ends before the last heel asked for, in words (a
    /// free-trim curve that stops balancing past φ_v), or `None`.
    pub truncated: Option<String>,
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
            truncated: None,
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
    ///
    /// About a free-trim axis a hull may stop balancing near 180°: about z'
    /// at exactly 180° the waterplane is the initial one turned over whatever
    /// the twist, so no trim moves B fore and aft and the capsized hull
    /// balances only if its LCB happens to lie under G. A stretch of
    /// unbalanced heels that runs to the end of the table past the angle of
    /// vanishing stability (GZ has fallen through zero before it) is cut off
    /// at the last balanced heel and said so in [`RightingTable::truncated`];
    /// R(x) needs the curve only up to past φ_v. A stretch before that is an
    /// [`HydroError::Unbalanced`] error naming the heels.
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
        let mut table = if axis == Axis::Fixed {
            self.table_from(load, eq, &heels, axis)?
        } else {
            self.free_trim_roll_table(load, eq, &heels, axis)?
        };
        // The table starts at the equilibrium heel (0 within 1e-6°), where
        // GZ is zero by definition: what the sum gives there (1e-11 m) is
        // rounding. Nothing else is subtracted.
        table.gz_m[0] = 0.0;
        Ok(table)
    }

    /// [`Hull::roll_table`] about a free-trim axis: the balanced curve, cut
    /// at the last balanced heel when the unbalanced heels are a final
    /// stretch past φ_v.
    fn free_trim_roll_table(
        &self,
        load: &Loading,
        equilibrium: Equilibrium,
        heels: &[f64],
        axis: Axis,
    ) -> Result<RightingTable> {
        let c = self.gz_free_trim(
            load,
            heels,
            &Orientation {
                axis,
                theta0: equilibrium.trim_deg.to_radians(),
                psi: 0.0,
            },
        )?;
        let gz: Vec<f64> = c
            .points
            .iter()
            .map(|p| p.gz_m.unwrap_or(f64::NAN))
            .collect();
        let mut n = heels.len();
        let mut truncated = None;
        if let Some(g) = c.unbalanced_intervals_deg.first() {
            let first = c.points.iter().position(|p| !p.balanced).unwrap_or(n);
            let last_heel = heels.last().copied().unwrap_or(0.0);
            // Past φ_v: GZ has been positive and has fallen to ≤ 0 before.
            let vanished = first > 1 && gz[1] > 0.0 && gz[1..first].iter().any(|&v| v <= 0.0);
            let final_stretch = c.unbalanced_intervals_deg.len() == 1 && g[1] == last_heel;
            let axis_name = match axis {
                Axis::X => "x'",
                Axis::Y => "y",
                Axis::Z => "z'",
                Axis::Fixed => "the fixed trim",
            };
            if final_stretch && !vanished && first > 1 {
                return Err(HydroError::InvalidParameter {
                    name: "GZ curve",
                    reason: format!(
                        "about {axis_name} the hull does not balance from {}° to {}° of heel (no trim brings B under G), and GZ is still {:.4} m at the last balanced heel {}°: the curve has no angle of vanishing stability before it, so R(x) cannot be scaled",
                        g[0],
                        g[1],
                        gz[first - 1],
                        heels[first - 1]
                    ),
                });
            }
            if !(vanished && final_stretch) {
                return Err(HydroError::Unbalanced {
                    from_deg: g[0],
                    to_deg: g[1],
                });
            }
            let le = c.points[first].le_m;
            truncated = Some(format!(
                "the hull does not balance about {axis_name} {} of heel (smallest |l_e| {:.3e} m: no trim brings B under G{}); the table ends at {}°, past the angle of vanishing stability",
                if g[0] == g[1] {
                    format!("at {}°", g[0])
                } else {
                    format!("from {}° to {}°", g[0], g[1])
                },
                le.abs(),
                if axis == Axis::Z && g[1] == 180.0 {
                    "; at 180° about z' every twist gives the same waterplane turned over, so the capsized hull balances only if its LCB lies under G"
                } else {
                    ""
                },
                heels[first - 1]
            ));
            n = first;
        }
        Ok(RightingTable {
            axis,
            heel_deg: heels[..n].to_vec(),
            gz_m: gz[..n].to_vec(),
            equilibrium,
            truncated,
        })
    }
}
