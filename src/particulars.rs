//! The ship's main particulars at a condition's upright equilibrium (heel
//! 0, trim balanced): L, B, D, d, ∇, Δ, A_W, C_B, C_M, KG, GM, OG = d − KG,
//! the service speed and Froude number, and the natural roll period T_φ.
//! The second-generation criteria ([`crate::sgisc`]) and the ship file's
//! simplified Ikeda damping ([`crate::ship_file::IkedaEstimate`]) use them.

use crate::error::{CapsizeError, Result};
use crate::ship::Ship;
use crate::spec::sgisc::{BilgeKeels, SgiscSection};
use crate::spec::waves::KNOT_MS as KNOT_M_S;
use capsize_hydro::G;
use serde::Serialize;

/// The ship's particulars the criteria use, at the condition's upright
/// equilibrium (heel 0, trim balanced).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Particulars {
    /// L (m): `[sgisc] length_m`, else the waterline length.
    pub length_m: f64,
    /// B (m): the waterline breadth.
    pub breadth_m: f64,
    /// D (m): the moulded depth, the hull's height from keel to its top.
    pub depth_m: f64,
    /// d (m): the draught at midships, normal to the waterplane.
    pub draught_m: f64,
    /// d_full (m): `[sgisc] draught_full_m`, else d.
    pub draught_full_m: f64,
    /// The trim of the upright waterplane (deg, positive by the bow).
    pub trim_deg: f64,
    /// ∇ (m³).
    pub volume_m3: f64,
    /// Δ (t).
    pub displacement_t: f64,
    /// A_W: the waterplane area (m²).
    pub waterplane_area_m2: f64,
    /// C_B.
    pub c_b: f64,
    /// C_M.
    pub c_m: f64,
    /// KG (m), solid.
    pub kg_m: f64,
    /// GM (m) upright, corrected for free surfaces.
    pub gm_m: f64,
    /// OG = d − KG (m), Ikeda's sign (positive when G is below the
    /// waterline).
    pub og_m: f64,
    /// The service speed V_S (m/s), if given.
    pub service_speed_m_s: Option<f64>,
    /// The Froude number V_S/√(gL), if the speed is given.
    pub froude_number: Option<f64>,
    /// The natural roll period T_φ = 2π·√(I/(Δ·g·GM)) (s) at the upright
    /// GM, when the ship has roll particulars and GM > 0.
    pub roll_period_s: Option<f64>,
}

impl Particulars {
    /// The inputs of the simplified Ikeda damping ([`capsize_roll::ikeda`])
    /// of this ship with `keels`, at roll amplitude φ_a (deg) and frequency
    /// ω (rad/s), in water of density ρ (t/m³): L, B, d, C_B, C_M and OG
    /// from these particulars.
    pub fn ikeda_inputs(
        &self,
        keels: Option<&BilgeKeels>,
        roll_amplitude_deg: f64,
        omega_rad_s: f64,
        rho: f64,
    ) -> capsize_roll::ikeda::IkedaInputs {
        capsize_roll::ikeda::IkedaInputs {
            length_m: self.length_m,
            breadth_m: self.breadth_m,
            draught_m: self.draught_m,
            cb: self.c_b,
            cm: self.c_m,
            og_m: self.og_m,
            bilge_keel_length_m: keels.map_or(0.0, |k| k.length_m),
            bilge_keel_breadth_m: keels.map_or(0.0, |k| k.breadth_m),
            roll_amplitude_deg,
            omega_rad_s,
            rho,
        }
    }
}

/// The particulars of `ship` at its upright equilibrium.
pub fn particulars(ship: &Ship, inputs: &SgiscSection) -> Result<Particulars> {
    let hull = ship.hull();
    let load = ship.hydro_loading()?;
    let up = hull.upright(&load, ship.rho)?;
    let n = capsize_hydro::math::Vec3::from(up.normal);
    let plane =
        capsize_hydro::Waterplane::new(n, capsize_hydro::math::Vec3::from(up.cof_m).dot(&n))?;
    let sub = hull.submerged(&plane);
    let form = hull.form_coefficients(&sub)?;
    let (lo, hi) = hull.bounds();
    let gm_m = up.gmt_m.ok_or(CapsizeError::InvalidParameter {
        name: "loading",
        reason: "no centre of gravity".into(),
    })?;
    let length_m = inputs.length_m.unwrap_or(sub.length_wl);
    let draught_m = form.depth_m;
    let kg_m = ship.loading.kg_m;
    let service_speed_m_s = inputs.service_speed_kn.map(|v| v * KNOT_M_S);
    // T_φ = 2π·√(I/(Δ·g·GM)) at the upright GM (a listed ship included);
    // none without roll particulars or with GM ≤ 0.
    let displacement_t = sub.volume * ship.rho;
    let roll_period_s = match &ship.roll {
        Some(r) if gm_m > 0.0 => {
            let i = r.inertia.inertia_kg_m2(displacement_t, gm_m)?;
            Some(std::f64::consts::TAU * (i / (displacement_t * 1e3 * G * gm_m)).sqrt())
        }
        _ => None,
    };
    Ok(Particulars {
        length_m,
        breadth_m: sub.breadth_wl,
        depth_m: hi.z - lo.z,
        draught_m,
        draught_full_m: inputs.draught_full_m.unwrap_or(draught_m),
        trim_deg: up.trim_deg,
        volume_m3: sub.volume,
        displacement_t,
        waterplane_area_m2: sub.area,
        c_b: form.c_b,
        c_m: form.c_m,
        kg_m,
        gm_m,
        og_m: draught_m - kg_m,
        service_speed_m_s,
        froude_number: service_speed_m_s.map(|v| v / (G * length_m).sqrt()),
        roll_period_s,
    })
}
