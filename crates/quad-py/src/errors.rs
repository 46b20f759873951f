//! Maps core errors and panics to Python exceptions, and runs every method through
//! [`entry`] / [`entry_mut`]: the object borrowed (or a `QuadGymBusyError` when another
//! thread has it) and the body run under [`guard`], so that no panic reaches Python. The
//! classes live in `quad_gym/_errors.py` so they can inherit from both `QuadGymError` and the
//! builtin (`ValueError`, `TypeError`, `MemoryError`, `RuntimeError`) that users expect to
//! catch.

use pyo3::exceptions::{PyMemoryError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::PyClass;
use quad_sim::SimError;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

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

/// A `MemoryError` (`QuadGymMemoryError`) with `msg`.
pub fn memory_error(py: Python<'_>, msg: impl Into<String>) -> PyErr {
    make(py, "QuadGymMemoryError", msg.into(), PyMemoryError::new_err)
}

/// Every `SimError` is an input error naming the argument and what was expected; one that
/// could not be allocated is a `MemoryError` too.
pub fn sim_error(py: Python<'_>, e: SimError) -> PyErr {
    match e {
        SimError::OutOfMemory { .. } => memory_error(py, e.to_string()),
        e => value_error(py, e.to_string()),
    }
}

/// `QuadGymBusyError` for `method` (`"VecCore.step"`), called while another thread uses the
/// object (a step releases the GIL, so another Python thread may call in meanwhile).
fn busy(py: Python<'_>, method: &str) -> PyErr {
    let (class, what) = method.split_once('.').unwrap_or((method, ""));
    let (noun, verb) = if class == "Sim" {
        ("Sim", "used")
    } else {
        ("env", "stepped")
    };
    make(
        py,
        "QuadGymBusyError",
        format!(
            "{class}.{what}: this {noun} is being {verb} by another thread; one {class} \
             serves one thread at a time: give each thread its own, or hold a lock around \
             its calls"
        ),
        PyRuntimeError::new_err,
    )
}

/// Whether a method named in [`PANIC_IN`] is to panic (tests only; one relaxed load).
static PANIC_ARMED: AtomicBool = AtomicBool::new(false);
/// The method (`"Sim.set_state"`) whose calls panic inside their guard, for the tests that
/// prove every entry point is guarded.
static PANIC_IN: Mutex<String> = Mutex::new(String::new());

/// For tests: makes every call of `method` (`"Sim.set_state"`, `"VecCore.step"`, ...) panic
/// inside its guard until called with `None`.
#[pyfunction]
#[pyo3(signature = (method))]
pub fn _panic_in(method: Option<String>) {
    let mut m = PANIC_IN.lock().unwrap_or_else(|e| e.into_inner());
    PANIC_ARMED.store(method.is_some(), Ordering::Relaxed);
    *m = method.unwrap_or_default();
}

fn fail_point(method: &str) {
    if PANIC_ARMED.load(Ordering::Relaxed)
        && *PANIC_IN.lock().unwrap_or_else(|e| e.into_inner()) == method
    {
        panic!("{method}: panic requested by _panic_in");
    }
}

/// Runs `method`'s body `f` on the object `slf` borrowed mutably, under [`guard`].
pub fn entry_mut<'py, C, T>(
    slf: &Bound<'py, C>,
    method: &'static str,
    f: impl FnOnce(&mut C) -> PyResult<T>,
) -> PyResult<T>
where
    C: PyClass<Frozen = pyo3::pyclass::boolean_struct::False>,
{
    let py = slf.py();
    let mut this = slf.try_borrow_mut().map_err(|_| busy(py, method))?;
    guard(py, || {
        fail_point(method);
        f(&mut this)
    })
}

/// Runs `method`'s body `f` on the object `slf` borrowed, under [`guard`].
pub fn entry<'py, C: PyClass, T>(
    slf: &Bound<'py, C>,
    method: &'static str,
    f: impl FnOnce(&C) -> PyResult<T>,
) -> PyResult<T> {
    let py = slf.py();
    let this = slf.try_borrow().map_err(|_| busy(py, method))?;
    guard(py, || {
        fail_point(method);
        f(&this)
    })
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
