//! θ1 of the weather criterion (2008 IS Code, Part A 2.3) from this
//! project's own roll simulation: the ship rolling in the Code's wave.
//!
//! The Code's θ1 = 109·k·X1·X2·√(r·s) is an empirical fit to the roll of
//! conventional ships. MSC.1/Circ.1200 (4.1.1) defines it as
//! θ1 = 0.7·θ1r, with θ1r the "regular waves roll-back angle": the
//! steady-state resonant roll amplitude in regular beam waves of steepness
//! s, the factor 0.7 standing for the irregular sea. This module measures
//! θ1r by simulation in place of a model test:
//!
//! - the wave: regular, beam-on, its period equal to the ship's natural
//!   roll period T_φ = 2π/ω0 (Ω = ω/ω0 = 1), steepness s = H/λ; its maximum
//!   slope is A·k = π·s, and the effective slope acting on the ship is
//!   r·π·s (rad) with the Code's r = 0.73 + 0.6·OG/d;
//! - the ship: the scaled roll equation of [`Ship::model`],
//!   ẍ + D(ẋ) + R(x) = F·cos τ with F = r·π·s/φ_v (Ω = 1), R from the
//!   ship's GZ curve and D from its [roll] damping;
//! - the measurement: from rest at the upright, the stroboscopic map
//!   (one sample per wave period) is iterated until it repeats with a
//!   period n (1 for a plain resonance) within the convergence tolerance;
//!   the transient is then over, and one more n wave periods are sampled
//!   densely: θ1r = max |φ| over them (the extrema refined by a parabola
//!   through the samples around each), in degrees. A run that reaches a
//!   hilltop of the restoring curve (capsize) is reported as capsize, with
//!   no amplitude. Circ.1200 takes θ1r at the steady state; a capsize in the
//!   transient from rest is reported as capsize all the same.
//!
//! For a linear restoring and linear damping 2ζ, the steady amplitude at
//! Ω = 1 is exactly x = F/(2ζ), i.e. φ = r·π·s/(2ζ) (rad): the tests hold
//! the simulation to it.

use crate::error::{CapsizeError, Result};
use crate::restoring::ShipRestoring;
use crate::ship::Ship;
use crate::waves::WaveScale;
use capsize_hydro::weather::s_code;
use capsize_roll::Model;
use capsize_roll::integrate::{StepperOptions, Tolerances};
use capsize_roll::poincare::{Outcome, PoincareOptions, iterate};
use capsize_roll::solve::{Capsize, Sampling, SimulateOptions, simulate};
use serde::{Deserialize, Serialize};

/// The factor of MSC.1/Circ.1200 4.1.1 between the regular-wave roll-back
/// angle and θ1: θ1 = 0.7·θ1r.
pub const IRREGULAR_SEA_FACTOR: f64 = 0.7;

/// Options of the roll simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollSimulationOptions {
    /// The most wave periods simulated before giving up (no steady state).
    pub max_periods: usize,
    /// Two stroboscopic samples (x, ẋ) closer than this in the max norm
    /// (scaled units) count as the same: the end of the transient.
    pub convergence: f64,
    /// Dense samples per wave period for the amplitude.
    pub samples_per_period: usize,
    /// Integration tolerances.
    pub tol: Tolerances,
}

impl Default for RollSimulationOptions {
    fn default() -> Self {
        Self {
            max_periods: 5000,
            convergence: 1e-9,
            samples_per_period: 1024,
            tol: Tolerances {
                rtol: 1e-10,
                atol: 1e-12,
            },
        }
    }
}

impl RollSimulationOptions {
    fn check(&self) -> Result<()> {
        if self.max_periods == 0 || self.max_periods > 10_000_000 {
            return Err(CapsizeError::InvalidParameter {
                name: "max_periods",
                reason: format!("must be in 1..=1e7, got {}", self.max_periods),
            });
        }
        if !(8..=1_000_000).contains(&self.samples_per_period) {
            return Err(CapsizeError::InvalidParameter {
                name: "samples_per_period",
                reason: format!("must be in 8..=1e6, got {}", self.samples_per_period),
            });
        }
        crate::error::positive("convergence tolerance", self.convergence)?;
        self.tol.validate()?;
        Ok(())
    }
}

