//! Box hull: hydrostatics against closed forms, the wall-sided GZ formula,
//! and an independent 2-D polygon computation of GZ to 180°.

use crate::common::{box_hull, rel};

use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, HydroError, Loading, Waterplane};

#[test]
fn upright_box_matches_closed_forms_on_and_off_vertex_rows() {
    let (l, b, d) = (20.0, 8.0, 6.0);
    let hull = box_hull(l, b, d, [10, 4, 6]);
    assert!(rel(hull.volume(), l * b * d) < 1e-12);
    // Draft 3.0 is a row of vertices; 2.7 is between rows.
    for t in [3.0, 2.7] {
        let p = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
        let h = hull
            .hydrostatics(&p, 1.025, Some(Vec3::new(0.0, 0.0, 4.0)))
            .unwrap();
        assert!(rel(h.volume_m3, l * b * t) < 1e-12, "{}", h.volume_m3);
        assert!(
            (h.cob_m[2] - t / 2.0).abs() < 1e-12
                && h.cob_m[0].abs() < 1e-12
                && h.cob_m[1].abs() < 1e-12
        );
        assert!(rel(h.waterplane_area_m2, l * b) < 1e-12);
        assert!(rel(h.wetted_surface_m2, l * b + 2.0 * (l + b) * t) < 1e-12);
        assert!(rel(h.bmt_m, b * b / (12.0 * t)) < 1e-12);
        assert!(rel(h.bml_m, l * l / (12.0 * t)) < 1e-12);
        assert!(rel(h.km_m, t / 2.0 + b * b / (12.0 * t)) < 1e-12);
        assert!(rel(h.gmt_m.unwrap(), t / 2.0 + b * b / (12.0 * t) - 4.0) < 1e-12);
        assert!(rel(h.tpc_t_per_cm, 1.025 * l * b / 100.0) < 1e-12);
        assert!(rel(h.length_wl_m, l) < 1e-12 && rel(h.breadth_wl_m, b) < 1e-12);
        assert!(h.d_m4.abs() < 1e-9);
        assert!(rel(h.j_xi_m4, l * b.powi(3) / 12.0) < 1e-12);
        assert!(rel(h.j_eta_m4, b * l.powi(3) / 12.0) < 1e-12);
        assert!(rel(h.draft_m.unwrap(), t) < 1e-14);
    }
}

#[test]
fn heeled_and_trimmed_box_volume_and_waterplane_are_exact() {
    // A wall-sided box heeled by φ keeps V = L·B·T and the waterplane is a
    // rectangle L × B/cos φ (while no corner emerges).
    let (l, b, d, t) = (30.0, 10.0, 10.0, 5.0);
    let hull = box_hull(l, b, d, [3, 2, 2]);
    for phi in [5.0f64, 17.0, 30.0] {
        let p = Waterplane::from_draft_heel_trim(t, phi, 0.0).unwrap();
        let s = hull.submerged(&p);
        assert!(rel(s.volume, l * b * t) < 1e-12);
        assert!(rel(s.area, l * b / phi.to_radians().cos()) < 1e-12);
        // F lies on the centreline (the plane passes the box's axis at z = T).
        assert!((s.cof - Vec3::new(0.0, 0.0, t)).norm() < 1e-11);
        // B of a wall-sided heeled box: y_B = B² tanφ /(12 T), z_B = T/2 + B² tan²φ/(24 T).
        let tn = phi.to_radians().tan();
        assert!((s.cob.y - b * b * tn / (12.0 * t)).abs() < 1e-11);
        assert!((s.cob.z - (t / 2.0 + b * b * tn * tn / (24.0 * t))).abs() < 1e-11);
    }
}

/// Wall-sided formula GZ = sin φ (GM + ½ BM tan²φ), exact while the deck
/// edge is dry and the bilge is wet.
#[test]
fn box_gz_matches_the_wall_sided_formula_before_deck_immersion() {
    let (l, b, d, t, kg) = (40.0, 10.0, 8.0, 4.0, 3.5);
    let hull = box_hull(l, b, d, [4, 4, 4]);
    let load = Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, kg)).unwrap();
    let limit = (2.0 * (d - t) / b)
        .atan()
        .to_degrees()
        .min((2.0 * t / b).atan().to_degrees());
    let heels: Vec<f64> = (0..=38).map(|i| i as f64).filter(|h| *h < limit).collect();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    for p in &curve.points {
        let phi = p.heel_deg.to_radians();
        let exact = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
        assert!(
            (p.gz_m - exact).abs() < 1e-10,
            "φ={} {} vs {}",
            p.heel_deg,
            p.gz_m,
            exact
        );
        assert!(p.le_m.abs() < 1e-9);
    }
    assert!((curve.summary.gm0_m.unwrap() - gm).abs() < 1e-3);
}

