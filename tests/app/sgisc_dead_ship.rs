//! The dead ship condition, Levels 1 and 2 (issue 23): the linear roll
//! response against closed forms and Rice's formula computed here by other
//! quadratures, Level 1's steepness table against the IS Code's on a box
//! barge, the long-term sum by hand over a three-cell table, the
//! not-assessed paths, and the trial ship with its timing.

use capsize::ShipFile;
use capsize::sgisc::roll_spectrum::{self, Grid};
use capsize::sgisc::{Context, Level, LevelResult, Verdict, dead_ship};
use std::f64::consts::PI;
use std::path::Path;

const G: f64 = 9.80665;

/// A box barge 100 × 20 × 10 m at d = 4 m with a windage, bilge keels and
/// roll particulars; `kg` its KG, `extra` more tables.
fn barge(kg: f64, extra: &str) -> String {
    crate::common::barge(kg, &tables(extra))
}

/// The windage, bilge, roll and bilge-keel tables of the barges, and `extra`.
fn tables(extra: &str) -> String {
    format!(
        "[wind]\nprofile = {{ kind = \"area\", area_m2 = 600.0, centroid_z_m = 7.0 }}\n\
         [weather]\nbilge = {{ kind = \"round\" }}\n{}\
         [bilge_keels]\nlength_m = 30.0\nbreadth_m = 0.4\n{extra}",
        crate::common::ROLL
    )
}

/// A coarse trial-size hull (C_B inside the simplified Ikeda method's
/// range, which the box's C_B = 1 is not) with the same tables, in a
/// [loading] of 11 000 m³ at KG 7.5 m.
fn ship(extra: &str) -> String {
    crate::common::box_ship(
        "trial:L=120,B=20,D=12,R=2,nx=40,n_bottom=4,n_bilge=4,n_side=6",
        11000.0,
        7.5,
        &tables(extra),
    )
}

fn value(l: &LevelResult, symbol: &str) -> f64 {
    l.intermediates
        .iter()
        .find(|i| i.symbol == symbol)
        .unwrap_or_else(|| panic!("no intermediate {symbol}"))
        .value
}

/// Composite Simpson's rule of f over [a, b] in n (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// Both levels of the dead ship condition, without the direct assessment
/// beside them (sgisc_dead_ship_direct.rs tests that).
fn levels(ctx: &Context) -> capsize::sgisc::ModeResult {
    dead_ship::assess_planned(ctx).unwrap().0
}

#[test]
fn flat_forcing_variance_is_the_closed_form() {
    // φ̈ + 2ζω0φ̇ + ω0²φ = ω0²·α, S_αα = S0 flat: σ² = ∫₀^∞ ω0⁴S0/((ω0² −
    // ω²)² + (2ζω0ω)²) dω. By residues over the whole line,
    // ∫_{−∞}^{∞} dω/((k − ω²)² + c²ω²) = π/(c·k) (c = 2ζω0, k = ω0²), half
    // of it on (0, ∞): σ² = ω0⁴·S0·π/(2·2ζω0·ω0²) = π·S0·ω0/(4ζ).
    let (s0, omega0, zeta) = (2e-4, 0.6, 0.04);
    let grid = Grid::new(|_| 1.0);
    let s = vec![s0; grid.omega.len()];
    let m = roll_spectrum::response_moments(&grid, &s, omega0, zeta);
    let h2 = |w: f64| {
        omega0.powi(4) * s0
            / ((omega0 * omega0 - w * w).powi(2) + (2.0 * zeta * omega0 * w).powi(2))
    };
    // The grid covers [0.05, 4] rad/s: what lies outside, by Simpson (the
    // tail after ω = 1/t).
    let below = simpson(h2, 0.0, roll_spectrum::OMEGA_MIN, 1000);
    let above = simpson(
        |t| if t == 0.0 { 0.0 } else { h2(1.0 / t) / (t * t) },
        0.0,
        1.0 / roll_spectrum::OMEGA_MAX,
        1000,
    );
    let closed = PI * s0 * omega0 / (4.0 * zeta);
    let rel = (m.m0 + below + above) / closed - 1.0;
    assert!(
        rel.abs() < 1e-5,
        "m0 {} + {below} + {above} vs {closed}: {rel:e}",
        m.m0
    );
    // Convergence in ζ: σ² ∝ 1/ζ.
    let m2 = roll_spectrum::response_moments(&grid, &s, omega0, 2.0 * zeta);
    let ratio = (m.m0 + below + above) / (m2.m0 + below + above);
    assert!((ratio - 2.0).abs() < 2e-3, "{ratio}");
}

