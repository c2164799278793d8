//! The public entry points of the root crate's request layer (`capsize::spec`,
//! `capsize::ranges`, `capsize::design`, `capsize::ShipFile`, the scatter
//! table) called with wild numbers (NaN, ±∞, 0, negative, tiny, huge),
//! empty lists and mutated strings: each returns `Ok` or a typed `Err`,
//! never panics, and an `Ok` result carries no NaN (checked on its `Debug`
//! text, which spells every NaN `NaN`).

use std::path::Path;

use capsize::ShipFile;
use capsize::design::{DesignMapOptions, DesignSpec};
use capsize::ranges::parse_range;
use capsize::roll::Model;
use capsize::roll::basin::Monitor;
use capsize::seas::scatter::ScatterTable;
use capsize::ship::ShipLoading;
use capsize::spec::basin::NumberList;
use capsize::spec::model::{check_gm_against_table, seventh_order};
use capsize::spec::pairs::parse_pairs;
use capsize::spec::run::{SweepOrder, SweptParameter};
use capsize::spec::seas::{SeasTarget, SpectrumChoice};
use capsize::spec::{
    BasinSpec, FitKind, FloquetSpec, GzSpec, HbSpec, HullSpec, HydrostaticsSpec, IntegrityMapSpec,
    IntegritySpec, MelnikovSpec, ModelSpec, OneHarmonicSpec, PoincareSpec, RestoringSpec, RunSpec,
    SeasSpec, SimulateSpec, SweepSpec,
};
use proptest::prelude::*;

use crate::common::barge;
use crate::wild::{mostly, wild};

/// Fails when the `Debug` text of an `Ok` value holds a NaN.
pub(crate) fn no_nan<T: std::fmt::Debug>(what: &str, v: &T) -> Result<(), TestCaseError> {
    let s = format!("{v:?}");
    prop_assert!(!s.contains("NaN"), "{what}: a NaN leaked: {s}");
    Ok(())
}

/// A small count most of the time, else 0 or a large one (refused or
/// cheap, never a long run).
pub(crate) fn count(hi: usize) -> impl Strategy<Value = usize> {
    prop_oneof![4 => 1..=hi, 1 => Just(0usize)]
}

/// A duration in forcing periods: short, or zero, negative or not finite.
fn periods() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0..3.0f64,
        1 => Just(-1.0),
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ]
}

/// Every restoring family but the hull's (tested on its own, being slower).
fn restoring() -> impl Strategy<Value = RestoringSpec> {
    let table = (
        prop::collection::vec(mostly(0.0, 90.0), 0..8),
        prop::collection::vec(mostly(-1.0, 2.0), 0..8),
        mostly(0.1, 3.0),
    )
        .prop_map(|(heel_deg, gz_m, gm_m)| RestoringSpec::Gz {
            file: None,
            heel_deg,
            gz_m,
            gm_m,
        });
    // A sine-like table with an even step from 0 and a (mostly) matching GM.
    let regular =
        (mostly(5.0, 30.0), mostly(0.2, 2.0), mostly(0.8, 1.2)).prop_map(|(step, a, gm_factor)| {
            let heel_deg: Vec<f64> = (0..8).map(|i| i as f64 * step).collect();
            let gz_m = heel_deg
                .iter()
                .map(|h| a * (2.0 * h.to_radians()).sin())
                .collect();
            RestoringSpec::Gz {
                file: None,
                heel_deg,
                gz_m,
                gm_m: 2.0 * a * gm_factor,
            }
        });
    prop_oneof![
        Just(RestoringSpec::Escape),
        Just(RestoringSpec::Cubic),
        (mostly(0.0, 3.0), mostly(0.0, 3.0)).prop_map(|(a1, a2)| RestoringSpec::Seventh { a1, a2 }),
        prop::collection::vec(mostly(-2.0, 2.0), 0..6)
            .prop_map(|coeffs| RestoringSpec::Poly { coeffs }),
        table,
        regular,
    ]
}

