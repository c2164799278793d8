//! The direct assessment of the dead ship condition (issue 23, item 3):
//! a linear roll with a large capsize angle against Rice's formula
//! computed here by Simpson's rule, the long-term sum by hand over a
//! three-cell table, the same result on 1 and 2 threads and through JSON
//! (the Dask path), the comparison's words on constructed numbers, and the
//! paths that give no direct assessment.

use capsize::ShipFile;
use capsize::roll::seas::split_time::{AUTO_P_MIN, Metric, TailModel};
use capsize::seas::SeasMethod;
use capsize::sgisc::dead_ship::direct::{
    self, CellJob, Conservatism, DirectPlan, NotRun, conservatism,
};
use capsize::sgisc::dead_ship::{self};
use capsize::sgisc::inputs::DirectDeadShipSettings;
use capsize::sgisc::{Context, Verdict};
use std::f64::consts::PI;
use std::path::Path;

/// Composite Simpson's rule of f over [a, b] in n (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// The windage, bilge, roll and bilge-keel tables of Level 2's tests, and
/// `extra`.
fn tables(extra: &str) -> String {
    format!(
        "[wind]\nprofile = {{ kind = \"area\", area_m2 = 600.0, centroid_z_m = 7.0 }}\n\
         [weather]\nbilge = {{ kind = \"round\" }}\n{}\
         [bilge_keels]\nlength_m = 30.0\nbreadth_m = 0.4\n{extra}",
        crate::common::ROLL
    )
}

/// The coarse trial-size hull of Level 2's tests in a [loading] of
/// 11 000 m³ at KG 7.5 m, with `extra`.
fn ship(extra: &str) -> String {
    crate::common::box_ship(
        "trial:L=120,B=20,D=12,R=2,nx=40,n_bottom=4,n_bilge=4,n_side=6",
        11000.0,
        7.5,
        &tables(extra),
    )
}

/// A linear roll with a large capsize angle: GZ = GM·φ to 60° (then down
/// to 0 at 90°), GM = 1 m, ω0 = 0.8 rad/s, ζ = 0.5 (a broad response, so
/// that crossings hardly cluster), no wind, a flat excitation S0 = 0.016
/// rad²·s on [0.2, 3] rad/s; capsize past ±`a`; `hours` simulated.
fn linear_plan(a: f64, hours: f64) -> DirectPlan {
    let (gm, omega0, zeta, s0) = (1.0, 0.8, 0.5, 1.6e-2);
    let heels: Vec<f64> = (-90..=90).map(|d| f64::from(d).to_radians()).collect();
    let gz: Vec<f64> = heels
        .iter()
        .map(|&p| {
            let m = p.abs().min(PI / 3.0) + (p.abs() - PI / 3.0).max(0.0) * -2.0;
            gm * m * p.signum()
        })
        .collect();
    let slopes = capsize::hydro::gz::hermite_slopes(&heels, &gz);
    let omega: Vec<f64> = (0..=2800).map(|i| 0.2 + 0.001 * f64::from(i)).collect();
    DirectPlan {
        settings: DirectDeadShipSettings {
            cells: 1,
            coverage: 1.0,
            hours,
            seed: 7,
            components: 2000,
            steps_per_period: 40,
        },
        heels_rad: heels,
        gz_m: gz,
        slopes_m: slopes,
        gm_m: gm,
        omega0_rad_s: omega0,
        phi_scale_rad: PI / 2.0,
        jobs: vec![CellJob {
            cell: 0,
            hs_m: 1.0,
            tz_s: 8.0,
            weight: 1.0,
            c_s_level2: 0.5,
            lever_m: 0.0,
            zeta,
            phi_s_rad: 0.0,
            phi_c_minus_rad: -a,
            phi_c_plus_rad: a,
            excitation: vec![s0; omega.len()],
            omega_rad_s: omega,
            band_variance_fraction: 1.0,
        }],
        exact_weights: vec![],
        not_run: NotRun {
            cells: 0,
            below_floor: 0,
            level2_sum: 0.0,
        },
        table_cells: 1,
        level2_simulable: 0.5,
        level1_pass: None,
        level2_index: Some(0.5),
        damping: "given".into(),
    }
}

