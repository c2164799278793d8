//! The Froude–Krylov load of a beam wave and the effective wave slope
//! coefficient r, checked against the closed form for a rectangular section
//! (a box barge), against brute-force quadrature on a Wigley hull, and in
//! the small-ship limit r → 1.

use capsize_hydro::froude_krylov::{beam_wave_load, effective_wave_slope};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Hull, Waterplane, builtin};
use num_complex::Complex64 as C;

const G: f64 = 9.80665;

/// The roll moment about G of a box L × B at draught T, per unit ρgA, by
/// integrating the pressure e^{kζ + iky} over its two sides and its bottom
/// (the ends carry no roll moment): ζ_G = z_G − T.
fn box_moment(l: f64, b: f64, t: f64, z_g: f64, k: f64) -> C {
    let half = b / 2.0;
    let zeta_g = z_g - t;
    let e = (-k * t).exp();
    // I1 = ∫_{−T}^0 (ζ − ζ_G)·e^{kζ} dζ.
    let i1 = -1.0 / (k * k) + e * (t / k + 1.0 / (k * k)) - zeta_g * (1.0 - e) / k;
    // J = ∫_{−B/2}^{B/2} y·e^{iky} dy = 2i·(sin(kb)/k² − b·cos(kb)/k).
    let j = C::new(
        0.0,
        2.0 * ((k * half).sin() / (k * k) - half * (k * half).cos() / k),
    );
    let sides = C::new(0.0, 2.0 * (k * half).sin()) * i1;
    (sides + e * j) * l
}

#[test]
fn box_barge_matches_the_rectangular_section() {
    let (l, b, d, t, z_g) = (60.0, 12.0, 8.0, 4.0, 5.5);
    // T = 4 lies on a mesh layer: the waterplane runs along edges.
    let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [6, 6, 8]).unwrap()).unwrap();
    let plane = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    let g = Vec3::new(0.0, 0.0, z_g);
    for period in [5.0, 9.0, 16.0] {
        let omega = std::f64::consts::TAU / period;
        let k = omega * omega / G;
        let load = beam_wave_load(&hull, &plane, &g, k).unwrap();
        let want = box_moment(l, b, t, z_g, k);
        assert!(
            (load.roll - want).norm() <= 1e-10 * want.norm(),
            "T_w {period} s: {} vs {}",
            load.roll,
            want
        );
        // The heave force: the bottom's −∫P·n = L·e^{−kT}·∫e^{iky}dy.
        let heave = l * (-k * t).exp() * 2.0 * (k * b / 2.0).sin() / k;
        assert!((load.heave - C::new(heave, 0.0)).norm() <= 1e-10 * heave.abs());
    }
}

#[test]
fn small_ship_limit_is_one() {
    let (l, b, d, t, z_g) = (60.0, 12.0, 8.0, 4.0, 4.5);
    let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [3, 4, 5]).unwrap()).unwrap();
    let plane = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    // GM of the box: KB + BM − KG.
    let gm = t / 2.0 + b * b / (12.0 * t) - z_g;
    let g = Vec3::new(0.0, 0.0, z_g);
    let omegas = [0.002, 0.004, 0.3];
    let r = effective_wave_slope(&hull, &plane, &g, gm, &omegas).unwrap();
    let dev: Vec<f64> = r.iter().map(|w| (w.r - 1.0).abs()).collect();
    assert!(dev[0] < 1e-5, "r at ω = 0.002: {}", r[0].r);
    // r − 1 = O(k) = O(ω²): halving ω quarters the deviation.
    assert!(dev[1] > 3.0 * dev[0] && dev[1] < 5.0 * dev[0], "{dev:?}");
    // A real wave reduces the moment of a box whose G is above the waterline.
    assert!(r[2].r < 1.0 && r[2].r > 0.0, "{}", r[2].r);
}

