//! A mean wind in `capsize::spec::SeasSpec` on the box barge of
//! `tests/common` with a `[wind]` windage, checked by routes of their own:
//! the lever by the IS Code's formula typed from its terms, the static heel
//! by the wall-sided GZ of a box in closed form, the Monte Carlo mean roll
//! against that heel, the lee capsize angle by bisection on the hull's own
//! GZ table, and capsize counted at that angle (the sample history stops
//! there, before φ_v); bad requests are errors.

use capsize::ShipFile;
use capsize::seas::{SeasMethod, WindChoice};
use capsize::spec::seas::{SeasAnswer, SeasSpec, SeasTarget};
use std::path::Path;

/// 3600 m² of windage centred 22 m above the keel: Z = 22 − d/2 = 20 m.
const WIND: &str = "[wind]\nprofile = { kind = \"area\", area_m2 = 3600.0, centroid_z_m = 22.0 }\n";
const KG: f64 = 7.0;

fn file(extra: &str) -> ShipFile {
    let text = crate::common::barge(KG, &format!("{}{extra}", crate::common::ROLL));
    ShipFile::parse(&text, Path::new("barge.toml")).unwrap()
}

fn run(f: &ShipFile, spec: &SeasSpec) -> capsize::Result<SeasAnswer> {
    let base = Path::new(".");
    let ship = f.ship(base).unwrap();
    let roll = f.roll().unwrap();
    spec.run(
        SeasTarget::Ship {
            name: "barge",
            ship: &ship,
            axis: roll.axis,
            r: roll.wave_slope_coefficient,
            wind: f.wind.as_ref(),
        },
        None,
        None,
        None,
    )
}

/// l_w = P·A·Z/(1000·g·Δ), P = (504/26²)·U², the barge's A, Z and Δ.
fn lever(u: f64) -> f64 {
    let p = 504.0 / 676.0 * u * u;
    let delta = 100.0 * 20.0 * 4.0 * 1.025;
    p * 3600.0 * 20.0 / (1000.0 * 9.81 * delta)
}

/// The wall-sided GZ of the box (valid below deck-edge immersion, 31°):
/// GZ = sinφ·(GM + ½·BM·tan²φ), BM = B²/(12d), GM = KB + BM − KG.
fn gz_wall_sided(phi: f64) -> f64 {
    let bm = 20.0f64.powi(2) / (12.0 * 4.0);
    let gm = 2.0 + bm - KG;
    phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2))
}

fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    assert!(f(a) * f(b) < 0.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(a) * f(m) <= 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn the_mean_roll_is_the_static_heel_of_gz_equal_to_the_wind_lever() {
    let f = file(WIND);
    let u = 30.0;
    let lw = lever(u);
    // GZ(φ_S) = l_w on the wall-sided curve: about 10°.
    let phi_s = bisect(|p| gz_wall_sided(p) - lw, 0.0, 0.5);
    let phi_s_deg = phi_s.to_degrees();
    assert!(phi_s_deg > 5.0 && phi_s_deg < 20.0, "{phi_s_deg}");
    let spec = |hs: f64| SeasSpec {
        hs_m: vec![hs],
        tz_s: vec![8.0],
        wind: WindChoice::Speed(u),
        realisations: 8,
        components: 80,
        record_periods: 100.0,
        transient_periods: 20.0,
        methods: vec![SeasMethod::BruteForce],
        ..SeasSpec::default()
    };
    // A light sea (roll σ about 0.1°): the mean roll is the static heel
    // within its 95% interval (a few 1e-4 degrees wide).
    let a = run(&f, &spec(0.03)).unwrap();
    let c = &a.cells[0];
    let w = c.wind.unwrap();
    assert!(w.speed_m_s == u && w.speed_19_5_m_s.is_none());
    assert!((w.lever_m.unwrap() - lw).abs() < 1e-12 * lw, "{w:?} {lw}");
    assert!((w.pressure_pa.unwrap() - 504.0 / 676.0 * u * u).abs() < 1e-9);
    assert!(
        (w.static_heel_deg - phi_s_deg).abs() < 1e-6,
        "{w:?} {phi_s_deg}"
    );
    let b = c.brute_force.as_ref().unwrap();
    let (lo, hi) = b.roll_mean_interval;
    assert!(
        lo <= phi_s_deg && phi_s_deg <= hi,
        "mean {} [{lo}, {hi}] vs {phi_s_deg}",
        b.roll_mean
    );
    assert!(
        hi - lo < 1e-3 && b.roll_variance > 0.0 && b.capsizes == 0,
        "{b:?}"
    );
    // A sea of Hs = 1 m (σ about 3.5°): the mean falls below φ_S by the
    // curvature of GZ, E[GZ(φ)] = l_w giving E[φ] ≈ φ_S − GZ''/(2·GZ')·σ²
    // (GZ' and GZ'' of the wall-sided curve by central differences).
    let a1 = run(&f, &spec(1.0)).unwrap();
    let b1 = a1.cells[0].brute_force.as_ref().unwrap();
    let h = 1e-4;
    let g1 = (gz_wall_sided(phi_s + h) - gz_wall_sided(phi_s - h)) / (2.0 * h);
    let g2 = (gz_wall_sided(phi_s + h) - 2.0 * gz_wall_sided(phi_s) + gz_wall_sided(phi_s - h))
        / (h * h);
    let var = b1.roll_variance.to_radians().to_radians();
    let shift = (g2 / (2.0 * g1) * var).to_degrees();
    let want = phi_s_deg - shift;
    let (lo1, hi1) = b1.roll_mean_interval;
    assert!(shift > 0.05, "{shift}");
    assert!(
        lo1 - 0.1 * shift <= want && want <= hi1 + 0.1 * shift,
        "mean {} [{lo1}, {hi1}] vs {want} (shift {shift})",
        b1.roll_mean
    );
    // The same sea without wind rolls about the upright.
    let calm = run(
        &f,
        &SeasSpec {
            wind: WindChoice::None,
            ..spec(1.0)
        },
    )
    .unwrap();
    let bc = calm.cells[0].brute_force.as_ref().unwrap();
    assert!(calm.cells[0].wind.is_none());
    assert!(bc.roll_mean.abs() < 0.05, "{bc:?}");
    // Gusts add forcing: the linear variance grows; σ_u = √(6κ)·U.
    let gusty = run(
        &f,
        &SeasSpec {
            gusts: true,
            ..spec(1.0)
        },
    )
    .unwrap();
    let g = &gusty.cells[0];
    let bg = g.brute_force.as_ref().unwrap();
    assert!(bg.linear_variance > b1.linear_variance, "{bg:?}");
    let sigma_u = g.wind.unwrap().gust_std_m_s.unwrap();
    assert!((sigma_u - (6.0f64 * 0.003).sqrt() * u).abs() < 1e-12);
}

#[test]
fn capsize_is_counted_at_the_wind_shifted_angle() {
    let f = file(WIND);
    let u = 42.0;
    let lw = lever(u);
    // The hull's own GZ table, and its lee angle of GZ = l_w past the
    // maximum by bisection on the table's straight lines.
    let ship = f.ship(Path::new(".")).unwrap();
    let rest = ship.restoring(f.roll().unwrap().axis).unwrap();
    let (h, gz) = (&rest.table.heel_deg, &rest.table.gz_m);
    let lin = |p: f64| {
        let k = h.iter().position(|&x| x >= p).unwrap().max(1);
        let t = (p - h[k - 1]) / (h[k] - h[k - 1]);
        gz[k - 1] + t * (gz[k] - gz[k - 1])
    };
    let imax = (0..gz.len())
        .max_by(|&i, &j| gz[i].total_cmp(&gz[j]))
        .unwrap();
    let phi_v = h[(imax..gz.len()).find(|&i| gz[i] < 0.0).unwrap()];
    let phi_c = bisect(|p| lin(p) - lw, h[imax], phi_v);
    let spec = SeasSpec {
        hs_m: vec![5.0],
        tz_s: vec![9.0],
        wind: WindChoice::Speed(u),
        realisations: 16,
        components: 80,
        record_periods: 200.0,
        transient_periods: 10.0,
        methods: vec![SeasMethod::BruteForce],
        ..SeasSpec::default()
    };
    let a = run(&f, &spec).unwrap();
    let c = &a.cells[0];
    let w = c.wind.unwrap();
    assert!(
        (w.capsize_lee_deg - phi_c).abs() < 0.1,
        "{w:?} vs {phi_c} (φ_v ≈ {phi_v})"
    );
    // Where it matters: well before φ_v (the angle without wind), and the
    // windward angle beyond −φ_v.
    assert!(
        w.capsize_lee_deg < a.capsize_angle_deg - 5.0,
        "{w:?} {}",
        a.capsize_angle_deg
    );
    assert!(w.capsize_windward_deg < -a.capsize_angle_deg, "{w:?}");
    let b = c.brute_force.as_ref().unwrap();
    assert!(b.capsizes >= 1, "{b:?}");
    // The sample is the first realisation that capsized: it stops at the
    // first step past the lee angle, never having reached it before.
    let s = c.sample.as_ref().unwrap();
    assert!(s.capsized);
    let (last, before) = s.roll_deg.split_last().unwrap();
    assert!(*last >= w.capsize_lee_deg, "{last}");
    assert!(
        before
            .iter()
            .all(|&x| x < w.capsize_lee_deg && x > w.capsize_windward_deg)
    );
    // Counted at φ_v instead (a given angle), the same realisations capsize
    // later or not at all.
    let at_phi_v = run(
        &f,
        &SeasSpec {
            angle_deg: Some(a.capsize_angle_deg),
            ..spec.clone()
        },
    )
    .unwrap();
    // Every realisation that reaches φ_v has passed the lee angle first
    // (counted then, or in the transient), and none is exposed longer.
    let bv = at_phi_v.cells[0].brute_force.as_ref().unwrap();
    assert!(bv.capsizes + bv.transient_capsizes as u64 <= b.capsizes + b.transient_capsizes as u64);
    assert!(
        bv.exposure_h > b.exposure_h,
        "{} {}",
        bv.exposure_h,
        b.exposure_h
    );
}

#[test]
fn wind_tied_to_hs_follows_the_fully_developed_sea() {
    let f = file(WIND);
    let spec = SeasSpec {
        hs_m: vec![2.0, 4.0],
        tz_s: vec![8.0],
        wind: WindChoice::FromHs,
        realisations: 2,
        components: 20,
        record_periods: 20.0,
        methods: vec![SeasMethod::Flux],
        ..SeasSpec::default()
    };
    let a = run(&f, &spec).unwrap();
    for c in &a.cells {
        let w = c.wind.unwrap();
        // Hs = 2·√(α/β)·U19.5²/g of Pierson–Moskowitz, inverted here.
        let hs = c.hs_m.unwrap();
        let u19 = (9.80665 * hs / (2.0 * (8.1e-3f64 / 0.74).sqrt())).sqrt();
        assert!((w.speed_19_5_m_s.unwrap() - u19).abs() < 1e-12 * u19);
        assert!((w.speed_m_s - u19 * (10.0f64 / 19.5).powf(1.0 / 7.0)).abs() < 1e-12 * u19);
        assert!((w.lever_m.unwrap() - lever(w.speed_m_s)).abs() < 1e-12);
    }
    // The lever goes as U² ∝ Hs: twice the height, twice the lever.
    let (l1, l2) = (
        a.cells[0].wind.unwrap().lever_m.unwrap(),
        a.cells[1].wind.unwrap().lever_m.unwrap(),
    );
    assert!((l2 / l1 - 2.0).abs() < 1e-12, "{l1} {l2}");
}

#[test]
fn bad_wind_requests_are_errors() {
    let f = file(WIND);
    let quick = SeasSpec {
        realisations: 2,
        components: 10,
        record_periods: 10.0,
        methods: vec![SeasMethod::Flux],
        ..SeasSpec::default()
    };
    let err = |s: SeasSpec, f: &ShipFile| run(f, &s).unwrap_err().to_string();
    let e = err(
        SeasSpec {
            wind: WindChoice::Speed(-5.0),
            ..quick.clone()
        },
        &f,
    );
    assert!(e.contains("wind speed"), "{e}");
    let e = err(
        SeasSpec {
            gusts: true,
            ..quick.clone()
        },
        &f,
    );
    assert!(e.contains("gusts need a mean wind"), "{e}");
    let e = err(
        SeasSpec {
            wind: WindChoice::Speed(20.0),
            ..quick.clone()
        },
        &file(""),
    );
    assert!(e.contains("no windage"), "{e}");
    // A wind that alone capsizes the barge.
    let e = err(
        SeasSpec {
            wind: WindChoice::Speed(200.0),
            ..quick.clone()
        },
        &f,
    );
    assert!(e.contains("the wind alone capsizes"), "{e}");
    let e = err(
        SeasSpec {
            gusts: true,
            wind: WindChoice::Speed(20.0),
            gust_kappa: 0.0,
            ..quick.clone()
        },
        &f,
    );
    assert!(e.contains("kappa"), "{e}");
    // The ship file's spelling: a word that is none of the three.
    let bad = crate::common::barge(
        KG,
        &format!("{}{WIND}[seas]\nwind = \"breeze\"\n", crate::common::ROLL),
    );
    let e = ShipFile::parse(&bad, Path::new("barge.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("from_hs"), "{e}");
    let ok = crate::common::barge(
        KG,
        &format!(
            "{}{WIND}[seas]\nwind = 25\ngusts = true\n",
            crate::common::ROLL
        ),
    );
    let s = ShipFile::parse(&ok, Path::new("barge.toml"))
        .unwrap()
        .seas
        .unwrap();
    assert_eq!((s.wind, s.gusts), (WindChoice::Speed(25.0), true));
    assert_eq!("from_hs".parse::<WindChoice>().unwrap(), WindChoice::FromHs);
    assert!("x".parse::<WindChoice>().is_err());
    // The scaled model has no windage: a wind only scales its gusts, which
    // act through its bias.
    let mut m = capsize::roll::Model::escape(0.05, 0.0, 1.0).unwrap();
    let model_spec = SeasSpec {
        omega0_rad_s: Some(0.6),
        phi_v_deg: Some(35.0),
        wind: WindChoice::Speed(20.0),
        ..quick.clone()
    };
    let e = model_spec
        .run(SeasTarget::Model(&m), None, None, None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no windage"), "{e}");
    let gusty = SeasSpec {
        gusts: true,
        ..model_spec
    };
    assert!(gusty.run(SeasTarget::Model(&m), None, None, None).is_err());
    m.bias = 0.05;
    let a = gusty.run(SeasTarget::Model(&m), None, None, None).unwrap();
    let w = a.cells[0].wind.unwrap();
    assert_eq!(w.bias, 0.05);
    assert!(w.lever_m.is_none() && w.static_heel_deg > 0.0);
}

#[test]
fn a_store_is_not_resumed_with_another_windage() {
    let dir = std::env::temp_dir().join(format!("seas_wind_store_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("seas.jsonl");
    let spec = SeasSpec {
        wind: WindChoice::Speed(20.0),
        realisations: 2,
        components: 10,
        record_periods: 10.0,
        methods: vec![SeasMethod::Flux],
        ..SeasSpec::default()
    };
    let stored = |f: &ShipFile| {
        let ship = f.ship(Path::new(".")).unwrap();
        let roll = f.roll().unwrap();
        spec.run_stored(
            SeasTarget::Ship {
                name: "barge",
                ship: &ship,
                axis: roll.axis,
                r: roll.wave_slope_coefficient,
                wind: f.wind.as_ref(),
            },
            None,
            &path,
            None,
            None,
        )
    };
    let a = stored(&file(WIND)).unwrap();
    // The same request and windage resumes to the same answer ...
    assert_eq!(stored(&file(WIND)).unwrap().cells, a.cells);
    // ... another windage, same request, is refused.
    let other = WIND.replace("3600.0", "3000.0");
    let e = stored(&file(&other)).unwrap_err().to_string();
    assert!(e.contains("another configuration"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
