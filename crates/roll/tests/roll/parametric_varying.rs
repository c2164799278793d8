//! The GZ surface as a time-varying restoring: its interpolation against the
//! closed-form synthetic surface, periodicity over λ, the integrators
//! against each other, and the steady parametric roll and capsize.

use capsize_roll::Damping;
use capsize_roll::integrate::{Method, Tolerances};
use capsize_roll::parametric::GzSurface;
use capsize_roll::parametric::varying::{
    ParametricRoll, RunOptions, SteadyOptions, SurfaceRestoring, VaryingRestoring, simulate,
    steady_amplitude, synthetic_surface,
};
use std::f64::consts::TAU;

const GM0: f64 = 1.5;
const PHI_V: f64 = 70.0;
const LAMBDA: f64 = 120.0;

fn exact_gz(dgm: f64, phi: f64, xc: f64) -> f64 {
    (GM0 + dgm * (TAU * xc / LAMBDA).cos()) * phi.sin() * (1.0 - (phi / PHI_V.to_radians()).powi(2))
}

#[test]
fn surface_restoring_reproduces_the_synthetic_surface() {
    let dgm = 0.4;
    let s = synthetic_surface(GM0, dgm, PHI_V, LAMBDA, 1.0, 16).unwrap();
    let r = SurfaceRestoring::new(&s).unwrap();
    // GM̄ = GM0 (the cos averages out), φ_v of the mean curve = φ_v.
    assert!((r.gm_mean - GM0).abs() < 1e-6 * GM0, "{}", r.gm_mean);
    assert!((r.phi_v - PHI_V.to_radians()).abs() < 1e-9);
    for i in 0..37 {
        let xc = -7.0 + 3.7 * i as f64; // off the nodes, beyond one λ too
        let gm = GM0 + dgm * (TAU * xc / LAMBDA).cos();
        assert!((r.gm_at(xc) - gm).abs() < 1e-6, "GM at {xc}");
        for k in 0..30 {
            let phi = (-85.0 + 6.1 * k as f64).to_radians();
            let e = exact_gz(dgm, phi, xc);
            // Spline error (5/384)h⁴·max|GZ⁗| ~ 1e-9 m at 1°.
            assert!((r.gz(phi, xc) - e).abs() < 1e-7, "GZ({phi}, {xc})");
        }
    }
    // Every crest position vanishes at φ_v: the capsize bounds are ±1.
    let (lo, hi) = r.capsize_bounds();
    assert!(
        (lo + 1.0).abs() < 1e-9 && (hi - 1.0).abs() < 1e-9,
        "{lo} {hi}"
    );
}

#[test]
fn crest_at_xc_and_xc_plus_lambda_give_the_same_restoring() {
    let s = synthetic_surface(GM0, 0.3, PHI_V, LAMBDA, 2.0, 12).unwrap();
    let r = SurfaceRestoring::new(&s).unwrap();
    for i in 0..20 {
        let (x, th) = (-0.9 + 0.09 * i as f64, 0.37 * i as f64);
        assert!((r.eval(x, th) - r.eval(x, th + TAU)).abs() < 1e-13);
    }
    // A grid that closes on x_c + λ gives the same surface.
    let mut closed = s.clone();
    let nc = s.crest_m.len();
    closed.crest_m.push(LAMBDA);
    closed.gz_m = s
        .gz_m
        .chunks(nc)
        .flat_map(|row| row.iter().copied().chain([row[0]]))
        .collect();
    let rc = SurfaceRestoring::new(&closed).unwrap();
    for i in 0..20 {
        let (x, th) = (-0.9 + 0.09 * i as f64, 0.37 * i as f64);
        assert!((r.eval(x, th) - rc.eval(x, th)).abs() < 1e-14);
    }
}

