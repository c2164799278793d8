//! The public entry points of `capsize-hydro` that take numbers from users,
//! called with arbitrary finite, non-finite, negative, tiny and huge values:
//! each returns `Ok` or a typed `Err`, never panics, and an `Ok` result has
//! no NaN (nor infinity) where the docs promise a number.

use capsize_hydro::math::Vec3;
use capsize_hydro::waterplane::Waterplane;
use capsize_hydro::{
    Axis, Equilibrium, FreeTrimCurve, Hull, HydroError, Hydrostatics, Loading, Orientation,
    builtin, froude_krylov,
};
use proptest::prelude::*;

use crate::wild::{mostly, wild};
use std::sync::OnceLock;

/// A mesh count as typed in a spec: small, zero, negative, fractional,
/// huge or not a number.
fn count() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (1usize..5).prop_map(|n| n.to_string()),
        1 => Just("0".to_string()),
        1 => Just("-3".to_string()),
        1 => Just("2.5".to_string()),
        1 => Just("100000000".to_string()),
        1 => Just("18446744073709551616".to_string()),
        1 => Just("nan".to_string()),
    ]
}

fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Every number [`Hydrostatics`] promises is finite.
fn hydrostatics_finite(h: &Hydrostatics) -> Result<(), String> {
    let plain = [
        ("heel_deg", h.heel_deg),
        ("trim_deg", h.trim_deg),
        ("volume_m3", h.volume_m3),
        ("displacement_t", h.displacement_t),
        ("wetted_surface_m2", h.wetted_surface_m2),
        ("waterplane_area_m2", h.waterplane_area_m2),
        ("length_wl_m", h.length_wl_m),
        ("breadth_wl_m", h.breadth_wl_m),
        ("j_xi_m4", h.j_xi_m4),
        ("j_eta_m4", h.j_eta_m4),
        ("d_m4", h.d_m4),
        ("principal_angle_deg", h.principal_angle_deg),
        ("bmt_m", h.bmt_m),
        ("bml_m", h.bml_m),
        ("km_m", h.km_m),
        ("kml_m", h.kml_m),
        ("free_surface_t_m", h.free_surface_t_m),
        ("free_surface_l_m", h.free_surface_l_m),
        ("tpc_t_per_cm", h.tpc_t_per_cm),
    ];
    for (name, v) in plain {
        if !v.is_finite() {
            return Err(format!("{name} = {v}"));
        }
    }
    let optional = [
        ("draft_m", h.draft_m),
        ("gmt_m", h.gmt_m),
        ("gml_m", h.gml_m),
        ("mct1cm_tm_per_cm", h.mct1cm_tm_per_cm),
    ];
    for (name, v) in optional {
        if v.is_some_and(|v| !v.is_finite()) {
            return Err(format!("{name} = {v:?}"));
        }
    }
    for (name, v) in [("normal", h.normal), ("cob_m", h.cob_m), ("cof_m", h.cof_m)] {
        if !finite3(&v) {
            return Err(format!("{name} = {v:?}"));
        }
    }
    if !h.j_principal_m4.iter().all(|x| x.is_finite()) {
        return Err(format!("j_principal_m4 = {:?}", h.j_principal_m4));
    }
    Ok(())
}

fn equilibrium_finite(e: &Equilibrium) -> Result<(), String> {
    for (name, v) in [
        ("heel_deg", e.heel_deg),
        ("trim_deg", e.trim_deg),
        ("residual_arm_m", e.residual_arm_m),
    ] {
        if !v.is_finite() {
            return Err(format!("{name} = {v}"));
        }
    }
    if e.draft_m.is_some_and(|v| !v.is_finite()) {
        return Err(format!("draft_m = {:?}", e.draft_m));
    }
    hydrostatics_finite(&e.hydrostatics)
}

fn curve_finite(c: &FreeTrimCurve) -> Result<(), String> {
    for p in &c.points {
        let opts = [p.gz_m, p.trim_deg, p.ld_mrad, p.bz_m, p.draft_m];
        if !p.heel_deg.is_finite()
            || !p.le_m.is_finite()
            || opts.iter().any(|v| v.is_some_and(|v| !v.is_finite()))
        {
            return Err(format!("{p:?}"));
        }
        if p.balanced && p.gz_m.is_none() {
            return Err(format!("balanced but no GZ: {p:?}"));
        }
    }
    Ok(())
}

