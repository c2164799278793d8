//! θ1 of the weather criterion from the simulated roll in the Code's wave,
//! against the linear resonance amplitude r·π·s/(2ζ).

use capsize::hydro::Hull;
use capsize::hydro::weather::s_code;
use capsize::roll::{Damping, Forcing, Model, Polynomial, Restoring};
use capsize::weather::{
    CIRC1200_OMEGAS, RollOutcome, RollSimulationOptions, roll_back_scan, steady_roll,
    theta1_simulated, theta1_simulated_code_wave, theta1_simulated_with,
};
use capsize::{RollDamping, RollInertia, Ship, ShipLoading};
use std::f64::consts::PI;

/// A box barge 40 × 10 × 6 m at draught 3 m, KG 4 m (GM = 0.2778 m).
fn barge(zeta: f64) -> Ship {
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=6").unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(1200.0),
        kg_m: 4.0,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    Ship::new(hull, "box", 1.025, loading)
        .unwrap()
        .with_roll(
            RollInertia::Gyradius {
                kxx_m: 4.0,
                added_fraction: 0.2,
            },
            RollDamping::Zeta {
                zeta,
                d2: 0.0,
                d3: 0.0,
            },
        )
        .unwrap()
}

#[test]
fn linear_oscillator_at_resonance_has_amplitude_f_over_two_zeta() {
    // ẍ + 2ζẋ + x = F cos τ: the steady solution is x = F/(2ζ)·sin τ.
    for &(zeta, f) in &[(0.05, 0.01), (0.1, 0.03), (0.02, 0.002)] {
        let m = Model::new(
            Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0]).unwrap()),
            Damping::linear_ratio(zeta),
            0.0,
            Forcing {
                f,
                omega: 1.0,
                psi0: 0.0,
            },
        )
        .unwrap();
        match steady_roll(&m, &RollSimulationOptions::default()).unwrap() {
            RollOutcome::Steady {
                period,
                amplitude_x,
                half_range_x,
                mean_x,
                transient_periods,
            } => {
                let exact = f / (2.0 * zeta);
                assert_eq!(period, 1);
                // What is left of the transient when the stroboscopic
                // samples repeat to 1e-9: at most 1e-9/(1 − e^(−2πζ)).
                let left = 1e-9 / (1.0 - (-2.0 * PI * zeta).exp());
                let tol = 2.0 * left + 1e-9 * exact;
                assert!(
                    (amplitude_x - exact).abs() < tol,
                    "ζ={zeta}: {amplitude_x} vs {exact}"
                );
                assert!((half_range_x - exact).abs() < tol);
                assert!(mean_x.abs() < tol);
                // The transient from rest decays as e^(−ζτ): it lasts about
                // ln(F/(2ζ·tol))/(2πζ) periods.
                let expect = (exact / 1e-9).ln() / (2.0 * PI * zeta);
                let tp = transient_periods as f64;
                assert!(tp > 0.5 * expect && tp < 1.5 * expect, "{tp} vs {expect}");
            }
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn a_ship_in_a_gentle_code_wave_rolls_at_the_linear_resonance_amplitude() {
    let ship = barge(0.05);
    let restoring = ship.restoring(capsize::hydro::Axis::Fixed).unwrap();
    let mut rel = Vec::new();
    for &s in &[0.002, 0.0005] {
        let sim = theta1_simulated(&ship, &restoring, s, 0.8).unwrap();
        let linear = (0.8 * PI * s / 0.1).to_degrees();
        assert!((sim.linear_amplitude_deg.unwrap() - linear).abs() < 1e-12);
        let amp = sim.amplitude_deg.unwrap();
        assert!(!sim.capsized);
        assert!((sim.theta1_deg.unwrap() - 0.7 * amp).abs() < 1e-12);
        rel.push((amp - linear).abs() / linear);
        // The wave: its period is the ship's, H = s·λ.
        let t = restoring.natural_period_s(&ship).unwrap();
        assert!((sim.natural_period_s - t).abs() < 1e-12);
        let lambda = capsize::waves::G * t * t / (2.0 * PI);
        assert!((sim.wave_length_m - lambda).abs() < 1e-9 * lambda);
        assert!((sim.wave_height_m - s * lambda).abs() < 1e-9 * lambda);
    }
    // The box stiffens (GZ ≈ GM·φ + (BM/2 − GM/6)·φ³): at Ω = 1 the
    // backbone is detuned by σ = (3/8)·ε·φ², ε = BM/(2GM) − 1/6 = 4.83, and
    // the amplitude falls short by about ½(σ/ζ)², i.e. as s⁴: 4e-3 at
    // s = 0.002 (φ = 2.9°), 2e-5 at s = 0.0005.
    assert!(rel[0] < 1e-2 && rel[1] < 2e-5, "{rel:?}");
    assert!(rel[1] < rel[0] / 50.0, "{rel:?}");
}

#[test]
fn the_amplitude_converges_with_sampling_and_transient_length() {
    let ship = barge(0.05);
    let restoring = ship.restoring(capsize::hydro::Axis::Fixed).unwrap();
    let coarse = RollSimulationOptions {
        convergence: 1e-6,
        samples_per_period: 64,
        ..RollSimulationOptions::default()
    };
    let fine = RollSimulationOptions {
        convergence: 1e-11,
        samples_per_period: 4096,
        ..RollSimulationOptions::default()
    };
    let a = theta1_simulated_with(&ship, &restoring, 0.002, 1.0, &coarse).unwrap();
    let b = theta1_simulated(&ship, &restoring, 0.002, 1.0).unwrap();
    let c = theta1_simulated_with(&ship, &restoring, 0.002, 1.0, &fine).unwrap();
    let (aa, ab, ac) = (
        a.amplitude_deg.unwrap(),
        b.amplitude_deg.unwrap(),
        c.amplitude_deg.unwrap(),
    );
    assert!((ab - ac).abs() < 1e-7 * ac, "{ab} vs {ac}");
    assert!((aa - ac).abs() < 1e-3 * ac, "{aa} vs {ac}");
    assert!((aa - ac).abs() >= (ab - ac).abs());
    let periods = |o: RollOutcome| match o {
        RollOutcome::Steady {
            transient_periods, ..
        } => transient_periods,
        other => panic!("{other:?}"),
    };
    assert!(periods(c.outcome) > periods(b.outcome) && periods(b.outcome) > periods(a.outcome));
}

#[test]
fn a_steep_wave_capsizes_the_ship_and_says_so() {
    // The escape equation ẍ + 2ζẋ + x − x² = F cos τ, forced hard.
    let m = Model::escape(0.05, 0.3, 1.0).unwrap();
    let out = steady_roll(&m, &RollSimulationOptions::default()).unwrap();
    assert!(matches!(out, RollOutcome::Capsized { .. }), "{out:?}");
    // The box stiffens up to its deck edge (31°), so in a steep wave at
    // Ω = 1 it rolls steadily on the lower branch; the scan over the
    // frequencies of Circ.1200 finds the peak above Ω = 1, or capsize.
    let ship = barge(0.02);
    let restoring = ship.restoring(capsize::hydro::Axis::Fixed).unwrap();
    let sim = theta1_simulated(&ship, &restoring, 1.0 / 7.0, 1.0).unwrap();
    eprintln!("Ω = 1: {sim:?}");
    let scan = roll_back_scan(
        &ship,
        &restoring,
        1.0 / 7.0,
        1.0,
        &CIRC1200_OMEGAS,
        &RollSimulationOptions::default(),
    )
    .unwrap();
    for run in &scan.runs {
        eprintln!(
            "Ω = {}: {:?} {:?}",
            run.omega, run.amplitude_deg, run.outcome
        );
        assert_eq!(
            run.capsized,
            matches!(run.outcome, RollOutcome::Capsized { .. })
        );
        assert!(!run.capsized || run.amplitude_deg.is_none());
    }
    assert!(!scan.capsized || scan.peak_amplitude_deg.is_none());
    if let Some(p) = scan.peak_amplitude_deg {
        assert!(p >= sim.amplitude_deg.unwrap());
    }
    // The Code's wave at the ship's own period.
    let code = theta1_simulated_code_wave(&ship, &restoring, 1.0).unwrap();
    let t = restoring.natural_period_s(&ship).unwrap();
    assert_eq!(code.s, s_code(t));
}

#[test]
fn bad_inputs_are_errors() {
    let ship = barge(0.05);
    let restoring = ship.restoring(capsize::hydro::Axis::Fixed).unwrap();
    assert!(theta1_simulated(&ship, &restoring, 0.0, 1.0).is_err());
    assert!(theta1_simulated(&ship, &restoring, 0.2, 1.0).is_err());
    assert!(theta1_simulated(&ship, &restoring, f64::NAN, 1.0).is_err());
    assert!(theta1_simulated(&ship, &restoring, 0.01, -0.5).is_err());
    let bare = Ship::new(
        Hull::from_spec_or_path("box:L=40,B=10,D=6").unwrap(),
        "box",
        1.025,
        ship.loading,
    )
    .unwrap();
    assert!(theta1_simulated(&bare, &restoring, 0.01, 1.0).is_err());
    let bad = RollSimulationOptions {
        samples_per_period: 2,
        ..RollSimulationOptions::default()
    };
    assert!(theta1_simulated_with(&ship, &restoring, 0.01, 1.0, &bad).is_err());
}
