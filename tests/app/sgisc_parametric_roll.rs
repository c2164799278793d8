//! Parametric roll of the second-generation criteria, each piece by an
//! independent route: R_PR by hand in its three branches; Level 1 on a box
//! barge (method (a) exactly 0, method (b) against the closed-form GM of a
//! wall-sided box in a wave) and on the Wigley hull (method (a) against a
//! quadrature of the analytic half-breadths, converging with the mesh);
//! the resonance speed V_PR against the encounter frequency; check 2's
//! simulation on a Mathieu-like surface against the first-order
//! harmonic-balance boundary of the damped Mathieu equation's first
//! tongue; and the not-assessed paths.

use capsize::ShipFile;
use capsize::roll::parametric::chart::RollParticulars;
use capsize::roll::parametric::varying::{encounter_for_wavelength, synthetic_surface};
use capsize::sgisc::parametric_roll::{self, RollTerms, level1, level2};
use capsize::sgisc::{Context, Level, Verdict};
use std::f64::consts::PI;
use std::path::Path;

const G: f64 = 9.80665;

fn ctx_of(text: &str) -> (ShipFile, std::path::PathBuf) {
    (
        ShipFile::parse(text, Path::new("ship.toml")).unwrap(),
        std::path::PathBuf::from("."),
    )
}

fn box_ship(kg: f64, extra: &str) -> String {
    box_ship_of("box:L=100,B=20,D=10", kg, extra)
}

fn box_ship_of(source: &str, kg: f64, extra: &str) -> String {
    crate::common::box_ship(source, 8000.0, kg, extra)
}

#[test]
fn r_pr_by_hand_in_its_three_branches() {
    // The trial ship's keels: A_k = 2·30·0.4 = 24 m², L = 118, B = 20:
    // 100·A_k/(L·B) = 2400/2360.
    let (a_k, l, b) = (24.0, 118.0, 20.0);
    let r = 2400.0 / 2360.0;
    let by_hand = [
        (0.97, 0.17 + 0.425 * r),
        (0.95, 0.17 + (10.625 * 0.95 - 9.775) * r),
        (0.93, 0.17),
    ];
    for (cm, want) in by_hand {
        let got = parametric_roll::r_pr(false, cm, a_k, l, b);
        assert!((got - want).abs() < 1e-12, "C_M {cm}: {got} vs {want}");
    }
    // The middle branch meets the first at C_M = 0.96.
    let below = parametric_roll::r_pr(false, 0.96 - 1e-12, a_k, l, b);
    let at = parametric_roll::r_pr(false, 0.96, a_k, l, b);
    assert!((below - at).abs() < 1e-9, "{below} {at}");
    // Sharp bilge, no keels, and the cap 100·A_k/(L·B) ≤ 4.
    assert_eq!(parametric_roll::r_pr(true, 0.99, a_k, l, b), 1.87);
    assert_eq!(parametric_roll::r_pr(false, 0.99, 0.0, l, b), 0.17);
    let capped = parametric_roll::r_pr(false, 0.99, 1e4, l, b);
    assert!((capped - (0.17 + 0.425 * 4.0)).abs() < 1e-12, "{capped}");
}

/// GM of a wall-sided box (L, B, draught d, KG) balanced in a wave of
/// length λ = L and height H with the crest at x_c: the waterplane's
/// inertia stays L·B³/12 (times cos τ of the trim τ), V stays L·B·d, and
/// KB = (1/(2Ld))·∫t² dx with the local draught t(x) = d + (H/2)cos(k(x −
/// x_c)) + τx. Pitch balance ∫x·t dx = 0 gives τ = −(3H/(πL))·sin(kx_c),
/// and ∫t² dx = L·(d² + H²/8 − 3H²sin²(kx_c)/(4π²)), so
/// GM = GM_calm + H²/(16d) − (3H²/(8π²d))·sin²(kx_c) to first order in
/// τ, and the trim's cos τ on BM takes off BM·τ²/2 besides.
fn box_gm_in_wave(l: f64, b: f64, d: f64, kg: f64, h: f64, crest: f64) -> f64 {
    let k = 2.0 * PI / l;
    let s2 = (k * crest).sin().powi(2);
    let bm = b * b / (12.0 * d);
    let tau = 3.0 * h / (PI * l) * (k * crest).sin();
    d / 2.0 + bm - kg + h * h / (16.0 * d)
        - 3.0 * h * h * s2 / (8.0 * PI * PI * d)
        - 0.5 * bm * tau * tau
}