#[test]
fn short_term_probability_is_rice_by_another_quadrature() {
    // A linear roll in a Bretschneider sea, r = 1, no wind. Independently:
    // S_ζζ = A/ω⁵·exp(−B/ω⁴), A = 4π³Hs²/Tz⁴, B = 16π³/Tz⁴ (so m0 = Hs²/16
    // and 2π√(m0/m2) = Tz), the slope (ω²/g)²·S_ζζ, the gain, m0 and m2 by
    // Simpson on [0.01, 30] rad/s, ν = (1/2π)√(m2/m0)·Σ exp(−a²/(2m0)).
    let (hs, tz, omega0, zeta) = (6.0, 9.0, 0.45, 0.07);
    let (a_plus, a_minus) = (0.6, 0.75);
    let grid = Grid::new(|_| 1.0);
    let s = grid.wave_slope_spectrum(hs, tz).unwrap();
    let m = roll_spectrum::response_moments(&grid, &s, omega0, zeta);
    let rate = roll_spectrum::exit_rate(&m, a_plus, a_minus);
    let cs = roll_spectrum::probability_within(rate, 3600.0);

    let a = 4.0 * PI.powi(3) * hs * hs / tz.powi(4);
    let b = 16.0 * PI.powi(3) / tz.powi(4);
    let sea = |w: f64| a / w.powi(5) * (-b / w.powi(4)).exp();
    // Check the sea itself: m0 = Hs²/16.
    let sea_m0 = simpson(sea, 0.05, 40.0, 400_000);
    assert!((sea_m0 / (hs * hs / 16.0) - 1.0).abs() < 1e-6, "{sea_m0}");
    let phi = |w: f64| {
        let k = w * w / G;
        omega0.powi(4) * k * k * sea(w)
            / ((omega0 * omega0 - w * w).powi(2) + (2.0 * zeta * omega0 * w).powi(2))
    };
    let m0 = simpson(phi, 0.01, 30.0, 600_000);
    let m2 = simpson(|w| w * w * phi(w), 0.01, 30.0, 600_000);
    let nu = (m2 / m0).sqrt() / (2.0 * PI)
        * ((-a_plus * a_plus / (2.0 * m0)).exp() + (-a_minus * a_minus / (2.0 * m0)).exp());
    let cs_ref = 1.0 - (-3600.0 * nu).exp();
    assert!((m.m0 / m0 - 1.0).abs() < 2e-4, "{} {m0}", m.m0);
    // m2 loses its slowly decaying tail beyond the grid's 4 rad/s.
    assert!((m.m2 / m2 - 1.0).abs() < 5e-3, "{} {m2}", m.m2);
    assert!((rate / nu - 1.0).abs() < 5e-3, "{rate} {nu}");
    assert!((cs / cs_ref - 1.0).abs() < 5e-3, "{cs} {cs_ref}");
    assert!(cs > 1e-6 && cs < 1.0, "{cs}: the case must test something");
    // The library's own Rice formula agrees on the same moments.
    let rice = capsize_roll::seas::stats::rice_rate(a_plus, m.m0, m.m2)
        + capsize_roll::seas::stats::rice_rate(a_minus, m.m0, m.m2);
    assert!((rate / rice - 1.0).abs() < 1e-12);
}

