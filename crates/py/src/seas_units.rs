//! The units `capsize.distributed.seas` runs on Dask (the request
//! resolved, the parts of a sea state's brute-force run, a sea state from
//! its parts, the answer of the sea states, the resumable store), and
//! `roll.seas`: each takes its target (a `Ship` or a `roll.Model`) as a
//! Python object.

use crate::errors::{InputError, capsize_err};
use crate::roll::PyModel;
use crate::seas::{Subject, answer_to_py, spec_of};
use crate::ship::PyShip;
use capsize::seas::CellAnswer;
use capsize::spec::seas::{SeasSpec, SeasStore};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use std::path::PathBuf;

/// What `target` (a Ship, with `axis` or its own, or a roll.Model) is, for
/// a seas request.
pub(crate) fn subject_of(target: &Bound<'_, PyAny>, axis: Option<&str>) -> PyResult<Subject> {
    if let Ok(s) = target.cast::<PyShip>() {
        return s.get().seas_subject(axis);
    }
    if let Ok(m) = target.cast::<PyModel>() {
        if axis.is_some() {
            return Err(InputError::new_err(
                "axis is for a ship, not a scaled model",
            ));
        }
        return Ok(Subject::Model(m.get().model().clone()));
    }
    Err(InputError::new_err(
        "seas runs on a capsize.Ship or a capsize.roll.Model",
    ))
}

/// Capsize in irregular beam seas of the scaled model (`capsize seas
/// --model ...`): the keywords are the fields of `capsize.spec`'s
/// `SeasSpec` (see `Ship.seas`); a sea needs `omega0_rad_s` and
/// `phi_v_deg`, or give a flat forcing spectrum `forcing_band = [Ωa, Ωb,
/// S0]`. The model's own regular forcing is replaced by the sea. `store`: a
/// resumable JSON-lines file of the finished sea states.
#[pyfunction(name = "seas")]
#[pyo3(signature = (model, *, store=None, **request))]
fn roll_seas<'py>(
    py: Python<'py>,
    model: &Bound<'_, PyAny>,
    store: Option<PathBuf>,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    if model.cast::<PyModel>().is_err() {
        return Err(InputError::new_err("roll.seas takes a capsize.roll.Model"));
    }
    crate::seas::run(py, subject_of(model, None)?, store, request)
}

/// The request resolved for `target` (a Ship or a roll.Model): the
/// `SeasSpec` JSON of its base with the keywords of `request` set, and
/// (sea states, realisations per sea state, whether brute force runs).
#[pyfunction]
#[pyo3(signature = (target, axis=None, request=None))]
fn _seas_request(
    py: Python<'_>,
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<(String, usize, usize, bool)> {
    let subject = subject_of(target, axis)?;
    let spec = spec_of(py, subject.base_spec(), request)?;
    let plan = py.detach(|| subject.plan(&spec)).map_err(capsize_err)?;
    let json = serde_json::to_string(&spec).map_err(|e| InputError::new_err(e.to_string()))?;
    Ok((
        json,
        plan.len(),
        plan.realisations(),
        plan.has_brute_force(),
    ))
}

fn plan_of(
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    spec_json: &str,
) -> PyResult<(Subject, SeasSpec)> {
    let subject = subject_of(target, axis)?;
    let spec: SeasSpec = serde_json::from_str(spec_json)
        .map_err(|e| InputError::new_err(format!("seas request: {e}")))?;
    Ok((subject, spec))
}

/// The brute-force records (JSON bytes) of realisations `first .. first +
/// count` of sea state `cell`.
#[pyfunction]
#[pyo3(signature = (target, axis, spec_json, cell, first, count))]
fn _seas_records_unit<'py>(
    py: Python<'py>,
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    spec_json: &str,
    cell: usize,
    first: u64,
    count: usize,
) -> PyResult<Bound<'py, PyBytes>> {
    let (subject, spec) = plan_of(target, axis, spec_json)?;
    let recs = py
        .detach(|| subject.plan(&spec)?.records(cell, first, count))
        .map_err(capsize_err)?;
    let json = serde_json::to_vec(&recs).map_err(|e| InputError::new_err(e.to_string()))?;
    Ok(PyBytes::new(py, &json))
}

