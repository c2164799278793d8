//! The roll integrator against independent references: closed forms of the
//! linear oscillator, energy conservation, Liouville's formula for the
//! Floquet multipliers, the order of DOPRI5, event location, parallel
//! determinism.

use capsize_roll::events::{Direction, Event};
use capsize_roll::floquet::floquet_multipliers;
use capsize_roll::integrate::{Stepper, StepperOptions, Tolerances, advance};
use capsize_roll::solve::{Capsize, Sampling, SimulateOptions, simulate};
use capsize_roll::sweep::{
    SweepDirection, SweepJob, SweepOptions, SweepParameter, linspace, sweep_many,
};
use capsize_roll::variational::monodromy;
use capsize_roll::{Damping, Forcing, Model, Polynomial, Restoring};
use std::f64::consts::{PI, TAU};

fn linear(zeta: f64, f: f64, omega: f64) -> Model {
    Model::new(
        Restoring::Polynomial(Polynomial::new(vec![0.0, 1.0]).unwrap()),
        Damping::linear_ratio(zeta),
        0.0,
        Forcing {
            f,
            omega,
            psi0: 0.0,
        },
    )
    .unwrap()
}

/// x(τ) of ẍ + 2ζẋ + x = F cos Ωτ from rest at τ = 0.
fn linear_exact(zeta: f64, f: f64, om: f64, t: f64) -> f64 {
    let den = (1.0 - om * om).powi(2) + (2.0 * zeta * om).powi(2);
    let (a, b) = (f * (1.0 - om * om) / den, f * 2.0 * zeta * om / den);
    let wd = (1.0 - zeta * zeta).sqrt();
    let c = -a;
    let d = (zeta * c - b * om) / wd;
    (-zeta * t).exp() * (c * (wd * t).cos() + d * (wd * t).sin())
        + a * (om * t).cos()
        + b * (om * t).sin()
}

