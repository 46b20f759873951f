//! Turning Python inputs into checked Rust buffers: any array-like of real numbers becomes a
//! row-major `Vec<f64>` (so float32, Fortran-order, strided and read-only inputs all work,
//! and the caller's array is never touched); anything else raises a message naming the
//! argument, the expected and the received value.

use crate::errors::{type_error, value_error};
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyString};

/// A checked float64 array copied out of Python.
pub struct Floats {
    /// Values in row-major (C) order.
    pub data: Vec<f64>,
    /// Shape as given.
    pub shape: Vec<usize>,
}

fn describe(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

/// `obj` as a float64 C-contiguous array, borrowed read-only: the inputs that can be copied
/// in one go. `None` for any other object, dtype or memory order.
pub fn c_f64<'py>(obj: &Bound<'py, PyAny>) -> Option<PyReadonlyArrayDyn<'py, f64>> {
    let ro = obj.cast::<PyArrayDyn<f64>>().ok()?.readonly();
    // `as_slice` also accepts Fortran order, whose memory order is not row-major.
    ro.is_c_contiguous().then_some(ro)
}

/// Converts `obj` to float64 values; `arg` names it in errors.
pub fn floats(py: Python<'_>, obj: &Bound<'_, PyAny>, arg: &str) -> PyResult<Floats> {
    if obj.is_none() || obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(type_error(
            py,
            format!(
                "{arg}: expected an array of real numbers, got {}",
                describe(obj)
            ),
        ));
    }
    // Fast path: a float64 C-contiguous array is copied in one go.
    if let Some(ro) = c_f64(obj) {
        if let Ok(slice) = ro.as_slice() {
            return finite(py, arg, slice.to_vec(), ro.shape().to_vec());
        }
    }
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (obj,)).map_err(|e| {
        type_error(
            py,
            format!(
                "{arg}: expected an array of real numbers, got {} ({e})",
                describe(obj)
            ),
        )
    })?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u") {
        let dt: String = arr.getattr("dtype")?.str()?.extract()?;
        return Err(type_error(
            py,
            format!("{arg}: expected an array of real numbers, got dtype {dt}"),
        ));
    }
    let arr = np.call_method1("asarray", (arr, np.getattr("float64")?))?;
    let arr = arr
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| type_error(py, format!("{arg}: could not convert to a float64 array")))?;
    let ro = arr.readonly();
    let view = ro.as_array();
    let shape = ro.shape().to_vec();
    let data: Vec<f64> = view.iter().copied().collect();
    finite(py, arg, data, shape)
}

fn finite(py: Python<'_>, arg: &str, data: Vec<f64>, shape: Vec<usize>) -> PyResult<Floats> {
    if let Some((i, got)) = quad_sim::error::first_non_finite(&data) {
        return Err(value_error(
            py,
            format!("{arg}: expected finite values, got {got} at flat index {i}"),
        ));
    }
    Ok(Floats { data, shape })
}

/// Formats a shape like numpy: `(64, 3)`.
pub fn shape_str(s: &[usize]) -> String {
    match s {
        [a] => format!("({a},)"),
        _ => format!(
            "({})",
            s.iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// `floats` of shape `(rows, dims...)`; a single row of shape `dims` is repeated `rows` times
/// when `broadcast` is set.
pub fn rows(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    arg: &str,
    rows: usize,
    dims: &[usize],
    broadcast: bool,
) -> PyResult<Vec<f64>> {
    let f = floats(py, obj, arg)?;
    let mut want = vec![rows];
    want.extend_from_slice(dims);
    if f.shape == want {
        return Ok(f.data);
    }
    if broadcast && f.shape == dims {
        return Ok(f.data.repeat(rows));
    }
    let dims_txt = dims
        .iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join(", ");
    Err(value_error(
        py,
        format!(
            "{arg}: expected shape {}{}, got {}",
            shape_str(&want),
            if broadcast {
                format!(" or ({dims_txt},)")
            } else {
                String::new()
            },
            shape_str(&f.shape)
        ),
    ))
}

/// Env indices: `None` (all), an int, a sequence of ints or a boolean mask of length `n`.
pub fn env_ids(
    py: Python<'_>,
    obj: Option<&Bound<'_, PyAny>>,
    n: usize,
) -> PyResult<Option<Vec<usize>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    if obj.is_instance_of::<PyBool>() {
        return Err(type_error(
            py,
            "env_ids: expected an int, a sequence of ints or a bool mask, got bool",
        ));
    }
    let np = py.import("numpy")?;
    let arr = np.call_method1("asarray", (obj,)).map_err(|e| {
        type_error(
            py,
            format!("env_ids: expected ints, got {} ({e})", describe(obj)),
        )
    })?;
    let arr = np.call_method1("atleast_1d", (arr,))?;
    let size: usize = arr.getattr("size")?.extract()?;
    if size == 0 {
        return Ok(Some(Vec::new()));
    }
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    let ndim: usize = arr.getattr("ndim")?.extract()?;
    if ndim != 1 {
        return Err(value_error(
            py,
            format!("env_ids: expected a 1-D list of indices, got {ndim} dimensions"),
        ));
    }
    let ids: Vec<i64> = match kind.as_str() {
        "b" => {
            let mask: Vec<bool> = arr.call_method0("tolist")?.extract()?;
            if mask.len() != n {
                return Err(value_error(
                    py,
                    format!(
                        "env_ids: a bool mask must have length n = {n}, got {}",
                        mask.len()
                    ),
                ));
            }
            (0..n as i64).filter(|&i| mask[i as usize]).collect()
        }
        "i" | "u" => arr.call_method0("tolist")?.extract()?,
        _ => {
            return Err(type_error(
                py,
                format!("env_ids: expected integer indices, got dtype kind '{kind}'"),
            ));
        }
    };
    let mut out = Vec::with_capacity(ids.len());
    for i in ids {
        if i < 0 || i as usize >= n {
            return Err(value_error(
                py,
                format!("env_ids: expected indices in 0..{n}, got {i}"),
            ));
        }
        out.push(i as usize);
    }
    Ok(Some(out))
}
