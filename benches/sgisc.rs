//! The second-generation criteria for one loading condition on a
//! 250k-triangle hull (issue #23: "all five modes at both levels for one
//! condition on a 250k-triangle hull: under 30 s on 2 cores").
//!
//! The ship: the Wigley hull L = 100 m, B = 10 m, T = 6.25 m, D = 10 m at
//! 500 × (100 + 25) panels (250 998 triangles, as `benches/wave.rs`), a
//! lightship with a fuel tank and a cargo item (Δ ≈ 2.8 kt, KG ≈ 4.5 m,
//! GM ≈ 0.8 m), the roll, bilge keels, wind profile, service speed
//! (16 kn, Fn = 0.26), resistance, propeller and a bridge crew location of
//! the examples' trial ship scaled to it, and the default Rec. 34 scatter
//! table.
//!
//! Groups: `sgisc_levels` (all five modes at both levels, the issue's
//! figure), one per mode (`sgisc_dead_ship`, …: both levels of that mode),
//! and the optional third step apart, the direct assessments
//! (`sgisc_dead_ship_direct`: the Monte Carlo and split-time cells of a
//! plan; `sgisc_parametric_roll_direct`: the simulated amplitudes). Each
//! iteration assesses a fresh [`Context`] of the same ship (the hull is not
//! rebuilt), so no result computed once for a context is reused across
//! iterations.
//!
//! `SGISC_BENCH=pure_loss` (a group's name without `sgisc_`, or a
//! comma-separated list) runs only those groups; `SGISC_BENCH_CPU=1`
//! skips criterion and prints one cold run of each selected group with
//! its wall and CPU time (the quick figure on a loaded machine).
//!
//! # Figures
//!
//! The machine is shared (2 cores, load average 3–8 while measuring), so
//! the CPU time of the process (user + system, /proc/self/stat) is quoted
//! and the 2-core wall time estimated as CPU/2: the Level 2 sums run in
//! parallel over their wave cases, sea states and frequencies.
//!
//! One cold run each (`SGISC_BENCH_CPU=1`); each per-mode step runs on a
//! fresh context, so dead ship and excessive acceleration each include the
//! hull's r(ω) grid there, which `levels` computes once for both.
//!
//! | step | before (main at 1313e4a): CPU | CPU/2 | after: CPU | CPU/2 |
//! |---|---|---|---|---|
//! | **levels: all five modes, both levels** | 92.8 s | **46.4 s** | 43.3 s | **21.7 s** |
//! | dead ship, both levels | 21.8 s | 10.9 s | 6.6 s | 3.3 s |
//! | excessive acceleration, both levels | 18.2 s | 9.1 s | 3.4 s | 1.7 s |
//! | pure loss of stability, both levels | 47.4 s | 23.7 s | 34.3 s | 17.1 s |
//! | parametric roll, both levels | 6.8 s | 3.4 s | 3.5 s | 1.7 s |
//! | surf-riding/broaching, both levels | 0.3 s | 0.2 s | 0.4 s | 0.2 s |
//! | dead ship direct (optional, not in the 30 s) | 18.1 s | 9.1 s | 16.9 s | 8.5 s |
//! | parametric roll direct (optional, not in the 30 s) | 4.5 s | 2.2 s | 2.2 s | 1.1 s |
//!
//! With both direct assessments the page is ≈ 62 s of CPU (≈ 31 s on 2
//! idle cores): the issue's 30 s holds for the two levels, the optional
//! third step adds ≈ 10 s. The wall times on the loaded machine were 2–6
//! times CPU/2 (load average 8–10 on 2 cores). What changed:
//!
//! - the hull's r(ω) (40 Froude–Krylov integrations over the wetted mesh)
//!   is computed once per context ([`Context::grid`]) instead of once each
//!   by dead ship Level 2 and excessive acceleration Level 2, and its
//!   per-triangle divided differences are summed in one fused series with
//!   only the terms that count (`capsize_hydro::froude_krylov`): ≈ 17 s of
//!   CPU per grid before, ≈ 3 s after;
//! - pure loss Level 2 resolves the wave by the mean-matched surface at 32
//!   panels per wavelength instead of the interpolant at 128 (more accurate:
//!   `tests/app/sgisc_pure_loss_fit.rs`), and refines φ_v and φ_s from the
//!   table's cubic estimate with one exact two-heel run warm-started at the
//!   table's trim, instead of an Illinois iteration of cold single-heel
//!   balances (the Illinois iteration remains the fallback);
//! - the upright balances in waves (pure loss Level 1 (b), parametric roll's
//!   GM in waves and its surfaces) take the mean-matched surface at its
//!   default resolution (same 1e-6 volume bound, about eight times fewer
//!   panels than the interpolant's default).
//!
//! On 2 idle cores (load average 0.1, main at 75cfc51, one cold run each
//! by `SGISC_BENCH_CPU=1`), measured wall times:
//!
//! | step | wall | CPU |
//! |---|---|---|
//! | **levels: all five modes, both levels** | **16.5 s** | 27.7 s |
//! | dead ship | 5.5 s | 6.8 s |
//! | excessive acceleration | 1.9 s | 3.2 s |
//! | pure loss of stability | 9.5 s | 17.4 s |
//! | parametric roll | 1.6 s | 3.0 s |
//! | surf-riding/broaching | 0.5 s | 0.5 s |
//! | dead ship direct (optional) | 8.5 s | 16.3 s |
//! | parametric roll direct (optional) | 0.7 s | 1.5 s |
//!
//! So the two levels take 16.5 s against the issue's 30 s, and ≈ 26 s with
//! both direct assessments; the loaded machine's CPU times above
//! overstated the work by about 1.6×.
//!
//! What remains in pure loss Level 2 (≈ 30 s of CPU): 160 GZ tables of 17
//! heels each (the 16 wave cases × 10 crest positions), their first heel a
//! cold Newton balance (about a quarter), the fuel tank's liquid refloated
//! at every state of every balance (about a sixth), and the Krylov steps.