/// Dunavant's degree-5 rule (7 points) on each of m² sub-triangles.
fn quadrature(p: [Vec3; 3], m: usize, f: &dyn Fn(&Vec3) -> C) -> C {
    let rule: [(f64, f64, f64); 7] = {
        let (a1, b1) = (0.059_715_871_789_770, 0.470_142_064_105_115);
        let (a2, b2) = (0.797_426_985_353_087, 0.101_286_507_323_456);
        let (w0, w1, w2) = (0.225, 0.132_394_152_788_506, 0.125_939_180_544_827);
        [
            (1.0 / 3.0, 1.0 / 3.0, w0),
            (a1, b1, w1),
            (b1, a1, w1),
            (b1, b1, w1),
            (a2, b2, w2),
            (b2, a2, w2),
            (b2, b2, w2),
        ]
    };
    let corner = |i: usize, j: usize| {
        p[0] + (p[1] - p[0]) * (i as f64 / m as f64) + (p[2] - p[0]) * (j as f64 / m as f64)
    };
    let mut acc = C::new(0.0, 0.0);
    let mut sub = |q: [Vec3; 3]| {
        let area = (q[1] - q[0]).cross(&(q[2] - q[0])).norm() / 2.0;
        for &(u, v, w) in &rule {
            let x = q[0] * (1.0 - u - v) + q[1] * u + q[2] * v;
            acc += f(&x) * (w * area);
        }
    };
    for i in 0..m {
        for j in 0..m - i {
            sub([corner(i, j), corner(i + 1, j), corner(i, j + 1)]);
            if i + j + 1 < m {
                sub([corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)]);
            }
        }
    }
    acc
}

#[test]
fn wigley_matches_brute_force_quadrature() {
    // A heeled, trimmed waterplane: the general case of the frame.
    let (t, z_g) = (6.25, 5.0);
    let raw = builtin::wigley(100.0, 10.0, t, 10.0, 16, 6, 3).unwrap();
    let hull = Hull::from_mesh(raw.clone()).unwrap();
    let plane = Waterplane::from_draft_heel_trim(t, 7.0, 1.5).unwrap();
    let g = Vec3::new(1.0, 0.2, z_g);
    let k = 0.05;
    let load = beam_wave_load(&hull, &plane, &g, k).unwrap();
    // Brute force: clip each triangle by hand into its submerged polygon
    // (a fan), integrate P and the moment arm by quadrature.
    let n = plane.n;
    let xi = (Vec3::new(1.0, 0.0, 0.0) - n * n.x).normalize();
    let eta = n.cross(&xi);
    let pressure = |x: &Vec3| C::new(k * (n.dot(x) - plane.c), k * eta.dot(x)).exp();
    let mut m = C::new(0.0, 0.0);
    for tri in &raw.triangles {
        let v: Vec<Vec3> = tri
            .iter()
            .map(|&i| Vec3::from(raw.vertices[i as usize]))
            .collect();
        let h: Vec<f64> = v.iter().map(|p| n.dot(p) - plane.c).collect();
        let mut poly = Vec::new();
        for i in 0..3 {
            let j = (i + 1) % 3;
            if h[i] < 0.0 {
                poly.push(v[i]);
            }
            if (h[i] < 0.0) != (h[j] < 0.0) {
                poly.push(v[i] + (v[j] - v[i]) * (h[i] / (h[i] - h[j])));
            }
        }
        if poly.len() < 3 {
            continue;
        }
        let normal = (v[1] - v[0]).cross(&(v[2] - v[0])).normalize();
        for w in 1..poly.len() - 1 {
            let q = [poly[0], poly[w], poly[w + 1]];
            m -= quadrature(q, 4, &|x| pressure(x) * xi.dot(&(x - g).cross(&normal)));
        }
    }
    assert!(
        (load.roll - m).norm() <= 1e-9 * m.norm(),
        "{} vs {}",
        load.roll,
        m
    );
}

#[test]
fn bad_input_is_an_error() {
    let hull = Hull::from_mesh(builtin::box_hull(10.0, 4.0, 3.0, [2, 2, 2]).unwrap()).unwrap();
    let plane = Waterplane::from_draft_heel_trim(1.5, 0.0, 0.0).unwrap();
    let g = Vec3::new(0.0, 0.0, 1.0);
    assert!(beam_wave_load(&hull, &plane, &g, 0.0).is_err());
    assert!(beam_wave_load(&hull, &plane, &g, f64::NAN).is_err());
    assert!(beam_wave_load(&hull, &plane, &Vec3::new(0.0, f64::NAN, 0.0), 0.1).is_err());
    assert!(effective_wave_slope(&hull, &plane, &g, -1.0, &[0.5]).is_err());
    assert!(effective_wave_slope(&hull, &plane, &g, 1.0, &[-0.5]).is_err());
    let dry = Waterplane::from_draft_heel_trim(-1.0, 0.0, 0.0).unwrap();
    assert!(effective_wave_slope(&hull, &dry, &g, 1.0, &[0.5]).is_err());
}
