//! Pure loss of stability, Levels 1 and 2, each against an independent
//! route: the box barge's Level 1 (a) in closed form; its Level 1 (b)
//! against a section integration of the box balanced in the sinusoidal
//! wave written here (and the closed form of the symmetric positions); the
//! Wigley hull's Level 1 (a) against Simpson integration of its analytic
//! half-breadths, converging with the mesh; the box's GZ on the crest
//! against the wall-sided formula in a wave; Level 2's CR1 and CR2 against
//! a brute-force heel scan; the trial ship timed; the not-assessed paths.

use capsize::ShipFile;
use capsize::sgisc::pure_loss::{
    self, S_W, gm_min_in_wave, gm_min_simplified, level2, wave_case_results,
};
use capsize::sgisc::wave_cases::wave_cases;
use capsize::sgisc::{Context, Level, LevelResult, Verdict};
use capsize_hydro::wave::{RegularWave, WaveOptions};
use capsize_hydro::{Axis, Orientation};
use rayon::prelude::*;
use std::path::Path;

const G: f64 = 9.80665;

fn file(text: &str) -> ShipFile {
    ShipFile::parse(text, Path::new("ship.toml")).unwrap()
}

fn value(l: &LevelResult, symbol: &str) -> f64 {
    l.intermediates
        .iter()
        .find(|i| i.symbol == symbol)
        .unwrap_or_else(|| panic!("no intermediate {symbol}"))
        .value
}

use crate::common::box_ship;

#[test]
fn box_level1_a_is_the_closed_form() {
    // L = 100, B = 20, D = 10, d = 8000/2000 = 4 m.
    let (l, b, d, kg) = (100.0, 20.0, 4.0, 6.0);
    // δd_L = min(d − 0.25·d_full, L·S_W/2) by hand: L·S_W/2 = 1.67 m;
    // d − 0.25·d_full = 2.5, 1.0 and 3.0 m (d_full = 6, 12, and d by default).
    for (extra, d_full, delta_by_hand) in [
        ("[sgisc]\ndraught_full_m = 6.0", 6.0, 1.67),
        ("[sgisc]\ndraught_full_m = 12.0", 12.0, 1.0),
        ("", d, 1.67),
    ] {
        let f = file(&box_ship("box:L=100,B=20,D=10", 8000.0, kg, extra));
        let ctx = Context::new(&f, Path::new("."), None).unwrap();
        let a = gm_min_simplified(&ctx).unwrap();
        let delta = f64::min(d - 0.25 * d_full, l * 0.0334 / 2.0);
        assert!((delta - delta_by_hand).abs() < 1e-12);
        let d_l = d - delta;
        assert!((a.draught_full_m - d_full).abs() < 1e-12, "{extra}");
        assert!(
            (a.delta_d_l_m - delta).abs() < 1e-9,
            "{extra}: {}",
            a.delta_d_l_m
        );
        assert!((a.d_l_m - d_l).abs() < 1e-9);
        // A box: V = L·B·d_L, KB = d_L/2, I_L = L·B³/12 at any draught.
        assert!((a.volume_m3 / (l * b * d_l) - 1.0).abs() < 1e-12);
        assert!((a.kb_m - d_l / 2.0).abs() < 1e-9);
        assert!((a.i_l_m4 / (l * b.powi(3) / 12.0) - 1.0).abs() < 1e-12);
        let gm = d_l / 2.0 + b * b / (12.0 * d_l) - kg;
        assert!((a.gm_min_m - gm).abs() < 1e-9, "{} vs {gm}", a.gm_min_m);
        // V_D = L·B·D, A_W = L·B: (V_D − ∇)/(A_W·(D − d)) = 1 for a box.
        assert!((a.volume_to_depth_m3 - l * b * 10.0).abs() < 1e-6);
        assert!((a.ratio - 1.0).abs() < 1e-9, "{}", a.ratio);
    }
}

