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
//!
//! The roll damping may be given in any of the usual forms ([`RollDamping`]);
//! [`ShipParticulars::damping_model`] turns each into the scaled
//! D(ẋ) = 2ζ·ẋ + d2·|ẋ|ẋ + d3·ẋ³ of [`crate::model::Damping`].

use crate::error::{Result, RollError, positive};
use crate::model::Damping;
use serde::{Deserialize, Serialize};

/// How a ship's roll damping is given.
///
/// Each form is converted to the scaled D(ẋ) by
/// [`ShipParticulars::damping_model`]; see there for the derivations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RollDamping {
    /// The scaled damping itself: D(ẋ) = 2ζ·ẋ + d2·|ẋ|ẋ + d3·ẋ³, with the
    /// linear damping ratio ζ and the scaled quadratic and cubic
    /// coefficients d2, d3 (default 0).
    Zeta {
        /// The linear damping ratio ζ (fraction of critical).
        zeta: f64,
        /// The scaled quadratic coefficient d2 of |ẋ|ẋ.
        #[serde(default)]
        d2: f64,
        /// The scaled cubic coefficient d3 of ẋ³.
        #[serde(default)]
        d3: f64,
    },
    /// Froude's extinction curve of a free-decay test,
    /// Δφ = a·φ_m + b·φ_m², in degrees.
    ///
    /// Δφ = φ_n − φ_(n+1) is the decrement per single (half) swing, between
    /// successive extreme angles on opposite sides, and φ_m = (φ_n + φ_(n+1))/2
    /// their mean; both in degrees, so a is dimensionless and b is per degree.
    Extinction {
        /// The linear coefficient a (per half swing).
        a: f64,
        /// The quadratic coefficient b (1/deg, per half swing).
        b_per_deg: f64,
    },
    /// The dimensional damping moment b1·φ̇ + b2·|φ̇|φ̇.
    Dimensional {
        /// The linear coefficient b1 (N·m·s/rad).
        b1: f64,
        /// The quadratic coefficient b2 (N·m·s²/rad²).
        b2: f64,
    },
}

