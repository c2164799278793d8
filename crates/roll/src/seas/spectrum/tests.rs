//! Tests of [`super`] (spectrum).

use super::*;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// ∫ f over (lo, hi) by the trapezoid rule on a log grid: the crude
/// independent route.
fn trapezoid_log(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let (a, b) = (lo.ln(), hi.ln());
    let h = (b - a) / n as f64;
    let g = |k: usize| {
        let w = (a + k as f64 * h).exp();
        f(w) * w
    };
    let mut s = 0.5 * (g(0) + g(n));
    for k in 1..n {
        s += g(k);
    }
    s * h
}

#[test]
fn m0_is_hs_squared_over_16() {
    let hs: f64 = 4.5;
    for s in [
        SeaSpectrum::bretschneider_tz(hs, 8.0).unwrap(),
        SeaSpectrum::bretschneider_t1(hs, 9.0).unwrap(),
        SeaSpectrum::pierson_moskowitz_hs(hs).unwrap(),
        SeaSpectrum::jonswap(hs, 10.0, 3.3).unwrap(),
        SeaSpectrum::jonswap(hs, 12.0, 1.0).unwrap(),
        SeaSpectrum::jonswap(hs, 7.0, 7.0).unwrap(),
    ] {
        let m = s.moments();
        assert!(rel(m.m0, hs * hs / 16.0) < 1e-12, "{:?}: {}", s.kind, m.m0);
        // The crude route over a wide band (the ω⁻⁵ tail beyond 200 rad/s
        // and below 0.05 rad/s hold < 1e-12 of m0).
        let crude = trapezoid_log(|w| s.density(w), 0.05, 200.0, 200_000);
        assert!(rel(crude, hs * hs / 16.0) < 1e-8, "{:?}: {crude}", s.kind);
    }
}

#[test]
fn bretschneider_periods_follow_the_closed_form() {
    let g34 = 1.225_416_702_465_177_6; // Γ(3/4), tabulated
    assert!(rel(gamma_3_4(), g34) < 1e-14);
    let s = SeaSpectrum::bretschneider_tz(3.0, 7.5).unwrap();
    let m = s.moments();
    assert!(rel(m.tz_s, 7.5) < 1e-12, "Tz {}", m.tz_s);
    assert!(rel(m.t1_s / m.tz_s, PI.powf(0.25) / g34) < 1e-12);
    assert!(rel(m.tp_s / m.tz_s, (1.25 * PI).powf(0.25)) < 1e-12);
    // T1/Tz ≈ 1.086 and Tp/Tz ≈ 1.408, the tabulated ratios.
    assert!((m.t1_s / m.tz_s - 1.086).abs() < 5e-4);
    assert!((m.tp_s / m.tz_s - 1.408).abs() < 5e-4);
    let s1 = SeaSpectrum::bretschneider_t1(3.0, 8.0).unwrap();
    let m1 = s1.moments();
    assert!(rel(m1.t1_s, 8.0) < 1e-12);
    // The ITTC 1978 rounded constants 173 and 691.
    if let Shape::TwoParameter { a, b } = s1.shape {
        assert!(rel(a * 8f64.powi(4) / 9.0, 173.0) < 2e-3);
        assert!(rel(b * 8f64.powi(4), 691.0) < 1e-3);
    }
    // The peak is where dS/dω = 0.
    let wp = s.peak_frequency();
    let d = (s.density(wp * (1.0 + 1e-6)) - s.density(wp * (1.0 - 1e-6))) / (2e-6 * wp);
    assert!(d.abs() < 1e-6 * s.density(wp) / wp);
}

#[test]
fn m4_matches_the_exponential_integral() {
    // m4 up to ω_c of A·ω⁻⁵·exp(−B ω⁻⁴) is (A/4)·E1(B/ω_c⁴).
    let s = SeaSpectrum::bretschneider_tz(2.0, 6.0).unwrap();
    let Shape::TwoParameter { a, b } = s.shape else {
        panic!()
    };
    let m = s.moments();
    let z = b / m.m4_cutoff_rad_s.powi(4);
    // E1(z) = −γ − ln z − Σ (−z)^k/(k·k!).
    let mut e1 = -0.577_215_664_901_532_9 - z.ln();
    let mut term = 1.0;
    for k in 1..40 {
        term *= -z / k as f64;
        e1 -= term / k as f64;
    }
    assert!(
        rel(m.m4, a / 4.0 * e1) < 1e-11,
        "{} vs {}",
        m.m4,
        a / 4.0 * e1
    );
}

