//! From the scaled capsize diagram (Ω, F) to regular beam waves in metres
//! and seconds.
//!
//! With ω0 the natural roll frequency and φ_v the angle of vanishing
//! stability (rad):
//!
//! ```text
//! ω = Ω·ω0,   T_w = 2π/ω                     wave frequency and period
//! k = ω²/g,   λ = 2π/k = g·T_w²/(2π)          deep-water dispersion
//! Ak = F·φ_v/Ω²                               the model's effective wave slope
//! A = Ak/(r·k),   H = 2A                      wave amplitude and height
//! H/λ = Ak/(π·r)                              steepness
//! ```
//!
//! The excitation is the small-ship (Froude–Krylov, long-wave) moment
//! I·ω²·r·A·k·cos ωt: the ship follows the wave slope, reduced by the
//! effective-slope coefficient r (r = 1 by default, the assumption of [SCT];
//! r < 1 for a ship whose beam is not small against λ). Waves break at
//! H/λ = 1/7, that is at F_b(Ω) = (π·r/7)·Ω²/φ_v.
//!
//! A wave is *realisable* when it is not past breaking (H/λ ≤ 1/7) and its
//! period lies in [`WAVE_PERIOD_RANGE_S`], the ocean's wind waves and swell:
//! Munk's classification of ocean surface waves by period ("ordinary
//! gravity waves", 1–30 s, between the ultragravity waves below 1 s and the
//! infragravity waves from 30 s to 5 min; W. H. Munk, "Origin and
//! generation of waves", Proc. 1st Conf. on Coastal Engineering, Long
//! Beach, 1950; also the National Research Council's summary, "gravity
//! waves, 1 to 30 seconds", swell 10 to 30 s). A point of a diagram outside
//! it is mathematics, not a sea a ship meets.

use crate::error::{Result, positive};
use capsize_roll::ship::wave_slope;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Standard gravity g (m/s²).
pub const G: f64 = 9.80665;

/// The steepness H/λ at which regular waves break.
pub const BREAKING_STEEPNESS: f64 = 1.0 / 7.0;

/// The scales that turn (Ω, F) into a wave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaveScale {
    /// Natural roll frequency ω0 (rad/s).
    pub omega0: f64,
    /// Angle of vanishing stability φ_v (rad).
    pub phi_v: f64,
    /// Effective wave-slope coefficient r.
    pub r: f64,
}

/// The range of periods T_w (s) of ocean wind waves and swell (Munk 1950;
/// see the module's documentation).
pub const WAVE_PERIOD_RANGE_S: (f64, f64) = (1.0, 30.0);

/// Why a wave cannot occur.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Unrealisable {
    /// Past breaking: H/λ > 1/7.
    Breaking,
    /// The period lies outside [`WAVE_PERIOD_RANGE_S`].
    Period,
    /// Both.
    BreakingAndPeriod,
}

/// A regular beam wave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Wave {
    /// Frequency ratio Ω = ω/ω0.
    pub omega: f64,
    /// Scaled forcing F.
    pub f: f64,
    /// Effective wave slope Ak = F·φ_v/Ω² (rad).
    pub ak: f64,
    /// Wave period T_w (s).
    pub t_w_s: f64,
    /// Wave length λ (m).
    pub lambda_m: f64,
    /// Wave height H (m).
    pub h_m: f64,
    /// Steepness H/λ.
    pub steepness: f64,
    /// Whether the sea can hold this wave: H/λ ≤ 1/7 and T_w within
    /// [`WAVE_PERIOD_RANGE_S`].
    pub realisable: bool,
    /// Why not, when it is not.
    pub unrealisable_reason: Option<Unrealisable>,
}

impl Wave {
    /// Why the wave cannot occur, in words (`None` if it can).
    pub fn unrealisable_words(&self) -> Option<String> {
        let (lo, hi) = WAVE_PERIOD_RANGE_S;
        let breaking = format!(
            "past breaking (H/λ = {:.3} > 1/7 = {:.3})",
            self.steepness, BREAKING_STEEPNESS
        );
        let period = format!(
            "T_w = {:.1} s outside the {lo}–{hi} s of ocean wind waves and swell",
            self.t_w_s
        );
        self.unrealisable_reason.map(|r| match r {
            Unrealisable::Breaking => breaking,
            Unrealisable::Period => period,
            Unrealisable::BreakingAndPeriod => format!("{breaking}; {period}"),
        })
    }
}