#[test]
fn a_surface_with_upright_heel_moment_needs_both_sides() {
    let mut s = synthetic_surface(GM0, 0.3, PHI_V, LAMBDA, 5.0, 8).unwrap();
    s.gz_m[0] = 0.05;
    assert!(SurfaceRestoring::new(&s).is_err());
    // An unstable mean GM is refused.
    let s = synthetic_surface(-0.2, 0.1, PHI_V, LAMBDA, 5.0, 8).unwrap();
    assert!(SurfaceRestoring::new(&s).is_err());
    // Both sides given (symmetric heels) are taken as they are.
    let one = synthetic_surface(GM0, 0.3, PHI_V, LAMBDA, 5.0, 8).unwrap();
    let nc = one.crest_m.len();
    let nh = one.heel_deg.len();
    let mut heel_deg: Vec<f64> = one.heel_deg[1..].iter().rev().map(|h| -h).collect();
    heel_deg.extend(&one.heel_deg);
    let mut gz_m = Vec::new();
    for i in (1..nh).rev() {
        gz_m.extend(one.gz_m[i * nc..(i + 1) * nc].iter().map(|g| -g));
    }
    gz_m.extend(&one.gz_m);
    let both = GzSurface {
        heel_deg,
        crest_m: one.crest_m.clone(),
        wavelength_m: LAMBDA,
        gz_m,
    };
    let (a, b) = (
        SurfaceRestoring::new(&one).unwrap(),
        SurfaceRestoring::new(&both).unwrap(),
    );
    for i in 0..20 {
        let (x, th) = (-0.9 + 0.09 * i as f64, 0.37 * i as f64);
        assert!((a.eval(x, th) - b.eval(x, th)).abs() < 1e-14);
    }
}

fn ship_model(dgm: f64, zeta: f64, omega_e: f64) -> ParametricRoll<SurfaceRestoring> {
    let s = synthetic_surface(GM0, dgm, PHI_V, LAMBDA, 1.0, 16).unwrap();
    ParametricRoll::new(
        SurfaceRestoring::new(&s).unwrap(),
        Damping::linear_ratio(zeta),
        omega_e,
        0.0,
    )
    .unwrap()
}

#[test]
fn dopri5_and_rk4_agree_on_parametric_roll() {
    let m = ship_model(0.45, 0.02, 2.0);
    let dopri = RunOptions {
        method: Method::Dopri5,
        tol: Tolerances::new(1e-11, 1e-13).unwrap(),
    };
    let rk4 = RunOptions {
        method: Method::Rk4 { h: 0.005 },
        ..dopri
    };
    let a = simulate(&m, [0.01, 0.0], 200.0, 0.5, &dopri).unwrap();
    let b = simulate(&m, [0.01, 0.0], 200.0, 0.5, &rk4).unwrap();
    assert_eq!(a.tau.len(), b.tau.len());
    let amax = a.x.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    assert!(amax > 0.1, "the roll grows from 0.01: {amax}");
    for (xa, xb) in a.x.iter().zip(&b.x) {
        assert!((xa - xb).abs() < 1e-6, "{xa} vs {xb}");
    }
}

#[test]
fn parametric_roll_grows_inside_the_tongue_and_decays_outside() {
    // Inside the principal tongue (Ω_e = 2, ΔGM/GM0 = 0.3 > 4ζ = 0.08):
    // a steady roll of finite amplitude below the vanishing angle.
    let opts = SteadyOptions::default();
    let inside = steady_amplitude(&ship_model(0.45, 0.02, 2.0), &opts).unwrap();
    assert!(!inside.capsized);
    assert!(
        inside.amplitude > 0.1 && inside.amplitude < 1.0,
        "{inside:?}"
    );
    assert!((inside.amplitude - inside.amplitude_first_half).abs() < 1e-3 * inside.amplitude);
    // Far outside the tongue (Ω_e = 3) the disturbance dies away.
    let outside = steady_amplitude(&ship_model(0.45, 0.02, 3.0), &opts).unwrap();
    assert!(outside.amplitude < 1e-6, "{outside:?}");
    // A huge GM variation with little damping rolls the ship past φ_v.
    let over = steady_amplitude(&ship_model(1.4, 0.005, 1.7), &opts).unwrap();
    assert!(over.capsized, "{over:?}");
    assert!(over.amplitude >= 1.0);
}
