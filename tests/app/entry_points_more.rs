//! More public entry points of the request layer, called with wild numbers
//! as in [`crate::entry_points`]: the capsize diagram (`LociSpec::run`),
//! one wedge (`WedgeSpec`), the two-parameter loci (`TwoParameterSpec`), a
//! ship in waves (`WavesSpec`) and its parametric basin (`ParamBasinSpec`),
//! the `[sgisc]` inputs and the assessments they drive (with dead ship's
//! direct assessment), and one sea state of a seas plan (`SeasPlan::cell`).
//! Each returns `Ok` or a typed `Err`, never panics, and an `Ok` result
//! carries no NaN. Sizes (grids, periods, hours, realisations) are drawn
//! small or hostile (refused), so that no case runs long.

use std::path::Path;
use std::sync::OnceLock;

use capsize::in_wave::basin::parametric_basin;
use capsize::roll::basin::Monitor;
use capsize::roll::escape::EscapeOptions;
use capsize::roll::seas::Synthesis;
use capsize::seas::SeasMethod;
use capsize::sgisc::dead_ship::{self, direct};
use capsize::sgisc::{self, Context, FailureMode, Level};
use capsize::spec::seas::{SeasTarget, SpectrumChoice};
use capsize::spec::sgisc::{DirectDeadShip, Propeller, SgiscSection};
use capsize::spec::{LociSpec, ParamBasinSpec, SeasSpec, TwoParameterSpec, WavesSpec, WedgeSpec};
use capsize::{Ship, ShipFile};
use proptest::prelude::*;

use crate::entry_points::{count, mutated, no_nan, run_model, small_barge};
use crate::wild::wild;

/// A hostile number for a size (a duration, a step, a count of hours):
/// zero, negative, tiny, huge, infinite or NaN, each either refused or
/// cheap (never a long run, unlike a moderate wild value).
fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(-1.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        Just(f64::MAX),
    ]
}

/// A size in `lo..hi` most of the time, else a [`hostile`] one.
fn size(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![9 => lo..hi, 1 => hostile()]
}

/// A plausible value in `lo..hi` nine times in ten, else a wild one (the
/// specs here have many fields: so that a good share of the cases has all
/// of them plausible and reaches the computation).
fn often(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![9 => lo..hi, 1 => wild()]
}

/// `Some` of `v` four times in five, else `None`.
fn mostly_some<T: std::fmt::Debug>(
    v: impl Strategy<Value = T>,
) -> impl Strategy<Value = Option<T>> {
    prop::option::weighted(0.8, v)
}

/// A wedge method: the one-harmonic or a few-harmonic balance, shooting,
/// the simulation, or a mutated name.
fn method() -> impl Strategy<Value = String> {
    prop_oneof![
        9 => prop::sample::select(vec!["hb", "hb-2", "hb-3", "shooting"]).prop_map(String::from),
        1 => mutated("hb-2"),
    ]
}

/// A count in `lo..hi` most of the time, else one below `lo` (refused).
fn sized(lo: usize, hi: usize) -> impl Strategy<Value = usize> {
    prop_oneof![9 => lo..hi, 1 => 0..lo]
}

/// A list of 1 or 2 values of `v` most of the time, else an empty one.
fn some_of(v: impl Strategy<Value = f64>) -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![9 => prop::collection::vec(v, 1..3), 1 => Just(vec![])]
}

/// Ω lists: a few plausible or wild values.
fn omegas() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(often(0.5, 1.3), 0..4)
}

fn wedge_spec() -> impl Strategy<Value = WedgeSpec> {
    (
        method(),
        often(0.1, 0.6),
        often(0.8, 1.5),
        prop::option::of(often(10.0, 80.0)),
    )
        .prop_map(|(method, f_max, max_amplitude, phi_v_deg)| WedgeSpec {
            method,
            f_max,
            max_amplitude,
            phi_v_deg,
        })
}

