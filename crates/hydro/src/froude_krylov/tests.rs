//! The divided differences of the exponential, by independent routes.

use super::exp_divided_difference as dd;
use num_complex::Complex64 as C;

fn close(a: C, b: C, tol: f64) -> bool {
    (a - b).norm() <= tol * b.norm().max(1e-300)
}

/// Newton's recursion, accurate for well-separated distinct points.
fn newton(z: &[C]) -> C {
    if z.len() == 1 {
        return z[0].exp();
    }
    let n = z.len() - 1;
    (newton(&z[1..]) - newton(&z[..n])) / (z[n] - z[0])
}

#[test]
fn distinct_points_match_newton_recursion() {
    let sets = [
        vec![C::new(0.1, 0.2), C::new(-0.3, 0.05), C::new(0.4, -0.6)],
        vec![
            C::new(2.0, 1.0),
            C::new(-1.5, 0.3),
            C::new(0.2, -2.5),
            C::new(3.1, 0.4),
        ],
        vec![C::new(-7.0, 3.0), C::new(1.0, -4.0), C::new(-2.0, 6.0)],
    ];
    for z in &sets {
        assert!(
            close(dd(z), newton(z), 1e-12),
            "{z:?}: {} vs {}",
            dd(z),
            newton(z)
        );
    }
}

#[test]
fn repeated_points_are_derivatives() {
    // exp[z, z] = e^z, exp[z, z, z] = e^z/2, exp[z, z, z, z] = e^z/6.
    for z in [C::new(0.3, -0.2), C::new(-4.0, 2.5), C::new(1.7, 0.0)] {
        assert!(close(dd(&[z, z]), z.exp(), 1e-13));
        assert!(close(dd(&[z, z, z]), z.exp() / 2.0, 1e-13));
        assert!(close(dd(&[z, z, z, z]), z.exp() / 6.0, 1e-13));
    }
    // exp[a, a, b] = (e^b − e^a − (b − a)e^a)/(b − a)².
    let (a, b) = (C::new(-2.0, 1.0), C::new(1.5, -0.5));
    let want = (b.exp() - a.exp() - (b - a) * a.exp()) / ((b - a) * (b - a));
    assert!(close(dd(&[a, a, b]), want, 1e-13));
}

#[test]
fn series_and_scaling_agree_across_the_switch() {
    // Points just inside and just outside |z| = 1 take the two routes; the
    // divided difference is smooth in z, so the two must meet.
    let base = [
        C::new(0.6, 0.7),
        C::new(-0.55, 0.2),
        C::new(0.1, -0.68),
        C::new(0.6, 0.7),
    ];
    let inside: Vec<C> = base.iter().map(|z| z * (0.999 / 0.922)).collect();
    let outside: Vec<C> = base.iter().map(|z| z * (1.001 / 0.922)).collect();
    let mid: Vec<C> = base.iter().map(|z| z * (1.0 / 0.922)).collect();
    // A first-order step from each side predicts the middle.
    let (di, dout, dm) = (dd(&inside), dd(&outside), dd(&mid));
    assert!(close((di + dout) / 2.0, dm, 1e-6), "{di} {dout} {dm}");
    assert!(close(di, dm, 1e-2) && close(dout, dm, 1e-2));
}

#[test]
fn shift_invariance() {
    // exp[z + c] = e^c·exp[z]: one point set far out, one near the origin.
    let z = [
        C::new(0.2, 0.1),
        C::new(-0.1, 0.3),
        C::new(0.05, -0.2),
        C::new(0.2, 0.1),
    ];
    let c = C::new(-5.0, 9.0);
    let shifted: Vec<C> = z.iter().map(|v| v + c).collect();
    assert!(close(dd(&shifted), c.exp() * dd(&z), 1e-12));
}

#[test]
fn the_fused_corner_series_is_the_closed_form_and_newton() {
    use super::corner_series;
    // Repeated points: exp[z, z, z] = e^z/2, exp[z, z, z, z] = e^z/6, at
    // reaches that take from 2 to 21 terms of the series.
    for r in [0.0, 1e-6, 1e-3, 0.05, 0.3, 0.7, 1.0] {
        let z = C::new(0.6, -0.8) * r;
        let (e, ej) = corner_series(&[z, z, z]).unwrap();
        assert!(close(e, z.exp() / 2.0, 1e-15), "{r}: {e}");
        for v in ej {
            assert!(close(v, z.exp() / 6.0, 1e-15), "{r}: {v}");
        }
    }
    // Distinct, well-separated points: Newton's recursion.
    let w = [C::new(0.5, 0.3), C::new(-0.4, 0.6), C::new(0.1, -0.7)];
    let (e, ej) = corner_series(&w).unwrap();
    assert!(close(e, newton(&w), 1e-12), "{e} vs {}", newton(&w));
    for (j, v) in ej.iter().enumerate() {
        // exp[w0, w1, w2, w_j] by the confluent limit of Newton's recursion:
        // the general route (itself checked against Newton above).
        let want = dd(&[w[0], w[1], w[2], w[j]]);
        assert!(close(*v, want, 1e-14), "{j}: {v} vs {want}");
    }
    // Beyond |w| = 1 the series is not used.
    assert!(corner_series(&[C::new(1.01, 0.0), C::new(0.0, 0.0), C::new(0.0, 0.0)]).is_none());
}
