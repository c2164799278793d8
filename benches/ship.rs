//! The ship as a whole: `capsize diagram`'s operation (hull mesh, upright
//! equilibrium, GZ over 0–180°, R(x), the Melnikov curve and the wedge by
//! HB-7 and shooting over 41 Ω, and the diagram in waves) for a Wigley hull
//! of about 250k triangles. Target: < 3 s per diagram.

use capsize::ShipFile;
use capsize::report::ship_diagram;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

const SHIP: &str = r#"
name = "Wigley, 250k triangles"
[hull]
source = "wigley:L=100,B=10,T=6.25,D=8,nx=500,nz_below=100,nz_above=25"
[loading]
volume_m3 = 2777.7
kg_m = 4.9
[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }
[diagram]
methods = ["hb-7", "shooting"]
points = 41
f_max = 0.4
"#;

fn ship(c: &mut Criterion) {
    let file = ShipFile::parse(SHIP, Path::new("bench.toml")).expect("ship file");
    let tris = file
        .ship(Path::new("."))
        .expect("ship")
        .hull()
        .triangle_count();
    eprintln!("hull: {tris} triangles");
    let mut g = c.benchmark_group("ship");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(30))
        .warm_up_time(Duration::from_secs(1));
    g.throughput(Throughput::Elements(1));
    g.bench_function("diagram_wigley_250k_hb7_shooting_41", |b| {
        b.iter(|| black_box(ship_diagram(&file, Path::new(".")).expect("diagram")))
    });
    g.finish();
}

criterion_group!(benches, ship);
criterion_main!(benches);
