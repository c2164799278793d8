//! The integrity criterion of issue #14 against the single-point route of
//! `capsize integrity` (the roll crate's `integrity_sweep`), its threshold
//! refused outside (0, 1], and its place in maps, optima and the report.

use capsize::design::integrity::{
    IntegrityOmegas, IntegrityOptions, integrity_threshold, interpolate,
};
use capsize::design::{DesignCriterion, DesignMapOptions, DesignOptions, design, design_scores};
use capsize::roll::Model;
use capsize::roll::basin::Monitor;
use capsize::roll::integrity::{IntegrityPoint, integrity_sweep};
use capsize::roll::melnikov::Melnikov;
use capsize::roll::ship::wave_slope;

/// The sweep `capsize integrity --model seventh --a1 --a2 --zeta --omega
/// --forcing F1,F2,… --nx --nv --x-range --v-range` runs.
fn single_point(
    model: &Model,
    omega: f64,
    fs: &[f64],
    io: &IntegrityOptions,
) -> Vec<IntegrityPoint> {
    let mut out = Vec::new();
    integrity_sweep(
        model,
        &[omega],
        fs,
        &io.basin_options().unwrap(),
        Monitor::none(),
        &|_, _| false,
        &mut |p| {
            out.push(p);
            Ok(())
        },
    )
    .unwrap();
    out
}

#[test]
fn the_integrity_criterion_agrees_bit_for_bit_with_the_single_point_command() {
    let io = IntegrityOptions::default();
    let opts = DesignOptions {
        map: DesignMapOptions {
            one_harmonic: false,
            ..DesignMapOptions::default()
        },
        integrity: Some(io.clone()),
        ..DesignOptions::default()
    };
    let (a1, a2) = (1.5, 1.0);
    let s = design_scores(a1, a2, &opts).unwrap();
    // The CLI's model (its own F and Ω are replaced per point).
    let model = Model::seventh_order(a1, a2, opts.map.zeta, 0.3, 0.9).unwrap();
    let phi_v = opts.map.phi_v_deg.to_radians();
    let c1 = Melnikov::new(&model)
        .unwrap()
        .criterion1(opts.map.omega_min, opts.map.omega_max, phi_v)
        .unwrap();
    // Evaluated at the Ω of the Melnikov minimum.
    let omega = s.integrity_omega.expect("an Ω");
    assert_eq!(omega.to_bits(), c1.omega_ak.to_bits());
    let t = integrity_threshold(&model, omega, phi_v, &io).unwrap();
    let (lo, hi) = t.bracket.expect("a cliff below f_max");
    let (g_lo, g_hi) = t.gim_bracket.unwrap();
    // Every GIM the search used is the single-point command's, bit for bit.
    let fs: Vec<f64> = t.evaluated.iter().map(|e| e.0).collect();
    let pts = single_point(&model, omega, &fs, &io);
    for (e, p) in t.evaluated.iter().zip(&pts) {
        assert_eq!(e.1.to_bits(), p.gim.to_bits(), "F = {}", e.0);
    }
    let sp = single_point(&model, omega, &[0.0, lo, hi], &io);
    assert_eq!(sp[0].gim, 1.0);
    assert_eq!(sp[1].gim.to_bits(), g_lo.to_bits());
    assert_eq!(sp[2].gim.to_bits(), g_hi.to_bits());
    // The bracket straddles the threshold, bisected 4 times from a step of
    // the factor 1.5 (hi/lo − 1 ≤ 0.5/16 up to rounding).
    assert!(g_lo >= io.threshold && g_hi < io.threshold, "{g_lo} {g_hi}");
    assert!(hi > lo && hi / lo - 1.0 <= 0.5 / 16.0 + 1e-12, "{lo} {hi}");
    // Above the Melnikov threshold, as erosion starts at the tangency.
    assert!(lo >= t.f_melnikov);
    // The value from the single-point GIMs.
    let f = interpolate(lo, hi, sp[1].gim, sp[2].gim, io.threshold);
    assert!(f >= lo && f <= hi);
    let ak = wave_slope(f, omega, phi_v);
    assert_eq!(s.integrity_ak_min.map(f64::to_bits), Some(ak.to_bits()));
    assert_eq!(t.ak.map(f64::to_bits), Some(ak.to_bits()));
    assert_eq!(t.basins, 1 + t.evaluated.len());
}

#[test]
fn a_threshold_outside_zero_one_is_a_clear_error() {
    for g in [0.0, -0.5, 1.5, f64::NAN] {
        let opts = DesignOptions {
            integrity: Some(IntegrityOptions {
                threshold: g,
                ..IntegrityOptions::default()
            }),
            ..DesignOptions::default()
        };
        let e = opts.check().unwrap_err().to_string();
        assert!(e.contains("threshold") && e.contains("(0, 1]"), "{g}: {e}");
        assert!(design_scores(1.5, 1.0, &opts).is_err());
    }
}

#[test]
fn the_integrity_criterion_joins_the_maps_optima_and_report() {
    let opts = DesignOptions {
        map: DesignMapOptions {
            grid: 3,
            omega_points: 5,
            method: "hb-3".into(),
            one_harmonic: false,
            max_iters: 2,
            ..DesignMapOptions::default()
        },
        integrity: Some(IntegrityOptions {
            grid: 31,
            cycles: 8,
            omegas: IntegrityOmegas::List(vec![0.8, 1.0]),
            ..IntegrityOptions::default()
        }),
        ..DesignOptions::default()
    };
    let d = design(&opts).unwrap();
    assert_eq!(d.optima.len(), 5);
    let c = DesignCriterion::enabled(&opts);
    assert_eq!(c[4], DesignCriterion::IntegrityMin);
    let o = d.optima[4].as_ref().expect("an integrity optimum");
    assert!(o.value >= o.map_value);
    // The map's value is the minimum over the listed Ω.
    let best = d
        .map
        .scores
        .iter()
        .flatten()
        .filter_map(|s| s.integrity_ak_min)
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(best, o.map_value);
    for s in d.map.scores.iter().flatten() {
        let w = s.integrity_omega.unwrap();
        assert!(w == 0.8 || w == 1.0, "{w}");
    }
    let r = d.report("test");
    assert!(r.contains("integrity_min"), "{r}");
    // Without the option: four criteria and no integrity values.
    let off = DesignOptions {
        integrity: None,
        ..opts
    };
    assert_eq!(DesignCriterion::enabled(&off).len(), 4);
    let s = design_scores(1.5, 1.0, &off).unwrap();
    assert!(s.integrity_ak_min.is_none() && s.integrity_omega.is_none());
}