/// The escape simulation's options, small: at most a dozen F steps of a
/// few periods each, or refused.
fn escape_options() -> impl Strategy<Value = EscapeOptions> {
    (
        (size(0.0, 0.1), size(0.05, 0.3), size(0.1, 0.6)),
        (0usize..4, prop_oneof![9 => 16usize..20, 1 => 0usize..16]),
        (size(1e-4, 1e-2), size(0.01, 0.1), size(1e-6, 1e-4)),
        (size(1e-8, 1e-5), size(1e-10, 1e-7)),
    )
        .prop_map(
            |(
                (f_start, f_step, f_max),
                (transient_periods, sample_periods),
                (refine_tol, jump_tol, period_tol),
                (rtol, atol),
            )| EscapeOptions {
                f_start,
                f_step,
                f_max,
                transient_periods,
                sample_periods,
                refine_tol,
                jump_tol,
                period_tol,
                rtol,
                atol,
            },
        )
}

/// A tiny box barge (20 × 6 × 4 m, d = 2 m) at KG = 2.2 m (GM = 0.3 m;
/// at 90° GZ = D/2 − KG < 0, so that its curve vanishes) with its roll
/// particulars, for the waves and the parametric basin (built once).
fn rolling_barge() -> &'static Ship {
    static SHIP: OnceLock<Ship> = OnceLock::new();
    SHIP.get_or_init(|| {
        let barge = small_barge().replace("kg_m = 2\n", "kg_m = 2.2\n");
        assert!(barge.contains("kg_m = 2.2\n"), "{barge}");
        let text = format!("{barge}\n{}", crate::common::ROLL);
        ShipFile::parse(&text, Path::new("ship.toml"))
            .and_then(|f| f.ship_in(Path::new("."), None))
            .expect("the rolling barge builds")
    })
}

fn waves_spec() -> impl Strategy<Value = WavesSpec> {
    (
        (
            often(0.0, 0.1),
            prop::option::of(often(10.0, 40.0)),
            often(0.0, 360.0),
            some_of(often(0.0, 10.0)),
            some_of(often(0.0, 360.0)),
        ),
        (often(40.0, 90.0), often(15.0, 30.0), sized(4, 5)),
        (
            sized(1, 3),
            sized(2, 4),
            prop::option::of([often(1.0, 3.0), often(3.0, 8.0)]),
        ),
        (
            sized(1, 3),
            0usize..12,
            prop_oneof![9 => Just(2usize), 1 => 0usize..6],
            prop::option::weighted(0.2, 0usize..40),
            any::<bool>(),
        ),
    )
        .prop_map(
            |(
                (steepness, wavelength_m, heading_deg, speeds_kn, headings_deg),
                (max_heel_deg, heel_step_deg, crests),
                (chart_heights, chart_periods, te_range_s),
                (
                    amplitude_heights,
                    transient_periods,
                    measure_periods,
                    panels_per_wavelength,
                    smith,
                ),
            )| WavesSpec {
                steepness,
                wavelength_m,
                heading_deg,
                speeds_kn,
                headings_deg,
                max_heel_deg,
                heel_step_deg,
                crests,
                chart_heights,
                chart_periods,
                te_range_s,
                amplitude_heights,
                transient_periods,
                measure_periods,
                panels_per_wavelength,
                smith,
                ..WavesSpec::default()
            },
        )
}

/// The `[sgisc]` tables around the tiny barge: windage, bilge, roll and
/// bilge keels (what dead ship's Level 2 and the direct assessment need).
fn sgisc_barge() -> String {
    format!(
        "{}\n[wind]\nprofile = {{ kind = \"area\", area_m2 = 40.0, centroid_z_m = 5.0 }}\n\
         [weather]\nbilge = {{ kind = \"round\" }}\n{}\
         [bilge_keels]\nlength_m = 8.0\nbreadth_m = 0.2\n",
        small_barge(),
        crate::common::ROLL
    )
}

fn propeller() -> impl Strategy<Value = Propeller> {
    (
        often(0.5, 2.0),
        some_of(often(-0.5, 0.5)),
        often(0.0, 0.3),
        often(0.0, 0.3),
    )
        .prop_map(
            |(diameter_m, kt, thrust_deduction, wake_fraction)| Propeller {
                diameter_m,
                kt,
                thrust_deduction,
                wake_fraction,
            },
        )
}