#[test]
fn linear_roll_capsize_rate_is_rice() {
    // The linear roll of `linear_plan`, capsize past ±30°. The roll is Gaussian with
    // m_n = ∫ ω^n·ω0⁴·S0/((ω0² − ω²)² + (2ζω0ω)²) dω (Simpson here), and
    // Rice's rate of leaving ±a is ν = (1/2π)·√(m2/m0)·2·exp(−a²/(2m0)).
    let (omega0, zeta, s0): (f64, f64, f64) = (0.8, 0.5, 1.6e-2);
    let a = 30f64.to_radians();
    let plan = linear_plan(a, 400.0);
    let t0 = std::time::Instant::now();
    let c = direct::run_cell(&plan, 0).unwrap();
    eprintln!(
        "linear cell: {} capsizes in {:.0} h ({} realisations), λ {:?} [{}, {}] /h, {:.2} s",
        c.brute_force.capsizes,
        c.brute_force.exposure_h,
        c.realisations,
        c.rate_per_h,
        c.lower_per_h,
        c.upper_per_h,
        t0.elapsed().as_secs_f64()
    );
    let h2 = |w: f64| {
        omega0.powi(4) / ((omega0 * omega0 - w * w).powi(2) + (2.0 * zeta * omega0 * w).powi(2))
    };
    let m = |n: i32| simpson(|w| w.powi(n) * s0 * h2(w), 0.2, 3.0, 20_000);
    let (m0, m1, m2) = (m(0), m(1), m(2));
    let nu0 = (m2 / m0).sqrt() / (2.0 * PI) * 3600.0;
    let rice = |level: f64| nu0 * (-level * level / (2.0 * m0)).exp();
    let r = a / m0.sqrt();
    eprintln!(
        "a/σ {r}, ν0 {nu0}/h, 2ν(a) {}/h, MC variance {} ({:?}) linear {} deg²",
        2.0 * rice(a),
        c.brute_force.roll_variance,
        c.brute_force.roll_variance_interval,
        c.brute_force.linear_variance
    );
    for u in &c.brute_force.upcrossings {
        eprintln!(
            "  {:.1}°: {} [{}, {}] Rice {}",
            u.angle_deg,
            u.count,
            u.lower_per_h,
            u.upper_per_h,
            rice(u.angle_deg.to_radians())
        );
    }
    assert!(
        r > 3.3 && r < 4.2,
        "a/σ = {r}: the case must be rare but seen"
    );
    // The MC's own linear variance (deg²) is this m0.
    let lin = c.brute_force.linear_variance / m0.to_degrees().to_degrees();
    assert!((lin - 1.0).abs() < 2e-3, "{lin}");
    // Upcrossings of 0.5a, 0.7a, 0.9a (each counted): Rice within the
    // Monte Carlo's 95% intervals.
    for u in &c.brute_force.upcrossings {
        let level = u.angle_deg.to_radians();
        let frac = level / a;
        if [0.5, 0.7, 0.9].iter().any(|f| (frac - f).abs() < 1e-9) {
            let nu = rice(level);
            assert!(
                u.lower_per_h <= nu && nu <= u.upper_per_h,
                "{}°: Rice {nu} outside [{}, {}] ({} counted)",
                u.angle_deg,
                u.lower_per_h,
                u.upper_per_h,
                u.count
            );
        }
    }
    // Capsize (leaving ±a) by brute force, both sides: Rice's 2·ν(a) is an
    // upper bound of the first-passage rate (every capsize is an upcrossing
    // of ±a, not every upcrossing a first passage), and the clustering of
    // crossings at this bandwidth keeps it close below: Vanmarcke's factor
    // 1 − exp(−√(π/2)·δ·a/σ), δ = √(1 − m1²/(m0·m2)), is above 0.9 here;
    // the check allows a quarter below Rice.
    assert_eq!(c.method, SeasMethod::BruteForce);
    assert!(c.brute_force.capsizes >= 50, "{}", c.brute_force.capsizes);
    let both = 2.0 * rice(a);
    let delta = (1.0 - m1 * m1 / (m0 * m2)).sqrt();
    let vanmarcke = 1.0 - (-(PI / 2.0).sqrt() * delta * r).exp();
    assert!(vanmarcke > 0.9, "{vanmarcke}");
    assert!(
        c.lower_per_h <= both && 0.75 * both <= c.upper_per_h,
        "Rice {both}/h against [{}, {}]",
        c.lower_per_h,
        c.upper_per_h
    );
    // And a wrong answer fails: half or twice the rate is outside.
    assert!(c.upper_per_h < 2.0 * both && c.lower_per_h > 0.5 * both);
    let cs = c.c_s.unwrap();
    assert!((cs - (1.0 - (-c.rate_per_h.unwrap()).exp())).abs() < 1e-15);
    assert!(c.c_s_lower <= cs && cs <= c.c_s_upper);
}

