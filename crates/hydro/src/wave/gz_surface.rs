//! GM over a wave passage and the GZ surface GZ(φ, x_c).

use super::WaveError;
use super::balance::{WaveOptions, check_crest};
use super::surface::RegularWave;
use crate::equilibrium::Loading;
use crate::error::{HydroError, Result};
use crate::free_trim::{Axis, FreeTrimCurve, Orientation};
use crate::hull::Hull;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// GM at one crest position, at the upright balance in the wave.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct WaveGm {
    /// Crest position x_c (m).
    pub crest_m: f64,
    /// GM_T (m) from the waterplane in the wave: J_ξ/V − BG (free surfaces
    /// taken off), J_ξ the horizontal projection's moment about its centre.
    /// For a hull symmetric about y = 0 in a head or following sea it is the
    /// GZ curve's slope at 0 (the wave does not vary across the ship, so
    /// heeling adds the wedges ∫Y²dA·dφ of the projected cap).
    pub gm_m: f64,
    /// The trim of the reference axis at the balance (deg).
    pub trim_deg: f64,
    /// The mean level's draught at the origin (m).
    pub draft_m: Option<f64>,
}

/// GZ over heel and crest position, for the roll equation with a
/// time-varying restoring term.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GzSurface {
    /// The heels φ (deg), strictly increasing.
    pub heel_deg: Vec<f64>,
    /// The crest positions x_c (m) along the wave's direction of travel.
    pub crest_m: Vec<f64>,
    /// GZ (m), row-major by crest: `gz_m[i * heel_deg.len() + j]` is GZ at
    /// crest `crest_m[i]` and heel `heel_deg[j]`.
    pub gz_m: Vec<f64>,
    /// GM_T (m) from the waterplane at each crest position, at the upright
    /// balance, when the heels hold 0 (else empty).
    pub gm_m: Vec<f64>,
    /// The wave.
    pub wave: RegularWave,
    /// Panels per wavelength used (0 in calm water, H = 0).
    pub panels_per_wavelength: usize,
    /// The reference axis of the balance.
    pub axis: Axis,
}

impl GzSurface {
    /// GZ at crest index `i` and heel index `j` (m); `None` out of range.
    pub fn gz(&self, i: usize, j: usize) -> Option<f64> {
        if i >= self.crest_m.len() || j >= self.heel_deg.len() {
            return None;
        }
        self.gz_m.get(i * self.heel_deg.len() + j).copied()
    }
}

/// The GZ values of a curve, or the unbalanced stretch as an error.
fn gz_values(c: &FreeTrimCurve) -> Result<Vec<f64>> {
    if let Some(g) = c.unbalanced_intervals_deg.first() {
        return Err(HydroError::Unbalanced {
            from_deg: g[0],
            to_deg: g[1],
        });
    }
    Ok(c.points.iter().map(|p| p.gz_m.unwrap_or(0.0)).collect())
}

fn check_crests(crests_m: &[f64]) -> Result<()> {
    if crests_m.is_empty() {
        return Err(WaveError::Crests("none given".into()).into());
    }
    crests_m.iter().try_for_each(|&x| check_crest(x))
}

impl Hull {
    /// GM_T over a wave passage: at each crest position the upright
    /// balance in the wave (heel 0 about the axis of `o`), and GM_T from its
    /// waterplane ([`WaveGm::gm_m`]). Crest positions run in parallel.
    pub fn gm_in_wave(
        &self,
        load: &Loading,
        o: &Orientation,
        wave: &RegularWave,
        crests_m: &[f64],
        opts: &WaveOptions,
    ) -> Result<Vec<WaveGm>> {
        check_crests(crests_m)?;
        crests_m
            .par_iter()
            .map(|&x| {
                let c = self.gz_in_wave(load, &[0.0], o, wave, x, opts)?;
                let p = &c.points[0];
                let gm = c
                    .summary
                    .gm0_m
                    .filter(|_| p.balanced)
                    .ok_or(HydroError::Unbalanced {
                        from_deg: 0.0,
                        to_deg: 0.0,
                    })?;
                Ok(WaveGm {
                    crest_m: x,
                    gm_m: gm,
                    trim_deg: p.trim_deg.unwrap_or(0.0),
                    draft_m: p.draft_m,
                })
            })
            .collect()
    }

    /// The GZ surface GZ(φ, x_c): a free-trim GZ curve in `wave` at each
    /// crest position (balanced in heave and pitch about the axis of `o` at
    /// every heel), the crest positions in parallel. Each curve is computed
    /// by one task in a fixed order, so the table is the same bit for bit
    /// whatever the number of threads. A heel that does not balance at some
    /// crest position is an [`HydroError::Unbalanced`] error.
    ///
    /// As only GZ is kept, the Krylov–Dargnies solver may end a heel on a
    /// Newton step whose Taylor remainder is bounded below the balance's
    /// tolerances, without a surface to verify it
    /// ([`Hull::gz_in_wave_with`]): about 1.4 surfaces a heel instead of
    /// 2.3, GZ within the balance's accuracy (1e-10 m) of
    /// [`Hull::gz_in_wave`]'s.
    pub fn gz_surface(
        &self,
        load: &Loading,
        heels_deg: &[f64],
        crests_m: &[f64],
        o: &Orientation,
        wave: &RegularWave,
        opts: &WaveOptions,
    ) -> Result<GzSurface> {
        check_crests(crests_m)?;
        crate::gz::check_heels(heels_deg)?;
        let panels = if wave.height_m == 0.0 {
            wave.check()?;
            0
        } else {
            self.wave_panels(load, wave, opts)?
        };
        let opts = WaveOptions {
            panels_per_wavelength: (panels > 0).then_some(panels),
            ..*opts
        };
        let curves: Vec<FreeTrimCurve> = crests_m
            .par_iter()
            .map(|&x| self.gz_in_wave_with(load, heels_deg, o, wave, x, &opts, true))
            .collect::<Result<_>>()?;
        let mut gz_m = Vec::with_capacity(crests_m.len() * heels_deg.len());
        let mut gm_m = vec![];
        for c in &curves {
            gz_m.extend(gz_values(c)?);
            if heels_deg.contains(&0.0)
                && let Some(gm) = c.summary.gm0_m
            {
                gm_m.push(gm);
            }
        }
        if gm_m.len() != crests_m.len() {
            gm_m.clear();
        }
        Ok(GzSurface {
            heel_deg: heels_deg.to_vec(),
            crest_m: crests_m.to_vec(),
            gz_m,
            gm_m,
            wave: *wave,
            panels_per_wavelength: panels,
            axis: o.axis,
        })
    }
}
