//! A Wigley hull in a wave of its own length: volume, centre, GM and GZ
//! against an independent strip integration of its analytic sections (each
//! section clipped by the local heeled wave line), the difference
//! shrinking as the mesh and the strips refine together.

use crate::common::wigley;
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_hydro::{Axis, Loading, Orientation, Waterplane};

const L: f64 = 100.0;
const B: f64 = 10.0;
const T: f64 = 6.0;
const D: f64 = 9.0;
const KG: f64 = 4.0;

fn y_axis() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// The analytic half-breadth at (x, z).
fn half_breadth(x: f64, z: f64) -> f64 {
    let xi = 2.0 * x / L;
    let zeta = ((T - z) / T).max(0.0);
    B / 2.0 * (1.0 - xi * xi) * (1.0 - zeta * zeta)
}

/// The section at x as a polygon of 2K + 2 points (K along each side
/// below the waterline, then the deck corners), counter-clockwise in (y, z).
fn section_polygon(x: f64, k: usize) -> Vec<(f64, f64)> {
    let mut right = vec![];
    for i in 0..=k {
        let z = T * i as f64 / k as f64;
        right.push((half_breadth(x, z), z));
    }
    right.push((half_breadth(x, D), D));
    let mut poly = right.clone();
    for &(y, z) in right.iter().rev() {
        poly.push((-y, z));
    }
    poly
}

/// (area, ȳ, z̄) of the polygon's part under −y·sinφ + z·cosφ < level.
fn clip(poly: &[(f64, f64)], phi: f64, level: f64) -> (f64, f64, f64) {
    let (s, c) = phi.sin_cos();
    let f = |p: (f64, f64)| -p.0 * s + p.1 * c - level;
    let mut wet = vec![];
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (fa, fb) = (f(a), f(b));
        if fa < 0.0 {
            wet.push(a);
        }
        if (fa < 0.0) != (fb < 0.0) {
            let t = fa / (fa - fb);
            wet.push((a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t));
        }
    }
    let (mut a2, mut my, mut mz) = (0.0, 0.0, 0.0);
    for i in 0..wet.len() {
        let (p, q) = (wet[i], wet[(i + 1) % wet.len()]);
        let cr = p.0 * q.1 - q.0 * p.1;
        a2 += cr;
        my += (p.0 + q.0) * cr;
        mz += (p.1 + q.1) * cr;
    }
    if a2 == 0.0 {
        return (0.0, 0.0, 0.0);
    }
    (a2 / 2.0, my / (3.0 * a2), mz / (3.0 * a2))
}

struct Strips {
    xs: Vec<f64>,
    h: f64,
    polys: Vec<Vec<(f64, f64)>>,
}

impl Strips {
    fn new(n: usize, k: usize) -> Self {
        let h = L / n as f64;
        let xs: Vec<f64> = (0..n).map(|i| -L / 2.0 + (i as f64 + 0.5) * h).collect();
        let polys = xs.iter().map(|&x| section_polygon(x, k)).collect();
        Self { xs, h, polys }
    }

    /// Volume and centre (x̄, ȳ, z̄) at heel φ, mean level c (along n), level trim.
    fn at(&self, phi: f64, c: f64, wave: &RegularWave, xc: f64) -> (f64, [f64; 3]) {
        let (mut v, mut mx, mut my, mut mz) = (0.0, 0.0, 0.0, 0.0);
        for (x, poly) in self.xs.iter().zip(&self.polys) {
            let (a, y, z) = clip(poly, phi, c + wave.elevation(*x, xc));
            v += a * self.h;
            mx += a * x * self.h;
            my += a * y * self.h;
            mz += a * z * self.h;
        }
        (v, [mx / v, my / v, mz / v])
    }

