//! `capsize::spec::SeasSpec` on a ship (the Wigley example): split-time and
//! brute force agree within their intervals where brute force sees
//! capsizes, P(capsize in T) is 1 − exp(−λT) of the Poisson rate, a scatter
//! table of two cells gives Σ p_cell·P_cell of the cells run one by one,
//! and bad requests are errors.

use capsize::ShipFile;
use capsize::seas::SeasMethod;
use capsize::spec::seas::{SeasAnswer, SeasSpec, SeasTarget, SpectrumChoice};
use std::path::{Path, PathBuf};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples")
}

fn run(spec: &SeasSpec) -> capsize::Result<SeasAnswer> {
    let file = ShipFile::read(&examples().join("wigley.toml")).unwrap();
    let ship = file.ship(&examples()).unwrap();
    let roll = file.roll().unwrap();
    spec.run(
        SeasTarget::Ship {
            name: "wigley",
            ship: &ship,
            axis: roll.axis,
            r: roll.wave_slope_coefficient,
            wind: file.wind.as_ref(),
        },
        Some(&examples()),
        None,
        None,
    )
}

#[test]
fn split_time_agrees_with_brute_force_and_probabilities_follow_the_rate() {
    let spec = SeasSpec {
        hs_m: vec![8.0],
        tz_s: vec![10.0],
        realisations: 32,
        record_periods: 400.0,
        ..SeasSpec::default()
    };
    let a = run(&spec).unwrap();
    assert_eq!(a.cells.len(), 1);
    let c = &a.cells[0];
    let b = c.brute_force.as_ref().unwrap();
    let st = c.split_time.as_ref().unwrap();
    assert!(b.capsizes >= 1, "{b:?}");
    let rate = b.rate_per_h.unwrap();
    // λ = n / exposure, inside its own interval.
    assert!((rate - b.capsizes as f64 / b.exposure_h).abs() <= 1e-12 * rate);
    assert!(b.lower_per_h < rate && rate < b.upper_per_h);
    // P = 1 − e^{−λT} (T = 3 h).
    let p = 1.0 - (-rate * 3.0).exp();
    assert!((b.probability.unwrap() - p).abs() < 1e-12);
    // The intervals overlap, and the estimates are within a factor 3.
    assert!(
        st.lower_per_h <= b.upper_per_h && b.lower_per_h <= st.upper_per_h,
        "{st:?} {b:?}"
    );
    assert!(st.rate_per_h / rate < 3.0 && rate / st.rate_per_h < 3.0);
    // The exposure: every realisation's record up to its capsize, at most
    // the whole record, at least the whole record of those that did not.
    let t_rec = 400.0 * a.natural_period_s / 3600.0;
    assert!(b.exposure_h <= 32.0 * t_rec * (1.0 + 1e-12));
    assert!(b.exposure_h >= (32 - b.capsizes as usize) as f64 * t_rec * (1.0 - 1e-12));
    // The flux screens from above.
    assert!(c.flux.as_ref().unwrap().rate_per_h > st.rate_per_h);
    assert!(c.comparison.iter().any(|l| l.contains("overlap")));
    // Rice's line meets the Monte Carlo upcrossings of the lowest angle
    // (nearly linear roll there) within a factor 1.5.
    let u = &b.upcrossings[0];
    let r = u.rate_per_h.unwrap();
    assert!(r / u.rice_per_h < 1.5 && u.rice_per_h / r < 1.5, "{u:?}");
}

