//! The separatrix's check of R(0) = 0 is relative to the curve's scale: a
//! GZ table whose upright value is rounding (1e-11 m) has its separatrix and
//! the same Melnikov threshold as the exact table, while an upright heeling
//! moment (a list) is refused with a message naming the tolerance.

use capsize_roll::melnikov::Melnikov;
use capsize_roll::separatrix::{R0_TOLERANCE, Separatrix};
use capsize_roll::{Damping, Forcing, Model, Restoring, TabulatedGz};

/// GZ = GM·sin φ·(1 − (φ/φ_v)²)·… : a smooth softening curve with φ_v = 70°,
/// tabulated every degree over 0–90°, GZ(0) = `gz0`.
fn table(gz0: f64) -> (Vec<f64>, Vec<f64>) {
    let phi_v = 70f64.to_radians();
    let heel: Vec<f64> = (0..=90).map(f64::from).collect();
    let mut gz: Vec<f64> = heel
        .iter()
        .map(|d| {
            let p = d.to_radians();
            0.9 * p.sin() * (1.0 - (p / phi_v).powi(2))
        })
        .collect();
    gz[0] = gz0;
    (heel, gz)
}

fn restoring(gz0: f64) -> Restoring {
    let (heel, gz) = table(gz0);
    Restoring::Tabulated(TabulatedGz::from_gz(&heel, &gz, 0.9).unwrap())
}

fn model(r: Restoring) -> Model {
    Model::new(
        r,
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap()
}

#[test]
fn rounding_in_gz0_keeps_the_separatrix_and_its_threshold() {
    // 1.8e-11 m, the upright GZ a hull's sums leave (the figure).
    let exact = Separatrix::new(&restoring(0.0)).unwrap();
    let rounded = Separatrix::new(&restoring(1.8e-11)).unwrap();
    assert_eq!(
        std::mem::discriminant(&exact.kind),
        std::mem::discriminant(&rounded.kind)
    );
    // A perturbation of R by 1e-11/(GM·φ_v) moves E_s by about as much.
    assert!(
        (exact.energy - rounded.energy).abs() < 1e-8 * exact.energy.abs(),
        "{} vs {}",
        exact.energy,
        rounded.energy
    );
    let (m0, m1) = (
        Melnikov::new(&model(restoring(0.0))).unwrap(),
        Melnikov::new(&model(restoring(1.8e-11))).unwrap(),
    );
    for om in [0.6, 0.9, 1.2] {
        let (a, b) = (m0.threshold(om).unwrap(), m1.threshold(om).unwrap());
        assert!((a - b).abs() < 1e-7 * a.abs(), "Ω = {om}: {a} vs {b}");
    }
}

#[test]
fn an_upright_heeling_moment_is_refused_relative_to_the_scale() {
    // max|R| over |x| ≤ 1 of this curve is about 0.4 (R = GZ/(GM·φ_v)): a
    // GZ(0) of 1e-3 m is 2e-3 of it, far above the tolerance.
    const { assert!(R0_TOLERANCE <= 1e-6) };
    let e = Separatrix::new(&restoring(1e-3)).unwrap_err().to_string();
    assert!(e.contains("R(0)") && e.contains("scale"), "{e}");
    // The same relative offset on a curve ten times larger is refused too,
    // and a rounding-sized one on a curve a million times smaller passes:
    // the check scales with the curve, not in absolute terms.
    let scaled = |k: f64, gz0: f64| {
        let (heel, mut gz) = table(0.0);
        gz.iter_mut().for_each(|g| *g *= k);
        gz[0] = gz0;
        Restoring::Tabulated(TabulatedGz::from_gz(&heel, &gz, 0.9 * k).unwrap())
    };
    assert!(Separatrix::new(&scaled(10.0, 1e-2)).is_err());
    assert!(Separatrix::new(&scaled(1e-6, 1e-17)).is_ok());
}
