//! `Ship.parametric_basin`: the safe basin under parametric excitation of
//! a ship in one regular wave ([`capsize::in_wave::basin`]), as
//! `capsize waves --basin` writes param_basin.json, with numpy arrays.

use crate::errors::capsize_err;
use capsize::spec::{ParamBasinSpec, WavesSpec};
use numpy::PyArray1;
use pyo3::prelude::*;

/// The keywords of `parametric_basin` (None keeps the base request's value).
#[derive(Default)]
pub struct BasinKw {
    pub height: Option<f64>,
    pub speed: Option<f64>,
    pub crest_phase: Option<f64>,
    pub roll: Option<[f64; 2]>,
    pub roll_rate: Option<[f64; 2]>,
    pub nx: Option<usize>,
    pub nv: Option<usize>,
    pub cycles: Option<usize>,
    pub steps: Option<usize>,
}

impl BasinKw {
    /// `base` with the keywords given put over it.
    fn over(self, base: Option<ParamBasinSpec>) -> PyResult<ParamBasinSpec> {
        let mut s = base.unwrap_or_default();
        s.height_m = self.height.or(s.height_m);
        s.speed_kn = self.speed.unwrap_or(s.speed_kn);
        s.crest_phase_deg = self.crest_phase.unwrap_or(s.crest_phase_deg);
        s.roll_deg = self.roll.or(s.roll_deg);
        s.roll_rate_deg_s = self.roll_rate.or(s.roll_rate_deg_s);
        s.nx = self.nx.unwrap_or(s.nx);
        s.nv = self.nv.unwrap_or(s.nv);
        if let Some(c) = self.cycles {
            s.cycles = u32::try_from(c).map_err(|_| {
                crate::errors::InputError::new_err(format!(
                    "encounter cycles: must be in 1..=100000, got {c}"
                ))
            })?;
        }
        s.steps_per_cycle = self.steps.unwrap_or(s.steps_per_cycle);
        Ok(s)
    }
}

/// The basin of `ship` with the waves request `waves` and the keywords
/// `kw` over its `[waves.basin]`: the dict of param_basin.json, with numpy
/// arrays `classes`, `capsize_cycle`, `upright` (nv × nx, row 0 the lowest
/// roll rate), `roll_deg` and `roll_rate_deg_s` (the cell centres).
pub fn parametric_basin<'py>(
    py: Python<'py>,
    ship: &capsize::Ship,
    waves: WavesSpec,
    kw: BasinKw,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = kw.over(waves.basin.clone())?;
    let r = py
        .detach(|| {
            capsize::in_wave::basin::parametric_basin(
                ship,
                &waves,
                &spec,
                capsize::roll::basin::Monitor::none(),
            )
        })
        .map_err(capsize_err)?;
    let d = crate::convert::to_py(py, &r)?;
    let shape = (r.roll_rate_deg_s.len(), r.roll_deg.len());
    let b = &r.basin;
    d.set_item(
        "classes",
        PyArray1::from_slice(py, &b.basin.classes).call_method1("reshape", (shape,))?,
    )?;
    d.set_item(
        "capsize_cycle",
        PyArray1::from_slice(py, &b.basin.capsize_cycle).call_method1("reshape", (shape,))?,
    )?;
    d.set_item(
        "upright",
        PyArray1::from_slice(py, &b.upright).call_method1("reshape", (shape,))?,
    )?;
    d.set_item("roll_deg", PyArray1::from_slice(py, &r.roll_deg))?;
    d.set_item(
        "roll_rate_deg_s",
        PyArray1::from_slice(py, &r.roll_rate_deg_s),
    )?;
    Ok(d)
}
