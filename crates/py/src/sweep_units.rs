//! The units a distributed integrity sweep is cut into, and the resumable
//! store its results stream into, for `capsize.distributed`.
//!
//! A sweep is described by its *spec*: the JSON of the configuration its
//! store is keyed by ([`SweepConfig`], the header the CLI writes too). A
//! unit reads the spec and computes either the unforced reference of one Ω
//! (with the points at F = 0 and a first run) or a run of points of one Ω against that
//! reference, returning each point as the exact line the store holds. The
//! first run of an Ω is computed with its reference, so a sweep of one run
//! per Ω costs what it costs in one process. The
//! store ([`PyIntegrityStore`]) is `capsize_roll`'s [`SweepStore`], so a
//! sweep started on a cluster resumes in the CLI and the other way round.
//! Units run without the GIL, on a rayon pool of the size asked for.

use crate::basin::{grid_spec, points_dict};
use crate::errors::{capsize_err, roll_err};
use crate::roll::PyModel;
use capsize::spec::basin::{IntegrityMapSpec, SweepPlan};
use capsize_roll::Model;
use capsize_roll::basin::{BasinOptions, Monitor};
use capsize_roll::integrity::{
    IntegrityPoint, Reference, SweepConfig, points_task, reference_task,
};
use capsize_roll::sweep_store::SweepStore;
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Deserialize;
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

/// A sweep's spec read back: the owned form of [`SweepConfig`].
#[derive(Deserialize)]
struct SweepSpec {
    kind: String,
    model: Model,
    options: BasinOptions,
    omegas: Vec<f64>,
    forcings: Vec<f64>,
}

impl SweepSpec {
    fn parse(spec: &str) -> PyResult<Self> {
        let s: Self = serde_json::from_str(spec)
            .map_err(|e| crate::errors::InputError::new_err(format!("invalid sweep spec: {e}")))?;
        s.config().validate().map_err(roll_err)?;
        Ok(s)
    }

    fn config(&self) -> SweepConfig<'_> {
        SweepConfig {
            kind: SweepConfig::kind_of(self.kind == SweepConfig::kind_of(true)),
            model: &self.model,
            options: &self.options,
            omegas: &self.omegas,
            forcings: &self.forcings,
        }
    }
}

/// Runs `f` on a rayon pool of `threads` threads (one pool per size and
/// process, kept), or on the global pool for `None`. Results do not depend
/// on the number of threads.
pub(crate) fn on_pool<R: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> R + Send,
) -> PyResult<R> {
    let Some(n) = threads else {
        return Ok(f());
    };
    if n == 0 {
        return Err(crate::errors::InputError::new_err(
            "invalid parameter threads: must be >= 1",
        ));
    }
    static POOLS: OnceLock<Mutex<HashMap<usize, Arc<rayon::ThreadPool>>>> = OnceLock::new();
    let pool = {
        let mut pools = POOLS
            .get_or_init(Default::default)
            .lock()
            .unwrap_or_else(|p| p.into_inner());
        match pools.get(&n) {
            Some(p) => p.clone(),
            None => {
                let p = Arc::new(
                    rayon::ThreadPoolBuilder::new()
                        .num_threads(n)
                        .build()
                        .map_err(|e| crate::errors::ComputationError::new_err(e.to_string()))?,
                );
                pools.insert(n, p.clone());
                p
            }
        }
    };
    Ok(pool.install(f))
}

fn lines(points: &[IntegrityPoint]) -> PyResult<Vec<String>> {
    points
        .iter()
        .map(|p| SweepStore::<IntegrityPoint>::line(p).map_err(roll_err))
        .collect()
}

fn json_err(e: serde_json::Error) -> PyErr {
    crate::errors::InputError::new_err(e.to_string())
}

