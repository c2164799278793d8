//! Tanks: fills, free-surface moments and the moving liquid against closed
//! forms for wall-sided box tanks, and the GZ of a box barge carrying one.

use crate::common::rel;

use capsize_hydro::builtin;
use capsize_hydro::math::Vec3;
use capsize_hydro::{Axis, Fill, FilledTank, Hull, HydroError, Liquids, Loading, Orientation};
use capsize_hydro::{Tank, Waterplane};

/// A box l × b × h with its lowest face at z0 and centre (xc, yc) in plan.
fn box_at(l: f64, b: f64, h: f64, centre: [f64; 3], n: [usize; 3]) -> Hull {
    let mut raw = builtin::box_hull(l, b, h, n).unwrap();
    for v in &mut raw.vertices {
        v[0] += centre[0];
        v[1] += centre[1];
        v[2] += centre[2];
    }
    Hull::from_mesh(raw).unwrap()
}

fn box_tank(l: f64, b: f64, h: f64, at: [f64; 3], mu: f64) -> Tank {
    Tank::new("T1", box_at(l, b, h, at, [3, 4, 5]), mu).unwrap()
}

#[test]
fn fills_by_percent_level_and_mass_agree() {
    let (l, b, h, mu) = (8.0, 6.0, 4.0, 0.98);
    let tank = box_tank(l, b, h, [10.0, 1.0, 0.5], mu);
    assert!(rel(tank.capacity_m3(), mu * l * b * h) < 1e-12);
    let by_pct = tank.fill(Fill::Percent(40.0), 0.85).unwrap();
    // 40% of a prism is 40% of its height above its bottom at z = 0.5.
    let by_level = tank.fill(Fill::Level(0.5 + 0.4 * h), 0.85).unwrap();
    let by_mass = tank
        .fill(Fill::Mass(0.85 * 0.4 * mu * l * b * h), 0.85)
        .unwrap();
    for t in [&by_level, &by_mass] {
        assert!(rel(t.volume_m3, by_pct.volume_m3) < 1e-12);
    }
    assert!(rel(by_pct.mass_t(), 0.85 * 0.4 * mu * l * b * h) < 1e-12);
    assert!((by_pct.percent() - 40.0).abs() < 1e-10);
    // The liquid's centre at rest: the middle of the filled prism.
    let c = by_pct.upright().unwrap().centre;
    assert!((c - Vec3::new(10.0, 1.0, 0.5 + 0.2 * h)).norm() < 1e-12);
}

#[test]
fn fsm_is_rho_mu_l_b_cubed_over_12() {
    let (l, b, h, mu, rho_f) = (8.0, 6.0, 4.0, 0.95, 1.025);
    let tank = box_tank(l, b, h, [0.0, 0.0, 1.0], mu);
    for pct in [10.0, 50.0, 90.0] {
        let t = tank.fill(Fill::Percent(pct), rho_f).unwrap();
        let fsm = t.fsm_t_m().unwrap();
        assert!(
            rel(fsm, rho_f * mu * l * b.powi(3) / 12.0) < 1e-12,
            "{pct}%: {fsm}"
        );
    }
    // Pressed full and empty tanks have no free surface.
    for pct in [0.0, 100.0] {
        let t = tank.fill(Fill::Percent(pct), rho_f).unwrap();
        assert_eq!(t.fsm_t_m().unwrap(), 0.0);
    }
}

#[test]
fn the_liquid_moves_along_the_wall_sided_parabola() {
    // A liquid of depth h_f in a wall-sided tank of breadth b, its surface
    // tilted by φ (touching neither top nor bottom): the liquid section is a
    // trapezoid whose centroid moves by Δy = b²·tanφ/(12·h_f) towards the
    // low side and rises by Δz = b²·tan²φ/(24·h_f).
    let (l, b, h) = (10.0, 6.0, 8.0);
    let tank = box_tank(l, b, h, [5.0, -2.0, 0.0], 1.0);
    let hf = 4.0;
    let t = tank.fill(Fill::Level(hf), 1.0).unwrap();
    let c0 = t.upright().unwrap().centre;
    for phi_deg in [3.0f64, 10.0, 25.0, 45.0] {
        let phi = phi_deg.to_radians();
        // Heel to port: the waterplane normal leans to starboard and the
        // liquid runs to port (+y).
        let n = Waterplane::normal_at(phi, 0.0);
        let s = t.at(&n).unwrap();
        let dy = b * b * phi.tan() / (12.0 * hf);
        let dz = b * b * phi.tan().powi(2) / (24.0 * hf);
        let d = s.centre - c0;
        assert!(d.x.abs() < 1e-12, "{phi_deg}: {d:?}");
        assert!((d.y - dy).abs() < 1e-12, "{phi_deg}: {} vs {dy}", d.y);
        assert!((d.z - dz).abs() < 1e-12, "{phi_deg}: {} vs {dz}", d.z);
        // The free surface: l × b/cos φ, i_t about its centroid.
        assert!(rel(s.free_surface_m2, l * b / phi.cos()) < 1e-12);
        assert!(rel(s.i_t_m4, l * (b / phi.cos()).powi(3) / 12.0) < 1e-12);
    }
}

