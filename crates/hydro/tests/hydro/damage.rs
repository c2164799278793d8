//! Damage by lost buoyancy: a lost end compartment turns a box into a
//! shorter box; an asymmetric loss heels and trims the hull, and the
//! free-trim curve of the damaged hull still balances exactly.

use capsize_hydro::math::Vec3;
use capsize_hydro::spec::parse_compartment;
use capsize_hydro::{Axis, Hull, HydroError, Loading, Orientation, Waterplane};

#[test]
fn a_lost_end_compartment_makes_a_shorter_box() {
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=10,nx=4").unwrap();
    let comp = parse_compartment("box:L=10,B=10,D=10,nx=1@mu=1@at=-15,0,0").unwrap();
    let damaged = hull.with_lost_buoyancy(vec![comp]).unwrap();
    let short = Hull::from_spec_or_path("box:L=30,B=10,D=10,nx=3").unwrap();
    assert!((damaged.volume() - 3000.0).abs() < 1e-9);
    for (heel, trim) in [(0.0, 0.0), (12.0, 1.5), (-25.0, -2.0)] {
        let p = Waterplane::from_draft_heel_trim(4.0, heel, trim).unwrap();
        // The short box is centred at x = 5: move the plane with it.
        let q = Waterplane {
            n: p.n,
            c: p.c - p.n.x * 5.0,
        };
        let (a, b) = (damaged.submerged(&p), short.submerged(&q));
        let shift = Vec3::new(5.0, 0.0, 0.0);
        assert!((a.volume - b.volume).abs() < 1e-9 * b.volume);
        assert!((a.cob - (b.cob + shift)).norm() < 1e-9);
        assert!((a.area - b.area).abs() < 1e-9 * b.area);
        assert!((a.cof - (b.cof + shift)).norm() < 1e-9);
        assert!(
            (a.j_xi - b.j_xi).abs() < 1e-9 * b.j_xi
                && (a.j_eta - b.j_eta).abs() < 1e-9 * b.j_eta
                && (a.d - b.d).abs() < 1e-8 * b.j_eta
        );
    }
}

#[test]
fn asymmetric_damage_heels_and_trims_and_still_balances() {
    let hull = Hull::from_spec_or_path("box:L=40,B=12,D=10,nx=4,ny=2,nz=2").unwrap();
    let comp = parse_compartment("box:L=10,B=6,D=10,nx=1,ny=1,nz=1@mu=0.95@at=15,3,0").unwrap();
    let damaged = hull.with_lost_buoyancy(vec![comp]).unwrap();
    let load = Loading::from_volume(1700.0, Vec3::new(0.0, 0.0, 4.0)).unwrap();
    let e = damaged.equilibrium(&load, 1.025).unwrap();
    // The flooded port-forward compartment heels to port and trims by the bow.
    assert!(e.heel_deg > 0.5 && e.trim_deg > 0.1 && e.stable, "{e:?}");
    assert!(e.residual_arm_m < 1e-9);
    let heels: Vec<f64> = (0..=8).map(|i| 5.0 * i as f64 - 10.0).collect();
    let o = Orientation {
        axis: Axis::Z,
        theta0: e.trim_deg.to_radians(),
        psi: 0.0,
    };
    let c = damaged.gz_free_trim(&load, &heels, &o).unwrap();
    for p in c.points.iter().filter(|p| p.balanced) {
        assert!(p.le_m.abs() < 1e-9);
    }
    assert!(c.points.iter().filter(|p| p.balanced).count() >= 6);
}

#[test]
fn bad_compartments_are_rejected() {
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=10").unwrap();
    let outside = parse_compartment("box:L=10,B=10,D=10@at=30,0,0").unwrap();
    assert!(matches!(
        hull.clone().with_lost_buoyancy(vec![outside]),
        Err(HydroError::InvalidMesh(_))
    ));
    let c = parse_compartment("box:L=10,B=10,D=10").unwrap();
    assert!(matches!(
        hull.clone().with_lost_buoyancy(vec![(c.0, 1.5)]),
        Err(HydroError::InvalidParameter { .. })
    ));
    for bad in [
        "box:L=10,B=10,D=10@mu=x",
        "box:L=10,B=10,D=10@at=1,2",
        "box:L=10,B=10,D=10@what=1",
    ] {
        assert!(
            matches!(parse_compartment(bad), Err(HydroError::InvalidSpec { .. })),
            "{bad}"
        );
    }
}
