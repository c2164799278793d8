//! The adaptive (DOPRI5) lanes against the scalar adaptive integrator: every
//! lane's outcome is bitwise the scalar one, whatever the lane width.

use capsize_roll::basin::adaptive_outcome;
use capsize_roll::batch::TrajectoryEnd;
use capsize_roll::batch::adaptive::AdaptiveBatch;
use capsize_roll::integrate::Tolerances;
use capsize_roll::{Model, Restoring, TabulatedGz};

fn grid(n: usize, x: (f64, f64), v: (f64, f64)) -> Vec<[f64; 2]> {
    let mut pts = Vec::new();
    for i in 0..n {
        for j in 0..n {
            pts.push([
                x.0 + (x.1 - x.0) * (i as f64 + 0.5) / n as f64,
                v.0 + (v.1 - v.0) * (j as f64 + 0.5) / n as f64,
            ]);
        }
    }
    pts
}

fn lanes<const L: usize>(b: &AdaptiveBatch, pts: &[[f64; 2]], cycles: u32) -> Vec<TrajectoryEnd> {
    let mut out = vec![None; pts.len()];
    b.run::<L>(
        pts.len(),
        cycles,
        |k| pts[k],
        |k, r| out[k] = Some(r.unwrap()),
    );
    out.into_iter().map(|o| o.unwrap()).collect()
}

fn check(model: &Model, bounds: (f64, f64), pts: &[[f64; 2]], cycles: u32, tol: Tolerances) {
    let scalar: Vec<TrajectoryEnd> = pts
        .iter()
        .map(|&y| adaptive_outcome(model, y, cycles, bounds, &tol).unwrap())
        .collect();
    let b = AdaptiveBatch::new(model, bounds, tol).unwrap();
    let (w8, w3, w1) = (
        lanes::<8>(&b, pts, cycles),
        lanes::<3>(&b, pts, cycles),
        lanes::<1>(&b, pts, cycles),
    );
    for (k, s) in scalar.iter().enumerate() {
        for (w, got) in [(8, &w8[k]), (3, &w3[k]), (1, &w1[k])] {
            assert_eq!(got.class, s.class, "point {k} {:?}, width {w}", pts[k]);
            assert_eq!(got.cycle, s.cycle, "point {k}, width {w}");
            assert_eq!(
                got.end[0].to_bits(),
                s.end[0].to_bits(),
                "point {k}, width {w}"
            );
            assert_eq!(
                got.end[1].to_bits(),
                s.end[1].to_bits(),
                "point {k}, width {w}"
            );
        }
    }
    // The grid must exercise both ends: some safe, some capsized.
    let capsized = scalar.iter().filter(|o| o.class.is_capsized()).count();
    assert!(
        capsized > 0 && capsized < scalar.len(),
        "{capsized} of {}",
        scalar.len()
    );
}

#[test]
fn escape_equation_lanes_are_the_scalar_trajectories() {
    let model = Model::escape(0.05, 0.08, 0.85).unwrap();
    let pts = grid(14, (-0.8, 1.1), (-0.8, 0.8));
    check(
        &model,
        (-1.5, 1.5),
        &pts,
        6,
        Tolerances::new(1e-8, 1e-10).unwrap(),
    );
}

#[test]
fn tabulated_curve_lanes_are_the_scalar_trajectories() {
    // A sine-shaped GZ table (vanishing at 60°), symmetric: both sides capsize.
    let deg: Vec<f64> = (0..=120).map(f64::from).collect();
    let phi_v = 60f64.to_radians();
    let gz: Vec<f64> = deg
        .iter()
        .map(|d| {
            phi_v * (std::f64::consts::PI * d.to_radians() / phi_v).sin() / std::f64::consts::PI
        })
        .collect();
    let mut model = Model::symmetric_cubic(0.05, 0.12, 0.9).unwrap();
    model.restoring = Restoring::Tabulated(TabulatedGz::from_gz(&deg, &gz, 1.0).unwrap());
    let pts = grid(10, (-1.2, 1.2), (-1.0, 1.0));
    check(
        &model,
        (-1.6, 1.6),
        &pts,
        4,
        Tolerances::new(1e-7, 1e-9).unwrap(),
    );
}

