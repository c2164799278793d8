//! Python bindings of `capsize seas` ([`capsize::spec::seas::SeasSpec`]):
//! `Ship.seas(...)` and `roll.seas(model, ...)`, and the units
//! `capsize.distributed.seas` runs on Dask (the parts of a sea state's
//! brute-force run, a sea state from its parts, the answer of the sea
//! states).
//!
//! The keywords are the fields of `SeasSpec` (`hs_m`, `tz_s`, `tp_s`,
//! `spectrum`, `gamma`, `scatter`, `exposure_h`, `seed`, `realisations`,
//! `components`, `steps_per_period`, `transient_periods`, `record_periods`,
//! `angle_deg`, `split_fraction`, `methods`, `wave_slope_coefficient`,
//! `omega0_rad_s`, `phi_v_deg`, `forcing_band`, `wind`, `gusts`,
//! `gust_kappa`, `synthesis`), spelled as in the ship
//! file's `[seas]` table: each given one replaces the base's (the ship
//! file's `[seas]`, else `SeasSpec::default()`); a number stands for a list
//! of one, a numpy array for its list. An unknown keyword is an
//! `InputError` naming it, as in the ship file.

use crate::convert::to_py;
use crate::errors::{InputError, capsize_err};
use crate::roll::PyModel;
use crate::seas_defaults::SeasDefaults;
use crate::ship::PyShip;
use capsize::Ship;
use capsize::hydro::Axis;
use capsize::seas::CellAnswer;
use capsize::spec::seas::{SeasAnswer, SeasPlan, SeasSpec, SeasStore, SeasTarget};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use std::path::PathBuf;

/// The keywords that take a list (a single number is a list of one).
const LISTS: [&str; 3] = ["hs_m", "tz_s", "tp_s"];

/// `base` with the keywords of `request` (None: keep the base's) set.
fn spec_of(
    py: Python<'_>,
    base: Option<&SeasSpec>,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<SeasSpec> {
    let base = base.cloned().unwrap_or_default();
    let Some(req) = request else {
        return Ok(base);
    };
    let mut v = serde_json::to_value(&base).map_err(|e| InputError::new_err(e.to_string()))?;
    let json = py.import("json")?;
    let obj = v
        .as_object_mut()
        .ok_or_else(|| InputError::new_err("the seas request is not a table"))?;
    for (k, val) in req.iter() {
        let key: String = k.extract()?;
        if val.is_none() {
            continue;
        }
        let val = if val.hasattr("tolist")? {
            val.call_method0("tolist")?
        } else {
            val
        };
        let text: String = json
            .call_method1("dumps", (&val,))
            .map_err(|e| InputError::new_err(format!("{key}: {e}")))?
            .extract()?;
        let mut x: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| InputError::new_err(format!("{key}: {e}")))?;
        if LISTS.contains(&key.as_str()) && x.is_number() {
            x = serde_json::Value::Array(vec![x]);
        }
        if key == "scatter"
            && let Some(p) = x.as_str()
        {
            // A path given here is read from the working directory.
            let p = PathBuf::from(p);
            if p.is_relative()
                && let Ok(cwd) = std::env::current_dir()
            {
                x = serde_json::Value::String(cwd.join(p).display().to_string());
            }
        }
        obj.insert(key, x);
    }
    serde_json::from_value(v).map_err(|e| InputError::new_err(format!("seas request: {e}")))
}

/// What a seas request is run on: a ship (with its axis, r and defaults)
/// or a scaled model.
enum Subject {
    Ship {
        ship: Box<Ship>,
        axis: Axis,
        r: f64,
        defaults: Box<SeasDefaults>,
    },
    Model(capsize::roll::Model),
}

impl Subject {
    fn of(target: &Bound<'_, PyAny>, axis: Option<&str>) -> PyResult<Self> {
        if let Ok(s) = target.cast::<PyShip>() {
            let s = s.get();
            let axis = match axis {
                Some(a) => a
                    .parse()
                    .map_err(|e: capsize::hydro::HydroError| InputError::new_err(e.to_string()))?,
                None => s.request().axis,
            };
            return Ok(Self::Ship {
                ship: Box::new(s.ship().clone()),
                axis,
                r: s.request().r,
                defaults: Box::new(s.seas_defaults().clone()),
            });
        }
        if let Ok(m) = target.cast::<PyModel>() {
            if axis.is_some() {
                return Err(InputError::new_err(
                    "axis is for a ship, not a scaled model",
                ));
            }
            return Ok(Self::Model(m.get().model().clone()));
        }
        Err(InputError::new_err(
            "seas runs on a capsize.Ship or a capsize.roll.Model",
        ))
    }

    fn base_spec(&self) -> Option<&SeasSpec> {
        match self {
            Self::Ship { defaults, .. } => defaults.spec.as_ref(),
            Self::Model(_) => None,
        }
    }

