//! A ship in waves through the ship layer (`capsize::in_wave`): a box barge
//! against closed forms, H = 0 against calm water bit for bit, the
//! operating points' encounter period against ω_e = ω − k·U·cosβ, a Wigley
//! ship's loss of stability on the crest, and bad requests as errors.

use capsize::hydro::{Axis, Hull, Orientation};
use capsize::spec::WavesSpec;
use capsize::spec::waves::KNOT_MS;
use capsize::{RollDamping, RollInertia, Ship, ShipLoading};

const G: f64 = 9.80665;

fn ship(source: &str, volume: f64, kg: f64) -> Ship {
    let hull = Hull::from_spec_or_path(source).unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(volume),
        kg_m: kg,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    Ship::new(hull, source, 1.025, loading)
        .unwrap()
        .with_roll(
            RollInertia::Gyradius {
                kxx_m: 4.0,
                added_fraction: 0.15,
            },
            RollDamping::Zeta {
                zeta: 0.05,
                d2: 0.0,
                d3: 0.0,
            },
        )
        .unwrap()
}

/// Box L = 40, B = 10, D = 6 at T0 = 4 m, KG 3.9 (GM 0.18 m; on its side
/// B is 3 m above the keel, so GZ(90°) = 3 − KG < 0: φ_v < 90°).
fn barge() -> Ship {
    ship("box:L=40,B=10,D=6", 1600.0, 3.9)
}

/// The demo's Wigley hull at KG 4.9 m (GM ≈ 0.38 m, φ_v ≈ 62°).
fn wigley() -> Ship {
    ship(
        "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4",
        2776.741017366469,
        4.9,
    )
}

/// A small request: a few seconds.
fn small() -> WavesSpec {
    WavesSpec {
        speeds_kn: vec![0.0, 10.0],
        headings_deg: vec![180.0, 0.0],
        max_heel_deg: 90.0,
        heel_step_deg: 5.0,
        crests: 8,
        chart_heights: 2,
        chart_periods: 5,
        amplitude_heights: 1,
        transient_periods: 40,
        measure_periods: 10,
        ..WavesSpec::default()
    }
}

fn curve<'a>(r: &'a capsize::in_wave::ShipInWave, name: &str) -> &'a [Option<f64>] {
    &r.curves.iter().find(|c| c.name == name).unwrap().gz_m
}

