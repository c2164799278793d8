//! The application layer: a ship from hull and loading to its restoring
//! curve, roll particulars, capsize diagram and waves.

use capsize::hydro::{Axis, Hull};
use capsize::waves::G;
use capsize::{
    CapsizeError, DiagramOptions, RollDamping, RollInertia, Ship, ShipFile, ShipLoading, WaveScale,
    capsize_diagram,
};
use std::f64::consts::TAU;
use std::path::Path;

/// A box barge 40 × 10 × 6 m at draught 3 m: V = 1200 m³, KB = 1.5 m,
/// BM_T = B²/(12T) = 2.7778 m.
fn barge(kg: f64) -> Ship {
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=6").unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(1200.0),
        kg_m: kg,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    Ship::new(hull, "box", 1.025, loading).unwrap()
}

fn zeta(z: f64) -> RollDamping {
    RollDamping::Zeta {
        zeta: z,
        d2: 0.0,
        d3: 0.0,
    }
}

#[test]
fn restoring_gm_is_gm_t_upright_and_matches_the_curve_slope() {
    let ship = barge(4.0);
    let r = ship.restoring(Axis::Fixed).unwrap();
    let gm = 1.5 + 100.0 / 36.0 - 4.0;
    assert!((r.gm_m - gm).abs() < 1e-9, "{} vs {gm}", r.gm_m);
    // The wall-sided GZ = sin φ (GM + BM/2 tan²φ) has slope GM at 0.
    assert!((r.slope_gm_m - gm).abs() < 1e-6 * gm, "{}", r.slope_gm_m);
    assert!(r.gm_mismatch.is_none());
    // R'(0) = 1 by construction of the scaling.
    let d = r.curve.derivative(0.0);
    assert!((d - 1.0).abs() < 1e-3, "{d}");
}

#[test]
fn a_loading_that_does_not_float_upright_and_stable_is_refused() {
    let e = barge(6.0).restoring(Axis::Fixed).unwrap_err();
    assert!(e.to_string().contains("upright"), "{e}");
}

#[test]
fn a_curve_that_never_vanishes_says_so() {
    // With KG near the keel the box's only saddle is the inverted state:
    // GZ > 0 up to 180°, where it vanishes by symmetry, so φ_v = 180°.
    let ship = barge(0.2);
    let r = ship.restoring(Axis::Fixed).unwrap();
    assert!((r.phi_v_deg() - 180.0).abs() < 1e-9, "{}", r.phi_v_deg());
    // A curve that stays positive through 180° has no φ_v at all.
    let mut table = r.table.clone();
    *table.gz_m.last_mut().unwrap() = 0.05;
    let e = capsize::ShipRestoring::from_table(table).unwrap_err();
    assert!(e.to_string().contains("φ_v is undefined"), "{e}");
}

#[test]
fn inertia_forms_agree_with_the_natural_period() {
    let ship = barge(4.0);
    let r = ship.restoring(Axis::Fixed).unwrap();
    let mass = 1200.0 * 1.025;
    // T_φ given: the particulars give back T_φ.
    let s = ship
        .clone()
        .with_roll(RollInertia::Period { t_phi_s: 8.5 }, zeta(0.05))
        .unwrap();
    let t = s.particulars(&r).unwrap().natural_period();
    assert!((t - 8.5).abs() < 1e-12, "{t}");
    // k_xx with 20% added: T = 2π k √1.2 / √(g GM), from I = Δ k² (1 + a).
    let s = ship
        .clone()
        .with_roll(
            RollInertia::Gyradius {
                kxx_m: 4.0,
                added_fraction: 0.2,
            },
            zeta(0.05),
        )
        .unwrap();
    let t = s.particulars(&r).unwrap().natural_period();
    let by_hand = TAU * 4.0 * 1.2f64.sqrt() / (G * r.gm_m).sqrt();
    assert!((t - by_hand).abs() < 1e-12 * by_hand, "{t} vs {by_hand}");
    // The same inertia as an absolute added inertia.
    let s2 = ship
        .clone()
        .with_roll(
            RollInertia::GyradiusAdded {
                kxx_m: 4.0,
                added_t_m2: 0.2 * mass * 16.0,
            },
            zeta(0.05),
        )
        .unwrap();
    let t2 = s2.particulars(&r).unwrap().natural_period();
    assert!((t2 - t).abs() < 1e-12 * t);
    for bad in [
        RollInertia::Period { t_phi_s: 0.0 },
        RollInertia::Period { t_phi_s: -3.0 },
        RollInertia::Gyradius {
            kxx_m: -1.0,
            added_fraction: 0.1,
        },
        RollInertia::Gyradius {
            kxx_m: f64::NAN,
            added_fraction: 0.1,
        },
    ] {
        let e = ship.clone().with_roll(bad, zeta(0.05)).unwrap_err();
        assert!(matches!(e, CapsizeError::InvalidParameter { .. }), "{e}");
    }
}

