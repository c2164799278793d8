//! Safe basins under parametric excitation: no variation gives the fixed
//! restoring's basin bit for bit; in the Mathieu case (the symmetric cubic
//! with its stiffness pumped, (1 + h·cos Ωτ)·x − x³) the basin of the
//! upright state is lost inside the Ince–Strutt tongue, as the Floquet
//! multipliers of the damped Mathieu equation place it, and kept outside.

use capsize_roll::basin::{BasinOptions, Monitor, Window, compute_basin};
use capsize_roll::parametric::basin::parametric_basin;
use capsize_roll::parametric::mathieu::{DampedMathieu, tight_tolerances};
use capsize_roll::parametric::varying::{
    HillPolynomial, ParametricRoll, SurfaceRestoring, VaryingRestoring, synthetic_surface,
};
use capsize_roll::{Damping, Forcing, Model, Restoring};

const ZETA: f64 = 0.05;

fn opts(n: usize, cycles: u32) -> BasinOptions {
    BasinOptions {
        cycles,
        attractor_cycles: 40,
        ..BasinOptions::new(Window::new((-0.8, 0.8), (-0.8, 0.8), n, n).unwrap())
    }
}

fn pumped(h: f64, omega: f64, theta0: f64) -> ParametricRoll<HillPolynomial> {
    ParametricRoll::new(
        HillPolynomial::new(h, -1.0, 0.0).unwrap(),
        Damping::linear_ratio(ZETA),
        omega,
        theta0,
    )
    .unwrap()
}

#[test]
fn no_variation_is_the_fixed_basin_bit_for_bit() {
    let omega = 1.3;
    let f = Forcing {
        f: 0.12,
        omega,
        psi0: 0.4,
    };
    let o = opts(48, 12);
    let p = parametric_basin(
        &pumped(0.0, omega, 0.9).with_forcing(f).unwrap(),
        &o,
        Monitor::none(),
    )
    .unwrap();
    let m = Model::new(
        Restoring::Polynomial(capsize_roll::Polynomial::symmetric_cubic()),
        Damping::linear_ratio(ZETA),
        0.0,
        f,
    )
    .unwrap();
    let b = compute_basin(&m, &o, Monitor::none()).unwrap();
    assert_eq!(p.basin.classes, b.classes);
    assert_eq!(p.basin.capsize_cycle, b.capsize_cycle);
    assert_eq!(p.basin.on_main_attractor, b.on_main_attractor);
    assert_eq!(
        p.basin.attractor.map(|a| a.map(f64::to_bits)),
        b.attractor.map(|a| a.map(f64::to_bits))
    );
    assert_eq!(p.basin.bounds, b.bounds);
    // The forcing capsizes some cells: the comparison is not of empty sets.
    let caps = b.classes.iter().filter(|&&c| c != 0).count();
    assert!(caps > 0 && caps < b.classes.len(), "{caps}");

    // A GZ surface that does not vary over the passage: the tabulated
    // mean curve's basin, bit for bit.
    let s = synthetic_surface(1.0, 0.0, 70.0, 100.0, 5.0, 8).unwrap();
    let r = SurfaceRestoring::new(&s).unwrap();
    let mean = r.mean_curve();
    let roll = ParametricRoll::new(r, Damping::linear_ratio(ZETA), omega, 0.3)
        .unwrap()
        .with_forcing(f)
        .unwrap();
    let p = parametric_basin(&roll, &o, Monitor::none()).unwrap();
    let m = Model::new(
        Restoring::Tabulated(mean),
        Damping::linear_ratio(ZETA),
        0.0,
        f,
    )
    .unwrap();
    let b = compute_basin(&m, &o, Monitor::none()).unwrap();
    assert_eq!(p.basin.classes, b.classes);
    assert_eq!(p.basin.capsize_cycle, b.capsize_cycle);
}

