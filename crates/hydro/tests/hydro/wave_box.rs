//! A box barge in a wave of its own length, wall-sided over the wave's
//! range: the heave balance, volume and KB in closed form on the crest and
//! in the trough, and GZ(φ) against an independent 2-D section integration.

use crate::common::{box_hull, rel};
use capsize_hydro::math::Vec3;
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_hydro::{Axis, Loading, Orientation, Waterplane};

const L: f64 = 40.0;
const B: f64 = 10.0;
const D: f64 = 10.0;
const T0: f64 = 4.0;
const KG: f64 = 3.0;

fn y_axis() -> Orientation {
    Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    }
}

/// The wet part of the heeled rectangle section [−B/2, B/2] × [0, D] under
/// the line −y·sinφ + z·cosφ < level: (area, ȳ, z̄), by Sutherland–Hodgman
/// and the shoelace formula.
fn section(phi: f64, level: f64) -> (f64, f64, f64) {
    let (s, c) = phi.sin_cos();
    let f = |p: (f64, f64)| -p.0 * s + p.1 * c - level;
    let rect = [(-B / 2.0, 0.0), (B / 2.0, 0.0), (B / 2.0, D), (-B / 2.0, D)];
    let mut poly = vec![];
    for i in 0..4 {
        let (a, b) = (rect[i], rect[(i + 1) % 4]);
        let (fa, fb) = (f(a), f(b));
        if fa < 0.0 {
            poly.push(a);
        }
        if (fa < 0.0) != (fb < 0.0) {
            let t = fa / (fa - fb);
            poly.push((a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t));
        }
    }
    let (mut a2, mut my, mut mz) = (0.0, 0.0, 0.0);
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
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

/// The heave balance and GZ by N stations (midpoint rule) along the box,
/// each section clipped by its local heeled wave line; level trim (the box
/// and a crest or trough amidships are symmetric fore and aft).
fn strips(phi: f64, wave: &RegularWave, xc: f64, n: usize) -> (f64, f64) {
    let h = L / n as f64;
    let xs: Vec<f64> = (0..n).map(|i| -L / 2.0 + (i as f64 + 0.5) * h).collect();
    let integrate = |c: f64| {
        let (mut v, mut my, mut mz) = (0.0, 0.0, 0.0);
        for &x in &xs {
            let (a, y, z) = section(phi, c + wave.elevation(x, xc));
            v += a * h;
            my += a * y * h;
            mz += a * z * h;
        }
        (v, my / v, mz / v)
    };
    let v0 = L * B * T0;
    let (mut lo, mut hi) = (-D - 5.0, 2.0 * D + 5.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if integrate(mid).0 < v0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let c = 0.5 * (lo + hi);
    let (_, by, bz) = integrate(c);
    let (ny, nz) = (-phi.sin(), phi.cos());
    let (ry, rz) = (by, bz - KG);
    (c, ry * nz - rz * ny)
}

#[test]
fn crest_and_trough_upright_in_closed_form() {
    let hull = box_hull(L, B, D, [4, 3, 3]);
    let load = Loading::from_volume(L * B * T0, Vec3::new(0.0, 0.0, KG)).unwrap();
    let wave = RegularWave::new(L, L / 20.0, 0.0).unwrap();
    let a = wave.amplitude();
    for xc in [0.0, L / 2.0] {
        // The mean level stays at T0: ∫cos over a whole wavelength is 0.
        let mean = Waterplane::from_draft_heel_trim(T0, 0.0, 0.0).unwrap();
        let s = hull
            .submerged_in_wave(&mean, &wave, xc, &WaveOptions::default())
            .unwrap();
        assert!(rel(s.volume, L * B * T0) < 1e-12, "{}", s.volume);
        // KB = ∫(T0 + η)²/2 dx / ∫(T0 + η) dx = T0/2 + A²/(4·T0).
        let kb = T0 / 2.0 + a * a / (4.0 * T0);
        assert!(rel(s.cob.z, kb) < 1e-6, "{} {kb}", s.cob.z);
        // The balance finds the same mean level, level trim, and GM_T from
        // the waterplane B²/(12·T0) + KB − KG.
        let c = hull
            .gz_in_wave(&load, &[0.0], &y_axis(), &wave, xc, &WaveOptions::default())
            .unwrap();
        let p = &c.points[0];
        assert!(p.balanced);
        assert!((p.draft_m.unwrap() - T0).abs() < 1e-9, "{:?}", p.draft_m);
        assert!(p.trim_deg.unwrap().abs() < 1e-9);
        assert!((p.bz_m.unwrap() - (KG - kb)).abs() < 1e-5);
        let gm = B * B / (12.0 * T0) + kb - KG;
        assert!(
            rel(c.summary.gm0_m.unwrap(), gm) < 1e-6,
            "{:?} {gm}",
            c.summary.gm0_m
        );
    }
}

#[test]
fn gz_matches_section_integration_on_crest_and_trough() {
    let hull = box_hull(L, B, D, [4, 3, 3]);
    let load = Loading::from_volume(L * B * T0, Vec3::new(0.0, 0.0, KG)).unwrap();
    let wave = RegularWave::new(L, L / 20.0, 0.0).unwrap();
    let heels: Vec<f64> = (0..=8).map(|k| 10.0 * k as f64).collect();
    let mut worst: f64 = 0.0;
    for xc in [0.0, L / 2.0] {
        let curve = hull
            .gz_in_wave(&load, &heels, &y_axis(), &wave, xc, &WaveOptions::default())
            .unwrap();
        for p in &curve.points {
            let (c, gz) = strips(p.heel_deg.to_radians(), &wave, xc, 4000);
            let got = p.gz_m.unwrap();
            worst = worst.max((got - gz).abs());
            assert!(
                (got - gz).abs() < 2e-6,
                "x_c {xc} heel {}: {got} vs {gz}",
                p.heel_deg
            );
            assert!(p.trim_deg.unwrap().abs() < 1e-8);
            // The mean level along n at the origin.
            assert!((p.draft_m.unwrap() * p.heel_deg.to_radians().cos() - c).abs() < 1e-5);
        }
    }
    eprintln!("box: worst |GZ − sections| = {worst:e} m");
    // A prismatic hull of the wave's length sees the same levels section by
    // section on the crest as in the trough (a whole period either way, at
    // level trim): the same GZ. Both differ from calm water at large heel.
    let heels = [30.0, 50.0, 70.0];
    let o = WaveOptions::default();
    let crest = hull
        .gz_on_crest(&load, &heels, &y_axis(), &wave, &o)
        .unwrap();
    let trough = hull
        .gz_in_trough(&load, &heels, &y_axis(), &wave, &o)
        .unwrap();
    let calm = hull.gz_free_trim(&load, &heels, &y_axis()).unwrap();
    for (k, heel) in heels.iter().enumerate() {
        let (c, t, w) = (
            crest.points[k].gz_m.unwrap(),
            trough.points[k].gz_m.unwrap(),
            calm.points[k].gz_m.unwrap(),
        );
        assert!((c - t).abs() < 1e-9, "{c} {t}");
        if *heel >= 50.0 {
            assert!((c - w).abs() > 1e-2, "{c} {w}");
        }
    }
}
