//! Reading and checking meshes: STL (binary, ASCII) and OBJ, welding, and
//! every bad-input path with the error it gives.

use crate::common::tmp;

use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Hull, HydroError, Loading, MeshOptions, Waterplane, builtin, io};

fn tetra() -> RawMesh {
    RawMesh {
        vertices: vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    }
}

#[test]
fn binary_stl_round_trip_welds_to_the_same_hull() {
    let raw = builtin::box_hull(10.0, 4.0, 3.0, [5, 2, 3]).unwrap();
    let path = tmp("box.stl");
    io::write_stl(&path, &raw).unwrap();
    let hull = Hull::from_file(&path).unwrap();
    assert_eq!(hull.mesh().vertices.len(), raw.vertices.len());
    assert!((hull.volume() - 120.0).abs() < 1e-9);
}

#[test]
fn ascii_stl_and_obj_are_read() {
    let t = tetra();
    let mut ascii = String::from("solid t\n");
    for tri in &t.triangles {
        ascii.push_str("facet normal 0 0 0\nouter loop\n");
        for &i in tri {
            let p = t.vertices[i as usize];
            ascii.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        ascii.push_str("endloop\nendfacet\n");
    }
    ascii.push_str("endsolid t\n");
    let path = tmp("tetra.stl");
    std::fs::write(&path, ascii).unwrap();
    let h = Hull::from_file(&path).unwrap();
    assert!((h.volume() - 1.0 / 6.0).abs() < 1e-12);

    let mut obj = String::new();
    for p in &t.vertices {
        obj.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    for tri in &t.triangles {
        obj.push_str(&format!("f {} {} {}\n", tri[0] + 1, tri[1] + 1, tri[2] + 1));
    }
    let path = tmp("tetra.obj");
    std::fs::write(&path, obj).unwrap();
    let h = Hull::from_file(&path).unwrap();
    assert!((h.volume() - 1.0 / 6.0).abs() < 1e-12);
}

#[test]
fn inverted_mesh_is_repaired_with_a_warning() {
    let mut t = tetra();
    for tri in &mut t.triangles {
        tri.swap(1, 2);
    }
    let h = Hull::from_mesh(t).unwrap();
    assert!((h.volume() - 1.0 / 6.0).abs() < 1e-12);
    assert_eq!(h.warnings().len(), 1);
    assert!(h.warnings()[0].contains("inverted"));
}

fn mesh_error(raw: RawMesh) -> String {
    match Hull::from_mesh(raw) {
        Err(HydroError::InvalidMesh(m)) => m,
        other => panic!("expected InvalidMesh, got {other:?}"),
    }
}

#[test]
fn bad_meshes_are_rejected_with_the_reason_and_the_place() {
    let mut open = tetra();
    open.triangles.pop();
    let m = mesh_error(open);
    assert!(
        m.starts_with("open mesh: 3 boundary edges, first near ("),
        "{m}"
    );

    let mut flipped_one = tetra();
    flipped_one.triangles[0].swap(1, 2);
    let m = mesh_error(flipped_one);
    assert!(m.starts_with("inconsistently oriented mesh"), "{m}");

    let mut nonmanifold = tetra();
    let extra = nonmanifold.triangles.clone();
    // A second tetrahedron sharing the edge (0, 1) only by its index pair.
    nonmanifold.vertices.push([0.5, -1.0, 0.0]);
    nonmanifold.vertices.push([0.5, -0.5, -1.0]);
    nonmanifold
        .triangles
        .extend([[0, 4, 1], [0, 1, 5], [0, 5, 4], [1, 4, 5]]);
    let _ = extra;
    let m = mesh_error(nonmanifold);
    assert!(m.starts_with("non-manifold mesh"), "{m}");

    let m = mesh_error(RawMesh::default());
    assert!(m.contains("empty"), "{m}");

    let mut nan = tetra();
    nan.vertices[2][1] = f64::NAN;
    assert!(mesh_error(nan).contains("non-finite"));

    let mut bad_index = tetra();
    bad_index.triangles[0][0] = 99;
    assert!(mesh_error(bad_index).contains("refers to vertex 99"));

    // Two coincident triangles back to back enclose no volume.
    let flat = RawMesh {
        vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        triangles: vec![[0, 1, 2], [0, 2, 1]],
    };
    assert!(mesh_error(flat).contains("no volume"));
}

#[test]
fn bad_files_and_specs_are_typed_errors() {
    assert!(matches!(
        Hull::from_file("/nonexistent/hull.stl"),
        Err(HydroError::Io { .. })
    ));
    let p = tmp("hull.ply");
    std::fs::write(&p, "ply").unwrap();
    assert!(matches!(Hull::from_file(&p), Err(HydroError::Parse { .. })));
    let p = tmp("garbage.stl");
    std::fs::write(&p, [1u8, 2, 3]).unwrap();
    assert!(matches!(Hull::from_file(&p), Err(HydroError::Parse { .. })));
    let p = tmp("empty.stl");
    std::fs::write(&p, []).unwrap();
    assert!(matches!(Hull::from_file(&p), Err(HydroError::Parse { .. })));
    for bad in [
        "box:L=10,B=10",
        "box:L=10,B=10,D=-1",
        "box:L=10,B=x,D=1",
        "box:L=10,B=10,D=10,Q=1",
        "box:L=1,B=1,D=1,nx=0.5",
        "box:L=nan,B=1,D=1",
    ] {
        let e = Hull::from_spec_or_path(bad).unwrap_err();
        assert!(
            matches!(
                e,
                HydroError::InvalidSpec { .. } | HydroError::InvalidParameter { .. }
            ),
            "{bad}: {e:?}"
        );
    }
    assert!(matches!(
        builtin::wigley(100.0, 10.0, 6.0, 5.0, 10, 4, 2),
        Err(HydroError::InvalidParameter { .. })
    ));
}

#[test]
fn out_of_water_fully_submerged_and_impossible_loads_are_reported() {
    let h = Hull::from_spec_or_path("box:L=10,B=4,D=3").unwrap();
    let e = h
        .hydrostatics(
            &Waterplane::from_draft_heel_trim(-1.0, 0.0, 0.0).unwrap(),
            1.025,
            None,
        )
        .unwrap_err();
    assert_eq!(e, HydroError::OutOfWater);
    let e = h
        .hydrostatics(
            &Waterplane::from_draft_heel_trim(5.0, 0.0, 0.0).unwrap(),
            1.025,
            None,
        )
        .unwrap_err();
    assert_eq!(e, HydroError::FullySubmerged);
    let g = Vec3::new(0.0, 0.0, 1.0);
    for v in [0.0, -1.0, 121.0, f64::NAN] {
        let load = Loading {
            volume: v,
            g,
            liquids: Default::default(),
        };
        assert!(h.equilibrium(&load, 1.025).is_err());
        assert!(h.gz_fixed_trim(&load, &[0.0, 10.0], 0.0).is_err());
    }
    let load = Loading::from_volume(60.0, g).unwrap();
    assert!(h.gz_fixed_trim(&load, &[10.0, 0.0], 0.0).is_err());
    assert!(h.gz_fixed_trim(&load, &[0.0, f64::NAN], 0.0).is_err());
    assert!(h.gz_fixed_trim(&load, &[], 0.0).is_err());
    assert!(h.gz_fixed_trim(&load, &[0.0, 190.0], 0.0).is_err());
    assert!(Loading::from_mass(10.0, 0.0, g).is_err());
    assert!(Waterplane::from_draft_heel_trim(1.0, 95.0, 0.0).is_err());
    assert!(Waterplane::new(Vec3::zeros(), 1.0).is_err());
    assert!(
        h.hydrostatics(
            &Waterplane::from_draft_heel_trim(1.0, 0.0, 0.0).unwrap(),
            -1.0,
            None
        )
        .is_err()
    );
}

/// A 10 × 6 × 4 box in 3 × 2 × 2 panels, closed.
fn panel_box() -> RawMesh {
    builtin::box_hull(10.0, 6.0, 4.0, [3, 2, 2]).unwrap()
}

/// The mesh without the triangles all of whose corners satisfy `cut`.
fn without(mut m: RawMesh, cut: impl Fn([f64; 3]) -> bool) -> RawMesh {
    let v = m.vertices.clone();
    m.triangles
        .retain(|t| !t.iter().all(|&i| cut(v[i as usize])));
    m
}

fn prepared(m: RawMesh, opts: MeshOptions) -> Hull {
    let p = opts.prepare(m, false).unwrap();
    let h = Hull::from_mesh(p.mesh).unwrap();
    assert!(h.warnings().is_empty(), "{:?}", h.warnings());
    h
}

#[test]
fn an_open_deck_or_transom_is_capped_exactly() {
    let exact = 10.0 * 6.0 * 4.0;
    for (what, cut) in [
        (
            "deck",
            Box::new(|p: [f64; 3]| p[2] == 4.0) as Box<dyn Fn([f64; 3]) -> bool>,
        ),
        ("transom", Box::new(|p: [f64; 3]| p[0] == -5.0)),
        ("keel", Box::new(|p: [f64; 3]| p[2] == 0.0)),
    ] {
        let open = without(panel_box(), cut);
        let m = mesh_error(open.clone());
        assert!(
            m.starts_with("open mesh") && m.contains("--close-deck"),
            "{what}: {m}"
        );
        let p = MeshOptions {
            close_deck: true,
            ..Default::default()
        }
        .prepare(open, false)
        .unwrap();
        assert_eq!(p.notes.len(), 1, "{:?}", p.notes);
        let h = Hull::from_mesh(p.mesh).unwrap();
        assert!(
            ((h.volume() - exact) / exact).abs() < 1e-12,
            "{what}: {}",
            h.volume()
        );
        assert!(h.warnings().is_empty(), "{:?}", h.warnings());
        // Its hydrostatics are the box's too.
        let s = h
            .hydrostatics(
                &Waterplane::from_draft_heel_trim(2.0, 0.0, 0.0).unwrap(),
                1.0,
                None,
            )
            .unwrap();
        assert!((s.volume_m3 - 120.0).abs() < 1e-10 && (s.waterplane_area_m2 - 60.0).abs() < 1e-10);
    }
    // The deck loop: 2 (3 + 2) edges in the plane z = 4.
    let p = MeshOptions {
        close_deck: true,
        ..Default::default()
    }
    .prepare(without(panel_box(), |p| p[2] == 4.0), false)
    .unwrap();
    assert!(
        p.notes[0].contains("loop of 10 edges in the plane z = 4.0000"),
        "{:?}",
        p.notes
    );
    assert!(p.notes[0].contains("area 60.0000 m²"), "{:?}", p.notes);
    // A closed mesh is left as it is.
    let p = MeshOptions {
        close_deck: true,
        ..Default::default()
    }
    .prepare(panel_box(), false)
    .unwrap();
    assert_eq!(p.mesh, panel_box());
}

#[test]
fn a_deck_and_transom_open_together_are_not_planar_and_say_so() {
    let open = without(without(panel_box(), |p| p[2] == 4.0), |p| p[0] == -5.0);
    let e = MeshOptions {
        close_deck: true,
        ..Default::default()
    }
    .prepare(open, false)
    .unwrap_err();
    assert!(e.to_string().contains("is not planar"), "{e}");
}

#[test]
fn a_half_hull_is_mirrored_into_the_whole() {
    let full = Hull::from_mesh(panel_box()).unwrap();
    // Open on y = 0 (the starboard side removed).
    let half = without(panel_box(), |p| p[1] <= 0.0);
    let m = mesh_error(half.clone());
    assert!(m.contains("centreplane") && m.contains("--mirror"), "{m}");
    let h = prepared(
        half,
        MeshOptions {
            mirror: true,
            ..Default::default()
        },
    );
    assert!(((h.volume() - full.volume()) / full.volume()).abs() < 1e-12);
    assert!((h.centroid() - full.centroid()).norm() < 1e-12);
    assert_eq!(h.triangle_count(), full.triangle_count());
    // A closed half box (its flat side on y = 0) is mirrored too: the
    // centreplane faces go.
    let closed_half = builtin::box_hull(10.0, 3.0, 4.0, [3, 1, 2]).unwrap();
    let shifted = RawMesh {
        vertices: closed_half
            .vertices
            .iter()
            .map(|v| [v[0], v[1] + 1.5, v[2]])
            .collect(),
        ..closed_half
    };
    let p = MeshOptions {
        mirror: true,
        ..Default::default()
    }
    .prepare(shifted, false)
    .unwrap();
    assert!(
        p.notes[0].contains("faces lying in the centreplane were removed"),
        "{:?}",
        p.notes
    );
    let h = Hull::from_mesh(p.mesh).unwrap();
    assert!(
        ((h.volume() - 240.0) / 240.0).abs() < 1e-12,
        "{}",
        h.volume()
    );
    // A whole hull cannot be mirrored.
    let e = MeshOptions {
        mirror: true,
        ..Default::default()
    }
    .prepare(panel_box(), false)
    .unwrap_err();
    assert!(e.to_string().contains("spans y from -3"), "{e}");
    // Mirror then close: a half hull with an open deck.
    let h = prepared(
        without(without(panel_box(), |p| p[1] <= 0.0), |p| p[2] == 4.0),
        MeshOptions {
            mirror: true,
            close_deck: true,
            ..Default::default()
        },
    );
    assert!(((h.volume() - 240.0) / 240.0).abs() < 1e-12);
}

#[test]
fn units_and_scale_bring_a_file_into_metres_and_odd_sizes_are_warned_about() {
    let mm = panel_box().scaled(1000.0);
    let p = tmp("box_mm.stl");
    io::write_stl(&p, &mm).unwrap();
    let h = Hull::from_file(&p).unwrap();
    assert!(
        h.warnings()
            .iter()
            .any(|w| w.contains("implausible") && w.contains("--units")),
        "{:?}",
        h.warnings()
    );
    let opts = MeshOptions {
        units: "mm".parse().unwrap(),
        ..Default::default()
    };
    let h = Hull::from_file_with(&p, &opts).unwrap();
    assert!(h.warnings().is_empty(), "{:?}", h.warnings());
    assert!(
        ((h.volume() - 240.0) / 240.0).abs() < 1e-12,
        "{}",
        h.volume()
    );
    assert!(h.notes()[0].contains("scaled by 0.001"), "{:?}", h.notes());
    let opts = MeshOptions {
        scale: 2.0,
        ..Default::default()
    };
    let h = Hull::from_spec_or_path_with("box:L=10,B=6,D=4", &opts).unwrap();
    assert!(((h.volume() - 8.0 * 240.0) / 1920.0).abs() < 1e-12);
    for (u, m) in [("cm", 0.01), ("m", 1.0), ("in", 0.0254), ("ft", 0.3048)] {
        assert_eq!(u.parse::<capsize_hydro::Units>().unwrap().metres(), m);
    }
    assert!("yd".parse::<capsize_hydro::Units>().is_err());
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let o = MeshOptions {
            scale: bad,
            ..Default::default()
        };
        assert!(
            Hull::from_spec_or_path_with("box:L=1,B=1,D=1", &o).is_err(),
            "{bad}"
        );
    }
    let o = MeshOptions {
        scale: 1e300,
        ..Default::default()
    };
    assert!(Hull::from_spec_or_path_with("box:L=1e10,B=1,D=1", &o).is_err());
}

#[test]
fn the_weld_tolerance_closes_a_mesh_whose_corners_do_not_quite_meet() {
    // Each triangle's corners moved by up to 3 µm, differently per triangle.
    let b = panel_box();
    let mut soup = vec![];
    for (k, t) in b.triangles.iter().enumerate() {
        let mut tri = [[0.0; 3]; 3];
        for c in 0..3 {
            let v = b.vertices[t[c] as usize];
            let j = ((k * 7 + c * 3) % 13) as f64 / 13.0 - 0.5;
            tri[c] = [v[0] + 6e-6 * j, v[1] - 6e-6 * j, v[2] + 3e-6 * j];
        }
        soup.push(tri);
    }
    let raw = RawMesh::from_soup(&soup);
    let e = MeshOptions::default().prepare(raw.clone(), true).unwrap();
    assert!(Hull::from_mesh(e.mesh).is_err());
    let opts = MeshOptions {
        weld_tol: Some(1e-4),
        ..Default::default()
    };
    let p = opts.prepare(raw.clone(), true).unwrap();
    assert!(
        p.notes[0].contains("welded with tolerance 0.0001 m"),
        "{:?}",
        p.notes
    );
    let h = Hull::from_mesh(p.mesh).unwrap();
    assert!(
        ((h.volume() - 240.0) / 240.0).abs() < 1e-5,
        "{}",
        h.volume()
    );
    // Zero welds only equal points; a negative tolerance is refused.
    let exact = MeshOptions {
        weld_tol: Some(0.0),
        ..Default::default()
    }
    .prepare(
        RawMesh::from_soup(&[[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]; 2]),
        true,
    )
    .unwrap();
    assert_eq!(exact.mesh.vertices.len(), 3);
    let neg = MeshOptions {
        weld_tol: Some(-1.0),
        ..Default::default()
    };
    assert!(neg.prepare(raw, true).is_err());
}

/// A T-junction: an edge of the cube split on one side only, the gap
/// filled by a triangle with collinear corners, written the wrong way round
/// (as CAD tools may: it has no orientation of its own). It used to be
/// called "inconsistently oriented".
#[test]
fn collinear_triangles_are_turned_round_or_named() {
    let mut m = builtin::box_hull(1.0, 1.0, 1.0, [1, 1, 1]).unwrap();
    let a_tri = m.triangles[0];
    let (a, b) = (a_tri[0], a_tri[1]);
    let k = m
        .triangles
        .iter()
        .position(|t| (0..3).any(|i| t[i] == b && t[(i + 1) % 3] == a))
        .unwrap();
    let t = m.triangles[k];
    let i = (0..3).find(|&i| t[i] == b).unwrap();
    let x = t[(i + 2) % 3];
    let (pa, pb) = (m.vertices[a as usize], m.vertices[b as usize]);
    let mid = m.vertices.len() as u32;
    m.vertices.push([
        (pa[0] + pb[0]) / 2.0,
        (pa[1] + pb[1]) / 2.0,
        (pa[2] + pb[2]) / 2.0,
    ]);
    m.triangles[k] = [b, mid, x];
    m.triangles.push([mid, a, x]);
    let mut wrong = m.clone();
    wrong.triangles.push([a, b, mid]);
    let h = Hull::from_mesh(wrong.clone()).unwrap();
    assert!((h.volume() - 1.0).abs() < 1e-12);
    assert!(
        h.warnings()[0].contains("collinear corners"),
        "{:?}",
        h.warnings()
    );
    // Twice over it cannot be repaired, and is named for what it is.
    wrong.triangles.push([a, b, mid]);
    let e = mesh_error(wrong);
    assert!(
        e.starts_with("degenerate mesh: 2 triangles with collinear corners"),
        "{e}"
    );
}

#[test]
fn bad_files_have_clear_messages() {
    let parse = |bytes: &[u8], name: &str| {
        let p = tmp(name);
        std::fs::write(&p, bytes).unwrap();
        match Hull::from_file(&p) {
            Err(HydroError::Parse { reason, .. }) => reason,
            other => panic!("{name}: expected a parse error, got {other:?}"),
        }
    };
    // Random bytes.
    let noise: Vec<u8> = (0..1000u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    let m = parse(&noise, "noise.stl");
    assert!(m.starts_with("not an STL file"), "{m}");
    assert!(parse(b"abc", "short.stl").contains("shorter than the 84-byte header"));
    // A valid binary STL, truncated.
    let p = tmp("whole.stl");
    io::write_stl(&p, &panel_box()).unwrap();
    let whole = std::fs::read(&p).unwrap();
    let n = panel_box().triangles.len();
    let m = parse(&whole[..whole.len() - 30], "cut.stl");
    assert!(
        m.contains("truncated") && m.contains(&format!("announces {n} triangles")),
        "{m}"
    );
    // A triangle count past the end of the file.
    let mut big = whole.clone();
    big[80..84].copy_from_slice(&1_000_000u32.to_le_bytes());
    assert!(parse(&big, "count.stl").contains("announces 1000000 triangles"));
    // An infinite coordinate.
    let mut inf = whole.clone();
    inf[84 + 12..84 + 16].copy_from_slice(&f32::INFINITY.to_le_bytes());
    let m = parse(&inf, "inf.stl");
    assert!(m.contains("non-finite") && m.contains("inf"), "{m}");
    // Garbage after "solid" is not ASCII STL.
    assert!(parse(b"solid x\nfoo bar\n", "ascii.stl").contains("not a valid ASCII STL"));
    // OBJ faces must refer to vertices.
    let m = parse(b"v 0 0 0\nv 1 0 0\nf 1 2 3\n", "bad.obj");
    assert!(m.contains("refers to no vertex"), "{m}");
    let m = parse(b"v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "inf.obj");
    assert!(m.contains("non-finite"), "{m}");
    // A directory, a file without extension, an unknown spec.
    let dir = tmp("a_dir.stl");
    std::fs::create_dir_all(&dir).unwrap();
    let e = Hull::from_file(&dir).unwrap_err();
    assert!(
        matches!(e, HydroError::Io { .. }) && e.to_string().contains("is a directory"),
        "{e}"
    );
    let e = Hull::from_spec_or_path("sphere:R=3").unwrap_err();
    assert!(
        matches!(e, HydroError::InvalidSpec { .. })
            && e.to_string().contains("unknown hull kind \"sphere\"")
            && e.to_string().contains("box:L=,B=,D="),
        "{e}"
    );
    let e = Hull::from_spec_or_path("/nonexistent/hull").unwrap_err();
    assert!(matches!(e, HydroError::Io { .. }), "{e}");
    let noext = tmp("hull_without_extension");
    std::fs::write(&noext, &whole).unwrap();
    let e = Hull::from_file(&noext).unwrap_err().to_string();
    assert!(
        e.contains("no file extension") && e.contains("built-in spec"),
        "{e}"
    );
}
