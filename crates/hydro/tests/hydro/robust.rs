//! Bad and edge input never panics: single heels, empty lists, NaN and ∞,
//! meshes over the triangle budget, and property tests of the STL and OBJ
//! readers (arbitrary bytes, mutated valid files) and the spec parser.

use capsize_hydro::free_trim::BalanceSolver;
use capsize_hydro::math::Vec3;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Axis, Hull, HydroError, Loading, Orientation, builtin, io, limits, spec};
use proptest::prelude::*;

fn small_box() -> Hull {
    Hull::from_mesh(builtin::box_hull(10.0, 4.0, 3.0, [2, 2, 2]).unwrap()).unwrap()
}

fn load() -> Loading {
    Loading::from_volume(60.0, Vec3::new(0.0, 0.0, 1.0)).unwrap()
}

#[test]
fn a_single_heel_gives_a_single_point() {
    let h = small_box();
    for heels in [[5.0], [10.0], [0.0], [-180.0], [180.0]] {
        let c = h.gz_fixed_trim(&load(), &heels, 0.0).unwrap();
        assert_eq!(c.points.len(), 1);
        // GM0 comes from the upright waterplane, so the heel 0 alone has it:
        // KB + BM − KG = 0.75 + 16/18 − 1; any other single heel has none.
        if heels[0] == 0.0 {
            let gm0 = c.summary.gm0_m.unwrap();
            assert!((gm0 - (0.75 + 16.0 / 18.0 - 1.0)).abs() < 1e-12, "{gm0}");
        } else {
            assert_eq!(c.summary.gm0_m, None, "no upright point, no GM0");
        }
        assert!(c.summary.gz_max_m.is_finite());
        for axis in [Axis::Fixed, Axis::X, Axis::Y, Axis::Z] {
            let o = Orientation {
                axis,
                theta0: 0.0,
                psi: 0.0,
            };
            for solver in [BalanceSolver::Newton, BalanceSolver::Krylov] {
                let c = h.gz_free_trim_with(&load(), &heels, &o, solver).unwrap();
                assert_eq!(c.points.len(), 1);
            }
        }
        let kn = h.kn_curves(&[60.0], &heels).unwrap();
        assert_eq!((kn.len(), kn[0].len()), (1, 1));
    }
    // At heel 5° alone the wall-sided GZ still holds: T = 1.5, BM = 16/18, GM = 0.75 + BM − 1.
    let c = h.gz_fixed_trim(&load(), &[5.0], 0.0).unwrap();
    let (bm, p) = (16.0 / 18.0, 5f64.to_radians());
    let exact = p.sin() * (0.75 + bm - 1.0 + 0.5 * bm * p.tan().powi(2));
    assert!((c.points[0].gz_m - exact).abs() < 1e-12);
}

#[test]
fn empty_and_non_finite_inputs_are_typed_errors() {
    let h = small_box();
    let o = Orientation {
        axis: Axis::Z,
        theta0: 0.0,
        psi: 0.0,
    };
    let bad_heels: [&[f64]; 5] = [
        &[],
        &[f64::NAN],
        &[0.0, f64::INFINITY],
        &[0.0, 0.0],
        &[200.0],
    ];
    for heels in bad_heels {
        assert!(matches!(
            h.gz_fixed_trim(&load(), heels, 0.0),
            Err(HydroError::InvalidParameter { .. })
        ));
        assert!(h.gz_free_trim(&load(), heels, &o).is_err());
        assert!(h.kn_curves(&[60.0], heels).is_err());
    }
    assert!(h.kn_curves(&[], &[0.0, 10.0]).is_err());
    assert!(h.kn_curves(&[f64::NAN], &[0.0, 10.0]).is_err());
    assert!(h.gz_fixed_trim(&load(), &[0.0], f64::NAN).is_err());
    assert!(h.azimuth_scan(&load(), f64::NAN, &o, 36).is_err());
    assert!(h.azimuth_scan(&load(), 10.0, &o, 0).is_err());
    for g in [f64::NAN, f64::INFINITY] {
        assert!(Loading::from_volume(60.0, Vec3::new(0.0, 0.0, g)).is_err());
        assert!(Loading::from_volume(g, Vec3::zeros()).is_err());
    }
    for rho in [0.0, -1.0, f64::NAN] {
        assert!(h.equilibrium(&load(), rho).is_err());
        assert!(h.upright(&load(), rho).is_err());
        assert!(h.imo_criteria(&load(), rho, Axis::Fixed, None).is_err());
    }
    assert!(h.roll_table(&load(), 1.025, Axis::Fixed).is_ok());
}

