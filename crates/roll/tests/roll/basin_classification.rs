//! Safe basins and integrity measures checked by independent routes: the
//! energy region of the potential well, symmetry, the adaptive reference
//! integrator, thread-count invariance and the trend of GIM with F.

use capsize_roll::Model;
use capsize_roll::basin::{Basin, BasinOptions, Monitor, Well, Window, compute_basin};
use capsize_roll::batch::Class;
use capsize_roll::integrity::{IntegrityPoint, integrity_sweep};
use std::sync::atomic::AtomicBool;

fn basin(model: &Model, opts: &BasinOptions) -> Basin {
    compute_basin(model, opts, Monitor::none()).expect("basin")
}

/// Whether cell k of `b` has a 4-neighbour of another class (a boundary cell).
fn on_boundary(b: &Basin, k: usize) -> bool {
    let (nx, nv) = (b.window.nx, b.window.nv);
    let (i, j) = (k % nx, k / nx);
    let c = b.classes[k];
    let mut n = vec![];
    if i > 0 {
        n.push(k - 1);
    }
    if i + 1 < nx {
        n.push(k + 1);
    }
    if j > 0 {
        n.push(k - nx);
    }
    if j + 1 < nv {
        n.push(k + nx);
    }
    n.into_iter().any(|q| b.classes[q] != c)
}

#[test]
fn unforced_undamped_basin_is_the_energy_region_of_the_well() {
    // ẍ + x − x² = 0: safe iff x < 1 and ẋ²/2 + x²/2 − x³/3 < 1/6.
    let m = Model::escape(0.0, 0.0, 1.0).unwrap();
    let w = Window::new((-1.0, 1.2), (-1.0, 1.0), 111, 101).unwrap();
    let mut o = BasinOptions::new(w);
    o.cycles = 8;
    let b = basin(&m, &o);
    let well = Well::of(&m).unwrap();
    let (dx, dv) = w.cell_size();
    let d = (dx * dx + dv * dv).sqrt();
    let mut mismatched = 0;
    let mut inside = 0;
    for k in 0..w.len() {
        let [x, v] = w.centre_of(k);
        // The energy by its closed form, independent of the model code.
        let e = 0.5 * v * v + 0.5 * x * x - x * x * x / 3.0;
        let in_well = x < 1.0 && e < 1.0 / 6.0;
        assert_eq!(in_well, well.in_energy_region(&m, [x, v]));
        inside += usize::from(in_well);
        let safe = b.classes[k] == Class::Safe as u8;
        if safe != in_well {
            mismatched += 1;
            // Within a cell of the separatrix: |E − E_s| <= |∇E|·d + d².
            let grad = ((x - x * x).powi(2) + v * v).sqrt();
            assert!(
                (e - 1.0 / 6.0).abs() <= grad * d + d * d,
                "cell ({x}, {v}) safe={safe} E={e}"
            );
        }
    }
    assert!(inside > 1000);
    assert!(mismatched * 50 < inside, "{mismatched} of {inside}");
    // The unforced attractor is the equilibrium itself.
    assert_eq!(b.attractor, Some([0.0, 0.0]));
    // LIM0: the distance from the origin to the separatrix, found here by
    // bisection along rays of E(r cos θ, r sin θ) = 1/6.
    let energy = |x: f64, v: f64| 0.5 * v * v + 0.5 * x * x - x * x * x / 3.0;
    let mut r_min = f64::INFINITY;
    for a in 0..3600 {
        let th = a as f64 * std::f64::consts::TAU / 3600.0;
        let (c, s) = (th.cos(), th.sin());
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if energy(mid * c, mid * s) < 1.0 / 6.0 && mid * c < 1.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        r_min = r_min.min(lo);
    }
    assert!((b.lim() - r_min).abs() <= d, "LIM {} vs {r_min}", b.lim());
}