/// The box L×B×D balanced in the sinusoid η = A·cos(k(X − x_c)) of a
/// following sea by a section integration independent of the library: in
/// ship axes (x, z) trimmed by θ (bow down), the earth coordinates are
/// X = x·cosθ + z·sinθ, Z = −x·sinθ + z·cosθ; at each station x the wet
/// height z*(x) solves Z(x, z) = c + η(X(x, z)) (Newton); the wet area
/// S = ∫z* dx and its centroid by Simpson's rule; (c, θ) by Newton on
/// B·S = V0 and X_B = X_G. GM = J/V + Z_B − Z_G with J = ℓ·B³/12 the
/// second moment of the wall-sided cap's horizontal projection of length ℓ.
/// Returns (GM, θ in deg).
fn box_in_wave(dims: (f64, f64, f64), v0: f64, kg: f64, a: f64, k: f64, x_c: f64) -> (f64, f64) {
    let (l, b, depth) = dims;
    let top = |x: f64, c: f64, th: f64| {
        let (s, co) = th.sin_cos();
        let mut z = (c + x * s) / co;
        for _ in 0..50 {
            let arg = k * (x * co + z * s - x_c);
            let f = -x * s + z * co - c - a * arg.cos();
            let df = co + a * k * s * arg.sin();
            let dz = f / df;
            z -= dz;
            if dz.abs() < 1e-14 {
                break;
            }
        }
        assert!(z > 0.0 && z < depth, "the wave leaves the walls: z* = {z}");
        z
    };
    let n = 4000;
    let state = |c: f64, th: f64| {
        let h = l / n as f64;
        let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
        for i in 0..=n {
            let x = -0.5 * l + h * i as f64;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let z = top(x, c, th);
            s0 += w * z;
            s1 += w * x * z;
            s2 += w * 0.5 * z * z;
        }
        let (s0, s1, s2) = (s0 * h / 3.0, s1 * h / 3.0, s2 * h / 3.0);
        let (xb, zb) = (s1 / s0, s2 / s0);
        let (s, co) = th.sin_cos();
        let x_of = |x: f64| x * co + top(x, c, th) * s;
        let ell = x_of(0.5 * l) - x_of(-0.5 * l);
        let (xb_e, zb_e) = (xb * co + zb * s, -xb * s + zb * co);
        let (xg_e, zg_e) = (kg * s, kg * co);
        let gm = ell * b * b / (12.0 * s0) + zb_e - zg_e;
        ([b * s0 - v0, xb_e - xg_e], gm)
    };
    let (mut c, mut th) = (v0 / (l * b), 0.0);
    for _ in 0..30 {
        let (r, _) = state(c, th);
        if r[0].abs() < 1e-9 * v0 && r[1].abs() < 1e-12 {
            break;
        }
        let e = 1e-7;
        let (rc, _) = state(c + e, th);
        let (rt, _) = state(c, th + e);
        let j = [
            [(rc[0] - r[0]) / e, (rt[0] - r[0]) / e],
            [(rc[1] - r[1]) / e, (rt[1] - r[1]) / e],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        c -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
        th -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det;
    }
    let (r, gm) = state(c, th);
    assert!(r[0].abs() < 1e-6 * v0 && r[1].abs() < 1e-9, "{r:?}");
    (gm, th.to_degrees())
}

#[test]
fn box_level1_b_matches_a_section_integration_in_the_wave() {
    let (l, b, depth, v0, kg) = (100.0, 20.0, 10.0, 8000.0, 6.0);
    // A box's mesh is exact at any resolution: a coarse one keeps Level 2 quick.
    let f = file(&box_ship("box:L=100,B=20,D=10,nx=10,ny=2,nz=2", v0, kg, ""));
    let ctx = Context::new(&f, Path::new("."), None).unwrap();
    let w = gm_min_in_wave(&ctx).unwrap();
    let (a, k) = (0.5 * l * S_W, std::f64::consts::TAU / l);
    assert!((w.wave_length_m - l).abs() < 1e-9 && (w.wave_height_m - 2.0 * a).abs() < 1e-12);
    assert_eq!(w.crests.len(), 10);
    let d = v0 / (l * b);
    let gm_calm = d / 2.0 + b * b / (12.0 * d) - kg;
    // Crest or trough amidships: no trim, no heave (λ = L), KB = d/2 + A²/(4d).
    let symmetric = gm_calm + a * a / (4.0 * d);
    let mut least = f64::INFINITY;
    for (j, g) in w.crests.iter().enumerate() {
        assert!((g.crest_m - l * j as f64 / 10.0).abs() < 1e-9);
        let (gm, trim) = box_in_wave((l, b, depth), v0, kg, a, k, g.crest_m);
        if j == 0 || j == 5 {
            assert!(
                (gm - symmetric).abs() < 1e-8,
                "brute force {gm} vs {symmetric}"
            );
            assert!(trim.abs() < 1e-9);
        }
        assert!(
            (g.gm_m - gm).abs() < 2e-5,
            "x_c = {}: {} vs {gm}",
            g.crest_m,
            g.gm_m
        );
        assert!(
            (g.trim_deg - trim).abs() < 1e-4,
            "x_c = {}: trim {} vs {trim}",
            g.crest_m,
            g.trim_deg
        );
        least = least.min(gm);
    }
    // The positions differ by much more than the tolerance, and the box's
    // GM is least off the symmetric positions (where the wave trims it).
    assert!(symmetric - least > 0.02, "{symmetric} {least}");
    assert!((w.gm_min_m - least).abs() < 2e-5);
    // The level: GM_min(b) decides against R_PL1 = 0.05 m.
    let m = pure_loss::assess(&ctx).unwrap();
    assert_eq!(m.level1.index, Some(w.gm_min_m));
    assert_eq!(m.level1.verdict, Verdict::Pass);
    assert!((value(&m.level1, "GM_min(b)") - w.gm_min_m).abs() < 1e-15);
    assert!(
        m.level1
            .unverified
            .iter()
            .any(|u| u.contains("R_PL1 = 0.05 m"))
    );
}

/// Composite Simpson on [a, b] with n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + h * i as f64);
    }
    s * h / 3.0
}