#[test]
fn pierson_moskowitz_forms_agree() {
    let u: f64 = 15.0;
    let w = SeaSpectrum::pierson_moskowitz_wind(u).unwrap();
    let hs = 2.0 * (PM_ALPHA / PM_BETA).sqrt() * u * u / G;
    assert!(rel(w.moments().hs_m, hs) < 1e-12);
    let h = SeaSpectrum::pierson_moskowitz_hs(hs).unwrap();
    for k in 1..50 {
        let om = 0.1 * k as f64;
        assert!((w.density(om) - h.density(om)).abs() <= 1e-12 * w.density(om).max(1e-300));
    }
    // JONSWAP with γ = 1 is Pierson–Moskowitz of the same peak.
    let tp = TAU / w.peak_frequency();
    let j = SeaSpectrum::jonswap(hs, tp, 1.0).unwrap();
    for k in 1..50 {
        let om = 0.1 * k as f64;
        assert!(rel(j.density(om), w.density(om)) < 1e-11 || w.density(om) < 1e-200);
    }
}

#[test]
fn jonswap_normalisation_is_close_to_the_dnv_approximation() {
    // C/C_PM ≈ 1 − 0.287 ln γ (DNV-RP-C205 3.5.5.2), within its stated
    // few per cent, and the peak is at Tp.
    for gamma in [1.0f64, 2.0, 3.3, 5.0] {
        let j = SeaSpectrum::jonswap(3.0, 10.0, gamma).unwrap();
        let p = SeaSpectrum::jonswap(3.0, 10.0, 1.0).unwrap();
        let wp = TAU / 10.0;
        let ratio = j.density(0.5 * wp) / p.density(0.5 * wp);
        assert!(
            rel(ratio, 1.0 - 0.287 * gamma.ln()) < 0.03,
            "γ={gamma}: {ratio}"
        );
        let d = (j.density(wp * (1.0 + 1e-7)) - j.density(wp * (1.0 - 1e-7))) / 2e-7;
        assert!(d.abs() < 1e-4 * j.density(wp), "γ={gamma}: slope {d}");
        assert!(rel(j.moments().tp_s, 10.0) < 1e-14);
    }
}

#[test]
fn moments_converge_under_refinement() {
    let j = SeaSpectrum::jonswap(3.0, 9.0, 3.3).unwrap();
    let coarse = j.moments_with(0.2);
    let mid = j.moments_with(0.1);
    let fine = j.moments_with(PANEL_T);
    for (c, (m, f)) in [coarse.m0, coarse.m1, coarse.m2, coarse.m4].iter().zip(
        [mid.m0, mid.m1, mid.m2, mid.m4]
            .iter()
            .zip([fine.m0, fine.m1, fine.m2, fine.m4]),
    ) {
        let (ec, em) = ((c - f).abs(), (m - f).abs());
        assert!(
            em <= ec,
            "halving the panels did not help: {ec:e} -> {em:e}"
        );
        assert!(em < 1e-9 * f, "{em:e}");
    }
}

#[test]
fn tabulated_moments_are_exact_for_a_linear_table() {
    // S = ω on [1, 2]: m_n = (2^(n+2) − 1)/(n + 2).
    let t = SeaSpectrum::tabulated(vec![1.0, 1.5, 2.0], vec![1.0, 1.5, 2.0]).unwrap();
    let m = t.moments();
    for (n, v) in [(0, m.m0), (1, m.m1), (2, m.m2), (4, m.m4)] {
        let exact = (2f64.powi(n + 2) - 1.0) / (n + 2) as f64;
        assert!(rel(v, exact) < 1e-14, "m{n} {v} vs {exact}");
    }
    assert_eq!(m.tp_s, TAU / 2.0);
    assert_eq!(t.density(0.5), 0.0);
    assert_eq!(t.density(1.25), 1.25);
    // A table sampled from a JONSWAP reproduces its moments.
    let j = SeaSpectrum::jonswap(2.0, 8.0, 3.3).unwrap();
    // To 40 rad/s, beyond which the ω⁻⁵ tail holds 2e-7 of m0.
    let w: Vec<f64> = (1..=20_000).map(|k| 0.002 * k as f64).collect();
    let s: Vec<f64> = w.iter().map(|&x| j.density(x)).collect();
    let tj = SeaSpectrum::tabulated(w, s).unwrap();
    assert!(rel(tj.moments().m0, j.moments().m0) < 1e-6);
    // m2 over the table's range, the same band in t = ω_p/ω.
    let partial = j.moment_t(2, j.peak_frequency() / 40.0, PANEL_T);
    assert!(rel(tj.moments().m2, partial) < 1e-6);
}