#[test]
fn damping_keeps_the_whole_energy_region_safe() {
    // Energy only decreases without forcing, so no cell of the well escapes.
    let m = Model::symmetric_cubic(0.05, 0.0, 0.9).unwrap();
    let w = Window::new((-1.5, 1.5), (-1.0, 1.0), 81, 61).unwrap();
    let b = basin(&m, &BasinOptions::new(w));
    let well = Well::of(&m).unwrap();
    let mut extra = 0;
    for k in 0..w.len() {
        let y = w.centre_of(k);
        let safe = b.classes[k] == Class::Safe as u8;
        if well.in_energy_region(&m, y) {
            assert!(safe, "{y:?}");
        } else if safe {
            extra += 1;
        }
    }
    assert!(
        extra > 0,
        "damping captures some trajectories above the saddle energy"
    );
    // Unforced and damped, the only attractor is the equilibrium: after
    // N = 16 cycles (τ ≈ 112, decay e^{−ζτ} ≈ 0.004) nearly every safe cell
    // has settled onto it.
    assert_eq!(b.attractor, Some([0.0, 0.0]));
    let safe = b.counts()[0];
    let settled: usize = b.on_main_attractor.iter().map(|&u| usize::from(u)).sum();
    assert!(settled * 100 > 95 * safe, "{settled} of {safe}");
    for k in 0..w.len() {
        assert!(b.on_main_attractor[k] == 0 || b.classes[k] == Class::Safe as u8);
    }
}

fn mirror(b: &Basin, k: usize) -> usize {
    let (nx, nv) = (b.window.nx, b.window.nv);
    let (i, j) = (k % nx, k / nx);
    (nv - 1 - j) * nx + (nx - 1 - i)
}

fn swapped(c: u8) -> u8 {
    match c {
        1 => 2,
        2 => 1,
        c => c,
    }
}

#[test]
fn symmetric_model_gives_a_symmetric_basin() {
    let w = Window::new((-1.4, 1.4), (-1.0, 1.0), 71, 61).unwrap();
    let o = BasinOptions::new(w);
    // Unforced: (x, ẋ) → (−x, −ẋ) maps the basin onto itself, sides swapped,
    // bit for bit (the arithmetic is odd in the state).
    let m0 = Model::symmetric_cubic(0.05, 0.0, 0.9).unwrap();
    let b0 = basin(&m0, &o);
    for k in 0..w.len() {
        assert_eq!(b0.classes[k], swapped(b0.classes[mirror(&b0, k)]));
    }
    assert!(b0.counts()[1] > 0 && b0.counts()[1] == b0.counts()[2]);
    // Forced: the symmetry also shifts time by T/2, mapping the basin at
    // phase ψ0 onto the one at ψ0 + π. Rounding may differ in the last bit,
    // which only a boundary cell can feel.
    let m1 = Model::symmetric_cubic(0.05, 0.1, 0.9).unwrap();
    let mut m2 = m1.clone();
    m2.forcing.psi0 = std::f64::consts::PI;
    let (b1, b2) = (basin(&m1, &o), basin(&m2, &o));
    let mut diff = 0;
    for k in 0..w.len() {
        if b1.classes[k] != swapped(b2.classes[mirror(&b2, k)]) {
            diff += 1;
            assert!(on_boundary(&b1, k));
        }
    }
    assert!(diff * 200 < w.len(), "{diff} cells differ");
    assert!(b1.counts()[1] > 0 && b1.counts()[2] > 0);
}

#[test]
fn fixed_step_basin_agrees_with_the_adaptive_reference_except_at_boundary_cells() {
    // The bench case: escape equation, 2ζ = 0.1, Ω = 0.85, F = 0.07.
    let m = Model::escape(0.05, 0.07, 0.85).unwrap();
    let w = Window::new((-1.0, 1.2), (-1.0, 1.0), 67, 61).unwrap();
    let fixed = BasinOptions::new(w);
    let mut adaptive = fixed;
    adaptive.tolerance = Some((1e-10, 1e-12));
    let bf = basin(&m, &fixed);
    let ba = basin(&m, &adaptive);
    let mut diff = 0;
    for k in 0..w.len() {
        if bf.classes[k] != ba.classes[k] {
            diff += 1;
            assert!(
                on_boundary(&ba, k),
                "interior cell {:?} differs",
                w.centre_of(k)
            );
        }
    }
    assert!(diff * 100 < w.len(), "{diff} cells differ");
    let (s, c) = (ba.counts()[0], ba.counts()[1]);
    assert!(s > 500 && c > 500);
    // The cycle of capsize agrees too, except at a boundary cell.
    let same_cycle = (0..w.len())
        .filter(|&k| bf.capsize_cycle[k] == ba.capsize_cycle[k])
        .count();
    assert!(same_cycle * 100 > 97 * w.len());
}

