//! Excessive acceleration, Levels 1 and 2 (issue 23): Level 1 by hand at a
//! location of a box barge, k_L's continuity, Level 2 against its own
//! roll spectrum recomputed here, the not-assessed paths, and the trial
//! ship with its timing.

use capsize::ShipFile;
use capsize::sgisc::acceleration::{self, k_l};
use capsize::sgisc::roll_spectrum::{self, Grid};
use capsize::sgisc::{Context, LevelResult, Verdict};
use std::f64::consts::PI;
use std::path::Path;

const G: f64 = 9.80665;

/// The box barge at KG `kg` with its roll table and `[sgisc]` `sgisc`.
fn barge(kg: f64, sgisc: &str) -> String {
    crate::common::barge(kg, &format!("{}[sgisc]\n{sgisc}", crate::common::ROLL))
}

/// A coarse trial-size hull (C_B inside the simplified Ikeda method's
/// range) in a [loading] of 11 000 m³ at KG 7.5 m; d and KG from the
/// particulars.
fn ship(sgisc: &str) -> String {
    crate::common::box_ship(
        "trial:L=120,B=20,D=12,R=2,nx=40,n_bottom=4,n_bilge=4,n_side=6",
        11000.0,
        7.5,
        &format!("{}[sgisc]\n{sgisc}", crate::common::ROLL),
    )
}

fn value(l: &LevelResult, symbol: &str) -> f64 {
    l.intermediates
        .iter()
        .find(|i| i.symbol == symbol)
        .unwrap_or_else(|| panic!("no intermediate {symbol}"))
        .value
}

#[test]
fn k_l_is_continuous_and_one_amidships() {
    let l = 120.0;
    for q in [0.2, 0.65] {
        let (a, b) = (k_l(q * l - 1e-9, l), k_l(q * l + 1e-9, l));
        assert!((a - b).abs() < 5e-4, "{q}: {a} {b}");
    }
    assert_eq!(k_l(0.4 * l, l), 1.0);
    assert!(k_l(0.0, l) > k_l(0.1 * l, l) && k_l(l, l) > k_l(0.8 * l, l));
}

#[test]
fn level1_by_hand_at_one_location() {
    // Box 100 × 20 × 10 m, d = 4 m, KG 8 m; the bridge at x = −45 m (5 m
    // forward of the aft end), z = 24 m: 20 m above the waterline > 0.7·B.
    let file = ShipFile::parse(
        &barge(8.0, "crew_locations = [[-45.0, 0.0, 24.0]]"),
        Path::new("b.toml"),
    )
    .unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let l1 = acceleration::level1(&ctx).unwrap();
    assert_ne!(l1.verdict, Verdict::NotAssessed, "{:?}", l1.reason);
    let t = ctx.particulars.roll_period_s.unwrap();
    // T_φ = 2π·k·√(1.15)/√(g·GM), GM = 2 + 400/48 − 5.
    let gm = 2.0 + 400.0 / 48.0 - 8.0;
    assert!(
        (t - 2.0 * PI * 7.0 * 1.15f64.sqrt() / (G * gm).sqrt()).abs() < 1e-6,
        "{t}"
    );
    let r = 0.73 + 0.6 * (8.0 - 4.0) / 4.0;
    // s(T) from the table: T between 8 and 12 s.
    assert!(t > 8.0 && t < 12.0, "{t}");
    let s = 0.093 + (0.065 - 0.093) * (t - 8.0) / 4.0;
    let phi = 4.43 * r * s / 0.085f64.sqrt();
    let kl = 1.125 - 0.625 * 5.0 / 100.0;
    let h_r = 24.0 - 0.5 * (4.0 + 8.0);
    let a = phi * kl * (G + 4.0 * PI * PI * h_r / (t * t));
    assert!(
        (l1.index.unwrap() - a).abs() < 1e-9,
        "{:?} vs {a}",
        l1.index
    );
    assert!((value(&l1, "k_L[1]") - kl).abs() < 1e-12);
    assert!((value(&l1, "h_r[1]") - h_r).abs() < 1e-9);
    assert_eq!(
        l1.verdict,
        if a <= 4.64 {
            Verdict::Pass
        } else {
            Verdict::Fail
        }
    );
    assert!(!l1.unverified.is_empty());
}