/// A wall-sided box in a wave of its own length, crest or trough
/// amidships: the section draught is T(x) = c ± A·cos kx, whose mean over
/// one wavelength is c, so the heave balance is c = T0 exactly and the trim
/// stays level (T(x) is even in x). The volume's height moment is
/// B·∫T²/2 dx = B·L·(T0² + A²/2)/2, so KB = T0/2 + A²/(4·T0); the
/// waterplane's projection is the calm rectangle, BM = B²/(12·T0). Hence
/// GM on the crest = GM in the trough = GM_calm + A²/(4·T0).
#[test]
fn box_barge_gm_on_crest_and_in_trough_in_closed_form() {
    let (b, t0, kg, a) = (10.0, 4.0, 3.9, 1.0);
    let s = WavesSpec {
        max_heel_deg: 90.0,
        ..small()
    };
    let r = s.run(&barge()).unwrap();
    assert_eq!(r.length_wl_m, 40.0);
    assert_eq!(r.wavelength_m, 40.0);
    assert!((r.height_m - 2.0 * a).abs() < 1e-12);
    let gm_calm = t0 / 2.0 + b * b / (12.0 * t0) - kg;
    let gm_wave = gm_calm + a * a / (4.0 * t0);
    let gm = |n: &str| r.curves.iter().find(|c| c.name == n).unwrap().gm_m.unwrap();
    assert!((gm("calm") - gm_calm).abs() < 1e-9, "{}", gm("calm"));
    assert!((r.gm_calm_m - gm_calm).abs() < 1e-9);
    for n in ["crest", "trough"] {
        assert!(
            (gm(n) - gm_wave).abs() < 1e-5 * gm_wave,
            "{n}: {} vs {gm_wave}",
            gm(n)
        );
    }
    // The passage starts with the crest amidships and holds the trough.
    let p = &r.passage;
    assert!((p.gm_m[0] - gm_wave).abs() < 1e-5 * gm_wave);
    assert!((p.gm_m[4] - gm_wave).abs() < 1e-5 * gm_wave, "{:?}", p.gm_m);
    // GZ's slope at 0 is the GM of each water. Wall-sided, section by
    // section: heeled by φ with its waterline at the level ℓ(x) = c + η(x)
    // along the vertical n, the section's centreline draught is
    // T(x) = ℓ(x)/cosφ, its area B·T(x) (the two wedges cancel) and its
    // centroid y = B²·tanφ/(12T), z = T/2 + B²·tan²φ/(24T). The balance
    // keeps the mean of T at T0, so T(x) = T0 + η(x)/cosφ: the wave's
    // amplitude along the heeled ship's z is A/cosφ, and
    //   y_B = BM·tanφ,  z_B = T0/2 + A²/(4·T0·cos²φ) + BM/2·tan²φ.
    // With GZ = y_B·cosφ + (z_B − KG)·sinφ:
    //   GZ = sinφ·(GM + (BM/2 + A²/(4·T0))·tan²φ),
    // with GM the water's own (A = 0 in calm water: the usual wall-sided
    // formula). The upright KB alone, A²/(4·T0), would leave out
    // A²/(4·T0)·tan²φ, 0.19% of GZ(5°) here.
    let bm = b * b / (12.0 * t0);
    let tan2 = 5f64.to_radians().tan().powi(2);
    for (n, g, amp) in [
        ("calm", gm_calm, 0.0),
        ("crest", gm_wave, a),
        ("trough", gm_wave, a),
    ] {
        let gz5 = curve(&r, n)[1].unwrap();
        let want = 5f64.to_radians().sin() * (g + (bm / 2.0 + amp * amp / (4.0 * t0)) * tan2);
        assert!(
            (gz5 - want).abs() < 1e-5 * want.abs(),
            "{n}: {gz5} vs {want}"
        );
    }
}

#[test]
fn zero_height_gives_the_calm_curve_bit_for_bit() {
    let s = WavesSpec {
        steepness: 0.0,
        headings_deg: vec![180.0],
        speeds_kn: vec![5.0],
        ..small()
    };
    let sh = wigley();
    let r = s.run(&sh).unwrap();
    assert_eq!(r.height_m, 0.0);
    let calm = sh
        .hull()
        .gz_free_trim_with(
            &sh.hydro_loading().unwrap(),
            &r.heel_deg,
            &Orientation {
                axis: Axis::Y,
                theta0: 0.0,
                psi: 0.0,
            },
            Default::default(),
        )
        .unwrap();
    let bits = |v: &[Option<f64>]| v.iter().map(|g| g.map(f64::to_bits)).collect::<Vec<_>>();
    let want: Vec<Option<u64>> = calm
        .points
        .iter()
        .map(|p| p.gz_m.map(f64::to_bits))
        .collect();
    for n in ["calm", "crest", "trough"] {
        assert_eq!(bits(curve(&r, n)), want, "{n}");
    }
    // No GM variation: the passage is flat and the upright state stable.
    assert!(
        r.passage
            .gm_m
            .iter()
            .all(|g| g.to_bits() == r.passage.gm_m[0].to_bits())
    );
    assert!(r.headings[0].chart.unstable.iter().all(|u| !u));
}