#[test]
fn meshes_over_the_triangle_budget_are_refused_before_they_are_built() {
    // 13.7 GB were allocated for this before.
    let e =
        Hull::from_spec_or_path("box:L=10,B=10,D=10,nx=100000,ny=100000,nz=100000").unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, HydroError::TooLarge { .. }), "{e:?}");
    assert!(
        m.contains("120000000000 triangles") && m.contains(limits::ENV_MAX_TRIANGLES),
        "{m}"
    );
    assert!(builtin::box_hull(10.0, 10.0, 10.0, [100_000; 3]).is_err());
    assert!(builtin::wigley(100.0, 10.0, 6.0, 10.0, 100_000, 100_000, 10).is_err());
    assert!(builtin::vertical_cylinder(1.0, 1.0, 100_000, 100_000).is_err());
    // The estimate is the count: refused one below it, built at it.
    for (s, budget) in [
        ("box:L=10,B=6,D=4,nx=5,ny=3,nz=2", 4 * (15 + 6 + 10)),
        (
            "pontoon:L=10,B_aft=6,B_fwd=2,H=4,nx=5,ny=3,nz=2",
            4 * (15 + 6 + 10),
        ),
        ("hcyl:R=1,L=4,n=12,nx=3", 2 * 12 * 4),
        ("vcyl:R=1,H=4,n=12,nz=3", 2 * 12 * 4),
    ] {
        let m = spec::parse_within(s, budget as u64).unwrap();
        assert_eq!(m.triangles.len(), budget, "{s}");
        assert!(
            matches!(
                spec::parse_within(s, budget as u64 - 1),
                Err(HydroError::TooLarge { .. })
            ),
            "{s}"
        );
    }
    // The Wigley estimate is an upper bound (centreplane slivers are left out).
    let s = "wigley:L=100,B=10,T=6,D=10,nx=8,nz_below=4,nz_above=2";
    let n = spec::parse_within(s, 1_000_000).unwrap().triangles.len() as u64;
    assert!(n <= 8 * (4 * 6 + 2) && spec::parse_within(s, 8 * (4 * 6 + 2)).is_ok());
    // Files too: a binary STL announcing more than the budget.
    let mut bytes = vec![0u8; 84 + 50 * 3];
    bytes[80..84].copy_from_slice(&3u32.to_le_bytes());
    let e = io::parse_stl(&bytes, "f.stl", 2).unwrap_err();
    assert!(e.contains("over the budget of 2 triangles"), "{e}");
    assert!(limits::max_triangles() >= 1);
}

/// A small valid binary STL: the box as a triangle soup.
fn box_stl_bytes() -> Vec<u8> {
    let m = builtin::box_hull(2.0, 1.0, 1.0, [2, 1, 1]).unwrap();
    let mut out = vec![0u8; 80];
    out.extend((m.triangles.len() as u32).to_le_bytes());
    for t in &m.triangles {
        out.extend([0u8; 12]);
        for &i in t {
            for c in m.vertices[i as usize] {
                out.extend((c as f32).to_le_bytes());
            }
        }
        out.extend([0u8; 2]);
    }
    out
}

fn box_ascii_stl() -> String {
    let m = builtin::box_hull(2.0, 1.0, 1.0, [2, 1, 1]).unwrap();
    let mut s = String::from("solid box\n");
    for t in &m.triangles {
        s.push_str("facet normal 0 0 0\nouter loop\n");
        for &i in t {
            let v = m.vertices[i as usize];
            s.push_str(&format!("vertex {} {} {}\n", v[0], v[1], v[2]));
        }
        s.push_str("endloop\nendfacet\n");
    }
    s.push_str("endsolid box\n");
    s
}

