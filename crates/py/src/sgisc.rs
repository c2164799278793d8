//! `capsize.sgisc`: the second-generation intact stability criteria of a
//! ship file (the library's `capsize::sgisc::sgisc`), as nested dicts.

use crate::convert::to_py;
use crate::errors::capsize_err;
use capsize::ShipFile;
use pyo3::prelude::*;

/// The second-generation assessment of a ship file (as `capsize sgisc`),
/// as nested dicts and lists; `capsize.sgisc` adds numpy arrays.
#[pyfunction]
#[pyo3(signature = (path, condition=None))]
fn _sgisc<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    condition: Option<String>,
) -> PyResult<Bound<'py, PyAny>> {
    let r = py
        .detach(|| {
            let file = ShipFile::read(&path)?;
            let base = path.parent().unwrap_or(std::path::Path::new("."));
            capsize::sgisc::sgisc(&file, base, condition.as_deref())
        })
        .map_err(capsize_err)?;
    to_py(py, &r)
}

/// The conditions `_sgisc` assesses, in order (None: the file's
/// `[loading]`): the parts `capsize.distributed.sgisc` spreads.
#[pyfunction]
#[pyo3(signature = (path, condition=None))]
fn _sgisc_conditions(
    py: Python<'_>,
    path: std::path::PathBuf,
    condition: Option<String>,
) -> PyResult<Vec<Option<String>>> {
    py.detach(|| {
        let file = ShipFile::read(&path)?;
        let base = path.parent().unwrap_or(std::path::Path::new("."));
        capsize::sgisc::report::condition_names(&file, base, condition.as_deref())
    })
    .map_err(capsize_err)
}

/// One condition's entry of `_sgisc`'s `conditions` (None: the file's
/// `[loading]`).
#[pyfunction]
#[pyo3(signature = (path, name=None))]
fn _sgisc_condition<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    name: Option<String>,
) -> PyResult<Bound<'py, PyAny>> {
    let r = py
        .detach(|| {
            let file = ShipFile::read(&path)?;
            let base = path.parent().unwrap_or(std::path::Path::new("."));
            Ok::<_, capsize::CapsizeError>(capsize::sgisc::report::assess_condition(
                &file,
                base,
                name.as_deref(),
            ))
        })
        .map_err(capsize_err)?;
    to_py(py, &r)
}

/// `_sgisc`'s limiting KG curves and their note as a dict `{"limiting",
/// "limiting_note"}`, or None when the file turns them off.
#[pyfunction]
fn _sgisc_limiting<'py>(py: Python<'py>, path: std::path::PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let r = py
        .detach(|| {
            let file = ShipFile::read(&path)?;
            let base = path.parent().unwrap_or(std::path::Path::new("."));
            capsize::sgisc::report::limiting_part(&file, base)
        })
        .map_err(capsize_err)?;
    #[derive(serde::Serialize)]
    struct Part {
        limiting: Option<capsize::sgisc::SgiscLimiting>,
        limiting_note: Option<String>,
    }
    to_py(
        py,
        &r.map(|(limiting, limiting_note)| Part {
            limiting,
            limiting_note,
        }),
    )
}

/// The ship file's name and hull source, the head of `_sgisc`'s result.
#[pyfunction]
fn _sgisc_head(path: std::path::PathBuf) -> PyResult<(String, String)> {
    let file = ShipFile::read(&path).map_err(capsize_err)?;
    Ok((file.name.clone(), file.hull.source.clone()))
}

/// Registers `_sgisc` and its parts.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_sgisc, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_conditions, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_condition, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_limiting, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_head, m)?)
}