#[test]
fn results_are_identical_with_one_and_two_threads() {
    let m = Model::escape(0.05, 0.07, 0.85).unwrap();
    let w = Window::new((-1.0, 1.2), (-1.0, 1.0), 97, 83).unwrap();
    let o = BasinOptions::new(w);
    let run = |k| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(k)
            .build()
            .unwrap()
            .install(|| basin(&m, &o))
    };
    let (b1, b2) = (run(1), run(2));
    assert_eq!(b1.classes, b2.classes);
    assert_eq!(b1.capsize_cycle, b2.capsize_cycle);
    assert_eq!(
        b1.attractor.map(|p| p.map(f64::to_bits)),
        b2.attractor.map(|p| p.map(f64::to_bits))
    );
    assert!(b1.counts()[0] > 0 && b1.counts()[1] > 0);
}

#[test]
fn gim_decreases_monotonically_at_small_forcing() {
    // At one phase ψ0 the safe area changes linearly in F with a sign set by
    // ψ0 (F → −F is ψ0 → ψ0 + π), so a single-phase GIM may first rise. The
    // linear terms cancel in the mean over phases ψ0, ψ0 + π/2, ψ0 + π,
    // ψ0 + 3π/2, whose trend is the erosion: strictly decreasing.
    let w = Window::new((-1.0, 1.2), (-1.0, 1.0), 121, 111).unwrap();
    let o = BasinOptions::new(w);
    let forcings = [0.0, 0.02, 0.04, 0.06];
    let mut mean = [0.0; 4];
    let mut lim_at_pi = vec![];
    for q in 0..4 {
        let mut m = Model::escape(0.05, 0.0, 0.85).unwrap();
        m.forcing.psi0 = q as f64 * std::f64::consts::FRAC_PI_2;
        let mut pts: Vec<IntegrityPoint> = vec![];
        integrity_sweep(
            &m,
            &[0.85],
            &forcings,
            &o,
            Monitor::none(),
            &|_, _| false,
            &mut |p| {
                pts.push(p);
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(pts.len(), forcings.len());
        assert_eq!(pts[0].gim, 1.0);
        assert_eq!(pts[0].lim_normalized, 1.0);
        for (k, p) in pts.iter().enumerate() {
            mean[k] += 0.25 * p.gim;
        }
        if q == 2 {
            lim_at_pi = pts.iter().map(|p| p.lim_normalized).collect();
        }
        if q == 1 {
            // Resuming (the first points done) reproduces the rest bit for bit.
            let mut rest: Vec<IntegrityPoint> = vec![];
            integrity_sweep(
                &m,
                &[0.85],
                &forcings,
                &o,
                Monitor::none(),
                &|_, i| i < 2,
                &mut |p| {
                    rest.push(p);
                    Ok(())
                },
            )
            .unwrap();
            assert_eq!(&rest[..], &pts[2..]);
        }
    }
    for k in 1..4 {
        assert!(mean[k] < mean[k - 1], "phase-mean GIM {mean:?}");
    }
    for k in 1..4 {
        assert!(
            lim_at_pi[k] < lim_at_pi[k - 1],
            "LIM at psi0 = pi: {lim_at_pi:?}"
        );
    }
}

#[test]
fn a_raised_cancel_flag_interrupts() {
    let m = Model::escape(0.05, 0.07, 0.85).unwrap();
    let w = Window::new((-1.0, 1.2), (-1.0, 1.0), 50, 50).unwrap();
    let cancel = AtomicBool::new(true);
    let mon = Monitor {
        cancel: &cancel,
        progress: &|_| {},
    };
    assert_eq!(
        compute_basin(&m, &BasinOptions::new(w), mon).unwrap_err(),
        capsize_roll::RollError::Interrupted
    );
}
