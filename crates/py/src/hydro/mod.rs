//! Python bindings: hulls, hydrostatics, equilibrium, GZ and KN curves.

use crate::convert::to_py;
use crate::errors::{capsize_err, hydro_err};
use capsize::spec::HullSpec;
use capsize_hydro::mesh::RawMesh;
use capsize_hydro::{Axis, Hull, Loading, RHO_SEA};
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;

mod curves;
mod hull_methods;

pub use curves::{PyFreeTrimCurve, PyGzCurve};

/// A hull: a closed, consistently oriented triangle mesh in ship axes (m):
/// x forward, y to port, z up. Build it from a file, a spec, arrays or a
/// built-in shape. Picklable (as its mesh and compartments).
#[pyclass(name = "Hull", module = "capsize", frozen)]
pub struct PyHull {
    inner: Hull,
}

impl PyHull {
    /// The wrapped hull.
    pub fn hull(&self) -> &Hull {
        &self.inner
    }

    /// [`capsize::Ship::restoring`] from Python's loading arguments, without
    /// the GIL: the one bridge from a hull to the roll equation's R(x).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn ship_restoring(
        &self,
        py: Python<'_>,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        axis: &str,
        rho: f64,
    ) -> PyResult<capsize::ShipRestoring> {
        let ship = self.ship(kg, volume, displacement, lcg, rho)?;
        let axis: Axis = axis.parse().map_err(hydro_err)?;
        py.detach(|| ship.restoring(axis)).map_err(capsize_err)
    }

    /// The ship of this hull at a loading (no roll particulars).
    pub(crate) fn ship(
        &self,
        kg: f64,
        volume: Option<f64>,
        displacement: Option<f64>,
        lcg: f64,
        rho: f64,
    ) -> PyResult<capsize::Ship> {
        let loading = ship_loading(volume, displacement, kg, lcg, 0.0);
        capsize::Ship::new(self.inner.clone(), "python", rho, loading).map_err(capsize_err)
    }
}

/// The [`HullSpec`] of Python's mesh keywords (its defaults are the spec's).
fn hull_spec(
    source: String,
    scale: f64,
    units: &str,
    close_deck: bool,
    mirror: bool,
    weld_tol: Option<f64>,
) -> HullSpec {
    HullSpec {
        source,
        units: units.to_string(),
        scale,
        close_deck,
        mirror,
        weld_tol,
        ..HullSpec::default()
    }
}

/// An N×3 array of numbers from any numpy array of integer or floating
/// dtype, or a nested sequence, as rows of f64.
fn n_by_3(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[f64; 3]>> {
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (obj,))?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    if !matches!(kind.as_str(), "i" | "u" | "f") {
        return Err(crate::errors::InputError::new_err(format!(
            "{name} must be numbers (an integer or floating array), got dtype {}",
            arr.getattr("dtype")?.str()?
        )));
    }
    if shape.len() != 2 || shape[1] != 3 {
        return Err(crate::errors::InputError::new_err(format!(
            "{name} must be an N×3 array, got shape {shape:?}"
        )));
    }
    let f = arr.call_method1("astype", ("float64",))?;
    let a: PyReadonlyArray2<'_, f64> = f.extract()?;
    Ok(a.as_array()
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2]])
        .collect())
}

/// The pickled state of a hull: its checked mesh and the lost-buoyancy
/// compartments with their permeabilities; the hull is rebuilt from them.
#[derive(serde::Serialize, serde::Deserialize)]
pub(crate) struct HullState {
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
    lost: Vec<(HullState, f64)>,
}

impl HullState {
    pub(crate) fn of(h: &Hull) -> Self {
        Self {
            vertices: h.mesh().vertices.clone(),
            triangles: h.mesh().triangles.clone(),
            lost: h
                .lost_compartments()
                .iter()
                .map(|(c, mu)| (Self::of(c), *mu))
                .collect(),
        }
    }

    pub(crate) fn build(self) -> capsize_hydro::Result<Hull> {
        let hull = Hull::from_mesh(RawMesh {
            vertices: self.vertices,
            triangles: self.triangles,
        })?;
        if self.lost.is_empty() {
            return Ok(hull);
        }
        let lost = self
            .lost
            .into_iter()
            .map(|(c, mu)| Ok((c.build()?, mu)))
            .collect::<capsize_hydro::Result<Vec<_>>>()?;
        hull.with_lost_buoyancy(lost)
    }
}

fn wrap(raw: capsize_hydro::Result<RawMesh>) -> PyResult<PyHull> {
    let hull = raw.and_then(Hull::from_mesh).map_err(hydro_err)?;
    Ok(PyHull { inner: hull })
}

fn loading(
    volume: Option<f64>,
    displacement: Option<f64>,
    rho: f64,
    kg: f64,
    lcg: f64,
    tcg: f64,
) -> PyResult<Loading> {
    ship_loading(volume, displacement, kg, lcg, tcg)
        .loading(rho)
        .map_err(capsize_err)
}

/// The loading condition of Python's keyword arguments.
fn ship_loading(
    volume: Option<f64>,
    displacement: Option<f64>,
    kg: f64,
    lcg: f64,
    tcg: f64,
) -> capsize::ShipLoading {
    capsize::ShipLoading {
        mass_t: displacement,
        volume_m3: volume,
        kg_m: kg,
        lcg_m: lcg,
        tcg_m: tcg,
    }
}

/// The IMO 2008 IS Code general criteria on a GZ curve (heels in deg from 0,
/// GZ in m, GM0 in m, downflooding angle in deg): a list of dicts.
#[pyfunction]
#[pyo3(signature = (heels, gz, gm0, flooding_angle=None))]
fn imo_criteria<'py>(
    py: Python<'py>,
    heels: Vec<f64>,
    gz: Vec<f64>,
    gm0: f64,
    flooding_angle: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let c = capsize_hydro::criteria::imo_general(&heels, &gz, gm0, flooding_angle)
        .map_err(hydro_err)?;
    to_py(py, &c)
}

/// Adds this area's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyHull>()?;
    m.add_class::<PyFreeTrimCurve>()?;
    m.add_function(wrap_pyfunction!(imo_criteria, m)?)?;
    m.add_class::<PyGzCurve>()?;
    m.add("RHO_SEA", RHO_SEA)?;
    Ok(())
}
