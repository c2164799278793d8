//! The design map: the four criteria of [SCT] (Melnikov min Ak and
//! area, HB-7 wedge Ak0 and area; ζ = 0.1, φ_v = 50°, Ω in [0.5, 1.3] at 21
//! points) over a 41 × 41 (a1, a2) grid, a1 in [−2, 2], a2 in [−2, 4],
//! inadmissible designs skipped. Target: under 60 s. One map takes about a
//! minute, so criterion's minimum of 10 samples makes this a long bench:
//! `cargo bench --bench design`.

use capsize::design::{DesignMapOptions, DesignOptions, design_map};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::time::Duration;

fn design_map_41(c: &mut Criterion) {
    let opts = DesignOptions {
        map: DesignMapOptions {
            grid: 41,
            one_harmonic: false,
            ..DesignMapOptions::default()
        },
        ..DesignOptions::default()
    };
    let mut group = c.benchmark_group("design_map_41x41");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(60))
        .warm_up_time(Duration::from_millis(1));
    group.throughput(Throughput::Elements(41 * 41));
    group.bench_function("four_criteria", |b| {
        b.iter(|| design_map(&opts).expect("map"))
    });
    group.finish();
}

criterion_group!(benches, design_map_41);
criterion_main!(benches);
