//! The arguments of `VecCore`'s methods that need more than a conversion: reset seeds,
//! masks and start states, and the external forces and torques of `set_external_force` and
//! `set_external_torque`; each error
//! names the argument and what it expects. Seeds and masks are also checked for the Python
//! envs through `check_seed` and `check_mask`, so every env raises the same messages.

use crate::convert::{floats, rows, shape_str, type_name};
use crate::errors::{type_error, value_error, IntoPy};
use numpy::{PyArrayDescrMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::PyAttributeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt};
use quad_sim::env::VecEnvCore;
use quad_sim::Quantity;

/// ``check_seed(seed, num_envs=1)``: a reset seed as a plain int (None stays None), as every
/// env's ``reset`` checks it: instance i gets ``seed + i``, which must stay below 2^64.
/// Raises TypeError for anything but an int or None (bools included), ValueError for a
/// negative seed or one too large for ``num_envs`` instances.
#[pyfunction]
#[pyo3(signature = (seed, num_envs = None), text_signature = "(seed, num_envs=1)")]
pub fn check_seed(
    py: Python<'_>,
    seed: &Bound<'_, PyAny>,
    num_envs: Option<&Bound<'_, PyAny>>,
) -> PyResult<Option<u64>> {
    let n = match num_envs {
        None => 1,
        Some(v) => crate::convert::integer_in(py, "num_envs", v, 1, i64::MAX)? as usize,
    };
    parse_seed(py, Some(seed), n)
}

pub(super) fn parse_seed(
    py: Python<'_>,
    seed: Option<&Bound<'_, PyAny>>,
    n: usize,
) -> PyResult<Option<u64>> {
    let Some(s) = seed.filter(|s| !s.is_none()) else {
        return Ok(None);
    };
    let bad_type = || {
        type_error(
            py,
            format!(
                "seed: expected a non-negative int or None (instance i gets seed + i), got {}",
                type_name(s)
            ),
        )
    };
    let numpy_bool = py.import("numpy")?.getattr("bool_")?;
    if s.is_instance_of::<PyBool>()
        || s.is_instance_of::<PyFloat>()
        || s.is_instance(&numpy_bool)?
    {
        return Err(bad_type());
    }
    if let Ok(v) = s.extract::<u64>() {
        VecEnvCore::check_seed(v, n).py_err(py)?;
        return Ok(Some(v));
    }
    match s.extract::<i64>() {
        Ok(v) => Err(value_error(
            py,
            format!("seed: expected a non-negative int, got {v}"),
        )),
        Err(_) if s.is_instance_of::<PyInt>() => Err(value_error(
            py,
            format!("seed: expected an int in 0..2^64, got {s}"),
        )),
        Err(_) => Err(bad_type()),
    }
}

/// ``check_mask(mask, num_envs, name="mask")``: a reset mask as every env's ``reset`` checks
/// it, returned as given: a numpy bool array of shape (num_envs,) with at least one True.
/// Raises TypeError for anything but a numpy bool array, ValueError for another shape or an
/// all-False mask; ``name`` is the argument the messages name.
#[pyfunction]
#[pyo3(signature = (mask, num_envs, name = "mask"))]
pub fn check_mask<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    num_envs: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let n = crate::convert::integer_in(py, "num_envs", num_envs, 1, i64::MAX)? as usize;
    mask_array(py, mask, n, name)?;
    Ok(mask.clone())
}

/// `m` as a numpy bool array of shape `(n,)` with at least one True, else the error naming
/// `arg`.
fn mask_array<'py>(
    py: Python<'py>,
    m: &Bound<'py, PyAny>,
    n: usize,
    arg: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let arr = match m.cast::<PyUntypedArray>() {
        Ok(a) if a.dtype().kind() == b'b' => a.clone(),
        _ => {
            // The dtype where there is one, so a wrong array names what it holds.
            let got = match m.getattr("dtype") {
                Ok(d) => d.str()?.to_string(),
                Err(e) if e.is_instance_of::<PyAttributeError>(py) => type_name(m),
                Err(e) => return Err(e),
            };
            return Err(type_error(
                py,
                format!(
                    "{arg}: expected a numpy bool array of shape (num_envs,) = ({n},), got {got}"
                ),
            ));
        }
    };
    if arr.shape() != [n] {
        return Err(value_error(
            py,
            format!(
                "{arg}: expected shape (num_envs,) = ({n},), got {}",
                shape_str(arr.shape())
            ),
        ));
    }
    if !arr.call_method0("any")?.is_truthy()? {
        return Err(value_error(
            py,
            format!("{arg}: expected at least one True value, got all False"),
        ));
    }
    Ok(arr)
}