use capsize::ShipFile;
use capsize::sgisc::{
    Context, FailureMode, Level, assess_level, assess_levels, dead_ship, parametric_roll,
};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

/// The bench's ship file (see the module).
const SHIP: &str = r#"
name = "Wigley 250k"

[hull]
source = "wigley:L=100,B=10,T=6.25,D=10,nx=500,nz_below=100,nz_above=25"
rho = 1.025

[lightship]
mass_t = 1200.0
kg_m = 5.6
lcg_m = -1.0
tcg_m = 0.0

[[tanks]]
name = "FO"
cut = { x = [-40.0, -30.0], z = [0.5, 5.0] }
permeability = 0.98
density_t_m3 = 0.95

[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }

[bilge_keels]
length_m = 25.0
breadth_m = 0.3

[wind]
pressure_pa = 504.0
lever = "half_draught"
profile = { kind = "polygon", points = [[-50.0, 0.0], [50.0, 0.0], [50.0, 10.0], [-30.0, 10.0], [-30.0, 16.0], [-45.0, 16.0], [-45.0, 10.0], [-50.0, 10.0]] }

[weather]
bilge = { kind = "keels", area_m2 = 15.0 }

[sgisc]
service_speed_kn = 16.0
crew_locations = [[-38.0, 0.0, 16.0]]
resistance = [[0.0, 0.0], [2.0, 10.0], [4.0, 40.0], [6.0, 95.0], [8.0, 190.0], [10.0, 360.0], [12.0, 640.0]]
propeller = { diameter_m = 3.5, kt = [0.40, -0.32, -0.04], thrust_deduction = 0.2, wake_fraction = 0.25 }

[[conditions]]
name = "Loaded departure"
items = [{ name = "cargo", mass_t = 1560.0, x_m = 1.0, z_m = 3.6 }]
tanks = [{ tank = "FO", percent = 90.0 }]
"#;

const CONDITION: &str = "Loaded departure";

/// This process's CPU seconds (user + system; Linux /proc, else 0).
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

/// The ship file and the ship in its condition (built once).
struct Bench {
    file: ShipFile,
    ship: capsize::Ship,
}

