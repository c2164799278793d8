//! Reading and checking meshes: STL (binary, ASCII) and OBJ, welding, and
//! every bad-input path with the error it gives.

use capsize::hydro::math::Vec3;
use capsize::hydro::mesh::RawMesh;
use capsize::hydro::{Hull, HydroError, Loading, Waterplane, builtin, io};
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("capsize-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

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
        let load = Loading { volume: v, g };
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