/// Why a wave of steepness H/λ and period T_w (s) cannot occur, or `None`.
pub fn unrealisable(steepness: f64, t_w_s: f64) -> Option<Unrealisable> {
    let (lo, hi) = WAVE_PERIOD_RANGE_S;
    // NaN is neither breaking nor in range: it is refused as a period.
    let breaking = steepness > BREAKING_STEEPNESS;
    let period = !(lo..=hi).contains(&t_w_s);
    match (breaking, period) {
        (false, false) => None,
        (true, false) => Some(Unrealisable::Breaking),
        (false, true) => Some(Unrealisable::Period),
        (true, true) => Some(Unrealisable::BreakingAndPeriod),
    }
}

impl WaveScale {
    /// Checked scales: ω0, φ_v, r > 0.
    pub fn new(omega0: f64, phi_v: f64, r: f64) -> Result<Self> {
        positive("natural roll frequency omega0 (rad/s)", omega0)?;
        positive("phi_v (rad)", phi_v)?;
        positive("effective wave slope coefficient r", r)?;
        Ok(Self { omega0, phi_v, r })
    }

    /// The natural roll period T_φ = 2π/ω0 (s).
    pub fn natural_period_s(&self) -> f64 {
        TAU / self.omega0
    }

    /// The wave of forcing F at Ω.
    pub fn wave(&self, omega: f64, f: f64) -> Wave {
        let w = omega * self.omega0;
        let k = w * w / G;
        let ak = wave_slope(f, omega, self.phi_v);
        let h = 2.0 * ak / (self.r * k);
        let (t_w_s, steepness) = (TAU / w, ak / (PI * self.r));
        let reason = unrealisable(steepness, t_w_s);
        Wave {
            omega,
            f,
            ak,
            t_w_s,
            lambda_m: TAU / k,
            h_m: h,
            steepness,
            realisable: reason.is_none(),
            unrealisable_reason: reason,
        }
    }

    /// The wave of effective slope Ak (rad) at Ω: F = Ak·Ω²/φ_v.
    pub fn wave_of_slope(&self, omega: f64, ak: f64) -> Wave {
        self.wave(omega, capsize_roll::ship::forcing(ak, omega, self.phi_v))
    }

    /// The frequency ratio Ω of a wave period T_w (s).
    pub fn omega_of_period(&self, t_w_s: f64) -> f64 {
        TAU / (t_w_s * self.omega0)
    }

    /// The forcing F_b(Ω) at which the wave breaks (H/λ = 1/7).
    pub fn breaking_f(&self, omega: f64) -> f64 {
        BREAKING_STEEPNESS * PI * self.r * omega * omega / self.phi_v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deep_water_wave_from_first_principles() {
        let s = WaveScale::new(0.6, 1.0, 1.0).unwrap();
        let w = s.wave(1.0, 0.05);
        // T_w = 2π/0.6; λ = g T²/2π; H/λ = Ak/π; the breaking wave is at 1/7.
        let t = TAU / 0.6;
        assert!((w.t_w_s - t).abs() < 1e-12);
        assert!((w.lambda_m - G * t * t / TAU).abs() < 1e-9);
        assert!((w.h_m / w.lambda_m - 0.05 / PI).abs() < 1e-15);
        let b = s.wave(0.8, s.breaking_f(0.8));
        assert!((b.steepness - 1.0 / 7.0).abs() < 1e-15);
        assert!((s.omega_of_period(w.t_w_s) - 1.0).abs() < 1e-15);
        let v = s.wave_of_slope(0.8, 0.05);
        assert!((v.ak - 0.05).abs() < 1e-15 && (v.steepness - 0.05 / PI).abs() < 1e-15);
        assert!(WaveScale::new(0.6, 1.0, 0.0).is_err());
    }
}