#[test]
fn level2_is_the_weighted_sum_of_its_rayleigh_exceedances() {
    // One location; the worst cell's C_S from its σ_φ by the roll spectrum
    // recomputed here (same grid, the ζ reported): σ_a² = ∫ k_L²(g +
    // h_r·ω²)²·S_φφ dω.
    let file = ShipFile::parse(
        &ship("crew_locations = [[0.0, 0.0, 24.0]]"),
        Path::new("b.toml"),
    )
    .unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let l2 = acceleration::assess(&ctx).unwrap().level2;
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    let grid = Grid::of_ship(&ctx).unwrap();
    let omega0 = 2.0 * PI / ctx.particulars.roll_period_s.unwrap();
    let (hs, tz, zeta) = (value(&l2, "Hs*"), value(&l2, "Tz*"), value(&l2, "ζ*"));
    let s = grid.wave_slope_spectrum(hs, tz).unwrap();
    let phi = roll_spectrum::response_spectrum(&grid, &s, omega0, zeta);
    let p = &ctx.particulars;
    let h_r = 24.0 - 0.5 * (p.draught_m + p.kg_m);
    assert!((value(&l2, "h_r[1]") - h_r).abs() < 1e-9);
    // Simpson on the grid's (even) intervals, a different rule.
    let h = grid.omega[1] - grid.omega[0];
    let n = phi.len() - 1;
    assert_eq!(n % 2, 0);
    let kl = value(&l2, "k_L[1]");
    assert_eq!(kl, 1.0);
    let f = |i: usize| (G + h_r * grid.omega[i].powi(2)).powi(2) * phi[i];
    let mut acc = f(0) + f(n);
    for i in 1..n {
        acc += f(i) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    let var = acc * h / 3.0;
    let cs = (-(9.81f64 * 9.81) / (2.0 * var)).exp();
    assert!(
        (cs / value(&l2, "C_S*") - 1.0).abs() < 1e-3,
        "{cs} {}",
        value(&l2, "C_S*")
    );
    // ζ* is the fixed point: Ikeda at φ_a = 2σ_φ returns it.
    let sigma = value(&l2, "σ_φ*").to_radians();
    let z = roll_spectrum::ikeda_zeta(&ctx, (2.0 * sigma).to_degrees(), omega0).unwrap();
    assert!((z / zeta - 1.0).abs() < 1e-6, "{z} {zeta}");
    // A higher location accelerates more.
    let file2 = ShipFile::parse(
        &ship("crew_locations = [[0.0, 0.0, 24.0], [0.0, 0.0, 40.0]]"),
        Path::new("b.toml"),
    )
    .unwrap();
    let ctx2 = Context::new(&file2, Path::new("."), None).unwrap();
    let l2b = acceleration::assess(&ctx2).unwrap().level2;
    assert!(value(&l2b, "C[2]") > value(&l2b, "C[1]"));
    assert_eq!(value(&l2b, "C[1]"), l2.index.unwrap());
}

#[test]
fn ikeda_refused_falls_back_on_the_files_zeta() {
    // The box barge (C_B = 1, which the simplified Ikeda method refuses)
    // with the file's ζ = 0.05: Level 2 is assessed with that ζ and says
    // so; the worst cell's C_S from its σ_a recomputed here through the
    // roll spectrum at ζ = 0.05 (Simpson, another rule than the level's).
    let file = ShipFile::parse(
        &barge(5.0, "crew_locations = [[0.0, 0.0, 24.0]]"),
        Path::new("b.toml"),
    )
    .unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let l2 = acceleration::assess(&ctx).unwrap().level2;
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    let note = l2.reason.as_deref().unwrap();
    assert!(
        note.contains("damping: the file's ζ = 0.05, because Ikeda refused: "),
        "{note}"
    );
    assert_eq!(value(&l2, "ζ*"), 0.05);
    let grid = Grid::of_ship(&ctx).unwrap();
    let omega0 = 2.0 * PI / ctx.particulars.roll_period_s.unwrap();
    let (hs, tz) = (value(&l2, "Hs*"), value(&l2, "Tz*"));
    let s = grid.wave_slope_spectrum(hs, tz).unwrap();
    let phi = roll_spectrum::response_spectrum(&grid, &s, omega0, 0.05);
    let p = &ctx.particulars;
    let h_r = 24.0 - 0.5 * (p.draught_m + p.kg_m);
    let kl = value(&l2, "k_L[1]");
    let h = grid.omega[1] - grid.omega[0];
    let n = phi.len() - 1;
    let f = |i: usize| (kl * (G + h_r * grid.omega[i].powi(2))).powi(2) * phi[i];
    let mut acc = f(0) + f(n);
    for i in 1..n {
        acc += f(i) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    let var = acc * h / 3.0;
    let cs = (-(9.81f64 * 9.81) / (2.0 * var)).exp();
    assert!(
        (cs / value(&l2, "C_S*") - 1.0).abs() < 1e-3,
        "{cs} {}",
        value(&l2, "C_S*")
    );
    assert!(cs > 0.0, "the cell must test something");
    assert!(l2.index.unwrap() > 0.0);
}

#[test]
fn not_assessed_without_locations_roll_or_applicable_height() {
    let cases = [
        (barge(5.0, ""), "crew_locations"),
        (
            barge(5.0, "crew_locations = [[0.0, 0.0, 24.0]]").replace(crate::common::ROLL, ""),
            "roll particulars",
        ),
        (
            barge(5.0, "crew_locations = [[0.0, 0.0, 12.0]]"),
            "does not apply",
        ),
    ];
    for (text, why) in cases {
        let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
        let ctx = Context::new(&file, Path::new("."), None).unwrap();
        let m = acceleration::assess(&ctx).unwrap();
        for l in [&m.level1, &m.level2] {
            assert_eq!(l.verdict, Verdict::NotAssessed, "{why}");
            assert!(l.reason.as_deref().unwrap().contains(why), "{:?}", l.reason);
            assert!(l.index.is_none() && l.margin.is_none());
        }
    }
}

#[test]
fn trial_ship_full_load_both_levels() {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial");
    let file = ShipFile::read(&base.join("ship.toml")).unwrap();
    let ctx = Context::new(&file, &base, Some("Full load departure")).unwrap();
    let t0 = std::time::Instant::now();
    let m = acceleration::assess(&ctx).unwrap();
    eprintln!(
        "excessive acceleration, trial ship, both levels: {:.2} s",
        t0.elapsed().as_secs_f64()
    );
    for l in [&m.level1, &m.level2] {
        eprintln!(
            "{:?} {:?} index {:?} standard {} margin {:?}",
            l.level, l.verdict, l.index, l.standard, l.margin
        );
        for i in &l.intermediates {
            eprintln!("  {} = {} {} ({})", i.symbol, i.value, i.unit, i.note);
        }
        assert_ne!(l.verdict, Verdict::NotAssessed, "{:?}", l.reason);
        assert!(l.intermediates.iter().all(|i| i.value.is_finite()));
    }
}
