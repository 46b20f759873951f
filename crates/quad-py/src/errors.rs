//! Maps core errors and panics to Python exceptions. The classes live in
//! `quad_gym/_errors.py` so they can inherit from both `QuadGymError` and the builtin
//! (`ValueError`, `TypeError`, `RuntimeError`) that users expect to catch.

use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use quad_sim::SimError;
use std::panic::{catch_unwind, AssertUnwindSafe};

fn make(py: Python<'_>, class: &str, msg: String, fallback: fn(String) -> PyErr) -> PyErr {
    let built = py
        .import("quad_gym._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|cls| cls.call1((msg.clone(),)));
    match built {
        Ok(obj) => PyErr::from_value(obj),
        Err(_) => fallback(msg),
    }
}

/// A `ValueError` (`QuadGymInputError`) with `msg`.
pub fn value_error(py: Python<'_>, msg: impl Into<String>) -> PyErr {
    make(py, "QuadGymInputError", msg.into(), PyValueError::new_err)
}

/// A `TypeError` (`QuadGymTypeError`) with `msg`.
pub fn type_error(py: Python<'_>, msg: impl Into<String>) -> PyErr {
    make(py, "QuadGymTypeError", msg.into(), PyTypeError::new_err)
}

/// Every `SimError` is an input error: it names the argument and what was expected.
pub fn sim_error(py: Python<'_>, e: SimError) -> PyErr {
    value_error(py, e.to_string())
}

/// Runs `f`, turning a Rust panic into `QuadGymInternalError` (a `RuntimeError`), so a bug
/// never aborts the interpreter or surfaces as a `BaseException`.
pub fn guard<T>(py: Python<'_>, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(make(
                py,
                "QuadGymInternalError",
                format!("internal error in the simulator (please report it): {msg}"),
                PyRuntimeError::new_err,
            ))
        }
    }
}

/// Extension for `Result<T, SimError>`.
pub trait IntoPy<T> {
    /// Maps the error to a Python `ValueError`.
    fn py_err(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> IntoPy<T> for Result<T, SimError> {
    fn py_err(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| sim_error(py, e))
    }
}