fn model_spec() -> impl Strategy<Value = ModelSpec> {
    (
        restoring(),
        prop::option::of(prop_oneof![
            Just(FitKind::Seventh),
            (0usize..12).prop_map(FitKind::Odd),
        ]),
        [mostly(0.0, 0.2), mostly(0.0, 0.5), mostly(0.0, 0.5)],
        [
            mostly(-0.1, 0.1),
            mostly(0.0, 0.2),
            mostly(0.3, 2.0),
            mostly(-180.0, 180.0),
        ],
    )
        .prop_map(
            |(restoring, fit, [zeta, d2, d3], [bias, forcing, omega, psi0_deg])| ModelSpec {
                restoring,
                fit,
                zeta,
                d2,
                d3,
                bias,
                forcing,
                omega,
                psi0_deg,
            },
        )
}

/// The default escape model with a wild forcing, for the runs.
pub(crate) fn run_model() -> impl Strategy<Value = Model> {
    (mostly(0.0, 0.2), mostly(0.0, 0.2), mostly(0.3, 2.0)).prop_filter_map(
        "a model that builds",
        |(zeta, forcing, omega)| {
            ModelSpec {
                zeta,
                forcing,
                omega,
                ..ModelSpec::default()
            }
            .build()
            .ok()
        },
    )
}

fn run_spec() -> impl Strategy<Value = RunSpec> {
    (
        mostly(1e-8, 1e-3),
        mostly(1e-10, 1e-6),
        prop::option::of(0usize..200),
        any::<bool>(),
        prop::option::of(mostly(0.5, 3.0)),
    )
        .prop_map(|(rtol, atol, rk4_steps, capsize, x_cap)| RunSpec {
            rtol,
            atol,
            rk4_steps,
            capsize,
            x_cap,
        })
}

/// A string derived from `base` by deleting, doubling or replacing a few
/// of its characters (replacements drawn from digits, separators and
/// letters).
pub(crate) fn mutated(base: &'static str) -> impl Strategy<Value = String> {
    prop::collection::vec(
        (
            any::<prop::sample::Index>(),
            0u8..3,
            prop::sample::select(vec![
                '0', '9', '-', '+', '.', ',', ':', '=', 'e', 'x', ' ', 'n', 'N', '\u{e9}',
            ]),
        ),
        0..4,
    )
    .prop_map(move |edits| {
        let mut c: Vec<char> = base.chars().collect();
        for (at, op, ch) in edits {
            if c.is_empty() {
                c.push(ch);
                continue;
            }
            let i = at.index(c.len());
            match op {
                0 => {
                    c.remove(i);
                }
                1 => c.insert(i, ch),
                _ => c[i] = ch,
            }
        }
        c.into_iter().collect()
    })
}

/// Replaces the `k`-th number (a run of digits, '.', '-') of `text` by `v`.
fn replace_number(text: &str, k: usize, v: f64) -> String {
    let mut out = String::new();
    let mut n = 0;
    let mut chars = text.chars().peekable();
    let mut prev_alnum = false;
    while let Some(c) = chars.next() {
        if (c.is_ascii_digit() || c == '-') && !prev_alnum {
            let mut tok = String::from(c);
            while let Some(&d) = chars.peek() {
                if d.is_ascii_digit() || d == '.' || d == 'e' || d == '-' {
                    tok.push(d);
                    chars.next();
                } else {
                    break;
                }
            }
            if n == k {
                out.push_str(&format_toml(v));
            } else {
                out.push_str(&tok);
            }
            n += 1;
            prev_alnum = true;
        } else {
            prev_alnum = c.is_alphanumeric() || c == '_';
            out.push(c);
        }
    }
    out
}

/// `v` as TOML spells it (nan, inf, -inf, or a float).
fn format_toml(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{v:?}")
    }
}

/// The ship file of a 20 × 6 × 4 m box barge at ∇ = 240 m³ (d = 2 m),
/// KG = 2 m: small, so that building it stays fast.
pub(crate) fn small_barge() -> String {
    barge(2.0, "")
        .replace("L=100,B=20,D=10", "L=20,B=6,D=4")
        .replace("8000", "240")
}

