//! The averaged principal parametric resonance against long simulations of
//! ẍ + 2ζẋ + (1 + h·cos Ω_e τ)·x + c3·x³ + c5·x⁵ = 0 (amplitude), and its
//! tongue edges against the Floquet boundaries of the linearised equation.

use capsize_roll::Damping;
use capsize_roll::integrate::Tolerances;
use capsize_roll::numerics::illinois;
use capsize_roll::parametric::chart::upright_floquet;
use capsize_roll::parametric::mathieu::tight_tolerances;
use capsize_roll::parametric::steady::Averaged;
use capsize_roll::parametric::varying::{
    HillPolynomial, ParametricRoll, RunOptions, SteadyOptions, TrigSeries, steady_amplitude,
};

fn simulated(zeta: f64, h: f64, c3: f64, c5: f64, omega_e: f64) -> f64 {
    let m = ParametricRoll::new(
        HillPolynomial::new(h, c3, c5).unwrap(),
        Damping::linear_ratio(zeta),
        omega_e,
        0.0,
    )
    .unwrap();
    let opts = SteadyOptions {
        x0: 1e-2,
        transient_periods: 3000,
        measure_periods: 40,
        run: RunOptions {
            tol: Tolerances::new(1e-10, 1e-12).unwrap(),
            ..RunOptions::default()
        },
    };
    let r = steady_amplitude(&m, &opts).unwrap();
    assert!(!r.capsized);
    assert!(
        (r.amplitude - r.amplitude_first_half).abs() < 1e-3 * r.amplitude,
        "not steady: {r:?}"
    );
    r.amplitude
}

#[test]
fn averaged_amplitude_matches_long_simulations() {
    for (zeta, h, c3, c5) in [
        (0.01, 0.1, 0.3, 0.0),
        (0.005, 0.05, 0.3, 0.0),
        (0.01, 0.1, -0.3, 0.0),
        (0.01, 0.1, 0.1, 0.3),
    ] {
        let av = Averaged::new(zeta, h, c3, c5).unwrap();
        let (lo, hi) = av.tongue_edges().unwrap();
        for f in [0.25, 0.5, 0.75] {
            let om = lo + f * (hi - lo);
            let stable: Vec<f64> = av
                .amplitudes_at(om)
                .unwrap()
                .iter()
                .filter(|p| p.stable)
                .map(|p| p.amplitude)
                .collect();
            assert_eq!(stable.len(), 1, "one stable roll inside the tongue at {om}");
            let sim = simulated(zeta, h, c3, c5, om);
            let rel = (sim / stable[0] - 1.0).abs();
            eprintln!(
                "zeta {zeta} h {h} c3 {c3} c5 {c5} Omega_e {om}: averaged {} simulated {sim} rel {rel}",
                stable[0]
            );
            assert!(rel < 0.02, "averaged {} vs simulated {sim}", stable[0]);
        }
    }
}

#[test]
fn averaged_tongue_edges_match_the_floquet_boundaries() {
    let tol = tight_tolerances();
    let mut errs = Vec::new();
    for h in [0.2, 0.1, 0.05] {
        let zeta = h / 8.0; // the tongue stays half open as h shrinks
        let av = Averaged::new(zeta, h, 0.0, 0.0).unwrap();
        let (lo, hi) = av.tongue_edges().unwrap();
        let g = TrigSeries {
            cos: vec![1.0, h],
            sin: vec![0.0, 0.0],
        };
        let s = |om: f64| -> f64 {
            upright_floquet(&g, 2.0 * zeta, om, &tol)
                .unwrap()
                .instability()
        };
        let root = |a: f64, b: f64| {
            illinois(
                |x| Ok(Some((s(x), ()))),
                (a, s(a)),
                (b, s(b)),
                (),
                1e-13,
                200,
            )
            .unwrap()
            .best_end()
        };
        let (f_lo, f_hi) = (root(2.0, 2.0 - h), root(2.0, 2.0 + h));
        errs.push(((f_lo - lo).abs(), (f_hi - hi).abs()));
        eprintln!("h {h}: averaged ({lo}, {hi}) Floquet ({f_lo}, {f_hi})");
        assert!((f_lo - lo).abs() < h * h && (f_hi - hi).abs() < h * h);
    }
    for w in errs.windows(2) {
        for (a, b) in [(w[0].0, w[1].0), (w[0].1, w[1].1)] {
            let order = (a / b).log2();
            assert!(order > 1.7, "{errs:?}");
        }
    }
}