#[test]
fn level1_on_a_box_barge_is_the_closed_form() {
    let (file, base) = ctx_of(&box_ship(6.0, ""));
    let ctx = Context::new(&file, &base, None).unwrap();
    let (l, b, d, kg) = (100.0f64, 20.0f64, 4.0f64, 6.0f64);
    // (a): wall-sided, I_T = L·B³/12 at every draught: ΔGM1 = 0, and
    // (V_D − V)/(A_W·(D − d)) = 1 exactly, so (a) applies.
    let a = level1::inertia_method(&ctx).unwrap();
    let it = l * b.powi(3) / 12.0;
    assert!((a.i_h_m4 / it - 1.0).abs() < 1e-12 && (a.i_l_m4 / it - 1.0).abs() < 1e-12);
    assert!(a.delta_gm1_m.abs() < 1e-9 * ctx.particulars.gm_m, "{a:?}");
    assert!(
        (a.applicability - 1.0).abs() < 1e-9 && a.applicable,
        "{a:?}"
    );
    // δd_H = min(D − d, L·S_W/2), δd_L = min(d − 0.25·d_full, L·S_W/2), d_full = d.
    assert!((a.delta_d_h_m - 0.835).abs() < 1e-9 && (a.delta_d_l_m - 0.835).abs() < 1e-9);
    // (b): GM in the wave λ = L, H = L·S_W at the 10 crest positions.
    let w = level1::wave_method(&ctx).unwrap();
    let h = l * parametric_roll::S_W;
    assert_eq!(w.crest_m.len(), 10);
    for (&x, &gm) in w.crest_m.iter().zip(&w.gm_m) {
        let want = box_gm_in_wave(l, b, d, kg, h, x);
        // No trim on the crest (x_c = 0) or in the trough (λ/2): exact.
        let tol = if x == 0.0 || (x - 50.0).abs() < 1e-9 {
            2e-5
        } else {
            2e-3
        };
        assert!((gm - want).abs() < tol, "x_c {x}: GM {gm} vs {want}");
    }
    // The variation the closed form predicts is 20× the tolerance.
    let amp = box_gm_in_wave(l, b, d, kg, h, 0.0) - box_gm_in_wave(l, b, d, kg, h, 25.0);
    assert!(amp > 0.02, "{amp}");
    let want = 0.5 * (box_gm_in_wave(l, b, d, kg, h, 0.0) - box_gm_in_wave(l, b, d, kg, h, 20.0));
    assert!(
        (w.delta_gm_m / want - 1.0).abs() < 0.1,
        "{} vs {want}",
        w.delta_gm_m
    );
    // Level 1 uses (a) here and passes: ΔGM1/GM = 0 ≤ R_PR = 0.17 (C_M = 1, no keels).
    let l1 = level1::assess(&ctx).unwrap();
    assert_eq!(l1.level.verdict, Verdict::Pass);
    assert!((l1.r_pr - 0.17).abs() < 1e-12);
    assert!(l1.level.index.unwrap().abs() < 1e-9);
    assert!(!l1.level.unverified.is_empty() && !l1.level.sources.is_empty());
}

/// The Wigley half-breadth b(x, z) = (B/2)(1 − ξ²)(1 − ζ²), ξ = 2x/L,
/// ζ = (T − z)/T below T, wall-sided above.
fn wigley_b(x: f64, z: f64, l: f64, b: f64, t: f64) -> f64 {
    let xi = 2.0 * x / l;
    let zeta = if z < t { (t - z) / t } else { 0.0 };
    0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta)
}