/// The inputs the proptests mutate are accepted as given, so that the
/// `Ok` branches the proptests check are reached.
#[test]
fn the_unmutated_inputs_are_accepted() {
    assert_eq!(parse_range("0:90:15").unwrap().len(), 7);
    assert_eq!(parse_range("1,2.5,-3").unwrap(), vec![1.0, 2.5, -3.0]);
    let (h, g) = parse_pairs(
        "heel_deg,gz_m\n0,0\n10,0.2\n# c\n20,0.35\n",
        "t.csv",
        "heel_deg,gz_m",
    )
    .unwrap();
    assert_eq!((h.len(), g.len()), (3, 3));
    ScatterTable::parse("hs_m,4.5,6.5\n1.0,10,20\n3.0,5,0.5\n", Path::new("s.csv")).unwrap();
    assert!(
        NumberList::Text("0:0.1:0.05".into())
            .values()
            .unwrap()
            .len()
            == 3
    );
    // Replacing a number by itself leaves the file as it was.
    assert_eq!(
        replace_number(&small_barge(), 3, 240.0),
        small_barge().replace("240", "240.0")
    );
    let ship = ShipFile::parse(&small_barge(), Path::new("ship.toml"))
        .unwrap()
        .ship_in(Path::new("."), None)
        .unwrap();
    // The box's GM_T = KB + BM − KG = d/2 + B²/(12·d) − KG = 1 + 1.5 − 2.
    let gm = ship.restoring(capsize::ship::DEFAULT_AXIS).unwrap().gm_m;
    assert!((gm - 0.5).abs() < 1e-6, "{gm}");
    HullSpec::new("box:L=20,B=6,D=4").build().unwrap();
    DesignSpec::default().options().unwrap();
}