/// A box barge carrying a wall-sided tank amidships on the centreline.
struct Barge {
    hull: Hull,
    load: Loading,
    tank: FilledTank,
    gm_solid: f64,
    bm: f64,
    displacement: f64,
}

fn barge() -> Barge {
    let (l, b, d, t) = (60.0, 12.0, 8.0, 3.0);
    let rho = 1.025;
    let hull = box_at(l, b, d, [0.0, 0.0, 0.0], [6, 4, 4]);
    let tank = box_tank(10.0, 8.0, 5.0, [0.0, 0.0, 0.5], 1.0)
        .fill(Fill::Level(2.5), 1.0)
        .unwrap();
    let displacement = rho * l * b * t;
    let kg = 3.6;
    let liquids = Liquids::new(std::slice::from_ref(&tank), displacement).unwrap();
    let load = Loading::from_mass(displacement, rho, Vec3::new(0.0, 0.0, kg))
        .unwrap()
        .with_liquids(liquids);
    let bm = b * b / (12.0 * t);
    Barge {
        hull,
        load,
        tank,
        gm_solid: t / 2.0 + bm - kg,
        bm,
        displacement,
    }
}

#[test]
fn gz_with_the_moving_liquid_matches_the_wall_sided_closed_form() {
    // Hull: GZ = sin φ·(GM + ½·BM·tan²φ) (wall-sided, deck edge dry, bilge
    // wet). The liquid moves G by w·(Δy, Δz) of the parabola above, so GZ
    // loses w·(Δy·cos φ + Δz·sin φ) = (FSM/Δ)·sin φ·(1 + ½·tan²φ).
    let Barge {
        hull,
        load,
        tank,
        gm_solid,
        bm,
        displacement,
    } = barge();
    let gg = tank.fsm_t_m().unwrap() / displacement;
    let heels: Vec<f64> = (0..=10).map(|k| 2.0 * f64::from(k)).collect();
    let expect = |phi_deg: f64| {
        let p = phi_deg.to_radians();
        let tan2 = p.tan().powi(2);
        p.sin() * (gm_solid + 0.5 * bm * tan2) - gg * p.sin() * (1.0 + 0.5 * tan2)
    };
    let fixed = hull.gz_fixed_trim(&load, &heels, 0.0).unwrap();
    for p in &fixed.points {
        assert!((p.gz_m - expect(p.heel_deg)).abs() < 1e-11, "{p:?}");
    }
    // GM0 is corrected: GM_solid − ΣFSM/Δ.
    assert!((fixed.summary.gm0_m.unwrap() - (gm_solid - gg)).abs() < 1e-12);
    // The free-trim curves balance at level trim (symmetric), with the
    // same GZ.
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let o = Orientation {
            axis,
            theta0: 0.0,
            psi: 0.0,
        };
        let free = hull.gz_free_trim(&load, &heels, &o).unwrap();
        for p in &free.points {
            assert!(p.balanced, "{axis:?} {p:?}");
            assert!(
                (p.gz_m.unwrap() - expect(p.heel_deg)).abs() < 1e-10,
                "{axis:?} {p:?}"
            );
        }
    }
    // The upright hydrostatics carry the same correction.
    let up = hull.upright(&load, 1.025).unwrap();
    assert!((up.free_surface_t_m - gg).abs() < 1e-12);
    assert!((up.gmt_m.unwrap() - (gm_solid - gg)).abs() < 1e-12);
}

#[test]
fn a_liquid_forward_trims_the_barge_further_as_it_heels() {
    // A part-filled tank forward of midships: at heel the liquid stays put
    // longitudinally only at level trim. With free trim the balance must
    // hold with the liquid moved, and differs from the frozen liquid.
    let (l, b, d) = (60.0, 12.0, 8.0);
    let rho = 1.025;
    let hull = box_at(l, b, d, [0.0, 0.0, 0.0], [6, 4, 4]);
    let tank = box_tank(12.0, 10.0, 6.0, [20.0, 0.0, 0.5], 1.0)
        .fill(Fill::Percent(30.0), 1.0)
        .unwrap();
    let displacement = rho * l * b * 3.0;
    let c = tank.upright().unwrap().centre;
    let g = Vec3::new(0.1 * c.x, 0.0, 3.4);
    let frozen = Loading::from_mass(displacement, rho, g).unwrap();
    let moving = frozen
        .clone()
        .with_liquids(Liquids::new(std::slice::from_ref(&tank), displacement).unwrap());
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let heels = [0.0, 10.0, 20.0, 30.0];
    let a = hull.gz_free_trim(&frozen, &heels, &o).unwrap();
    let m = hull.gz_free_trim(&moving, &heels, &o).unwrap();
    for (p, q) in a.points.iter().zip(&m.points) {
        assert!(p.balanced && q.balanced);
        assert!(q.le_m.abs() < 1e-9);
        if p.heel_deg > 0.0 {
            // The moving liquid always costs righting arm.
            assert!(q.gz_m.unwrap() < p.gz_m.unwrap(), "{p:?} {q:?}");
        }
    }
    // At every point the balance is genuinely with the liquid moved:
    // l_e = e·(B − G(n)) evaluated from scratch vanishes.
    for q in &m.points {
        let f = o.frame(q.heel_deg.to_radians(), q.trim_deg.unwrap().to_radians());
        let s = hull.float_at(&f.n, moving.volume, None).unwrap();
        let (g, _) = moving.gravity(&f.n).unwrap();
        assert!(f.e.dot(&(s.cob - g)).abs() < 1e-9, "{q:?}");
        let frozen_g = frozen.g;
        if q.heel_deg > 0.0 {
            assert!(f.e.dot(&(s.cob - frozen_g)).abs() > 1e-6, "{q:?}");
        }
    }
}