/// Composite Simpson of f over [a, c] on n (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, c: f64, n: usize) -> f64 {
    let h = (c - a) / n as f64;
    let mut s = f(a) + f(c);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn level1_method_a_on_the_wigley_hull_converges_to_the_section_integration() {
    let (l, b, t, depth) = (100.0f64, 10.0f64, 6.25f64, 10.0f64);
    let it = |z: f64| {
        simpson(
            |x| 2.0 / 3.0 * wigley_b(x, z, l, b, t).powi(3),
            -l / 2.0,
            l / 2.0,
            2000,
        )
    };
    let vol = |d: f64| {
        simpson(
            |z| simpson(|x| 2.0 * wigley_b(x, z, l, b, t), -l / 2.0, l / 2.0, 400),
            0.0,
            d,
            400,
        )
    };
    let v5 = vol(5.0);
    let mut errors = vec![];
    for (nx, nzb) in [(40, 8), (160, 32)] {
        let text = format!(
            r#"
name = "wigley"
[hull]
source = "wigley:L={l},B={b},T={t},D={depth},nx={nx},nz_below={nzb},nz_above=8"
[loading]
volume_m3 = {v5}
kg_m = 3.0
lcg_m = 0.0
"#
        );
        let (file, base) = ctx_of(&text);
        let ctx = Context::new(&file, &base, None).unwrap();
        let a = level1::inertia_method(&ctx).unwrap();
        let d = a.d_m;
        assert!((d - 5.0).abs() < 0.05, "d = {d}");
        let half = 0.5 * ctx.particulars.length_m * parametric_roll::S_W;
        assert!((ctx.particulars.length_m - l).abs() < 1e-6);
        let (dh, dl) = (d + (depth - d).min(half), d - (0.75 * d).min(half));
        assert!((a.delta_d_h_m - (dh - d)).abs() < 1e-12);
        assert!((a.delta_d_l_m - (d - dl)).abs() < 1e-12);
        let want = (it(dh) - it(dl)) / (2.0 * vol(d));
        let e = [
            (a.i_h_m4 / it(dh) - 1.0).abs(),
            (a.i_l_m4 / it(dl) - 1.0).abs(),
            (a.volume_m3 / vol(d) - 1.0).abs(),
            (a.delta_gm1_m / want - 1.0).abs(),
        ];
        // The hull narrows below T: more volume above d than a wall-sided
        // one, so (a) applies.
        assert!(a.applicable && a.applicability > 1.0, "{a:?}");
        assert!(want > 0.0);
        errors.push(e);
    }
    for (k, (&coarse, &fine)) in errors[0].iter().zip(&errors[1]).enumerate() {
        assert!(fine < 2e-3, "quantity {k}: fine error {fine}");
        assert!(fine < coarse / 3.0, "quantity {k}: {coarse} -> {fine}");
    }
}