/// A 40 × 10 × 10 m box, coarse.
fn box_hull() -> &'static Hull {
    static H: OnceLock<Hull> = OnceLock::new();
    H.get_or_init(|| {
        Hull::from_mesh(builtin::box_hull(40.0, 10.0, 10.0, [4, 2, 2]).unwrap()).unwrap()
    })
}

fn spec_string(kind: usize, v: &[f64], n: &[String]) -> String {
    match kind {
        0 => format!(
            "box:L={},B={},D={},nx={},ny={},nz={}",
            v[0], v[1], v[2], n[0], n[1], n[2]
        ),
        1 => format!(
            "pontoon:L={},B_aft={},B_fwd={},H={},nx={}",
            v[0], v[1], v[2], v[3], n[0]
        ),
        2 => format!(
            "wigley:L={},B={},T={},D={},nx={},nz_below={},nz_above={}",
            v[0], v[1], v[2], v[3], n[0], n[1], n[2]
        ),
        3 => format!("hcyl:R={},L={},n={},nx={}", v[0], v[1], n[0], n[1]),
        4 => format!("vcyl:R={},H={},n={},nz={}", v[0], v[1], n[0], n[1]),
        _ => format!(
            "trial:L={},B={},D={},R={},nx={},n_bottom={},n_bilge={},n_side={}",
            v[0], v[1], v[2], v[3], n[0], n[1], n[2], n[0]
        ),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// A built-in spec with any numbers is a hull of finite, positive
    /// volume, or a typed error.
    #[test]
    fn spec_numbers(kind in 0usize..6, v in proptest::collection::vec(mostly(0.5, 40.0), 4),
                    n in proptest::collection::vec(count(), 3)) {
        let s = spec_string(kind, &v, &n);
        if let Ok(h) = Hull::from_spec_or_path(&s) {
            let vol = h.volume();
            prop_assert!(vol.is_finite() && vol > 0.0, "{s}: volume {vol}");
            prop_assert!(h.centroid().iter().all(|x| x.is_finite()), "{s}: centroid {:?}", h.centroid());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// `Loading::from_mass` and `Hull::equilibrium` with any mass, density
    /// and G.
    #[test]
    fn loading_and_equilibrium(mass in mostly(100.0, 4000.0), rho in mostly(0.9, 1.1),
                               gx in mostly(-5.0, 5.0), gy in mostly(-3.0, 3.0), gz in mostly(0.5, 12.0)) {
        let hull = box_hull();
        if let Ok(load) = Loading::from_mass(mass, rho, Vec3::new(gx, gy, gz))
            && let Ok(e) = hull.equilibrium(&load, rho)
        {
            prop_assert!(equilibrium_finite(&e).is_ok(), "{:?}: {e:?}", equilibrium_finite(&e));
        }
    }

    /// `Hull::hydrostatics` at any plane, density and G.
    #[test]
    fn hydrostatics_anywhere(nx in wild(), ny in wild(), nz in mostly(0.5, 1.0), c in mostly(-2.0, 12.0),
                             rho in mostly(0.9, 1.1), g in proptest::option::of((wild(), wild(), mostly(0.0, 12.0)))) {
        let hull = box_hull();
        let g = g.map(|(x, y, z)| Vec3::new(x, y, z));
        if let Ok(plane) = Waterplane::new(Vec3::new(nx, ny, nz), c)
            && let Ok(h) = hull.hydrostatics(&plane, rho, g)
        {
            prop_assert!(hydrostatics_finite(&h).is_ok(), "{:?}", hydrostatics_finite(&h));
        }
    }

    /// `Hull::gz_free_trim` with any heels, axis, initial trim and azimuth.
    #[test]
    fn free_trim_heels(heels in proptest::collection::vec(mostly(-180.0, 180.0), 0..5),
                       sorted in any::<bool>(), axis in 0usize..4,
                       theta0 in mostly(-0.2, 0.2), psi in mostly(-1.0, 1.0),
                       volume in mostly(500.0, 3500.0), gz in mostly(1.0, 9.0)) {
        let hull = box_hull();
        let mut heels = heels;
        if sorted {
            heels.sort_by(f64::total_cmp);
            heels.dedup();
        }
        let o = Orientation {
            axis: [Axis::Fixed, Axis::X, Axis::Y, Axis::Z][axis],
            theta0,
            psi,
        };
        if let Ok(load) = Loading::from_volume(volume, Vec3::new(0.0, 0.0, gz))
            && let Ok(c) = hull.gz_free_trim(&load, &heels, &o)
        {
            prop_assert_eq!(c.points.len(), heels.len());
            prop_assert!(curve_finite(&c).is_ok(), "{:?}", curve_finite(&c));
        }
    }

    /// `effective_wave_slope` with any plane offset, G, GM and frequencies.
    #[test]
    fn wave_slope(c in mostly(1.0, 9.0), g in (wild(), wild(), mostly(0.0, 10.0)), gm in mostly(0.1, 5.0),
                  omegas in proptest::collection::vec(mostly(0.1, 3.0), 0..4)) {
        let hull = box_hull();
        let plane = Waterplane::new(Vec3::z(), if c.is_finite() { c } else { 5.0 }).unwrap();
        let g = Vec3::new(g.0, g.1, g.2);
        if let Ok(rs) = froude_krylov::effective_wave_slope(hull, &plane, &g, gm, &omegas) {
            prop_assert_eq!(rs.len(), omegas.len());
            for r in &rs {
                let all = [r.omega_rad_s, r.period_s, r.wavelength_m, r.r, r.roll_moment_m3, r.phase_deg];
                prop_assert!(all.iter().all(|x| x.is_finite()), "{r:?}");
            }
        }
    }
}

fn is_bad_g(r: &Result<impl std::fmt::Debug, HydroError>) -> bool {
    matches!(
        r,
        Err(HydroError::InvalidParameter {
            name: "centre of gravity",
            ..
        })
    )
}

/// Found by the proptests: a finite G far from the hull (z = f64::MAX)
/// gave an infinite l_d and MCT; it is now refused by every entry point,
/// while a G on board still works.
#[test]
fn a_far_centre_of_gravity_is_a_typed_error() {
    let hull = box_hull();
    let o = Orientation {
        axis: Axis::Fixed,
        theta0: 0.0,
        psi: 0.0,
    };
    let far = Loading::from_volume(500.0, Vec3::new(0.0, 0.0, f64::MAX)).unwrap();
    let near = Loading::from_volume(500.0, Vec3::new(0.0, 0.0, 1.0)).unwrap();
    assert!(is_bad_g(&hull.gz_free_trim(&far, &[-132.8], &o)));
    assert!(is_bad_g(&hull.equilibrium(&far, 1.025)));
    let c = hull.gz_free_trim(&near, &[-132.8], &o).unwrap();
    assert!(curve_finite(&c).is_ok());
    assert!(equilibrium_finite(&hull.equilibrium(&near, 1.025).unwrap()).is_ok());
    let plane = Waterplane::new(Vec3::new(-38.06, 0.0, 0.5), 0.0).unwrap();
    let g_far = Vec3::new(f64::MAX, 0.0, 0.0);
    assert!(is_bad_g(&hull.hydrostatics(&plane, 0.9, Some(g_far))));
    let h = hull
        .hydrostatics(&plane, 0.9, Some(Vec3::new(0.0, 0.0, 1.0)))
        .unwrap();
    assert!(hydrostatics_finite(&h).is_ok());
    // Just inside and just outside the reach of 1e6 hull sizes above the top.
    let (lo, hi) = hull.bounds();
    let size = (hi - lo).norm();
    let upright = Waterplane::new(Vec3::z(), 2.0).unwrap();
    let at = |z: f64| hull.hydrostatics(&upright, 1.025, Some(Vec3::new(0.0, 0.0, z)));
    assert!(at(hi.z + 0.99e6 * size).is_ok());
    assert!(is_bad_g(&at(hi.z + 1.01e6 * size)));
}

/// Found by the proptests: G at y = 1e300 with a tiny GM gave r = inf; a
/// frequency whose k = ω²/g underflows gave an infinite wavelength.
#[test]
fn wave_slope_overflow_is_a_typed_error() {
    let hull = box_hull();
    let plane = Waterplane::new(Vec3::z(), 1.0).unwrap();
    let g = Vec3::new(0.0, 0.0, 1.0);
    let r = froude_krylov::effective_wave_slope;
    assert!(is_bad_g(&r(
        hull,
        &plane,
        &Vec3::new(0.0, 1e300, 0.0),
        f64::MIN_POSITIVE,
        &[0.1]
    )));
    assert!(matches!(
        r(hull, &plane, &g, 1.0, &[1e-160]),
        Err(HydroError::InvalidParameter { .. })
    ));
    let ok = r(hull, &plane, &g, 1.0, &[0.5]).unwrap();
    assert!(ok[0].r.is_finite() && ok[0].r > 0.0, "{ok:?}");
}
