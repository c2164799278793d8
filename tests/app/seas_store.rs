//! `capsize::spec::SeasSpec` run in pieces: a run stopped after k sea states
//! and resumed from its store, and a sea state's brute-force run cut into
//! parts of realisations and summarised from their records, give bitwise the
//! answer of a run in one go (compared as their JSON text, which holds every
//! bit of every float); a store of another request is refused.

use capsize::seas::SeasMethod;
use capsize::spec::ModelSpec;
use capsize::spec::seas::{SeasAnswer, SeasSpec, SeasTarget};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

fn spec() -> SeasSpec {
    SeasSpec {
        hs_m: vec![5.0, 6.0],
        tz_s: vec![8.0, 10.0],
        realisations: 6,
        components: 40,
        record_periods: 60.0,
        transient_periods: 5.0,
        methods: vec![SeasMethod::BruteForce, SeasMethod::Flux],
        omega0_rad_s: Some(0.6),
        phi_v_deg: Some(35.0),
        ..SeasSpec::default()
    }
}

fn json(a: &SeasAnswer) -> String {
    serde_json::to_string(a).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("seas_store_{}_{name}.jsonl", std::process::id()));
    let _ = std::fs::remove_file(&p);
    p
}

#[test]
fn a_run_stopped_after_k_sea_states_resumes_to_the_same_bits() {
    let model = ModelSpec::default().build().unwrap();
    let s = spec();
    let whole = s.run(SeasTarget::Model(&model), None, None, None).unwrap();
    assert_eq!(whole.cells.len(), 4);
    assert!(!whole.cancelled);
    for k in [1usize, 3] {
        let path = tmp(&format!("k{k}"));
        // Stop once k sea states are stored (the flag is read before each).
        let stop = AtomicBool::new(false);
        let progress = |done: usize, _total: usize| {
            if done >= k {
                stop.store(true, Ordering::Relaxed);
            }
        };
        let part = s
            .run_stored(
                SeasTarget::Model(&model),
                None,
                &path,
                Some(&stop),
                Some(&progress),
            )
            .unwrap();
        assert!(part.cancelled);
        assert_eq!(part.cells.len(), k);
        // The file: a header and one line per finished sea state.
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), 1 + k);
        // Resumed: only the rest is computed, and the answer is the whole's.
        let computed = std::cell::Cell::new(0usize);
        let count = |done: usize, _total: usize| {
            assert!(done > k, "sea state {done} was computed again");
            computed.set(computed.get() + 1);
        };
        let resumed = s
            .run_stored(SeasTarget::Model(&model), None, &path, None, Some(&count))
            .unwrap();
        assert_eq!(computed.get(), 4 - k);
        assert_eq!(json(&resumed), json(&whole));
        // A finished store computes nothing and still gives the same.
        let again = s
            .run_stored(
                SeasTarget::Model(&model),
                None,
                &path,
                None,
                Some(&|_: usize, _: usize| panic!("nothing is left to compute")),
            )
            .unwrap();
        assert_eq!(json(&again), json(&whole));
        // Another request is refused, never mixed in.
        let other = SeasSpec {
            seed: 2,
            ..s.clone()
        };
        let e = other
            .run_stored(SeasTarget::Model(&model), None, &path, None, None)
            .unwrap_err();
        assert!(e.to_string().contains("another configuration"), "{e}");
        let _ = std::fs::remove_file(&path);
    }
}

#[test]
fn a_sea_state_from_the_records_of_its_parts_is_the_sea_state() {
    let model = ModelSpec::default().build().unwrap();
    let s = SeasSpec {
        hs_m: vec![6.0],
        tz_s: vec![8.0],
        ..spec()
    };
    let plan = s.plan(SeasTarget::Model(&model), None).unwrap();
    assert_eq!((plan.len(), plan.realisations()), (1, 6));
    let whole = serde_json::to_string(&plan.cell(0, None).unwrap()).unwrap();
    for split in [vec![6], vec![1, 5], vec![2, 1, 3], vec![1; 6]] {
        let mut first = 0u64;
        let mut parts = Vec::new();
        for n in &split {
            parts.push(plan.records(0, first, *n).unwrap());
            first += *n as u64;
        }
        // Any order of the parts.
        parts.reverse();
        let recs = parts.into_iter().flatten().collect();
        let c = plan.cell_from_records(0, recs).unwrap();
        assert_eq!(serde_json::to_string(&c).unwrap(), whole, "{split:?}");
    }
    // A part outside the run, or records missing one realisation, are errors.
    assert!(plan.records(0, 5, 2).is_err());
    assert!(plan.records(1, 0, 1).is_err());
    let mut recs = plan.records(0, 0, 6).unwrap();
    recs.remove(3);
    assert!(plan.cell_from_records(0, recs).is_err());
    let mut twice = plan.records(0, 0, 6).unwrap();
    twice[5] = twice[4].clone();
    assert!(plan.cell_from_records(0, twice).is_err());
}