/// How a simulated roll ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RollOutcome {
    /// A steady periodic roll.
    Steady {
        /// Its period in wave periods (1 for a plain resonance).
        period: usize,
        /// Wave periods of transient before the stroboscopic map repeats.
        transient_periods: usize,
        /// max |x| over the steady roll (scaled by φ_v).
        amplitude_x: f64,
        /// (max x − min x)/2.
        half_range_x: f64,
        /// (max x + min x)/2.
        mean_x: f64,
    },
    /// Capsize: the roll reached a hilltop of the restoring curve.
    Capsized {
        /// The wave period (1-based) in which it happened.
        period: usize,
        /// The scaled time τ = ω0·t.
        tau: f64,
    },
    /// No steady state within the periods allowed (a long transient, a
    /// high period or chaos).
    NotConverged {
        /// The wave periods simulated.
        periods: usize,
    },
}

/// The steady roll of a scaled model from rest at τ = 0 (see the module
/// docs for what is measured).
pub fn steady_roll(model: &Model, opts: &RollSimulationOptions) -> Result<RollOutcome> {
    opts.check()?;
    let po = PoincareOptions {
        tol: opts.tol,
        stepper: StepperOptions::default(),
        capsize: Capsize::Default,
        max_iterations: opts.max_periods,
        max_period: 16,
        convergence: opts.convergence,
        refine: false,
    };
    let res = iterate(model, 0.0, [0.0, 0.0], &po)?;
    let (n, transient) = match res.outcome {
        Outcome::Periodic {
            period, transient, ..
        } => (period, transient),
        Outcome::Escaped { iteration, tau } => {
            return Ok(RollOutcome::Capsized {
                period: iteration.max(1),
                tau,
            });
        }
        Outcome::NotConverged => {
            return Ok(RollOutcome::NotConverged {
                periods: res.points.len().saturating_sub(1),
            });
        }
    };
    let t = res.period_t;
    let start_k = res.points.len() - 1;
    let tau0 = start_k as f64 * t;
    let y0 = res.points[start_k];
    let m = n * opts.samples_per_period;
    let sim = SimulateOptions {
        tol: opts.tol,
        stepper: StepperOptions::default(),
        sampling: Sampling::Interpolated {
            dt: t / opts.samples_per_period as f64,
        },
        capsize: Capsize::Off,
        zero_crossings: false,
        thresholds: Vec::new(),
    };
    let sol = simulate(model, tau0, y0, tau0 + n as f64 * t, &sim)?;
    // One period of samples, cyclic (the last repeats the first).
    let xs: Vec<f64> = sol.y.iter().take(m).map(|y| y[0]).collect();
    if xs.len() < 3 {
        return Err(CapsizeError::InvalidParameter {
            name: "samples_per_period",
            reason: "too few samples of the steady roll".into(),
        });
    }
    let extremum = |sign: f64| {
        let len = xs.len();
        let i = (0..len)
            .max_by(|&a, &b| (sign * xs[a]).total_cmp(&(sign * xs[b])))
            .unwrap_or(0);
        let (ym, y, yp) = (xs[(i + len - 1) % len], xs[i], xs[(i + 1) % len]);
        let curv = ym - 2.0 * y + yp;
        if curv != 0.0 {
            y - (yp - ym) * (yp - ym) / (8.0 * curv)
        } else {
            y
        }
    };
    let (hi, lo) = (extremum(1.0), extremum(-1.0));
    Ok(RollOutcome::Steady {
        period: n,
        transient_periods: transient,
        amplitude_x: hi.abs().max(lo.abs()),
        half_range_x: 0.5 * (hi - lo),
        mean_x: 0.5 * (hi + lo),
    })
}

