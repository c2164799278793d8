//! Constraint (b), the slices and the hull family of `capsize::design` (imo, slices, hull_family),
//! checked by independent routes: the IS Code areas as closed-form
//! integrals of the polynomial GZ, the exact scaling of Ak with φ_v and of
//! the Melnikov threshold with ζ, and GM = KM − KG across KGs.

use capsize::design::{
    Constraint, DesignCriterion, DesignMap, DesignMapOptions, DesignOptions, a2_max, admissible,
    design_scores,
};
use capsize::design::{
    HullFamilyOptions, SliceParameter, design_slices, hull_family, imo_criteria, meets_imo,
};

const GM: f64 = 0.5;
const PHI_V: f64 = 50.0;

/// The IS Code 2.2 margins (relative to each requirement, ≥ 0 passes) of
/// GZ(φ) = GM·φ_v·R(φ/φ_v), from the closed-form areas
/// A(φ) = GM·φ_v²·(x²/2 + a1·x⁴/4 − a2·x⁶/6 + c·x⁸/8) and GZ maxima by a
/// dense scan of the polynomial.
fn closed_form_margins(a1: f64, a2: f64, gm: f64, phi_v_deg: f64) -> Vec<f64> {
    let pv = phi_v_deg.to_radians();
    let c = -1.0 - a1 + a2;
    let e = |x: f64| {
        x.powi(2) / 2.0 + a1 * x.powi(4) / 4.0 - a2 * x.powi(6) / 6.0 + c * x.powi(8) / 8.0
    };
    let r = |x: f64| x + a1 * x.powi(3) - a2 * x.powi(5) + c * x.powi(7);
    let area = |deg: f64| gm * pv * pv * e(deg.to_radians() / pv);
    let x30 = 30f64.to_radians() / pv;
    let n = 400_000;
    let (mut gz30, mut best, mut best_x) = (f64::NEG_INFINITY, f64::NEG_INFINITY, 0.0);
    for i in 0..=n {
        let x = i as f64 / n as f64;
        let g = gm * pv * r(x);
        if g > best {
            (best, best_x) = (g, x);
        }
        if x >= x30 {
            gz30 = gz30.max(g);
        }
    }
    vec![
        area(30.0) / 0.055 - 1.0,
        area(40.0) / 0.090 - 1.0,
        (area(40.0) - area(30.0)) / 0.030 - 1.0,
        gz30 / 0.20 - 1.0,
        (best_x * phi_v_deg) / 25.0 - 1.0,
        gm / 0.15 - 1.0,
    ]
}

#[test]
fn imo_criteria_agree_with_the_closed_form_areas() {
    for (a1, a2) in [(0.5, 0.0), (-1.0, -1.5), (1.5, 2.0), (0.0, 1.0)] {
        let c = imo_criteria(a1, a2, GM, PHI_V).unwrap();
        let m = closed_form_margins(a1, a2, GM, PHI_V);
        for (k, c) in c.iter().enumerate() {
            let got = c.actual.unwrap() / c.required - 1.0;
            // Areas: the cubic interpolant on 0.25° steps (~1e-9); its GZ
            // maximum ~1e-6;
            // the angle of GZ_max: within a small fraction of a degree.
            let tol = match k {
                3 => 1e-5,
                4 => 2e-3,
                _ => 1e-7,
            };
            assert!(
                (got - m[k]).abs() < tol,
                "({a1}, {a2}) {}: {got} vs {}",
                c.name,
                m[k]
            );
        }
    }
}