fn box_obj() -> String {
    let m = builtin::box_hull(2.0, 1.0, 1.0, [2, 1, 1]).unwrap();
    let mut s = String::new();
    for v in &m.vertices {
        s.push_str(&format!("v {} {} {}\n", v[0], v[1], v[2]));
    }
    for t in &m.triangles {
        s.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
    }
    s
}

/// Whatever a reader returned must go through the rest of the pipeline
/// without a panic.
fn check_all_the_way(raw: RawMesh) {
    if let Ok(p) = capsize_hydro::MeshOptions::default().prepare(raw, true)
        && let Ok(h) = Hull::from_mesh(p.mesh)
    {
        assert!(h.volume() > 0.0);
    }
}

#[test]
fn the_valid_files_used_by_the_properties_are_read() {
    let (m, w) = io::parse_stl(&box_stl_bytes(), "b", 1000).unwrap();
    assert!(w.is_empty());
    let a = io::parse_stl(box_ascii_stl().as_bytes(), "a", 1000)
        .unwrap()
        .0;
    let o = io::parse_obj(&box_obj(), "o", 1000).unwrap();
    for raw in [m.weld(1e-9), a.weld(1e-9), o] {
        let h = Hull::from_mesh(raw).unwrap();
        assert!((h.volume() - 2.0).abs() < 1e-6);
    }
    // A binary file whose header begins with "solid" is still binary.
    let mut b = box_stl_bytes();
    b[..5].copy_from_slice(b"solid");
    assert!(io::parse_stl(&b, "b", 1000).is_ok());
    // Trailing bytes after the announced triangles are ignored with a warning.
    let mut b = box_stl_bytes();
    b.extend([0u8; 7]);
    assert_eq!(io::parse_stl(&b, "b", 1000).unwrap().1.len(), 1);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn arbitrary_bytes_never_panic_the_stl_reader(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        if let Ok((raw, _)) = io::parse_stl(&bytes, "x", 10_000) {
            check_all_the_way(raw);
        }
    }

    #[test]
    fn mutated_binary_stl_never_panics(
        edits in prop::collection::vec((0usize..1000, any::<u8>()), 1..8),
        cut in prop::option::of(0usize..1000),
    ) {
        let mut b = box_stl_bytes();
        for (at, v) in edits {
            let k = at % b.len();
            b[k] = v;
        }
        if let Some(c) = cut {
            b.truncate(c % (b.len() + 1));
        }
        if let Ok((raw, _)) = io::parse_stl(&b, "x", 10_000) {
            check_all_the_way(raw);
        }
    }

    #[test]
    fn mutated_ascii_stl_never_panics(
        edits in prop::collection::vec((0usize..4000, prop::sample::select(vec![' ', '\n', '-', 'e', '9', '.', 'x', 'n', 'i'])), 1..6),
        cut in prop::option::of(0usize..4000),
    ) {
        let mut s: Vec<char> = box_ascii_stl().chars().collect();
        for (at, c) in edits {
            let k = at % s.len();
            s[k] = c;
        }
        if let Some(c) = cut {
            s.truncate(c % (s.len() + 1));
        }
        let text: String = s.into_iter().collect();
        if let Ok((raw, _)) = io::parse_stl(text.as_bytes(), "x", 10_000) {
            check_all_the_way(raw);
        }
    }

    #[test]
    fn arbitrary_text_never_panics_the_obj_reader(s in "([vf] [-0-9./ ]{0,12}\n|# x\n|\\PC{0,8}\n){0,12}") {
        if let Ok(raw) = io::parse_obj(&s, "x", 10_000) {
            check_all_the_way(raw);
        }
    }

    #[test]
    fn mutated_obj_never_panics(
        edits in prop::collection::vec((0usize..2000, prop::sample::select(vec![' ', '\n', '-', '0', '9', '/', 'f', 'v', 'e'])), 1..6),
    ) {
        let mut s: Vec<char> = box_obj().chars().collect();
        for (at, c) in edits {
            let k = at % s.len();
            s[k] = c;
        }
        let text: String = s.into_iter().collect();
        if let Ok(raw) = io::parse_obj(&text, "x", 10_000) {
            check_all_the_way(raw);
        }
    }

    #[test]
    fn the_spec_parser_never_panics(
        kind in prop::sample::select(vec!["box", "pontoon", "wigley", "hcyl", "vcyl", "sphere", ""]),
        items in prop::collection::vec(
            (prop::sample::select(vec!["L", "B", "D", "T", "H", "R", "B_aft", "B_fwd", "n", "nx", "ny", "nz", "nz_below", "nz_above", "Q"]),
             prop::sample::select(vec!["1", "2.5", "0", "-1", "1e9", "nan", "inf", "x", "", "3", "7", "100001", "0.5"])),
            0..8),
        sep in prop::sample::select(vec![",", ",,", ";"]),
    ) {
        let body: Vec<String> = items.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let s = format!("{kind}:{}", body.join(sep));
        if let Ok(m) = spec::parse_within(&s, 5_000) {
            prop_assert!(m.triangles.len() <= 5_000);
            check_all_the_way(m);
        }
        let _ = Hull::from_spec_or_path(&format!("{s}#"));
    }
}