/// The frequency ratios ω/ω0 of the regular-wave roll tests of
/// MSC.1/Circ.1200 4.5.2.1 (the recommended minimum set around resonance).
pub const CIRC1200_OMEGAS: [f64; 7] = [0.8, 0.9, 0.95, 0.975, 1.0, 1.05, 1.2];

/// θ1 of a ship from its simulated roll in the Code's wave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulatedRoll {
    /// The frequency ratio Ω = ω/ω0 of the wave (1 for the Code's wave).
    pub omega: f64,
    /// The wave steepness s = H/λ.
    pub s: f64,
    /// The effective-slope coefficient r.
    pub r: f64,
    /// The effective wave slope r·π·s (rad).
    pub slope_rad: f64,
    /// The ship's natural roll period T_φ = 2π/ω0 (s), from its roll
    /// inertia: the wave period at Ω = 1.
    pub natural_period_s: f64,
    /// The wave period T_w = T_φ/Ω (s).
    pub wave_period_s: f64,
    /// The wave length λ = g·T_w²/(2π) (m).
    pub wave_length_m: f64,
    /// The wave height H = s·λ (m).
    pub wave_height_m: f64,
    /// φ_v (deg), the scale of x.
    pub phi_v_deg: f64,
    /// The scaled forcing F = r·π·s·Ω²/φ_v.
    pub forcing_f: f64,
    /// How the run ended.
    pub outcome: RollOutcome,
    /// Whether the ship capsized.
    pub capsized: bool,
    /// θ1r, the steady roll amplitude max |φ| (deg), when steady.
    pub amplitude_deg: Option<f64>,
    /// (max φ − min φ)/2 of the steady roll (deg).
    pub half_range_deg: Option<f64>,
    /// θ1 = 0.7·θ1r (deg) (MSC.1/Circ.1200 4.1.1), to set beside the
    /// Code's formula.
    pub theta1_deg: Option<f64>,
    /// The linear response amplitude r·π·s·Ω²/√((1 − Ω²)² + (2ζΩ)²) (deg)
    /// with the damping's linear part, r·π·s/(2ζ) at Ω = 1, for reference
    /// (none without linear damping).
    pub linear_amplitude_deg: Option<f64>,
}

/// θ1 from the simulated roll of `ship` (which must carry its roll inertia
/// and damping) on `restoring`, in regular beam waves of steepness `s`
/// (0 < s ≤ 1/7) at its natural roll period, with the effective-slope
/// coefficient `r` (> 0). Default options.
pub fn theta1_simulated(
    ship: &Ship,
    restoring: &ShipRestoring,
    s: f64,
    r: f64,
) -> Result<SimulatedRoll> {
    theta1_simulated_with(ship, restoring, s, r, &RollSimulationOptions::default())
}

/// [`theta1_simulated`] with s read from the Code's table 2.3.4-4 at the
/// ship's own natural roll period T_φ (from its roll inertia, not the
/// Code's T = 2·C·B/√GM).
pub fn theta1_simulated_code_wave(
    ship: &Ship,
    restoring: &ShipRestoring,
    r: f64,
) -> Result<SimulatedRoll> {
    let t = restoring.natural_period_s(ship)?;
    theta1_simulated(ship, restoring, s_code(t), r)
}

/// [`theta1_simulated`] with options.
pub fn theta1_simulated_with(
    ship: &Ship,
    restoring: &ShipRestoring,
    s: f64,
    r: f64,
    opts: &RollSimulationOptions,
) -> Result<SimulatedRoll> {
    simulated_roll_at(ship, restoring, s, r, 1.0, opts)
}

