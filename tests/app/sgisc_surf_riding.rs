//! Surf-riding/broaching, Levels 1 and 2: Level 1's boundaries by hand,
//! the surge Froude–Krylov force of a box against its closed form, the
//! Melnikov threshold against brute-force simulation of the surge
//! equation, the Longuet-Higgins distribution's normalisation, Level 2 on
//! cases whose C2 are all known (C = 0, C = Σ weights against an
//! independent integral of the distribution), the trial ship, and bad
//! inputs reported as errors or not assessed.

use capsize::ShipFile;
use capsize::sgisc::surf_riding::surge::{Resistance, Sections, Surge, Thrust};
use capsize::sgisc::surf_riding::{self, waves};
use capsize::sgisc::{Context, Level, Propeller, Verdict};
use std::f64::consts::PI;
use std::path::Path;
use std::time::Instant;

const G: f64 = 9.80665;
const KNOT: f64 = 1852.0 / 3600.0;

const DRIVE: &str = "resistance = [[0.0, 0.0], [4.0, 60.0], [8.0, 280.0], [12.0, 700.0]]\n\
propeller = { diameter_m = 4.0, kt = [0.45, -0.35, -0.05], thrust_deduction = 0.2, wake_fraction = 0.25 }\n";

fn ctx_of(file: &ShipFile) -> Context<'_> {
    Context::new(file, Path::new("."), None).unwrap()
}

fn box_with(sgisc: &str) -> ShipFile {
    ShipFile::parse(
        &crate::common::barge(6.0, &format!("[sgisc]\n{sgisc}")),
        Path::new("box.toml"),
    )
    .unwrap()
}

#[test]
fn level1_boundaries_by_hand() {
    // Fn = V/√(gL) just below and just above 0.3 at L = 100 m.
    let v03_kn = 0.3 * (G * 100.0).sqrt() / KNOT;
    for (factor, want) in [(1.0 - 1e-6, Verdict::Pass), (1.0 + 1e-6, Verdict::Fail)] {
        let f = box_with(&format!(
            "service_speed_kn = {}\nlength_m = 100.0",
            v03_kn * factor
        ));
        let r = surf_riding::level1(&ctx_of(&f).particulars);
        assert_eq!(r.verdict, want, "factor {factor}: {r:?}");
        assert_eq!(r.index_name, "Fn");
        assert!((r.index.unwrap() - 0.3 * factor).abs() < 1e-12);
    }
    // L just below and at 200 m with Fn = 0.5 (vulnerable by speed).
    for (l, want) in [
        (199.999, Verdict::Fail),
        (200.0, Verdict::Pass),
        (250.0, Verdict::Pass),
    ] {
        let v_kn = 0.5 * (G * l).sqrt() / KNOT;
        let f = box_with(&format!("service_speed_kn = {v_kn}\nlength_m = {l}"));
        let r = surf_riding::level1(&ctx_of(&f).particulars);
        assert_eq!(r.verdict, want, "L = {l}: {r:?}");
        assert!(r.reason.is_some() && !r.sources.is_empty() && !r.unverified.is_empty());
    }
    // No speed: not assessed below 200 m, passed from 200 m on.
    let f = box_with("length_m = 150.0");
    let r = surf_riding::level1(&ctx_of(&f).particulars);
    assert_eq!(r.verdict, Verdict::NotAssessed);
    assert!(r.reason.as_ref().unwrap().contains("service speed"));
    let f = box_with("length_m = 210.0");
    assert_eq!(
        surf_riding::level1(&ctx_of(&f).particulars).verdict,
        Verdict::Pass
    );
}