/// A small box hull spec with wild dimensions.
fn box_source() -> impl Strategy<Value = String> {
    (mostly(5.0, 40.0), mostly(2.0, 10.0), mostly(1.0, 6.0))
        .prop_map(|(l, b, d)| format!("box:L={l},B={b},D={d}"))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// `parse_range` with arbitrary text and with mutated ranges.
    #[test]
    fn ranges(any_text in ".{0,24}", m in mutated("0:90:15"), l in mutated("1,2.5,-3")) {
        for s in [&any_text, &m, &l] {
            if let Ok(v) = parse_range(s) {
                prop_assert!(v.iter().all(|x| x.is_finite()), "{s:?} -> {v:?}");
            }
        }
    }

    /// `NumberList` values from wild numbers: every value finite or refused.
    #[test]
    fn number_lists(v in prop::collection::vec(wild(), 0..6)) {
        if let Ok(out) = NumberList::Values(v.clone()).values() {
            prop_assert!(out.iter().all(|x| x.is_finite()), "{v:?} -> {out:?}");
        }
    }

    /// `read_pairs`' text reader with arbitrary text and with mutated tables.
    #[test]
    fn pairs(any_text in "(?s).{0,60}", m in mutated("heel_deg,gz_m\n0,0\n10,0.2\n# c\n20,0.35\n")) {
        for t in [&any_text, &m] {
            if let Ok((a, b)) = parse_pairs(t, "t.csv", "heel_deg,gz_m") {
                prop_assert_eq!(a.len(), b.len());
                prop_assert!(a.iter().chain(&b).all(|x| x.is_finite()), "{t:?}");
            }
        }
    }

    /// The scatter table's parser with arbitrary text and mutated tables.
    #[test]
    fn scatter_tables(any_text in "(?s).{0,80}",
                      m in mutated("hs_m,4.5,6.5\n1.0,10,20\n3.0,5,0.5\n")) {
        for t in [&any_text, &m] {
            if let Ok(table) = ScatterTable::parse(t, Path::new("s.csv")) {
                no_nan("scatter table", &table)?;
            }
        }
    }

    /// `ModelSpec::build` over every restoring family but the hull's, with
    /// and without a fit, and wild damping, bias and forcing.
    #[test]
    fn models(spec in model_spec()) {
        if let Ok(m) = spec.build() {
            no_nan("model", &m)?;
        }
    }

    /// `MelnikovSpec::run` with wild Ω ranges, grids and φ_v.
    #[test]
    fn melnikov(model in run_model(), lo in mostly(0.1, 1.0), hi in mostly(1.0, 2.0),
                points in count(40), omegas in prop::option::of(prop::collection::vec(mostly(0.2, 2.0), 0..4)),
                phi_v in prop::option::of(mostly(10.0, 80.0)),
                area in prop::option::of([mostly(0.2, 1.0), mostly(1.0, 2.0)])) {
        let spec = MelnikovSpec { omega_min: lo, omega_max: hi, points, omegas, phi_v_deg: phi_v, area };
        if let Ok(r) = spec.run(&model) {
            no_nan("melnikov", &r)?;
        }
    }

    /// `DesignSpec::options` with wild numbers.
    #[test]
    fn design_options(z in mostly(0.0, 0.2), phi_v in mostly(10.0, 80.0), lo in mostly(0.1, 1.0),
                      hi in mostly(1.0, 2.0), f_max in mostly(0.0, 1.0),
                      a1 in (mostly(0.0, 1.0), mostly(1.0, 3.0)), a2 in (mostly(0.0, 1.0), mostly(1.0, 3.0)),
                      grid in 0usize..50, points in 0usize..50,
                      energy in prop::option::of(mostly(0.1, 1.0)), gm in prop::option::of(mostly(0.1, 3.0)),
                      integrity in prop::option::of(mostly(0.0, 1.0)),
                      zetas in prop::collection::vec(wild(), 0..3), phis in prop::collection::vec(wild(), 0..3),
                      kgs in prop::collection::vec(wild(), 0..3), method in mutated("hb-3")) {
        let spec = DesignSpec {
            map: DesignMapOptions {
                zeta: z,
                phi_v_deg: phi_v,
                omega_min: lo,
                omega_max: hi,
                omega_points: points,
                method,
                f_max,
                a1_range: a1,
                a2_range: a2,
                grid,
                ..DesignMapOptions::default()
            },
            energy,
            imo_gm_m: gm,
            integrity,
            slice_zetas: zetas,
            slice_phi_v_deg: phis,
            family_kg_m: kgs,
            ..DesignSpec::default()
        };
        if let Ok(o) = spec.options() {
            no_nan("design options", &o)?;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// `SimulateSpec::run`: a few periods with wild settings.
    #[test]
    fn simulate(model in run_model(), run in run_spec(), y0 in [mostly(-0.5, 0.5), mostly(-0.5, 0.5)],
                tau0 in mostly(0.0, 10.0), p in periods(),
                tau_end in prop::option::of(prop_oneof![0.0..20.0f64, Just(f64::NAN), Just(-1.0)]),
                samples in count(16), strobe in any::<bool>(), zc in any::<bool>(),
                thresholds in prop::collection::vec(mostly(-1.0, 1.0), 0..3)) {
        let spec = SimulateSpec {
            run, y0, tau0, periods: p, tau_end, samples_per_period: samples,
            stroboscopic: strobe, zero_crossings: zc, thresholds,
        };
        if let Ok(r) = spec.run(&model) {
            let s = &r.solution;
            prop_assert!(s.t.iter().all(|t| t.is_finite()));
            prop_assert!(s.y.iter().flatten().all(|y| y.is_finite()), "{spec:?}");
            prop_assert!(s.t_final.is_finite() && s.y_final.iter().all(|y| y.is_finite()));
        }
    }

    /// `PoincareSpec::run`: a few iterations with wild settings.
    #[test]
    fn poincare(model in run_model(), run in run_spec(), y0 in [mostly(-0.5, 0.5), mostly(-0.5, 0.5)],
                tau0 in mostly(0.0, 10.0), iterations in count(6), max_period in count(4),
                convergence in mostly(1e-10, 1e-3), refine in any::<bool>(), stop in any::<bool>()) {
        let spec = PoincareSpec { run, y0, tau0, iterations, max_period, convergence, refine, stop };
        if let Ok(r) = spec.run(&model) {
            no_nan("poincare", &r)?;
        }
    }

    /// `FloquetSpec::run` with wild starts, periods and tolerances.
    #[test]
    fn floquet(model in run_model(), y0 in [mostly(-0.5, 0.5), mostly(-0.5, 0.5)],
               tau0 in mostly(0.0, 10.0), n in prop_oneof![4 => 1usize..3, 1 => Just(0usize), 1 => Just(5000usize)],
               rtol in mostly(1e-10, 1e-4), atol in mostly(1e-12, 1e-6)) {
        let spec = FloquetSpec { y0, tau0, n, rtol, atol };
        if let Ok(r) = spec.run(&model) {
            no_nan("floquet", &r)?;
        }
    }

    /// `SweepSpec::run`: a few values, short transients.
    #[test]
    fn sweep(model in run_model(), run in run_spec(), y0 in [mostly(-0.5, 0.5), mostly(-0.5, 0.5)],
             forcing in any::<bool>(), values in prop::collection::vec(mostly(0.0, 1.5), 0..3),
             dir in 0u8..3, transient in count(3), record in count(3), max_period in count(3),
             convergence in mostly(1e-10, 1e-3)) {
        let spec = SweepSpec {
            run, y0,
            parameter: if forcing { SweptParameter::Forcing } else { SweptParameter::Omega },
            values,
            direction: [SweepOrder::Up, SweepOrder::Down, SweepOrder::Both][dir as usize],
            transient, record, max_period, convergence,
        };
        if let Ok(r) = spec.run(&model) {
            // An escaped point's x_max, x_min and amplitude are NaN, flagged
            // by `escaped` (capsize_roll::sweep); the rest is finite.
            for p in &r.points {
                prop_assert!(p.value.is_finite() && p.points.iter().flatten().all(|x| x.is_finite()), "{p:?}");
                if !p.escaped {
                    prop_assert!([p.x_max, p.x_min, p.amplitude].iter().all(|x| x.is_finite()), "{p:?}");
                }
            }
        }
    }

    /// `HbSpec::run` with wild harmonics, Ω range and amplitude (small N).
    #[test]
    fn harmonic_balance(model in run_model(), harmonics in prop_oneof![4 => 1usize..3, 1 => Just(0usize), 1 => Just(1000usize)],
                        lo in mostly(0.3, 1.0), hi in mostly(1.0, 1.6), amp in mostly(0.5, 1.5)) {
        let spec = HbSpec { harmonics, omega_min: lo, omega_max: hi, max_amplitude: amp };
        if let Ok(r) = spec.run(&model) {
            no_nan("harmonic balance", &r)?;
        }
    }

    /// `BasinSpec::run` and `IntegritySpec::plan` on tiny grids with wild
    /// windows, cycles and tolerances.
    #[test]
    fn basins(model in run_model(), x in [mostly(-1.5, 0.0), mostly(0.0, 1.5)], v in [mostly(-1.5, 0.0), mostly(0.0, 1.5)],
              nx in 0usize..5, nv in 0usize..5, cycles in 0u32..3, steps in 0usize..40,
              psi0 in prop::option::of(wild()), rtol in prop::option::of(mostly(1e-8, 1e-3)),
              atol in mostly(1e-10, 1e-6), x_cap in prop::option::of([mostly(-3.0, -1.0), mostly(1.0, 3.0)]),
              attractor in 0u32..3, reference in any::<bool>(),
              forcings in prop_oneof![
                  prop::collection::vec(mostly(0.0, 0.1), 0..3).prop_map(NumberList::Values),
                  mutated("0:0.1:0.05").prop_map(NumberList::Text),
              ]) {
        let grid = BasinSpec {
            x_range: x, v_range: v, nx, nv, cycles, steps_per_cycle: steps, psi0_deg: psi0,
            rtol, atol, x_cap, attractor_cycles: attractor, reference,
        };
        if let Ok(r) = grid.run(&model, Monitor::none()) {
            // Without the unforced reference GIM and LIM/LIM0 are NaN by
            // definition (unknown, `capsize::spec::basin::measured`).
            if r.reference.is_some() {
                no_nan("basin point", &r.point)?;
            } else {
                let p = &r.point;
                prop_assert!([p.omega, p.f, p.safe_fraction, p.lim].iter().all(|x| x.is_finite()), "{p:?}");
            }
            no_nan("basin", &r.basin)?;
        }
        let integrity = IntegritySpec { grid, forcings };
        if let Ok(plan) = integrity.plan(&model) {
            prop_assert!(plan.forcings.iter().chain(&plan.omegas).all(|f| f.is_finite()));
            if plan.forcings.len() <= 2
                && let Ok(points) = plan.points(Monitor::none())
            {
                for p in &points {
                    prop_assert!(p.f.is_finite() && p.omega.is_finite(), "{p:?}");
                }
            }
        }
    }

    /// `SeasSpec::plan` on the scaled model with wild Hs, Tz, Tp, γ,
    /// exposure, counts and overrides (the Monte Carlo is not run).
    #[test]
    fn seas_plans(model in run_model(), spectrum in 0u8..3,
                  hs in prop::collection::vec(mostly(0.5, 10.0), 0..3),
                  tz in prop::collection::vec(mostly(3.0, 15.0), 0..3),
                  tp in prop::collection::vec(mostly(3.0, 15.0), 0..2),
                  gamma in mostly(1.0, 7.0), exposure in mostly(0.1, 10.0),
                  realisations in count(64), components in count(200), steps in count(60),
                  transient in mostly(0.0, 50.0), record in mostly(1.0, 500.0),
                  angle in prop::option::of(mostly(10.0, 80.0)), split in mostly(0.0, 1.0),
                  r in prop::option::of(mostly(0.5, 1.0)), omega0 in prop::option::of(mostly(0.2, 1.5)),
                  phi_v in prop::option::of(mostly(10.0, 80.0)),
                  band in prop::option::of([mostly(0.1, 1.0), mostly(1.0, 3.0), mostly(10.0, 200.0)]),
                  kappa in mostly(0.0, 0.01)) {
        let spec = SeasSpec {
            spectrum: [SpectrumChoice::Ittc, SpectrumChoice::PiersonMoskowitz, SpectrumChoice::Jonswap][spectrum as usize],
            hs_m: hs, tz_s: tz, tp_s: tp, gamma, exposure_h: exposure, realisations,
            components, steps_per_period: steps, transient_periods: transient, record_periods: record,
            angle_deg: angle, split_fraction: split, wave_slope_coefficient: r, omega0_rad_s: omega0,
            phi_v_deg: phi_v, forcing_band: band, gust_kappa: kappa,
            ..SeasSpec::default()
        };
        let _ = spec.validate();
        if let Ok(plan) = spec.plan(SeasTarget::Model(&model), None) {
            prop_assert!(plan.len() <= capsize::spec::seas::MAX_CELLS);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// `HullSpec::build` with mutated box specs and wild numbers, and the
    /// `hull` restoring family on it.
    #[test]
    fn hulls(src in prop_oneof![box_source(), mutated("box:L=20,B=6,D=4")],
             rho in mostly(1.0, 1.03), units in prop_oneof![Just("m".to_string()), mutated("mm")],
             scale in mostly(0.5, 2.0), weld in prop::option::of(wild()),
             lost in prop::collection::vec(mutated("tank"), 0..2),
             volume in mostly(50.0, 400.0), kg in mostly(0.5, 4.0)) {
        let hull = HullSpec {
            source: src, rho, units, scale, weld_tol: weld, lost,
            ..HullSpec::new("")
        };
        let _ = hull.build();
        let loading = ShipLoading { mass_t: None, volume_m3: Some(volume), kg_m: kg, lcg_m: 0.0, tcg_m: 0.0 };
        let spec = ModelSpec {
            restoring: RestoringSpec::Hull { hull, loading, axis: capsize::ship::DEFAULT_AXIS },
            ..ModelSpec::default()
        };
        if let Ok(m) = spec.build() {
            no_nan("hull model", &m)?;
        }
    }

    /// `ShipFile::parse` of mutated ship files (characters or lines
    /// deleted, a number replaced by a wild one), then `ship_in` on those
    /// that parse.
    #[test]
    fn ship_files(k in 0usize..12, v in wild(), drop_line in prop::option::of(any::<prop::sample::Index>())) {
        let mut text = replace_number(&small_barge(), k, v);
        if let Some(i) = drop_line {
            let lines: Vec<&str> = text.lines().collect();
            let j = i.index(lines.len());
            text = lines.iter().enumerate().filter(|(n, _)| *n != j).map(|(_, l)| *l).collect::<Vec<_>>().join("\n");
        }
        if let Ok(file) = ShipFile::parse(&text, Path::new("ship.toml"))
            && let Ok(ship) = file.ship_in(Path::new("."), None)
        {
            no_nan("ship", &ship.restoring(capsize::ship::DEFAULT_AXIS).map(|r| r.gm_m).ok())?;
        }
    }

    /// Arbitrary character edits of the ship file.
    #[test]
    fn ship_file_bytes(edits in prop::collection::vec((any::<prop::sample::Index>(), any::<bool>(), any::<char>()), 1..4)) {
        let mut c: Vec<char> = small_barge().chars().collect();
        for (at, del, ch) in edits {
            let i = at.index(c.len());
            if del { c.remove(i); } else { c[i] = ch; }
        }
        let text: String = c.into_iter().collect();
        if let Ok(file) = ShipFile::parse(&text, Path::new("ship.toml")) {
            let _ = file.ship_in(Path::new("."), None);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// `SweepSpec::linspace` with wild ends and counts: finite values or a
    /// typed error.
    #[test]
    fn sweep_values(from in wild(), to in wild(), steps in prop_oneof![4 => 0usize..50, 1 => Just(2_000_000usize)]) {
        if let Ok(v) = SweepSpec::linspace(from, to, steps) {
            prop_assert_eq!(v.len(), steps);
            prop_assert!(v.iter().all(|x| x.is_finite()), "{from}, {to}, {steps} -> {v:?}");
        }
    }

    /// `seventh_order` and `check_gm_against_table` with wild numbers.
    #[test]
    fn seventh_and_gm_checks(a1 in wild(), a2 in wild(), gm in wild(),
                             heel in prop::collection::vec(wild(), 0..5),
                             gz in prop::collection::vec(wild(), 0..5)) {
        if let Ok(p) = seventh_order(a1, a2) {
            no_nan("seventh-order polynomial", &p)?;
        }
        let _ = check_gm_against_table(gm, &heel, &gz, "the table");
    }

    /// `IntegrityMapSpec::plan` with wild Ω and F lists (the sweep itself
    /// is not run).
    #[test]
    fn integrity_map_plans(model in run_model(),
                           omegas in prop_oneof![
                               prop::collection::vec(wild(), 0..3).prop_map(NumberList::Values),
                               mutated("0.6:1.2:0.3").prop_map(NumberList::Text),
                           ],
                           forcings in prop_oneof![
                               prop::collection::vec(wild(), 0..3).prop_map(NumberList::Values),
                               mutated("0:0.1:0.05").prop_map(NumberList::Text),
                           ]) {
        let spec = IntegrityMapSpec { grid: BasinSpec::with_grid(4), omegas, forcings };
        if let Ok(plan) = spec.plan(&model) {
            prop_assert!(plan.omegas.iter().chain(&plan.forcings).all(|x| x.is_finite()));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// `OneHarmonicSpec::run` with wild x0_max, points and Ω search range.
    #[test]
    fn one_harmonic(model in run_model(), x0 in mostly(0.1, 0.99), n in count(20),
                    lo in mostly(0.2, 1.0), hi in mostly(1.0, 2.0)) {
        let spec = OneHarmonicSpec { x0_max: x0, n, omega_lo: lo, omega_hi: hi };
        if let Ok(r) = spec.run(&model) {
            no_nan("one-harmonic loci", &r)?;
        }
    }

    /// `HydrostaticsSpec::run` and `GzSpec::run` on a small box with wild
    /// waterplanes, KG, ρ, heels and initial trim.
    #[test]
    fn hull_commands(draft in prop::option::of(mostly(0.5, 3.5)),
                     drafts in prop::option::of(prop::collection::vec(mostly(0.5, 3.5), 0..3)),
                     ends in prop::option::of((mostly(0.5, 3.5), mostly(0.5, 3.5))),
                     perp in prop::option::of([mostly(-10.0, 0.0), mostly(0.0, 10.0)]),
                     heel in mostly(-30.0, 30.0), trim in mostly(-5.0, 5.0),
                     kg in prop::option::of(mostly(0.5, 3.0)), stations in count(12),
                     rho in mostly(1.0, 1.03),
                     heels in prop::collection::vec(mostly(0.0, 90.0), 0..4),
                     theta0 in prop::option::of(mostly(-5.0, 5.0)),
                     volume in mostly(50.0, 400.0),
                     kg_load in mostly(0.5, 3.0)) {
        let hull = HullSpec::new("box:L=20,B=6,D=4").build().map_err(|e| TestCaseError::fail(e.to_string()))?;
        let spec = HydrostaticsSpec {
            draft_m: draft, drafts_m: drafts, draft_aft_m: ends.map(|e| e.0), draft_fwd_m: ends.map(|e| e.1),
            perpendiculars_m: perp, heel_deg: heel, trim_deg: trim, kg_m: kg, stations, rho,
        };
        if let Ok(t) = spec.run(&hull) {
            no_nan("hydrostatics", &t)?;
        }
        let loading = ShipLoading { mass_t: None, volume_m3: Some(volume), kg_m: kg_load, lcg_m: 0.0, tcg_m: 0.0 };
        if let Ok(load) = loading.loading(rho) {
            let gz = GzSpec { heels_deg: heels, initial_trim_deg: theta0, ..GzSpec::default() };
            if let Ok(c) = gz.run(&hull, &load, rho) {
                no_nan("GZ curve", &c)?;
            }
        }
    }
}

/// Regression (found by `sweep_values`): finite ends so far apart that
/// (b − a)·i overflows, `linspace(f64::MAX, 1e300, 3)` and
/// `linspace(0, f64::MAX, 3)`, gave ±∞ among the values; refused now.
#[test]
fn regression_linspace_of_an_overflowing_span_is_refused() {
    assert!(SweepSpec::linspace(f64::MAX, 1e300, 3).is_err());
    assert!(SweepSpec::linspace(0.0, f64::MAX, 3).is_err());
    assert!(SweepSpec::linspace(-f64::MAX, f64::MAX, 2).is_err());
    // Ends of the same sign near the limit still work, exactly.
    let v = SweepSpec::linspace(f64::MAX / 2.0, f64::MAX, 2).unwrap();
    assert_eq!(v, vec![f64::MAX / 2.0, f64::MAX]);
}

/// Regression (found by `melnikov`): an Ω grid from Ω = f64::MIN_POSITIVE,
/// whose Ω² underflows to 0, gave Ak = 0/0 = NaN on the escape equation
/// unforced and undamped; refused now, and an ordinary grid still runs.
#[test]
fn regression_melnikov_at_an_underflowing_omega_is_refused() {
    let model = ModelSpec {
        zeta: 0.0,
        forcing: 0.0,
        omega: 0.3,
        ..ModelSpec::default()
    }
    .build()
    .unwrap();
    let spec = MelnikovSpec {
        omega_min: f64::MIN_POSITIVE,
        omega_max: 1.0,
        points: 2,
        ..MelnikovSpec::default()
    };
    assert!(spec.run(&model).is_err());
    let given = MelnikovSpec {
        omegas: Some(vec![5e-324, 0.5]),
        ..MelnikovSpec::default()
    };
    assert!(given.run(&model).is_err());
    let ok = MelnikovSpec {
        omega_min: 0.5,
        omega_max: 1.0,
        points: 3,
        ..MelnikovSpec::default()
    };
    let r = ok.run(&model).unwrap();
    assert!(r.curve.iter().all(|p| p.ak.is_finite() && p.f.is_finite()));
}

/// Regression (found by `basins`): a window of finite ends whose area
/// overflows, ẋ in [−1.2, f64::MAX], gave GIM = NaN (0·∞ areas); refused
/// now, and the same window with ẋ in [−1.2, 1.2] still runs.
#[test]
fn regression_a_basin_window_of_infinite_area_is_refused() {
    let model = ModelSpec {
        zeta: 0.0,
        forcing: 0.0,
        omega: 0.3,
        ..ModelSpec::default()
    }
    .build()
    .unwrap();
    let mut grid = BasinSpec {
        x_range: [-0.04, 27.25],
        v_range: [-1.2, f64::MAX],
        nx: 1,
        nv: 1,
        cycles: 1,
        steps_per_cycle: 4,
        ..BasinSpec::with_grid(1)
    };
    assert!(grid.options().is_err());
    assert!(grid.run(&model, Monitor::none()).is_err());
    grid.v_range = [-1.2, 1.2];
    grid.options().unwrap();
}

/// Regression (found by `hull_commands`): the GZ curve of a box at a
/// displacement volume of f64::MIN_POSITIVE m³ returned `bmt_m: Some(NaN)`
/// (BM_T of a vanishing waterplane and volume); a volume below
/// `MIN_VOLUME_FRACTION` of the hull's is refused now.
#[test]
fn regression_gz_of_a_tiny_volume_is_refused() {
    let hull = HullSpec::new("box:L=20,B=6,D=4").build().unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(f64::MIN_POSITIVE),
        kg_m: 0.5,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    let load = loading.loading(1.0).unwrap();
    let gz = GzSpec {
        heels_deg: vec![51.15],
        initial_trim_deg: Some(0.0),
        ..GzSpec::default()
    };
    assert!(gz.run(&hull, &load, 1.0).is_err());
}
