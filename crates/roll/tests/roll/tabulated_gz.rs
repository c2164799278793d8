//! A tabulated GZ curve must give the dynamics of the curve it samples.
//!
//! R(x) = sin(πx)/π (φ_v = 60°, tabulated every degree to 120°) against the
//! same R as its Taylor polynomial to degree 31 (error < 1e-15 on |x| ≤ 2):
//! the shooting wedge, the most sensitive consumer of R (Floquet multipliers
//! of the half-period map, located along a continuation), must agree.

use capsize_roll::wedge::{ResponseMethod, WedgeOptions, wedge};
use capsize_roll::{Model, Polynomial, Restoring, TabulatedGz};
use std::f64::consts::PI;

fn sine_models() -> (Model, Model) {
    // Taylor coefficients of sin(πx)/π: (−1)^k π^(2k) / (2k + 1)!.
    let mut c = vec![0.0; 32];
    let mut term = 1.0;
    for k in 0..16 {
        if k > 0 {
            term *= -PI * PI / ((2 * k) as f64 * (2 * k + 1) as f64);
        }
        c[2 * k + 1] = term;
    }
    let phi_v = 60f64.to_radians();
    let deg: Vec<f64> = (0..=120).map(f64::from).collect();
    let gz: Vec<f64> = deg
        .iter()
        .map(|d| phi_v * (PI * d.to_radians() / phi_v).sin() / PI)
        .collect();
    let mut poly = Model::symmetric_cubic(0.05, 0.0, 0.8).unwrap();
    poly.restoring = Restoring::Polynomial(Polynomial::new(c).unwrap());
    let mut tab = poly.clone();
    tab.restoring = Restoring::Tabulated(TabulatedGz::from_gz(&deg, &gz, 1.0).unwrap());
    (poly, tab)
}

#[test]
fn shooting_wedge_of_a_tabulated_curve_matches_the_analytic_one() {
    let (poly, tab) = sine_models();
    let opts = WedgeOptions {
        f_max: 0.4,
        ..WedgeOptions::default()
    };
    let omegas: Vec<f64> = (0..9).map(|i| 0.7 + 0.025 * i as f64).collect();
    let a = wedge(&poly, ResponseMethod::Shooting, &omegas, &opts).unwrap();
    let b = wedge(&tab, ResponseMethod::Shooting, &omegas, &opts).unwrap();
    for (p, q) in a.points.iter().zip(&b.points) {
        let (fp, fq) = (p.f.unwrap(), q.f.unwrap());
        assert!(
            (fp - fq).abs() < 1e-6,
            "Ω = {}: analytic F = {fp}, tabulated F = {fq}",
            p.omega
        );
        let (ap, aq) = (p.f_fold.unwrap(), q.f_fold.unwrap());
        assert!(
            (ap - aq).abs() < 1e-6,
            "Ω = {}: folds {ap} vs {aq}",
            p.omega
        );
    }
}