#[test]
fn box_surge_force_is_the_closed_form() {
    let file = box_with("");
    let ctx = ctx_of(&file);
    let (l, b, t) = (100.0, 20.0, 4.0);
    let plane = capsize_hydro::Waterplane::new(capsize_hydro::math::Vec3::z(), t).unwrap();
    let s = Sections::of(ctx.hull(), &plane, 201).unwrap();
    assert!(s.area_m2.iter().all(|&a| (a - b * t).abs() < 1e-9));
    assert!(s.draught_m.iter().all(|&d| (d - t).abs() < 1e-9));
    let rho = 1.025;
    let h = 3.0;
    for r in [1.25, 1.5, 2.0, 3.0] {
        let k = 2.0 * PI / (r * l);
        let f = s.surge_amplitude(rho, k, h);
        // ∫_{-L/2}^{L/2} e^{ik x} dx = (2/k)·sin(kL/2): the sectional form.
        let sectional = rho * 1e3 * G * k * h / 2.0 * b * t * (-k * t / 2.0).exp() * 2.0 / k
            * (k * l / 2.0).sin().abs();
        assert!(
            (f - sectional).abs() < 1e-7 * sectional,
            "λ/L {r}: {f} vs {sectional}"
        );
        // The exact volume integral ∫_{-T}^0 e^{kz} dz = (1 − e^{−kT})/k,
        // which the sectional form approximates by T·e^{−kT/2}.
        let exact = rho * 1e3 * G * k * h / 2.0 * b * (1.0 - (-k * t).exp()) / k * 2.0 / k
            * (k * l / 2.0).sin().abs();
        let factor = (k * t / 2.0) / (k * t / 2.0).sinh();
        assert!(
            (f / exact - factor).abs() < 1e-7,
            "λ/L {r}: {} vs {factor}",
            f / exact
        );
        assert!(factor > 0.99);
    }
    // λ = L: the box's surge force vanishes (a whole wave along it).
    let k = 2.0 * PI / l;
    assert!(s.surge_amplitude(rho, k, h) < 1e-6 * rho * 1e3 * G * h * b * t);
}

/// A surge model with linear resistance R = r1·u and linear K_T, so that
/// F(u; n) = T_e − R is linear in u.
fn linear_surge(mass_kg: f64) -> Surge {
    let r1_kn = 50.0;
    let res = Resistance::from_table_kn(&[[0.0, 0.0], [100.0, 100.0 * r1_kn]]).unwrap();
    let prop = Propeller {
        diameter_m: 4.0,
        kt: vec![0.4, -0.3],
        thrust_deduction: 0.2,
        wake_fraction: 0.2,
    };
    Surge::new(mass_kg, res, Thrust::new(&prop, 1.025).unwrap()).unwrap()
}

/// Whether the ship released at the saddle behind a crest, just slower
/// than the wave, is captured (turns back before the next saddle): RK4 on
/// M·v̇ = F(c_w + v; n) − f·sin kξ, ξ̇ = v.
fn captured(s: &Surge, c_w: f64, k: f64, f: f64, n: f64) -> bool {
    let f0 = s.net_force(c_w, n);
    if f0 >= f {
        return true; // no equilibrium: the ship outruns the wave (not the case here)
    }
    if f0 <= -f {
        return false;
    }
    let xi_s = (PI - (f0 / f).asin()) / k;
    let m = s.mass_kg;
    let rhs = |xi: f64, v: f64| (v, (s.net_force(c_w + v, n) - f * (k * xi).sin()) / m);
    let omega = (f * k / m).sqrt();
    let dt = 2.0 * PI / omega / 4000.0;
    let (mut xi, mut v) = (xi_s, -1e-7 * c_w);
    for _ in 0..4_000_000 {
        let (a1, b1) = rhs(xi, v);
        let (a2, b2) = rhs(xi + 0.5 * dt * a1, v + 0.5 * dt * b1);
        let (a3, b3) = rhs(xi + 0.5 * dt * a2, v + 0.5 * dt * b2);
        let (a4, b4) = rhs(xi + dt * a3, v + dt * b3);
        xi += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        v += dt / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
        if v > 0.0 {
            return true;
        }
        if xi < xi_s - 2.0 * PI / k {
            return false;
        }
    }
    panic!("neither captured nor escaped");
}

