//! Throughput of the safe-basin computation: trajectory-cycles per second on
//! the 501² grid × 16 cycles of the escape equation
//! (2ζ = 0.1, Ω = 0.85, F = 0.07, x ∈ [−1, 1.2], ẋ ∈ [−1, 1]), on 1 and 2
//! threads. Parallel efficiency = (rate on 2) / (2 × rate on 1).

use capsize::roll::Model;
use capsize::roll::basin::{BasinOptions, Monitor, Window, compute_basin};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::time::Duration;

fn basin_escape(c: &mut Criterion) {
    let model = Model::escape(0.05, 0.07, 0.85).expect("valid model");
    let window = Window::new((-1.0, 1.2), (-1.0, 1.0), 501, 501).expect("valid window");
    let opts = BasinOptions::new(window);
    let mut group = c.benchmark_group("basin_escape_501x501x16");
    group.sample_size(10).measurement_time(Duration::from_secs(8)).warm_up_time(Duration::from_secs(1));
    group.throughput(Throughput::Elements(501 * 501 * 16));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| pool.install(|| compute_basin(&model, &opts, Monitor::none()).expect("basin")))
        });
    }
    group.finish();
}

criterion_group!(benches, basin_escape);
criterion_main!(benches);
