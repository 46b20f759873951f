//! Turning Python inputs into checked Rust buffers: any array-like of real numbers becomes a
//! row-major `Vec<f64>` (so float32, Fortran-order, strided and read-only inputs all work,
//! and the caller's array is never touched); anything else raises a message naming the
//! argument, the expected and the received value.

use crate::errors::{memory_error, type_error, value_error};
use numpy::ndarray::Ix2;
use numpy::{
    IntoPyArray, PyArray, PyArray2, PyArrayDyn, PyArrayMethods, PyReadonlyArray,
    PyReadonlyArrayDyn, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyFloat, PyInt, PyList, PyString, PyTuple};
use pyo3::Borrowed;

/// An argument taken as the object given, for the method to check itself (so that each
/// error names the argument and has the package's class, where pyo3's own conversion raises
/// `OverflowError` or takes `True` for 1), or `Default` when the caller left it out.
pub enum Arg<'py> {
    /// The object passed.
    Given(Bound<'py, PyAny>),
    /// Not passed: the method's default applies.
    Default,
}

impl<'a, 'py> FromPyObject<'a, 'py> for Arg<'py> {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        Ok(Arg::Given(obj.to_owned()))
    }
}

impl<'py> Arg<'py> {
    /// The object given, or `None` for the default.
    pub fn given(&self) -> Option<&Bound<'py, PyAny>> {
        match self {
            Arg::Given(v) => Some(v),
            Arg::Default => None,
        }
    }
}

/// The name of `v`'s type, for messages.
pub fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into())
}

/// An instance index `key` in `0..n`, as [`integer_in`] checks it but with the range
/// stated as the indices it may take.
pub fn index(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>, n: usize) -> PyResult<usize> {
    let i = integer_in(py, key, v, 0, n as i64 - 1).map_err(|e| {
        if e.is_instance_of::<pyo3::exceptions::PyValueError>(py) {
            value_error(py, format!("{key}: expected an index in 0..{n}, got {v}"))
        } else {
            e
        }
    })?;
    Ok(i as usize)
}

/// An integer in `min..=max` (int or numpy integer; not bool or float); `key` names it.
pub fn integer_in(
    py: Python<'_>,
    key: &str,
    v: &Bound<'_, PyAny>,
    min: i64,
    max: i64,
) -> PyResult<i64> {
    let bad_type = || type_error(py, format!("{key}: expected an int, got {}", type_name(v)));
    let range = || {
        if max == i64::MAX {
            format!("an int >= {min}")
        } else {
            format!("an int in {min}..={max}")
        }
    };
    if v.is_instance_of::<PyBool>() || v.is_instance_of::<PyFloat>() {
        return Err(bad_type());
    }
    match v.extract::<i64>() {
        Ok(i) if (min..=max).contains(&i) => Ok(i),
        Ok(i) => Err(value_error(
            py,
            format!("{key}: expected {}, got {i}", range()),
        )),
        // Only an int beyond 64 bits fails to convert while being an int.
        Err(_) if v.is_instance_of::<PyInt>() => Err(value_error(
            py,
            format!("{key}: expected {}, got {v}", range()),
        )),
        Err(_) => Err(bad_type()),
    }
}

/// An integer `>= min` (see [`integer_in`]).
pub fn integer(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>, min: i64) -> PyResult<u64> {
    integer_in(py, key, v, min, i64::MAX).map(|i| i as u64)
}

/// A thread count: `None` (or left out) is `0`, one per core; else an int `>= 1`.
pub fn threads(py: Python<'_>, v: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
    match v.filter(|t| !t.is_none()) {
        None => Ok(0),
        Some(t) => {
            let t = integer(py, "num_threads", t, 1).map_err(|e| {
                if e.is_instance_of::<pyo3::exceptions::PyValueError>(py) {
                    value_error(
                        py,
                        format!("num_threads: expected None or an int >= 1, got {t}"),
                    )
                } else {
                    e
                }
            })?;
            // Counts beyond the cores are capped by the pool anyway.
            Ok(usize::try_from(t).unwrap_or(usize::MAX))
        }
    }
}

/// A real number (int, float or numpy scalar; not bool, str or None); `key` names it.
pub fn number(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let bad = || {
        type_error(
            py,
            format!("{key}: expected a number, got {}", type_name(v)),
        )
    };
    if v.is_instance_of::<PyBool>() || v.is_instance_of::<PyString>() || v.is_none() {
        return Err(bad());
    }
    if v.is_instance_of::<PyInt>() {
        // An int too large for a float raises OverflowError in `float(v)`.
        return v
            .extract::<f64>()
            .map_err(|_| value_error(py, format!("{key}: expected a finite number, got {v}")));
    }
    v.extract::<f64>().map_err(|_| bad())
}

/// A str; `key` names it.
pub fn name(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    v.extract::<String>()
        .map_err(|_| type_error(py, format!("{key}: expected a str, got {}", type_name(v))))
}

