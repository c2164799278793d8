//! The integrity criterion on 101² basins over the 41 × 41 design
//! map (a1 in [−2, 2], a2 in [−2, 4], ζ = 0.1, φ_v = 50°; GIM threshold
//! 0.9, 16 cycles, 64 steps a cycle, at each design's Melnikov-minimum Ω).
//! Target: the whole map in under 10 min.
//!
//! A whole map is minutes of work, so this bench times a fixed subset of
//! eleven admissible designs spread over the map (every 168th design) and
//! prints the extrapolation to the map's admissible designs. The whole map
//! is `capsize design --grid 41 --integrity` (its `map_seconds`).

use capsize::design::DesignMap;
use capsize::design::integrity::{IntegrityOptions, integrity_criterion};
use capsize::design::{DesignMapOptions, DesignOptions, admissible, design_model};
use capsize::roll::melnikov::Melnikov;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::time::{Duration, Instant};

/// This process's CPU seconds (user + system; Linux /proc, else 0): on a
/// shared machine the CPU time over the cores is the figure an idle machine
/// would take.
fn cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            let rest = s.rsplit_once(')')?.1.to_string();
            let f: Vec<&str> = rest.split_whitespace().collect();
            let t = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
            Some(t / 100.0)
        })
        .unwrap_or(0.0)
}

fn integrity_41(c: &mut Criterion) {
    let opts = DesignOptions {
        map: DesignMapOptions {
            grid: 41,
            ..DesignMapOptions::default()
        },
        integrity: Some(IntegrityOptions::default()),
        ..DesignOptions::default()
    };
    let io = opts.integrity.clone().unwrap();
    let map = DesignMap::unscored(&opts).expect("map");
    let admissible_designs = map
        .points
        .iter()
        .filter(|&&(a1, a2)| admissible(a1, a2).is_ok())
        .count();
    let phi_v = opts.map.phi_v_deg.to_radians();
    // (model, Ω of its Melnikov minimum) of the subset.
    let subset: Vec<_> = map
        .points
        .iter()
        .step_by(168)
        .filter(|&&(a1, a2)| admissible(a1, a2).is_ok())
        .filter_map(|&(a1, a2)| {
            let m = design_model(a1, a2, opts.map.zeta).ok()?;
            let w = Melnikov::new(&m)
                .ok()?
                .criterion1(opts.map.omega_min, opts.map.omega_max, phi_v)
                .ok()?
                .omega_ak;
            Some((m, w))
        })
        .collect();
    let run = || {
        let mut basins = 0;
        for (m, w) in &subset {
            let c = integrity_criterion(m, &[*w], phi_v, &io).expect("criterion");
            basins += c.thresholds.iter().map(|t| t.basins).sum::<usize>();
        }
        basins
    };
    let t = Instant::now();
    let cpu = cpu_seconds();
    let basins = run();
    let s = t.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu;
    let n = subset.len() as f64;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    eprintln!(
        "integrity subset: {} designs, {basins} basins of 101² in {s:.2} s wall, {cpu:.2} s CPU \
         ({:.1} ms CPU a basin, {:.2} basins a design); extrapolated to the map's \
         {admissible_designs} admissible designs: {:.0} s wall here, {:.0} s CPU / {cores} cores",
        subset.len(),
        1e3 * cpu / basins as f64,
        basins as f64 / n,
        s / n * admissible_designs as f64,
        cpu / n * admissible_designs as f64 / cores
    );
    let mut group = c.benchmark_group("design_integrity_41x41");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20))
        .warm_up_time(Duration::from_millis(1));
    group.throughput(Throughput::Elements(subset.len() as u64));
    group.bench_function("every_168th_design", |b| b.iter(run));
    group.finish();
}

criterion_group!(benches, integrity_41);
criterion_main!(benches);
