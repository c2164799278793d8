//! Python bindings: safe basins and integrity sweeps (`capsize.roll.basin`,
//! `integrity_curve`, `integrity_map`). The work runs with the GIL released;
//! grids come back as numpy arrays of shape (nv, nx), row 0 at the lowest ẋ.

use crate::errors::capsize_err;
use crate::roll::PyModel;
use capsize::spec::basin::{
    BasinSpec, IntegrityMapSpec, IntegritySpec, NumberList, SweepPlan, measured,
};
use capsize_roll::basin::{Basin, Monitor};
use capsize_roll::integrity::{IntegrityPoint, Reference};
use numpy::prelude::*;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

/// A computed safe basin with its integrity measures. Picklable.
#[pyclass(name = "Basin", module = "capsize.roll", frozen)]
pub struct PyBasin {
    basin: Basin,
    point: IntegrityPoint,
    reference: Option<Reference>,
}

/// The pickled state of a [`PyBasin`]: the measures are recomputed from it.
#[derive(serde::Serialize, serde::Deserialize)]
struct BasinState {
    basin: Basin,
    reference: Option<Reference>,
    omega: f64,
    f: f64,
}

impl PyBasin {
    /// `basin` of the model at (Ω, F), measured against `reference` if any.
    fn measured(basin: Basin, reference: Option<Reference>, omega: f64, f: f64) -> Self {
        let point = measured(&basin, reference.as_ref(), omega, f);
        Self {
            basin,
            point,
            reference,
        }
    }
}

#[pymethods]
impl PyBasin {
    /// Class per cell, uint8 array (nv, nx): 0 safe, 1 capsized to x > 0,
    /// 2 capsized to x < 0.
    #[getter]
    fn classes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u8>>> {
        let w = self.basin.window;
        PyArray1::from_vec(py, self.basin.classes.clone()).reshape([w.nv, w.nx])
    }

    /// The forcing cycle (1-based) of capsize per cell, 0 when safe; uint32
    /// array (nv, nx).
    #[getter]
    fn capsize_cycle<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u32>>> {
        let w = self.basin.window;
        PyArray1::from_vec(py, self.basin.capsize_cycle.clone()).reshape([w.nv, w.nx])
    }

    /// Per cell, uint8 (nv, nx): 1 if safe and settled within 0.02 of the
    /// main attractor's Poincaré orbit after the N cycles, else 0.
    #[getter]
    fn on_main_attractor<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u8>>> {
        let w = self.basin.window;
        PyArray1::from_vec(py, self.basin.on_main_attractor.clone()).reshape([w.nv, w.nx])
    }

    /// The cell centres along x (length nx).
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let w = self.basin.window;
        PyArray1::from_vec(py, (0..w.nx).map(|i| w.centre(i, 0)[0]).collect())
    }

    /// The cell centres along ẋ (length nv).
    #[getter]
    fn xdot<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let w = self.basin.window;
        PyArray1::from_vec(py, (0..w.nv).map(|j| w.centre(0, j)[1]).collect())
    }

    /// The safe fraction of the window.
    #[getter]
    fn safe_fraction(&self) -> f64 {
        self.point.safe_fraction
    }

    /// GIM = safe area / unforced safe area (None when `reference=False`).
    #[getter]
    fn gim(&self) -> Option<f64> {
        self.reference.map(|_| self.point.gim)
    }

    /// LIM: the radius of the largest capsize-free disk about the main
    /// attractor's Poincaré point (0 without an attractor).
    #[getter]
    fn lim(&self) -> f64 {
        self.point.lim
    }

    /// LIM over the unforced LIM (None when `reference=False`).
    #[getter]
    fn lim_normalized(&self) -> Option<f64> {
        self.reference.map(|_| self.point.lim_normalized)
    }

    /// The main attractor's Poincaré point (x, ẋ), or None if it capsizes.
    #[getter]
    fn attractor(&self) -> Option<(f64, f64)> {
        self.basin.attractor.map(|p| (p[0], p[1]))
    }

    /// The capsize bounds (x_cap−, x_cap+).
    #[getter]
    fn bounds(&self) -> (f64, f64) {
        self.basin.bounds
    }

    /// The forcing cycles integrated.
    #[getter]
    fn cycles(&self) -> u32 {
        self.basin.cycles
    }

    /// Rebuilds a pickled basin (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        let st: BasinState = crate::convert::from_state(state)?;
        let n = st.basin.window.len();
        if [
            st.basin.classes.len(),
            st.basin.capsize_cycle.len(),
            st.basin.on_main_attractor.len(),
        ]
        .iter()
        .any(|&k| k != n)
        {
            return Err(crate::errors::InputError::new_err(
                "cannot unpickle: the basin's arrays do not match its grid",
            ));
        }
        Ok(Self::measured(st.basin, st.reference, st.omega, st.f))
    }

    /// Pickles the basin (grid, classes, attractor, reference) bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let b = slf.get();
        let st = BasinState {
            basin: b.basin.clone(),
            reference: b.reference,
            omega: b.point.omega,
            f: b.point.f,
        };
        crate::convert::reduce(slf.as_any(), &st)
    }

    fn __repr__(&self) -> String {
        let w = self.basin.window;
        format!(
            "Basin({}x{}, cycles={}, safe_fraction={:.4}, gim={}, lim={:.4})",
            w.nx,
            w.nv,
            self.basin.cycles,
            self.point.safe_fraction,
            self.gim().map_or("None".into(), |g| format!("{g:.4}")),
            self.point.lim
        )
    }
}

