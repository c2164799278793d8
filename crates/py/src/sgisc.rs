//! `capsize.sgisc`: the second-generation intact stability criteria of a
//! ship file (the library's `capsize::sgisc::sgisc`), as nested dicts.

use crate::convert::to_py;
use crate::errors::{InputError, capsize_err};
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

/// One condition's entry with dead ship's direct assessment still to run:
/// (the entry as JSON, the plan as JSON or None, the plan's cells), the
/// first task of `capsize.distributed.sgisc` per condition.
#[pyfunction]
#[pyo3(signature = (path, name=None))]
fn _sgisc_condition_parts(
    py: Python<'_>,
    path: std::path::PathBuf,
    name: Option<String>,
) -> PyResult<(String, Option<String>, usize)> {
    let (c, plan) = py
        .detach(|| {
            let file = ShipFile::read(&path)?;
            let base = path.parent().unwrap_or(std::path::Path::new("."));
            Ok::<_, capsize::CapsizeError>(capsize::sgisc::report::condition_parts(
                &file,
                base,
                name.as_deref(),
            ))
        })
        .map_err(capsize_err)?;
    let n = plan.as_ref().map_or(0, |p| p.jobs.len());
    Ok((json(&c)?, plan.as_ref().map(json).transpose()?, n))
}

fn json<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| InputError::new_err(e.to_string()))
}

/// Sea state `cell` of a dead ship direct plan (the JSON of
/// `_sgisc_condition_parts`), simulated: its result as JSON.
#[pyfunction]
fn _sgisc_dead_ship_cell(py: Python<'_>, plan: &str, cell: usize) -> PyResult<String> {
    let plan = parse_plan(plan)?;
    let c = py
        .detach(|| capsize::sgisc::dead_ship::direct::run_cell(&plan, cell))
        .map_err(capsize_err)?;
    serde_json::to_string(&c).map_err(|e| InputError::new_err(e.to_string()))
}

/// The entry of `_sgisc_condition_parts` (`condition`, JSON) with the
/// direct assessment of `plan` and its simulated `cells` (JSON, in the
/// plan's order) put in: `_sgisc_condition`'s entry, to the bit.
#[pyfunction]
#[pyo3(signature = (condition, plan, cells))]
fn _sgisc_condition_finish<'py>(
    py: Python<'py>,
    condition: &str,
    plan: Option<&str>,
    cells: Vec<String>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut v: serde_json::Value = serde_json::from_str(condition)
        .map_err(|e| InputError::new_err(format!("condition: {e}")))?;
    if let Some(plan) = plan {
        let plan = parse_plan(plan)?;
        let cells = cells
            .iter()
            .map(|c| serde_json::from_str(c))
            .collect::<Result<Vec<capsize::sgisc::dead_ship::DirectCell>, _>>()
            .map_err(|e| InputError::new_err(format!("dead ship direct cell: {e}")))?;
        capsize::sgisc::report::finish_condition_value(&mut v, &plan, &cells)
            .map_err(capsize_err)?;
    } else if !cells.is_empty() {
        return Err(InputError::new_err(
            "cells given without a dead ship direct plan",
        ));
    }
    to_py(py, &v)
}

fn parse_plan(plan: &str) -> PyResult<capsize::sgisc::dead_ship::DirectPlan> {
    serde_json::from_str(plan)
        .map_err(|e| InputError::new_err(format!("dead ship direct plan: {e}")))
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
    m.add_function(wrap_pyfunction!(_sgisc_condition_parts, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_dead_ship_cell, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_condition_finish, m)?)?;
    m.add_function(wrap_pyfunction!(_sgisc_head, m)?)
}
