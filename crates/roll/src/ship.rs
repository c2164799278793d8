//! Conversions between ship particulars and the scaled roll model.
//!
//! The dimensional linear-damping roll equation in regular beam waves is
//!
//! ```text
//! I·φ̈ + b·φ̇ + W·GM·r(φ) = I·ω²·α0·cos ωt
//! ```
//!
//! with I the roll moment of inertia including added inertia (kg·m²), b the
//! linear damping coefficient (N·m·s/rad), W = Δ·g the displacement weight
//! (N), GM the metacentric height (m), r(φ) = GZ(φ)/GM (r'(0) = 1), and the
//! wave excitation of a small ship, I·ω²·α0, α0 = A·k the maximum wave slope
//! (rad; A wave amplitude in m, k = ω²/g wave number in 1/m).
//!
//! Put φ = φ_v·x and τ = ω0·t, so d/dt = ω0·d/dτ, and divide by
//! I·ω0²·φ_v = W·GM·φ_v:
//!
//! ```text
//! ω0 = √(W·GM / I)                        (rad/s)
//! ẍ + (b·ω0/(W·GM))·ẋ + R(x) = (ω²/ω0²)·(α0/φ_v)·cos Ωτ
//! 2ζ = b·ω0/(W·GM) = b / √(W·GM·I)         (dimensionless)
//! Ω  = ω/ω0,  F = A·k·Ω²/φ_v              (dimensionless)
//! ```
//!
//! with R(x) = r(φ_v·x)/φ_v.

use crate::error::{Result, positive};

/// The particulars needed to scale the roll equation (SI units).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShipParticulars {
    /// Displacement weight W = Δ·g (N).
    pub weight: f64,
    /// Metacentric height GM (m).
    pub gm: f64,
    /// Roll moment of inertia I including added inertia (kg·m²).
    pub inertia: f64,
    /// Linear roll damping coefficient b (N·m·s/rad).
    pub damping: f64,
    /// Angle of vanishing stability φ_v (rad).
    pub phi_v: f64,
}

impl ShipParticulars {
    /// Checked particulars: W, GM, I, φ_v > 0 and b ≥ 0.
    pub fn new(weight: f64, gm: f64, inertia: f64, damping: f64, phi_v: f64) -> Result<Self> {
        positive("displacement weight W (N)", weight)?;
        positive("GM (m)", gm)?;
        positive("roll inertia I (kg m^2)", inertia)?;
        crate::error::non_negative("damping b (N m s/rad)", damping)?;
        positive("phi_v (rad)", phi_v)?;
        Ok(Self {
            weight,
            gm,
            inertia,
            damping,
            phi_v,
        })
    }

    /// The natural roll frequency ω0 = √(W·GM/I) (rad/s).
    pub fn omega0(&self) -> f64 {
        omega0(self.weight, self.gm, self.inertia)
    }

    /// The natural roll period 2π/ω0 (s).
    pub fn natural_period(&self) -> f64 {
        std::f64::consts::TAU / self.omega0()
    }

    /// The scaled linear damping 2ζ = b/√(W·GM·I).
    pub fn two_zeta(&self) -> f64 {
        two_zeta(self.damping, self.weight, self.gm, self.inertia)
    }

    /// The damping coefficient b (N·m·s/rad) giving a scaled 2ζ.
    pub fn damping_for(&self, two_zeta: f64) -> f64 {
        two_zeta * (self.weight * self.gm * self.inertia).sqrt()
    }

    /// The frequency ratio Ω = ω/ω0 for a wave frequency ω (rad/s).
    pub fn omega_ratio(&self, omega_wave: f64) -> f64 {
        omega_wave / self.omega0()
    }

    /// The scaled forcing F = A·k·Ω²/φ_v for the wave slope A·k (rad) at
    /// the wave frequency ω (rad/s).
    pub fn forcing(&self, wave_slope: f64, omega_wave: f64) -> f64 {
        forcing(wave_slope, self.omega_ratio(omega_wave), self.phi_v)
    }

