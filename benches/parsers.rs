//! The long run of the readers' property tests, as a bench: random and
//! mutated inputs through the STL, OBJ, spec and range parsers, which must
//! return (an error or a mesh) and never panic; criterion reports the
//! throughput in inputs per second. The CI runs a few thousand cases as
//! tests (`crates/hydro/tests/hydro/robust.rs`, the CLI's range proptests); this runs
//! 20,000 per parser per sample.

use capsize::hydro::{io, spec};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

/// A small deterministic generator (xorshift64*), so runs repeat.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next() as u8).collect()
    }
    /// Text from an alphabet that looks like the inputs.
    fn text(&mut self, alphabet: &[u8], n: usize) -> String {
        (0..n)
            .map(|_| alphabet[(self.next() % alphabet.len() as u64) as usize] as char)
            .collect()
    }
}

const CASES: usize = 20_000;
const BUDGET: u64 = 100_000;

fn parsers(c: &mut Criterion) {
    let mut g = c.benchmark_group("parsers_fuzz");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(CASES as u64));
    let valid_stl = {
        let mut v = vec![0u8; 80];
        v.extend_from_slice(&1u32.to_le_bytes());
        for f in [
            0.0f32, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0,
        ] {
            v.extend_from_slice(&f.to_le_bytes());
        }
        v.extend_from_slice(&[0, 0]);
        v
    };
    g.bench_function("stl_random_and_mutated", |b| {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        b.iter(|| {
            for i in 0..CASES {
                let input = if i % 2 == 0 {
                    let n = (rng.next() % 300) as usize;
                    rng.bytes(n)
                } else {
                    let mut v = valid_stl.clone();
                    let k = (rng.next() as usize) % v.len();
                    v[k] = rng.next() as u8;
                    v.truncate(v.len() - (rng.next() % 8) as usize);
                    v
                };
                let _ = black_box(io::parse_stl(&input, "fuzz", BUDGET));
            }
        })
    });
    g.bench_function("obj_random", |b| {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        b.iter(|| {
            for _ in 0..CASES {
                let n = (rng.next() % 200) as usize;
                let s = rng.text(b"vf /0123456789.-e\n#nanif", n);
                let _ = black_box(io::parse_obj(&s, "fuzz", BUDGET));
            }
        })
    });
    g.bench_function("spec_random", |b| {
        let mut rng = Rng(0x0f0f_0f0f_1234_5678);
        b.iter(|| {
            for _ in 0..CASES {
                let n = (rng.next() % 60) as usize;
                let s = rng.text(b"box:pontoonwigleyhcylvcyLBDHTRn=,.0123456789-e", n);
                let _ = black_box(spec::parse_within(&s, BUDGET));
            }
        })
    });
    g.bench_function("range_random", |b| {
        let mut rng = Rng(0xdead_beef_cafe_f00d);
        b.iter(|| {
            for _ in 0..CASES {
                let n = (rng.next() % 30) as usize;
                let s = rng.text(b"0123456789.:,-e naif", n);
                let _ = black_box(capsize::ranges::parse_range(&s));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, parsers);
criterion_main!(benches);