/// `len` copies of `value`, or a `MemoryError` naming `what` (`"get_state"`) when they cannot
/// be allocated: Rust's allocator would abort the interpreter instead.
pub fn alloc<T: Clone>(py: Python<'_>, what: &str, len: usize, value: T) -> PyResult<Vec<T>> {
    quad_sim::error::try_vec(len, value)
        .map_err(|_| out_of_memory(py, what, len.saturating_mul(std::mem::size_of::<T>())))
}

fn out_of_memory(py: Python<'_>, what: &str, bytes: usize) -> PyErr {
    memory_error(
        py,
        format!(
            "{what}: could not allocate {}; free memory or use fewer instances",
            quad_sim::error::bytes_text(bytes as u128)
        ),
    )
}

/// A checked float64 array copied out of Python.
pub struct Floats {
    /// Values in row-major (C) order.
    pub data: Vec<f64>,
    /// Shape as given.
    pub shape: Vec<usize>,
}

fn describe(obj: &Bound<'_, PyAny>) -> String {
    type_name(obj)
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
            let mut data = Vec::new();
            data.try_reserve_exact(slice.len())
                .map_err(|_| out_of_memory(py, arg, slice.len() * 8))?;
            data.extend_from_slice(slice);
            return finite(py, arg, data, ro.shape().to_vec());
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
    let mut data = Vec::new();
    data.try_reserve_exact(view.len())
        .map_err(|_| out_of_memory(py, arg, view.len() * 8))?;
    data.extend(view.iter().copied());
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
        let mut out = alloc(py, arg, rows * f.data.len(), 0.0)?;
        for row in out.chunks_exact_mut(f.data.len().max(1)) {
            row.copy_from_slice(&f.data);
        }
        return Ok(out);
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
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        // numpy would read `[True, 0]` as the indices 1 and 0.
        let (mut len, mut bools) = (0, 0);
        for x in obj.try_iter()? {
            len += 1;
            bools += x?.is_instance_of::<PyBool>() as usize;
        }
        if bools > 0 && bools < len {
            return Err(type_error(
                py,
                "env_ids: expected ints or a bool mask, got a list mixing bool and int",
            ));
        }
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
    let list = arr.call_method0("tolist")?;
    if kind == "b" {
        let mask: Vec<bool> = list.extract()?;
        if mask.len() != n {
            return Err(value_error(
                py,
                format!(
                    "env_ids: a bool mask must have length n = {n}, got {}",
                    mask.len()
                ),
            ));
        }
        return Ok(Some((0..n).filter(|&i| mask[i]).collect()));
    }
    if !matches!(kind.as_str(), "i" | "u" | "O") {
        return Err(type_error(
            py,
            format!("env_ids: expected integer indices, got dtype kind '{kind}'"),
        ));
    }
    // Item by item: a uint64 index of 2^63 or more, or an int beyond 64 bits (an object
    // array), is an index out of range, not an `OverflowError`.
    let mut out = Vec::with_capacity(size);
    for item in list.try_iter()? {
        let item = item?;
        let bad_type = || {
            type_error(
                py,
                format!("env_ids: expected integer indices, got {}", describe(&item)),
            )
        };
        if item.is_instance_of::<PyBool>() || !item.is_instance_of::<PyInt>() {
            return Err(bad_type());
        }
        match item.extract::<i64>() {
            Ok(i) if i >= 0 && (i as u64) < n as u64 => out.push(i as usize),
            _ => {
                return Err(value_error(
                    py,
                    format!("env_ids: expected indices in 0..{n}, got {item}"),
                ))
            }
        }
    }
    Ok(Some(out))
}

/// A C-contiguous array of `T` (float32, float64 or bool) of `shape`, named `key` in errors.
pub fn input<'py, T: numpy::Element, D: numpy::ndarray::Dimension>(
    py: Python<'py>,
    key: &str,
    v: &Bound<'py, PyAny>,
    shape: &[usize],
) -> PyResult<PyReadonlyArray<'py, T, D>> {
    let want = shape_str(shape);
    let a = v.cast::<PyArray<T, D>>().map_err(|_| {
        type_error(
            py,
            format!(
                "{key}: expected a {} array of shape {want}, got {}",
                numpy::dtype::<T>(py),
                type_name(v)
            ),
        )
    })?;
    if a.shape() != shape || !a.is_c_contiguous() {
        return Err(value_error(
            py,
            format!("{key}: expected a C-contiguous {want} array"),
        ));
    }
    Ok(a.readonly())
}

/// A fresh (len / d, d) float32 array of `v`.
pub fn f32_rows<'py>(py: Python<'py>, v: &[f32], d: usize) -> Bound<'py, PyArray2<f32>> {
    let n = v.len() / d.max(1);
    numpy::ndarray::Array::from_shape_vec(Ix2(n, d), v.to_vec())
        .expect("length is rows * d")
        .into_pyarray(py)
}