/// T_e from the deep-water dispersion ω² = g·k and ω_e = ω − k·U·cosβ,
/// computed here from λ alone; and the crest's loss of stability.
#[test]
fn wigley_operating_points_and_the_crest_loss_of_stability() {
    let s = WavesSpec {
        speeds_kn: vec![0.0, 6.0, 12.0],
        max_heel_deg: 80.0,
        ..small()
    };
    let r = s.run(&wigley()).unwrap();
    let lambda = r.wavelength_m;
    assert!((lambda - 100.0).abs() < 1e-6, "L = {lambda}");
    let k = std::f64::consts::TAU / lambda;
    let omega = (G * k).sqrt();
    for h in &r.headings {
        for p in &h.operating_points {
            let u = p.speed_kn * 1852.0 / 3600.0;
            assert_eq!(p.speed_ms, p.speed_kn * KNOT_MS);
            let we = omega - k * u * h.heading_deg.to_radians().cos();
            let te = std::f64::consts::TAU / we.abs();
            assert!(
                (p.te_s.unwrap() - te).abs() < 1e-9 * te,
                "{te} {:?}",
                p.te_s
            );
        }
        // Head seas shorten the encounter period with speed, following
        // seas (slower than the wave, c = 12.5 m/s) lengthen it.
        let t: Vec<f64> = h.operating_points.iter().map(|p| p.te_s.unwrap()).collect();
        if h.heading_deg == 180.0 {
            assert!(t[0] > t[1] && t[1] > t[2], "{t:?}");
        } else {
            assert!(t[0] < t[1] && t[1] < t[2], "{t:?}");
        }
        assert_eq!(h.amplitude.roll.len(), 3);
    }
    let gm = |n: &str| r.curves.iter().find(|c| c.name == n).unwrap().gm_m.unwrap();
    // This Wigley hull is wall-sided above T = 6.25 m and its deck (8 m)
    // goes under on the crest amidships (A = 2.5 m): upright its GM grows
    // on the crest, but past the deck edge it loses its righting arm, and
    // its range of stability shrinks on the crest and grows in the trough.
    let v = |n: &str| {
        r.curves
            .iter()
            .find(|c| c.name == n)
            .unwrap()
            .vanishing_deg
            .unwrap()
    };
    assert!(v("crest") < v("calm") && v("calm") < v("trough"));
    for j in 3..=8 {
        let (c, m, t) = (
            curve(&r, "crest")[j].unwrap(),
            curve(&r, "calm")[j].unwrap(),
            curve(&r, "trough")[j].unwrap(),
        );
        assert!(c < m && c < t, "heel {}: {c} {m} {t}", r.heel_deg[j]);
    }
    let p = &r.passage;
    assert!(p.gm_min_m < p.gm_mean_m && p.gm_mean_m < p.gm_max_m);
    assert_eq!(p.gm_m[0].to_bits(), gm("crest").to_bits());
    assert_eq!(p.gm_m[4].to_bits(), gm("trough").to_bits());
}

#[test]
fn bad_requests_are_errors() {
    let sh = barge();
    let bad = [
        WavesSpec {
            wavelength_m: Some(0.0),
            ..small()
        },
        WavesSpec {
            wavelength_m: Some(-5.0),
            ..small()
        },
        WavesSpec {
            steepness: -0.01,
            ..small()
        },
        WavesSpec {
            steepness: 0.15,
            ..small()
        },
        WavesSpec {
            headings_deg: vec![360.0],
            ..small()
        },
        WavesSpec {
            headings_deg: vec![-1.0],
            ..small()
        },
        WavesSpec {
            speeds_kn: vec![-1.0],
            ..small()
        },
        WavesSpec {
            speeds_kn: vec![f64::NAN],
            ..small()
        },
    ];
    for s in bad {
        let e = s.run(&sh).unwrap_err().to_string();
        assert!(e.starts_with("invalid "), "{e}");
    }
    // A ship without roll particulars cannot answer the parametric roll.
    let hull = Hull::from_spec_or_path("box:L=40,B=10,D=10").unwrap();
    let l = ShipLoading {
        mass_t: None,
        volume_m3: Some(1600.0),
        kg_m: 3.0,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    let bare = Ship::new(hull, "box", 1.025, l).unwrap();
    assert!(small().run(&bare).is_err());
}
