//! Conversions between Rust results and Python objects, in one place:
//! any `Serialize` value becomes plain Python dicts, lists and floats (via
//! serde_json's value tree), with `None` for missing values; and the
//! pickling of every class, through its serde state.
//!
//! Pickling: a class's `__reduce__` returns `(cls._from_state, (state,))`
//! with `state` its value as JSON bytes ([`reduce`]), and `_from_state`
//! rebuilds it ([`from_state`]). serde_json writes the shortest decimal that
//! reads back to the same f64 and reads with `float_roundtrip`, so an
//! unpickled object holds the same bits. (JSON has no NaN or infinity: a
//! state holding one fails to pickle with a ValueError, never silently.)

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyTuple};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::Value;

/// `(cls._from_state, (state,))` for `__reduce__`: `slf`'s class rebuilds
/// it from `state`, the JSON of `value`.
pub fn reduce<'py, T: Serialize>(
    slf: &Bound<'py, PyAny>,
    value: &T,
) -> PyResult<Bound<'py, PyTuple>> {
    let py = slf.py();
    let json = serde_json::to_vec(value)
        .map_err(|e| crate::errors::InputError::new_err(format!("cannot pickle: {e}")))?;
    let rebuild = slf.get_type().getattr("_from_state")?;
    let args = PyTuple::new(py, [PyBytes::new(py, &json)])?;
    PyTuple::new(py, [rebuild, args.into_any()])
}

/// The value pickled by [`reduce`], read back from its state.
pub fn from_state<T: DeserializeOwned>(state: &[u8]) -> PyResult<T> {
    serde_json::from_slice(state)
        .map_err(|e| crate::errors::InputError::new_err(format!("cannot unpickle: {e}")))
}

/// Converts a serialisable value to a Python object.
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value)
        .map_err(|e| crate::errors::ComputationError::new_err(e.to_string()))?;
    value_to_py(py, &v)
}

fn value_to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match n.as_i64() {
            Some(i) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(value_to_py(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, value_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}