#[test]
fn wigley_level1_a_converges_to_the_section_integration() {
    // y = (B/2)(1 − ξ²)(1 − ζ²), ξ = 2x/L, ζ = (T − z)/T, wall-sided above T.
    let (l, b, t) = (100.0, 10.0, 6.25);
    let half = |x: f64, z: f64| {
        let xi = 2.0 * x / l;
        let zeta = if z < t { (t - z) / t } else { 0.0 };
        0.5 * b * (1.0 - xi * xi) * (1.0 - zeta * zeta)
    };
    // Sections: a(x, d) = ∫ 2y dz and its moment, by Simpson over z.
    let volume = |d: f64| {
        simpson(
            |x| simpson(|z| 2.0 * half(x, z), 0.0, d, 200),
            -l / 2.0,
            l / 2.0,
            200,
        )
    };
    let moment = |d: f64| {
        simpson(
            |x| simpson(|z| 2.0 * z * half(x, z), 0.0, d, 200),
            -l / 2.0,
            l / 2.0,
            200,
        )
    };
    let inertia = |d: f64| simpson(|x| 2.0 / 3.0 * half(x, d).powi(3), -l / 2.0, l / 2.0, 400);
    // d ≈ 4 m and d_full = 10 m: δd_L = d − 0.25·d_full < L·S_W/2, so
    // d_L = 2.5 m whatever the mesh's d, a node of every z grid below
    // (nz_below = 5, 10, 20): the waterline's half-breadths are exact at
    // the stations and the error is the mesh's, second order in its size.
    let v0 = volume(4.0);
    let kg = 3.0;
    let mut errors = vec![];
    for (nx, nz) in [(40, 5), (80, 10), (160, 20)] {
        let spec = format!("wigley:L=100,B=10,T=6.25,D=10,nx={nx},nz_below={nz},nz_above=4");
        let f = file(&box_ship(&spec, v0, kg, "[sgisc]\ndraught_full_m = 10.0"));
        let ctx = Context::new(&f, Path::new("."), None).unwrap();
        let a = gm_min_simplified(&ctx).unwrap();
        assert!(ctx.particulars.trim_deg.abs() < 1e-6);
        let d_l = a.d_l_m;
        assert!((d_l - 2.5).abs() < 1e-12, "{d_l}");
        let (v, kb, il) = (volume(d_l), moment(d_l) / volume(d_l), inertia(d_l));
        let gm = kb + il / v - kg;
        let err = [
            (a.volume_m3 - v).abs() / v,
            (a.kb_m - kb).abs(),
            (a.i_l_m4 - il).abs() / il,
            (a.gm_min_m - gm).abs(),
        ];
        eprintln!(
            "wigley nx={nx} nz={nz}: d_L = {d_l:.4}, GM_min = {:.6} vs {gm:.6}, errors {err:?}",
            a.gm_min_m
        );
        errors.push(err);
    }
    // Second order in the panel size: each halving divides the error by ~4.
    for q in 0..4 {
        assert!(errors[1][q] < errors[0][q] / 3.0, "{q}: {errors:?}");
        assert!(errors[2][q] < errors[1][q] / 3.0, "{q}: {errors:?}");
    }
    assert!(errors[2][3] < 2.5e-3, "{errors:?}");
}