#[test]
fn equilibrium_with_a_liquid_is_corrected() {
    let Barge {
        hull,
        load,
        gm_solid,
        tank,
        displacement,
        ..
    } = barge();
    let eq = hull.equilibrium(&load, 1.025).unwrap();
    let gg = tank.fsm_t_m().unwrap() / displacement;
    assert!(eq.heel_deg.abs() < 1e-9 && eq.trim_deg.abs() < 1e-9);
    assert!((eq.hydrostatics.gmt_m.unwrap() - (gm_solid - gg)).abs() < 1e-12);
}

#[test]
fn the_free_surface_can_make_a_stable_barge_loll() {
    // GM_solid > 0 but GM_solid − FSM/Δ < 0: the barge lolls, and it lolls
    // where GZ_solid(φ) equals the liquid's loss (wall-sided closed form:
    // tan²φ = 2(GG' − GM)/(BM − GG') with both terms above).
    // The loll (26°) is below deck immersion and bilge emergence (33.7°),
    // and the tank's surface stays clear of its top and bottom.
    let (l, b, d, t) = (60.0, 12.0, 8.0, 4.0);
    let rho = 1.025;
    let hull = box_at(l, b, d, [0.0, 0.0, 0.0], [6, 4, 4]);
    let displacement = rho * l * b * t;
    let tank = box_tank(40.0, 8.0, 7.0, [0.0, 0.0, 0.5], 1.0)
        .fill(Fill::Level(4.0), 1.0)
        .unwrap();
    let bm = b * b / (12.0 * t);
    let gg = tank.fsm_t_m().unwrap() / displacement;
    let kg = t / 2.0 + bm - 0.5 * gg; // GM_solid = GG'/2 > 0
    let gm = t / 2.0 + bm - kg;
    let load = Loading::from_mass(displacement, rho, Vec3::new(0.0, 0.0, kg))
        .unwrap()
        .with_liquids(Liquids::new(std::slice::from_ref(&tank), displacement).unwrap());
    let eq = hull.equilibrium(&load, rho).unwrap();
    let tan2 = 2.0 * (gg - gm) / (bm - gg);
    let expect = tan2.sqrt().atan().to_degrees();
    assert!(
        (eq.heel_deg.abs() - expect).abs() < 1e-7,
        "{} vs {expect}",
        eq.heel_deg
    );
    assert!(eq.stable);
}

#[test]
fn bad_fills_and_tanks_are_clear_errors() {
    let tank = box_tank(4.0, 4.0, 4.0, [0.0, 0.0, 0.0], 1.0);
    let msg = |e: HydroError| e.to_string();
    assert!(msg(tank.fill(Fill::Percent(100.5), 1.0).unwrap_err()).contains("100"));
    assert!(msg(tank.fill(Fill::Percent(-1.0), 1.0).unwrap_err()).contains("0 to 100"));
    assert!(msg(tank.fill(Fill::Mass(-3.0), 1.0).unwrap_err()).contains("≥ 0"));
    assert!(msg(tank.fill(Fill::Mass(65.0), 1.0).unwrap_err()).contains("over 100%"));
    assert!(msg(tank.fill(Fill::Percent(50.0), -1.0).unwrap_err()).contains("density"));
    assert!(msg(tank.fill(Fill::Percent(50.0), f64::NAN).unwrap_err()).contains("density"));
    assert!(msg(tank.fill(Fill::Level(4.5), 1.0).unwrap_err()).contains("outside the tank"));
    assert!(msg(tank.fill(Fill::Percent(f64::INFINITY), 1.0).unwrap_err()).contains("finite"));
    let shape = box_at(1.0, 1.0, 1.0, [0.0; 3], [1, 1, 1]);
    for mu in [0.0, 1.5, f64::NAN] {
        assert!(Tank::new("x", shape.clone(), mu).is_err());
    }
    assert!(Tank::new(" ", shape, 1.0).is_err());
    assert!(Liquids::new(&[], 0.0).is_err());
}
