//! Capsize thresholds: a 200-point Melnikov curve (separatrix included) of
//! the seventh-order model, 200-point one-harmonic loci (the paper's
//! x0-parametrised fold and symmetry-breaking loci, and the continuation
//! wedge with N = 1), a 21-point shooting wedge of the escape equation, a
//! 41-point shooting wedge of the demo hull's tabulated GZ (Wigley
//! L = 100 m, B = 10 m, T = 6.25 m, D = 8 m, KG = 4.9 m, 1° table over
//! 0–180°, φ_v ≈ 62°), and the simulated escape boundary of the escape
//! equation over 41 Ω.
//! Targets: Melnikov < 10 ms, hb1 wedge < 50 ms, shooting < 10 s, hull
//! shooting wedge < 1 s with no gaps below f_max.

use capsize::hydro::math::Vec3;
use capsize::hydro::{Hull, Loading, RHO_SEA, Waterplane};
use capsize::roll::escape::{EscapeOptions, simulated_escape};
use capsize::roll::melnikov::Melnikov;
use capsize::roll::one_harmonic::OneHarmonic;
use capsize::roll::wedge::{ResponseMethod, WedgeOptions, wedge};
use capsize::roll::{Damping, Forcing, Model, Restoring, TabulatedGz};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

fn loci(c: &mut Criterion) {
    let seventh = Model::seventh_order(1.5, 1.0, 0.05, 0.0, 1.0).expect("model");
    let escape = Model::escape(0.05, 0.0, 1.0).expect("model");
    let omegas = grid(0.3, 2.0, 200);
    let mut g = c.benchmark_group("loci");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(200));
    g.bench_function("melnikov_curve_200", |b| {
        b.iter(|| {
            let m = Melnikov::new(&seventh).expect("separatrix");
            black_box(m.curve(&omegas, 0.8).expect("curve"))
        })
    });
    g.bench_function("one_harmonic_fold_and_symmetry_breaking_200", |b| {
        b.iter(|| {
            let oh = OneHarmonic::new(&seventh).expect("symmetric");
            let f = oh.fold_locus(0.99, 200).expect("fold");
            let s = oh.symmetry_breaking_locus(0.99, 200, 0.3, 2.0).expect("sb");
            black_box((f, s))
        })
    });
    let opts = WedgeOptions {
        f_max: 0.4,
        ..WedgeOptions::default()
    };
    let w200 = grid(0.5, 1.2, 200);
    g.bench_function("hb1_wedge_continuation_200", |b| {
        b.iter(|| {
            black_box(
                wedge(&escape, ResponseMethod::HarmonicBalance(1), &w200, &opts).expect("wedge"),
            )
        })
    });
    g.finish();
    let mut g = c.benchmark_group("loci_shooting");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(21));
    let w21 = grid(0.5, 1.2, 21);
    g.bench_function("shooting_wedge_21", |b| {
        b.iter(|| black_box(wedge(&escape, ResponseMethod::Shooting, &w21, &opts).expect("wedge")))
    });
    g.throughput(Throughput::Elements(41));
    let hull = demo_hull_model();
    let hull_opts = WedgeOptions {
        f_max: 1.0,
        ..WedgeOptions::default()
    };
    let w41 = grid(0.5, 1.5, 41);
    // No gaps: every Ω whose boundary lies below f_max has one.
    let w = wedge(&hull, ResponseMethod::Shooting, &w41, &hull_opts).expect("wedge");
    let found = w.points.iter().take_while(|p| p.f.is_some()).count();
    assert!(
        found >= 34 && w.points[found..].iter().all(|p| p.f.is_none()),
        "gaps in the hull wedge: {:?}",
        w.points.iter().map(|p| p.f).collect::<Vec<_>>()
    );
    g.bench_function("shooting_wedge_hull_tabulated_41", |b| {
        b.iter(|| {
            black_box(wedge(&hull, ResponseMethod::Shooting, &w41, &hull_opts).expect("wedge"))
        })
    });
    let eopts = EscapeOptions {
        f_max: 0.6,
        ..EscapeOptions::default()
    };
    let w41e = grid(0.6, 1.4, 41);
    g.bench_function("simulated_escape_41", |b| {
        b.iter(|| black_box(simulated_escape(&escape, &w41e, &eopts).expect("escape")))
    });
    g.finish();
}

/// The demo hull's roll model: its level-keel GZ over 0–180° (1°),
/// tabulated, ζ = 0.05.
fn demo_hull_model() -> Model {
    let hull = Hull::from_spec_or_path("wigley:L=100,B=10,T=6.25,D=8").expect("hull");
    let g = Vec3::new(0.0, 0.0, 4.9);
    let design = hull
        .hydrostatics(
            &Waterplane::from_draft_heel_trim(6.25, 0.0, 0.0).expect("waterplane"),
            RHO_SEA,
            Some(g),
        )
        .expect("hydrostatics");
    let load = Loading::from_volume(design.volume_m3, g).expect("loading");
    let heels: Vec<f64> = (0..=180).map(f64::from).collect();
    let curve = hull.gz_fixed_trim(&load, &heels, 0.0).expect("gz");
    let h: Vec<f64> = curve.points.iter().map(|p| p.heel_deg).collect();
    let gz: Vec<f64> = curve.points.iter().map(|p| p.gz_m).collect();
    let table = TabulatedGz::from_gz(&h, &gz, curve.summary.gm0_m.expect("gm")).expect("table");
    Model::new(
        Restoring::Tabulated(table),
        Damping::linear_ratio(0.05),
        0.0,
        Forcing {
            f: 0.0,
            omega: 1.0,
            psi0: 0.0,
        },
    )
    .expect("model")
}

criterion_group!(benches, loci);
criterion_main!(benches);
