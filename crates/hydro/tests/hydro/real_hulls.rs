//! Real hulls: the trial-size ship and its CAD variants, the deck edge as
//! the sheer line on a hull with a bulb, a sonar dome and a stern shelf,
//! sliver and crack repair, and the freeboard at every point of a GZ curve.
//!
//! Independent routes: the variants are three different surfaces of one
//! solid (closed; open deck capped by `close_deck`; port half in mm,
//! mirrored) read back from STL; the midship section area is the closed
//! form of the polygon B·T − 2R² + n·R²·sin(π/2n) (rectangle less two bilge
//! corners, each the square R² less the n-triangle fan from the bilge
//! centre), which tends to the circle's B·T − (4 − π)/2·R²; on a hull
//! wall-sided across the waterline at every station, heeling about the
//! centreline keeps each station's volume (equal wedges), so the waterline
//! pivots about (y = 0, z = T) and the deck edge at B/2 reaches the water at
//! tan φ = (D − T)/(B/2), the freeboard normal to the plane being
//! (D − T − (B/2)·tan φ)·cos φ.

use capsize_hydro::builtin::{
    self, TrialResolution, TrialVariant, trial_ship, trial_ship_variant, trial_ship_with_appendages,
};
use capsize_hydro::io::write_stl;
use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::repair::Units;
use capsize_hydro::{Axis, Hull, Loading, MeshOptions, Orientation, Waterplane};
use std::path::PathBuf;

const L: f64 = 120.0;
const B: f64 = 20.0;
const D: f64 = 12.0;
const R: f64 = 2.0;