/// The [`BasinSpec`] of Python's grid keywords.
#[allow(clippy::too_many_arguments)]
pub(crate) fn grid_spec(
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
    reference: bool,
) -> BasinSpec {
    BasinSpec {
        x_range: x_range.into(),
        v_range: v_range.into(),
        nx,
        nv,
        cycles,
        steps_per_cycle,
        psi0_deg,
        rtol,
        atol,
        x_cap: x_cap.map(Into::into),
        attractor_cycles,
        reference,
    }
}

/// The safe basin of `model` on an nx × nv grid of initial conditions
/// (cell centres) over `x_range` × `v_range`, started at the forcing phase
/// ψ0 (`psi0_deg`, default the model's), integrated for `cycles` forcing
/// cycles with `steps_per_cycle` fixed RK4 steps (or adaptively with `rtol`).
/// With `reference=True` the unforced basin is also computed, for GIM. The
/// defaults are `capsize::spec::BasinSpec`'s.
#[pyfunction]
#[pyo3(signature = (model, x_range=BasinSpec::default().x_range.into(), v_range=BasinSpec::default().v_range.into(),
    nx=BasinSpec::default().nx, nv=BasinSpec::default().nv, cycles=BasinSpec::default().cycles,
    steps_per_cycle=BasinSpec::default().steps_per_cycle, psi0_deg=None, rtol=None,
    atol=BasinSpec::default().atol, x_cap=None, attractor_cycles=BasinSpec::default().attractor_cycles,
    reference=BasinSpec::default().reference))]
#[allow(clippy::too_many_arguments)]
fn basin(
    py: Python<'_>,
    model: &PyModel,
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
    reference: bool,
) -> PyResult<PyBasin> {
    let spec = grid_spec(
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
        reference,
    );
    let m = model.model();
    let r = py
        .detach(|| spec.run(m, Monitor::none()))
        .map_err(capsize_err)?;
    Ok(PyBasin {
        basin: r.basin,
        point: r.point,
        reference: r.reference,
    })
}

fn sweep_dict<'py>(py: Python<'py>, plan: &SweepPlan) -> PyResult<Bound<'py, PyDict>> {
    let pts = py
        .detach(|| plan.points(Monitor::none()))
        .map_err(capsize_err)?;
    points_dict(py, &pts, &plan.omegas, &plan.forcings, plan.map)
}

