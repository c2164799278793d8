//! The Python module `capsize`: a thin binding over the `capsize`
//! application layer and its `capsize-hydro` and `capsize-roll`. One file per core area; errors are mapped once, in
//! [`errors`]; heavy work runs with the GIL released.

mod basin;
mod convert;
mod design;
mod errors;
mod hydro;
mod loci;
mod roll;
mod ship;
mod sweep_units;

use pyo3::prelude::*;

/// A list of numbers as the CLI reads it: `start:stop:step` (inclusive,
/// values rounded to the decimals written) or `a,b,c`.
#[pyfunction]
fn parse_range(s: &str) -> PyResult<Vec<f64>> {
    capsize::ranges::parse_range(s).map_err(errors::capsize_err)
}

/// The native module, imported by the `capsize` Python package.
#[pymodule]
fn _capsize(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(parse_range, m)?)?;
    errors::register(m)?;
    hydro::register(m)?;
    ship::register(m)?;
    design::register(m)?;
    let roll_mod = PyModule::new(m.py(), "roll")?;
    roll::register(&roll_mod)?;
    basin::register(&roll_mod)?;
    loci::register(&roll_mod)?;
    sweep_units::register(&roll_mod)?;
    m.add_submodule(&roll_mod)?;
    Ok(())
}