#[test]
fn the_resonance_speed_meets_twice_the_roll_frequency() {
    // V_PR from the module against the engine's own encounter frequency:
    // at U = V_PR, |ω_e| = 2ω_φ, ω_φ = (2π/T_φ)·√(GM_w/GM), in head seas
    // when (2λ/T_φ)·√(GM_w/GM) exceeds the phase speed, else following.
    let (gm, gm_w) = (1.2f64, 1.1f64);
    for (lambda, t_phi) in [(120.0, 8.0), (120.0, 20.0), (60.0, 15.0), (250.0, 12.0)] {
        let v = parametric_roll::resonance_speed(lambda, t_phi, gm_w, gm);
        let a = 2.0 * lambda / t_phi * (gm_w / gm).sqrt();
        let c = (G * lambda / (2.0 * PI)).sqrt();
        let heading = if a > c { 180.0 } else { 0.0 };
        let e = encounter_for_wavelength(lambda, v, heading).unwrap();
        let w_phi = 2.0 * PI / t_phi * (gm_w / gm).sqrt();
        assert!(
            (e.omega_e.abs() - 2.0 * w_phi).abs() < 1e-9,
            "λ {lambda} T_φ {t_phi}: U {v}, ω_e {}, 2ω_φ {}",
            e.omega_e,
            2.0 * w_phi
        );
        // No smaller non-negative speed is resonant in either heading:
        // |ω_e| − 2ω_φ keeps its sign over [0, V_PR).
        for beta in [0.0, 180.0] {
            let f = |u: f64| {
                encounter_for_wavelength(lambda, u, beta)
                    .unwrap()
                    .omega_e
                    .abs()
                    - 2.0 * w_phi
            };
            let s0 = f(0.0).signum();
            for k in 1..200 {
                assert_eq!(f(v * k as f64 / 200.0).signum(), s0, "β {beta}, k {k}");
            }
        }
    }
    // C_i: either route clears a case.
    assert_eq!(level2::c_i(1.0, 0.05, 0.17, Some(3.0), Some(5.0)), 0.0);
    assert_eq!(level2::c_i(1.0, 0.5, 0.17, Some(6.0), Some(5.0)), 0.0);
    assert_eq!(level2::c_i(1.0, 0.5, 0.17, Some(3.0), Some(5.0)), 1.0);
    assert_eq!(level2::c_i(1.0, 0.5, 0.17, Some(6.0), None), 1.0);
    assert_eq!(level2::c_i(-0.1, 0.01, 0.17, None, Some(5.0)), 1.0);
}

/// The first tongue of ẍ + 2ζẋ + (1 + a·cos Ω_e τ)·x = 0 by first-order
/// harmonic balance: x = A cos(Ω_e τ/2) + B sin(Ω_e τ/2) has a non-zero
/// solution when (1 − w²)² + (2ζw)² = (a/2)², w = Ω_e/2; unstable when
/// a/2 exceeds the left side's root.
fn inside_first_tongue(a: f64, zeta: f64, omega_e: f64) -> (bool, f64) {
    let w = omega_e / 2.0;
    let edge = ((1.0 - w * w).powi(2) + (2.0 * zeta * w).powi(2)).sqrt();
    (a / 2.0 > edge, a / 2.0 / edge)
}

#[test]
fn check2_simulation_follows_the_damped_mathieu_tongue() {
    // A Mathieu-like ship: GZ = (GM0 + ΔGM·cos θ)·sin φ·(1 − (φ/φ_v)²),
    // nearly linear at a few degrees (φ_v = 170°); W·GM0/I = 1 so ω0 = 1
    // rad/s and Ω_e = ω_e; ζ = 0.05; λ = 100 m, head seas, the speed
    // chosen for each Ω_e.
    let (zeta, lambda) = (0.05, 100.0);
    let terms = RollTerms {
        particulars: RollParticulars {
            weight_n: 1e6,
            inertia_kgm2: 1e6,
            damping_nms: 2.0 * zeta * 1e6,
        },
        b2: 0.0,
        cubic_dropped: false,
    };
    let omega = (2.0 * PI * G / lambda).sqrt();
    let k = 2.0 * PI / lambda;
    let mut seen = (0, 0);
    for (a, om_e) in [
        (0.4, 2.0),
        (0.4, 1.9),
        (0.4, 2.1),
        (0.4, 1.6),
        (0.4, 2.45),
        (0.3, 2.0),
        (0.15, 2.0),
    ] {
        let (inside, margin) = inside_first_tongue(a, zeta, om_e);
        assert!(
            !(0.85..1.15).contains(&margin),
            "too close to the edge: {margin}"
        );
        let s = synthetic_surface(1.0, a, 170.0, lambda, 2.0, 16).unwrap();
        let u = (om_e - omega) / k;
        let r = parametric_roll::case_roll(&terms, &s, u, 180.0, 5.0, 200, 20)
            .unwrap()
            .unwrap();
        assert!((r.omega_e_ratio - om_e).abs() < 1e-6, "{r:?}");
        if inside {
            seen.0 += 1;
            assert!(
                r.capsized || r.amplitude_deg > 10.0,
                "a {a}, Ω_e {om_e}: {r:?}"
            );
            assert!(r.upright_unstable, "{r:?}");
        } else {
            seen.1 += 1;
            assert!(
                !r.capsized && r.amplitude_deg < 1.0,
                "a {a}, Ω_e {om_e}: {r:?}"
            );
            assert!(!r.upright_unstable, "{r:?}");
        }
    }
    assert!(seen.0 >= 3 && seen.1 >= 3, "{seen:?}");
}

