//! Throughput of the safe-basin computation: trajectory-cycles per second on
//! the 501² grid × 16 cycles of the escape equation
//! (2ζ = 0.1, Ω = 0.85, F = 0.07, x ∈ [−1, 1.2], ẋ ∈ [−1, 1]), on 1 and 2
//! threads. Parallel efficiency = (rate on 2) / (2 × rate on 1).
//!
//! On a shared VM the hypervisor may take time from the vCPUs (the "steal"
//! of /proc/stat), which slows the 2-thread wall clock without any cost in
//! the code: the CPU-time rates printed after criterion's, with the steal
//! share, tell the two apart.

use capsize::roll::basin::{BasinOptions, Monitor, Window, compute_basin};
use capsize::roll::{Model, Restoring, TabulatedGz};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::time::Duration;

fn basin_escape(c: &mut Criterion) {
    let model = Model::escape(0.05, 0.07, 0.85).expect("valid model");
    let window = Window::new((-1.0, 1.2), (-1.0, 1.0), 501, 501).expect("valid window");
    let opts = BasinOptions::new(window);
    let mut group = c.benchmark_group("basin_escape_501x501x16");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8))
        .warm_up_time(Duration::from_secs(1));
    group.throughput(Throughput::Elements(501 * 501 * 16));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                pool.install(|| compute_basin(&model, &opts, Monitor::none()).expect("basin"))
            })
        });
    }
    group.finish();
    cpu_time_rates(&model, &opts);
}

/// Process CPU time (user + system) in seconds from /proc/self/stat, if any.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// (steal, total) jiffies of all CPUs from /proc/stat, if any: the time the
/// hypervisor gave this VM's vCPUs to someone else.
fn steal_jiffies() -> Option<(f64, f64)> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let line = stat.lines().find(|l| l.starts_with("cpu "))?;
    let v: Vec<f64> = line
        .split_whitespace()
        .skip(1)
        .filter_map(|f| f.parse().ok())
        .collect();
    Some((*v.get(7)?, v.iter().take(8).sum()))
}

/// Rates per CPU-second beside the wall-clock ones: on a shared machine the
/// wall clock of 2 threads measures the other jobs too, while the CPU time
/// shows whether parallel work costs extra per trajectory.
fn cpu_time_rates(model: &Model, opts: &BasinOptions) {
    let work = 501.0 * 501.0 * 16.0;
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        let s0 = steal_jiffies();
        let (Some(c0), t0) = (cpu_seconds(), std::time::Instant::now()) else {
            return;
        };
        let reps = 3;
        for _ in 0..reps {
            pool.install(|| compute_basin(model, opts, Monitor::none()).expect("basin"));
        }
        let wall = t0.elapsed().as_secs_f64() / reps as f64;
        let cpu = (cpu_seconds().unwrap_or(c0) - c0) / reps as f64;
        let stolen = match (s0, steal_jiffies()) {
            (Some((a, ta)), Some((b, tb))) if tb > ta => 100.0 * (b - a) / (tb - ta),
            _ => f64::NAN,
        };
        println!(
            "threads {threads}: wall {wall:.3} s/grid ({:.3e} cycles/s), cpu {cpu:.3} s/grid ({:.3e} cycles per cpu-second), hypervisor steal {stolen:.0}%",
            work / wall,
            work / cpu
        );
    }
}

/// The same grid and forcing on a tabulated restoring curve: GZ = GM·sin φ
/// every degree over 0–180° (φ_v = 180°, R(x) = sin(πx)/π), the form every
/// hull's GZ curve takes; one thread, so the figure is per core.
fn basin_tabulated(c: &mut Criterion) {
    let deg: Vec<f64> = (0..=180).map(f64::from).collect();
    let gz: Vec<f64> = deg.iter().map(|d| d.to_radians().sin()).collect();
    let table = TabulatedGz::from_gz(&deg, &gz, 1.0).expect("valid table");
    let mut model = Model::symmetric_cubic(0.05, 0.07, 0.85).expect("valid model");
    model.restoring = Restoring::Tabulated(table);
    let window = Window::new((-1.0, 1.2), (-1.0, 1.0), 501, 501).expect("valid window");
    let opts = BasinOptions::new(window);
    let mut group = c.benchmark_group("basin_tabulated_gz_501x501x16");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    group.throughput(Throughput::Elements(501 * 501 * 16));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("thread pool");
    group.bench_function("threads_1", |b| {
        b.iter(|| pool.install(|| compute_basin(&model, &opts, Monitor::none()).expect("basin")))
    });
    group.finish();
}

criterion_group!(benches, basin_escape, basin_tabulated);
criterion_main!(benches);