#[test]
fn loadings_and_planes_built_field_by_field_are_checked_too() {
    use capsize_hydro::Waterplane;
    let h = small_box();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    for g in [
        Vec3::new(f64::NAN, 0.0, 1.0),
        Vec3::new(0.0, f64::INFINITY, 1.0),
    ] {
        let bad = Loading {
            volume: 60.0,
            g,
            liquids: Default::default(),
        };
        assert!(h.equilibrium(&bad, 1.025).is_err());
        assert!(h.gz_fixed_trim(&bad, &[0.0, 10.0], 0.0).is_err());
        assert!(h.gz_free_trim(&bad, &[0.0, 10.0], &o).is_err());
        assert!(h.azimuth_scan(&bad, 10.0, &o, 36).is_err());
        assert!(h.upright(&bad, 1.025).is_err());
    }
    for plane in [
        Waterplane {
            n: Vec3::z(),
            c: f64::NAN,
        },
        Waterplane {
            n: Vec3::new(0.0, 0.0, 2.0),
            c: 1.0,
        },
        Waterplane {
            n: Vec3::new(f64::NAN, 0.0, 1.0),
            c: 1.0,
        },
    ] {
        assert!(h.hydrostatics(&plane, 1.025, None).is_err(), "{plane:?}");
    }
}

#[test]
fn hydrostatics_at_a_draught_refuse_g_below_the_keel() {
    let hull = small_box();
    let plane = capsize_hydro::Waterplane::from_draft_heel_trim(1.0, 0.0, 0.0).unwrap();
    let keel = hull.bounds().0.z;
    let below = hull.hydrostatics(&plane, 1.025, Some(Vec3::new(0.0, 0.0, keel - 0.5)));
    assert!(
        matches!(&below, Err(HydroError::InvalidParameter { name: "KG", .. })),
        "{below:?}"
    );
    // At the keel itself and above, G is accepted and GM = KM − KG.
    let at = hull
        .hydrostatics(&plane, 1.025, Some(Vec3::new(0.0, 0.0, keel)))
        .unwrap();
    assert!((at.gmt_m.unwrap() - (at.km_m - keel)).abs() < 1e-12);
}

#[test]
fn a_g_above_the_longitudinal_metacentre_is_named_as_such() {
    // A 10 m cube half immersed: KM_L = KB + BM_L = 2.5 + 10²/(12·5) ≈ 4.17 m;
    // G at 60 m is far above it, so no trim is stable upright.
    let hull = Hull::from_mesh(builtin::box_hull(10.0, 10.0, 10.0, [2, 2, 2]).unwrap()).unwrap();
    let load = Loading::from_volume(500.0, Vec3::new(0.0, 0.0, 60.0)).unwrap();
    let e = hull.upright(&load, 1.025).unwrap_err();
    match &e {
        HydroError::UnstableInPitch { roots, hl_m } => {
            assert!(*roots >= 1 && *hl_m < 0.0, "{e}");
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("above the longitudinal metacentre"));
}