#[test]
fn not_assessed_paths_say_what_is_missing() {
    // A box barge of small GM: in the wave cases its GM varies by far more
    // than R_PR·GM, so check 1 fails on the GM route; without T_φ or V_S
    // the speed route cannot clear a case.
    let (file, base) = ctx_of(&box_ship(10.28, ""));
    let ctx = Context::new(&file, &base, None).unwrap();
    assert!(ctx.particulars.gm_m > 0.0 && ctx.particulars.gm_m < 0.1);
    let m = parametric_roll::assess(&ctx).unwrap();
    assert_eq!(m.level1.level, Level::One);
    // Level 1 runs: (a) gives 0 on the wall-sided box.
    assert_eq!(m.level1.verdict, Verdict::Pass);
    let l2 = &m.level2;
    assert_eq!(l2.verdict, Verdict::NotAssessed);
    let reason = l2.reason.as_deref().unwrap();
    assert!(
        reason.contains("check 1 fails") && reason.contains("service speed"),
        "{reason}"
    );
    assert!(reason.contains("GM route"), "{reason}");
    let c1 = l2.intermediates.iter().find(|i| i.symbol == "C1").unwrap();
    assert!(c1.value > level2::R_PR1, "{c1:?}");
    assert!(
        m.direct.is_none(),
        "no roll particulars: no direct assessment"
    );

    // With the service speed but no roll particulars: check 1 still runs,
    // check 2 is not assessed for want of them.
    let (file, base) = ctx_of(&box_ship(10.28, "[sgisc]\nservice_speed_kn = 12.0"));
    let ctx = Context::new(&file, &base, None).unwrap();
    let l2 = level2::assess(&ctx).unwrap();
    assert_eq!(l2.verdict, Verdict::NotAssessed);
    let reason = l2.reason.as_deref().unwrap();
    assert!(reason.contains("roll particulars"), "{reason}");
    assert!(l2.intermediates.iter().any(|i| i.symbol == "C1"));
    assert!(l2.intermediates.iter().any(|i| i.symbol == "GM_8"));

    // GM ≤ 0: Level 1 fails with the reason.
    let (file, base) = ctx_of(&box_ship(10.4, ""));
    let ctx = Context::new(&file, &base, None).unwrap();
    assert!(ctx.particulars.gm_m < 0.0);
    let l1 = level1::assess(&ctx).unwrap();
    assert_eq!(l1.level.verdict, Verdict::Fail);
    assert!(l1.level.reason.as_deref().unwrap().contains("≤ 0"));
    assert!(l1.level.index.is_none());
    let l2 = level2::assess(&ctx).unwrap();
    assert_eq!(l2.verdict, Verdict::NotAssessed);
    assert!(
        l2.reason.as_deref().unwrap().contains("≤ 0"),
        "{:?}",
        l2.reason
    );
}

