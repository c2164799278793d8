//! The Floquet chart of the ship's own GM variation against the damped
//! Mathieu equation: the rescaling δ = 1/Ω_e², ε = a/Ω_e², ζ_M = ζ/Ω_e,
//! and the onset of parametric roll of a synthetic ship at Ω_e = 2 against
//! the Mathieu threshold from its ΔGM/GM0 and ζ.

use capsize_roll::parametric::chart::{RollParticulars, gm_chart, hill_chart, onset_height};
use capsize_roll::parametric::mathieu::{DampedMathieu, onset_epsilon, tight_tolerances};
use capsize_roll::parametric::varying::{TrigSeries, synthetic_surface};
use std::f64::consts::PI;

#[test]
fn chart_of_one_plus_a_cos_theta_is_the_mathieu_chart_rescaled() {
    let tol = tight_tolerances();
    let zeta = 0.03;
    let omegas = [1.2, 1.5, 1.9, 2.0, 2.1, 3.0, 4.2];
    let amps = [0.05, 0.2, 0.4, 0.8];
    let rows: Vec<(TrigSeries, f64)> = amps
        .iter()
        .map(|&a| {
            (
                TrigSeries {
                    cos: vec![1.0, a],
                    sin: vec![0.0, 0.0],
                },
                2.0 * zeta,
            )
        })
        .collect();
    let chart = hill_chart(&omegas, &rows, &tol).unwrap();
    let mut unstable = 0;
    for (i, &a) in amps.iter().enumerate() {
        for (j, &om) in omegas.iter().enumerate() {
            let m = DampedMathieu::new(1.0 / (om * om), a / (om * om), zeta / om)
                .unwrap()
                .floquet(&tol)
                .unwrap();
            let k = i * omegas.len() + j;
            assert!(
                (chart.max_modulus[k] - m.max_modulus).abs() < 1e-9 * m.max_modulus,
                "a={a} Omega_e={om}: {} vs {}",
                chart.max_modulus[k],
                m.max_modulus
            );
            assert_eq!(chart.unstable[k], m.is_unstable());
            unstable += usize::from(m.is_unstable());
        }
    }
    assert!(unstable > 2, "the chart crosses the tongues");
}

/// Δ = 10 000 t, k_xx = 8 m, GM0 = 1.5 m, ζ = 0.03 at GM0.
fn ship(zeta: f64) -> (RollParticulars, f64) {
    let (w, gm0): (f64, f64) = (1.0e7 * 9.80665, 1.5);
    let inertia: f64 = 1.0e7 * 64.0;
    let b = 2.0 * zeta * (w * gm0 * inertia).sqrt();
    let omega0 = (w * gm0 / inertia).sqrt();
    (
        RollParticulars {
            weight_n: w,
            inertia_kgm2: inertia,
            damping_nms: b,
        },
        omega0,
    )
}

/// ΔGM = κ·H with κ = 0.05 m per metre of wave height.
const KAPPA: f64 = 0.05;
const GM0: f64 = 1.5;

#[test]
fn onset_at_omega_e_two_matches_the_mathieu_threshold() {
    let tol = tight_tolerances();
    let zeta = 0.03;
    let (ship, omega0) = ship(zeta);
    let te = PI / omega0; // Ω_e = 2
    let surface = |h: f64| synthetic_surface(GM0, KAPPA * h, 70.0, 150.0, 1.0, 16);
    let h_onset = onset_height(&ship, te, 10.0, 40, surface, &tol)
        .unwrap()
        .unwrap();
    // Mathieu: δ = 1/4, ζ_M = ζ/2, a = ΔGM/GM0 = 4·ε_c.
    let eps_c = onset_epsilon(0.25, zeta / 2.0, 0.2, &tol).unwrap().unwrap();
    let h_pred = 4.0 * eps_c * GM0 / KAPPA;
    assert!(
        (h_onset - h_pred).abs() < 1e-6 * h_pred,
        "{h_onset} vs {h_pred}"
    );
    // And the small-damping form a = 4ζ to O(ζ²).
    let a = KAPPA * h_onset / GM0;
    assert!((a / (4.0 * zeta) - 1.0).abs() < 1e-2, "a = {a}");
    // The chart in (T_e, H) agrees: below the onset stable, above unstable.
    let chart = gm_chart(
        &ship,
        &[0.9 * te, te, 1.1 * te],
        &[0.9 * h_onset, 1.1 * h_onset],
        surface,
        &tol,
    )
    .unwrap();
    assert!(!chart.unstable[1] && chart.unstable[4], "{chart:?}");
    assert!((chart.gm_mean_m[0] - GM0).abs() < 1e-6);
    assert!((chart.zeta[1] - zeta).abs() < 1e-6);
    assert!((chart.roll_period_s[0] - 2.0 * te).abs() < 1e-6 * te);
}