/// The roll-back scan of MSC.1/Circ.1200 4.5.2: the steady roll in regular
/// beam waves of the same steepness s (effective slope r·π·s) at each
/// frequency ratio Ω of `omegas` (e.g. [`CIRC1200_OMEGAS`]). θ1r is the
/// peak of the response; for a nonlinear restoring curve it lies off
/// Ω = 1 (after a stiffening curve, above). Returns the runs in order.
pub fn roll_back_scan(
    ship: &Ship,
    restoring: &ShipRestoring,
    s: f64,
    r: f64,
    omegas: &[f64],
    opts: &RollSimulationOptions,
) -> Result<RollBackScan> {
    if omegas.is_empty() {
        return Err(CapsizeError::InvalidParameter {
            name: "omegas",
            reason: "no frequency ratios given".into(),
        });
    }
    let runs = omegas
        .iter()
        .map(|&w| simulated_roll_at(ship, restoring, s, r, w, opts))
        .collect::<Result<Vec<_>>>()?;
    let capsized = runs.iter().any(|x| x.capsized);
    let all_steady = runs.iter().all(|x| x.amplitude_deg.is_some());
    let peak = runs
        .iter()
        .filter_map(|x| x.amplitude_deg.map(|a| (x.omega, a)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    Ok(RollBackScan {
        capsized,
        peak_omega: peak.filter(|_| all_steady).map(|p| p.0),
        peak_amplitude_deg: peak.filter(|_| all_steady).map(|p| p.1),
        theta1_deg: peak
            .filter(|_| all_steady)
            .map(|p| IRREGULAR_SEA_FACTOR * p.1),
        runs,
    })
}

/// The result of [`roll_back_scan`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RollBackScan {
    /// Each run, in the order of the frequency ratios.
    pub runs: Vec<SimulatedRoll>,
    /// Whether any run capsized.
    pub capsized: bool,
    /// Ω of the largest steady amplitude (none unless every run is steady).
    pub peak_omega: Option<f64>,
    /// θ1r, the largest steady amplitude (deg).
    pub peak_amplitude_deg: Option<f64>,
    /// θ1 = 0.7·θ1r (deg).
    pub theta1_deg: Option<f64>,
}

fn simulated_roll_at(
    ship: &Ship,
    restoring: &ShipRestoring,
    s: f64,
    r: f64,
    omega: f64,
    opts: &RollSimulationOptions,
) -> Result<SimulatedRoll> {
    crate::error::positive("frequency ratio Omega", omega)?;
    if !(s.is_finite() && s > 0.0 && s <= crate::waves::BREAKING_STEEPNESS) {
        return Err(CapsizeError::InvalidParameter {
            name: "wave steepness s",
            reason: format!("must be in (0, 1/7], got {s}"),
        });
    }
    crate::error::positive("effective wave slope coefficient r", r)?;
    let p = ship.particulars(restoring)?;
    let phi_v = p.phi_v;
    let slope = r * std::f64::consts::PI * s;
    let scale = WaveScale::new(p.omega0(), phi_v, r)?;
    let wave = scale.wave_of_slope(omega, slope);
    let model = ship.model(restoring, wave.f, omega)?;
    let outcome = steady_roll(&model, opts)?;
    let two_zeta = model.damping.linear;
    let (amplitude, half) = match outcome {
        RollOutcome::Steady {
            amplitude_x,
            half_range_x,
            ..
        } => (
            Some((amplitude_x * phi_v).to_degrees()),
            Some((half_range_x * phi_v).to_degrees()),
        ),
        _ => (None, None),
    };
    let lin = (omega * omega) / ((1.0 - omega * omega).powi(2) + (two_zeta * omega).powi(2)).sqrt();
    Ok(SimulatedRoll {
        omega,
        s,
        r,
        slope_rad: slope,
        natural_period_s: p.natural_period(),
        wave_period_s: wave.t_w_s,
        wave_length_m: wave.lambda_m,
        wave_height_m: wave.h_m,
        phi_v_deg: phi_v.to_degrees(),
        forcing_f: wave.f,
        outcome,
        capsized: matches!(outcome, RollOutcome::Capsized { .. }),
        amplitude_deg: amplitude,
        half_range_deg: half,
        theta1_deg: amplitude.map(|a| IRREGULAR_SEA_FACTOR * a),
        linear_amplitude_deg: (two_zeta > 0.0 || omega != 1.0).then(|| (slope * lin).to_degrees()),
    })
}
