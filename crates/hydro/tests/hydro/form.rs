//! Form coefficients, the sectional area curve, the stiffness matrix and the
//! plane of two draughts, each against a closed form or an independent
//! route (Simpson's rule on the section curve, finite differences of the
//! buoyancy of a displaced hull).

use capsize_hydro::form::{G, Stiffness};
use capsize_hydro::math::{Mat3, Vec3};
use capsize_hydro::{Hull, Waterplane};

fn hull(spec: &str) -> Hull {
    Hull::from_spec_or_path(spec).unwrap()
}

fn level(t: f64) -> Waterplane {
    Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap()
}

#[test]
fn box_coefficients_are_one_and_sections_b_t() {
    let h = hull("box:L=40,B=10,D=8");
    let hs = h.hydrostatics(&level(3.0), 1.025, None).unwrap();
    let f = hs.form.unwrap();
    for (name, c) in [
        ("C_B", f.c_b),
        ("C_M", f.c_m),
        ("C_P", f.c_p),
        ("C_WP", f.c_wp),
    ] {
        assert!((c - 1.0).abs() < 1e-12, "{name} = {c}");
    }
    assert!((f.depth_m - 3.0).abs() < 1e-12);
    assert!((f.midship_area_m2 - 30.0).abs() < 1e-10);
    // Trimmed: the section at x has the local depth T0 + x·tanθ.
    let plane = Waterplane::from_draft_heel_trim(3.0, 0.0, 2.0).unwrap();
    let tan = 2f64.to_radians().tan();
    for x in [-20.0, -11.0, 0.0, 4.5, 19.0, 20.0] {
        let a = h.section_area(&plane, x).unwrap();
        assert!((a - 10.0 * (3.0 + x * tan)).abs() < 1e-9, "A({x}) = {a}");
    }
    // The trimmed box's coefficients: L and B in the waterplane, T normal
    // to it at midships (3·cosθ), A_M the station's section B·T0.
    let hs = h.hydrostatics(&plane, 1.025, None).unwrap();
    let f = hs.form.unwrap();
    let cos = 2f64.to_radians().cos();
    assert!((f.depth_m - 3.0 * cos).abs() < 1e-12);
    assert!((f.c_b - 1.0).abs() < 1e-12 && (f.c_wp - 1.0).abs() < 1e-12);
    assert!((f.c_m - 1.0 / cos).abs() < 1e-12 && (f.c_p - cos).abs() < 1e-12);
    // Outside the hull, nothing.
    assert_eq!(h.section_area(&plane, 20.5).unwrap(), 0.0);
    assert_eq!(h.section_area(&plane, -21.0).unwrap(), 0.0);
}

#[test]
fn heeled_box_section_is_the_wedged_rectangle() {
    // Heel 10° at T0 = 4 on B = 10: the waterline stays within the sides,
    // so the section is a trapezoid of mean depth T0 (the plane pivots
    // about the centreline): A = B·T0.
    let h = hull("box:L=40,B=10,D=8");
    let plane = Waterplane::from_draft_heel_trim(4.0, 10.0, 0.0).unwrap();
    let a = h.section_area(&plane, 3.0).unwrap();
    assert!((a - 40.0).abs() < 1e-9, "{a}");
}

