//! `capsize booklet`'s computation for the example ship's four loading
//! conditions (three tanks, two openings, wind, the 2.2 and 2.3 criteria
//! with the simulated θ1, KN cross curves at seven displacements) on a Wigley
//! hull of about 250k triangles. Target: < 5 s per booklet ("fast enough to
//! run on every save"), the plots apart.

use capsize::ShipFile;
use capsize::booklet::booklet;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/wigley_booklet.toml"),
    )
    .expect("example ship file");
    let text = text.replace(
        "nx=120,nz_below=24,nz_above=8",
        "nx=500,nz_below=100,nz_above=25",
    );
    let file = ShipFile::parse(&text, Path::new("bench.toml")).expect("ship file");
    let b = booklet(&file, Path::new(".")).expect("booklet");
    eprintln!(
        "hull: {} triangles, {} loading conditions",
        b.triangles,
        b.pages.len()
    );
    let mut g = c.benchmark_group("booklet");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(40))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(b.pages.len() as u64));
    g.bench_function("wigley_250k_4_conditions", |bn| {
        bn.iter(|| black_box(booklet(&file, Path::new(".")).expect("booklet")))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