#[test]
fn an_implausible_roll_period_is_warned_of() {
    let ship = barge(4.0);
    let r = ship.restoring(Axis::Fixed).unwrap();
    let ok = ship
        .clone()
        .with_roll(
            RollInertia::Gyradius {
                kxx_m: 4.0,
                added_fraction: 0.15,
            },
            zeta(0.05),
        )
        .unwrap();
    assert!(ok.warnings(&r).unwrap().is_empty());
    // 60 s with GM 0.28 m implies k_xx ≈ 16 m on a 10 m breadth.
    let odd = ship
        .with_roll(RollInertia::Period { t_phi_s: 60.0 }, zeta(0.05))
        .unwrap();
    let w = odd.warnings(&r).unwrap();
    assert!(w.iter().any(|w| w.contains("radius of gyration")), "{w:?}");
}

#[test]
fn the_dimensional_diagram_is_the_scaled_one_converted_by_hand() {
    let (kxx, added, kg) = (3.8, 0.1, 4.0);
    let ship = barge(kg)
        .with_roll(
            RollInertia::Gyradius {
                kxx_m: kxx,
                added_fraction: added,
            },
            zeta(0.05),
        )
        .unwrap();
    let r = ship.restoring(Axis::Fixed).unwrap();
    let model = ship.model(&r, 0.0, 1.0).unwrap();
    let opts = DiagramOptions {
        omega_min: 0.6,
        omega_max: 1.2,
        points: 7,
        methods: vec!["hb".into()],
        f_max: 0.4,
        ..DiagramOptions::default()
    };
    let d = capsize_diagram(&model, &opts).unwrap();
    let p = ship.particulars(&r).unwrap();
    let scale = WaveScale::new(p.omega0(), d.phi_v_deg.to_radians(), 0.8).unwrap();
    let dim = d.dimensional(&scale);
    // By hand: ω0 = √(g·GM/(k²(1 + a))), ω = Ω·ω0, k = ω²/g, H = 2·Ak/(r·k).
    let omega0 = (G * r.gm_m / (kxx * kxx * (1.0 + added))).sqrt();
    let phi_v = r.curve.phi_v;
    let mel = d.melnikov.as_ref().expect("a box barge has saddles");
    let waves = &dim.curves[0].waves;
    assert_eq!(waves.len(), mel.curve.len());
    let mut checked = 0;
    for (p, w) in mel.curve.iter().zip(waves) {
        let om = p.omega * omega0;
        let t_w = TAU / om;
        let k = om * om / G;
        let ak = p.f * phi_v / (p.omega * p.omega);
        let h = 2.0 * ak / (0.8 * k);
        assert!((w.t_w_s - t_w).abs() <= 1e-12 * t_w, "{} {t_w}", w.t_w_s);
        assert!((w.h_m - h).abs() <= 1e-12 * h, "{} {h}", w.h_m);
        assert!((w.steepness - w.h_m / w.lambda_m).abs() <= 1e-12 * w.steepness);
        checked += 1;
    }
    assert!(checked >= 7);
    let wedge_waves = &dim.curves[1].waves;
    let wedge_pts: Vec<_> = d.wedges[0]
        .points
        .iter()
        .filter(|p| p.f.is_some())
        .collect();
    assert_eq!(wedge_waves.len(), wedge_pts.len());
    for (p, w) in wedge_pts.iter().zip(wedge_waves) {
        let om = p.omega * omega0;
        let h = 2.0 * p.f.unwrap() * phi_v / (p.omega * p.omega) / (0.8 * om * om / G);
        assert!((w.h_m - h).abs() <= 1e-12 * h);
    }
    assert!((dim.natural_period_s - TAU / omega0).abs() < 1e-12 * dim.natural_period_s);
    // The breaking line has H/λ = 1/7 everywhere.
    for b in &dim.breaking {
        assert!((b.h_m / b.lambda_m - 1.0 / 7.0).abs() < 1e-14);
    }
}

const SHIP: &str = r#"
name = "barge"

[hull]
source = "box:L=40,B=10,D=6"

[loading]
volume_m3 = 1200.0
kg_m = 4.0

[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
"#;

#[test]
fn ship_files_parse_and_name_bad_keys_with_their_line() {
    let f = ShipFile::parse(SHIP, Path::new("barge.toml")).unwrap();
    let ship = f.ship(Path::new(".")).unwrap();
    let r = ship.restoring(f.roll().unwrap().axis).unwrap();
    let t = ship.particulars(&r).unwrap().natural_period();
    assert!((t - 9.0).abs() < 1e-12);
    assert_eq!(f.roll().unwrap().wave_slope_coefficient, 1.0);

    let typo = SHIP.replace("kg_m = 4.0", "kg_m = 4.0\nkgg = 3");
    let e = ShipFile::parse(&typo, Path::new("barge.toml")).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("kgg") && msg.contains("line 10"), "{msg}");

    let missing = SHIP.replace("kg_m = 4.0", "");
    let msg = ShipFile::parse(&missing, Path::new("b.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("kg_m"), "{msg}");

    let bad_kind = SHIP.replace("\"period\"", "\"perod\"");
    let msg = ShipFile::parse(&bad_kind, Path::new("b.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("perod") && msg.contains("line"), "{msg}");

    let negative = SHIP.replace("t_phi_s = 9.0", "t_phi_s = -9.0");
    let f = ShipFile::parse(&negative, Path::new("b.toml")).unwrap();
    let msg = f.ship(Path::new(".")).unwrap_err().to_string();
    assert!(msg.contains("roll period"), "{msg}");
}