#[test]
fn level1_circular_steepness_agrees_with_the_code_where_the_tables_agree() {
    // KG 6 m: T = 2·C·B/√GM ≈ 8.6 s, inside the range where the tables
    // share their nodes: the same θ1 and areas, bit for bit.
    let file = ShipFile::parse(&barge(6.0, ""), Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let l1 = levels(&ctx).level1;
    assert_ne!(l1.verdict, Verdict::NotAssessed, "{:?}", l1.reason);
    let t = value(&l1, "T");
    assert!(t > 8.0 && t < 12.0, "{t}");
    assert_eq!(value(&l1, "s"), value(&l1, "s_IS"));
    assert_eq!(value(&l1, "θ1"), value(&l1, "θ1_IS"));
    assert_eq!(value(&l1, "b/a"), value(&l1, "b/a (IS s)"));
    // s at T by hand: the Code's table between 8 s (0.093) and 12 s (0.065).
    let s = 0.093 + (0.065 - 0.093) * (t - 8.0) / 4.0;
    assert!((value(&l1, "s") - s).abs() < 1e-12);
    assert!(!l1.unverified.is_empty() && !l1.sources.is_empty());
}

#[test]
fn level1_beyond_twenty_seconds_uses_the_longer_table() {
    // KG 9.7 m: GM ≈ 0.63 m, T > 20 s, where the Circular's table (taken as
    // MSC.1/Circ.1200's) goes below the Code's 0.035 (0.028 at 22 s, 0.025 at 24 s): θ1 ∝ √s.
    let file = ShipFile::parse(&barge(9.7, ""), Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let l1 = levels(&ctx).level1;
    assert_ne!(l1.verdict, Verdict::NotAssessed, "{:?}", l1.reason);
    let t = value(&l1, "T");
    assert!(t > 22.0 && t < 24.0, "{t}");
    let s = 0.028 + (0.025 - 0.028) * (t - 22.0) / 2.0;
    assert!((value(&l1, "s") - s).abs() < 1e-12, "{}", value(&l1, "s"));
    assert_eq!(value(&l1, "s_IS"), 0.035);
    let ratio = value(&l1, "θ1") / value(&l1, "θ1_IS");
    assert!((ratio - (s / 0.035).sqrt()).abs() < 1e-12, "{ratio}");
    // A smaller roll to windward: area a shrinks, b/a grows.
    assert!(value(&l1, "b/a") > value(&l1, "b/a (IS s)"));
}

#[test]
fn level2_long_term_sum_is_the_hand_sum_over_three_cells() {
    let dir = std::env::temp_dir().join(format!("capsize-ds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Occurrences 50, 30, 20 of 100.
    std::fs::write(dir.join("three.csv"), "hs,7.5,9.5\n3.5,50,30\n8.5,0,20\n").unwrap();
    let text = ship("[sgisc]\nscatter = \"three.csv\"\n");
    std::fs::write(dir.join("b.toml"), &text).unwrap();
    let file = ShipFile::read(&dir.join("b.toml")).unwrap();
    let ctx = Context::new(&file, &dir, None).unwrap();
    let l2 = levels(&ctx).level2;
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    assert_eq!(value(&l2, "cells"), 3.0);
    let case = dead_ship::weather_case(&ctx).unwrap().unwrap();
    let cells = dead_ship::cells(&ctx, &case).unwrap().unwrap();
    let hand: Vec<(f64, f64, f64)> = vec![(3.5, 7.5, 0.5), (3.5, 9.5, 0.3), (8.5, 9.5, 0.2)];
    let mut sum = 0.0;
    for (c, (hs, tz, w)) in cells.iter().zip(&hand) {
        assert_eq!((c.hs_m, c.tz_s), (*hs, *tz));
        assert!((c.weight - w).abs() < 1e-15);
        // U_w = (Hs/0.06717)^(2/3).
        assert!((c.wind_m_s - (hs / 0.06717f64).powf(2.0 / 3.0)).abs() < 1e-12);
        // C_S from its own rate and Rice's rate from its σ, T_z and φ_EL±.
        let (s, tzr) = (c.sigma_deg.unwrap().to_radians(), c.tz_roll_s.unwrap());
        let (ps, pp, pm) = (
            c.phi_s_deg.unwrap().to_radians(),
            c.phi_el_plus_deg.unwrap().to_radians(),
            c.phi_el_minus_deg.unwrap().to_radians(),
        );
        let nu = ((-(pp - ps).powi(2) / (2.0 * s * s)).exp()
            + (-(ps - pm).powi(2) / (2.0 * s * s)).exp())
            / tzr;
        assert!((nu / c.rate_per_s.unwrap() - 1.0).abs() < 1e-9);
        assert!((c.c_s - (1.0 - (-3600.0 * nu).exp())).abs() < 1e-12);
        sum += w * c.c_s;
    }
    assert!(
        (l2.index.unwrap() - sum).abs() < 1e-15,
        "{:?} vs {sum}",
        l2.index
    );
    // The steeper, higher sea rolls the barge more.
    assert!(cells[2].sigma_deg > cells[1].sigma_deg);
    assert!(cells[2].c_s >= cells[1].c_s);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn capsize_angles_on_a_wall_sided_curve_are_the_closed_form_energies() {
    // Wall-sided GZ = sin φ·(GM + ½·BM·tan²φ) minus a constant lever l_w,
    // tabulated each degree to 70°: φ_S solves GZ = l_w; with the curve
    // rising to 70° (no unstable intercept to leeward) φ_c+ is its end, and
    // ½·GM·a+² the area between GZ and l_w from φ_S to 70°, here by Simpson
    // on the closed form. To windward GZ (odd) falls to −GZ_max and the
    // lever never meets it again within −70°: φ_c− = −70°.
    let (gm, bm, lw) = (0.4, 8.0, 0.05);
    let gz = |p: f64| p.sin() * (gm + 0.5 * bm * p.tan().powi(2));
    let heels: Vec<f64> = (0..=70).map(f64::from).collect();
    let table: Vec<f64> = heels.iter().map(|h| gz(h.to_radians())).collect();
    let a = dead_ship::level2::capsize_angles_of(&heels, &table, lw, gm, None).unwrap();
    let phi_s = capsize_roll::numerics::bisect_root(|p| gz(p) - lw, 0.0, 0.5);
    assert!((a.phi_s - phi_s).abs() < 2e-5, "{} {phi_s}", a.phi_s);
    let end = 70f64.to_radians();
    assert!((a.phi_c_plus - end).abs() < 1e-12 && (a.phi_c_minus + end).abs() < 1e-12);
    let v_plus = simpson(|p| gz(p) - lw, phi_s, end, 20_000);
    let v_minus = -simpson(|p| gz(p) - lw, -end, phi_s, 20_000);
    assert!(
        (0.5 * gm * a.a_plus * a.a_plus / v_plus - 1.0).abs() < 2e-4,
        "{} {v_plus}",
        a.a_plus
    );
    assert!(
        (0.5 * gm * a.a_minus * a.a_minus / v_minus - 1.0).abs() < 2e-4,
        "{} {v_minus}",
        a.a_minus
    );
    // θf = 30° limits both sides; a lever above GZ_max of the range: none.
    let f = dead_ship::level2::capsize_angles_of(&heels, &table, lw, gm, Some(30.0)).unwrap();
    assert!((f.phi_c_plus - 30f64.to_radians()).abs() < 1e-12);
    assert!((f.phi_c_minus + 30f64.to_radians()).abs() < 1e-12);
    assert!(f.a_plus < a.a_plus && f.a_minus < a.a_minus);
    // A curve that turns down: GZ = GM·sin(2φ)/2 meets l_w again at
    // φ = (π − asin(2l_w/GM))/2, the unstable intercept.
    let heels2: Vec<f64> = (0..=90).map(f64::from).collect();
    let table2: Vec<f64> = heels2
        .iter()
        .map(|h| 0.5 * gm * (2.0 * h.to_radians()).sin())
        .collect();
    let b = dead_ship::level2::capsize_angles_of(&heels2, &table2, lw, gm, None).unwrap();
    let unstable = 0.5 * (PI - (2.0 * lw / gm).asin());
    assert!(
        (b.phi_c_plus - unstable).abs() < 1e-4,
        "{} {unstable}",
        b.phi_c_plus
    );
    assert!(
        dead_ship::level2::capsize_angles_of(&heels2, &table2, 0.5 * gm + 0.01, gm, None).is_none()
    );
}

#[test]
fn not_assessed_without_wind_or_roll_particulars() {
    // No [wind]: neither level.
    let text = barge(6.0, "").replace(
        "[wind]\nprofile = { kind = \"area\", area_m2 = 600.0, centroid_z_m = 7.0 }\n",
        "",
    );
    let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let m = levels(&ctx);
    for l in [&m.level1, &m.level2] {
        assert_eq!(l.verdict, Verdict::NotAssessed);
        assert!(
            l.reason.as_deref().unwrap().contains("[wind]"),
            "{:?}",
            l.reason
        );
        assert!(l.index.is_none());
    }
    // No [roll]: Level 1 still judged, Level 2 not.
    let text = barge(6.0, "").replace(crate::common::ROLL, "");
    let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let m = levels(&ctx);
    assert_ne!(m.level1.verdict, Verdict::NotAssessed);
    assert_eq!(m.level2.verdict, Verdict::NotAssessed);
    assert!(
        m.level2
            .reason
            .as_deref()
            .unwrap()
            .contains("roll particulars")
    );
    // No [weather]: Level 1 not assessed (k), Level 2 judged.
    let text = ship("").replace("[weather]\nbilge = { kind = \"round\" }\n", "");
    let file = ShipFile::parse(&text, Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let m = levels(&ctx);
    assert_eq!(m.level1.verdict, Verdict::NotAssessed);
    assert!(m.level1.reason.as_deref().unwrap().contains("[weather]"));
    assert_ne!(
        m.level2.verdict,
        Verdict::NotAssessed,
        "{:?}",
        m.level2.reason
    );
    assert_eq!(m.level2.level, Level::Two);
    // The box barge's C_B = 1 lies outside the simplified Ikeda method:
    // its damping is not positive, so Level 2 falls back on the file's ζ
    // and says so (see `ikeda_refused_falls_back_on_the_files_zeta`).
    let file = ShipFile::parse(&barge(6.0, ""), Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let m = levels(&ctx);
    assert_ne!(
        m.level2.verdict,
        Verdict::NotAssessed,
        "{:?}",
        m.level2.reason
    );
    assert!(
        m.level2
            .reason
            .as_deref()
            .unwrap()
            .contains("Ikeda refused"),
        "{:?}",
        m.level2.reason
    );
}

#[test]
fn ikeda_refused_falls_back_on_the_files_zeta() {
    // The box barge (C_B = 1: Ikeda's damping is not positive at the
    // amplitudes the iteration reaches) with the
    // file's ζ = 0.05: Level 2 is assessed with that ζ in every cell, says
    // so, and its sum is Σ W·C_S with each C_S computed here through the
    // roll spectrum at ζ = 0.05 (the wave slope and gust spectra of the
    // cell's Hs, Tz, wind and lever; Rice's exits over φ_EL±; T_exp = 1 h).
    let file = ShipFile::parse(&barge(6.0, ""), Path::new("b.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    let omega0 = 2.0 * PI / ctx.particulars.roll_period_s.unwrap();
    let l2 = levels(&ctx).level2;
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    let case = dead_ship::weather_case(&ctx).unwrap().unwrap();
    let note = l2.reason.as_deref().unwrap();
    assert!(
        note.contains("damping: the file's ζ = 0.05, because Ikeda refused: "),
        "{note}"
    );
    let cells = dead_ship::cells(&ctx, &case).unwrap().unwrap();
    let grid = Grid::of_ship(&ctx).unwrap();
    let gm = ctx.particulars.gm_m;
    let mut sum = 0.0;
    let mut judged = 0;
    for c in &cells {
        let Some(zeta) = c.zeta else {
            // The wind alone capsizes the ship: C_S = 1, no spectrum.
            assert_eq!(c.c_s, 1.0);
            sum += c.weight;
            continue;
        };
        assert_eq!(zeta, 0.05, "the file's ζ, not linearised");
        let mut s = grid.wave_slope_spectrum(c.hs_m, c.tz_s).unwrap();
        let gust = grid
            .gust_spectrum(c.wind_m_s, dead_ship::level2::KAPPA, c.lever_m, gm)
            .unwrap();
        for (a, b) in s.iter_mut().zip(&gust) {
            *a += b;
        }
        let m = roll_spectrum::response_moments(&grid, &s, omega0, 0.05);
        let (ps, pp, pm) = (
            c.phi_s_deg.unwrap().to_radians(),
            c.phi_el_plus_deg.unwrap().to_radians(),
            c.phi_el_minus_deg.unwrap().to_radians(),
        );
        let nu = ((-(pp - ps).powi(2) / (2.0 * m.m0)).exp()
            + (-(ps - pm).powi(2) / (2.0 * m.m0)).exp())
            / (2.0 * PI * (m.m0 / m.m2).sqrt());
        let cs = 1.0 - (-3600.0 * nu).exp();
        assert!(
            (cs - c.c_s).abs() <= 1e-12 + 1e-9 * cs,
            "Hs {} Tz {}: {cs} against {}",
            c.hs_m,
            c.tz_s,
            c.c_s
        );
        sum += c.weight * cs;
        judged += 1;
    }
    assert!(judged > 0);
    let c = l2.index.unwrap();
    assert!((c - sum).abs() <= 1e-12 + 1e-9 * sum, "{c} against {sum}");
    assert!(c > 0.0, "the sum must test something: {c}");
    // ζ and its source are among the worst cells' intermediates.
    let z = l2
        .intermediates
        .iter()
        .find(|i| i.symbol == "ζ[1]")
        .unwrap();
    assert!(z.note.contains("the ship file's"), "{}", z.note);
}

#[test]
fn trial_ship_full_load_both_levels() {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial");
    let file = ShipFile::read(&base.join("ship.toml")).unwrap();
    let t0 = std::time::Instant::now();
    let ctx = Context::new(&file, &base, Some("Full load departure")).unwrap();
    let t1 = std::time::Instant::now();
    let case = dead_ship::weather_case(&ctx).unwrap();
    let t2 = std::time::Instant::now();
    let l1 = dead_ship::level1(&ctx, &case).unwrap();
    let t3 = std::time::Instant::now();
    let l2 = dead_ship::level2::level2(&ctx, &case).unwrap();
    let t4 = std::time::Instant::now();
    eprintln!(
        "dead ship, trial ship: context {:.2} s, booklet's weather page {:.2} s, Level 1 {:.2} s, Level 2 {:.2} s",
        (t1 - t0).as_secs_f64(),
        (t2 - t1).as_secs_f64(),
        (t3 - t2).as_secs_f64(),
        (t4 - t3).as_secs_f64()
    );
    for l in [&l1, &l2] {
        eprintln!(
            "{:?} {:?} index {:?} standard {} margin {:?}",
            l.level, l.verdict, l.index, l.standard, l.margin
        );
        assert_ne!(l.verdict, Verdict::NotAssessed, "{:?}", l.reason);
        assert!(l.index.unwrap().is_finite());
        assert!(
            l.intermediates.iter().all(|i| i.value.is_finite()),
            "{:?}",
            l.intermediates
        );
    }
    // T ≈ 14 s: the tables agree, so Level 1 is the booklet's criterion.
    assert_eq!(value(&l1, "b/a"), value(&l1, "b/a (IS s)"));
    let c = l2.index.unwrap();
    assert!(c > 0.0 && c < 1.0, "{c}");
    assert_eq!(value(&l2, "cells"), ctx.scatter.cells.len() as f64);
}

#[test]
fn trial_ship_conditions_that_cannot_be_judged_are_not_assessed_with_reasons() {
    // A negative GM (the slack double bottom) has no roll period and no
    // weather criterion; the deck edge under water (heavy cargo aft) gives
    // C_B > 1, which the simplified Ikeda method refuses: each level that
    // needs it is not assessed, never an error.
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial");
    let file = ShipFile::read(&base.join("ship.toml")).unwrap();
    let ctx = Context::new(&file, &base, Some("Slack double bottom")).unwrap();
    assert!(ctx.particulars.gm_m < 0.0);
    let d = levels(&ctx);
    let a = capsize::sgisc::acceleration::assess(&ctx).unwrap();
    for l in [&d.level1, &d.level2, &a.level1, &a.level2] {
        assert_eq!(l.verdict, Verdict::NotAssessed);
        assert!(
            l.reason.as_deref().unwrap().contains("GM"),
            "{:?}",
            l.reason
        );
    }
    let ctx = Context::new(&file, &base, Some("Heavy cargo aft")).unwrap();
    let d = levels(&ctx);
    let a = capsize::sgisc::acceleration::assess(&ctx).unwrap();
    assert_eq!(d.level1.verdict, Verdict::Fail, "{:?}", d.level1.reason);
    assert!(d.level1.reason.as_deref().unwrap().contains("deck edge"));
    // Both Level 2s fall back on the file's ζ = 0.05 and say so.
    for l in [&d.level2, &a.level2] {
        assert_ne!(l.verdict, Verdict::NotAssessed, "{:?}", l.reason);
        assert!(
            l.reason
                .as_deref()
                .unwrap()
                .contains("the file's ζ = 0.05, because Ikeda refused"),
            "{:?}",
            l.reason
        );
    }
    assert_ne!(a.level1.verdict, Verdict::NotAssessed);
}