/// The unforced reference of Ω = omegas[i_omega] of the sweep `spec`, and
/// the store lines of its points `i_fs` (in that order): those at F = 0
/// from the reference basin, the others computed against the reference.
/// Returns (reference as JSON, lines). Runs on `threads` rayon threads
/// (default: all cores).
#[pyfunction]
#[pyo3(signature = (spec, i_omega, i_fs, threads=None))]
fn _reference_unit(
    py: Python<'_>,
    spec: &str,
    i_omega: usize,
    i_fs: Vec<usize>,
    threads: Option<usize>,
) -> PyResult<(String, Vec<String>)> {
    let s = SweepSpec::parse(spec)?;
    let (r, mut pts) = py
        .detach(|| {
            on_pool(threads, || {
                let c = s.config();
                let (r, mut pts) = reference_task(&c, i_omega, &i_fs, Monitor::none())?;
                points_task(&c, i_omega, &i_fs, &r, Monitor::none(), &mut |p| {
                    pts.push(p);
                    Ok(())
                })?;
                Ok::<_, capsize_roll::RollError>((r, pts))
            })
        })?
        .map_err(roll_err)?;
    let rank = |p: &IntegrityPoint| i_fs.iter().position(|&i| i == p.i_f);
    pts.sort_by_key(rank);
    Ok((serde_json::to_string(&r).map_err(json_err)?, lines(&pts)?))
}

/// The store lines of the points (i_omega, i_f) for `i_fs` whose F is not
/// 0, against `reference` (the JSON from `_reference_unit` for this Ω).
#[pyfunction]
#[pyo3(signature = (spec, i_omega, i_fs, reference, threads=None))]
fn _points_unit(
    py: Python<'_>,
    spec: &str,
    i_omega: usize,
    i_fs: Vec<usize>,
    reference: &str,
    threads: Option<usize>,
) -> PyResult<Vec<String>> {
    let s = SweepSpec::parse(spec)?;
    let r: Reference = serde_json::from_str(reference).map_err(json_err)?;
    let pts = py
        .detach(|| {
            on_pool(threads, || {
                let mut pts = Vec::with_capacity(i_fs.len());
                points_task(&s.config(), i_omega, &i_fs, &r, Monitor::none(), &mut |p| {
                    pts.push(p);
                    Ok(())
                })
                .map(|()| pts)
            })
        })?
        .map_err(roll_err)?;
    lines(&pts)
}

/// The resumable results file of an integrity map or curve: the CLI's
/// JSON-lines store (`capsize integrity-map --out PREFIX` writes
/// PREFIX.jsonl). Opening an existing file of the same sweep returns its
/// points; one of another configuration is refused (OSError).
///
/// `IntegrityStore(path, model, omegas, forcings, map=True, ...grid...)`
/// takes the arguments of `integrity_map` (for a curve, `map=False` and
/// `omegas=[model.omega]`).
#[pyclass(name = "IntegrityStore", module = "capsize.roll")]
pub struct PyIntegrityStore {
    store: SweepStore<IntegrityPoint>,
    spec: String,
    omegas: Vec<f64>,
    forcings: Vec<f64>,
    map: bool,
    points: Vec<IntegrityPoint>,
    done: HashSet<(usize, usize)>,
}

