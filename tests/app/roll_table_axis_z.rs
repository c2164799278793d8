//! A hull's roll table about z' (free trim, the curve of minimum
//! stability) on hulls that do not balance at or near 180°: at exactly 180°
//! about z' every twist gives the same waterplane turned over, so no trim
//! moves B fore and aft. The table stops at the last balanced heel past φ_v
//! and says so; a stretch before φ_v is refused with the heels named.

use capsize::hydro::{Axis, Hull, Loading, Orientation};
use capsize::{Ship, ShipLoading};

fn ship(spec: &str, volume: f64, kg: f64, lcg: f64) -> Ship {
    let hull = Hull::from_spec_or_path(spec).unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(volume),
        kg_m: kg,
        lcg_m: lcg,
        tcg_m: 0.0,
    };
    Ship::new(hull, "test", 1.025, loading).unwrap()
}

#[test]
fn a_pontoon_unbalanced_only_at_180_degrees_about_z_has_its_restoring_curve() {
    // A trapezoidal pontoon with G aft of the plan's centroid: upright it
    // trims; turned over at 180° the same waterplane carries B elsewhere.
    let spec = "pontoon:L=60,B_aft=20,B_fwd=10,H=8";
    let s = ship(spec, 3000.0, 4.0, -3.0);
    let r = s.restoring(Axis::Z).expect("the curve up to 179°");
    let t = &r.table;
    assert_eq!(*t.heel_deg.last().unwrap(), 179.0);
    let why = t.truncated.as_deref().expect("the cut is said");
    assert!(why.contains("at 180°") && why.contains("z'"), "{why}");
    // Independently: the free-trim curve over 0–180° itself is unbalanced
    // at exactly 180° and nowhere else.
    let load: Loading = s.hydro_loading().unwrap();
    let heels: Vec<f64> = (0..=180).map(f64::from).collect();
    let c = s
        .hull()
        .gz_free_trim(
            &load,
            &heels,
            &Orientation {
                axis: Axis::Z,
                theta0: t.equilibrium.trim_deg.to_radians(),
                psi: 0.0,
            },
        )
        .unwrap();
    assert_eq!(c.unbalanced_intervals_deg, vec![[180.0, 180.0]]);
    // φ_v of R(x) is where the balanced GZ falls through zero.
    let phi_v = r.phi_v_deg();
    let at = s
        .hull()
        .gz_free_trim(
            &load,
            &[phi_v - 0.5, phi_v + 0.5],
            &Orientation {
                axis: Axis::Z,
                theta0: t.equilibrium.trim_deg.to_radians(),
                psi: 0.0,
            },
        )
        .unwrap();
    let (below, above) = (at.points[0].gz_m.unwrap(), at.points[1].gz_m.unwrap());
    assert!(
        below > 0.0 && above < 0.0,
        "GZ {below} and {above} about φ_v = {phi_v}"
    );
    // The upright GZ is the equilibrium's, exactly zero.
    assert_eq!(t.gz_m[0], 0.0);
}

#[test]
fn a_wigley_hull_with_g_forward_stops_balancing_past_179_degrees() {
    let s = ship("wigley:L=100,B=10,T=6.25,D=8", 2776.7, 4.9, 1.0);
    let r = s.restoring(Axis::Z).unwrap();
    let why = r.table.truncated.as_deref().unwrap();
    assert!(why.contains("from 179° to 180°"), "{why}");
    assert_eq!(*r.table.heel_deg.last().unwrap(), 178.0);
    assert!(r.phi_v_deg() > 55.0 && r.phi_v_deg() < 70.0);
}

#[test]
fn a_hull_unbalanced_before_gz_vanishes_is_refused_naming_the_heels() {
    // A box 40 × 10 × 10 at T = 4 m with KG 4 m keeps GZ > 0 to 180° level;
    // with G 2 m forward, about z' it stops balancing at 173°.
    let s = ship("box:L=40,B=10,D=10", 1600.0, 4.0, 2.0);
    let e = s.restoring(Axis::Z).unwrap_err().to_string();
    assert!(
        e.contains("173°") && e.contains("180°") && e.contains("still"),
        "{e}"
    );
}