impl Bench {
    fn new() -> Self {
        let file = ShipFile::parse(SHIP, Path::new("wigley_250k.toml")).expect("ship file");
        let ship = file
            .ship_in(Path::new("."), Some(CONDITION))
            .expect("the condition");
        assert!(ship.hull().triangle_count() > 250_000);
        Self { file, ship }
    }

    /// A fresh context: nothing computed for an earlier one is reused.
    fn ctx(&self) -> Context<'_> {
        Context::with_ship(
            &self.file,
            Path::new("."),
            Some(CONDITION.into()),
            self.ship.clone(),
        )
        .expect("context")
    }
}

/// The work of one step on a context, set up and ready to be timed.
type Run<'a> = Box<dyn FnOnce() + 'a>;

/// One step of the bench: its group name and how it sets up its timed work
/// on a context (what it needs and is not timed, e.g. the plan of a direct
/// assessment, is computed in the set-up).
type Step = (&'static str, for<'a> fn(&'a Context<'a>) -> Run<'a>);

fn both<'a>(ctx: &'a Context<'a>, mode: FailureMode) -> Run<'a> {
    Box::new(move || {
        for level in [Level::One, Level::Two] {
            black_box(assess_level(ctx, mode, level).expect("level"));
        }
    })
}

const STEPS: [Step; 8] = [
    ("levels", |c| {
        Box::new(move || {
            black_box(assess_levels(c).expect("levels"));
        })
    }),
    ("dead_ship", |c| {
        Box::new(move || {
            let (mode, plan) = dead_ship::assess_planned(c).expect("dead ship");
            black_box((mode, plan.is_ok()));
        })
    }),
    ("acceleration", |c| {
        both(c, FailureMode::ExcessiveAcceleration)
    }),
    ("pure_loss", |c| both(c, FailureMode::PureLoss)),
    ("parametric_roll", |c| {
        Box::new(move || {
            black_box(parametric_roll::assess_levels(c).expect("levels"));
        })
    }),
    ("surf_riding", |c| both(c, FailureMode::SurfRiding)),
    ("dead_ship_direct", |c| {
        let (_, plan) = dead_ship::assess_planned(c).expect("dead ship");
        let plan = plan.expect("a direct plan");
        Box::new(move || {
            black_box(dead_ship::direct::run(&plan).expect("direct"));
        })
    }),
    ("parametric_roll_direct", |c| {
        let (l1, l2) = parametric_roll::assess_levels(c).expect("levels");
        Box::new(move || {
            black_box(parametric_roll::direct_assessment(c, &l1, &l2).expect("direct"));
        })
    }),
];

/// The steps `SGISC_BENCH` selects (all by default).
fn selected() -> Vec<Step> {
    let want = std::env::var("SGISC_BENCH").unwrap_or_default();
    let names: Vec<&str> = want
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    STEPS
        .iter()
        .copied()
        .filter(|(n, _)| names.is_empty() || names.contains(n))
        .collect()
}

fn sgisc(c: &mut Criterion) {
    let bench = Bench::new();
    let steps = selected();
    if std::env::var("SGISC_BENCH_CPU").is_ok_and(|v| v == "1") {
        for (name, setup) in &steps {
            let ctx = bench.ctx();
            let run = setup(&ctx);
            let (c0, t0) = (cpu_seconds(), Instant::now());
            run();
            let cpu = cpu_seconds() - c0;
            println!(
                "{name:<24} wall {:>7.2} s  CPU {cpu:>7.2} s  CPU/2 {:>6.2} s",
                t0.elapsed().as_secs_f64(),
                cpu / 2.0
            );
        }
        return;
    }
    for (name, setup) in steps {
        let mut g = c.benchmark_group(format!("sgisc_{name}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(1))
            .measurement_time(Duration::from_secs(60));
        g.bench_function("wigley_250k", |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let ctx = bench.ctx();
                    let run = setup(&ctx);
                    let t0 = Instant::now();
                    run();
                    total += t0.elapsed();
                }
                total
            })
        });
        g.finish();
    }
}

criterion_group!(benches, sgisc);
criterion_main!(benches);