/// Dead ship's direct assessment, small: a cell or two of minutes to an
/// hour, or refused.
fn direct_dead_ship() -> impl Strategy<Value = DirectDeadShip> {
    (
        prop::option::of(0usize..3),
        prop::option::of(often(0.5, 1.0)),
        prop::option::of(size(0.01, 0.5)),
        prop::option::of(any::<u64>()),
        prop::option::of(count(200)),
        prop::option::of(0usize..60),
    )
        .prop_map(
            |(cells, coverage, hours, seed, components, steps_per_period)| DirectDeadShip {
                cells,
                coverage,
                hours,
                seed,
                components,
                steps_per_period,
            },
        )
}

fn sgisc_section() -> impl Strategy<Value = SgiscSection> {
    (
        (
            prop::option::of(often(2.0, 15.0)),
            prop::option::of(often(15.0, 25.0)),
            prop::option::of(often(1.0, 3.5)),
            any::<bool>(),
            any::<bool>(),
        ),
        (
            prop::collection::vec(
                [often(-10.0, 10.0), often(-3.0, 3.0), often(0.0, 8.0)],
                0..2,
            ),
            prop::collection::vec([often(0.0, 8.0), often(0.0, 100.0)], 0..4),
            prop::option::of(propeller()),
        ),
        (
            prop::option::of(prop::collection::vec(often(100.0, 400.0), 0..3)),
            prop::option::weighted(0.2, prop::collection::vec(0u8..4, 0..3)),
            prop::option::of(often(0.01, 0.1)),
            prop::option::of(direct_dead_ship()),
        ),
    )
        .prop_map(
            |(
                (service_speed_kn, length_m, draught_full_m, passenger, sharp_bilge),
                (crew_locations, resistance, propeller),
                (limiting_displacements_t, limiting_levels, limiting_tolerance_m, direct),
            )| SgiscSection {
                service_speed_kn,
                length_m,
                draught_full_m,
                passenger,
                sharp_bilge,
                scatter: None,
                crew_locations,
                resistance,
                propeller,
                limiting_kg: Some(false),
                limiting_displacements_t,
                limiting_levels,
                limiting_tolerance_m,
                direct_dead_ship: direct,
            },
        )
}