/// Rice's rate of leaving ±a (per hour) of the roll of `linear_plan`, and
/// a/σ (Simpson's rule on the closed-form gain).
fn rice_both(a: f64) -> (f64, f64) {
    let (omega0, zeta, s0): (f64, f64, f64) = (0.8, 0.5, 1.6e-2);
    let h2 = |w: f64| {
        omega0.powi(4) / ((omega0 * omega0 - w * w).powi(2) + (2.0 * zeta * omega0 * w).powi(2))
    };
    let m0 = simpson(|w| s0 * h2(w), 0.2, 3.0, 20_000);
    let m2 = simpson(|w| w * w * s0 * h2(w), 0.2, 3.0, 20_000);
    let nu0 = (m2 / m0).sqrt() / (2.0 * PI) * 3600.0;
    (2.0 * nu0 * (-a * a / (2.0 * m0)).exp(), a / m0.sqrt())
}

#[test]
fn rare_capsizes_go_to_split_time_near_rice() {
    // Capsize past ±37° (a/σ ≈ 5): brute force sees a handful in 200 h,
    // so split-time decides, both sides (the roll is symmetric). Rice's
    // rate bounds the first-passage rate from above; the split-time
    // interval must reach it and not lie below half of it.
    let a = 37f64.to_radians();
    let (rice, r) = rice_both(a);
    assert!(r > 4.7 && r < 5.3, "{r}");
    let plan = linear_plan(a, 200.0);
    let t0 = std::time::Instant::now();
    let c = direct::run_cell(&plan, 0).unwrap();
    eprintln!(
        "rare cell: brute force {} capsizes in {:.0} h; split-time {:?} [{}, {}] /h, Rice {rice}/h, {:.2} s; {:?} {:?}",
        c.brute_force.capsizes,
        c.brute_force.exposure_h,
        c.rate_per_h,
        c.lower_per_h,
        c.upper_per_h,
        t0.elapsed().as_secs_f64(),
        c.split_time_error,
        c.comparison
    );
    assert!(c.brute_force.capsizes < direct::MIN_EVENTS);
    assert_eq!(c.method, SeasMethod::SplitTime, "{:?}", c.split_time_error);
    let st = c.split_time.as_ref().unwrap();
    assert!(st.both_sides);
    // The default metric chose from the data: this linear roll under a
    // wave spectrum rejects the energy distance's exponential tail (whose
    // extrapolation is 8 times Rice's rate here), so the published
    // roll-rate distance with a free GPD gives the estimate.
    let auto = st.auto.expect("the metric was chosen automatically");
    assert!(
        !auto.energy && auto.energy_p_value.unwrap() < AUTO_P_MIN,
        "{auto:?}"
    );
    assert_eq!(
        (st.metric, st.tail_model),
        (Metric::RollRate, TailModel::Gpd)
    );
    assert!(st.tail_in_words().contains("chosen automatically"));
    assert_eq!(c.rate_per_h, Some(st.rate_per_h));
    assert!(
        c.lower_per_h <= rice && c.upper_per_h >= 0.5 * rice,
        "Rice {rice} against [{}, {}]",
        c.lower_per_h,
        c.upper_per_h
    );
    // Its estimate within the factor 3 of issue 21's split-time bench.
    let ratio = st.rate_per_h / rice;
    assert!(ratio > 1.0 / 3.0 && ratio < 3.0, "{ratio}");
    assert!(!c.comparison.is_empty());
}

#[test]
fn a_sea_that_capsizes_every_realisation_in_the_transient_is_run_from_rest() {
    // Capsize past ±5° with σ ≈ 7.4°: every realisation capsizes within
    // the 20-period transient, so brute force has no intervals there; the
    // cell is run from rest with no transient, says so, and its C_S is 1
    // to the precision of its interval.
    let plan = linear_plan(5f64.to_radians(), 20.0);
    let c = direct::run_cell(&plan, 0).unwrap();
    assert_eq!(c.transient_periods, 0.0);
    assert!(
        c.comparison.iter().any(|w| w.contains("outlived")),
        "{:?}",
        c.comparison
    );
    assert_eq!(c.method, SeasMethod::BruteForce);
    assert!(c.brute_force.capsizes as usize >= c.realisations - 1);
    assert!(c.c_s_lower > 0.999, "{}", c.c_s_lower);
}

