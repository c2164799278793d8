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