/// The stations where A(x) may kink: the mesh's own stations and where the
/// waterline crosses an edge. Between them every clipped segment's ends move
/// linearly with x, so A(x) is quadratic and x·A(x) cubic.
fn breakpoints(h: &Hull, plane: &Waterplane, stations: &[f64]) -> Vec<f64> {
    let m = h.mesh();
    let mut xs = stations.to_vec();
    for t in &m.triangles {
        for i in 0..3 {
            let (a, b) = (
                m.vertices[t[i] as usize],
                m.vertices[t[(i + 1) % 3] as usize],
            );
            let (ha, hb) = (plane.height(&Vec3::from(a)), plane.height(&Vec3::from(b)));
            if (ha < 0.0) != (hb < 0.0) {
                xs.push(a[0] + (b[0] - a[0]) * ha / (ha - hb));
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    xs
}

/// Simpson's rule on `m` parts of each interval.
fn simpson(h: &Hull, plane: &Waterplane, stations: &[f64], moment: bool, m: usize) -> f64 {
    let f = |x: f64| {
        let a = h.section_area(plane, x).unwrap();
        if moment { x * a } else { a }
    };
    stations
        .windows(2)
        .flat_map(|w| {
            let d = (w[1] - w[0]) / m as f64;
            (0..m).map(move |k| (w[0] + d * k as f64, w[0] + d * (k + 1) as f64))
        })
        .map(|(a, b)| (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b)))
        .sum()
}

#[test]
fn sectional_area_curve_integrates_to_the_volume_and_lcb() {
    let nx = 40;
    let h = hull("wigley:L=100,B=10,T=6.25,D=10,nx=40,nz_below=12,nz_above=4");
    let stations: Vec<f64> = (0..=nx)
        .map(|i| -50.0 + 100.0 * i as f64 / nx as f64)
        .collect();
    for plane in [
        level(6.25),
        level(4.0),
        Waterplane::from_draft_heel_trim(5.0, 0.0, 1.5).unwrap(),
        Waterplane::from_draft_heel_trim(5.0, 12.0, -0.5).unwrap(),
    ] {
        let s = h.submerged(&plane);
        let xs = breakpoints(&h, &plane, &stations);
        let v = simpson(&h, &plane, &xs, false, 1);
        assert!(
            (v - s.volume).abs() < 1e-10 * s.volume,
            "{v} vs {}",
            s.volume
        );
        let m = simpson(&h, &plane, &xs, true, 1);
        assert!(
            (m / v - s.cob.x).abs() < 1e-9,
            "LCB {} vs {}",
            m / v,
            s.cob.x
        );
        // On the mesh's stations alone the kinks cost accuracy, and halving
        // the parts converges to the same volume.
        let (v1, v4) = (
            simpson(&h, &plane, &stations, false, 1),
            simpson(&h, &plane, &stations, false, 4),
        );
        assert!((v4 - s.volume).abs() <= (v1 - s.volume).abs() + 1e-10 * s.volume);
    }
}

#[test]
fn wigley_coefficients_converge_to_the_closed_forms() {
    // y = B/2 (1 − ξ²)(1 − ζ²): A_M = ∫ B(1 − ζ²) dz = 2/3·B·T, A_WP = 2/3·L·B,
    // ∇ = 4/9·L·B·T, so C_M = C_WP = C_P = 2/3 and C_B = 4/9 at T.
    let err = |n: usize| {
        let h = hull(&format!(
            "wigley:L=100,B=10,T=6.25,D=10,nx={n},nz_below={n},nz_above=2"
        ));
        let f = h
            .hydrostatics(&level(6.25), 1.025, None)
            .unwrap()
            .form
            .unwrap();
        assert!((f.depth_m - 6.25).abs() < 1e-12);
        assert!(f.midship_x_m.abs() < 1e-12);
        [
            (f.c_b - 4.0 / 9.0).abs(),
            (f.c_m - 2.0 / 3.0).abs(),
            (f.c_p - 2.0 / 3.0).abs(),
            (f.c_wp - 2.0 / 3.0).abs(),
        ]
    };
    let (coarse, fine) = (err(20), err(80));
    for k in 0..4 {
        // The chords' error falls as 1/n²: four times finer, ~16 times less.
        assert!(fine[k] < 1e-3, "coefficient {k}: error {}", fine[k]);
        assert!(
            fine[k] < coarse[k] / 8.0,
            "{k}: {} then {}",
            coarse[k],
            fine[k]
        );
    }
}

/// The generalised restoring forces (heave along n, moments about ξ and η
/// through R) of the hull displaced by q = (ζ3, ζ4, ζ5) from `plane`, with
/// weight ρ∇0 at G; by the submerged volume and centre alone.
fn forces(h: &Hull, plane: &Waterplane, g: &Vec3, r: &Vec3, q: [f64; 3]) -> [f64; 3] {
    let n = plane.n;
    let (xi, eta) = plane.frame();
    let v0 = h.submerged(plane).volume;
    let rot = nalgebra::Rotation3::from_scaled_axis(xi * q[1] + eta * q[2]);
    let qm: Mat3 = *rot.matrix();
    // p_earth = R + Q(p − R) + ζ3 n; water where n·p_earth < c.
    let n_ship = qm.transpose() * n;
    let c_ship = plane.c - q[0] - n.dot(r) + n_ship.dot(r);
    let s = h.submerged(&Waterplane::new(n_ship, c_ship).unwrap());
    let to_earth = |p: Vec3| r + qm * (p - r) + n * q[0];
    let k = 1.025 * G;
    let (b, ge) = (to_earth(s.cob), to_earth(*g));
    let rr = r + n * q[0];
    let m = (b - rr).cross(&(n * (k * s.volume))) + (ge - rr).cross(&(n * (-k * v0)));
    [k * (s.volume - v0), m.dot(&xi), m.dot(&eta)]
}

fn check_stiffness(spec: &str, plane: Waterplane, r: Vec3, rise: f64) {
    let h = hull(spec);
    let s = h.submerged(&plane);
    let g = s.cob + plane.n * rise;
    let c = Stiffness::of(&s, 1.025, &g, &Mat3::zeros(), &r).matrix;
    let r = Vec3::from(Stiffness::of(&s, 1.025, &g, &Mat3::zeros(), &r).reference_m);
    let scale = c[0][0].max(c[1][1].abs()).max(c[2][2].abs());
    for j in 0..3 {
        let eps = if j == 0 { 1e-4 } else { 1e-5 };
        let mut qp = [0.0; 3];
        qp[j] = eps;
        let mut qm = [0.0; 3];
        qm[j] = -eps;
        let (fp, fm) = (
            forces(&h, &plane, &g, &r, qp),
            forces(&h, &plane, &g, &r, qm),
        );
        for i in 0..3 {
            let fd = -(fp[i] - fm[i]) / (2.0 * eps);
            // Rows and columns of different units: compare each entry with
            // its own scale (heave entries per metre, rotations per radian).
            let own = (c[i][j].abs()).max(1e-6 * scale);
            assert!(
                (fd - c[i][j]).abs() < 1e-5 * own.max(1e-3 * scale),
                "{spec}: C{}{} = {} by the formula, {fd} by differences",
                i + 3,
                j + 3,
                c[i][j]
            );
        }
    }
}

#[test]
fn stiffness_matches_finite_differences_of_the_buoyancy() {
    // Level box about its centre; pontoon (LCF aft of the origin: C35 ≠ 0)
    // about an off-centre point (C34, C45 ≠ 0); a heeled, trimmed Wigley.
    check_stiffness("box:L=40,B=10,D=8", level(3.0), Vec3::zeros(), 1.0);
    check_stiffness(
        "pontoon:L=50,B_aft=14,B_fwd=8,H=8",
        level(3.0),
        Vec3::new(6.0, 2.5, 0.0),
        0.5,
    );
    check_stiffness(
        "wigley:L=100,B=10,T=6.25,D=10,nx=24,nz_below=8,nz_above=4",
        Waterplane::from_draft_heel_trim(5.5, 8.0, 0.7).unwrap(),
        Vec3::new(-3.0, 0.0, 0.0),
        0.3,
    );
}

#[test]
fn stiffness_of_a_symmetric_hull_has_no_coupling_and_its_closed_form() {
    let h = hull("box:L=40,B=10,D=8");
    let hs = h
        .hydrostatics(&level(3.0), 1.025, Some(Vec3::new(0.0, 0.0, 2.5)))
        .unwrap();
    let c = hs.stiffness.unwrap().matrix;
    let k = 1.025 * G;
    let (l, b, t, kg) = (40.0, 10.0, 3.0, 2.5);
    let v = l * b * t;
    let gm_t = b * b / (12.0 * t) + t / 2.0 - kg;
    let gm_l = l * l / (12.0 * t) + t / 2.0 - kg;
    assert!((c[0][0] - k * l * b).abs() < 1e-9 * c[0][0]);
    assert!((c[1][1] - k * v * gm_t).abs() < 1e-9 * c[1][1]);
    assert!((c[2][2] - k * v * gm_l).abs() < 1e-9 * c[2][2]);
    for (i, j) in [(0, 1), (0, 2), (1, 2), (1, 0), (2, 0), (2, 1)] {
        assert!(
            c[i][j].abs() < 1e-9 * c[2][2],
            "C{}{} = {}",
            i + 3,
            j + 3,
            c[i][j]
        );
    }
    // Without G there is no stiffness (C44, C55 need KG).
    assert!(
        h.hydrostatics(&level(3.0), 1.025, None)
            .unwrap()
            .stiffness
            .is_none()
    );
}

#[test]
fn box_loaded_by_draughts_has_the_trapezoid_closed_form() {
    let h = hull("box:L=40,B=10,D=8");
    let (ta, tf) = (3.4, 2.6);
    let plane = h.plane_from_draughts(None, ta, tf, 0.0).unwrap();
    let hs = h.hydrostatics(&plane, 1.025, None).unwrap();
    let tm = 0.5 * (ta + tf);
    assert!((hs.volume_m3 - 40.0 * 10.0 * tm).abs() < 1e-9);
    assert!((hs.displacement_t - 1.025 * 400.0 * tm).abs() < 1e-9);
    // LCB of the trapezoidal profile: (T_F − T_A)·L/(12·T_m).
    assert!((hs.cob_m[0] - (tf - ta) * 40.0 / (12.0 * tm)).abs() < 1e-9);
    let trim = ((tf - ta) / 40.0).atan().to_degrees();
    assert!((hs.trim_deg - trim).abs() < 1e-12);
    // The draughts read back at the stations.
    let at = |x: f64| (plane.c - plane.n.x * x) / plane.n.z;
    assert!((at(-20.0) - ta).abs() < 1e-12 && (at(20.0) - tf).abs() < 1e-12);
    assert!(
        h.plane_from_draughts(Some([5.0, 5.0]), 3.0, 3.0, 0.0)
            .is_err()
    );
    assert!(
        h.plane_from_draughts(Some([-20.0, 20.0]), f64::NAN, 3.0, 0.0)
            .is_err()
    );
}
