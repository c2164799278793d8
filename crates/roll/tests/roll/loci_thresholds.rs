//! Integration tests of the capsize thresholds: harmonic balance converging
//! to shooting as harmonics are added, and the shooting fold where a slow
//! simulated sweep jumps.

use capsize_roll::Model;
use capsize_roll::integrate::{Tolerances, advance};
use capsize_roll::wedge::{ResponseMethod, WedgeOptions, wedge_point};

#[test]
fn harmonic_balance_converges_to_shooting() {
    let opts = WedgeOptions {
        f_max: 0.4,
        ..WedgeOptions::default()
    };
    // Ω where a fold occurs (escape: 0.8, where the resonant branch also
    // flips; seventh order: 1.1, the hardening fold).
    for (model, omega) in [
        (Model::escape(0.05, 0.0, 1.0).unwrap(), 0.8),
        (Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).unwrap(), 1.1),
    ] {
        let exact = wedge_point(&model, ResponseMethod::Shooting, omega, &opts).unwrap();
        let fold_exact = exact.f_fold.unwrap();
        let mut last_err = f64::INFINITY;
        for n in [1, 3, 7] {
            let p = wedge_point(&model, ResponseMethod::HarmonicBalance(n), omega, &opts).unwrap();
            let err = (p.f_fold.unwrap() - fold_exact).abs();
            assert!(
                err <= last_err * 1.0001 + 1e-9,
                "N={n}: {err} after {last_err}"
            );
            last_err = err;
        }
        assert!(last_err < 1e-6 * fold_exact, "N=7 fold {last_err} off");
        if let Some(fi) = exact.f_instability {
            let p7 = wedge_point(&model, ResponseMethod::HarmonicBalance(7), omega, &opts).unwrap();
            assert!((p7.f_instability.unwrap() - fi).abs() < 1e-5 * fi);
        }
    }
}

#[test]
fn shooting_fold_is_where_a_slow_sweep_jumps() {
    // Escape equation, Ω = 0.85: the non-resonant branch folds at F_A. Ramp F
    // slowly from rest: the response stays small below F_A and jumps (to the
    // resonant branch or to capsize) once F passes it.
    let omega = 0.85;
    let base = Model::escape(0.05, 0.0, omega).unwrap();
    let fa = wedge_point(
        &base,
        ResponseMethod::Shooting,
        omega,
        &WedgeOptions::default(),
    )
    .unwrap()
    .f_fold
    .unwrap();
    let tol = Tolerances::new(1e-9, 1e-11).unwrap();
    let t = base.forcing.period();
    let settle = |f: f64| -> f64 {
        let m = base.with_forcing_amplitude(f);
        let mut y = [0.0, 0.0];
        // F ramped up over 200 cycles from rest, held for 100, then the max
        // |x| over 5 more.
        for k in 0..300 {
            let mk = base.with_forcing_amplitude(f * (k as f64 / 200.0).min(1.0));
            match advance(&mk, k as f64 * t, y, (k + 1) as f64 * t, &tol) {
                Ok(v) => y = v,
                Err(_) => return f64::INFINITY,
            }
            if y[0].abs() > 3.0 {
                return f64::INFINITY;
            }
        }
        let mut amp: f64 = 0.0;
        for k in 0..40 {
            y = advance(
                &m,
                300.0 * t + k as f64 * t / 8.0,
                y,
                300.0 * t + (k + 1) as f64 * t / 8.0,
                &tol,
            )
            .unwrap_or([f64::INFINITY; 2]);
            amp = amp.max(y[0].abs());
        }
        amp
    };
    let below = settle(0.97 * fa);
    let above = settle(1.03 * fa);
    assert!(below < 0.5, "below F_A the response stays small: {below}");
    assert!(
        above > below + 0.2,
        "above F_A it jumps: {below} -> {above}"
    );
}