    fn plan(&self, spec: &SeasSpec) -> capsize::Result<SeasPlan> {
        match self {
            Self::Ship {
                ship,
                axis,
                r,
                defaults,
            } => spec.plan(
                SeasTarget::Ship {
                    name: &defaults.name,
                    ship: ship.as_ref(),
                    axis: *axis,
                    r: *r,
                    wind: defaults.wind.as_ref(),
                },
                defaults.base.as_deref(),
            ),
            Self::Model(m) => spec.plan(SeasTarget::Model(m), None),
        }
    }
}

fn nan(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

/// The answer as a dict (the JSON of `capsize seas`, seas.json) with numpy
/// arrays added: per sea state, in `brute_force`, the times to capsize
/// (`times_to_capsize_s`), the roll-maxima histogram (`maxima_edges_deg`,
/// `maxima_counts`) and the upcrossings as arrays (`upcrossing_angle_deg`,
/// `upcrossing_rate_per_h` (NaN: none seen), `upcrossing_lower_per_h`,
/// `upcrossing_upper_per_h`, `upcrossing_rice_per_h`); over the sea states,
/// `hs_m`, `tz_s`, `tp_s`, `p_cell` and the headline estimate's
/// `rate_per_h` (NaN: an upper bound only), `rate_lower_per_h`,
/// `rate_upper_per_h`, `probability`, `p_lower`, `p_upper`.
pub fn answer_to_py<'py>(py: Python<'py>, a: &SeasAnswer) -> PyResult<Bound<'py, PyAny>> {
    let d = to_py(py, a)?;
    let arr = |v: &[f64]| PyArray1::from_slice(py, v);
    let cells = d.get_item("cells")?;
    for (k, c) in a.cells.iter().enumerate() {
        let Some(b) = &c.brute_force else { continue };
        let bd = cells.get_item(k)?.get_item("brute_force")?;
        bd.set_item("times_to_capsize_s", arr(&b.times_to_capsize_s))?;
        bd.set_item("maxima_edges_deg", arr(&b.maxima_edges_deg))?;
        bd.set_item("maxima_counts", PyArray1::from_slice(py, &b.maxima_counts))?;
        let u = &b.upcrossings;
        let col = |f: &dyn Fn(&capsize::seas::Upcrossing) -> f64| {
            arr(&u.iter().map(f).collect::<Vec<_>>())
        };
        bd.set_item("upcrossing_angle_deg", col(&|x| x.angle_deg))?;
        bd.set_item("upcrossing_rate_per_h", col(&|x| nan(x.rate_per_h)))?;
        bd.set_item("upcrossing_lower_per_h", col(&|x| x.lower_per_h))?;
        bd.set_item("upcrossing_upper_per_h", col(&|x| x.upper_per_h))?;
        bd.set_item("upcrossing_rice_per_h", col(&|x| x.rice_per_h))?;
    }
    let over = |f: &dyn Fn(&CellAnswer) -> f64| arr(&a.cells.iter().map(f).collect::<Vec<_>>());
    d.set_item("hs_m", over(&|c| nan(c.hs_m)))?;
    d.set_item("tz_s", over(&|c| nan(c.tz_s)))?;
    d.set_item("tp_s", over(&|c| nan(c.tp_s)))?;
    d.set_item("p_cell", over(&|c| nan(c.p_cell)))?;
    let best = |c: &CellAnswer| c.best_rate();
    d.set_item("rate_per_h", over(&|c| nan(best(c).and_then(|r| r.0))))?;
    d.set_item("rate_lower_per_h", over(&|c| nan(best(c).map(|r| r.1))))?;
    d.set_item("rate_upper_per_h", over(&|c| nan(best(c).map(|r| r.2))))?;
    fn bp(c: &CellAnswer) -> Option<&capsize::seas::Best> {
        c.best.as_ref()
    }
    d.set_item(
        "probability",
        over(&|c| nan(bp(c).and_then(|b| b.probability))),
    )?;
    d.set_item("p_lower", over(&|c| nan(bp(c).map(|b| b.p_lower))))?;
    d.set_item("p_upper", over(&|c| nan(bp(c).map(|b| b.p_upper))))?;
    Ok(d)
}

/// `Ship.seas` and `roll.seas`: the request run on `target`, in the store
/// at `store` when given (resumed from it).
pub fn seas<'py>(
    py: Python<'py>,
    target: &Bound<'_, PyAny>,
    axis: Option<&str>,
    store: Option<PathBuf>,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let subject = Subject::of(target, axis)?;
    let spec = spec_of(py, subject.base_spec(), request)?;
    let a = py
        .detach(|| {
            let plan = subject.plan(&spec)?;
            plan.run(store.as_deref(), None, None)
        })
        .map_err(capsize_err)?;
    answer_to_py(py, &a)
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
    seas(py, model, None, store, request)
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
    let subject = Subject::of(target, axis)?;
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
    let subject = Subject::of(target, axis)?;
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