#[test]
fn forced_damped_linear_oscillator_matches_closed_form() {
    let (zeta, f, om) = (0.05, 0.1, 0.85);
    let m = linear(zeta, f, om);
    let tol = Tolerances::new(1e-11, 1e-13).unwrap();
    let opts = SimulateOptions {
        tol,
        capsize: Capsize::Off,
        sampling: Sampling::Exact { dt: 0.37 },
        ..SimulateOptions::default()
    };
    let sol = simulate(&m, 0.0, [0.0, 0.0], 200.0, &opts).unwrap();
    let worst = sol
        .t
        .iter()
        .zip(&sol.y)
        .map(|(t, y)| (y[0] - linear_exact(zeta, f, om, *t)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "max error {worst:e}");
}

#[test]
fn undamped_energy_drift_is_bounded_and_shrinks_with_tolerance() {
    // Escape equation, ζ = F = 0, E0 = 0.1 below the hilltop energy 1/6.
    let m = Model::escape(0.0, 0.0, 1.0).unwrap();
    let y0 = [0.0, (2.0f64 * 0.1).sqrt()];
    let e0 = m.energy(y0);
    let drift = |rtol: f64| {
        let tol = Tolerances::new(rtol, rtol * 1e-2).unwrap();
        let mut st = Stepper::new(&m, 0.0, y0, tol, StepperOptions::default()).unwrap();
        let mut worst = 0.0f64;
        for k in 1..=1000 {
            st.advance_to(k as f64).unwrap();
            worst = worst.max((m.energy(st.y()) - e0).abs());
        }
        worst
    };
    let (d8, d11) = (drift(1e-8), drift(1e-11));
    // Per-step errors ≤ tol accumulate at most linearly over ~1000 time units.
    assert!(d8 < 1e-5, "drift {d8:e} at rtol 1e-8");
    assert!(d11 < 1e-8, "drift {d11:e} at rtol 1e-11");
    assert!(
        d11 < d8 / 50.0,
        "drift must fall with the tolerance: {d8:e} → {d11:e}"
    );
}

#[test]
fn floquet_product_is_liouville_for_linear_damping() {
    // det Φ(T) = exp(∫ tr J) = exp(−2ζ T), T = 2π/Ω, for any trajectory.
    let cases = [
        Model::escape(0.05, 0.06, 0.85).unwrap(),
        Model::seventh_order(1.5, 1.0, 0.04, 0.2, 1.1).unwrap(),
        Model::symmetric_cubic(0.1, 0.15, 0.7).unwrap(),
    ];
    let tol = Tolerances::new(1e-11, 1e-13).unwrap();
    for m in &cases {
        for y0 in [[0.0, 0.0], [0.3, -0.2], [-0.4, 0.1]] {
            let (mu, mono) = floquet_multipliers(m, 0.0, y0, 1, &tol).unwrap();
            let prod_re = mu[0].re * mu[1].re - mu[0].im * mu[1].im;
            let exact = (-TAU * m.damping.linear / m.forcing.omega).exp();
            let det = mono[0][0] * mono[1][1] - mono[0][1] * mono[1][0];
            assert!(
                (prod_re - exact).abs() < 1e-9 * exact.max(1e-3),
                "{prod_re} vs {exact}"
            );
            assert!((det - exact).abs() < 1e-9 * exact.max(1e-3));
        }
    }
}

#[test]
fn monodromy_of_nonlinear_damping_satisfies_liouville_along_the_orbit() {
    // With D = 2ζẋ + d3 ẋ³, tr J = −2ζ − 3 d3 ẋ²: integrate it independently.
    let mut m = Model::escape(0.05, 0.06, 0.85).unwrap();
    m.damping.cubic = 0.3;
    let tol = Tolerances::new(1e-11, 1e-13).unwrap();
    let t = m.forcing.period();
    let (_, phi) = monodromy(&m, 0.0, [0.2, 0.0], t, &tol).unwrap();
    let det = phi[0][0] * phi[1][1] - phi[0][1] * phi[1][0];
    // Simpson on exact samples of ẋ(τ).
    let n = 2000;
    let h = t / n as f64;
    let mut y = [0.2, 0.0];
    let mut s = 0.0;
    for i in 0..=n {
        if i > 0 {
            y = advance(&m, (i - 1) as f64 * h, y, i as f64 * h, &tol).unwrap();
        }
        let tr = -0.1 - 0.9 * y[1] * y[1];
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        s += w * tr;
    }
    let exact = (s * h / 3.0).exp();
    assert!((det - exact).abs() < 1e-8 * exact, "{det} vs {exact}");
}

#[test]
fn dopri5_error_and_cost_scale_with_the_tolerance_as_order_five() {
    // For a 5(4) pair with per-step control, steps ∝ tol^(−1/5) and the
    // global error ∝ tol (tolerance proportionality).
    let (zeta, f, om) = (0.05, 0.1, 0.85);
    let m = linear(zeta, f, om);
    let t_end = 60.0;
    let run = |rtol: f64| {
        let tol = Tolerances::new(rtol, rtol).unwrap();
        let mut st = Stepper::new(&m, 0.0, [0.0, 0.0], tol, StepperOptions::default()).unwrap();
        st.advance_to(t_end).unwrap();
        let err = (st.y()[0] - linear_exact(zeta, f, om, t_end)).abs();
        (err, st.stats().accepted as f64)
    };
    let (e1, n1) = run(1e-6);
    let (e2, n2) = run(1e-10);
    let step_slope = (n2 / n1).log10() / 4.0;
    let err_slope = (e1 / e2).log10() / 4.0;
    assert!(
        (step_slope - 0.2).abs() < 0.04,
        "steps grow as tol^-{step_slope}"
    );
    assert!(
        (0.7..1.3).contains(&err_slope),
        "error falls as tol^{err_slope} ({e1:e} → {e2:e})"
    );
}

#[test]
fn damped_zero_crossings_are_located_to_1e_10() {
    // x = e^{−ζτ} cos(ω_d τ) with ẋ(0) = −ζ: zeros at ω_d τ = π/2 + kπ.
    let zeta = 0.1;
    let m = linear(zeta, 0.0, 1.0);
    let wd = (1.0 - zeta * zeta).sqrt();
    let opts = SimulateOptions {
        tol: Tolerances::new(1e-12, 1e-14).unwrap(),
        capsize: Capsize::Off,
        thresholds: vec![Event::crossing(0, 0.0, Direction::Either).unwrap()],
        ..SimulateOptions::default()
    };
    let sol = simulate(&m, 0.0, [1.0, -zeta], 30.0, &opts).unwrap();
    assert!(sol.events.len() >= 9);
    for (k, e) in sol.events.iter().enumerate() {
        let exact = (PI / 2.0 + k as f64 * PI) / wd;
        assert!((e.t - exact).abs() < 1e-10, "zero {k}: {} vs {exact}", e.t);
    }
}

#[test]
fn parallel_sweeps_are_bitwise_reproducible() {
    let job = |f: f64| SweepJob {
        model: Model::escape(0.05, f, 0.85).unwrap(),
        parameter: SweepParameter::Omega,
        values: linspace(0.7, 1.0, 8),
        direction: SweepDirection::Both,
        y0: [0.0, 0.0],
        opts: SweepOptions {
            transient: 100,
            record: 8,
            ..SweepOptions::default()
        },
    };
    let jobs: Vec<SweepJob> = [0.02, 0.04, 0.06].iter().map(|&f| job(f)).collect();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a: Vec<_> = one
        .install(|| sweep_many(&jobs))
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    let b: Vec<_> = two
        .install(|| sweep_many(&jobs))
        .into_iter()
        .map(|r| r.unwrap())
        .collect();
    assert_eq!(a, b);
}

#[test]
fn bad_inputs_are_typed_errors() {
    let m = Model::escape(0.05, 0.06, 0.85).unwrap();
    assert!(Tolerances::new(-1.0, 1e-10).is_err());
    let bad_dt = SimulateOptions {
        sampling: Sampling::Exact { dt: 0.0 },
        ..SimulateOptions::default()
    };
    assert!(simulate(&m, 0.0, [0.0, 0.0], 10.0, &bad_dt).is_err());
    let bad_cap = SimulateOptions {
        capsize: Capsize::Symmetric(-1.0),
        ..SimulateOptions::default()
    };
    assert!(simulate(&m, 0.0, [0.0, 0.0], 10.0, &bad_cap).is_err());
    assert!(
        simulate(
            &m,
            0.0,
            [f64::INFINITY, 0.0],
            10.0,
            &SimulateOptions::default()
        )
        .is_err()
    );
    assert!(simulate(&m, 0.0, [0.0, 0.0], f64::NAN, &SimulateOptions::default()).is_err());
    assert!(floquet_multipliers(&m, 0.0, [0.0, 0.0], 0, &Tolerances::default()).is_err());
    // A diverging solution without capsize detection is an error, not a NaN.
    let hard = Model::escape(0.05, 0.5, 0.85).unwrap();
    let off = SimulateOptions {
        capsize: Capsize::Off,
        ..SimulateOptions::default()
    };
    assert!(simulate(&hard, 0.0, [0.0, 0.0], 1000.0, &off).is_err());
}