fn seas_methods() -> impl Strategy<Value = Vec<SeasMethod>> {
    prop::sample::subsequence(
        vec![
            SeasMethod::BruteForce,
            SeasMethod::SplitTime,
            SeasMethod::Flux,
        ],
        0..=3,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    /// `LociSpec::run`: the capsize diagram on a few Ω with wild ranges,
    /// methods, F_max, escape amplitude, seeds, φ_v, simulation and
    /// tolerance.
    #[test]
    fn loci(model in run_model(), lo in often(0.5, 1.0), hi in often(1.0, 1.3), points in sized(2, 5),
            methods in prop::collection::vec(prop_oneof![
                9 => prop::sample::select(vec!["hb", "hb-2", "hb-3"]).prop_map(String::from),
                1 => mutated("hb-2"),
                1 => Just("simulation".to_string()),
            ], 0..3),
            f_max in often(0.1, 0.6), max_amplitude in often(0.8, 1.5),
            two_parameter in prop::bool::weighted(0.1),
            seeds in prop_oneof![9 => 0usize..3, 1 => Just(101usize)],
            phi_v in prop::option::of(often(10.0, 80.0)), simulation in escape_options(),
            tolerance in often(0.01, 0.1)) {
        let spec = LociSpec {
            omega_min: lo, omega_max: hi, points, methods, f_max, max_amplitude, two_parameter,
            seeds, phi_v_deg: phi_v, simulation, disagreement_tolerance: tolerance,
        };
        if let Ok(d) = spec.run(&model) {
            no_nan("capsize diagram", &d)?;
        }
    }

}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// `WedgeSpec::run` along wild Ω.
    #[test]
    fn wedge(model in run_model(), spec in wedge_spec(), omegas in omegas()) {
        if let Ok(r) = spec.run(&model, &omegas) {
            no_nan("wedge", &r)?;
        }
    }

    /// `TwoParameterSpec::run` from wild seeds over a wild Ω range and step.
    #[test]
    fn two_parameter(model in run_model(), wedge in wedge_spec(), lo in often(0.5, 1.0),
                     hi in often(1.0, 1.3), h_max in often(0.01, 0.05), seeds in omegas()) {
        let spec = TwoParameterSpec { wedge, omega_min: lo, omega_max: hi, h_max };
        if let Ok(r) = spec.run(&model, &seeds) {
            no_nan("two-parameter loci", &r)?;
        }
    }

    /// `SeasPlan::cell` on the scaled model: one sea state (or a flat
    /// band) with few, short realisations, and a sea state past the plan's.
    #[test]
    fn seas_cells(model in run_model(), spectrum in 0u8..3,
                  hs in often(0.5, 10.0), period in often(3.0, 15.0), gamma in often(1.0, 7.0),
                  exposure in often(0.1, 10.0), realisations in count(3), components in count(30),
                  steps in sized(4, 30), transient in size(0.0, 5.0), record in size(1.0, 30.0),
                  angle in prop::option::of(often(10.0, 80.0)), split in often(0.0, 1.0),
                  methods in seas_methods(), omega0 in mostly_some(often(0.2, 1.5)),
                  phi_v in prop::option::of(often(10.0, 80.0)),
                  band in prop::option::of([often(0.2, 1.0), often(1.0, 3.0), often(1e-3, 0.05)]),
                  fft in any::<bool>(), seed in any::<u64>()) {
        let spec = SeasSpec {
            spectrum: [SpectrumChoice::Ittc, SpectrumChoice::PiersonMoskowitz, SpectrumChoice::Jonswap][spectrum as usize],
            hs_m: vec![hs], tz_s: vec![period], tp_s: vec![period], gamma, exposure_h: exposure,
            seed, realisations, components, steps_per_period: steps, transient_periods: transient,
            record_periods: record, angle_deg: angle, split_fraction: split, methods,
            omega0_rad_s: omega0, phi_v_deg: phi_v, forcing_band: band,
            synthesis: if fft { Synthesis::Fft } else { Synthesis::Phasors },
            ..SeasSpec::default()
        };
        if let Ok(plan) = spec.plan(SeasTarget::Model(&model), None) {
            prop_assert!(plan.cell(plan.len(), None).is_err());
            if let Ok(c) = plan.cell(0, None) {
                no_nan("sea state", &c)?;
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// `WavesSpec::run` on the tiny rolling barge with wild steepness,
    /// wave length, headings, speeds, heels and grids.
    #[test]
    fn waves(spec in waves_spec()) {
        if let Ok(r) = spec.run(rolling_barge()) {
            no_nan("ship in waves", &r)?;
        }
    }

    /// `parametric_basin` (`ParamBasinSpec`) on the tiny rolling barge: a
    /// few cells of a few encounter periods, with wild heights, speeds,
    /// crest phases and windows.
    #[test]
    fn parametric_basins(waves in waves_spec(), height in prop::option::of(often(0.0, 2.0)),
                         speed in often(0.0, 10.0), phase in wild(),
                         roll in prop::option::of([often(-60.0, 0.0), often(0.0, 60.0)]),
                         rate in prop::option::of([often(-20.0, 0.0), often(0.0, 20.0)]),
                         nx in sized(1, 4), nv in sized(1, 4),
                         cycles in prop_oneof![9 => 1u32..3, 1 => Just(0u32)], steps in sized(4, 40)) {
        let basin = ParamBasinSpec {
            height_m: height, speed_kn: speed, crest_phase_deg: phase, roll_deg: roll,
            roll_rate_deg_s: rate, nx, nv, cycles, steps_per_cycle: steps,
        };
        if let Ok(b) = parametric_basin(rolling_barge(), &waves, &basin, Monitor::none()) {
            no_nan("parametric basin", &b)?;
        }
    }

    /// The `[sgisc]` table with wild values: its check, every mode at one
    /// level on the tiny barge, and one cell of dead ship's direct
    /// assessment when it is planned.
    #[test]
    fn sgisc_sections(section in sgisc_section(), mode in 0usize..5, two in any::<bool>()) {
        let _ = section.check();
        let mut file = ShipFile::parse(&sgisc_barge(), Path::new("ship.toml"))
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        file.sgisc = Some(section);
        if let Ok(ctx) = Context::new(&file, Path::new("."), None) {
            let level = if two { Level::Two } else { Level::One };
            if let Ok(r) = sgisc::assess_level(&ctx, FailureMode::ALL[mode], level) {
                no_nan("level result", &r)?;
            }
            if let Ok((m, Ok(plan))) = dead_ship::assess_planned(&ctx) {
                no_nan("dead ship", &m)?;
                if !plan.jobs.is_empty()
                    && let Ok(cell) = direct::run_cell(&plan, 0)
                {
                    no_nan("direct cell", &cell)?;
                }
            }
        }
    }
}

/// Regression (found by `loci`): the diagram of the escape equation with
/// no method echoed `simulation.period_tol: NaN` in its options, the
/// simulation's options being checked only when it ran; they are checked
/// always now (and its f_max, which the diagram's replaces, is finite),
/// and the default simulation options still run.
#[test]
fn regression_a_diagram_refuses_bad_simulation_options_unasked() {
    let model = capsize::spec::ModelSpec {
        zeta: 0.0,
        forcing: 0.0,
        omega: 0.3,
        ..capsize::spec::ModelSpec::default()
    }
    .build()
    .unwrap();
    let ok = LociSpec {
        omega_min: 0.5,
        omega_max: 1.0,
        points: 2,
        methods: vec![],
        f_max: 0.1,
        ..LociSpec::default()
    };
    let d = ok.run(&model).unwrap();
    assert!(!format!("{d:?}").contains("NaN"));
    for bad in [
        EscapeOptions {
            period_tol: f64::NAN,
            ..EscapeOptions::default()
        },
        EscapeOptions {
            f_max: f64::NAN,
            ..EscapeOptions::default()
        },
        EscapeOptions {
            sample_periods: 0,
            ..EscapeOptions::default()
        },
    ] {
        let spec = LociSpec {
            simulation: bad,
            ..ok.clone()
        };
        assert!(
            matches!(
                spec.run(&model),
                Err(capsize::CapsizeError::InvalidParameter { .. } | capsize::CapsizeError::Roll(_))
            ),
            "{spec:?}"
        );
    }
}

/// The plain inputs of the proptests above are accepted, so that the `Ok`
/// branches they check are reached: a small diagram, wedge and loci, a ship
/// in waves and its basin on small grids, every mode of the `[sgisc]`
/// barge at both levels, and a short sea state.
#[test]
fn the_plain_inputs_are_accepted() {
    let model = capsize::spec::ModelSpec::default().build().unwrap();
    let loci = LociSpec {
        points: 3,
        methods: vec!["hb".into()],
        ..LociSpec::default()
    };
    assert_eq!(loci.run(&model).unwrap().wedges.len(), 1);
    let w = WedgeSpec::default().run(&model, &[0.8, 0.9, 1.0]).unwrap();
    assert_eq!(w.wedge.points.len(), 3);
    TwoParameterSpec::default().run(&model, &[0.9]).unwrap();
    let waves = WavesSpec {
        wavelength_m: Some(20.0),
        speeds_kn: vec![4.0],
        headings_deg: vec![180.0],
        max_heel_deg: 90.0,
        heel_step_deg: 15.0,
        crests: 4,
        chart_heights: 1,
        chart_periods: 2,
        amplitude_heights: 1,
        transient_periods: 4,
        measure_periods: 2,
        ..WavesSpec::default()
    };
    waves.run(rolling_barge()).unwrap();
    let basin = ParamBasinSpec {
        speed_kn: 4.0,
        nx: 2,
        nv: 2,
        cycles: 2,
        steps_per_cycle: 8,
        ..ParamBasinSpec::default()
    };
    let b = parametric_basin(rolling_barge(), &waves, &basin, Monitor::none()).unwrap();
    assert_eq!(b.basin.upright.len(), 4);
    let file = ShipFile::parse(&sgisc_barge(), Path::new("ship.toml")).unwrap();
    let ctx = Context::new(&file, Path::new("."), None).unwrap();
    for mode in FailureMode::ALL {
        for level in [Level::One, Level::Two] {
            sgisc::assess_level(&ctx, mode, level).unwrap();
        }
    }
    let (_, plan) = dead_ship::assess_planned(&ctx).unwrap();
    assert!(plan.is_ok(), "{plan:?}");
    let seas = SeasSpec {
        realisations: 2,
        components: 20,
        record_periods: 20.0,
        transient_periods: 2.0,
        omega0_rad_s: Some(0.5),
        phi_v_deg: Some(50.0),
        ..SeasSpec::default()
    };
    let plan = seas.plan(SeasTarget::Model(&model), None).unwrap();
    assert_eq!(plan.len(), 1);
    plan.cell(0, None).unwrap();
}