/// Sea state `cell` (its `CellAnswer` as JSON) from the records of its
/// parts (`parts`, the bytes of [`_seas_records_unit`]; empty without brute
/// force).
#[pyfunction]
#[pyo3(signature = (target, axis, spec_json, cell, parts))]
fn _seas_cell_unit(
    py: Python<'_>,
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    spec_json: &str,
    cell: usize,
    parts: Vec<Vec<u8>>,
) -> PyResult<String> {
    let (subject, spec) = plan_of(target, axis, spec_json)?;
    let mut recs = Vec::new();
    for p in &parts {
        let mut r: Vec<capsize::roll::seas::monte_carlo::RealisationRecord> =
            serde_json::from_slice(p).map_err(|e| InputError::new_err(format!("records: {e}")))?;
        recs.append(&mut r);
    }
    let c = py
        .detach(|| {
            let plan = subject.plan(&spec)?;
            if plan.has_brute_force() {
                plan.cell_from_records(cell, recs)
            } else {
                plan.cell(cell, None)
            }
        })
        .map_err(capsize_err)?;
    serde_json::to_string(&c).map_err(|e| InputError::new_err(e.to_string()))
}

/// The answer (as `Ship.seas` returns it) of the sea states `cells` (the
/// JSON of [`_seas_cell_unit`], in order).
#[pyfunction]
#[pyo3(signature = (target, axis, spec_json, cells))]
fn _seas_answer<'py>(
    py: Python<'py>,
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    spec_json: &str,
    cells: &Bound<'_, PyList>,
) -> PyResult<Bound<'py, PyAny>> {
    let (subject, spec) = plan_of(target, axis, spec_json)?;
    let mut cs = Vec::with_capacity(cells.len());
    for c in cells.iter() {
        let s: String = c.extract()?;
        cs.push(
            serde_json::from_str::<CellAnswer>(&s)
                .map_err(|e| InputError::new_err(format!("sea state: {e}")))?,
        );
    }
    let a = py
        .detach(|| Ok::<_, capsize::CapsizeError>(subject.plan(&spec)?.answer(cs, false)))
        .map_err(capsize_err)?;
    answer_to_py(py, &a)
}

/// The resumable store of a seas request (`capsize seas --store`'s file),
/// for `capsize.distributed.seas`: opened for the request `spec_json` on
/// `target`, it holds the first sea states, in order; a store of another
/// request or target is refused (`FileError`).
#[pyclass(name = "_SeasStore", module = "capsize._capsize")]
pub struct PySeasStore {
    store: SeasStore,
    done: Vec<String>,
}

#[pymethods]
impl PySeasStore {
    #[new]
    #[pyo3(signature = (path, target, axis, spec_json))]
    fn py_new(
        py: Python<'_>,
        path: PathBuf,
        target: &Bound<'_, PyAny>,
        axis: Option<&str>,
        spec_json: &str,
    ) -> PyResult<Self> {
        let (subject, spec) = plan_of(target, axis, spec_json)?;
        let (store, cells) = py
            .detach(|| subject.plan(&spec)?.open_store(&path))
            .map_err(capsize_err)?;
        let done = cells
            .iter()
            .map(serde_json::to_string)
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| InputError::new_err(e.to_string()))?;
        Ok(Self { store, done })
    }

    /// The stored sea states (their `CellAnswer` JSON), in order.
    #[getter]
    fn done(&self) -> Vec<String> {
        self.done.clone()
    }

    /// The sea states of the request.
    #[getter]
    fn total(&self) -> usize {
        self.store.total()
    }

    fn __len__(&self) -> usize {
        self.store.len()
    }

    /// Appends sea state `cell` (the JSON of `_seas_cell_unit`), which must
    /// be the next one, and flushes it.
    fn append(&mut self, py: Python<'_>, cell: usize, cell_json: &str) -> PyResult<()> {
        let c: CellAnswer = serde_json::from_str(cell_json)
            .map_err(|e| InputError::new_err(format!("sea state: {e}")))?;
        let store = &mut self.store;
        py.detach(|| store.append(cell, c)).map_err(capsize_err)?;
        self.done.push(cell_json.to_string());
        Ok(())
    }
}

/// Registers the units in the native module and `seas` in `roll`.
pub fn register(m: &Bound<'_, PyModule>, roll: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySeasStore>()?;
    m.add_function(wrap_pyfunction!(_seas_request, m)?)?;
    m.add_function(wrap_pyfunction!(_seas_records_unit, m)?)?;
    m.add_function(wrap_pyfunction!(_seas_cell_unit, m)?)?;
    m.add_function(wrap_pyfunction!(_seas_answer, m)?)?;
    roll.add_function(wrap_pyfunction!(roll_seas, roll)?)
}