#[pymethods]
impl PyIntegrityStore {
    #[new]
    #[pyo3(signature = (path, model, omegas, forcings, map=true,
        x_range=IntegrityMapSpec::default().grid.x_range.into(),
        v_range=IntegrityMapSpec::default().grid.v_range.into(), nx=IntegrityMapSpec::default().grid.nx,
        nv=IntegrityMapSpec::default().grid.nv, cycles=IntegrityMapSpec::default().grid.cycles,
        steps_per_cycle=IntegrityMapSpec::default().grid.steps_per_cycle, psi0_deg=None, rtol=None,
        atol=IntegrityMapSpec::default().grid.atol, x_cap=None,
        attractor_cycles=IntegrityMapSpec::default().grid.attractor_cycles))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        py: Python<'_>,
        path: PathBuf,
        model: &PyModel,
        omegas: Vec<f64>,
        forcings: Vec<f64>,
        map: bool,
        x_range: (f64, f64),
        v_range: (f64, f64),
        nx: usize,
        nv: usize,
        cycles: u32,
        steps_per_cycle: usize,
        psi0_deg: Option<f64>,
        rtol: Option<f64>,
        atol: f64,
        x_cap: Option<(f64, f64)>,
        attractor_cycles: u32,
    ) -> PyResult<Self> {
        let grid = grid_spec(
            x_range,
            v_range,
            nx,
            nv,
            cycles,
            steps_per_cycle,
            psi0_deg,
            rtol,
            atol,
            x_cap,
            attractor_cycles,
            true,
        );
        let plan = SweepPlan::new(map, model.model(), &grid, omegas.clone(), forcings.clone())
            .map_err(capsize_err)?;
        let config = plan.config();
        let spec = serde_json::to_string(&config).map_err(json_err)?;
        let (store, points) = py
            .detach(|| SweepStore::<IntegrityPoint>::open(&path, &config))
            .map_err(roll_err)?;
        let done = points.iter().map(|p| (p.i_omega, p.i_f)).collect();
        Ok(Self {
            store,
            spec,
            omegas,
            forcings,
            map,
            points,
            done,
        })
    }

    /// The sweep's spec: the JSON configuration of the store's header line.
    #[getter]
    fn spec(&self) -> &str {
        &self.spec
    }

    /// The file's path.
    #[getter]
    fn path(&self) -> PathBuf {
        self.store.path().to_path_buf()
    }

    /// The Ω values of the sweep.
    #[getter]
    fn omegas<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.omegas)
    }

    /// The F values of the sweep.
    #[getter]
    fn forcings<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.forcings)
    }

    /// Whether the store holds a map (else a curve).
    #[getter]
    fn map(&self) -> bool {
        self.map
    }

    /// The number of points of the whole sweep, len(omegas) × len(forcings).
    #[getter]
    fn total(&self) -> usize {
        self.omegas.len() * self.forcings.len()
    }

    /// The (i_omega, i_f) of the points already stored, int64 array (k, 2)
    /// in the order they were stored.
    #[getter]
    fn done<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let flat: Vec<i64> = self
            .points
            .iter()
            .flat_map(|p| [p.i_omega as i64, p.i_f as i64])
            .collect();
        let a = Array2::from_shape_vec((self.points.len(), 2), flat)
            .map_err(|e| crate::errors::InputError::new_err(e.to_string()))?;
        Ok(PyArray2::from_owned_array(py, a))
    }

    /// Appends store lines (from the units), each checked against the sweep
    /// (indices in range, its Ω and F, not yet stored) and flushed to disk.
    fn append(&mut self, py: Python<'_>, lines: Vec<String>) -> PyResult<()> {
        let mut new = Vec::with_capacity(lines.len());
        for line in &lines {
            let p: IntegrityPoint = serde_json::from_str(line).map_err(|e| {
                crate::errors::InputError::new_err(format!("not a store line ({e}): {line}"))
            })?;
            let ok = self
                .omegas
                .get(p.i_omega)
                .zip(self.forcings.get(p.i_f))
                .is_some_and(|(w, f)| {
                    w.to_bits() == p.omega.to_bits() && f.to_bits() == p.f.to_bits()
                });
            if !ok {
                return Err(crate::errors::InputError::new_err(format!(
                    "the point (i_omega {}, i_f {}, Omega {}, F {}) is not one of this sweep's",
                    p.i_omega, p.i_f, p.omega, p.f
                )));
            }
            if self.done.contains(&(p.i_omega, p.i_f))
                || new
                    .iter()
                    .any(|q: &IntegrityPoint| (q.i_omega, q.i_f) == (p.i_omega, p.i_f))
            {
                return Err(crate::errors::InputError::new_err(format!(
                    "the point (i_omega {}, i_f {}) is already stored",
                    p.i_omega, p.i_f
                )));
            }
            new.push(p);
        }
        let store = &mut self.store;
        py.detach(|| new.iter().try_for_each(|p| store.append(p)))
            .map_err(roll_err)?;
        for p in new {
            self.done.insert((p.i_omega, p.i_f));
            self.points.push(p);
        }
        Ok(())
    }

    /// The finished sweep as `capsize.roll.integrity_map` (or
    /// `integrity_curve`) returns it: a dict of numpy arrays. ValueError
    /// while points are missing.
    fn result<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        if self.points.len() != self.total() {
            return Err(crate::errors::InputError::new_err(format!(
                "the sweep is not finished: {} of {} points stored",
                self.points.len(),
                self.total()
            )));
        }
        let mut pts = self.points.clone();
        pts.sort_by_key(|p| (p.i_omega, p.i_f));
        points_dict(py, &pts, &self.omegas, &self.forcings, self.map)
    }

    fn __len__(&self) -> usize {
        self.points.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "IntegrityStore({:?}, {} of {} points)",
            self.store.path().display(),
            self.points.len(),
            self.total()
        )
    }
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyIntegrityStore>()?;
    m.add_function(wrap_pyfunction!(_reference_unit, m)?)?;
    m.add_function(wrap_pyfunction!(_points_unit, m)?)?;
    Ok(())
}
