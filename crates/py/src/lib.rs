//! The Python module `capsize`: a thin binding over the `capsize`
//! application layer and its `capsize-hydro` and `capsize-roll`. One file per core area; errors are mapped once, in
//! [`errors`]; heavy work runs with the GIL released.

mod basin;
mod convert;
mod design;
mod errors;
mod hydro;
mod loci;
mod param_basin;
mod roll;
mod seas;
mod seas_defaults;
mod seas_units;
mod sgisc;
mod ship;
mod ship_state;
mod sweep_units;

use pyo3::prelude::*;

/// A list of numbers as the CLI reads it: `start:stop:step` (inclusive,
/// values rounded to the decimals written) or `a,b,c`.
#[pyfunction]
fn parse_range(s: &str) -> PyResult<Vec<f64>> {
    capsize::ranges::parse_range(s).map_err(errors::capsize_err)
}

/// The library's request defaults (`capsize::spec`), for the test that
/// holds every keyword default of the bindings to them: `hull` and `model`
/// (the `Default` of `HullSpec` and `ModelSpec`), `unforced` (F and Ω of
/// the families Python builds unforced), `seventh` (a1, a2),
/// `max_initial_trim_deg` and `locus` (the continuation's step); the roll
/// runs' `simulate`, `poincare`, `floquet`, `sweep` (each with its `run`
/// settings) and the basins' `basin`, `integrity`, `integrity_map`.
#[pyfunction]
fn _spec_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    use capsize::spec::model as m;
    let v = serde_json::json!({
        "hull": capsize::spec::HullSpec::default(),
        "model": capsize::spec::ModelSpec::default(),
        "unforced": { "forcing": m::UNFORCED_FORCING, "omega": m::UNFORCED_OMEGA },
        "seventh": { "a1": m::DEFAULT_A1, "a2": m::DEFAULT_A2 },
        "max_initial_trim_deg": capsize::spec::MAX_INITIAL_TRIM_DEG,
        "locus": { "h_max": capsize::roll::locus::LocusOptions::DEFAULT_H_MAX },
        "seas": capsize::spec::SeasSpec::default(),
        // The roll runs and the basins.
        "simulate": capsize::spec::SimulateSpec::default(),
        "poincare": capsize::spec::PoincareSpec::default(),
        "floquet": capsize::spec::FloquetSpec::default(),
        "sweep": capsize::spec::SweepSpec::default(),
        "basin": capsize::spec::BasinSpec::default(),
        "integrity": capsize::spec::IntegritySpec::default(),
        "integrity_map": capsize::spec::IntegrityMapSpec::default(),
    });
    let v = specloci_defaults(v);
    convert::to_py(py, &v)
}

/// The loci, design and hull-command requests' defaults (specloci), added
/// to [`_spec_defaults`]: `loci` (the diagram), `melnikov`, `hb`, `wedge`,
/// `two_parameter`, `one_harmonic`, `design`, `hydrostatics`, `gz`, `scan`,
/// `kn`, `criteria`, `loading` (LCG, TCG), `builtin` (the generators'
/// panels) and `axes` (the free-trim and held axes and the solver, as
/// Python spells them).
fn specloci_defaults(mut v: serde_json::Value) -> serde_json::Value {
    use capsize::hydro::builtin as b;
    use capsize::spec::{self as s, stability as st};
    let more = serde_json::json!({
        "loci": s::LociSpec::default(),
        "melnikov": s::MelnikovSpec::default(),
        "hb": s::HbSpec::default(),
        "wedge": s::WedgeSpec::default(),
        "two_parameter": s::TwoParameterSpec::default(),
        "one_harmonic": s::OneHarmonicSpec::default(),
        "design": capsize::design::DesignSpec::default(),
        "hydrostatics": s::HydrostaticsSpec::default(),
        "gz": s::GzSpec::default(),
        "scan": s::ScanSpec::default(),
        "kn": s::KnSpec::default(),
        "criteria": s::CriteriaSpec::default(),
        "loading": {
            "lcg_m": capsize::ShipLoading::DEFAULT_LCG_M,
            "tcg_m": capsize::ShipLoading::DEFAULT_TCG_M,
        },
        "builtin": {
            "box": b::BOX_PANELS,
            "pontoon": b::PONTOON_PANELS,
            "wigley": b::WIGLEY_PANELS,
            "cylinder": [b::CYLINDER_PANELS_AROUND, b::CYLINDER_PANELS_ALONG],
        },
        "axes": {
            "free_trim": st::axis_key(st::FREE_TRIM_AXIS),
            "held": st::axis_key(st::HELD_AXIS),
            "solver": st::solver_key(s::GzSpec::default().solver),
        },
        "ranges": {
            "gz_heels": st::DEFAULT_GZ_HEELS,
            "kn_heels": st::DEFAULT_KN_HEELS,
            "loci_methods": s::loci::DEFAULT_METHODS,
        },
    });
    if let (Some(m), serde_json::Value::Object(extra)) = (v.as_object_mut(), more) {
        m.extend(extra);
    }
    v
}

/// The native module, imported by the `capsize` Python package.
#[pymodule]
fn _capsize(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(parse_range, m)?)?;
    m.add_function(wrap_pyfunction!(_spec_defaults, m)?)?;
    errors::register(m)?;
    hydro::register(m)?;
    ship::register(m)?;
    design::register(m)?;
    sgisc::register(m)?;
    let roll_mod = PyModule::new(m.py(), "roll")?;
    roll::register(&roll_mod)?;
    basin::register(&roll_mod)?;
    loci::register(&roll_mod)?;
    sweep_units::register(&roll_mod)?;
    seas_units::register(m, &roll_mod)?;
    m.add_submodule(&roll_mod)?;
    Ok(())
}