#[test]
fn a_scatter_table_of_two_cells_gives_the_weighted_sum() {
    let dir = std::env::temp_dir().join(format!("seas_ship_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let table = dir.join("two.csv");
    std::fs::write(&table, "hs,8.5,9.5\n6.5,1,0\n7.5,0,3\n").unwrap();
    let base = SeasSpec {
        realisations: 8,
        record_periods: 100.0,
        methods: vec![SeasMethod::BruteForce, SeasMethod::Flux],
        ..SeasSpec::default()
    };
    let a = run(&SeasSpec {
        scatter: Some(table.clone()),
        ..base.clone()
    })
    .unwrap();
    assert_eq!(a.cells.len(), 2);
    let t = a.table.as_ref().unwrap();
    assert_eq!(t.name, "two.csv");
    assert!(t.caveat.is_none());
    // Each cell alone, as a one-state request.
    let alone = |hs: f64, tz: f64| {
        let r = run(&SeasSpec {
            hs_m: vec![hs],
            tz_s: vec![tz],
            ..base.clone()
        })
        .unwrap();
        r.cells[0].clone()
    };
    let (c1, c2) = (alone(6.5, 8.5), alone(7.5, 9.5));
    let f = |c: &capsize::seas::CellAnswer| c.flux.as_ref().unwrap().probability;
    let lt = t
        .long_term
        .iter()
        .find(|l| l.method == SeasMethod::Flux)
        .unwrap();
    let want = 0.25 * f(&c1) + 0.75 * f(&c2);
    assert!(
        (lt.probability - want).abs() <= 1e-12,
        "{} {want}",
        lt.probability
    );
    assert!((lt.p_covered - 1.0).abs() < 1e-15);
    let bf = t
        .long_term
        .iter()
        .find(|l| l.method == SeasMethod::BruteForce)
        .unwrap();
    let up = 0.25 * c1.brute_force.as_ref().unwrap().p_upper
        + 0.75 * c2.brute_force.as_ref().unwrap().p_upper;
    assert!((bf.upper - up).abs() <= 1e-12);
    // The Rec. 34 copy carries its caveat.
    let rec = run(&SeasSpec {
        scatter: Some(PathBuf::from("seas/rec34_north_atlantic.csv")),
        methods: vec![SeasMethod::Flux],
        ..base.clone()
    })
    .unwrap();
    let t = rec.table.unwrap();
    assert!(t.caveat.unwrap().contains("reconstructed"));
    let total: f64 = rec.cells.iter().map(|c| c.p_cell.unwrap()).sum();
    assert!((total - 1.0).abs() < 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_requests_are_errors() {
    let ok = SeasSpec {
        realisations: 2,
        record_periods: 10.0,
        methods: vec![SeasMethod::Flux],
        ..SeasSpec::default()
    };
    assert!(run(&ok).is_ok());
    let bad = [
        SeasSpec {
            hs_m: vec![-1.0],
            ..ok.clone()
        },
        SeasSpec {
            tz_s: vec![0.0],
            ..ok.clone()
        },
        SeasSpec {
            spectrum: SpectrumChoice::Jonswap,
            tp_s: vec![10.0],
            gamma: 0.5,
            ..ok.clone()
        },
        SeasSpec {
            components: 0,
            ..ok.clone()
        },
        SeasSpec {
            exposure_h: 0.0,
            ..ok.clone()
        },
        SeasSpec {
            realisations: 0,
            ..ok.clone()
        },
        SeasSpec {
            split_fraction: 1.5,
            ..ok.clone()
        },
        SeasSpec {
            methods: vec![],
            ..ok.clone()
        },
        SeasSpec {
            scatter: Some(PathBuf::from("no/such/table.csv")),
            ..ok.clone()
        },
        SeasSpec {
            hs_m: vec![1.0; 101],
            tz_s: vec![8.0; 100],
            ..ok.clone()
        },
    ];
    for s in bad {
        assert!(run(&s).is_err(), "{s:?}");
    }
    // The scaled model needs ω0 for hours, and φ_v (or a band) for a sea.
    let m = capsize::spec::ModelSpec::default().build().unwrap();
    assert!(ok.run(SeasTarget::Model(&m), None, None, None).is_err());
    let with_w0 = SeasSpec {
        omega0_rad_s: Some(0.5),
        ..ok.clone()
    };
    assert!(
        with_w0
            .run(SeasTarget::Model(&m), None, None, None)
            .is_err()
    );
    let band = SeasSpec {
        forcing_band: Some([0.6, 1.5, 0.004]),
        ..with_w0.clone()
    };
    let a = band.run(SeasTarget::Model(&m), None, None, None).unwrap();
    assert!(a.cells[0].flux.is_some());
    // An unknown key of the ship file's [seas] table names itself.
    let text = std::fs::read_to_string(examples().join("seas/ship.toml")).unwrap();
    assert!(
        ShipFile::parse(&text, Path::new("s.toml"))
            .unwrap()
            .seas
            .is_some()
    );
    let e = ShipFile::parse(&format!("{text}\nhs = 3\n"), Path::new("s.toml")).unwrap_err();
    assert!(e.to_string().contains("hs"), "{e}");
}

#[test]
fn fft_records_agree_with_phasors_and_do_not_depend_on_the_threads() {
    use capsize::roll::seas::Synthesis;
    let phasors = SeasSpec {
        hs_m: vec![8.0],
        tz_s: vec![10.0],
        realisations: 32,
        record_periods: 400.0,
        synthesis: Synthesis::Phasors,
        ..SeasSpec::default()
    };
    let fft = SeasSpec {
        synthesis: Synthesis::Fft,
        ..phasors.clone()
    };
    let a = run(&phasors).unwrap();
    let f = run(&fft).unwrap();
    let (ba, bf) = (
        a.cells[0].brute_force.as_ref().unwrap(),
        f.cells[0].brute_force.as_ref().unwrap(),
    );
    // The same sea by two syntheses (the FFT's frequencies moved onto the
    // record's grid): statistically the same roll, not the same bits.
    assert_ne!(ba.roll_variance.to_bits(), bf.roll_variance.to_bits());
    let overlap = |x: (f64, f64), y: (f64, f64)| x.0 <= y.1 && y.0 <= x.1;
    assert!(
        overlap(ba.roll_variance_interval, bf.roll_variance_interval),
        "{ba:?} {bf:?}"
    );
    assert!(bf.capsizes >= 1, "{bf:?}");
    assert!(
        overlap(
            (ba.lower_per_h, ba.upper_per_h),
            (bf.lower_per_h, bf.upper_per_h)
        ),
        "{ba:?} {bf:?}"
    );
    // Split-time on the FFT records (the rare problem on the step grid)
    // meets brute force.
    let st = f.cells[0].split_time.as_ref().unwrap();
    assert!(
        overlap(
            (st.lower_per_h, st.upper_per_h),
            (bf.lower_per_h, bf.upper_per_h)
        ),
        "{st:?} {bf:?}"
    );
    // Realisation i is the same whatever the number of threads.
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run(&fft).unwrap());
    assert_eq!(
        serde_json::to_string(&one).unwrap(),
        serde_json::to_string(&f).unwrap()
    );
}
