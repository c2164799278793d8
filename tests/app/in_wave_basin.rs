//! Safe basins under parametric excitation through the ship layer
//! (`capsize::in_wave::basin`): H = 0 against the calm-water basin of the
//! same ship bit for bit, the safe region lost at the principal parametric
//! resonance (ω_e = 2ω0) against the same wave met far from it, the same
//! bits on 1 and 2 threads, and bad requests as errors.

use capsize::hydro::{Axis, Hull, Orientation};
use capsize::in_wave::basin::{ShipParametricBasin, parametric_basin};
use capsize::roll::basin::{BasinOptions, Monitor, Window, compute_basin};
use capsize::roll::parametric::GzSurface;
use capsize::roll::parametric::varying::SurfaceRestoring;
use capsize::roll::{Forcing, Model, Restoring};
use capsize::spec::waves::KNOT_MS;
use capsize::spec::{ParamBasinSpec, WavesSpec};
use capsize::{RollDamping, RollInertia, Ship, ShipLoading};

const G: f64 = 9.80665;
const ZETA: f64 = 0.05;

/// The demo's Wigley hull at KG 4.9 m (GM ≈ 0.38 m, φ_v ≈ 62°), coarse,
/// with ζ = 0.05.
fn wigley() -> Ship {
    wigley_with(ZETA)
}

/// [`wigley`] with the damping ratio ζ.
fn wigley_with(zeta: f64) -> Ship {
    let source = "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4";
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(2776.741017366469),
        kg_m: 4.9,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    Ship::new(
        Hull::from_spec_or_path(source).unwrap(),
        source,
        1.025,
        loading,
    )
    .unwrap()
    .with_roll(
        RollInertia::Gyradius {
            kxx_m: 4.0,
            added_fraction: 0.15,
        },
        RollDamping::Zeta {
            zeta,
            d2: 0.0,
            d3: 0.0,
        },
    )
    .unwrap()
}

/// λ = 100 m (the ship's length), a head sea, 8 crests, heels every 5°.
fn waves() -> WavesSpec {
    WavesSpec {
        wavelength_m: Some(100.0),
        heading_deg: 180.0,
        heel_step_deg: 5.0,
        max_heel_deg: 90.0,
        crests: 8,
        ..WavesSpec::default()
    }
}

fn basin(h: f64, speed_kn: f64, n: usize, cycles: u32) -> ParamBasinSpec {
    ParamBasinSpec {
        height_m: Some(h),
        speed_kn,
        nx: n,
        nv: n,
        cycles,
        ..ParamBasinSpec::default()
    }
}

fn run(ship: &Ship, w: &WavesSpec, b: &ParamBasinSpec) -> ShipParametricBasin {
    parametric_basin(ship, w, b, Monitor::none()).unwrap()
}