#[test]
fn zero_cycles_and_bad_settings() {
    let model = Model::escape(0.05, 0.08, 0.85).unwrap();
    let tol = Tolerances::new(1e-8, 1e-10).unwrap();
    assert!(AdaptiveBatch::new(&model, (1.0, -1.0), tol).is_err());
    assert!(AdaptiveBatch::new(&model, (f64::NAN, 1.0), tol).is_err());
    let b = AdaptiveBatch::new(&model, (-1.5, 1.5), tol).unwrap();
    let pts = [[0.1, 0.0], [2.0, 0.0], [f64::NAN, 0.0]];
    let mut seen = Vec::new();
    b.run::<4>(
        pts.len(),
        0,
        |k| pts[k],
        |k, r| seen.push((k, r.unwrap().class.is_capsized())),
    );
    seen.sort();
    assert_eq!(seen, [(0, false), (1, true), (2, true)]);
}

/// A tolerance basin (the lanes since issue 21) has every cell's class and
/// capsize cycle of the scalar `adaptive_outcome`, identically on one and on
/// two threads; so has an integrity map with a tolerance.
#[test]
fn tolerance_basins_and_integrity_maps_are_the_scalar_cells_on_any_thread_count() {
    use capsize_roll::basin::{BasinOptions, Monitor, Window, compute_basin, resolve_bounds};
    use capsize_roll::integrity::{IntegrityPoint, integrity_sweep};
    let model = Model::escape(0.05, 0.08, 0.85).unwrap();
    // 41 × 31 = 1271 cells: two tiles of 1024, so two threads share them.
    let w = Window::new((-0.8, 1.1), (-0.8, 0.8), 41, 31).unwrap();
    let mut opts = BasinOptions::new(w);
    opts.cycles = 6;
    opts.tolerance = Some((1e-8, 1e-10));
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let one = pool(1).install(|| compute_basin(&model, &opts, Monitor::none()).unwrap());
    let two = pool(2).install(|| compute_basin(&model, &opts, Monitor::none()).unwrap());
    assert_eq!(one, two);
    let (bounds, _) = resolve_bounds(&model, &opts).unwrap();
    let tol = Tolerances::new(1e-8, 1e-10).unwrap();
    for k in 0..w.len() {
        let s = adaptive_outcome(&model, w.centre_of(k), opts.cycles, bounds, &tol).unwrap();
        assert_eq!(one.classes[k], s.class as u8, "cell {k}");
        assert_eq!(one.capsize_cycle[k], s.cycle, "cell {k}");
    }
    let [safe, pos, _] = one.counts();
    assert!(safe > 100 && pos > 100, "{:?}", one.counts());
    // An integrity map (2 Ω × 2 F) with the tolerance, on 1 and 2 threads.
    let map = |n| {
        pool(n).install(|| {
            let mut pts: Vec<IntegrityPoint> = Vec::new();
            integrity_sweep(
                &model,
                &[0.8, 0.9],
                &[0.04, 0.08],
                &opts,
                Monitor::none(),
                &|_, _| false,
                &mut |p| {
                    pts.push(p);
                    Ok(())
                },
            )
            .unwrap();
            pts
        })
    };
    let (m1, m2) = (map(1), map(2));
    assert_eq!(m1.len(), 4);
    assert_eq!(m1, m2);
    // The map's basin at (Ω = 0.9, F = 0.08) is the scalar one.
    let m = model.with_omega(0.9).with_forcing_amplitude(0.08);
    let b = compute_basin(&m, &opts, Monitor::none()).unwrap();
    assert_eq!(m1[3].counts, b.counts());
    let scalar_safe = (0..w.len())
        .filter(|&k| {
            !adaptive_outcome(&m, w.centre_of(k), opts.cycles, bounds, &tol)
                .unwrap()
                .class
                .is_capsized()
        })
        .count();
    assert_eq!(b.counts()[0], scalar_safe);
}