    /// The wave slope A·k (rad) that gives scaled forcing F at ratio Ω.
    pub fn wave_slope_for(&self, f: f64, omega_ratio: f64) -> f64 {
        wave_slope(f, omega_ratio, self.phi_v)
    }

    /// Scaled time τ = ω0·t for t in seconds.
    pub fn tau(&self, t_seconds: f64) -> f64 {
        self.omega0() * t_seconds
    }

    /// Time t = τ/ω0 in seconds.
    pub fn seconds(&self, tau: f64) -> f64 {
        tau / self.omega0()
    }

    /// Scaled roll x = φ/φ_v for φ in radians.
    pub fn x(&self, phi: f64) -> f64 {
        phi / self.phi_v
    }

    /// Roll angle φ = x·φ_v in radians.
    pub fn phi(&self, x: f64) -> f64 {
        x * self.phi_v
    }
}

/// ω0 = √(W·GM/I) (rad/s) from W (N), GM (m), I (kg·m²).
pub fn omega0(weight: f64, gm: f64, inertia: f64) -> f64 {
    (weight * gm / inertia).sqrt()
}

/// 2ζ = b/√(W·GM·I) from b (N·m·s/rad), W (N), GM (m), I (kg·m²).
pub fn two_zeta(damping: f64, weight: f64, gm: f64, inertia: f64) -> f64 {
    damping / (weight * gm * inertia).sqrt()
}

/// F = A·k·Ω²/φ_v from the wave slope A·k (rad), Ω and φ_v (rad).
pub fn forcing(wave_slope: f64, omega_ratio: f64, phi_v: f64) -> f64 {
    wave_slope * omega_ratio * omega_ratio / phi_v
}

/// The wave slope Ak = F·φ_v/Ω² (rad) of a scaled forcing F at Ω, φ_v in
/// radians: the inverse of [`forcing`], and the ordinate of the capsize
/// diagram in wave slope.
#[inline]
pub fn wave_slope(f: f64, omega_ratio: f64, phi_v: f64) -> f64 {
    f * phi_v / (omega_ratio * omega_ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_response_agrees_in_both_scalings() {
        // A frigate-like ship: Δ = 3000 t, GM = 1.2 m, k_xx = 5 m.
        let w = 3.0e6 * 9.81;
        let i = 3.0e6 * 25.0;
        let ship = ShipParticulars::new(w, 1.2, i, 2.0e6, 60f64.to_radians()).unwrap();
        let om = 0.9 * ship.omega0();
        let slope = 0.05;
        // Dimensional steady amplitude of I φ̈ + b φ̇ + W GM φ = I ω² α0 cos ωt.
        let m0 = i * om * om * slope;
        let phi_amp = m0 / ((w * 1.2 - i * om * om).powi(2) + (ship.damping * om).powi(2)).sqrt();
        // Scaled: x = F / √((1 − Ω²)² + (2ζΩ)²).
        let (f, o, tz) = (
            ship.forcing(slope, om),
            ship.omega_ratio(om),
            ship.two_zeta(),
        );
        let x_amp = f / ((1.0 - o * o).powi(2) + (tz * o).powi(2)).sqrt();
        assert!((ship.phi(x_amp) - phi_amp).abs() < 1e-12 * phi_amp.max(1.0));
        assert!((ship.damping_for(tz) - ship.damping).abs() < 1e-6);
        assert!((ship.wave_slope_for(f, o) - slope).abs() < 1e-15);
        assert!((ship.seconds(ship.tau(7.0)) - 7.0).abs() < 1e-12);
        assert!(ShipParticulars::new(-1.0, 1.0, 1.0, 0.0, 1.0).is_err());
        assert!(ShipParticulars::new(1.0, 1.0, 1.0, f64::NAN, 1.0).is_err());
    }
}