fn coarse() -> TrialResolution {
    TrialResolution {
        nx: 30,
        n_bottom: 3,
        n_bilge: 6,
        n_side: 5,
    }
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("capsize-real-hulls-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Every coordinate rounded to a multiple of 2⁻¹¹ m: exact in float32 STL
/// in metres (|x| < 64 m: 17 bits) and, times 1000, in millimetres
/// (x·1000 < 65536 with 8 fractional bits: 24 bits).
fn snapped(mut m: RawMesh, factor: f64) -> RawMesh {
    for v in &mut m.vertices {
        for c in v.iter_mut() {
            *c = (*c * 2048.0).round() / 2048.0 * factor;
        }
    }
    m
}

#[test]
fn the_trial_ship_has_about_17k_triangles_and_is_closed() {
    let mesh = trial_ship(L, B, D, R, TrialResolution::default()).unwrap();
    let n = mesh.triangles.len();
    assert!((16_000..18_000).contains(&n), "{n} triangles");
    let (checked, warnings) = mesh.validated().unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert!(checked.signed_volume() > 0.0);
    // The spec builds the same mesh.
    let spec = capsize_hydro::spec::parse("trial:L=120,B=20,D=12,R=2").unwrap();
    assert_eq!(spec.triangles.len(), n);
}

#[test]
fn the_closed_open_deck_and_half_mm_variants_agree() {
    let build = |v| {
        snapped(
            trial_ship_variant(L, B, D, R, coarse(), v, u64::MAX).unwrap(),
            1.0,
        )
    };
    let closed = build(TrialVariant::Closed);
    let open = build(TrialVariant::OpenDeck);
    let half_mm = snapped(
        trial_ship_variant(L, B, D, R, coarse(), TrialVariant::PortHalf, u64::MAX).unwrap(),
        1000.0,
    );
    assert!(open.triangles.len() < closed.triangles.len());
    assert!(half_mm.vertices.iter().all(|v| v[1] >= 0.0));
    let (pc, po, ph) = (tmp("closed.stl"), tmp("open.stl"), tmp("half_mm.stl"));
    write_stl(&pc, &closed).unwrap();
    write_stl(&po, &open).unwrap();
    write_stl(&ph, &half_mm).unwrap();
    // The open deck and the half hull are refused as they are.
    assert!(
        Hull::from_file(&po)
            .unwrap_err()
            .to_string()
            .contains("open mesh")
    );
    assert!(
        Hull::from_file(&ph)
            .unwrap_err()
            .to_string()
            .contains("open mesh")
    );
    let hc = Hull::from_file(&pc).unwrap();
    let ho = Hull::from_file_with(
        &po,
        &MeshOptions {
            close_deck: true,
            ..Default::default()
        },
    )
    .unwrap();
    let hh = Hull::from_file_with(
        &ph,
        &MeshOptions {
            units: Units::Millimetre,
            mirror: true,
            close_deck: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        ho.notes()
            .iter()
            .any(|n| n.contains("closed an open boundary loop"))
    );
    assert!(hh.notes().iter().any(|n| n.contains("mirrored")));
    let plane = Waterplane::from_draft_heel_trim(6.0, 0.0, 0.0).unwrap();
    let reference = hc.hydrostatics(&plane, 1.025, None).unwrap();
    for h in [&ho, &hh] {
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
        assert!(
            rel(h.volume(), hc.volume()) < 1e-9,
            "{} {} {:?}",
            h.volume(),
            hc.volume(),
            h.notes()
        );
        let s = h.hydrostatics(&plane, 1.025, None).unwrap();
        assert!(rel(s.volume_m3, reference.volume_m3) < 1e-9);
        assert!(rel(s.cob_m[2], reference.cob_m[2]) < 1e-9, "KB");
        assert!(rel(s.cob_m[0], reference.cob_m[0]) < 1e-9, "LCB");
        assert!(rel(s.bmt_m, reference.bmt_m) < 1e-9, "BM");
    }
    // The snapped mesh is the builder's to within the snapping.
    let exact = Hull::from_mesh(trial_ship(L, B, D, R, coarse()).unwrap()).unwrap();
    assert!((exact.volume() - hc.volume()).abs() < 1e-5 * exact.volume());
}

#[test]
fn the_midship_section_area_is_the_closed_form() {
    let t = 6.0;
    let mut circle_errors = vec![];
    for n_bilge in [6usize, 12, 24] {
        let n = TrialResolution {
            n_bilge,
            ..coarse()
        };
        let hull = Hull::from_mesh(trial_ship(L, B, D, R, n).unwrap()).unwrap();
        // A slice of the parallel midbody (x from −0.2·L to 0.15·L) below T.
        let (x0, x1) = (-20.0, 15.0);
        let inf = f64::INFINITY;
        let slice = hull
            .cut_box(Vec3::new(x0, -inf, -inf), Vec3::new(x1, inf, t))
            .unwrap();
        let area = slice.volume() / (x1 - x0);
        let nb = n_bilge as f64;
        let polygon = B * t - 2.0 * R * R + nb * R * R * (std::f64::consts::PI / (2.0 * nb)).sin();
        assert!((area - polygon).abs() < 1e-9 * polygon, "{area} {polygon}");
        let circle = B * t - (4.0 - std::f64::consts::PI) / 2.0 * R * R;
        circle_errors.push((area - circle).abs());
    }
    // Second order in the bilge segments: each doubling quarters the error.
    for w in circle_errors.windows(2) {
        assert!((w[0] / w[1] - 4.0).abs() < 0.05, "{circle_errors:?}");
    }
}

/// The hull with a bulb, a sonar dome and a stern shelf, level at T with
/// G over the centre of buoyancy.
fn appended(t: f64) -> (Hull, Loading) {
    let hull = Hull::from_mesh(trial_ship_with_appendages(L, B, D, R, coarse()).unwrap()).unwrap();
    let level = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    let hs = hull.hydrostatics(&level, 1.025, None).unwrap();
    let load = Loading::from_volume(hs.volume_m3, Vec3::new(hs.cob_m[0], 0.0, 6.0)).unwrap();
    (hull, load)
}

#[test]
fn the_deck_edge_is_the_sheer_line_not_the_top_of_a_dome_or_bulb() {
    let t = 8.5;
    let (hull, load) = appended(t);
    let (lo, _) = hull.bounds();
    assert!(lo.z < -1.0, "the dome hangs below the keel");
    let edge = hull.deck_edge();
    assert!(!edge.is_empty());
    for p in &edge {
        assert!((p.z - D).abs() < 1e-12, "{p:?} is not on the deck");
        assert!(p.x.abs() <= 0.5 * L + 1e-12, "{p:?} is off the hull's ends");
    }
    // The sheer line at the midbody, both sides.
    for side in [1.0, -1.0] {
        assert!(
            edge.iter()
                .any(|p| p.x == 0.0 || (p.y - side * 0.5 * B).abs() < 1e-12)
        );
    }
    let upright = Waterplane::from_draft_heel_trim(t, 0.0, 0.0).unwrap();
    assert!((hull.freeboard(&upright).unwrap() - (D - t)).abs() < 1e-12);
    let o = Orientation {
        axis: Axis::X,
        theta0: 0.0,
        psi: 0.0,
    };
    let expected = ((D - t) / (0.5 * B)).atan().to_degrees();
    for max in [60.0, -60.0] {
        let a = hull.deck_immersion_angle(&load, &o, max).unwrap().unwrap();
        assert!((a.abs() - expected).abs() < 1e-8, "{a} vs {expected}");
    }
}

#[test]
fn the_freeboard_at_every_gz_point_of_a_box() {
    let (l, b, d, t) = (40.0, 10.0, 10.0, 4.0);
    let hull = Hull::from_mesh(builtin::box_hull(l, b, d, [8, 4, 5]).unwrap()).unwrap();
    let load = Loading::from_volume(l * b * t, Vec3::new(0.0, 0.0, 3.0)).unwrap();
    let o = Orientation {
        axis: Axis::X,
        theta0: 0.0,
        psi: 0.0,
    };
    // Wall-sided until the bilge emerges at atan(T/(B/2)) = 38.7°.
    let heels: Vec<f64> = (0..=7).map(|k| 5.0 * f64::from(k)).collect();
    let curve = hull.gz_free_trim(&load, &heels, &o).unwrap();
    let fb = hull
        .freeboards_on_curve(&load, &o, &curve, &hull.deck_edge())
        .unwrap();
    for (h, f) in heels.iter().zip(&fb) {
        let phi = h.to_radians();
        let want = (d - t - 0.5 * b * phi.tan()) * phi.cos();
        let got = f.unwrap();
        assert!((got - want).abs() < 1e-9, "at {h}°: {got} vs {want}");
    }
    // Past the deck edge's immersion (50.2°) the freeboard is negative.
    let deep = hull.gz_free_trim(&load, &[0.0, 30.0, 55.0], &o).unwrap();
    let f = hull
        .freeboards_on_curve(&load, &o, &deep, &hull.deck_edge())
        .unwrap();
    assert!(f[2].unwrap() < 0.0);
    // No deck edge, no freeboard.
    assert!(
        hull.freeboards_on_curve(&load, &o, &deep, &[])
            .unwrap()
            .iter()
            .all(Option::is_none)
    );
}

/// The vertices a and b of an edge of the stem (x = L/2) in the
/// centreplane: the stem cap's centre and the keel's end.
fn stem_edge(mesh: &RawMesh) -> (u32, u32) {
    let on = |i: u32| {
        let v = mesh.vertices[i as usize];
        (v[0] - 0.5 * L).abs() < 1e-9 && v[1].abs() < 1e-12
    };
    for t in &mesh.triangles {
        for j in 0..3 {
            let (a, b) = (t[j], t[(j + 1) % 3]);
            if on(a) && on(b) {
                return (a, b);
            }
        }
    }
    panic!("no centreplane edge at the stem");
}

#[test]
fn a_sliver_hanging_at_the_stem_is_removed_and_reported() {
    let clean = trial_ship(L, B, D, R, coarse()).unwrap();
    let v0 = Hull::from_mesh(clean.clone()).unwrap().volume();
    let (a, b) = stem_edge(&clean);
    let mut bad = clean.clone();
    let (pa, pb) = (bad.vertices[a as usize], bad.vertices[b as usize]);
    // Its apex 10 µm off the middle of the edge, in the centreplane's normal.
    let c = [0.5 * (pa[0] + pb[0]), 1e-5, 0.5 * (pa[2] + pb[2])];
    bad.vertices.push(c);
    let ci = (bad.vertices.len() - 1) as u32;
    bad.triangles.push([a, b, ci]);
    let e = bad.clone().validated().unwrap_err().to_string();
    assert!(e.contains("open mesh: 2 boundary edges"), "{e}");
    let prepared = MeshOptions::default().prepare(bad, true).unwrap();
    assert!(
        prepared
            .notes
            .iter()
            .any(|n| n.contains("removed 1 sliver triangles")),
        "{:?}",
        prepared.notes
    );
    let hull = Hull::from_mesh(prepared.mesh).unwrap();
    assert!((hull.volume() - v0).abs() < 1e-9 * v0);
    // The same without the tolerance: the repair needs the sliver within it.
    let mut wide = clean.clone();
    wide.vertices.push([c[0], 0.05, c[2]]);
    wide.triangles.push([a, b, ci]);
    let p = MeshOptions::default().prepare(wide, true).unwrap();
    assert!(Hull::from_mesh(p.mesh).is_err());
}

#[test]
fn a_crack_at_a_t_junction_is_welded_and_reported() {
    let clean = trial_ship(L, B, D, R, coarse()).unwrap();
    let v0 = Hull::from_mesh(clean.clone()).unwrap().volume();
    let (a, b) = stem_edge(&clean);
    let mut bad = clean.clone();
    // One of the edge's two triangles split at a vertex 0.1 µm off its
    // middle; the other left whole: a crack of three open edges.
    let k = bad
        .triangles
        .iter()
        .position(|t| (0..3).any(|j| t[j] == a && t[(j + 1) % 3] == b))
        .unwrap();
    let (pa, pb) = (bad.vertices[a as usize], bad.vertices[b as usize]);
    bad.vertices
        .push([0.5 * (pa[0] + pb[0]) + 1e-7, 0.0, 0.5 * (pa[2] + pb[2])]);
    let ci = (bad.vertices.len() - 1) as u32;
    let t = bad.triangles[k];
    let j = (0..3).find(|&j| t[j] == a).unwrap();
    let x = t[(j + 2) % 3];
    bad.triangles[k] = [a, ci, x];
    bad.triangles.push([ci, b, x]);
    let e = bad.clone().validated().unwrap_err().to_string();
    assert!(e.contains("open mesh: 3 boundary edges"), "{e}");
    let prepared = MeshOptions::default().prepare(bad, true).unwrap();
    assert!(
        prepared
            .notes
            .iter()
            .any(|n| n.contains("welded 1 T-junctions")),
        "{:?}",
        prepared.notes
    );
    let hull = Hull::from_mesh(prepared.mesh).unwrap();
    assert!((hull.volume() - v0).abs() < 1e-9 * v0);
    // A closed mesh is left alone.
    let same = MeshOptions::default().prepare(clean.clone(), true).unwrap();
    assert!(same.notes.is_empty());
    assert_eq!(same.mesh.triangles.len(), clean.triangles.len());
}
