//! Safe basins under parametric excitation for a ship in a regular wave:
//! the ship's GZ surface GZ(φ, x_c) in the wave of length λ and height H at
//! heading β (the waves engine, balanced in heave and pitch), met at speed
//! U (ω_e = ω − k·U·cosβ), as the time-varying restoring of
//! ẍ + D(ẋ) + R(x, Ω_e·τ + θ0) = 0, and the safe basin of
//! [`capsize_roll::parametric::basin::parametric_basin`] over the initial
//! roll and roll rate (φ0, φ̇0) at the crest phase θ0, each cell followed
//! for N encounter periods.
//!
//! The scaling is the amplitude's ([`capsize_roll::parametric::response::ship_model`]):
//! x = φ/φ_v with φ_v the vanishing angle of the passage's mean GZ curve,
//! τ = ω0·t with ω0 = √(W·GM̄/I), GM̄ the mean upright GM over the passage.
//! So the window in degrees maps to x = φ0/φ_v, ẋ = φ̇0/(φ_v·ω0). At H = 0
//! the surface is the calm curve at every crest position and the basin is
//! the calm-water basin of that curve, bit for bit (tested).

use super::{Ctx, needs_roll, roll_surface, roll_terms};
use crate::error::{CapsizeError, Result};
use crate::ship::Ship;
use crate::spec::ParamBasinSpec;
use crate::spec::waves::{KNOT_MS, WavesSpec};
use capsize_hydro::Orientation;
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_roll::Model;
use capsize_roll::basin::{BasinOptions, Monitor, Window};
use capsize_roll::parametric::basin::ParametricBasin;
use capsize_roll::parametric::response::{OMEGA_E_MIN, ship_model};
use capsize_roll::parametric::varying::{SteadyOptions, encounter_for_wavelength};
use serde::Serialize;
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::Mutex;

/// A ship's safe basin in one regular wave at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct ShipParametricBasin {
    /// The basin request, as given (its defaults filled in below).
    pub request: ParamBasinSpec,
    /// λ (m).
    pub wavelength_m: f64,
    /// H (m).
    pub height_m: f64,
    /// H/λ.
    pub steepness: f64,
    /// β (deg; 0 following sea, 180 head sea).
    pub heading_deg: f64,
    /// U (kn).
    pub speed_kn: f64,
    /// U (m/s).
    pub speed_ms: f64,
    /// The deep-water wave period 2π/ω (s).
    pub wave_period_s: f64,
    /// ω_e = ω − k·U·cosβ (rad/s; negative when overtaking the waves).
    pub omega_e_rad_s: f64,
    /// T_e = 2π/|ω_e| (s): the cycle of the basin.
    pub encounter_period_s: f64,
    /// The mean upright GM̄ over the passage (m), the scaling GM.
    pub gm_mean_m: f64,
    /// The least and largest upright GM over the passage (m), at the crest
    /// nodes.
    pub gm_min_m: f64,
    /// See `gm_min_m`.
    pub gm_max_m: f64,
    /// GM_T (m) at the crest nodes x_c = j·λ/N, j = 0..N (the passage).
    pub gm_passage_m: Vec<f64>,
    /// φ_v of the mean GZ curve over the passage (deg), the scaling angle.
    pub phi_v_deg: f64,
    /// ω0 = √(W·GM̄/I) in the wave (rad/s).
    pub omega0_rad_s: f64,
    /// T_φ = 2π/ω0 in the wave (s).
    pub natural_period_s: f64,
    /// The calm-water natural roll period (s).
    pub calm_natural_period_s: f64,
    /// Ω_e = ω_e/ω0 (signed).
    pub omega_e_ratio: f64,
    /// T_e/T_φ (parametric roll's principal resonance is at 1/2).
    pub te_over_t_phi: f64,
    /// The linear damping ratio ζ on GM̄.
    pub zeta: f64,
    /// Whether the upright state is unstable at this encounter (Floquet of
    /// the GM variation): parametric roll grows from any disturbance.
    pub upright_unstable: bool,
    /// The largest Floquet multiplier modulus there.
    pub max_modulus: f64,
    /// The crest phase θ0 the cells start at (deg).
    pub crest_phase_deg: f64,
    /// The initial roll φ0 of each column of cells (deg, cell centres).
    pub roll_deg: Vec<f64>,
    /// The initial roll rate φ̇0 of each row of cells (deg/s, cell centres).
    pub roll_rate_deg_s: Vec<f64>,
    /// The window's edges in φ0 (deg).
    pub roll_window_deg: [f64; 2],
    /// The window's edges in φ̇0 (deg/s).
    pub roll_rate_window_deg_s: [f64; 2],
    /// The fraction of the cells that do not capsize in the N encounter
    /// periods.
    pub safe_fraction: f64,
    /// The fraction of the cells that end on the upright state.
    pub upright_fraction: f64,
    /// The basin in scaled units: classes (0 safe, 1 capsized to port, 2
    /// to starboard) row-major from the lowest φ̇0 (`classes[j·nx + i]`),
    /// the capsize cycle, the upright flags, Ω_e and θ0.
    pub basin: ParametricBasin,
    /// The scaled roll model with the passage's mean restoring (the well
    /// and the capsize bounds), its damping, and Ω = |Ω_e| (no direct
    /// excitation).
    pub model: Model,
    /// What the numbers cannot say themselves.
    pub notes: Vec<String>,
}