#[test]
fn melnikov_threshold_against_brute_force() {
    let lambda = 150.0;
    let k = 2.0 * PI / lambda;
    let c_w = (G / k).sqrt();
    for (mass, f) in [(1e7, 2e6), (1e7, 6e5), (3e7, 4e6)] {
        let s = linear_surge(mass);
        let th = s.threshold(c_w, k, f).unwrap();
        // Linear F: ⟨F⟩ = F0 + F1·⟨v⟩ with ⟨v⟩ = −(2/π)·V, V = 2√(f/(Mk)).
        let v = 2.0 * (f / (mass * k)).sqrt();
        assert!((th.orbit_amplitude - v).abs() < 1e-12 * v);
        let f0 = s.net_force(c_w, th.n_cr);
        let f1 = (s.net_force(c_w + 1.0, th.n_cr) - s.net_force(c_w - 1.0, th.n_cr)) / 2.0;
        let closed = f0 - f1 * 2.0 / PI * v;
        assert!(closed.abs() < 1e-6 * f, "⟨F⟩ closed form {closed}");
        // u_cr balances thrust and resistance, below the celerity.
        assert!(s.net_force(th.u_cr, th.n_cr).abs() < 1e-6 * f);
        assert!(th.u_cr < c_w);
        // Brute force: bisection on n of capture.
        let (mut lo, mut hi) = (0.7 * th.n_cr, 1.3 * th.n_cr);
        assert!(!captured(&s, c_w, k, f, lo) && captured(&s, c_w, k, f, hi));
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if captured(&s, c_w, k, f, mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let n_bf = 0.5 * (lo + hi);
        // The damping ratio δ = |F1|/(M·√(fk/M)) sets Melnikov's accuracy.
        let delta = f1.abs() / (mass * (f * k / mass).sqrt());
        let rel = (th.n_cr - n_bf) / n_bf;
        let u_bf = s.calm_water_speed(n_bf).unwrap();
        println!(
            "M = {mass:e} kg, f = {f:e} N: δ = {delta:.3}, n_cr Melnikov {:.5} vs brute force {n_bf:.5} rev/s \
             ({:+.3e}); u_cr {:.4} vs {u_bf:.4} m/s",
            th.n_cr, rel, th.u_cr
        );
        assert!(rel.abs() < 3e-3, "δ = {delta}: {rel}");
        assert!(((th.u_cr - u_bf) / u_bf).abs() < 3e-3);
    }
}

#[test]
fn melnikov_threshold_with_the_trial_ships_curves_against_brute_force() {
    // Nonlinear F: the trial ship's resistance table and quadratic K_T,
    // its mass with m_x = 0.1·m, f of the order of its sections' force.
    let res = Resistance::from_table_kn(&[
        [0.0, 0.0],
        [2.0, 25.0],
        [4.0, 105.0],
        [6.0, 240.0],
        [8.0, 440.0],
        [10.0, 760.0],
        [12.0, 1250.0],
    ])
    .unwrap();
    let prop = Propeller {
        diameter_m: 5.0,
        kt: vec![0.45, -0.35, -0.05],
        thrust_deduction: 0.2,
        wake_fraction: 0.25,
    };
    let s = Surge::new(1.1 * 12.9e6, res, Thrust::new(&prop, 1.025).unwrap()).unwrap();
    let lambda = 1.5 * 118.0;
    let k = 2.0 * PI / lambda;
    let c_w = (G / k).sqrt();
    for steepness in [0.05, 0.1] {
        let f = 1.1e6 * steepness * lambda;
        let th = s.threshold(c_w, k, f).unwrap();
        let (mut lo, mut hi) = (0.6 * th.n_cr, 1.4 * th.n_cr);
        assert!(!captured(&s, c_w, k, f, lo) && captured(&s, c_w, k, f, hi));
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if captured(&s, c_w, k, f, mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let n_bf = 0.5 * (lo + hi);
        let u_bf = s.calm_water_speed(n_bf).unwrap();
        let rel = (th.n_cr - n_bf) / n_bf;
        println!(
            "trial-like, H/λ = {steepness}: n_cr Melnikov {:.5} vs brute force {n_bf:.5} rev/s ({rel:+.3e}); \
             Fn_cr {:.5} vs {:.5}",
            th.n_cr,
            th.u_cr / (G * 118.0).sqrt(),
            u_bf / (G * 118.0).sqrt()
        );
        assert!(rel.abs() < 1e-2, "{rel}");
        assert!(((th.u_cr - u_bf) / u_bf).abs() < 1e-2);
    }
}

#[test]
fn resistance_and_thrust_by_hand() {
    let r = Resistance::from_table_kn(&[[2.0, 20.0], [4.0, 60.0]]).unwrap();
    assert_eq!(r.at(3.0), 40e3); // linear inside
    assert_eq!(r.at(1.0), 10e3); // linear to the origin below the first point
    assert_eq!(r.at(8.0), 60e3 * 4.0); // ∝ u² beyond the last
    assert_eq!(r.at(-3.0), -40e3); // odd
    let p = Propeller {
        diameter_m: 4.0,
        kt: vec![0.45, -0.35, -0.05],
        thrust_deduction: 0.2,
        wake_fraction: 0.25,
    };
    let t = Thrust::new(&p, 1.025).unwrap();
    // u = 6 m/s, n = 2 rev/s: J = 6·0.75/8 = 0.5625.
    let j: f64 = 0.5625;
    let kt = 0.45 - 0.35 * j - 0.05 * j * j;
    let by_hand = 0.8 * 1025.0 * 4.0 * 256.0 * kt;
    assert!((t.at(6.0, 2.0) - by_hand).abs() < 1e-9 * by_hand);
}

#[test]
fn longuet_higgins_density_integrates_to_one() {
    for nu in [0.2, waves::BANDWIDTH, 0.7] {
        // ∫∫ p dρ dτ by the midpoint rule on ρ ∈ (0, 6), τ = 1/(1 − ν·y)
        // for y ∈ (−∞, 1/ν): dτ = ν·τ²·dy; y ∈ (−60, 1/ν).
        let (ny, nr) = (6000, 600);
        let (y0, y1) = (-60.0, 1.0 / nu);
        let mut total = 0.0;
        for i in 0..ny {
            let y = y0 + (y1 - y0) * (i as f64 + 0.5) / ny as f64;
            let tau = 1.0 / (1.0 - nu * y);
            let dtau = nu * tau * tau * (y1 - y0) / ny as f64;
            for j in 0..nr {
                let rho = 6.0 * (j as f64 + 0.5) / nr as f64;
                total += waves::longuet_higgins(rho, tau, nu) * dtau * 6.0 / nr as f64;
            }
        }
        assert!((total - 1.0).abs() < 2e-3, "ν {nu}: {total}");
    }
}

/// The probability of the grid's region in (H, T) for the sea state (Hs,
/// Tz), integrated directly in (ρ, τ) (not through w2's Jacobian).
fn region_probability(length: f64, hs: f64, tz: f64) -> f64 {
    let (s0, ds, ns) = waves::STEEPNESS;
    let (r0, dr, nr) = waves::LENGTH_RATIO;
    let (s_lo, s_hi) = (s0 - ds / 2.0, s0 + ds * (ns as f64 - 0.5));
    let (r_lo, r_hi) = (r0 - dr / 2.0, r0 + dr * (nr as f64 - 0.5));
    let t01 = 1.08659 * tz;
    let period = |r: f64| (2.0 * PI * r * length / G).sqrt();
    let (t_lo, t_hi) = (period(r_lo) / t01, period(r_hi) / t01);
    let n = 400;
    let mut p = 0.0;
    for i in 0..n {
        let tau = t_lo + (t_hi - t_lo) * (i as f64 + 0.5) / n as f64;
        let lambda = G * (tau * t01).powi(2) / (2.0 * PI);
        let (a, b) = (
            2f64.sqrt() * s_lo * lambda / hs,
            2f64.sqrt() * s_hi * lambda / hs,
        );
        let mut inner = 0.0;
        for j in 0..n {
            let rho = a + (b - a) * (j as f64 + 0.5) / n as f64;
            inner += waves::longuet_higgins(rho, tau, waves::BANDWIDTH);
        }
        p += inner * (b - a) / n as f64 * (t_hi - t_lo) / n as f64;
    }
    p
}

fn level2_at(speed_kn: f64) -> (ShipFile, f64) {
    let f = box_with(&format!("service_speed_kn = {speed_kn}\n{DRIVE}"));
    (f, speed_kn)
}

#[test]
fn level2_with_every_c2_known() {
    // Far below every Fn_cr: C = 0; far above: C = Σ W·Σ w2, the
    // probability of the grid's region, integrated independently.
    let (slow, _) = level2_at(0.5);
    let ctx = ctx_of(&slow);
    let l2 = surf_riding::level2(&ctx).unwrap();
    let grid = l2.grid.as_ref().unwrap();
    let fn_slow = ctx.particulars.froude_number.unwrap();
    let fn_min = grid
        .fn_cr
        .iter()
        .flatten()
        .fold(f64::INFINITY, |a, &b| a.min(b));
    assert!(fn_slow < fn_min, "{fn_slow} vs {fn_min}");
    assert_eq!(l2.level.index, Some(0.0));
    assert_eq!(l2.level.verdict, Verdict::Pass);

    // Properties of the grid: u_cr < c_w (Fn_cr < √(r/2π)), Fn_cr falls
    // as the waves steepen.
    for (i, row) in grid.fn_cr.iter().enumerate() {
        let r = grid.length_ratio[i];
        let fn_cw = (r / (2.0 * PI)).sqrt();
        for (j, &x) in row.iter().enumerate() {
            assert!(
                x > 0.0 && x <= fn_cw * (1.0 + 1e-12),
                "r {r}: {x} vs {fn_cw}"
            );
            if j > 0 {
                assert!(x <= row[j - 1] * (1.0 + 1e-9), "r {r}, j {j}");
            }
        }
    }

    let (fast, _) = level2_at(200.0);
    let ctx = ctx_of(&fast);
    let l2 = surf_riding::level2(&ctx).unwrap();
    let c = l2.level.index.unwrap();
    let fn_fast = ctx.particulars.froude_number.unwrap();
    let fn_max = l2
        .grid
        .as_ref()
        .unwrap()
        .fn_cr
        .iter()
        .flatten()
        .fold(0.0f64, |a, &b| a.max(b));
    assert!(fn_fast > fn_max);
    let expected: f64 = ctx
        .scatter
        .cells
        .iter()
        .map(|cell| cell.p * region_probability(100.0, cell.hs_m, cell.tz_s))
        .sum();
    println!("box, Fn = {fn_fast:.3}: C = {c:.6e}, independent Σ W·P(region) = {expected:.6e}");
    assert!((c - expected).abs() < 2e-3 * expected, "{c} vs {expected}");
    assert_eq!(
        l2.level.verdict,
        if c <= 0.005 {
            Verdict::Pass
        } else {
            Verdict::Fail
        }
    );
    let sum = l2
        .level
        .intermediates
        .iter()
        .find(|i| i.symbol == "ΣW·Σw2")
        .unwrap()
        .value;
    assert_eq!(sum, c);
}

#[test]
fn trial_ship_full_load() {
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/trial");
    let file = ShipFile::read(&base.join("ship.toml")).unwrap();
    let ctx = Context::new(&file, &base, Some("Full load departure")).unwrap();
    let t0 = Instant::now();
    let m = surf_riding::assess(&ctx).unwrap();
    let dt = t0.elapsed();
    let fn_ = ctx.particulars.froude_number.unwrap();
    assert!((fn_ - 15.0 * KNOT / (G * 118.0).sqrt()).abs() < 1e-12);
    assert_eq!(m.level1.verdict, Verdict::Pass);
    assert_eq!(m.deciding(), Some(Level::One));
    let l2 = &m.level2;
    assert_ne!(l2.verdict, Verdict::NotAssessed, "{:?}", l2.reason);
    let c = l2.index.unwrap();
    let sum = l2
        .intermediates
        .iter()
        .find(|i| i.symbol == "ΣW·Σw2")
        .unwrap()
        .value;
    assert!((0.0..=sum).contains(&c));
    assert!(l2.intermediates.iter().all(|i| i.value.is_finite()));
    assert!(
        l2.sources
            .iter()
            .any(|s| s.contains("rec34_north_atlantic.csv"))
    );
    assert!(l2.unverified.len() >= 5);
    println!(
        "trial ship, full load: Fn = {fn_:.4}, level 1 {:?}, level 2 C = {c:.4e} ({:?}), ΣW·Σw2 = {sum:.4e}, {:.2} s",
        m.level1.verdict,
        l2.verdict,
        dt.as_secs_f64()
    );
    for i in &l2.intermediates {
        println!("  {} = {} {}", i.symbol, i.value, i.unit);
    }

    // C rises with Fn from 0 (below every Fn_cr) to the grid's weight
    // (above every one).
    let grid = surf_riding::level2(&ctx).unwrap().grid.unwrap();
    let mut last = 0.0;
    for fn_ in [0.2, 0.2268, 0.25, 0.28, 0.3, 0.35, 0.4, 0.5, 0.7] {
        let ix = grid.index(&ctx.scatter, 118.0, fn_);
        println!(
            "  Fn = {fn_}: C = {:.4e}, {} cells with C2 = 1",
            ix.c, ix.vulnerable_cells
        );
        assert!(ix.c >= last && ix.c <= ix.grid_weight * (1.0 + 1e-12));
        last = ix.c;
    }
    assert!((last - sum).abs() < 1e-12 * sum);

    // The sections: ∫A dx is the displaced volume (k → 0), and the
    // Froude–Krylov integrals converge with the stations.
    let up = ctx
        .hull()
        .upright(&ctx.ship.hydro_loading().unwrap(), ctx.ship.rho)
        .unwrap();
    let n = capsize_hydro::math::Vec3::from(up.normal);
    let plane =
        capsize_hydro::Waterplane::new(n, capsize_hydro::math::Vec3::from(up.cof_m).dot(&n))
            .unwrap();
    let coarse = Sections::of(ctx.hull(), &plane, 101).unwrap();
    let fine = Sections::of(ctx.hull(), &plane, 401).unwrap();
    let v = ctx.particulars.volume_m3;
    assert!(
        (fine.fk_integrals(1e-12).0 - v).abs() < 1e-3 * v,
        "{} vs {v}",
        fine.fk_integrals(1e-12).0
    );
    for r in [1.0, 2.0, 3.0] {
        let k = 2.0 * PI / (r * 118.0);
        let (a, b) = (
            coarse.surge_amplitude(1.025, k, 1.0),
            fine.surge_amplitude(1.025, k, 1.0),
        );
        println!(
            "  λ/L = {r}: f/H {:.6e} (101 stations) vs {:.6e} N/m (401)",
            a, b
        );
        assert!((a - b).abs() < 2e-3 * b);
    }
}

#[test]
fn bad_inputs_are_errors_or_not_assessed_with_reasons() {
    // A negative speed is refused by the file's check.
    let f = box_with("service_speed_kn = -15.0");
    assert!(Context::new(&f, Path::new("."), None).is_err());
    let cases = [
        ("service_speed_kn = 15.0", "missing resistance curves"),
        (
            "service_speed_kn = 15.0\nresistance = [[0.0, 0.0], [8.0, 300.0]]",
            "propeller",
        ),
        (
            "service_speed_kn = 15.0\nresistance = [[8.0, 300.0]]\npropeller = { diameter_m = 4.0, kt = [0.45, -0.35], thrust_deduction = 0.2, wake_fraction = 0.25 }",
            "at least 2 points",
        ),
        (
            "service_speed_kn = 15.0\nresistance = [[0.0, 0.0], [8.0, 300.0]]\npropeller = { diameter_m = 4.0, kt = [-0.1, -0.35], thrust_deduction = 0.2, wake_fraction = 0.25 }",
            "no positive thrust",
        ),
        (
            "service_speed_kn = 15.0\nresistance = [[0.0, 0.0], [8.0, 300.0]]\npropeller = { diameter_m = 4.0, kt = [0.0], thrust_deduction = 0.2, wake_fraction = 0.25 }",
            "no positive thrust",
        ),
        (&format!("length_m = 150.0\n{DRIVE}"), "no service speed"),
    ];
    for (sgisc, why) in cases {
        let f = box_with(sgisc);
        let m = surf_riding::assess(&ctx_of(&f)).unwrap();
        assert_eq!(m.level2.verdict, Verdict::NotAssessed, "{sgisc}");
        assert!(m.level2.index.is_none() && m.level2.margin.is_none());
        let reason = m.level2.reason.clone().unwrap();
        assert!(reason.contains(why), "{sgisc}: {reason}");
    }
    // The library's own constructors refuse the same.
    assert!(Resistance::from_table_kn(&[[1.0, 1.0]]).is_err());
    assert!(Resistance::from_table_kn(&[[-1.0, 0.0], [1.0, 1.0]]).is_err());
    assert!(Resistance::from_table_kn(&[[0.0, 0.0], [1.0, f64::NAN]]).is_err());
    let p = Propeller {
        diameter_m: 4.0,
        kt: vec![0.4],
        thrust_deduction: 0.2,
        wake_fraction: 0.2,
    };
    assert!(
        Thrust::new(
            &Propeller {
                diameter_m: -1.0,
                ..p.clone()
            },
            1.025
        )
        .is_err()
    );
    assert!(
        Thrust::new(
            &Propeller {
                kt: vec![],
                ..p.clone()
            },
            1.025
        )
        .is_err()
    );
    assert!(Thrust::new(&p, 1.025).is_ok());
    // A wave of zero celerity or a negative force is an error, not a NaN.
    let s = linear_surge(1e7);
    assert!(s.threshold(0.0, 0.04, 1e6).is_err());
    assert!(s.threshold(15.0, 0.04, -1.0).is_err());
    assert!(s.threshold(15.0, 0.04, f64::NAN).is_err());
}