/// The submerged part of a rectangle section [−B/2, B/2] × [0, D] below the
/// line y·sinφ' ... computed as a 2-D polygon, independently of the 3-D code:
/// clip the rectangle by the half-plane n·p < c, bisect c for the area.
fn gz_2d(b: f64, d: f64, area: f64, kg: f64, phi: f64) -> f64 {
    let n = (-phi.sin(), phi.cos());
    let rect = [(-b / 2.0, 0.0), (b / 2.0, 0.0), (b / 2.0, d), (-b / 2.0, d)];
    let clip = |c: f64| -> Vec<(f64, f64)> {
        let h = |p: (f64, f64)| n.0 * p.0 + n.1 * p.1 - c;
        let mut out = vec![];
        for i in 0..4 {
            let (p, q) = (rect[i], rect[(i + 1) % 4]);
            let (hp, hq) = (h(p), h(q));
            if hp < 0.0 {
                out.push(p);
            }
            if (hp < 0.0) != (hq < 0.0) {
                let t = hp / (hp - hq);
                out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
            }
        }
        out
    };
    let props = |poly: &[(f64, f64)]| {
        let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..poly.len() {
            let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
            let cr = p.0 * q.1 - q.0 * p.1;
            a += cr / 2.0;
            cx += (p.0 + q.0) * cr / 6.0;
            cy += (p.1 + q.1) * cr / 6.0;
        }
        (a, cx / a, cy / a)
    };
    let corners: Vec<f64> = rect.iter().map(|p| n.0 * p.0 + n.1 * p.1).collect();
    let (mut lo, mut hi) = (
        corners.iter().cloned().fold(f64::INFINITY, f64::min),
        corners.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
    );
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if props(&clip(mid)).0 < area {
            lo = mid
        } else {
            hi = mid
        }
    }
    let (_, yb, zb) = props(&clip(0.5 * (lo + hi)));
    // GZ = (B − G)·η with η = n × ξ = (cos φ, sin φ) in (y, z).
    yb * phi.cos() + (zb - kg) * phi.sin()
}

#[test]
fn box_gz_to_180_degrees_matches_an_exact_2d_polygon_computation() {
    let (l, b, d, t, kg) = (40.0, 10.0, 8.0, 3.0, 3.9);
    let hull = box_hull(l, b, d, [2, 3, 3]);
    let load = Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, kg)).unwrap();
    let heels: Vec<f64> = (0..=180).map(|i| i as f64).collect();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    for p in &curve.points {
        let reference = gz_2d(b, d, b * t, kg, p.heel_deg.to_radians());
        assert!(
            (p.gz_m - reference).abs() < 1e-9,
            "φ={} 3-D {} vs 2-D {}",
            p.heel_deg,
            p.gz_m,
            reference
        );
    }
    // Also to starboard: GZ is odd in φ for a symmetric hull.
    let neg: Vec<f64> = (0..=18).map(|i| -180.0 + 10.0 * i as f64).collect();
    let c2 = hull.gz_fixed_trim(&load, &neg, 0.0).unwrap();
    for p in &c2.points {
        let q = &curve.points[(-p.heel_deg) as usize];
        assert!((p.gz_m + q.gz_m).abs() < 1e-9);
    }
    let s = &curve.summary;
    assert!(s.angle_vanishing_deg.is_some());
    assert!(s.area_0_30_mrad.unwrap() > 0.0 && s.area_30_40_mrad.is_some());
}

#[test]
fn kn_is_gz_plus_kg_sin_phi() {
    let hull = box_hull(20.0, 6.0, 5.0, [2, 2, 2]);
    let heels: Vec<f64> = (0..=9).map(|i| 10.0 * i as f64).collect();
    let kn = hull.kn_curves(&[20.0 * 6.0 * 2.0], &heels).unwrap();
    let load = Loading::from_volume(240.0, Vec3::new(0.0, 0.0, 2.2)).unwrap();
    let gz = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    for (k, p) in kn[0].iter().zip(&gz.points) {
        assert!((k - (p.gz_m + 2.2 * p.heel_deg.to_radians().sin())).abs() < 1e-10);
    }
}

#[test]
fn roll_table_of_a_box_is_its_gz_from_upright_with_gm() {
    // The table a roll model is built on: 0–180° every degree, GM_T at the
    // upright equilibrium, and GZ equal to the wall-sided formula before the
    // deck edge immerses; the free-trim axes of a symmetric box give the same.
    let (l, b, d, t, kg) = (40.0, 10.0, 8.0, 4.0, 3.5);
    let hull = box_hull(l, b, d, [4, 4, 4]);
    let load = Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, kg)).unwrap();
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    let fixed = hull.roll_table(&load, 1.025, Axis::Fixed).unwrap();
    assert_eq!(fixed.heel_deg.len(), 181);
    assert!((fixed.gm_m().unwrap() - gm).abs() < 1e-10);
    for (h, g) in fixed.heel_deg.iter().zip(&fixed.gz_m).take(38) {
        let phi = h.to_radians();
        let exact = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
        assert!((g - exact).abs() < 1e-10, "φ={h}: {g} vs {exact}");
    }
    let free = hull.roll_table(&load, 1.025, Axis::Z).unwrap();
    for (a, c) in fixed.gz_m.iter().zip(&free.gz_m) {
        assert!((a - c).abs() < 1e-8, "{a} vs {c}");
    }
    // KG above the metacentre: no upright stable equilibrium, a typed error.
    let top = Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, 7.5)).unwrap();
    let e = hull.roll_table(&top, 1.025, Axis::Fixed).unwrap_err();
    assert!(
        matches!(
            e,
            HydroError::InvalidParameter {
                name: "loading",
                ..
            }
        ),
        "{e}"
    );
}
