//! `capsize.GzCurve` and `capsize.FreeTrimCurve`: curves as numpy arrays.

use super::*;
use crate::convert::to_py;
use capsize_hydro::{FreeTrimCurve, GzCurve};
use numpy::PyArray1;
use pyo3::types::{PyTuple, PyType};

/// A GZ curve: numpy arrays of its points and a summary dict. Picklable.
#[pyclass(name = "GzCurve", module = "capsize", frozen)]
pub struct PyGzCurve {
    pub(super) inner: GzCurve,
}

impl PyGzCurve {
    fn column<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&capsize_hydro::GzPoint) -> f64,
    ) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.points.iter().map(f).collect())
    }
}

#[pymethods]
impl PyGzCurve {
    /// Heel φ (deg).
    #[getter]
    fn heel_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.heel_deg)
    }
    /// Righting arm GZ (m).
    #[getter]
    fn gz_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.gz_m)
    }
    /// Trim (deg).
    #[getter]
    fn trim_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.trim_deg)
    }
    /// Dynamic arm l_d (m·rad).
    #[getter]
    fn ld_mrad<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.ld_mrad)
    }
    /// l_e, the distance of B from the plane of rotation (m).
    #[getter]
    fn le_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.le_m)
    }
    /// BZ = −(B − G)·n (m).
    #[getter]
    fn bz_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.bz_m)
    }
    /// Whether each point is longitudinally balanced.
    #[getter]
    fn balanced<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_vec(py, self.inner.points.iter().map(|p| p.balanced).collect())
    }
    /// The summary: GZ_max, its angle, the vanishing angle, areas, GM0.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.summary)
    }
    fn __len__(&self) -> usize {
        self.inner.points.len()
    }
    /// Rebuilds a pickled curve (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        Ok(Self {
            inner: crate::convert::from_state(state)?,
        })
    }
    /// Pickles the curve through its serde state, bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        crate::convert::reduce(slf.as_any(), &slf.get().inner)
    }
    fn __repr__(&self) -> String {
        format!(
            "GzCurve(points={}, gz_max_m={:.4})",
            self.inner.points.len(),
            self.inner.summary.gz_max_m
        )
    }
}

/// A free-trim GZ curve: numpy arrays (NaN where unbalanced) and a summary.
/// Picklable.
#[pyclass(name = "FreeTrimCurve", module = "capsize", frozen)]
pub struct PyFreeTrimCurve {
    pub(super) inner: FreeTrimCurve,
}

impl PyFreeTrimCurve {
    fn column<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&capsize_hydro::FreeTrimPoint) -> Option<f64>,
    ) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(
            py,
            self.inner
                .points
                .iter()
                .map(|p| f(p).unwrap_or(f64::NAN))
                .collect(),
        )
    }
}

#[pymethods]
impl PyFreeTrimCurve {
    /// Heel η (deg), the angle of rotation about the reference axis.
    #[getter]
    fn heel_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| Some(p.heel_deg))
    }
    /// GZ (m); NaN where unbalanced.
    #[getter]
    fn gz_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.gz_m)
    }
    /// Trim or twist τ of the reference axis (deg).
    #[getter]
    fn trim_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.trim_deg)
    }
    /// l_e = e·(B − G) (m).
    #[getter]
    fn le_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| Some(p.le_m))
    }
    /// Dynamic arm l_d (m·rad).
    #[getter]
    fn ld_mrad<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.ld_mrad)
    }
    /// BZ (m).
    #[getter]
    fn bz_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.bz_m)
    }
    /// H_L, the longitudinal metacentric height for the axis (m).
    #[getter]
    fn hl_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.hl_m)
    }
    /// χ, the angle of the axis of floatation to e (deg).
    #[getter]
    fn chi_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |p| p.chi_deg)
    }
    /// Whether each point balances.
    #[getter]
    fn balanced<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_vec(py, self.inner.points.iter().map(|p| p.balanced).collect())
    }
    /// The heel intervals (deg) with no balance.
    #[getter]
    fn unbalanced_intervals_deg(&self) -> Vec<[f64; 2]> {
        self.inner.unbalanced_intervals_deg.clone()
    }
    /// The summary over the balanced run through zero heel.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.summary)
    }
    fn __len__(&self) -> usize {
        self.inner.points.len()
    }
    /// Rebuilds a pickled curve (the state of `__reduce__`).
    #[classmethod]
    fn _from_state(_cls: &Bound<'_, PyType>, state: &[u8]) -> PyResult<Self> {
        Ok(Self {
            inner: crate::convert::from_state(state)?,
        })
    }
    /// Pickles the curve through its serde state, bit for bit.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        crate::convert::reduce(slf.as_any(), &slf.get().inner)
    }
}