#[test]
fn calm_water_is_the_calm_basin_bit_for_bit() {
    let ship = wigley();
    let w = waves();
    let r = run(&ship, &w, &basin(0.0, 6.0, 41, 8));
    // The calm curve by the calm free-trim route (no wave code), about the
    // same axis at the same heels, as a surface that does not vary over
    // the passage: the ship's calm restoring scaled by its own GM and φ_v.
    let heels: Vec<f64> = (0..=18).map(|i| 5.0 * f64::from(i)).collect();
    let load = ship.hydro_loading().unwrap();
    let o = Orientation {
        axis: Axis::Y,
        theta0: 0.0,
        psi: 0.0,
    };
    let calm = ship.hull().gz_free_trim(&load, &heels, &o).unwrap();
    let gz: Vec<f64> = calm.points.iter().map(|p| p.gz_m.unwrap()).collect();
    let crest_m: Vec<f64> = (0..8).map(|j| 100.0 * f64::from(j) / 8.0).collect();
    let surface = GzSurface {
        heel_deg: heels.clone(),
        crest_m,
        wavelength_m: 100.0,
        gz_m: gz.iter().flat_map(|&g| [g; 8]).collect(),
    };
    let s = SurfaceRestoring::new(&surface).unwrap();
    // The scaling against the calm curve's own GM_T and φ_v.
    let gm_calm = calm.summary.gm0_m.unwrap();
    // (GM̄ is the slope at 0 of the spline through the 5° nodes, GM_T the
    // waterplane's: they agree to the spline's error.)
    assert!(
        (r.gm_mean_m / gm_calm - 1.0).abs() < 0.02,
        "{} {gm_calm}",
        r.gm_mean_m
    );
    assert_eq!(r.gm_min_m, r.gm_max_m, "no variation in calm water");
    let phi_v = calm.summary.angle_vanishing_deg.unwrap();
    assert!((r.phi_v_deg - phi_v).abs() < 0.5, "{} {phi_v}", r.phi_v_deg);
    // ζ rescaled to GM̄ from the file's ζ on the calm GM: b1 is fixed, so
    // 2ζ' = 2ζ·√(GM_calm/GM̄) with GM_calm the ship's (fixed-trim) GM_T.
    let gm_file = ship.restoring(capsize::ship::DEFAULT_AXIS).unwrap().gm_m;
    let want = ZETA * (gm_file / r.gm_mean_m).sqrt();
    assert!((r.zeta / want - 1.0).abs() < 1e-12, "{} {want}", r.zeta);
    // ω_e = ω + k·U in a head sea, and the cycle is its period.
    let omega = (std::f64::consts::TAU * G / 100.0).sqrt();
    let we = omega + omega * omega / G * 6.0 * KNOT_MS;
    assert!((r.omega_e_rad_s / we - 1.0).abs() < 1e-14);
    assert!((r.encounter_period_s * we / std::f64::consts::TAU - 1.0).abs() < 1e-14);

    let model = Model::new(
        Restoring::Tabulated(s.mean_curve()),
        r.model.damping,
        0.0,
        Forcing {
            f: 0.0,
            omega: r.omega_e_ratio.abs(),
            psi0: 0.0,
        },
    )
    .unwrap();
    assert_eq!(model, r.model, "the calm restoring, bit for bit");
    let opts = BasinOptions {
        cycles: 8,
        ..BasinOptions::new(Window::new((-1.0, 1.0), (-1.0, 1.0), 41, 41).unwrap())
    };
    let b = compute_basin(&model, &opts, Monitor::none()).unwrap();
    let p = &r.basin.basin;
    assert_eq!(p.classes, b.classes);
    assert_eq!(p.capsize_cycle, b.capsize_cycle);
    assert_eq!(p.on_main_attractor, b.on_main_attractor);
    assert_eq!(p.bounds, b.bounds);
    assert_eq!(
        p.attractor.map(|a| a.map(f64::to_bits)),
        b.attractor.map(|a| a.map(f64::to_bits))
    );
    let caps = b.classes.iter().filter(|&&c| c != 0).count();
    assert!(
        caps > 0 && caps < b.classes.len(),
        "{caps}: not a trivial basin"
    );
    // The degree axes are the window's cell centres.
    assert!((r.roll_deg[0] - (-1.0 + 1.0 / 41.0) * r.phi_v_deg).abs() < 1e-9);
    assert!(!r.upright_unstable, "calm water pumps nothing");
}

