//! Throughput of the scalar DOPRI5 integrator: forcing cycles per second on
//! one core for the escape equation (Ω = 0.85, 2ζ = 0.1, F = 0.06) at
//! rtol = 1e-8, from rest over 1000 cycles (no events), and with exact
//! stroboscopic sampling plus the capsize event (the Poincaré map's cost).
//!
//! Two absolute tolerances: atol = rtol = 1e-8 (x is O(1) in the scaled
//! equation, so this is the natural pairing; scipy's default atol is 1e-6),
//! and the library's stricter default atol = 1e-10.

use capsize::roll::Model;
use capsize::roll::integrate::{Stepper, StepperOptions, Tolerances};
use capsize::roll::solve::{Sampling, SimulateOptions, simulate};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

const CYCLES: u64 = 1000;

fn roll_escape(c: &mut Criterion) {
    for (name, atol) in [("atol1e-8", 1e-8), ("atol1e-10", 1e-10)] {
        roll_escape_at(
            c,
            name,
            Tolerances::new(1e-8, atol).expect("valid tolerances"),
        );
    }
}

fn roll_escape_at(c: &mut Criterion, name: &str, tol: Tolerances) {
    let model = Model::escape(0.05, 0.06, 0.85).expect("valid model");
    let t = model.forcing.period();
    let mut group = c.benchmark_group(format!("roll_escape_dopri5_rtol1e-8_{name}"));
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(4))
        .warm_up_time(Duration::from_secs(1));
    group.throughput(Throughput::Elements(CYCLES));
    group.bench_function("advance_cycles", |b| {
        b.iter(|| {
            let mut st = Stepper::new(&model, 0.0, [0.0, 0.0], tol, StepperOptions::default())
                .expect("stepper");
            st.advance_to(CYCLES as f64 * t).expect("integrates");
            black_box(st.y())
        })
    });
    let opts = SimulateOptions {
        tol,
        sampling: Sampling::Exact { dt: t },
        ..SimulateOptions::default()
    };
    group.bench_function("stroboscopic_with_capsize_event", |b| {
        b.iter(|| {
            let sol =
                simulate(&model, 0.0, [0.0, 0.0], CYCLES as f64 * t, &opts).expect("integrates");
            assert_eq!(sol.t.len() as u64, CYCLES + 1);
            black_box(sol.y_final)
        })
    });
    group.finish();
}

criterion_group!(benches, roll_escape);
criterion_main!(benches);