/// The box of the Level 2 checks: L 100, B 20, D 6, d 4, a coarse mesh.
const BOX2: &str = "box:L=100,B=20,D=6,nx=20,ny=4,nz=6";

#[test]
fn box_gz_on_the_crest_is_the_wall_sided_formula_in_the_wave() {
    let (l, b, depth, d, kg) = (100.0, 20.0, 10.0, 4.0, 5.0);
    let f = file(&box_ship(
        "box:L=100,B=20,D=10,nx=20,ny=4,nz=10",
        l * b * d,
        kg,
        "",
    ));
    let ctx = Context::new(&f, Path::new("."), None).unwrap();
    let load = ctx.ship.hydro_loading().unwrap();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let mut checked = 0;
    for c in wave_cases().iter().step_by(3) {
        let (a, k) = (0.5 * c.height_m, std::f64::consts::TAU / c.length_m);
        // Crest amidships: symmetric, so no trim. Heeled by φ, the earth
        // elevation η(x) stands η/cosφ up the ship's z at the centreline, so
        // a section's centreline draught is t(x) = T0 + (A/cosφ)·cos(kx),
        // T0 from the volume (wall-sided sections keep the area B·t); each
        // section's wedges add B³tanφ/12 to the moment in y and B³tan²φ/24
        // in z whatever t, so GZ = sinφ·(KB0 + BM − KG + BM·tan²φ/2) with
        // KB0 = ∫t²dx/(2dL) and BM = B²/(12d).
        let s = (0.5 * k * l).sin();
        let bm = b * b / (12.0 * d);
        let heels: Vec<f64> = (0..=12).map(|i| i as f64).collect();
        let wave = RegularWave::new(c.length_m, c.height_m, 0.0).unwrap();
        let curve = ctx
            .hull()
            .gz_in_wave(&load, &heels, &o, &wave, 0.0, &WaveOptions::default())
            .unwrap();
        for (h, p) in heels.iter().zip(&curve.points) {
            let (sn, cs) = h.to_radians().sin_cos();
            let tn = sn / cs;
            let ae = a / cs;
            let t0 = d - 2.0 * ae * s / (k * l);
            let kb = (t0 * t0 * l
                + 4.0 * t0 * ae * s / k
                + ae * ae * (0.5 * l + (k * l).sin() / (2.0 * k)))
                / (2.0 * d * l);
            // Valid while no section's deck edge dips or bilge lifts.
            if t0 - ae - 0.5 * b * tn <= 0.0 || t0 + ae + 0.5 * b * tn >= depth {
                continue;
            }
            let gz = sn * (kb + bm - kg + 0.5 * bm * tn * tn);
            let got = p.gz_m.unwrap();
            assert!(
                (got - gz).abs() < 1e-6,
                "λ = {}, φ = {h}: {got} vs {gz}",
                c.length_m
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "{checked}");
}

/// φ_v and φ_s at one crest position by a brute-force scan of the library's
/// in-wave GZ at 0.25° steps, crossings by linear interpolation.
fn scan(ctx: &Context, lambda: f64, h: f64, x_c: f64, lever: f64) -> (Option<f64>, Option<f64>) {
    let load = ctx.ship.hydro_loading().unwrap();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let heels: Vec<f64> = (0..=160).map(|i| 0.25 * i as f64).collect();
    let wave = RegularWave::new(lambda, h, 0.0).unwrap();
    // The same surface as Level 2's, balanced by Newton (Level 2 steps by Krylov).
    let opts = WaveOptions {
        solver: capsize_hydro::free_trim::BalanceSolver::Newton,
        ..level2::wave_options()
    };
    let c = ctx
        .hull()
        .gz_in_wave(&load, &heels, &o, &wave, x_c, &opts)
        .unwrap();
    let g: Vec<f64> = c.points.iter().map(|p| p.gz_m.unwrap()).collect();
    assert!(c.points.iter().all(|p| p.balanced));
    let cross = |k: usize, y: f64| heels[k - 1] + 0.25 * (y - g[k - 1]) / (g[k] - g[k - 1]);
    let first_positive = g.iter().position(|&v| v > 0.0);
    let phi_v = match first_positive {
        None => Some(0.0),
        Some(p) => (p..g.len()).find(|&k| g[k] <= 0.0).map(|k| cross(k, 0.0)),
    };
    let phi_s = g
        .iter()
        .position(|&v| v >= lever)
        .map(|k| if k == 0 { 0.0 } else { cross(k, lever) });
    (phi_v, phi_s)
}

#[test]
fn box_level2_is_the_brute_force_sum_of_the_failing_weights() {
    // 45 kn on L = 100 m (Fn = 0.74, not a real ship's speed): a lever
    // R_PL3 large enough that C2 fails in some cases and passes in others.
    let (l, d, kg, v_kn) = (100.0, 4.0, 7.6, 45.0);
    let f = file(&box_ship(
        BOX2,
        l * 20.0 * d,
        kg,
        &format!("[sgisc]\nservice_speed_kn = {v_kn}"),
    ));
    let ctx = Context::new(&f, Path::new("."), None).unwrap();
    let cases = wave_cases();
    let got = wave_case_results(&ctx, &cases).unwrap().unwrap();
    let fr = v_kn * 1852.0 / 3600.0 / (G * l).sqrt();
    let (mut cr1, mut cr2) = (0.0, 0.0);
    let (mut n1, mut n2) = (0, 0);
    for (i, c) in cases.iter().enumerate() {
        let lever = 8.0 * c.height_m / c.length_m * d * fr * fr;
        let r = &got[i];
        assert!((r.lever_m.unwrap() - lever).abs() < 1e-12);
        let per: Vec<(Option<f64>, Option<f64>)> = (0..10)
            .into_par_iter()
            .map(|j| {
                scan(
                    &ctx,
                    c.length_m,
                    c.height_m,
                    c.length_m * j as f64 / 10.0,
                    lever,
                )
            })
            .collect();
        for (j, (v, s)) in per.iter().enumerate() {
            let m = &r.crests[j];
            match (v, m.phi_v_deg) {
                (Some(v), Some(w)) => {
                    assert!((v - w).abs() < 0.02, "case {i} crest {j}: φ_v {v} vs {w}")
                }
                (None, None) => {}
                other => panic!("case {i} crest {j}: φ_v {other:?}"),
            }
            match (s, m.phi_s_deg) {
                (Some(s), Some(w)) => {
                    assert!((s - w).abs() < 0.02, "case {i} crest {j}: φ_s {s} vs {w}")
                }
                (None, None) => {}
                other => panic!("case {i} crest {j}: φ_s {other:?}"),
            }
        }
        // The worst position per criterion.
        let phi_v = per.iter().filter_map(|p| p.0).fold(f64::INFINITY, f64::min);
        let phi_s = per
            .iter()
            .map(|p| p.1.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max);
        let (c1, c2) = (phi_v < 30.0, phi_s > 25.0);
        assert!(
            (phi_v - 30.0).abs() > 0.05 && (phi_s - 25.0).abs() > 0.05,
            "too close to call"
        );
        assert_eq!(r.c1, c1, "case {i}: φ_v = {phi_v}");
        assert_eq!(r.c2, Some(c2), "case {i}: φ_s = {phi_s}");
        if c1 {
            cr1 += c.weight;
            n1 += 1;
        }
        if c2 {
            cr2 += c.weight;
            n2 += 1;
        }
        eprintln!(
            "case {}: φ_v = {phi_v:.3}, φ_s = {phi_s:.3}, C1 = {c1}, C2 = {c2}",
            i + 1
        );
    }
    // A case that can fail: some cases fail and some pass.
    assert!(n1 > 0 && n1 < 16, "C1 fails in {n1} cases");
    assert!(n2 > 0 && n2 < 16, "C2 fails in {n2} cases");
    eprintln!("CR1 = {cr1} ({n1} cases), CR2 = {cr2} ({n2} cases)");
    let m = pure_loss::assess(&ctx).unwrap();
    let l2 = &m.level2;
    assert!((value(l2, "CR1") - cr1).abs() < 1e-15);
    assert!((value(l2, "CR2") - cr2).abs() < 1e-15);
    assert_eq!(l2.index, Some(cr1.max(cr2)));
    let want = if cr1.max(cr2) < 0.06 {
        Verdict::Pass
    } else {
        Verdict::Fail
    };
    assert_eq!(l2.verdict, want);
    // Fn > 0.24: the mode applies, no note.
    assert!(fr > 0.24 && l2.reason.is_none(), "{:?}", l2.reason);
}

#[test]
fn trial_ship_runs_both_levels() {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial");
    let f = ShipFile::read(&base.join("ship.toml")).unwrap();
    let ctx = Context::new(&f, &base, Some("Full load departure")).unwrap();
    let t = std::time::Instant::now();
    let m = pure_loss::assess(&ctx).unwrap();
    let s = t.elapsed().as_secs_f64();
    eprintln!(
        "trial ship, pure loss of stability: {s:.2} s on {} threads; Level 1 {} ({:?}), Level 2 {} ({:?}); {:?}",
        rayon::current_num_threads(),
        m.level1.verdict.word(),
        m.level1.index,
        m.level2.verdict.word(),
        m.level2.index,
        m.level2.reason,
    );
    for sym in [
        "GM_min(a)",
        "(V_D − ∇)/(A_W·(D − d))",
        "GM_min(b)",
        "x_c(GM_min)",
    ] {
        eprintln!("  {sym} = {}", value(&m.level1, sym));
    }
    for sym in ["CR1", "CR2", "φ_v,6", "φ_s,6", "R_PL3,6"] {
        eprintln!("  {sym} = {}", value(&m.level2, sym));
    }
    for l in [&m.level1, &m.level2] {
        assert_ne!(l.verdict, Verdict::NotAssessed, "{:?}", l.reason);
        assert!(!l.sources.is_empty() && !l.unverified.is_empty());
        assert!(l.intermediates.iter().all(|i| i.value.is_finite()));
    }
    // Both methods of Level 1 are reported.
    assert!(value(&m.level1, "GM_min(a)").is_finite() && value(&m.level1, "GM_min(b)").is_finite());
    // 15 kn on L = 118 m: Fn = 0.227 ≤ 0.24, the mode does not apply.
    let fr = value(&m.level1, "Fn");
    assert!((fr - 15.0 * 1852.0 / 3600.0 / (G * 118.0).sqrt()).abs() < 1e-12);
    assert!(
        m.level1
            .reason
            .as_deref()
            .unwrap()
            .contains("does not apply")
    );
    assert_eq!(m.level1.level, Level::One);
}

#[test]
fn not_assessed_paths_say_why() {
    // No service speed: applicability unknown, CR2 not computed.
    let f = file(&box_ship(BOX2, 8000.0, 5.0, ""));
    let ctx = Context::new(&f, Path::new("."), None).unwrap();
    let m = pure_loss::assess(&ctx).unwrap();
    assert!(
        m.level1
            .reason
            .as_deref()
            .unwrap()
            .contains("applicability not assessed")
    );
    let cr1 = value(&m.level2, "CR1");
    assert!(m.level2.intermediates.iter().all(|i| i.symbol != "CR2"));
    let why = m.level2.reason.as_deref().unwrap();
    assert!(why.contains("service_speed_kn"), "{why}");
    if cr1 < 0.06 {
        assert_eq!(m.level2.verdict, Verdict::NotAssessed);
    } else {
        assert_eq!(m.level2.verdict, Verdict::Fail);
    }
    // No d_full: the condition's d stands in.
    assert_eq!(value(&m.level1, "d_full"), value(&m.level1, "d"));

    // A user's scatter table whose first wave case breaks: Level 2 names it.
    let dir = std::env::temp_dir().join(format!("capsize-pure-loss-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("steep.csv"), "hs,3.5,8.5\n10.5,100,0\n2.5,0,100\n").unwrap();
    let text = box_ship(
        BOX2,
        8000.0,
        5.0,
        "[sgisc]\nservice_speed_kn = 20.0\nscatter = \"steep.csv\"",
    );
    let f = ShipFile::parse(&text, &dir.join("ship.toml")).unwrap();
    let ctx = Context::new(&f, &dir, None).unwrap();
    let m = pure_loss::assess(&ctx).unwrap();
    assert_eq!(m.level2.verdict, Verdict::NotAssessed);
    let why = m.level2.reason.as_deref().unwrap();
    assert!(
        why.contains("wave case 1") && why.contains("breaks"),
        "{why}"
    );
    assert!(m.level2.unverified.iter().any(|u| u.contains("steep.csv")));
    assert_ne!(m.level1.verdict, Verdict::NotAssessed);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn level2_is_the_same_whatever_the_number_of_threads() {
    let f = file(&box_ship(
        BOX2,
        8000.0,
        7.6,
        "[sgisc]\nservice_speed_kn = 45.0",
    ));
    let ctx = Context::new(&f, Path::new("."), None).unwrap();
    let cases = &wave_cases()[3..6];
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| wave_case_results(&ctx, cases).unwrap().unwrap())
    };
    let (one, two, three) = (run(1), run(2), run(3));
    assert_eq!(one, two);
    assert_eq!(one, three);
    assert_eq!(one.len(), 3);
}