/// One cell of a parametric basin as a row of its table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParamBasinCell {
    /// The initial roll φ0 (deg, cell centre).
    pub roll_deg: f64,
    /// The initial roll rate φ̇0 (deg/s, cell centre).
    pub roll_rate_deg_s: f64,
    /// 0 safe, 1 capsized to port, 2 to starboard.
    pub class: u8,
    /// The capsize cycle, 0 when safe.
    pub capsize_cycle: u32,
    /// 1 when the cell ends on the upright state, else 0.
    pub upright: u8,
}

impl ShipParametricBasin {
    /// The cells, row-major from the lowest φ̇0.
    pub fn cells(&self) -> Vec<ParamBasinCell> {
        let b = &self.basin;
        let nx = self.roll_deg.len().max(1);
        b.basin
            .classes
            .iter()
            .enumerate()
            .map(|(k, &class)| ParamBasinCell {
                roll_deg: self.roll_deg.get(k % nx).copied().unwrap_or(f64::NAN),
                roll_rate_deg_s: self
                    .roll_rate_deg_s
                    .get(k / nx)
                    .copied()
                    .unwrap_or(f64::NAN),
                class,
                capsize_cycle: b.basin.capsize_cycle.get(k).copied().unwrap_or(0),
                upright: b.upright.get(k).copied().unwrap_or(0),
            })
            .collect()
    }
}

fn bad(name: &'static str, reason: String) -> CapsizeError {
    CapsizeError::InvalidParameter { name, reason }
}

