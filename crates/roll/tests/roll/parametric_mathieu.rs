//! The damped Mathieu equation ẍ + 2ζẋ + (δ + ε·cos τ)·x = 0 against its
//! known small-ε expansions (independent of the numerics: perturbation
//! theory), the damped threshold ε = 2ζ at δ = 1/4, and Liouville's formula.

use capsize_roll::parametric::mathieu::{
    DampedMathieu, onset_epsilon, tight_tolerances, tongue_boundaries,
};

/// The observed order of the error e(ε) between ε and ε/2.
fn order(e1: f64, e2: f64) -> f64 {
    (e1 / e2).log2()
}

#[test]
fn first_tongue_matches_quarter_plus_minus_half_epsilon_to_second_order() {
    let tol = tight_tolerances();
    let mut errs = Vec::new();
    for eps in [0.1, 0.05, 0.025] {
        let (lo, hi) = tongue_boundaries(1, eps, 0.0, &tol).unwrap().unwrap();
        let (elo, ehi) = (lo - (0.25 - eps / 2.0), hi - (0.25 + eps / 2.0));
        // The next term of both is −ε²/8: the error is O(ε²), not O(ε).
        assert!(elo.abs() < 0.2 * eps * eps && ehi.abs() < 0.2 * eps * eps);
        errs.push((elo.abs(), ehi.abs()));
    }
    for w in errs.windows(2) {
        let (p_lo, p_hi) = (order(w[0].0, w[1].0), order(w[0].1, w[1].1));
        assert!((1.8..2.3).contains(&p_lo), "lower order {p_lo}");
        assert!((1.8..2.3).contains(&p_hi), "upper order {p_hi}");
    }
}

#[test]
fn second_tongue_matches_one_minus_eps2_over_12_and_one_plus_5_eps2_over_12() {
    let tol = tight_tolerances();
    let mut errs = Vec::new();
    for eps in [0.4, 0.2, 0.1] {
        let (lo, hi) = tongue_boundaries(2, eps, 0.0, &tol).unwrap().unwrap();
        let e2 = eps * eps;
        let (elo, ehi) = (lo - (1.0 - e2 / 12.0), hi - (1.0 + 5.0 * e2 / 12.0));
        assert!(
            elo.abs() < 0.3 * e2 * e2 && ehi.abs() < 0.3 * e2 * e2,
            "{elo} {ehi}"
        );
        errs.push((elo.abs(), ehi.abs()));
    }
    // The expansions are even in ε with the next term O(ε⁴).
    for w in errs.windows(2) {
        let (p_lo, p_hi) = (order(w[0].0, w[1].0), order(w[0].1, w[1].1));
        assert!((3.6..4.4).contains(&p_lo), "lower order {p_lo}");
        assert!((3.6..4.4).contains(&p_hi), "upper order {p_hi}");
    }
}

#[test]
fn damped_principal_threshold_is_two_zeta() {
    // x = e^(−ζτ)·y turns the damped equation into the undamped one at
    // δ − ζ², whose principal multiplier at δ = 1/4 is −e^(πε): the
    // threshold e^(πε) = e^(2πζ) gives ε = 2ζ, up to a relative O(ζ²).
    let tol = tight_tolerances();
    let mut rel = Vec::new();
    for zeta in [0.04, 0.02, 0.01] {
        let eps = onset_epsilon(0.25, zeta, 8.0 * zeta, &tol)
            .unwrap()
            .unwrap();
        rel.push((eps / (2.0 * zeta) - 1.0).abs());
        // Just below the threshold stable, just above unstable.
        let f = |e: f64| {
            DampedMathieu::new(0.25, e, zeta)
                .unwrap()
                .floquet(&tol)
                .unwrap()
        };
        assert!(f(0.99 * eps).max_modulus < 1.0);
        assert!(f(1.01 * eps).max_modulus > 1.0);
    }
    assert!(rel[2] < 1e-3, "{rel:?}");
    for w in rel.windows(2) {
        assert!(order(w[0], w[1]) > 1.7, "{rel:?}");
    }
}

#[test]
fn damped_tongue_boundaries_have_unit_largest_multiplier() {
    let tol = tight_tolerances();
    let (lo, hi) = tongue_boundaries(1, 0.3, 0.02, &tol).unwrap().unwrap();
    for d in [lo, hi] {
        let f = DampedMathieu::new(d, 0.3, 0.02)
            .unwrap()
            .floquet(&tol)
            .unwrap();
        assert!((f.max_modulus - 1.0).abs() < 1e-10, "{}", f.max_modulus);
    }
    // Damping narrows the tongue.
    let (ulo, uhi) = tongue_boundaries(1, 0.3, 0.0, &tol).unwrap().unwrap();
    assert!(ulo < lo && hi < uhi);
}