#[test]
fn points_just_inside_and_outside_the_feasible_boundary() {
    let mut crossings = 0;
    for (gm, phi_v, a1) in [-1.5, -0.75, 0.0, 0.75, 1.5]
        .into_iter()
        .flat_map(|a1| [(GM, PHI_V, a1), (0.3, 60.0, a1), (1.0, 45.0, a1)])
    {
        // Scan a2 for a change of feasibility between admissible designs.
        let n = 300;
        let top = a2_max(a1).min(4.0) - 1e-3;
        let a2s: Vec<f64> = (0..=n)
            .map(|i| -2.0 + (top + 2.0) * i as f64 / n as f64)
            .collect();
        for w in a2s.windows(2) {
            let (fa, fb) = (
                meets_imo(a1, w[0], gm, phi_v),
                meets_imo(a1, w[1], gm, phi_v),
            );
            if fa == fb || admissible(a1, w[1]).is_err() {
                continue;
            }
            // Bisect the library's boundary to 1e-10.
            let (mut lo, mut hi) = (w[0], w[1]);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if meets_imo(a1, mid, gm, phi_v) == fa {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let b = 0.5 * (lo + hi);
            // (The angle of GZ_max is read off the cubic interpolant to
            // ~1e-4°, slow in a2: 1e-2 clears it.)
            let d = 1e-2;
            if admissible(a1, b + d).is_err() {
                continue;
            }
            let (inside, outside) = if fa { (b - d, b + d) } else { (b + d, b - d) };
            let mi = closed_form_margins(a1, inside, gm, phi_v);
            let mo = closed_form_margins(a1, outside, gm, phi_v);
            assert!(
                mi.iter().all(|&m| m >= 0.0),
                "GM {gm}, φ_v {phi_v}: inside ({a1}, {inside}): {mi:?}"
            );
            assert!(
                mo.iter().any(|&m| m < 0.0),
                "GM {gm}, φ_v {phi_v}: outside ({a1}, {outside}): {mo:?}"
            );
            crossings += 1;
        }
    }
    assert!(crossings >= 5, "only {crossings} boundary crossings");
}

#[test]
fn the_area_boundary_is_the_closed_form_line() {
    // At a1 = 0.75 the binding criterion is an area, a half-plane
    // a2 ≤ (A_req/(GM·φ_v²) − x²/2 + x⁸/8 − a1·(x⁴/4 − x⁸/8))/(x⁸/8 − x⁶/6)
    // for each of the three; the feasible top in a2 (below the other
    // criteria) is the least of them, unless GZ or its angle binds first.
    let pv = PHI_V.to_radians();
    let s = GM * pv * pv;
    let a1 = 0.75;
    let line = |req: f64, x: f64, x0: f64| {
        // s·(E(x) − E(x0)) = req, E linear in a2.
        let base =
            |x: f64| x * x / 2.0 - x.powi(8) / 8.0 + a1 * (x.powi(4) / 4.0 - x.powi(8) / 8.0);
        let k = |x: f64| x.powi(8) / 8.0 - x.powi(6) / 6.0;
        (req / s - (base(x) - base(x0))) / (k(x) - k(x0))
    };
    let (x30, x40) = (30f64.to_radians() / pv, 40f64.to_radians() / pv);
    let lines = [
        line(0.055, x30, 0.0),
        line(0.090, x40, 0.0),
        line(0.030, x40, x30),
    ];
    let top = lines.iter().copied().fold(f64::INFINITY, f64::min);
    let m_in = closed_form_margins(a1, top - 1e-6, GM, PHI_V);
    if m_in.iter().all(|&m| m >= 0.0) {
        assert!(meets_imo(a1, top - 1e-6, GM, PHI_V));
        assert!(!meets_imo(a1, top + 1e-6, GM, PHI_V));
    }
}

fn imo_options(gm: f64, phi_v: f64) -> DesignOptions {
    DesignOptions {
        map: DesignMapOptions {
            phi_v_deg: phi_v,
            ..DesignMapOptions::default()
        },
        constraint: Constraint::ImoAreas {
            gm_m: gm,
            phi_v_deg: phi_v,
        },
        ..DesignOptions::default()
    }
}

#[test]
fn a_constraint_no_curve_can_meet_is_a_clear_error() {
    // GM·φ_v² too small for the 0–30° area anywhere in the bounds.
    let e = imo_options(0.16, 45.0).check().unwrap_err().to_string();
    assert!(e.contains("IS Code 2.2") && e.contains("fails"), "{e}");
    // GM0 < 0.15 m.
    let e = imo_options(0.1, 50.0).check().unwrap_err().to_string();
    assert!(e.contains("GM0"), "{e}");
    // φ_v < 40°: the 0–40° areas are not reached by the model's curve.
    let e = imo_options(2.0, 35.0).check().unwrap_err().to_string();
    assert!(e.contains("not reached"), "{e}");
    // The constraint's φ_v must be the options'.
    let mut o = imo_options(1.0, 50.0);
    o.map.phi_v_deg = 60.0;
    assert!(o.check().unwrap_err().to_string().contains("φ_v"));
    // A feasible one passes and is stated.
    let o = imo_options(GM, PHI_V);
    o.check().unwrap();
    assert!(o.constraint.describe().starts_with("(b) fixed GM = 0.5 m"));
}

#[test]
fn the_map_under_b_scores_only_feasible_designs() {
    let mut o = imo_options(GM, PHI_V);
    o.map.grid = 5;
    o.map.omega_points = 7;
    o.map.one_harmonic = false;
    let map = DesignMap::unscored(&o).unwrap();
    assert!(map.constraint.starts_with("(b)"));
    let feasible = capsize::design::feasible(&o, &map.points);
    let i_in = feasible.iter().position(|&f| f).unwrap();
    let i_out = map
        .points
        .iter()
        .zip(&feasible)
        .position(|(&(a1, a2), &f)| !f && admissible(a1, a2).is_ok())
        .expect("an admissible design that fails 2.2");
    let s = map.score(&[i_in, i_out]).unwrap();
    assert!(s[0].is_some() && s[1].is_none());
    // The feasible design's scores are the free problem's, bit for bit.
    let (a1, a2) = map.points[i_in];
    let mut free = o.clone();
    free.constraint = Constraint::Free;
    assert_eq!(s[0].unwrap(), design_scores(a1, a2, &free).unwrap());
}

fn quick() -> DesignOptions {
    DesignOptions {
        map: DesignMapOptions {
            omega_points: 9,
            one_harmonic: false,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    }
}

#[test]
fn each_criterion_is_proportional_to_phi_v_and_melnikov_to_zeta() {
    let (a1, a2) = (0.5, 0.5);
    let mut o = quick();
    o.map.phi_v_deg = 40.0;
    let s40 = design_scores(a1, a2, &o).unwrap();
    o.map.phi_v_deg = 60.0;
    let s60 = design_scores(a1, a2, &o).unwrap();
    for c in DesignCriterion::ALL {
        let (x, y) = (c.value(&s40).unwrap(), c.value(&s60).unwrap());
        assert!((y / x - 1.5).abs() < 1e-12, "{}: {x} {y}", c.name());
    }
    o.map.phi_v_deg = 50.0;
    o.map.zeta = 0.05;
    let z1 = design_scores(a1, a2, &o).unwrap();
    o.map.zeta = 0.15;
    let z3 = design_scores(a1, a2, &o).unwrap();
    for c in [DesignCriterion::MelnikovMin, DesignCriterion::MelnikovArea] {
        let (x, y) = (c.value(&z1).unwrap(), c.value(&z3).unwrap());
        assert!((y / x - 3.0).abs() < 1e-9, "{}: {x} {y}", c.name());
    }
    // The wedge's is not linear in ζ.
    let (x, y) = (z1.wedge_ak0.unwrap(), z3.wedge_ak0.unwrap());
    assert!((y / x - 3.0).abs() > 1e-3, "{x} {y}");
}

#[test]
fn slices_in_phi_v_keep_the_optima_and_scale_the_values() {
    let mut o = quick();
    o.map.a1_range = (-1.0, 1.0);
    o.map.a2_range = (-1.0, 1.0);
    o.map.max_iters = 6;
    let sl = design_slices(&o, &[], &[60.0], 3).unwrap();
    // ζ: the base only; φ_v: 50 (shared) and 60.
    assert_eq!(sl.slices.len(), 3);
    let phi: Vec<_> = sl
        .slices
        .iter()
        .filter(|s| s.parameter == SliceParameter::PhiV)
        .collect();
    assert_eq!(
        phi.iter().map(|s| s.value).collect::<Vec<_>>(),
        [50.0, 60.0]
    );
    for k in 0..4 {
        let (a, b) = (
            phi[0].optima[k].as_ref().unwrap(),
            phi[1].optima[k].as_ref().unwrap(),
        );
        assert_eq!(a.map_point, b.map_point);
        assert!((b.map_value / a.map_value - 1.2).abs() < 1e-12);
        let d = (a.point.0 - b.point.0).hypot(a.point.1 - b.point.1);
        assert!(d < 1e-3, "{k}: {:?} {:?}", a.point, b.point);
    }
    let r = sl.report();
    assert!(r.contains("Slices in φ_v") && r.contains("| 60 |"), "{r}");
    assert!(design_slices(&o, &[-0.1], &[], 3).is_err());
}

#[test]
fn the_wigley_family_fits_and_gm_follows_kg() {
    let fam = HullFamilyOptions {
        depths_m: vec![8.0],
        kgs_m: vec![4.8, 5.0],
        tabulated: false,
        ..HullFamilyOptions::default()
    };
    let f = hull_family(&quick(), &fam).unwrap();
    assert_eq!(f.members.len(), 2);
    let (m0, m1) = (&f.members[0], &f.members[1]);
    // Same displacement, KM fixed: GM = KM − KG.
    assert!(
        (m0.gm_m - m1.gm_m - 0.2).abs() < 1e-6,
        "{} {}",
        m0.gm_m,
        m1.gm_m
    );
    // A higher G: a smaller range.
    assert!(m1.phi_v_deg < m0.phi_v_deg, "{m0:?}\n{m1:?}");
    for m in &f.members {
        assert!(m.fit_rms < 0.05, "{m:?}");
        if m.inadmissible.is_none() {
            let s = m.fitted.unwrap();
            assert_eq!((s.a1, s.a2), (m.a1, m.a2));
            // on_map is the same design at the map's φ_v: the ratio of φ_v.
            let r = m.on_map.unwrap().melnikov_ak_min / s.melnikov_ak_min;
            assert!((r - 50.0 / m.phi_v_deg).abs() < 1e-12);
        }
    }
    let bad = HullFamilyOptions {
        kgs_m: vec![],
        ..fam
    };
    assert!(hull_family(&quick(), &bad).is_err());
}
