//! `quad_gym._native`: pyo3 bindings of the `quad-sim` crate. Each method checks and copies
//! its inputs while holding the GIL, releases it around one core call, and returns fresh
//! arrays; Rust panics are caught and raised as `QuadGymInternalError`.

use pyo3::prelude::*;
use pyo3::types::PyTuple;

mod collect;
mod convert;
mod env;
mod errors;
mod interface;
mod learn;
mod params;
mod sim;

/// Native core of quad_gym.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<params::PyQuadParams>()?;
    m.add_class::<sim::PySim>()?;
    m.add_class::<env::PyVecCore>()?;
    m.add_class::<learn::PyPpoLearner>()?;
    m.add_class::<collect::PyCollector>()?;
    m.add_class::<interface::PyInterface>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("LANES", quad_sim::lanes::LANES)?;
    // The model's conventions, defined in the core, so that Python reads rather than repeats them.
    let py = m.py();
    m.add(
        "MOTOR_SPINS",
        PyTuple::new(py, quad_sim::params::THRUST_SIGN)?,
    )?;
    m.add("PARAM_KEYS", PyTuple::new(py, quad_sim::QuadParams::KEYS)?)?;
    m.add(
        "REQUIRED_PARAM_KEYS",
        PyTuple::new(py, params::required_keys())?,
    )?;
    m.add(
        "OPTIONAL_PARAM_KEYS",
        PyTuple::new(py, quad_sim::QuadParams::OPTIONAL_KEYS)?,
    )?;
    m.add(
        "ACTION_KEYS",
        PyTuple::new(py, quad_sim::env::ActionOptions::KEYS)?,
    )?;
    m.add("OBS_LAYOUT", env::default_layouts(py)?)?;
    m.add_function(wrap_pyfunction!(env::check_seed, m)?)?;
    m.add_function(wrap_pyfunction!(env::check_mask, m)?)?;
    m.add_function(wrap_pyfunction!(errors::_panic_in, m)?)?;
    Ok(())
}
