//! The criteria's angles refined on an exact curve behind a 1° table: on a
//! closed-form GZ the refined θ0, θ(lw2), θc, GZ_max's angle and the angle
//! of vanishing stability match the curve's own roots and maximum (found
//! here by bisection and golden section of the formula), while the table's
//! interpolant alone is visibly off.

use capsize_hydro::Result;
use capsize_hydro::exact::{ExactCurve, stability_range};
use capsize_hydro::weather::{Bilge, WeatherInputs, weather_criterion, weather_criterion_exact};

/// GZ = A·sin 2φ + C·sin 4φ: rises, peaks, falls through zero at 90°.
struct Formula {
    a: f64,
    c: f64,
}

impl Formula {
    fn at(&self, p: f64) -> f64 {
        self.a * (2.0 * p).sin() + self.c * (4.0 * p).sin()
    }
}

fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    loop {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            return m;
        }
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
}

impl ExactCurve for Formula {
    fn gz(&self, phi: f64) -> Result<f64> {
        Ok(self.at(phi))
    }
    fn root(&self, lever: f64, a: (f64, f64), b: (f64, f64)) -> Result<f64> {
        Ok(bisect(|p| self.at(p) - lever, a.0, b.0))
    }
    fn maximum(&self, a: f64, b: f64) -> Result<(f64, f64)> {
        // The maximum is where the slope 2A·cos 2φ + 4C·cos 4φ vanishes.
        let d = |p: f64| 2.0 * self.a * (2.0 * p).cos() + 4.0 * self.c * (4.0 * p).cos();
        let x = bisect(d, a, b);
        Ok((x, self.at(x)))
    }
}

fn inputs(f: &Formula, lw1: f64) -> WeatherInputs {
    let heels_deg: Vec<f64> = (0..=90).map(f64::from).collect();
    let gz_m = heels_deg.iter().map(|h| f.at(h.to_radians())).collect();
    WeatherInputs {
        heels_deg,
        gz_m,
        lw1_m: lw1,
        flooding_angle_deg: None,
        deck_immersion_deg: None,
        breadth_m: 20.0,
        draught_m: 7.0,
        block_coefficient: 0.6,
        length_wl_m: 120.0,
        kg_m: 8.0,
        gm_m: 2.0 * f.a + 4.0 * f.c,
        bilge: Bilge::Round,
    }
}

#[test]
fn the_weather_intercepts_are_the_exact_curve_s_roots() {
    let f = Formula { a: 0.5, c: 0.1 };
    let lw1 = 0.3;
    let inp = inputs(&f, lw1);
    let exact = weather_criterion_exact(&inp, None, &f).unwrap();
    let table = weather_criterion(&inp).unwrap();
    assert!(exact.intercepts_exact && !table.intercepts_exact);
    // lw2 = 0.45 crosses the curve on either side of its maximum (θc the
    // second time, past 50° here).
    let top = f.maximum(0.3, 0.9).unwrap().0;
    let theta0 = bisect(|p| f.at(p) - lw1, 0.0, top).to_degrees();
    let cross = bisect(|p| f.at(p) - 1.5 * lw1, 0.0, top).to_degrees();
    let theta_c = bisect(|p| f.at(p) - 1.5 * lw1, top, 1.5).to_degrees();
    let got = [
        exact.theta0_deg.unwrap(),
        exact.theta_lw2_deg.unwrap(),
        exact.theta_c_deg.unwrap(),
    ];
    for (g, want) in got.iter().zip([theta0, cross, theta_c]) {
        assert!((g - want).abs() < 1e-10, "{g} against {want}");
    }
    // The interpolant alone misses by more than the refinement's tolerance.
    let t = [
        table.theta0_deg.unwrap(),
        table.theta_lw2_deg.unwrap(),
        table.theta_c_deg.unwrap(),
    ];
    assert!(
        t.iter().zip(&got).any(|(a, b)| (a - b).abs() > 1e-7),
        "{t:?} {got:?}"
    );
    // θ2 = min(50°, θc) with no θf.
    assert_eq!(exact.theta2_deg, Some(exact.theta_c_deg.unwrap().min(50.0)));
}

#[test]
fn gz_max_and_the_vanishing_angle_are_the_exact_curve_s() {
    let f = Formula { a: 0.5, c: 0.1 };
    let heels: Vec<f64> = (0..=120).map(f64::from).collect();
    let gz: Vec<f64> = heels.iter().map(|h| f.at(h.to_radians())).collect();
    let r = stability_range(&heels, &gz, 0.0, &f).unwrap().unwrap();
    // Closed forms: the slope 2A·cos 2φ + 4C·cos 4φ = 0 with cos 4φ =
    // 2cos²2φ − 1 is a quadratic in u = cos 2φ: 8C·u² + 2A·u − 4C = 0.
    let (a, c) = (f.a, f.c);
    let u = (-2.0 * a + (4.0 * a * a + 128.0 * c * c).sqrt()) / (16.0 * c);
    let phi_max = 0.5 * u.acos();
    assert!((r.angle_gz_max_deg - phi_max.to_degrees()).abs() < 1e-6);
    assert!((r.gz_max_m - f.at(phi_max)).abs() < 1e-14);
    // GZ = sin 2φ·(A + 2C·cos 2φ) vanishes first after the maximum at 90°.
    assert!((r.angle_vanishing_deg.unwrap() - 90.0).abs() < 1e-10);
    // No positive GZ: none.
    let neg: Vec<f64> = gz.iter().map(|g| -g.abs() - 0.01).collect();
    assert!(stability_range(&heels, &neg, 0.0, &f).unwrap().is_none());
}
