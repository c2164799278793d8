//! The IMO general criteria against hand-computed wall-sided cases: GM0
//! taken upright, every downflooding angle, negative GM and the angle of
//! loll.
//!
//! A box of breadth B floating at draught T is wall-sided until the bilge
//! emerges (tan φ = 2T/B) or the deck edge immerses (tan φ = 2(D − T)/B).
//! Up to there B moves along the parabola of the inclined waterplanes and
//! GZ(φ) = sin φ (GM + ½·BM·tan²φ), with BM = B²/(12T) and GM = KB + BM − KG.
//! Since ∫ sin φ tan²φ dφ = sec φ + cos φ (the antiderivative of
//! sin φ/cos²φ − sin φ), the area from 0 to θ is
//! A(θ) = GM(1 − cos θ) + ½·BM(sec θ + cos θ − 2).

use capsize_hydro::criteria::{Criterion, imo_general};
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, Condition, Hull, HydroError, Loading, builtin};

/// B = 20, T = 10, D = 20: wall-sided to 45° both ways (bilge and deck).
const B: f64 = 20.0;
const T: f64 = 10.0;
const L: f64 = 40.0;

fn bm() -> f64 {
    B * B / (12.0 * T)
}

fn gm(kg: f64) -> f64 {
    T / 2.0 + bm() - kg
}

fn gz(kg: f64, deg: f64) -> f64 {
    let p = deg.to_radians();
    p.sin() * (gm(kg) + 0.5 * bm() * p.tan().powi(2))
}

fn area(kg: f64, deg: f64) -> f64 {
    let p = deg.to_radians();
    gm(kg) * (1.0 - p.cos()) + 0.5 * bm() * (1.0 / p.cos() + p.cos() - 2.0)
}

fn hull() -> Hull {
    Hull::from_mesh(builtin::box_hull(L, B, 2.0 * T, [2, 2, 2]).unwrap()).unwrap()
}

fn load(kg: f64) -> Loading {
    Loading::from_volume(L * B * T, Vec3::new(0.0, 0.0, kg)).unwrap()
}

fn actual(c: &Criterion) -> f64 {
    c.actual.expect(&c.name)
}

#[test]
fn the_box_curve_is_the_wall_sided_formula() {
    let h = hull();
    let heels: Vec<f64> = (0..=45).map(f64::from).collect();
    let c = h.gz_fixed_trim(&load(7.5), &heels, 0.0).unwrap();
    for p in &c.points {
        assert!((p.gz_m - gz(7.5, p.heel_deg)).abs() < 1e-10, "{p:?}");
    }
}

#[test]
fn without_flooding_the_areas_are_the_closed_forms() {
    let kg = 7.5;
    let r = hull()
        .imo_criteria(&load(kg), 1.025, Axis::Fixed, None)
        .unwrap();
    let c = &r.criteria;
    assert!((actual(&c[0]) - area(kg, 30.0)).abs() < 1e-6, "{c:?}");
    assert!((actual(&c[1]) - area(kg, 40.0)).abs() < 1e-6);
    assert!((actual(&c[2]) - (area(kg, 40.0) - area(kg, 30.0))).abs() < 1e-6);
    assert!((r.gm0_m - gm(kg)).abs() < 1e-9 && (actual(&c[5]) - gm(kg)).abs() < 1e-9);
    assert_eq!(c[0].name, "area under GZ 0-30°");
    assert_eq!(r.angle_of_loll_deg, None);
}

#[test]
fn a_flooding_angle_of_25_degrees_cuts_every_area_and_maximum_there() {
    let kg = 7.5;
    let r = hull()
        .imo_criteria(&load(kg), 1.025, Axis::Fixed, Some(25.0))
        .unwrap();
    let c = &r.criteria;
    // Both areas stop at θf; the area from 30° is empty, not negative.
    assert!((actual(&c[0]) - area(kg, 25.0)).abs() < 1e-6, "{c:?}");
    assert!((actual(&c[1]) - area(kg, 25.0)).abs() < 1e-6);
    assert_eq!(c[2].actual, Some(0.0));
    assert!(!c[2].pass);
    assert!(
        c[0].name.contains("25° (θf)") && c[2].name.contains("30-θf (θf = 25°: none)"),
        "{c:?}"
    );
    // No GZ at 30° or more can be read below θf.
    assert_eq!(c[3].actual, None);
    assert!(!c[3].pass);
    // GZ rises to θf: its largest value within the range is at θf.
    assert!((actual(&c[4]) - 25.0).abs() < 1e-6, "{:?}", c[4]);
    assert!(c.iter().all(|k| k.margin.is_none_or(|m| m.is_finite())));
}