#[test]
fn long_term_sum_by_hand_threads_and_json_are_the_same() {
    let dir = std::env::temp_dir().join(format!("capsize-dsd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("three.csv"), "hs,7.5,9.5\n3.5,50,30\n11.5,0,20\n").unwrap();
    let text = ship(
        "[sgisc]\nscatter = \"three.csv\"\n\
         direct_dead_ship = { cells = 3, coverage = 1.0, hours = 60.0, seed = 3 }\n",
    );
    std::fs::write(dir.join("b.toml"), &text).unwrap();
    let file = ShipFile::read(&dir.join("b.toml")).unwrap();
    let ctx = Context::new(&file, &dir, None).unwrap();
    let (m, plan) = dead_ship::assess_planned(&ctx).unwrap();
    assert_ne!(
        m.level2.verdict,
        Verdict::NotAssessed,
        "{:?}",
        m.level2.reason
    );
    let plan = plan.unwrap();
    assert!(!plan.jobs.is_empty(), "something must be simulated");
    assert_eq!(plan.table_cells, 3);
    let t0 = std::time::Instant::now();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| direct::run_cells(&plan).unwrap());
    let t1 = std::time::Instant::now();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| direct::run_cells(&plan).unwrap());
    eprintln!(
        "three cells: 1 thread {:.2} s, 2 threads {:.2} s",
        (t1 - t0).as_secs_f64(),
        t1.elapsed().as_secs_f64()
    );
    assert_eq!(one, two, "1 and 2 threads");
    let d = direct::combine(&plan, &one).unwrap();
    // Through JSON, as the Dask tasks hand them on: the same bits.
    let plan_j: DirectPlan = serde_json::from_str(&serde_json::to_string(&plan).unwrap()).unwrap();
    assert_eq!(plan_j, plan);
    let cell_j = serde_json::to_string(&direct::run_cell(&plan_j, 0).unwrap()).unwrap();
    assert_eq!(cell_j, serde_json::to_string(&one[0]).unwrap());
    // The whole assessment is the same again.
    let full = dead_ship::assess(&ctx).unwrap();
    assert_eq!(full.direct.as_ref(), Some(&d));
    // By hand: every cell of the table once, simulated (its C_S from its
    // own rate, 1 − exp(−λ·1 h)), exact (the wind alone capsizes: 1) or
    // not simulated (Level 2's W·C_S, in the upper bound, 0 in the lower).
    let l2 = dead_ship::cells(&ctx, &dead_ship::weather_case(&ctx).unwrap().unwrap())
        .unwrap()
        .unwrap();
    let (mut central, mut lower, mut upper) = (0.0, 0.0, 0.0);
    let mut seen = 0;
    for (i, c) in l2.iter().enumerate() {
        if let Some(k) = one.iter().find(|k| k.cell == i) {
            assert_eq!((k.hs_m, k.tz_s, k.weight), (c.hs_m, c.tz_s, c.weight));
            assert_eq!(k.c_s_level2, c.c_s);
            let p = |l: f64| 1.0 - (-l).exp();
            let v = k.rate_per_h.map_or(0.0, p);
            assert!((k.c_s.unwrap_or(0.0) - v).abs() < 1e-15);
            central += c.weight * v;
            lower += c.weight * p(k.lower_per_h);
            upper += c.weight * p(k.upper_per_h);
            seen += 1;
        } else if c.phi_s_deg.is_none() {
            central += c.weight;
            lower += c.weight;
            upper += c.weight;
        } else {
            central += c.weight * c.c_s;
            upper += c.weight * c.c_s;
        }
    }
    assert_eq!(seen, plan.jobs.len());
    let value = |s: &str| {
        d.intermediates
            .iter()
            .find(|i| i.symbol == s)
            .unwrap_or_else(|| panic!("no {s}"))
            .value
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1e-300);
    assert!(close(d.index, central), "{} vs {central}", d.index);
    assert!(close(value("C_direct,lower"), lower), "{lower}");
    assert!(close(value("C_direct,upper"), upper), "{upper}");
    assert!(lower <= d.index && d.index <= upper);
    assert_eq!(d.index_name, "C_direct");
    assert!(
        d.method.contains("seed 3") && d.method.contains("60 h"),
        "{}",
        d.method
    );
    // Level 2 is compared in words, one way or another.
    assert!(d.comparison[0].contains("Level 2"), "{:?}", d.comparison);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn comparison_words_for_constructed_numbers() {
    assert_eq!(conservatism(0.5, 0.1, 0.4), Conservatism::Conservative);
    assert_eq!(conservatism(0.4, 0.1, 0.4), Conservatism::Conservative);
    assert_eq!(conservatism(0.05, 0.1, 0.4), Conservatism::NotConservative);
    assert_eq!(conservatism(0.1, 0.1, 0.4), Conservatism::NotConservative);
    assert_eq!(conservatism(0.2, 0.1, 0.4), Conservatism::Undecided);
    // Level 2 below the direct interval, Level 1 passing a ship whose
    // direct C lies above R_DS0 = 0.06: neither is conservative.
    let w = direct::comparison(Some(true), Some(0.01), 0.07, 0.08, 0.09);
    assert!(w[0].starts_with("Level 2 is not conservative"), "{}", w[0]);
    assert!(w[0].contains("1/8.000 of"), "{}", w[0]);
    assert!(w[1].starts_with("Level 1 is not conservative"), "{}", w[1]);
    // Level 2 above, Level 1 failing a ship the direct passes: both are.
    let w = direct::comparison(Some(false), Some(0.5), 0.001, 0.002, 0.003);
    assert!(w[0].starts_with("Level 2 is conservative"), "{}", w[0]);
    assert!(w[0].contains("250.000 times"), "{}", w[0]);
    assert!(w[1].starts_with("Level 1 is conservative"), "{}", w[1]);
    // Inside the interval, and an interval across R_DS0: undecided.
    let w = direct::comparison(Some(true), Some(0.05), 0.01, 0.04, 0.1);
    assert!(w[0].starts_with("undecided for Level 2"), "{}", w[0]);
    assert!(w[1].starts_with("undecided for Level 1"), "{}", w[1]);
    // Same verdicts: consistent; not assessed: nothing to compare.
    let w = direct::comparison(Some(true), None, 0.001, 0.002, 0.003);
    assert!(w[0].contains("not assessed"), "{}", w[0]);
    assert!(w[1].contains("consistent"), "{}", w[1]);
    let w = direct::comparison(None, Some(0.1), 0.001, 0.002, 0.003);
    assert!(w[1].contains("not assessed"), "{}", w[1]);
}

#[test]
fn no_wind_or_turned_off_gives_no_direct_assessment() {
    // No [wind]: Level 2 not assessed, so no direct assessment, and why.
    let text = ship("").replace(
        "[wind]\nprofile = { kind = \"area\", area_m2 = 600.0, centroid_z_m = 7.0 }\n",
        "",
    );
    let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let (m, plan) = dead_ship::assess_planned(&ctx).unwrap();
    assert_eq!(m.level2.verdict, Verdict::NotAssessed);
    let why = plan.unwrap_err();
    assert!(
        why.contains("Level 2 was not assessed") && why.contains("[wind]"),
        "{why}"
    );
    assert!(dead_ship::assess(&ctx).unwrap().direct.is_none());
    // cells = 0 turns it off (Level 2 still assessed).
    let text = ship("[sgisc]\nscatter = \"x.csv\"\ndirect_dead_ship = { cells = 0 }\n")
        .replace("scatter = \"x.csv\"\n", "");
    let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let (m, plan) = dead_ship::assess_planned(&ctx).unwrap();
    assert_ne!(m.level2.verdict, Verdict::NotAssessed);
    assert!(plan.unwrap_err().contains("cells = 0"));
    // Bad sizes are the file's error.
    for bad in [
        "coverage = 1.5",
        "hours = 0.0",
        "components = 0",
        "steps_per_period = 4",
        "cels = 3",
    ] {
        let text = ship(&format!("[sgisc]\ndirect_dead_ship = {{ {bad} }}\n"));
        let err = ShipFile::parse(&text, Path::new("b.toml"))
            .map_err(|e| e.to_string())
            .and_then(|f| {
                Context::new(&f, Path::new("."), None)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            })
            .unwrap_err();
        assert!(
            err.contains("direct_dead_ship") || err.contains("cels"),
            "{bad}: {err}"
        );
    }
}
