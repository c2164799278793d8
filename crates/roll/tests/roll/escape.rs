//! The simulated steady-state escape boundary against the wedge: on the
//! escape equation (ζ = 0.05, Ω = 0.85) the attractor followed from rest
//! jumps up at the fold, period-doubles at the flip and escapes at the final
//! crisis (F ≈ 0.109, Thompson), above the wedge's flip (F ≈ 0.1005).

use capsize_roll::Model;
use capsize_roll::escape::{EscapeOptions, JumpKind, simulated_escape};
use capsize_roll::wedge::{ResponseMethod, WedgeOptions, wedge_point};

fn escape_at(df: f64) -> capsize_roll::escape::SimulatedEscapePoint {
    let m = Model::escape(0.05, 0.0, 0.85).unwrap();
    let opts = EscapeOptions {
        f_step: df,
        f_max: 0.3,
        ..EscapeOptions::default()
    };
    simulated_escape(&m, &[0.85], &opts)
        .unwrap()
        .points
        .remove(0)
}

#[test]
fn simulated_escape_lies_at_the_final_crisis_above_the_wedge() {
    let m = Model::escape(0.05, 0.0, 0.85).unwrap();
    let lopts = WedgeOptions {
        f_max: 0.3,
        ..WedgeOptions::default()
    };
    let shoot = wedge_point(&m, ResponseMethod::Shooting, 0.85, &lopts).unwrap();
    let hb7 = wedge_point(&m, ResponseMethod::HarmonicBalance(7), 0.85, &lopts).unwrap();
    let (f_fold, f_flip) = (shoot.f_fold.unwrap(), shoot.f.unwrap());
    assert!((f_flip - 0.1005).abs() < 5e-4, "wedge {f_flip}");
    let mut escapes = Vec::new();
    for df in [0.004, 0.002, 0.001] {
        let p = escape_at(df);
        let f = p.f_escape.expect("escapes below F = 0.3");
        // Never below the wedge, by either method.
        assert!(
            f >= f_flip && f >= hb7.f.unwrap(),
            "dF={df}: {f} below the wedge"
        );
        assert!((f - 0.109).abs() < 1.5e-3, "dF={df}: {f}");
        // The jump up at the fold, to the resonant branch (bounded).
        let up = p
            .jumps
            .iter()
            .find(|j| j.kind == JumpKind::Attractor)
            .unwrap();
        assert!(
            up.f_before <= f_fold && f_fold <= up.f_after + 1e-12,
            "dF={df}: {up:?} vs fold {f_fold}"
        );
        assert!(up.amplitude_after > 1.5 * up.amplitude_before);
        // Period doubling within two steps of the shooting flip.
        let flip = p
            .jumps
            .iter()
            .find(|j| j.period_before == Some(1) && j.period_after == Some(2))
            .unwrap();
        assert!(
            (flip.f_after - f_flip).abs() <= 2.0 * df + 1e-12,
            "dF={df}: {flip:?} vs flip {f_flip}"
        );
        // The path is bounded and ends below the escape.
        assert!(p.path.iter().all(|q| q.f < f && q.x_max < 1.5));
        escapes.push(f);
    }
    // Refining dF moves the escape by no more than the bisection tolerance
    // and the chaotic transients' spread.
    for w in escapes.windows(2) {
        assert!((w[0] - w[1]).abs() < 5e-4, "{escapes:?}");
    }
}

#[test]
fn simulated_escape_is_independent_of_the_thread_count() {
    let m = Model::escape(0.05, 0.0, 1.0).unwrap();
    let omegas = [0.7, 0.8, 0.9, 1.0, 1.1];
    let opts = EscapeOptions {
        f_step: 0.005,
        transient_periods: 40,
        ..EscapeOptions::default()
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| simulated_escape(&m, &omegas, &opts).unwrap())
    };
    // Bitwise: f64 == on every field.
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(3));
    assert_eq!(one.points.len(), omegas.len());
    assert!(one.points.iter().all(|p| p.f_escape.is_some()));
}
