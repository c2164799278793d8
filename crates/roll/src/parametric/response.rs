//! A ship's parametric roll in dimensional terms: the steady amplitude (deg)
//! and capsize at an encounter frequency (rad/s), and its map over ship
//! speed and wave height for one wavelength and heading.
//!
//! The scaling is that of [`super`]: at wave height H the surface gives
//! GM̄(H), φ_v(H) (the mean curve's vanishing angle) and
//! ω0 = √(W·GM̄/I); the damping b1·φ̇ + b2·|φ̇|φ̇ scales as in
//! [`crate::ship::ShipParticulars::damping_model`]: 2ζ = b1/√(W·GM̄·I),
//! d2 = b2·φ_v/I. The upright stability is the Floquet test of
//! [`super::chart`].

use super::GzSurface;
use super::chart::{RollParticulars, UprightLevel};
use super::varying::{
    ParametricRoll, SteadyOptions, SurfaceRestoring, encounter_for_wavelength, steady_amplitude,
};
use crate::error::{Result, RollError, finite};
use crate::model::Damping;
use rayon::prelude::*;
use serde::Serialize;

/// |Ω_e| below which the crest is taken to stand still relative to the
/// ship (no parametric excitation to speak of; no result is computed).
pub const OMEGA_E_MIN: f64 = 1e-3;

/// The scaled roll model of a ship on a GZ surface at encounter frequency
/// ω_e (rad/s, signed), crest at x_c0 (m) at t = 0, with quadratic damping
/// `b2` (N·m·s²/rad², 0 for none); also returns the upright level (GM̄,
/// ω0, 2ζ).
pub fn ship_model(
    ship: &RollParticulars,
    surface: &GzSurface,
    omega_e_rad_s: f64,
    crest0_m: f64,
    b2: f64,
) -> Result<(ParametricRoll<SurfaceRestoring>, UprightLevel)> {
    finite("encounter frequency omega_e (rad/s)", omega_e_rad_s)?;
    finite("crest position x_c0 (m)", crest0_m)?;
    crate::error::non_negative("quadratic damping b2 (N m s^2/rad^2)", b2)?;
    let level = UprightLevel::new(ship, 0.0, surface)?;
    let r = SurfaceRestoring::new(surface)?;
    let damping = Damping {
        linear: level.two_zeta,
        quadratic: b2 * r.phi_v / ship.inertia_kgm2,
        cubic: 0.0,
    };
    let theta0 = std::f64::consts::TAU * crest0_m / r.wavelength;
    let m = ParametricRoll::new(r, damping, omega_e_rad_s / level.omega0, theta0)?;
    Ok((m, level))
}

/// The steady roll of a ship at one encounter frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShipSteadyRoll {
    /// ω_e (rad/s).
    pub omega_e_rad_s: f64,
    /// Ω_e = ω_e/ω0.
    pub omega_e_ratio: f64,
    /// The steady amplitude (deg) over the measuring window (the passage of
    /// the vanishing angle when capsized).
    pub amplitude_deg: f64,
    /// Whether the roll passed the vanishing angle.
    pub capsized: bool,
    /// When (s from the start), if it did.
    pub capsize_time_s: Option<f64>,
    /// Whether the upright state is unstable (Floquet).
    pub upright_unstable: bool,
    /// Its largest Floquet multiplier modulus.
    pub max_modulus: f64,
}

/// The steady roll of a ship at encounter frequency ω_e (rad/s, |Ω_e| ≥
/// [`OMEGA_E_MIN`]) from the disturbance of `opts`.
pub fn ship_steady_roll(
    ship: &RollParticulars,
    surface: &GzSurface,
    omega_e_rad_s: f64,
    b2: f64,
    opts: &SteadyOptions,
) -> Result<ShipSteadyRoll> {
    let (m, level) = ship_model(ship, surface, omega_e_rad_s, 0.0, b2)?;
    if m.omega_e.abs() < OMEGA_E_MIN {
        return Err(RollError::InvalidParameter {
            name: "encounter frequency omega_e (rad/s)",
            reason: format!(
                "|omega_e/omega0| = {} is below {OMEGA_E_MIN}: the crest stands still relative to the ship",
                m.omega_e.abs()
            ),
        });
    }
    let s = steady_amplitude(&m, opts)?;
    let f = level.floquet(std::f64::consts::TAU / omega_e_rad_s.abs(), &opts.run.tol)?;
    Ok(ShipSteadyRoll {
        omega_e_rad_s,
        omega_e_ratio: m.omega_e,
        amplitude_deg: (s.amplitude * m.restoring.phi_v).to_degrees(),
        capsized: s.capsized,
        capsize_time_s: s.capsize_tau.map(|t| t / level.omega0),
        upright_unstable: f.is_unstable(),
        max_modulus: f.max_modulus,
    })
}

/// The parametric roll over ship speed × wave height at one wavelength and
/// heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AmplitudeMap {
    /// λ (m).
    pub wavelength_m: f64,
    /// β (deg).
    pub heading_deg: f64,
    /// Ship speeds U (m/s), the columns.
    pub speed_ms: Vec<f64>,
    /// ω_e per speed (rad/s).
    pub omega_e_rad_s: Vec<f64>,
    /// Wave heights H (m), the rows.
    pub height_m: Vec<f64>,
    /// The results, row-major by H: `[i * speed_ms.len() + j]`; `None`
    /// where |Ω_e| < [`OMEGA_E_MIN`].
    pub roll: Vec<Option<ShipSteadyRoll>>,
}

/// The map of [`ship_steady_roll`] over `speeds_ms` × `heights_m`, the
/// surface at each height from `surface_for` (called once per height),
/// all in parallel (deterministic).
#[allow(clippy::too_many_arguments)]
pub fn amplitude_map(
    ship: &RollParticulars,
    wavelength_m: f64,
    heading_deg: f64,
    speeds_ms: &[f64],
    heights_m: &[f64],
    surface_for: impl Fn(f64) -> Result<GzSurface> + Sync,
    b2: f64,
    opts: &SteadyOptions,
) -> Result<AmplitudeMap> {
    ship.validate()?;
    if speeds_ms.is_empty() || heights_m.is_empty() {
        return Err(RollError::InvalidParameter {
            name: "amplitude map grid",
            reason: "needs at least one speed and one wave height".into(),
        });
    }
    let omega_e: Vec<f64> = speeds_ms
        .iter()
        .map(|&u| Ok(encounter_for_wavelength(wavelength_m, u, heading_deg)?.omega_e))
        .collect::<Result<_>>()?;
    let surfaces: Vec<GzSurface> = heights_m
        .par_iter()
        .map(|&h| surface_for(h))
        .collect::<Result<_>>()?;
    let n = speeds_ms.len();
    let roll: Vec<Option<ShipSteadyRoll>> = (0..n * heights_m.len())
        .into_par_iter()
        .map(|k| {
            let (s, we) = (&surfaces[k / n], omega_e[k % n]);
            let level = UprightLevel::new(ship, heights_m[k / n], s)?;
            if (we / level.omega0).abs() < OMEGA_E_MIN {
                return Ok(None);
            }
            ship_steady_roll(ship, s, we, b2, opts).map(Some)
        })
        .collect::<Result<_>>()?;
    Ok(AmplitudeMap {
        wavelength_m,
        heading_deg,
        speed_ms: speeds_ms.to_vec(),
        omega_e_rad_s: omega_e,
        height_m: heights_m.to_vec(),
        roll,
    })
}
