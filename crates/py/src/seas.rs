//! Python bindings of `capsize seas` ([`capsize::spec::seas::SeasSpec`]):
//! what `Ship.seas(...)` and `roll.seas(model, ...)` run on (a
//! [`Subject`]), the request from keywords, and the answer as Python
//! objects. The units `capsize.distributed.seas` runs on Dask are in
//! `seas_units`.
//!
//! The keywords are the fields of `SeasSpec` (`hs_m`, `tz_s`, `tp_s`,
//! `spectrum`, `gamma`, `scatter`, `exposure_h`, `seed`, `realisations`,
//! `components`, `steps_per_period`, `transient_periods`, `record_periods`,
//! `angle_deg`, `split_fraction`, `methods`, `wave_slope_coefficient`,
//! `omega0_rad_s`, `phi_v_deg`, `forcing_band`, `wind`, `gusts`,
//! `gust_kappa`, `synthesis`, `split_metric`, `split_tail`), spelled as in the ship
//! file's `[seas]` table: each given one replaces the base's (the ship
//! file's `[seas]`, else `SeasSpec::default()`); a number stands for a list
//! of one, a numpy array for its list. An unknown keyword is an
//! `InputError` naming it, as in the ship file.

use crate::convert::to_py;
use crate::errors::{InputError, capsize_err};
use crate::seas_defaults::SeasDefaults;
use capsize::Ship;
use capsize::hydro::Axis;
use capsize::seas::CellAnswer;
use capsize::spec::seas::{SeasAnswer, SeasPlan, SeasSpec, SeasTarget};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The keywords that take a list (a single number is a list of one).
const LISTS: [&str; 3] = ["hs_m", "tz_s", "tp_s"];

/// `base` with the keywords of `request` (None: keep the base's) set.
pub(crate) fn spec_of(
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
pub(crate) enum Subject {
    Ship {
        ship: Box<Ship>,
        axis: Axis,
        r: f64,
        defaults: Box<SeasDefaults>,
    },
    Model(capsize::roll::Model),
}

impl Subject {
    pub(crate) fn base_spec(&self) -> Option<&SeasSpec> {
        match self {
            Self::Ship { defaults, .. } => defaults.spec.as_ref(),
            Self::Model(_) => None,
        }
    }

    pub(crate) fn plan(&self, spec: &SeasSpec) -> capsize::Result<SeasPlan> {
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

/// `Ship.seas` and `roll.seas`: the request run on `subject`, in the store
/// at `store` when given (resumed from it).
pub(crate) fn run<'py>(
    py: Python<'py>,
    subject: Subject,
    store: Option<PathBuf>,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = spec_of(py, subject.base_spec(), request)?;
    let a = py
        .detach(|| {
            let plan = subject.plan(&spec)?;
            plan.run(store.as_deref(), None, None)
        })
        .map_err(capsize_err)?;
    answer_to_py(py, &a)
}