/// The safe basin of `ship` in the regular wave of `waves` (λ: its
/// `wavelength_m`, else the calm waterline length; heading
/// `heading_deg`; its GZ surface settings) with the height, speed, crest
/// phase, window and cycles of `basin` (H: `basin.height_m`, else the
/// steepness times λ). `monitor` reports the cells as they finish and
/// stops the run when cancelled. Deterministic whatever the threads.
pub fn parametric_basin(
    ship: &Ship,
    waves: &WavesSpec,
    basin: &ParamBasinSpec,
    monitor: Monitor<'_>,
) -> Result<ShipParametricBasin> {
    waves.check()?;
    basin.check()?;
    let roll = needs_roll(ship)?;
    let hull = ship.hull();
    let load = ship.hydro_loading()?;
    let wavelength = match waves.wavelength_m {
        Some(l) => l,
        None => hull.upright(&load, ship.rho)?.length_wl_m,
    };
    if !(wavelength.is_finite() && wavelength > 0.0) {
        return Err(bad(
            "wave length lambda (m)",
            format!("must be finite and > 0, got {wavelength}"),
        ));
    }
    let height = basin.height_m.unwrap_or(waves.steepness * wavelength);
    let beta = waves.heading_deg;
    // λ > 0, H ≥ 0, not breaking (H/λ ≤ 1/7), β in [0°, 360°).
    RegularWave::new(wavelength, height, beta).map_err(capsize_hydro::HydroError::from)?;
    let terms = roll_terms(ship, &roll)?;
    let nc = waves.crests;
    let ctx = Ctx {
        hull,
        load,
        o: Orientation {
            axis: waves.axis,
            theta0: 0.0,
            psi: 0.0,
        },
        opts: WaveOptions {
            panels_per_wavelength: waves.panels_per_wavelength,
            smith: waves.smith,
            ..WaveOptions::default()
        },
        wavelength,
        crests: (0..nc).map(|j| wavelength * j as f64 / nc as f64).collect(),
        cache: Mutex::new(HashMap::new()),
        truncated: Mutex::new(vec![]),
    };
    let surface = roll_surface(&ctx.surface(ship, waves, beta, height)?);
    monitor.check()?;
    let speed_ms = basin.speed_kn * KNOT_MS;
    let e = encounter_for_wavelength(wavelength, speed_ms, beta)?;
    let crest0 = basin.crest_phase_deg.to_radians() / TAU * wavelength;
    let (model, level) = ship_model(&terms.particulars, &surface, e.omega_e, crest0, terms.b2)?;
    let omega0 = level.omega0;
    if model.omega_e.abs() < OMEGA_E_MIN {
        return Err(bad(
            "ship speed (kn)",
            format!(
                "at {} kn the crest stands still relative to the ship (|omega_e/omega0| = {:.2e} < {OMEGA_E_MIN}): no encounter period to follow",
                basin.speed_kn,
                model.omega_e.abs()
            ),
        ));
    }
    let phi_v = model.restoring.phi_v;
    let rate_scale = phi_v * omega0;
    let (x, v) = (
        basin.roll_deg.map_or((-1.0, 1.0), |[a, b]| {
            (a.to_radians() / phi_v, b.to_radians() / phi_v)
        }),
        basin.roll_rate_deg_s.map_or((-1.0, 1.0), |[a, b]| {
            (a.to_radians() / rate_scale, b.to_radians() / rate_scale)
        }),
    );
    let window = Window::new(x, v, basin.nx, basin.nv)?;
    let opts = BasinOptions {
        cycles: basin.cycles,
        steps_per_cycle: basin.steps_per_cycle,
        ..BasinOptions::new(window)
    };
    let b = capsize_roll::parametric::basin::parametric_basin(&model, &opts, monitor)?;
    let te = e.period_e_s;
    let f = level.floquet(te, &SteadyOptions::default().run.tol)?;
    let gm_nodes = model.restoring.gm_nodes();
    let mean_model = Model::new(
        capsize_roll::Restoring::Tabulated(model.restoring.mean_curve()),
        model.damping,
        0.0,
        capsize_roll::Forcing {
            f: 0.0,
            omega: model.omega_e.abs(),
            psi0: 0.0,
        },
    )?;
    let mut notes = vec![];
    if terms.cubic != 0.0 {
        notes.push("the cubic roll damping d3 is left out (the parametric engine takes linear and quadratic damping)".into());
    }
    if ship.has_liquids() {
        notes.push("the tanks' liquids are frozen as in calm water: their free surfaces stay level and do not see the wave".into());
    }
    if let Ok(t) = ctx.truncated.lock() {
        for &(_, _, from) in t.iter() {
            notes.push(format!(
                "the GZ surface stops at the last heel below {from} deg: from there the hull does not balance at some crest position"
            ));
        }
    }
    let deg = |s: f64| s.to_degrees();
    let t_phi = TAU / omega0;
    Ok(ShipParametricBasin {
        request: basin.clone(),
        wavelength_m: wavelength,
        height_m: height,
        steepness: height / wavelength,
        heading_deg: beta,
        speed_kn: basin.speed_kn,
        speed_ms,
        wave_period_s: TAU / e.omega_wave,
        omega_e_rad_s: e.omega_e,
        encounter_period_s: te,
        gm_mean_m: level.gm_mean_m,
        gm_min_m: gm_nodes.iter().copied().fold(f64::INFINITY, f64::min),
        gm_max_m: gm_nodes.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        gm_passage_m: gm_nodes.to_vec(),
        phi_v_deg: deg(phi_v),
        omega0_rad_s: omega0,
        natural_period_s: t_phi,
        calm_natural_period_s: terms.t_phi,
        omega_e_ratio: model.omega_e,
        te_over_t_phi: te / t_phi,
        zeta: 0.5 * level.two_zeta,
        upright_unstable: f.is_unstable(),
        max_modulus: f.max_modulus,
        crest_phase_deg: basin.crest_phase_deg,
        roll_deg: (0..window.nx)
            .map(|i| deg(window.centre(i, 0)[0] * phi_v))
            .collect(),
        roll_rate_deg_s: (0..window.nv)
            .map(|j| deg(window.centre(0, j)[1] * rate_scale))
            .collect(),
        roll_window_deg: [deg(x.0 * phi_v), deg(x.1 * phi_v)],
        roll_rate_window_deg_s: [deg(v.0 * rate_scale), deg(v.1 * rate_scale)],
        safe_fraction: b.basin.safe_fraction(),
        upright_fraction: b.upright_fraction(),
        basin: b,
        model: mean_model,
        notes,
    })
}