#[test]
fn a_flooding_angle_of_35_degrees_reads_gz_between_30_and_35() {
    let kg = 7.5;
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    let curve: Vec<f64> = heels.iter().map(|&h| gz(kg, h.min(45.0))).collect();
    let c = imo_general(&heels, &curve, gm(kg), Some(35.0)).unwrap();
    assert!((actual(&c[0]) - area(kg, 30.0)).abs() < 1e-6);
    assert!((actual(&c[1]) - area(kg, 35.0)).abs() < 1e-6);
    assert!((actual(&c[2]) - (area(kg, 35.0) - area(kg, 30.0))).abs() < 1e-6);
    // The curve goes on rising to 45°, but GZ is read only up to θf.
    assert!((actual(&c[3]) - gz(kg, 35.0)).abs() < 1e-9, "{:?}", c[3]);
    assert!((actual(&c[4]) - 35.0).abs() < 1e-6);
    // Without θf the maximum is where the curve peaks.
    let free = imo_general(&heels, &curve, gm(kg), None).unwrap();
    assert!((actual(&free[3]) - gz(kg, 45.0)).abs() < 1e-6);
}

#[test]
fn flooding_angles_below_30_never_give_negative_areas() {
    let heels: Vec<f64> = (0..=90).map(f64::from).collect();
    let curve: Vec<f64> = heels.iter().map(|&h| gz(7.5, h.min(45.0))).collect();
    for f in [0.5, 5.0, 12.5, 29.9, 30.0] {
        let c = imo_general(&heels, &curve, 1.0, Some(f)).unwrap();
        for k in &c[..3] {
            assert!(k.actual.unwrap() >= 0.0, "θf {f}: {k:?}");
        }
        assert!((actual(&c[0]) - area(7.5, f)).abs() < 1e-6, "θf {f}");
        assert_eq!(c[2].actual, Some(0.0));
    }
    for bad in [0.0, -5.0, 180.5, 200.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                imo_general(&heels, &curve, 1.0, Some(bad)),
                Err(HydroError::InvalidParameter { .. })
            ),
            "θf {bad}"
        );
        assert!(
            hull()
                .imo_criteria(&load(7.5), 1.025, Axis::Fixed, Some(bad))
                .is_err()
        );
    }
    assert!(imo_general(&heels, &curve, 1.0, Some(180.0)).is_ok());
}

#[test]
fn negative_gm_is_judged_upright_and_the_angle_of_loll_reported() {
    // GM = 5 + 10/3 − 8.6 = −0.2667 m: the box lolls to tan φ = √(−2GM/BM) = 0.4.
    let kg = 8.6;
    assert!(gm(kg) < 0.0);
    let loll = (-2.0 * gm(kg) / bm()).sqrt().atan().to_degrees();
    assert!((loll - 0.4f64.atan().to_degrees()).abs() < 1e-12);
    let r = hull()
        .imo_criteria(&load(kg), 1.025, Axis::Fixed, None)
        .unwrap();
    // GM0 is the upright one, not the (positive) GM at the angle of loll.
    assert!((r.gm0_m - gm(kg)).abs() < 1e-9, "{}", r.gm0_m);
    let c = &r.criteria;
    assert!((actual(&c[5]) - gm(kg)).abs() < 1e-9 && !c[5].pass && !r.pass);
    let reported = r.angle_of_loll_deg.expect("an angle of loll");
    assert!((reported - loll).abs() < 1e-6, "{reported} vs {loll}");
    // The curve is judged from upright: negative below the loll.
    assert!((actual(&c[0]) - area(kg, 30.0)).abs() < 1e-6);
    let eq = hull().equilibrium(&load(kg), 1.025).unwrap();
    assert_eq!(eq.condition, Condition::Loll);
    assert!(eq.hydrostatics.gmt_m.unwrap() > 0.0);
}

#[test]
fn curves_of_one_point_are_refused_not_a_panic() {
    assert!(matches!(
        imo_general(&[0.0], &[0.0], 1.0, None),
        Err(HydroError::InvalidParameter { .. })
    ));
    assert!(imo_general(&[], &[], 1.0, None).is_err());
    assert!(imo_general(&[0.0, 10.0], &[0.0, f64::NAN], 1.0, None).is_err());
    assert!(imo_general(&[0.0, 10.0], &[0.0, 0.1], f64::INFINITY, None).is_err());
    // Two points suffice, and a curve short of 30° fails what it cannot reach.
    let c = imo_general(&[0.0, 10.0], &[0.0, 0.1], 1.0, None).unwrap();
    assert_eq!(c[0].actual, None);
    assert!(!c[0].pass);
}