/// Checks that damping coefficients are finite and ≥ 0 and not all zero.
fn check_damping(values: &[(&'static str, f64)]) -> Result<()> {
    for &(name, v) in values {
        if !v.is_finite() || v < 0.0 {
            return Err(RollError::InvalidParameter {
                name,
                reason: format!("roll damping must be finite and >= 0, got {v}"),
            });
        }
    }
    if values.iter().all(|&(_, v)| v == 0.0) {
        return Err(RollError::InvalidParameter {
            name: values[0].0,
            reason: "roll damping is zero: an undamped ship has no steady roll; give a damping > 0"
                .into(),
        });
    }
    Ok(())
}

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

    /// The damping ratio ζ = (2ζ)/2.
    pub fn zeta(&self) -> f64 {
        0.5 * self.two_zeta()
    }

    /// The scaled wave (Ω, F) of a regular beam wave of slope A·k (rad) at
    /// the frequency ω (rad/s): Ω = ω/ω0 and F = A·k·Ω²/φ_v; an error
    /// unless A·k is finite and ω finite and > 0.
    pub fn scaled_wave(&self, wave_slope: f64, omega_wave: f64) -> Result<(f64, f64)> {
        if !(wave_slope.is_finite() && omega_wave.is_finite() && omega_wave > 0.0) {
            return Err(RollError::InvalidParameter {
                name: "wave_slope/omega_wave",
                reason: format!(
                    "must be finite, omega_wave > 0; got {wave_slope} rad at {omega_wave} rad/s"
                ),
            });
        }
        Ok((
            self.omega_ratio(omega_wave),
            self.forcing(wave_slope, omega_wave),
        ))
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

    /// The scaled damping D(ẋ) of a roll damping given in any form (the
    /// particulars' own linear b is not used).
    ///
    /// **Dimensional** b1·φ̇ + b2·|φ̇|φ̇: put φ = φ_v·x, τ = ω0·t
    /// (φ̇ = φ_v·ω0·ẋ) and divide the equation by W·GM·φ_v = I·ω0²·φ_v:
    ///
    /// ```text
    /// 2ζ = b1·ω0/(W·GM) = b1/√(W·GM·I),   d2 = b2·φ_v·ω0²/(W·GM) = b2·φ_v/I,   d3 = 0.
    /// ```
    ///
    /// **Extinction** Δφ = a·φ_m + b·φ_m² (per half swing, degrees): by
    /// equal energy per swing. Over a half swing of
    /// I·φ̈ + b1·φ̇ + b2·|φ̇|φ̇ + W·GM·φ = 0 from φ_n to −φ_(n+1) the restoring
    /// energy falls by
    /// ½·W·GM·(φ_n² − φ_(n+1)²) = W·GM·φ_m·Δφ (exact). With small damping the
    /// swing is φ ≈ φ_m·cos ω0·t, 0 ≤ ω0·t ≤ π, and the damping dissipates
    /// ∫ b1·φ̇² dt = (π/2)·b1·ω0·φ_m² and ∫ b2·|φ̇|³ dt = (4/3)·b2·ω0²·φ_m³.
    /// Equating, in radians,
    ///
    /// ```text
    /// Δφ = (π·b1·ω0/(2·W·GM))·φ_m + (4·b2·ω0²/(3·W·GM))·φ_m²,
    /// ```
    ///
    /// and with the dimensional result: a = π·ζ and b_rad = 4·d2/(3·φ_v).
    /// The curve's b is per degree, b_rad = b·180/π, so
    ///
    /// ```text
    /// ζ = a/π,   d2 = (3/4)·b·φ_v[deg],   d3 = 0.
    /// ```
    ///
    /// The relative error of the swing approximation is O(ζ²) (for linear
    /// damping the exact decrement is 2·tanh(πζ/(2√(1 − ζ²)))·φ_m), and the
    /// curve assumes the linear restoring W·GM·φ of small heel. a ≥ π
    /// (ζ ≥ 1, no oscillation to measure) is rejected.
    ///
    /// **Zeta** is the scaled form itself.
    ///
    /// Every coefficient must be finite and ≥ 0, and not all zero.
    pub fn damping_model(&self, d: &RollDamping) -> Result<Damping> {
        match *d {
            RollDamping::Zeta { zeta, d2, d3 } => {
                check_damping(&[("zeta", zeta), ("d2", d2), ("d3", d3)])?;
                Ok(Damping::from_ratio(zeta, d2, d3))
            }
            RollDamping::Extinction { a, b_per_deg } => {
                check_damping(&[("extinction a", a), ("extinction b (1/deg)", b_per_deg)])?;
                if a >= std::f64::consts::PI {
                    return Err(RollError::InvalidParameter {
                        name: "extinction a",
                        reason: format!(
                            "a = {a} >= pi means zeta = a/pi >= 1: an overdamped roll has no swings"
                        ),
                    });
                }
                Ok(Damping {
                    linear: 2.0 * a / std::f64::consts::PI,
                    quadratic: 0.75 * b_per_deg * self.phi_v.to_degrees(),
                    cubic: 0.0,
                })
            }
            RollDamping::Dimensional { b1, b2 } => {
                check_damping(&[("b1 (N m s/rad)", b1), ("b2 (N m s^2/rad^2)", b2)])?;
                Ok(Damping {
                    linear: two_zeta(b1, self.weight, self.gm, self.inertia),
                    quadratic: b2 * self.phi_v / self.inertia,
                    cubic: 0.0,
                })
            }
        }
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

    use crate::events::{Direction, Event};
    use crate::model::{Model, Polynomial, Restoring};
    use crate::solve::{SolveOptions, solve};

    /// A frigate-like ship, φ_v = 60°.
    fn frigate() -> ShipParticulars {
        let w = 3.0e6 * 9.81;
        ShipParticulars::new(w, 1.2, 3.0e6 * 30.0, 0.0, 60f64.to_radians()).unwrap()
    }

    /// The free decay of ẍ + D(ẋ) + x = 0 from rest at x0: the successive
    /// extreme |x| (at the zeros of ẋ), integrated to rtol 1e-12.
    fn decay_peaks(damping: Damping, x0: f64, tau_end: f64) -> Vec<f64> {
        let m = Model::unforced(
            Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0]).unwrap()),
            damping,
        )
        .unwrap();
        let opts = SolveOptions {
            tol: crate::integrate::Tolerances::new(1e-12, 1e-14).unwrap(),
            events: vec![Event::crossing(1, 0.0, Direction::Either).unwrap()],
            ..SolveOptions::default()
        };
        let sol = solve(&m, 0.0, [x0, 0.0], tau_end, &opts).unwrap();
        let mut peaks = vec![x0];
        peaks.extend(sol.events.iter().map(|e| e.y[0].abs()));
        peaks
    }

    /// The least-squares (a, b) of Δ = a·m + b·m² over the swings (degrees).
    fn fit_extinction(peaks_deg: &[f64]) -> (f64, f64) {
        let (mut s11, mut s12, mut s22, mut r1, mut r2) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for w in peaks_deg.windows(2) {
            let (m, d) = (0.5 * (w[0] + w[1]), w[0] - w[1]);
            s11 += m * m;
            s12 += m * m * m;
            s22 += m * m * m * m;
            r1 += m * d;
            r2 += m * m * d;
        }
        let det = s11 * s22 - s12 * s12;
        ((r1 * s22 - r2 * s12) / det, (s11 * r2 - s12 * r1) / det)
    }

    #[test]
    fn extinction_curve_is_recovered_from_a_simulated_decay() {
        // Δφ = a·φ_m + b·φ_m² per half swing, from 20° down to ~4°: convert,
        // simulate the scaled decay, measure the decrements and fit a, b
        // back. The swing approximation errs by O(damping²): halving both
        // coefficients must divide the error by about 4.
        let ship = frigate();
        let phi_v_deg = ship.phi_v.to_degrees();
        let mut errs = Vec::new();
        for s in [1.0, 0.5, 0.25] {
            let (a, b) = (0.08 * s, 0.004 * s);
            let d = ship
                .damping_model(&RollDamping::Extinction { a, b_per_deg: b })
                .unwrap();
            assert_eq!(d.cubic, 0.0);
            // Enough swings to fall from 20° to about 4°.
            let swings = (20.0 / s).ceil();
            let peaks = decay_peaks(d, 20.0 / phi_v_deg, swings * std::f64::consts::PI + 1.0);
            let deg: Vec<f64> = peaks.iter().map(|p| p * phi_v_deg).collect();
            assert!(deg.len() > 15 && *deg.last().unwrap() < 8.0, "{deg:?}");
            let (af, bf) = fit_extinction(&deg);
            let e = ((af - a) / a).abs().max(((bf - b) / b).abs());
            errs.push(e);
        }
        assert!(errs[0] < 2e-2, "{errs:?}");
        assert!(
            errs[1] < errs[0] / 3.0 && errs[2] < errs[1] / 3.0,
            "{errs:?}"
        );
        assert!(errs[2] < 2e-3, "{errs:?}");
    }

    #[test]
    fn linear_extinction_matches_the_exact_decrement() {
        // Linear damping decays exactly as e^(−ζτ): per half swing the peaks
        // fall by r = exp(−πζ/√(1 − ζ²)), so Δ/φ_m = 2(1 − r)/(1 + r). The
        // conversion's a = πζ agrees with it to O(ζ²).
        let ship = frigate();
        for a in [0.2, 0.1, 0.05, 0.025] {
            let d = ship
                .damping_model(&RollDamping::Extinction { a, b_per_deg: 0.0 })
                .unwrap();
            let peaks = decay_peaks(d, 0.3, 12.0 * std::f64::consts::PI + 1.0);
            let zeta = d.linear / 2.0;
            let r = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
            for w in peaks.windows(2) {
                let measured = 2.0 * (w[0] - w[1]) / (w[0] + w[1]);
                assert!((measured - 2.0 * (1.0 - r) / (1.0 + r)).abs() < 1e-9);
                // |a − Δ/φ_m| ≤ a·ζ²·(π²/12 − 1/2) + O(ζ⁴) ≈ 0.33·a·ζ².
                assert!(
                    (measured - a).abs() < 0.4 * a * zeta * zeta,
                    "a={a} {measured}"
                );
            }
        }
    }

    /// The dimensional roll I·φ̈ + b1·φ̇ + b2·|φ̇|φ̇ + W·GM·φ = 0 in SI units.
    struct Dimensional {
        ship: ShipParticulars,
        b1: f64,
        b2: f64,
    }

    impl crate::integrate::System<2> for Dimensional {
        fn rhs(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
            let s = &self.ship;
            let [phi, dphi] = *y;
            let moment = self.b1 * dphi + self.b2 * dphi.abs() * dphi + s.weight * s.gm * phi;
            [dphi, -moment / s.inertia]
        }
    }

    #[test]
    fn dimensional_damping_scales_to_the_same_decay() {
        // The dimensional equation, integrated in seconds and radians, and
        // the scaled one with the converted D(ẋ), mapped back by
        // φ = φ_v·x(ω0·t), agree along a 60 s decay from 15°.
        let ship = frigate();
        let b1 = 0.06 * (ship.weight * ship.gm * ship.inertia).sqrt();
        let b2 = 0.3 * ship.inertia / ship.phi_v;
        let d = ship
            .damping_model(&RollDamping::Dimensional { b1, b2 })
            .unwrap();
        assert!((d.linear - 0.06).abs() < 1e-15 && (d.quadratic - 0.3).abs() < 1e-15);
        let tol = crate::integrate::Tolerances::new(1e-12, 1e-14).unwrap();
        let dt = 0.5;
        let dim = solve(
            &Dimensional { ship, b1, b2 },
            0.0,
            [15f64.to_radians(), 0.0],
            60.0,
            &SolveOptions {
                tol,
                sampling: crate::solve::Sampling::Exact { dt },
                ..SolveOptions::default()
            },
        )
        .unwrap();
        let m = Model::unforced(
            Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0]).unwrap()),
            d,
        )
        .unwrap();
        let w0 = ship.omega0();
        let scaled = solve(
            &m,
            0.0,
            [ship.x(15f64.to_radians()), 0.0],
            ship.tau(60.0),
            &SolveOptions {
                tol,
                sampling: crate::solve::Sampling::Exact { dt: w0 * dt },
                ..SolveOptions::default()
            },
        )
        .unwrap();
        assert_eq!(dim.y.len(), scaled.y.len());
        assert!(dim.y.len() > 100);
        let phi0 = 15f64.to_radians();
        let mut decayed = false;
        for (yd, ys) in dim.y.iter().zip(&scaled.y) {
            assert!((yd[0] - ship.phi(ys[0])).abs() < 1e-8 * phi0);
            assert!((yd[1] - ship.phi(ys[1]) * w0).abs() < 1e-8 * phi0 * w0);
            decayed |= yd[0].abs() > 0.0 && yd[0].abs() < 0.5 * phi0;
        }
        assert!(decayed);
    }

    #[test]
    fn a_scaled_wave_inverts_to_its_slope_and_bad_waves_are_errors() {
        // W = 1e7 N, GM = 1 m, I = 1e7 kg·m²: ω0 = 1 rad/s; φ_v = 1 rad.
        let s = ShipParticulars::new(1e7, 1.0, 1e7, 2e6, 1.0).unwrap();
        let (omega, f) = s.scaled_wave(0.05, 0.5).unwrap();
        assert!((omega - 0.5 / s.omega0()).abs() < 1e-15);
        // Back to the wave slope by the inverse map.
        assert!((s.wave_slope_for(f, omega) - 0.05).abs() < 1e-15);
        assert!((s.zeta() * 2.0 - s.two_zeta()).abs() < 1e-15);
        for (a, w) in [
            (f64::NAN, 0.5),
            (0.05, 0.0),
            (0.05, -1.0),
            (f64::INFINITY, 0.5),
            (0.05, f64::NAN),
        ] {
            assert!(s.scaled_wave(a, w).is_err(), "{a} {w}");
        }
    }

    #[test]
    fn roll_damping_forms_and_bad_inputs() {
        let ship = frigate();
        let z: RollDamping = serde_json::from_str(r#"{"kind":"zeta","zeta":0.05}"#).unwrap();
        assert_eq!(ship.damping_model(&z).unwrap(), Damping::linear_ratio(0.05));
        let e = RollDamping::Extinction {
            a: 0.1,
            b_per_deg: 0.01,
        };
        let json = serde_json::to_string(&e).unwrap();
        assert_eq!(json, r#"{"kind":"extinction","a":0.1,"b_per_deg":0.01}"#);
        assert_eq!(serde_json::from_str::<RollDamping>(&json).unwrap(), e);
        assert!(
            serde_json::from_str::<RollDamping>(r#"{"kind":"zeta","zeta":0.1,"z":1}"#).is_err()
        );
        assert!(serde_json::from_str::<RollDamping>(r#"{"kind":"dimensional","b1":1.0}"#).is_err());
        for bad in [
            RollDamping::Zeta {
                zeta: -0.1,
                d2: 0.0,
                d3: 0.0,
            },
            RollDamping::Zeta {
                zeta: 0.0,
                d2: 0.0,
                d3: 0.0,
            },
            RollDamping::Zeta {
                zeta: 0.05,
                d2: f64::NAN,
                d3: 0.0,
            },
            RollDamping::Extinction {
                a: 0.0,
                b_per_deg: 0.0,
            },
            RollDamping::Extinction {
                a: 0.1,
                b_per_deg: -1e-3,
            },
            RollDamping::Extinction {
                a: 3.5,
                b_per_deg: 0.0,
            },
            RollDamping::Dimensional {
                b1: f64::INFINITY,
                b2: 0.0,
            },
            RollDamping::Dimensional { b1: 0.0, b2: 0.0 },
        ] {
            let err = ship.damping_model(&bad).unwrap_err();
            assert!(matches!(err, RollError::InvalidParameter { .. }), "{bad:?}");
            assert!(!err.to_string().is_empty());
        }
        // Pure quadratic damping is allowed.
        let d = ship
            .damping_model(&RollDamping::Extinction {
                a: 0.0,
                b_per_deg: 0.01,
            })
            .unwrap();
        assert!(d.linear == 0.0 && (d.quadratic - 0.75 * 0.01 * 60.0).abs() < 1e-12);
    }
}