pub(super) fn parse_mask(
    py: Python<'_>,
    mask: Option<&Bound<'_, PyAny>>,
    n: usize,
) -> PyResult<Option<Vec<bool>>> {
    let Some(m) = mask.filter(|m| !m.is_none()) else {
        return Ok(None);
    };
    let arr = mask_array(py, m, n, "mask")?;
    Ok(Some(arr.call_method0("tolist")?.extract()?))
}

/// The start-state dict of `reset(state=...)`: for each quantity of `get_state` it gives,
/// `k` rows (one per instance reset) of float64 values, a single row broadcast to all `k`.
/// Unknown keys raise ValueError naming them.
pub(super) fn parse_state(
    py: Python<'_>,
    state: &Bound<'_, PyAny>,
    k: usize,
) -> PyResult<[Option<Vec<f64>>; 5]> {
    let names = Quantity::ALL.map(|q| q.name());
    let d = state.cast::<PyDict>().map_err(|_| {
        type_error(
            py,
            format!(
                "state: expected a dict with any of {}, got {}",
                names.join(", "),
                type_name(state)
            ),
        )
    })?;
    for key in d.keys() {
        let known = key
            .extract::<String>()
            .is_ok_and(|k| names.contains(&k.as_str()));
        if !known {
            return Err(value_error(
                py,
                format!(
                    "state: unknown key {}; expected any of {}",
                    key.repr()?,
                    names.join(", ")
                ),
            ));
        }
    }
    let mut out: [Option<Vec<f64>>; 5] = Default::default();
    for (q, slot) in Quantity::ALL.iter().zip(out.iter_mut()) {
        let Some(v) = d.get_item(q.name())?.filter(|v| !v.is_none()) else {
            continue;
        };
        let dims: &[usize] = if *q == Quantity::Rotation {
            &[3, 3]
        } else {
            &[q.dim()]
        };
        let arg = format!("state['{}']", q.name());
        *slot = Some(rows(py, &v, &arg, k, dims, true)?);
    }
    Ok(out)
}

/// The forces of `set_external_force`: `(n, 3)` or one `(3,)` row for every instance, real
/// and finite, world frame, N.
pub(super) fn parse_forces(
    py: Python<'_>,
    forces: &Bound<'_, PyAny>,
    n: usize,
) -> PyResult<Vec<f64>> {
    vectors(py, forces, n, "forces", "world frame, N")
}

/// The torques of `set_external_torque`: `(n, 3)` or one `(3,)` row for every instance,
/// real and finite, body frame, N m.
pub(super) fn parse_torques(
    py: Python<'_>,
    torques: &Bound<'_, PyAny>,
    n: usize,
) -> PyResult<Vec<f64>> {
    vectors(py, torques, n, "torques", "body frame, N m")
}

/// `(n, 3)` rows, or one `(3,)` row repeated for every instance, of `arg` (`unit` says the
/// frame and unit in the error).
fn vectors(
    py: Python<'_>,
    v: &Bound<'_, PyAny>,
    n: usize,
    arg: &str,
    unit: &str,
) -> PyResult<Vec<f64>> {
    let f = floats(py, v, arg)?;
    if f.shape == [n, 3] {
        return Ok(f.data);
    }
    if f.shape == [3] {
        return Ok(f.data.repeat(n));
    }
    Err(value_error(
        py,
        format!(
            "{arg}: expected shape (num_envs, 3) = ({n}, 3), or (3,) for every instance \
             ({unit}), got {}",
            shape_str(&f.shape)
        ),
    ))
}