#[test]
fn band_brackets_the_peak() {
    let s = SeaSpectrum::bretschneider_tz(3.0, 8.0).unwrap();
    let (lo, hi) = s.band(0.01).unwrap();
    let wp = s.peak_frequency();
    assert!(lo < wp && wp < hi);
    assert!(rel(s.density(lo), 0.01 * s.density(wp)) < 1e-9);
    assert!(rel(s.density(hi), 0.01 * s.density(wp)) < 1e-9);
    assert!(s.band(0.0).is_err() && s.band(1.0).is_err());
}

#[test]
fn a_table_read_from_json_is_checked() {
    let good: Table = serde_json::from_str(r#"{"x": [0.5, 1.0], "y": [0.0, 2.0]}"#).unwrap();
    assert_eq!(good.eval(0.75), 1.0);
    assert!(serde_json::from_str::<Table>(r#"{"x": [0.5, 1.0], "y": [0.0, -2.0]}"#).is_err());
    assert!(serde_json::from_str::<Table>(r#"{"x": [1.0, 0.5], "y": [0.0, 2.0]}"#).is_err());
}

#[test]
fn bad_inputs_are_errors() {
    assert!(SeaSpectrum::bretschneider_tz(0.0, 8.0).is_err());
    assert!(SeaSpectrum::bretschneider_tz(-1.0, 8.0).is_err());
    assert!(SeaSpectrum::bretschneider_tz(f64::NAN, 8.0).is_err());
    assert!(SeaSpectrum::bretschneider_tz(2.0, 0.0).is_err());
    assert!(SeaSpectrum::bretschneider_t1(2.0, -3.0).is_err());
    assert!(SeaSpectrum::pierson_moskowitz_hs(0.0).is_err());
    assert!(SeaSpectrum::pierson_moskowitz_wind(-5.0).is_err());
    assert!(SeaSpectrum::jonswap(2.0, 0.0, 3.3).is_err());
    assert!(SeaSpectrum::jonswap(2.0, 8.0, 0.9).is_err());
    assert!(SeaSpectrum::jonswap(2.0, 8.0, f64::NAN).is_err());
    assert!(SeaSpectrum::jonswap_with_sigma(2.0, 8.0, 3.3, 0.0, 0.09).is_err());
    assert!(SeaSpectrum::tabulated(vec![0.5, 1.0], vec![1.0, f64::NAN]).is_err());
    assert!(SeaSpectrum::tabulated(vec![0.5, 1.0], vec![1.0, -0.1]).is_err());
    assert!(SeaSpectrum::tabulated(vec![0.0, 1.0], vec![1.0, 1.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0, 1.0], vec![1.0, 1.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0, 0.5], vec![1.0, 1.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0], vec![1.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0, 2.0], vec![1.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0, 2.0], vec![0.0, 0.0]).is_err());
    assert!(SeaSpectrum::tabulated(vec![1.0, f64::INFINITY], vec![1.0, 1.0]).is_err());
}

#[test]
fn the_node_count_is_the_bisections_on_even_and_uneven_tables() {
    // Even (a grid's), nearly even (round-off in the nodes), and uneven
    // (nodes bunched at one end, where the spacing's guess is far off).
    let even: Vec<f64> = (0..200).map(|i| 0.1 + 0.01 * i as f64).collect();
    let bunched: Vec<f64> = (0..50).map(|i| 0.1 + (i as f64 / 49.0).powi(4)).collect();
    let two = vec![0.5, 2.0];
    for xs in [even, bunched, two] {
        let t = Table::new("test", xs.clone(), vec![1.0; xs.len()]).unwrap();
        let (a, b) = (xs[0], xs[xs.len() - 1]);
        let mut probes: Vec<f64> = (0..=4000)
            .map(|k| a + (b - a) * k as f64 / 4000.0)
            .collect();
        // The nodes themselves and their neighbours in the last bit.
        for &x in &xs {
            probes.extend([
                x,
                f64::from_bits(x.to_bits() - 1),
                f64::from_bits(x.to_bits() + 1),
            ]);
        }
        for x in probes.into_iter().filter(|x| *x >= a && *x <= b) {
            assert_eq!(t.nodes_below(x), xs.partition_point(|&xi| xi <= x), "{x}");
        }
    }
}