#[test]
fn check2_end_to_end_sums_by_hand_and_is_the_same_on_any_thread_count() {
    // A box of small GM that fails check 1, with roll particulars, a
    // service speed and a three-cell scatter table.
    let dir = std::env::temp_dir().join(format!("capsize-paramroll-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("three_cells.csv");
    std::fs::write(&csv, "hs,7.5,9.5\n2.5,10,0\n4.5,5,5\n").unwrap();
    let extra = format!(
        "[roll]\ninertia = {{ kind = \"gyradius\", kxx_m = 4.0, added_fraction = 0.15 }}\n\
         damping = {{ kind = \"zeta\", zeta = 0.05 }}\n\
         [sgisc]\nservice_speed_kn = 10.0\nscatter = \"{}\"\n",
        csv.display()
    );
    // A coarse mesh: the box is wall-sided, its panels need not be small.
    let (file, base) = ctx_of(&box_ship_of(
        "box:L=100,B=20,D=20,nx=20,ny=6,nz=8",
        10.28,
        &extra,
    ));
    let ctx = Context::new(&file, &base, None).unwrap();
    assert_eq!(ctx.scatter.cells.len(), 3);
    let m = parametric_roll::assess(&ctx).unwrap();
    let l2 = &m.level2;
    let c1 = l2
        .intermediates
        .iter()
        .find(|i| i.symbol == "C1")
        .unwrap()
        .value;
    assert!(c1 > level2::R_PR1, "check 1 must fail here: C1 = {c1}");
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    assert_eq!(l2.index_name, "C2");
    assert!(l2.reason.as_deref().unwrap().contains("check 2 decides"));
    // C2 by hand: the mean over the 7 runs of the runs' C2(U, β), each
    // Σ p_j·C_j, C_j = 1 where that sea state's roll exceeds 25°.
    let runs: Vec<f64> = l2
        .intermediates
        .iter()
        .filter(|i| i.symbol.starts_with("C2(U="))
        .map(|i| i.value)
        .collect();
    assert_eq!(runs.len(), 7);
    let ps: Vec<f64> = ctx.scatter.cells.iter().map(|c| c.p).collect();
    for &c in &runs {
        // Each run's C2 is a sum of a subset of the cells' probabilities.
        let subset = (0..8u32).any(|mask| {
            let s: f64 = (0..3).filter(|j| mask >> j & 1 == 1).map(|j| ps[j]).sum();
            (s - c).abs() < 1e-12
        });
        assert!(subset, "{c} is no subset sum of {ps:?}");
    }
    let c2 = runs.iter().sum::<f64>() / 7.0;
    assert!((l2.index.unwrap() - c2).abs() < 1e-12);
    assert_eq!(l2.verdict == Verdict::Pass, c2 <= level2::R_PR2);
    // The direct assessment is there and compares both levels.
    let d = m.direct.as_ref().unwrap();
    assert!(
        d.comparison.iter().any(|c| c.starts_with("Level 1")),
        "{d:?}"
    );
    assert!(
        d.comparison.iter().any(|c| c.starts_with("Level 2")),
        "{d:?}"
    );
    // Check 2 alone on 1 and on 2 threads: the same bits.
    let waves = level2::check2_waves(&ctx).unwrap();
    let phi_v = level2::calm_phi_v(&waves.surfaces).unwrap();
    let terms = RollTerms::of(&ctx, phi_v).unwrap().unwrap();
    let v_s = ctx.particulars.service_speed_m_s.unwrap();
    let on = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| level2::check2(&ctx, &terms, &waves, v_s).unwrap())
    };
    let (a, b) = (on(1), on(2));
    println!(
        "C1 = {c1}, C2 = {c2}, runs {runs:?}, direct φ_max = {}",
        d.index
    );
    assert_eq!(a.c2.to_bits(), b.c2.to_bits());
    assert!((a.c2 - c2).abs() < 1e-12);
    for (x, y) in a.runs.iter().zip(&b.runs) {
        assert_eq!(x.max_roll_deg.to_bits(), y.max_roll_deg.to_bits());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check2_counts_the_sea_states_inside_the_mathieu_tongue() {
    // Check 2's sum on hand-made waves: synthetic surfaces whose GM varies
    // as 1 + a·cos θ with a = 0.1·H (exactly quadratic in H, so the
    // interpolation is exact), ω0 = 1 rad/s, ζ = 0.05, λ = 100 m. The
    // three cells of the table have h_eff = 0.5, 6, 0.5 m (a = 0.05, 0.6,
    // 0.05). V_S is set so that head seas at V_S meet Ω_e = 2: by the
    // harmonic-balance boundary, a = 0.6 is inside the first tongue at
    // Ω_e = 2 (K = 1) and 1.837 (K = 0.866), outside at 1.393 (K = 0.5);
    // zero speed (Ω_e = 0.785) and following seas (|Ω_e| < 0.43) are far
    // below it. So C2 = (2/7)·p of the middle cell, and a = 0.05 is
    // outside everywhere.
    let dir = std::env::temp_dir().join(format!("capsize-paramroll-m-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("three_cells.csv");
    std::fs::write(&csv, "hs,7.5,9.5\n2.5,10,0\n4.5,5,5\n").unwrap();
    let extra = format!("[sgisc]\nscatter = \"{}\"\n", csv.display());
    let (file, base) = ctx_of(&box_ship_of(
        "box:L=100,B=20,D=10,nx=10,ny=4,nz=4",
        6.0,
        &extra,
    ));
    let ctx = Context::new(&file, &base, None).unwrap();
    let cells = &ctx.scatter.cells;
    assert_eq!(cells.len(), 3);
    let (zeta, lambda) = (0.05, 100.0);
    let terms = RollTerms {
        particulars: RollParticulars {
            weight_n: 1e6,
            inertia_kgm2: 1e6,
            damping_nms: 2.0 * zeta * 1e6,
        },
        b2: 0.0,
        cubic_dropped: false,
    };
    let surf = |a: f64| synthetic_surface(1.0, a, 170.0, lambda, 2.0, 16).unwrap();
    let waves = level2::Check2Waves {
        wavelength_m: lambda,
        h_eff_m: vec![0.5, 6.0, 0.5],
        clipped: 0,
        h_half_m: 3.0,
        surfaces: [surf(0.0), surf(0.3), surf(0.6)],
        closed: false,
    };
    let omega = (2.0 * PI * G / lambda).sqrt();
    let k = 2.0 * PI / lambda;
    let v_s = (2.0 - omega) / k;
    // The HB classification of every run for a = 0.6 and 0.05.
    let runs = level2::check2_runs(v_s);
    let mut want_c2 = 0.0;
    for &(u, beta) in &runs {
        let om_e = (encounter_for_wavelength(lambda, u, beta).unwrap().omega_e).abs();
        for (cell, &h) in cells.iter().zip(&waves.h_eff_m) {
            let (inside, margin) = inside_first_tongue(0.1 * h, zeta, om_e);
            assert!(
                !(0.8..1.25).contains(&margin),
                "U {u} β {beta}: margin {margin}"
            );
            if inside {
                want_c2 += cell.p / runs.len() as f64;
            }
        }
    }
    assert!(
        (want_c2 - 2.0 / 7.0 * cells[1].p).abs() < 1e-12,
        "{want_c2}"
    );
    let c2 = level2::check2(&ctx, &terms, &waves, v_s).unwrap();
    assert!(
        (c2.c2 - want_c2).abs() < 1e-12,
        "{} vs {want_c2}: {:?}",
        c2.c2,
        c2.runs
    );
    // The two resonant runs roll past 25°; the others stay near upright.
    for r in &c2.runs {
        let om_e = encounter_for_wavelength(lambda, r.speed_m_s, r.heading_deg)
            .unwrap()
            .omega_e
            .abs();
        if r.heading_deg == 180.0 && om_e > 1.8 {
            assert!(r.max_roll_deg > 25.0, "{r:?}");
        } else {
            assert!(r.max_roll_deg < 5.0, "{r:?}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
