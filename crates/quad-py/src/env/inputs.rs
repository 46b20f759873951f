//! The arguments of `VecCore`'s methods that need more than a conversion: reset seeds,
//! masks and start states, and the external forces of `set_external_force`; each error
//! names the argument and what it expects.

use crate::convert::{floats, rows, shape_str, type_name};
use crate::errors::{type_error, value_error, IntoPy};
use numpy::{PyArrayDescrMethods, PyUntypedArray, PyUntypedArrayMethods};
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

pub(super) fn parse_mask(
    py: Python<'_>,
    mask: Option<&Bound<'_, PyAny>>,
    n: usize,
) -> PyResult<Option<Vec<bool>>> {
    let Some(m) = mask.filter(|m| !m.is_none()) else {
        return Ok(None);
    };
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (m,)).map_err(|_| {
        type_error(
            py,
            format!(
                "mask: expected a bool array of shape ({n},), got {}",
                type_name(m)
            ),
        )
    })?;
    let arr = arr
        .cast_into::<PyUntypedArray>()
        .map_err(|_| type_error(py, format!("mask: expected a bool array of shape ({n},)")))?;
    if arr.dtype().kind() != b'b' {
        let dt: String = arr.dtype().str()?.extract()?;
        return Err(type_error(
            py,
            format!("mask: expected a bool array of shape ({n},), got dtype {dt}"),
        ));
    }
    if arr.shape() != [n] {
        return Err(value_error(
            py,
            format!(
                "mask: expected shape (num_envs,) = ({n},), got {}",
                shape_str(arr.shape())
            ),
        ));
    }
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
    let f = floats(py, forces, "forces")?;
    if f.shape == [n, 3] {
        return Ok(f.data);
    }
    if f.shape == [3] {
        return Ok(f.data.repeat(n));
    }
    Err(value_error(
        py,
        format!(
            "forces: expected shape (num_envs, 3) = ({n}, 3), or (3,) for every instance \
             (world frame, N), got {}",
            shape_str(&f.shape)
        ),
    ))
}