/// The tabulated restoring at a phase is the surface's R(x, θ).
#[test]
fn a_phase_of_the_surface_is_its_restoring() {
    let s = synthetic_surface(1.2, 0.5, 65.0, 100.0, 2.0, 16).unwrap();
    let r = SurfaceRestoring::new(&s).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..13 {
        let th = 0.5 * k as f64;
        let t = r.at_phase(th);
        for i in -50..=50 {
            let x = 0.02 * i as f64;
            worst = worst.max((t.eval(x) - r.eval(x, th)).abs());
        }
    }
    assert!(worst < 1e-12, "{worst}");
}

#[test]
fn the_upright_basin_is_lost_only_inside_the_tongue() {
    let h = 0.4;
    let tol = tight_tolerances();
    // ẍ + 2ζẋ + (1 + h·cos Ωt)·x = 0 in τ = Ωt: δ = 1/Ω², ε = h/Ω²,
    // damping ratio ζ/Ω.
    let unstable = |omega: f64| {
        DampedMathieu::new(1.0 / (omega * omega), h / (omega * omega), ZETA / omega)
            .unwrap()
            .floquet(&tol)
            .unwrap()
            .is_unstable()
    };
    let o = opts(32, 40);
    let fraction = |h: f64, omega: f64| {
        let p = parametric_basin(&pumped(h, omega, 0.0), &o, Monitor::none()).unwrap();
        (p.upright_fraction(), p)
    };
    for omega in [2.0, 1.95, 2.08] {
        assert!(
            unstable(omega),
            "Ω = {omega} is inside the principal tongue"
        );
        let (f, p) = fraction(h, omega);
        assert!(f < 0.01, "Ω = {omega}: {f} of the cells end upright");
        assert!(
            (0..p.upright.len()).all(|k| p.upright[k] == 0
                || o.window.centre_of(k)[0].hypot(o.window.centre_of(k)[1]) >= 0.3),
            "Ω = {omega}: a cell near upright ends upright"
        );
        // The cells near upright grow into parametric roll (the cubic
        // softens it out of the tongue) rather than capsize: still safe.
        let c = o.window.nx / 2;
        let k = c * o.window.nx + c;
        assert_eq!(p.basin.classes[k], 0, "the cell next to upright");
    }
    // Outside the tongue the upright state keeps a neighbourhood: every
    // cell within 0.3 of upright ends there. Above the tongue (Ω > 2) the
    // basin is kept but for its edge by the separatrix; below it the softening cubic bends the
    // parametric resonance down to Ω/2 = ω(a) ≈ 1 − 3a²/8, reached at
    // a ≈ 0.73 for Ω = 1.6, and large-amplitude parametric roll erodes the
    // basin from outside (the subcritical branch), not near upright.
    for omega in [1.6, 2.5, 3.0] {
        assert!(!unstable(omega), "Ω = {omega} is outside the tongues");
        let (f0, _) = fraction(0.0, omega);
        let (f, p) = fraction(h, omega);
        eprintln!("Ω = {omega}: upright fraction {f} pumped, {f0} unpumped");
        // Unpumped, the upright basin is the well inside the separatrix
        // (about 80% of this window) less its slowest cells.
        assert!(f0 > 0.7, "Ω = {omega}: unpumped {f0}");
        for (k, &u) in p.upright.iter().enumerate() {
            let c = o.window.centre_of(k);
            if c[0].hypot(c[1]) < 0.3 {
                assert_eq!(u, 1, "Ω = {omega}: cell {c:?} does not end upright");
            }
        }
        if omega > 2.0 {
            // Only the outermost cells, by the separatrix the pumping
            // perturbs, are lost: under 15% of the basin (7% at Ω = 2.5).
            assert!(f > 0.85 * f0, "Ω = {omega}: {f} against {f0} unpumped");
        } else {
            assert!(f < f0, "Ω = {omega}: the subcritical erosion is missing");
        }
    }
}
