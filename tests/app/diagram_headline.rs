//! The diagram says what it found: the headline names the lowest capsize
//! boundary (the simulated escape where it was computed), a wedge that is
//! not capsize says so in its row, nothing asked for disappears without a
//! reason, a hull's upright GZ is exactly zero, and waves the sea cannot
//! hold are marked.

use capsize::diagram::{BoundaryStatus, Measure};
use capsize::hydro::{Axis, Hull};
use capsize::roll::{Damping, Forcing, Model, Restoring};
use capsize::waves::{BREAKING_STEEPNESS, Unrealisable, WAVE_PERIOD_RANGE_S, WaveScale};
use capsize::{DiagramOptions, Ship, ShipLoading, capsize_diagram};
use std::f64::consts::TAU;

/// A wide barge 120 × 20 × 10 m at T = 6 m, GM_T = 1.31 m: GZ/φ rises up to
/// deck-edge immersion at 21.8°, then falls (stiffening, then softening).
fn barge() -> (Ship, capsize::restoring::ShipRestoring, Model) {
    let hull = Hull::from_spec_or_path("box:L=120,B=20,D=10").unwrap();
    let loading = ShipLoading {
        mass_t: None,
        volume_m3: Some(14400.0),
        kg_m: 7.25,
        lcg_m: 0.0,
        tcg_m: 0.0,
    };
    let ship = Ship::new(hull, "barge", 1.025, loading).unwrap();
    let r = ship.restoring(Axis::Fixed).unwrap();
    let model = Model::new(
        Restoring::Tabulated(r.curve.clone()),
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap();
    (ship, r, model)
}

fn opts(methods: &[&str]) -> DiagramOptions {
    DiagramOptions {
        omega_min: 1.05,
        omega_max: 1.15,
        points: 3,
        methods: methods.iter().map(|s| s.to_string()).collect(),
        f_max: 0.6,
        ..DiagramOptions::default()
    }
}

#[test]
fn the_headline_of_a_stiffening_then_softening_hull_names_the_simulated_escape() {
    let (_, r, model) = barge();
    // A hull's upright GZ is its equilibrium's, exactly zero.
    assert_eq!(r.table.gz_m[0], 0.0);
    let d = capsize_diagram(&model, &opts(&["hb-7", "simulation"])).unwrap();
    // The Melnikov curve is there (the box's GZ(0) was rounding before).
    assert!(d.melnikov.is_some(), "{:?}", d.omitted);
    assert!(d.omitted.is_empty(), "{:?}", d.omitted);
    let sim = d.simulated.as_ref().unwrap();
    for measure in [Measure::F, Measure::Ak] {
        let c = d.capsize_boundary(measure).expect("a capsize boundary");
        assert_eq!(c.source, "simulated escape");
        assert_eq!(c.status, BoundaryStatus::Simulated, "{}", c.note);
        // It is the lowest simulated grid point, found independently here.
        let key = |o: f64, f: f64| match measure {
            Measure::F => f,
            Measure::Ak => f / (o * o),
        };
        let low = sim
            .points
            .iter()
            .filter_map(|p| p.f_escape.map(|f| (p.omega, f)))
            .min_by(|a, b| key(a.0, a.1).total_cmp(&key(b.0, b.1)))
            .unwrap();
        assert_eq!((c.omega, c.f), (Some(low.0), Some(low.1)));
        // The wedge's row is there, and says it is not capsize: the motion
        // from rest escapes only well above it.
        let w = d
            .headline
            .iter()
            .find(|h| h.measure == measure && h.source == "hb-7: wedge")
            .unwrap();
        assert_eq!(w.status, BoundaryStatus::NotCapsize, "{}", w.note);
        assert!(w.note.contains("not a capsize boundary"), "{}", w.note);
        let (fs, fw) = (c.f.unwrap(), w.f.unwrap());
        assert!(fs > 2.0 * fw, "escape {fs} against the wedge {fw}");
    }
    // Without the simulation the wedge heads the table, flagged unchecked.
    let d = capsize_diagram(&model, &opts(&["hb-7"])).unwrap();
    let c = d.capsize_boundary(Measure::F).unwrap();
    assert_eq!(
        (c.source.as_str(), c.status),
        ("hb-7: wedge", BoundaryStatus::Unchecked)
    );
    assert!(c.note.contains("no simulation"), "{}", c.note);
}

#[test]
fn a_melnikov_curve_that_cannot_be_computed_is_named_with_its_reason() {
    // R = x + x³ hardens: no saddle, no separatrix, no Melnikov threshold.
    let model = Model::new(
        Restoring::Polynomial(capsize::roll::Polynomial::new(vec![0.0, 1.0, 0.0, 1.0]).unwrap()),
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .unwrap();
    let o = DiagramOptions {
        phi_v_deg: Some(50.0),
        f_max: 0.05,
        ..opts(&["hb"])
    };
    let d = capsize_diagram(&model, &o).unwrap();
    assert!(d.melnikov.is_none());
    let mel = d
        .omitted
        .iter()
        .find(|o| o.part == "melnikov")
        .expect("the Melnikov curve's omission");
    assert!(mel.reason.contains("saddle"), "{}", mel.reason);
    // The hardening curve's wedge has no lowest point either: said too.
    let w = d.wedges[0].lowest_point.is_none();
    assert_eq!(
        d.omitted
            .iter()
            .any(|o| o.part == "hb: wedge, lowest point"),
        w,
        "{:?}",
        d.omitted
    );
    assert_eq!(d.omitted.len(), 1 + usize::from(w));
    let json = serde_json::to_value(&d).unwrap();
    assert_eq!(json["omitted"][0]["part"], "melnikov");
    assert!(d.headline.iter().all(|h| h.source != "melnikov"));
}

#[test]
fn waves_past_breaking_or_outside_the_period_range_are_not_realisable() {
    let (_, _, model) = barge();
    let d = capsize_diagram(&model, &opts(&["hb-7", "simulation"])).unwrap();
    // A natural roll period of 12 s.
    let omega0 = 2.0 * std::f64::consts::PI / 12.0;
    let scale = WaveScale::new(omega0, d.phi_v_deg.to_radians(), 1.0).unwrap();
    let w = d.dimensional(&scale);
    let (lo, hi) = WAVE_PERIOD_RANGE_S;
    assert!(!w.headline.is_empty());
    for h in &w.headline {
        let v = h.wave.as_ref().expect("every row has its point here");
        let ok = v.steepness <= BREAKING_STEEPNESS && v.t_w_s >= lo && v.t_w_s <= hi;
        assert_eq!(v.realisable, ok, "{v:?}");
        match &h.realisable_lowest {
            Some(rl) => {
                assert!(rl.realisable);
                if v.realisable {
                    assert_eq!(rl, v);
                } else {
                    // Never below the mathematical lowest point.
                    let key = |x: &capsize::waves::Wave| match h.row.measure {
                        Measure::F => x.f,
                        Measure::Ak => x.ak,
                    };
                    assert!(key(rl) >= key(v) * (1.0 - 1e-12));
                }
            }
            None => assert!(!v.realisable),
        }
    }
    // A scale whose roll period is 100 s puts every wave out of range.
    let slow = WaveScale::new(
        2.0 * std::f64::consts::PI / 100.0,
        d.phi_v_deg.to_radians(),
        1.0,
    )
    .unwrap();
    let w = d.dimensional(&slow);
    for h in &w.headline {
        let v = h.wave.unwrap();
        assert!(!v.realisable && h.realisable_lowest.is_none());
        assert!(v.unrealisable_words().unwrap().contains("outside"));
    }
    let json = serde_json::to_value(&w).unwrap();
    assert_eq!(json["headline"][0]["wave"]["realisable"], false);
    assert!(json["headline"][0]["wave"]["unrealisable_reason"].is_string());
}

#[test]
fn a_single_wave_is_realisable_below_breaking_and_in_the_period_range() {
    // ω0 = 2π/10 s: Ω = 1 is T_w = 10 s, Ω = 0.25 is 40 s, Ω = 20 is 0.5 s.
    let s = WaveScale::new(TAU / 10.0, 1.0, 1.0).unwrap();
    let ok = s.wave(1.0, 0.5 * s.breaking_f(1.0));
    assert!(ok.realisable && ok.unrealisable_reason.is_none());
    assert!(ok.unrealisable_words().is_none());
    let steep = s.wave(1.0, 1.01 * s.breaking_f(1.0));
    assert_eq!(steep.unrealisable_reason, Some(Unrealisable::Breaking));
    assert!(!steep.realisable);
    // Exactly at breaking the wave still exists.
    assert!(s.wave(1.0, s.breaking_f(1.0)).steepness <= BREAKING_STEEPNESS * (1.0 + 1e-15));
    let long = s.wave(0.25, 0.1 * s.breaking_f(0.25));
    assert!((long.t_w_s - 40.0).abs() < 1e-9);
    assert_eq!(long.unrealisable_reason, Some(Unrealisable::Period));
    assert!(long.unrealisable_words().unwrap().contains("40.0 s"));
    let short = s.wave(20.0, 0.1 * s.breaking_f(20.0));
    assert_eq!(short.unrealisable_reason, Some(Unrealisable::Period));
    let both = s.wave(0.25, 2.0 * s.breaking_f(0.25));
    assert_eq!(
        both.unrealisable_reason,
        Some(Unrealisable::BreakingAndPeriod)
    );
    let json = serde_json::to_value(both).unwrap();
    assert_eq!(json["realisable"], false);
    assert_eq!(json["unrealisable_reason"], "breaking_and_period");
}
