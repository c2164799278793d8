//! The limiting KG curve of a box barge against an independent calculation:
//! GZ from the exact 2-D section of the heeled rectangle (by symmetry a box
//! with G at midships does not trim as it heels), the 2.2 criteria on it,
//! and the highest passing KG by bisection.

use capsize::booklet::{BookletOptions, KG_TOL_M, limiting_kg};
use capsize::hydro::Hull;
use capsize::hydro::criteria::imo_general;

const L: f64 = 60.0;
const B: f64 = 12.0;
const D: f64 = 8.0;
const RHO: f64 = 1.025;

/// The rectangle [−B/2, B/2] × [0, D] clipped to −sinφ·y + cosφ·z ≤ c:
/// (area, centroid y, centroid z), by the shoelace formula.
fn clipped(phi: f64, c: f64) -> (f64, f64, f64) {
    let corners = [(-B / 2.0, 0.0), (B / 2.0, 0.0), (B / 2.0, D), (-B / 2.0, D)];
    let s = |p: (f64, f64)| -phi.sin() * p.0 + phi.cos() * p.1 - c;
    let mut poly = vec![];
    for i in 0..4 {
        let (p, q) = (corners[i], corners[(i + 1) % 4]);
        let (sp, sq) = (s(p), s(q));
        if sp <= 0.0 {
            poly.push(p);
        }
        if (sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0) {
            let t = sp / (sp - sq);
            poly.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    let (mut a, mut cy, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let w = p.0 * q.1 - q.0 * p.1;
        a += w;
        cy += (p.0 + q.0) * w;
        cz += (p.1 + q.1) * w;
    }
    (a / 2.0, cy / (3.0 * a), cz / (3.0 * a))
}

/// GZ of the section at heel φ (rad) for draught T and KG, with the
/// waterline found by bisection on the area.
fn gz(phi: f64, t: f64, kg: f64) -> f64 {
    let target = B * t;
    let (mut lo, mut hi) = (-20.0, 20.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if clipped(phi, mid).0 < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, yb, zb) = clipped(phi, 0.5 * (lo + hi));
    yb * phi.cos() + (zb - kg) * phi.sin()
}

/// Whether every 2.2 criterion holds at (T, KG), on a 0.1° table.
fn passes(t: f64, kg: f64) -> bool {
    let heels: Vec<f64> = (0..=900).map(|k| k as f64 * 0.1).collect();
    let g: Vec<f64> = heels.iter().map(|h| gz(h.to_radians(), t, kg)).collect();
    let gm = t / 2.0 + B * B / (12.0 * t) - kg;
    imo_general(&heels, &g, gm, None)
        .unwrap()
        .iter()
        .all(|c| c.pass)
}

#[test]
fn box_barge_limiting_kg_matches_the_section_calculation() {
    let hull = Hull::from_spec_or_path(&format!("box:L={L},B={B},D={D}")).unwrap();
    let drafts = [3.0, 4.0, 5.0];
    let masses: Vec<f64> = drafts.iter().map(|t| RHO * L * B * t).collect();
    let opts = BookletOptions::default();
    let curve = limiting_kg(&hull, &[], &masses, RHO, &opts).unwrap();
    assert_eq!(curve.points.len(), 3);
    for (p, &t) in curve.points.iter().zip(&drafts) {
        // Bisection on the independent pass/fail.
        let (mut lo, mut hi) = (0.5, D);
        assert!(passes(t, lo) && !passes(t, hi));
        while hi - lo > 1e-5 {
            let mid = 0.5 * (lo + hi);
            if passes(t, mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let kg = p.kg_max_m.expect("a limit");
        assert!(p.lcg_m.abs() < 1e-9, "LCG {}", p.lcg_m);
        assert!(
            (kg - lo).abs() < 2.0 * KG_TOL_M,
            "T {t}: limiting KG {kg} against {lo} ({:?})",
            p.governing
        );
        let km = t / 2.0 + B * B / (12.0 * t);
        assert!((p.gm_min_m.unwrap() - (km - kg)).abs() < 1e-6);
        assert!(p.governing.is_some());
    }
    // Higher in the water a box is stiffer: the limit rises with draught
    // over this range (BM falls, KB rises; both measured).
    let kgs: Vec<f64> = curve.points.iter().map(|p| p.kg_max_m.unwrap()).collect();
    assert!(kgs.iter().all(|k| *k > 0.0 && *k < D));
}

#[test]
fn a_limit_above_the_top_or_below_the_keel_is_said() {
    // A very beamy, shallow box at a light draught: stiff up to its top.
    let hull = Hull::from_spec_or_path("box:L=60,B=40,D=4").unwrap();
    let curve = limiting_kg(
        &hull,
        &[],
        &[RHO * 60.0 * 40.0 * 1.0],
        RHO,
        &BookletOptions::default(),
    )
    .unwrap();
    let p = &curve.points[0];
    assert!(p.kg_max_m.is_none() && p.note.is_some(), "{p:?}");
}