/// The dict of numpy arrays of a finished sweep, `pts` in (i_omega, i_f)
/// order: `omega`, `f` and `gim`, `lim`, `lim_normalized`, `safe_fraction`
/// of shape (len(f), len(omega)) for a map, (len(f),) for a curve.
pub(crate) fn points_dict<'py>(
    py: Python<'py>,
    pts: &[IntegrityPoint],
    omegas: &[f64],
    forcings: &[f64],
    map: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let col = |f: fn(&IntegrityPoint) -> f64| pts.iter().map(f).collect::<Vec<f64>>();
    let shaped = |v: Vec<f64>| -> PyResult<Bound<'py, PyAny>> {
        let a = PyArray1::from_vec(py, v);
        if map {
            Ok(a.reshape([omegas.len(), forcings.len()])?
                .transpose()?
                .into_any())
        } else {
            Ok(a.into_any())
        }
    };
    d.set_item("omega", PyArray1::from_vec(py, omegas.to_vec()))?;
    d.set_item("f", PyArray1::from_vec(py, forcings.to_vec()))?;
    d.set_item("gim", shaped(col(|p| p.gim))?)?;
    d.set_item("lim", shaped(col(|p| p.lim))?)?;
    d.set_item("lim_normalized", shaped(col(|p| p.lim_normalized))?)?;
    d.set_item("safe_fraction", shaped(col(|p| p.safe_fraction))?)?;
    Ok(d)
}

/// The integrity curve against F at the model's Ω: a dict of numpy arrays
/// `f`, `gim`, `lim`, `lim_normalized`, `safe_fraction` (one value per F).
/// The defaults are `capsize::spec::IntegritySpec`'s.
#[pyfunction]
#[pyo3(signature = (model, forcings, x_range=IntegritySpec::default().grid.x_range.into(),
    v_range=IntegritySpec::default().grid.v_range.into(), nx=IntegritySpec::default().grid.nx,
    nv=IntegritySpec::default().grid.nv, cycles=IntegritySpec::default().grid.cycles,
    steps_per_cycle=IntegritySpec::default().grid.steps_per_cycle, psi0_deg=None, rtol=None,
    atol=IntegritySpec::default().grid.atol, x_cap=None,
    attractor_cycles=IntegritySpec::default().grid.attractor_cycles))]
#[allow(clippy::too_many_arguments)]
fn integrity_curve<'py>(
    py: Python<'py>,
    model: &PyModel,
    forcings: Vec<f64>,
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
) -> PyResult<Bound<'py, PyDict>> {
    let spec = IntegritySpec {
        grid: grid_spec(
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
        ),
        forcings: NumberList::Values(forcings),
    };
    sweep_dict(py, &spec.plan(model.model()).map_err(capsize_err)?)
}

/// The integrity map over (Ω, F): a dict with `omega`, `f` and arrays
/// `gim`, `lim`, `lim_normalized`, `safe_fraction` of shape (len(f),
/// len(omega)). The defaults are `capsize::spec::IntegrityMapSpec`'s (a
/// coarser grid than a basin's).
#[pyfunction]
#[pyo3(signature = (model, omegas, forcings, x_range=IntegrityMapSpec::default().grid.x_range.into(),
    v_range=IntegrityMapSpec::default().grid.v_range.into(), nx=IntegrityMapSpec::default().grid.nx,
    nv=IntegrityMapSpec::default().grid.nv, cycles=IntegrityMapSpec::default().grid.cycles,
    steps_per_cycle=IntegrityMapSpec::default().grid.steps_per_cycle, psi0_deg=None, rtol=None,
    atol=IntegrityMapSpec::default().grid.atol, x_cap=None,
    attractor_cycles=IntegrityMapSpec::default().grid.attractor_cycles))]
#[allow(clippy::too_many_arguments)]
fn integrity_map<'py>(
    py: Python<'py>,
    model: &PyModel,
    omegas: Vec<f64>,
    forcings: Vec<f64>,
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
) -> PyResult<Bound<'py, PyDict>> {
    let spec = IntegrityMapSpec {
        grid: grid_spec(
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
        ),
        omegas: NumberList::Values(omegas),
        forcings: NumberList::Values(forcings),
    };
    sweep_dict(py, &spec.plan(model.model()).map_err(capsize_err)?)
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyBasin>()?;
    m.add_function(wrap_pyfunction!(basin, m)?)?;
    m.add_function(wrap_pyfunction!(integrity_curve, m)?)?;
    m.add_function(wrap_pyfunction!(integrity_map, m)?)?;
    Ok(())
}
