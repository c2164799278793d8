//! Designing against capsize: the admissible region against dense sampling
//! of R, the criteria against the single-point route, the maps and optima.

use capsize::CapsizeError;
use capsize::design::{
    Constraint, DesignCriterion, DesignMapOptions, DesignOptions, a2_max, admissible, design,
    design_map, design_scores, energy_to_vanishing,
};
use capsize::roll::Model;
use capsize::roll::melnikov::Melnikov;
use capsize::roll::model::Polynomial;
use capsize::roll::wedge::{ResponseMethod, WedgeOptions, wedge};

/// R > 0 at every sample of (0, 1): the independent route.
fn sampled_positive(a1: f64, a2: f64) -> bool {
    let p = Polynomial::seventh_order_unchecked(a1, a2);
    let n = 20_000;
    (1..n).all(|i| p.eval(i as f64 / n as f64) > 0.0)
}

/// The largest a2 for which sampling finds R > 0, at fixed a1 (sampled
/// positivity is monotone in a2: R decreases with a2 on (0, 1)).
fn sampled_edge(a1: f64) -> f64 {
    let (mut lo, mut hi) = (-100.0, 100.0);
    assert!(sampled_positive(a1, lo) && !sampled_positive(a1, hi));
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if sampled_positive(a1, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[test]
fn admissible_region_matches_dense_sampling_at_boundary_points() {
    for a1 in [-7.0, -5.0, -4.0, -3.5, -3.0, -2.5, -1.0, 0.0, 1.5, 3.0] {
        let edge = sampled_edge(a1);
        assert!(
            (edge - a2_max(a1)).abs() < 1e-3,
            "a1 = {a1}: sampled {edge}, a2_max {}",
            a2_max(a1)
        );
        for d in [1e-3, 1e-2] {
            assert!(admissible(a1, edge - d).is_ok(), "a1 = {a1}, inside by {d}");
            assert!(
                admissible(a1, edge + d).is_err(),
                "a1 = {a1}, outside by {d}"
            );
        }
    }
}

#[test]
fn admissible_agrees_with_sampling_away_from_the_edge() {
    // A fixed pseudo-random cloud (LCG), skipping a thin band at the edge.
    let mut s: u64 = 12345;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut checked = 0;
    for _ in 0..3000 {
        let a1 = -9.0 + 13.0 * next();
        let a2 = -12.0 + 22.0 * next();
        if (a2 - a2_max(a1)).abs() < 1e-2 {
            continue;
        }
        assert_eq!(
            admissible(a1, a2).is_ok(),
            sampled_positive(a1, a2),
            "({a1}, {a2})"
        );
        checked += 1;
    }
    assert!(checked > 2500);
}

#[test]
fn inadmissible_says_why() {
    // x = 1 not a saddle: R'(1) = −2(3 + 2a1 − a2) ≥ 0.
    let e = admissible(0.0, 3.5).unwrap_err();
    assert!(e.reason.contains("not a saddle"), "{}", e.reason);
    // A zero inside (0, 1): the reported x is a zero of R.
    let (a1, a2) = (-5.0, -7.5);
    let e = admissible(a1, a2).unwrap_err();
    assert!(e.reason.contains("zero at x ="), "{}", e.reason);
    let x: f64 = e.reason.split("x = ").nth(1).unwrap()[..8].parse().unwrap();
    assert!(x > 0.0 && x < 1.0);
    assert!(
        Polynomial::seventh_order_unchecked(a1, a2).eval(x).abs() < 1e-5,
        "x = {x}"
    );
    assert!(admissible(f64::NAN, 0.0).is_err());
    // The criteria refuse it as an InvalidParameter naming the curve.
    let err = design_scores(0.0, 3.5, &DesignOptions::default()).unwrap_err();
    assert!(
        matches!(err, CapsizeError::InvalidParameter { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("not admissible"), "{err}");
}

#[test]
fn energy_to_vanishing_is_the_potential_at_one() {
    // V(1) = ∫₀¹ R dx from the polynomial's own antiderivative.
    for (a1, a2) in [(1.5, 1.0), (-1.0, 0.0), (-4.0, -6.0), (2.0, 3.0)] {
        let v = Polynomial::seventh_order_unchecked(a1, a2).potential(1.0);
        assert!((v - energy_to_vanishing(a1, a2)).abs() < 1e-14, "{v}");
    }
}

fn small() -> DesignOptions {
    DesignOptions {
        map: DesignMapOptions {
            omega_points: 11,
            grid: 5,
            max_iters: 15,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    }
}

#[test]
fn each_criterion_agrees_bit_for_bit_with_the_single_point_route() {
    let opts = DesignOptions::default();
    let (a1, a2) = (1.5, 1.0);
    let s = design_scores(a1, a2, &opts).unwrap();
    // The route of `capsize melnikov` and of the roll crate's wedge.
    let model = Model::seventh_order(a1, a2, opts.map.zeta, 0.3, 0.9).unwrap();
    let phi_v = opts.map.phi_v_deg.to_radians();
    let (w1, w2) = (opts.map.omega_min, opts.map.omega_max);
    let mel = Melnikov::new(&model).unwrap();
    let c1 = mel.criterion1(w1, w2, phi_v).unwrap();
    assert_eq!(s.melnikov_ak_min.to_bits(), c1.ak_min.to_bits());
    assert_eq!(s.melnikov_omega.to_bits(), c1.omega_ak.to_bits());
    let c2 = mel.criterion2(w1, w2, phi_v).unwrap();
    assert_eq!(s.melnikov_area.to_bits(), c2.to_bits());
    let omegas: Vec<f64> = (0..opts.map.omega_points)
        .map(|i| w1 + (w2 - w1) * i as f64 / (opts.map.omega_points - 1) as f64)
        .collect();
    let lopts = WedgeOptions {
        f_max: opts.map.f_max,
        max_amplitude: 1.2,
        ..WedgeOptions::default()
    };
    for (method, ak0, area) in [
        (
            ResponseMethod::HarmonicBalance(7),
            s.wedge_ak0,
            Some(s.wedge_area),
        ),
        (
            ResponseMethod::HarmonicBalance(1),
            s.one_harmonic_ak0,
            s.one_harmonic_area,
        ),
    ] {
        let wg = wedge(&model, method, &omegas, &lopts).unwrap();
        let low = wg.lowest_point(&model, phi_v, &lopts).unwrap();
        assert_eq!(
            ak0.map(f64::to_bits),
            low.map(|l| l.ak0.to_bits()),
            "{method}"
        );
        assert!(ak0.is_some(), "{method}: a lowest point");
        let a = wg.area(w1, w2, phi_v).unwrap();
        assert_eq!(area.map(f64::to_bits), Some(a.to_bits()), "{method}");
    }
}

#[test]
fn the_free_map_marks_inadmissible_points_and_is_thread_count_independent() {
    let opts = DesignOptions {
        map: DesignMapOptions {
            a1_range: (-2.0, 0.0),
            a2_range: (-1.0, 3.0),
            ..small().map
        },
        ..small()
    };
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| design_map(&opts).unwrap())
    };
    let m1 = run(1);
    let m2 = run(2);
    assert_eq!(m1.points.len(), 25);
    let bits = |m: &capsize::design::DesignMap| -> Vec<Option<u64>> {
        m.scores
            .iter()
            .map(|s| s.map(|s| s.melnikov_ak_min.to_bits() ^ s.wedge_area.to_bits()))
            .collect()
    };
    assert_eq!(bits(&m1), bits(&m2));
    let mut none = 0;
    for (&(a1, a2), s) in m1.points.iter().zip(&m1.scores) {
        if admissible(a1, a2).is_err() {
            assert!(s.is_none(), "({a1}, {a2}) inadmissible but scored");
            none += 1;
        } else {
            let s = s.expect("an admissible point is scored");
            assert_eq!((s.a1, s.a2), (a1, a2));
        }
    }
    assert!(none > 0 && none < 25, "{none}");
    assert!(m1.constraint.contains("no constraint"));
}

#[test]
fn fixed_energy_optima_lie_on_the_constraint_and_beat_map_and_local_grid() {
    let energy = energy_to_vanishing(1.5, 1.0);
    let opts = DesignOptions {
        map: DesignMapOptions {
            a1_range: (-1.0, 2.5),
            a2_range: (-2.0, 5.0),
            grid: 7,
            ..small().map
        },
        constraint: Constraint::FixedEnergy { energy },
        ..small()
    };
    let d = design(&opts).unwrap();
    assert!(d.map.constraint.contains("fixed energy"));
    let report = d.report("capsize design --energy X");
    assert!(report.contains("Constraint: (a) fixed energy"), "{report}");
    assert!(report.contains("Do the optima coincide?"), "{report}");
    for c in DesignCriterion::ALL {
        assert!(report.contains(&format!("| {} | (", c.name())), "{report}");
    }
    for s in d.map.scores.iter().flatten() {
        assert!((s.energy - energy).abs() < 1e-12);
    }
    for (c, o) in DesignCriterion::ALL.iter().zip(&d.optima) {
        let o = o.as_ref().expect("an optimum");
        assert_eq!(o.criterion, *c);
        assert!((energy_to_vanishing(o.point.0, o.point.1) - energy).abs() < 1e-12);
        assert!(admissible(o.point.0, o.point.1).is_ok());
        // Every map point scores no better.
        for s in d.map.scores.iter().flatten() {
            if let Some(v) = c.value(s) {
                assert!(o.value >= v, "{c:?}: map point beats the optimum");
            }
        }
        assert_eq!(c.value(&o.scores), Some(o.value));
        if matches!(
            c,
            DesignCriterion::MelnikovMin | DesignCriterion::MelnikovArea
        ) {
            // Smooth criteria: the refined optimum is not beaten by the finer
            // local grid by more than a small fraction.
            assert!(
                o.local_grid_value <= o.value * (1.0 + 1e-3),
                "{c:?}: local grid {} > optimum {}",
                o.local_grid_value,
                o.value
            );
        }
    }
}

#[test]
fn free_optimum_of_the_melnikov_criteria_is_refined_and_checked() {
    let opts = DesignOptions {
        map: DesignMapOptions {
            a1_range: (-1.5, 1.5),
            a2_range: (-1.0, 3.0),
            one_harmonic: false,
            ..small().map
        },
        ..small()
    };
    let map = design_map(&opts).unwrap();
    for c in [DesignCriterion::MelnikovMin, DesignCriterion::MelnikovArea] {
        let o = capsize::design::optimise(&map, c).unwrap().unwrap();
        assert!(o.value >= o.map_value);
        assert!(o.local_grid_value <= o.value * (1.0 + 1e-3), "{c:?}: {o:?}");
        assert!(admissible(o.point.0, o.point.1).is_ok());
        let (l1, h1) = opts.map.a1_range;
        let (l2, h2) = opts.map.a2_range;
        assert!(o.point.0 >= l1 && o.point.0 <= h1 && o.point.1 >= l2 && o.point.1 <= h2);
        // An optimum on a bound says so.
        for (v, b, text) in [
            (o.point.0, l1, "a1 = -1.5 (lower bound)"),
            (o.point.0, h1, "a1 = 1.5 (upper bound)"),
            (o.point.1, l2, "a2 = -1 (lower bound)"),
            (o.point.1, h2, "a2 = 3 (upper bound)"),
        ] {
            let named = o.edge.as_deref().is_some_and(|e| e.contains(text));
            assert!(v != b || named, "{c:?}: {:?} at {:?}", o.edge, o.point);
            assert!(!named || (v - b).abs() < 1e-3, "{c:?}: {:?}", o.point);
        }
    }
}

#[test]
fn bad_bounds_constraints_and_options_are_clear_errors() {
    let check = |o: DesignOptions, needle: &str| {
        let e = design_map(&o).unwrap_err();
        assert!(
            matches!(e, CapsizeError::InvalidParameter { .. }) && e.to_string().contains(needle),
            "{e}"
        );
    };
    // a2_max(−1) = 1 < 2: the box lies outside the region.
    check(
        DesignOptions {
            map: DesignMapOptions {
                a1_range: (-2.0, -1.0),
                a2_range: (2.0, 3.0),
                ..small().map
            },
            ..small()
        },
        "exclude the whole admissible region",
    );
    // Just inside: a2_max(-1) = 1 > 0.99.
    assert!(
        DesignOptions {
            map: DesignMapOptions {
                a1_range: (-2.0, -1.0),
                a2_range: (0.99, 3.0),
                ..small().map
            },
            ..small()
        }
        .check()
        .is_ok()
    );
    check(
        DesignOptions {
            constraint: Constraint::FixedEnergy { energy: 0.05 },
            ..small()
        },
        "no admissible curve",
    );
    check(
        DesignOptions {
            map: DesignMapOptions {
                a1_range: (1.0, 1.0),
                ..small().map
            },
            ..small()
        },
        "a1 bounds",
    );
    check(
        DesignOptions {
            map: DesignMapOptions {
                grid: 1,
                ..small().map
            },
            ..small()
        },
        "grid",
    );
    check(
        DesignOptions {
            map: DesignMapOptions {
                method: "hb-0".into(),
                ..small().map
            },
            ..small()
        },
        "method",
    );
    check(
        DesignOptions {
            map: DesignMapOptions {
                zeta: -0.1,
                ..small().map
            },
            ..small()
        },
        "zeta",
    );
    check(
        DesignOptions {
            constraint: Constraint::FixedEnergy { energy: f64::NAN },
            ..small()
        },
        "energy",
    );
}

#[test]
fn the_constraint_check_is_exact_against_a_scan_of_the_line() {
    // Feasible iff some a1 on the line inside the box is admissible: scan.
    let base = small();
    for energy in [0.05, 0.08, 0.1, 0.2, 0.3, 0.375, 0.45, 0.6, 0.7, 1.0] {
        let opts = DesignOptions {
            constraint: Constraint::FixedEnergy { energy },
            ..base.clone()
        };
        let (l1, h1) = opts.map.a1_range;
        let (l2, h2) = opts.map.a2_range;
        let n = 200_000;
        let scan = (0..=n).any(|i| {
            let a1 = l1 + (h1 - l1) * i as f64 / n as f64;
            let a2 = 9.0 + 3.0 * a1 - 24.0 * energy;
            a2 >= l2 && a2 <= h2 && admissible(a1, a2).is_ok()
        });
        assert_eq!(opts.check().is_ok(), scan, "energy {energy}");
    }
}

/// The symmetric cubic R = x − x³ is the design (a1, a2) = (−1, 0); its
/// Melnikov threshold in closed form: F_M(Ω) = 4ζ·sinh(πΩ/√2)/(3πΩ)
/// (heteroclinic orbit x = tanh(τ/√2)).
fn cubic_ak(zeta: f64, phi_v: f64, w: f64) -> f64 {
    use std::f64::consts::PI;
    4.0 * zeta * (PI * w / 2f64.sqrt()).sinh() / (3.0 * PI * w) * phi_v / (w * w)
}

#[test]
fn breaking_band_of_the_melnikov_area_matches_the_closed_form() {
    use std::f64::consts::PI;
    let opts = DesignOptions {
        map: DesignMapOptions {
            omega_min: 0.3,
            omega_max: 3.2,
            omega_points: 30,
            one_harmonic: false,
            omega_band: capsize::design::band::OmegaBand::Breaking,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    };
    let (zeta, phi_v) = (opts.map.zeta, opts.map.phi_v_deg.to_radians());
    // Ak_b = π/7 (H/λ = 1/7): solve Ak_M(Ω) = π/7 by bisection on the
    // closed form, below and above its minimum (near Ω = 1.34).
    let g = |w: f64| cubic_ak(zeta, phi_v, w) - PI / 7.0;
    let root = |mut a: f64, mut b: f64| {
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if (g(m) > 0.0) == (g(a) > 0.0) {
                a = m
            } else {
                b = m
            }
        }
        0.5 * (a + b)
    };
    let (w1, w2) = (root(0.3, 1.3), root(1.4, 3.2));
    let s = design_scores(-1.0, 0.0, &opts).unwrap();
    let b = s.melnikov_band.expect("a band");
    assert!(b.omega1_breaking && b.omega2_breaking, "{b:?}");
    assert!((b.omega1 - w1).abs() < 1e-7, "{} vs {w1}", b.omega1);
    assert!((b.omega2 - w2).abs() < 1e-7, "{} vs {w2}", b.omega2);
    // The area by composite Simpson on the closed form.
    let n = 20_000;
    let h = (w2 - w1) / n as f64;
    let simpson: f64 = (0..=n)
        .map(|i| {
            let c = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            c * cubic_ak(zeta, phi_v, w1 + h * i as f64)
        })
        .sum::<f64>()
        * h
        / 3.0;
    assert!(
        (s.melnikov_area - simpson).abs() < 1e-6 * simpson,
        "{} vs {simpson}",
        s.melnikov_area
    );
    // The wedge's band lies below the line between its ends.
    let wb = s.wedge_band.expect("a wedge band");
    assert!(wb.omega1 < wb.omega2);
    // The given band is the default, and carries no band.
    let given = design_scores(
        -1.0,
        0.0,
        &DesignOptions {
            map: DesignMapOptions {
                omega_band: capsize::design::band::OmegaBand::Given,
                ..opts.clone().map
            },
            ..opts.clone()
        },
    )
    .unwrap();
    assert!(given.melnikov_band.is_none() && given.wedge_band.is_none());
    assert_eq!(given.melnikov_ak_min.to_bits(), s.melnikov_ak_min.to_bits());
}

#[test]
fn breaking_band_falls_back_to_the_given_ends_without_a_crossing() {
    // Ω in [0.9, 1.6]: the cubic's Ak_M stays below π/7 (its values at the
    // ends are 0.19 and 0.15), so both ends are the given ones, and the
    // area is the given route's.
    let opts = DesignOptions {
        map: DesignMapOptions {
            omega_min: 0.9,
            omega_max: 1.6,
            omega_points: 8,
            one_harmonic: false,
            omega_band: capsize::design::band::OmegaBand::Breaking,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    };
    let phi_v = opts.map.phi_v_deg.to_radians();
    assert!(cubic_ak(opts.map.zeta, phi_v, 0.9) < std::f64::consts::PI / 7.0);
    let s = design_scores(-1.0, 0.0, &opts).unwrap();
    let b = s.melnikov_band.unwrap();
    assert!(!b.omega1_breaking && !b.omega2_breaking, "{b:?}");
    assert_eq!((b.omega1, b.omega2), (0.9, 1.6));
    let given = design_scores(
        -1.0,
        0.0,
        &DesignOptions {
            map: DesignMapOptions {
                omega_band: capsize::design::band::OmegaBand::Given,
                ..opts.map
            },
            ..opts
        },
    )
    .unwrap();
    assert_eq!(s.melnikov_area.to_bits(), given.melnikov_area.to_bits());
    assert!(b.describe().contains("given, no crossing"));
}

#[test]
fn breaking_wedge_band_is_where_its_grid_crosses_the_line() {
    use capsize::design::band::wedge_band;
    // A V-shaped Ak_w (F = Ak·Ω²/φ_v) crossing π/7 at Ω = 0.75 and 1.25.
    let phi_v = 1.0;
    let akb = std::f64::consts::PI / 7.0;
    let pts: Vec<(f64, f64)> = (0..=10)
        .map(|i| {
            let w = 0.5 + 0.1 * i as f64;
            let ak = akb * (0.5 + 2.0 * (w - 1.0).abs());
            (w, ak * w * w / phi_v)
        })
        .collect();
    let (b, area) = wedge_band(&pts, 0.5, 1.5, phi_v).unwrap().unwrap();
    assert!(b.omega1_breaking && b.omega2_breaking);
    assert!(
        (b.omega1 - 0.75).abs() < 1e-12 && (b.omega2 - 1.25).abs() < 1e-12,
        "{b:?}"
    );
    // ∫ over [0.75, 1.25] of akb·(0.5 + 2|w − 1|) = akb·(0.25 + 0.125).
    assert!((area - akb * 0.375).abs() < 1e-12, "{area}");
}

#[test]
fn a_design_edited_by_hand_reports_and_measures_without_panicking() {
    // `Design` is plain data (it deserialises from JSON): its optima may
    // not match its options' criteria, and its grid may be anything.
    let mut d = design(&DesignOptions {
        map: DesignMapOptions {
            grid: 3,
            omega_points: 5,
            max_iters: 5,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    })
    .unwrap();
    let n = d.optima.len();
    assert!(n >= 4, "{n} optima");
    assert_eq!(d.distance(0, n), None);
    assert_eq!(d.distance(n + 7, 0), None);
    for keep in 0..n {
        let mut e = d.clone();
        e.optima.truncate(keep);
        let report = e.report("test");
        assert!(report.contains("## Optima"), "{report}");
        assert!(report.contains("## The answer to section 5"), "{report}");
    }
    for grid in [0, 1] {
        d.map.options.map.grid = grid;
        assert!(d.cell().is_finite(), "grid {grid}: cell {}", d.cell());
    }
}