    /// The heave balance for V0 at heel φ: (c, GZ).
    fn balance(&self, phi: f64, v0: f64, wave: &RegularWave, xc: f64) -> (f64, f64) {
        let (mut lo, mut hi) = (-15.0, 25.0);
        for _ in 0..70 {
            let mid = 0.5 * (lo + hi);
            if self.at(phi, mid, wave, xc).0 < v0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let c = 0.5 * (lo + hi);
        let (_, b) = self.at(phi, c, wave, xc);
        let (ny, nz) = (-phi.sin(), phi.cos());
        (c, b[1] * nz - (b[2] - KG) * ny)
    }

    /// GM_T upright from the waterplane in strip form: the local waterline
    /// breadth 2y(x, T_c + η(x)), J = ∫(2y)³/12 dx.
    fn gm(&self, v0: f64, wave: &RegularWave, xc: f64) -> f64 {
        let (c, _) = self.balance(0.0, v0, wave, xc);
        let (_, b) = self.at(0.0, c, wave, xc);
        let j: f64 = self
            .xs
            .iter()
            .map(|&x| (2.0 * half_breadth(x, c + wave.elevation(x, xc))).powi(3) / 12.0 * self.h)
            .sum();
        j / v0 + b[2] - KG
    }
}

#[test]
fn wigley_in_a_wave_converges_to_its_analytic_sections() {
    let wave = RegularWave::new(L, L / 20.0, 180.0).unwrap();
    let opts = WaveOptions::default();
    // The analytic hull's calm volume at T: (4/9)·L·B·T.
    let v0 = 4.0 / 9.0 * L * B * T;
    let load = Loading::from_volume(v0, Vec3::new(0.0, 0.0, KG)).unwrap();
    let heels = [0.0, 30.0, 60.0];
    let mean = Waterplane::from_draft_heel_trim(T, 0.0, 0.0).unwrap();
    let mut last: Option<[f64; 6]> = None;
    for (mesh, strip) in [
        ([20, 6, 3], [50, 40]),
        ([40, 12, 6], [100, 80]),
        ([80, 24, 12], [200, 160]),
    ] {
        let hull = wigley(mesh);
        let strips = Strips::new(strip[0], strip[1]);
        // Volume and centre at a given mean level, crest amidships (along
        // the travel: for β = 180° the crest at x_c = 0 is amidships too).
        let s = hull.submerged_in_wave(&mean, &wave, 0.0, &opts).unwrap();
        let (v, b) = strips.at(0.0, T, &wave, 0.0);
        // GM and GZ at the balance.
        let curve = hull
            .gz_in_wave(&load, &heels, &y_axis(), &wave, 0.0, &opts)
            .unwrap();
        let gm = curve.summary.gm0_m.unwrap();
        let gm_s = strips.gm(v0, &wave, 0.0);
        let gz: Vec<f64> = curve.points.iter().map(|p| p.gz_m.unwrap()).collect();
        let gz_s: Vec<f64> = heels
            .iter()
            .map(|h| strips.balance(f64::to_radians(*h), v0, &wave, 0.0).1)
            .collect();
        let errs = [
            (s.volume - v).abs() / v,
            (s.cob.x - b[0]).abs(),
            (s.cob.z - b[2]).abs(),
            (gm - gm_s).abs(),
            (gz[1] - gz_s[1]).abs(),
            (gz[2] - gz_s[2]).abs(),
        ];
        eprintln!(
            "mesh {mesh:?} strips {strip:?}: errors {errs:?}; GM {gm} vs {gm_s}; GZ {gz:?} vs {gz_s:?}"
        );
        assert!(gz[0].abs() < 1e-12 && curve.points[0].trim_deg.unwrap().abs() < 1e-9);
        if let Some(prev) = last {
            for k in [0, 2, 3, 4, 5] {
                assert!(
                    errs[k] < prev[k] / 2.5,
                    "quantity {k}: {} then {}",
                    prev[k],
                    errs[k]
                );
            }
        }
        last = Some(errs);
    }
    let fine = last.unwrap();
    assert!(
        fine[0] < 5e-4 && fine[3] < 3e-4 && fine[4] < 2e-4 && fine[5] < 1e-4,
        "{fine:?}"
    );
}