#[test]
fn the_safe_region_shrinks_at_the_principal_parametric_resonance() {
    // In λ = L the passage's GM (crest amidships low, both quarter
    // points high) has a first harmonic of about 0.19 of the mean at
    // H = 7 m: past the damped Mathieu threshold 4ζ for ζ = 0.02.
    let ship = wigley_with(0.02);
    let w = waves();
    let h = 7.0;
    // ω0 in the wave (independent of the speed) from a first run; then the
    // speed that puts ω_e = ω + k·U at 2ω0 (head sea).
    let probe = run(&ship, &w, &basin(h, 0.0, 1, 1));
    let omega = (std::f64::consts::TAU * G / 100.0).sqrt();
    let k = omega * omega / G;
    let u = (2.0 * probe.omega0_rad_s - omega) / k;
    assert!(
        u > 0.0,
        "2ω0 = {} is above ω = {omega}",
        2.0 * probe.omega0_rad_s
    );
    let (n, cycles) = (41, 24);
    let res = run(&ship, &w, &basin(h, u / KNOT_MS, n, cycles));
    assert!(
        (res.omega_e_ratio - 2.0).abs() < 1e-9,
        "{}",
        res.omega_e_ratio
    );
    // Far from it: 12 kn into the same wave, Ω_e ≈ 2.7.
    let far = run(&ship, &w, &basin(h, 12.0, n, cycles));
    eprintln!(
        "H = {h} m, ΔGM {:.3}..{:.3} m: at Ω_e = {:.3} safe {:.4} upright {:.4} (unstable {}); at Ω_e = {:.3} safe {:.4} upright {:.4} (unstable {})",
        res.gm_min_m,
        res.gm_max_m,
        res.omega_e_ratio,
        res.safe_fraction,
        res.upright_fraction,
        res.upright_unstable,
        far.omega_e_ratio,
        far.safe_fraction,
        far.upright_fraction,
        far.upright_unstable
    );
    assert!(res.upright_unstable, "Ω_e = 2 lies in the principal tongue");
    assert!(
        !far.upright_unstable,
        "Ω_e = {} lies outside",
        far.omega_e_ratio
    );
    // The same wave, the same scaled window (±φ_v, ±φ_v·ω0): only the
    // encounter differs.
    assert_eq!(res.phi_v_deg, far.phi_v_deg);
    assert!(
        res.safe_fraction < 0.9 * far.safe_fraction,
        "safe {} at resonance against {} far from it",
        res.safe_fraction,
        far.safe_fraction
    );
}

#[test]
fn one_and_two_threads_give_the_same_bits() {
    let ship = wigley();
    let w = waves();
    let b = basin(5.0, 4.0, 37, 6);
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run(&ship, &w, &b))
    };
    let (a, c) = (on(1), on(2));
    assert_eq!(a.basin.basin.classes, c.basin.basin.classes);
    assert_eq!(a.basin.basin.capsize_cycle, c.basin.basin.capsize_cycle);
    assert_eq!(a.basin.upright, c.basin.upright);
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&c).unwrap()
    );
}

#[test]
fn bad_requests_are_errors() {
    let ship = wigley();
    let w = waves();
    let err = |w: &WavesSpec, b: &ParamBasinSpec| {
        parametric_basin(&ship, w, b, Monitor::none())
            .unwrap_err()
            .to_string()
    };
    let ok = basin(2.0, 5.0, 5, 2);
    let cases: Vec<(WavesSpec, ParamBasinSpec, &str)> = vec![
        (
            w.clone(),
            ParamBasinSpec {
                height_m: Some(-1.0),
                ..ok.clone()
            },
            "height",
        ),
        (
            WavesSpec {
                wavelength_m: Some(0.0),
                ..w.clone()
            },
            ok.clone(),
            "lambda",
        ),
        (
            WavesSpec {
                wavelength_m: Some(-5.0),
                ..w.clone()
            },
            ok.clone(),
            "lambda",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                height_m: Some(20.0),
                ..ok.clone()
            },
            "breaks",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                speed_kn: -1.0,
                ..ok.clone()
            },
            "speed",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                cycles: 0,
                ..ok.clone()
            },
            "cycles",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                nx: 0,
                ..ok.clone()
            },
            "nx",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                roll_deg: Some([10.0, -10.0]),
                ..ok.clone()
            },
            "roll window",
        ),
        (
            w.clone(),
            ParamBasinSpec {
                speed_kn: f64::NAN,
                ..ok.clone()
            },
            "speed",
        ),
    ];
    for (w, b, want) in cases {
        let e = err(&w, &b);
        assert!(e.contains(want), "{want}: {e}");
        assert!(!e.contains('\n'), "one line: {e}");
    }
    // A following sea at the phase speed: the crest stands still.
    let c = (G * 100.0 / std::f64::consts::TAU).sqrt();
    let e = err(
        &WavesSpec {
            heading_deg: 0.0,
            ..w.clone()
        },
        &ParamBasinSpec {
            speed_kn: c / KNOT_MS,
            ..ok.clone()
        },
    );
    assert!(e.contains("stands still"), "{e}");
    // No roll particulars.
    let bare = Ship::new(ship.hull().clone(), "wigley", 1.025, ship.loading).unwrap();
    let e = parametric_basin(&bare, &w, &ok, Monitor::none())
        .unwrap_err()
        .to_string();
    assert!(e.contains("[roll]"), "{e}");
}
