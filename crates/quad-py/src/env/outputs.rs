//! What `VecCore`'s steps return: the recycled output arrays (`recycle.rs`), their element
//! types, the info dict with Gymnasium's masks, and the observation's column layout.

use super::recycle::{slice_mut, Ring};
use numpy::ndarray::{Array, Ix1, Ix2};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::sync::Interned;
use pyo3::types::PyDict;
use quad_sim::env::task::ObsColumns;
use quad_sim::env::{EnvConfig, Task, TaskKind};

pub(super) fn rows_f32<'py>(
    py: Python<'py>,
    v: Vec<f32>,
    n: usize,
    d: usize,
) -> Bound<'py, PyArray2<f32>> {
    Array::from_shape_vec((n, d), v)
        .expect("the core fills n * d values")
        .into_pyarray(py)
}

pub(super) fn rows_f64<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    n: usize,
    d: usize,
) -> Bound<'py, PyArray2<f64>> {
    Array::from_shape_vec((n, d), v)
        .expect("the core fills n * d values")
        .into_pyarray(py)
}

/// What `step` returns: obs, reward, terminated, truncated.
pub(super) type Outputs<'py> = (
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// The six info arrays, in the order of `quad_sim::env::StepInfo`'s fields.
pub(super) type InfoArrays<'py> = (
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<f32>>,
    Bound<'py, PyArray1<i32>>,
    Bound<'py, PyArray1<i32>>,
    Bound<'py, PyArray1<bool>>,
);

/// Each info field's key and its Gymnasium `_key` mask's, in the order of [`InfoArrays`]:
/// the one place the key names are spelled (interned once, like `intern!`).
static INFO_KEYS: [(Interned, Interned); 6] = [
    (Interned::new("success"), Interned::new("_success")),
    (Interned::new("crashed"), Interned::new("_crashed")),
    (Interned::new("distance"), Interned::new("_distance")),
    (
        Interned::new("waypoint_index"),
        Interned::new("_waypoint_index"),
    ),
    (
        Interned::new("episode_step"),
        Interned::new("_episode_step"),
    ),
    (Interned::new("reset"), Interned::new("_reset")),
];

/// The info dict: each array under its field name and, with `masks`, followed by its
/// `_name` mask (Gymnasium's vector layout).
pub(super) fn info_dict<'py>(
    py: Python<'py>,
    a: InfoArrays<'py>,
    masks: Option<[Bound<'py, PyArray1<bool>>; 6]>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let values = [
        a.0.into_any(),
        a.1.into_any(),
        a.2.into_any(),
        a.3.into_any(),
        a.4.into_any(),
        a.5.into_any(),
    ];
    let mut masks = masks.map(|m| m.into_iter());
    for ((key, mask_key), v) in INFO_KEYS.iter().zip(values) {
        d.set_item(key.get(py), v)?;
        if let Some(m) = masks.as_mut().and_then(Iterator::next) {
            d.set_item(mask_key.get(py), m)?;
        }
    }
    Ok(d)
}

impl Rings {
    /// This step's obs `(n, d)`, reward, terminated and truncated arrays.
    pub(super) fn outputs<'py>(
        &mut self,
        py: Python<'py>,
        n: usize,
        d: usize,
    ) -> PyResult<Outputs<'py>> {
        Ok((
            self.obs.take(py, Ix2(n, d))?,
            self.reward.take(py, Ix1(n))?,
            self.terminated.take(py, Ix1(n))?,
            self.truncated.take(py, Ix1(n))?,
        ))
    }

    /// The contents of `outputs`' arrays to write.
    ///
    /// # Safety
    /// As [`slice_mut`]: `out` comes from [`Rings::outputs`] in this call.
    #[allow(clippy::type_complexity, clippy::mut_from_ref)]
    pub(super) unsafe fn slices<'a>(
        out: &'a Outputs<'_>,
    ) -> (&'a mut [f32], &'a mut [f64], &'a mut [bool], &'a mut [bool]) {
        unsafe {
            (
                slice_mut(&out.0),
                slice_mut(&out.1),
                slice_mut(&out.2),
                slice_mut(&out.3),
            )
        }
    }
}

/// The recycled output arrays of `step` and `step_with_info` (see `recycle.rs`).
#[derive(Default)]
pub(super) struct Rings {
    pub(super) obs: Ring<f32, Ix2>,
    pub(super) reward: Ring<f64, Ix1>,
    pub(super) terminated: Ring<bool, Ix1>,
    pub(super) truncated: Ring<bool, Ix1>,
    pub(super) success: Ring<bool, Ix1>,
    pub(super) crashed: Ring<bool, Ix1>,
    pub(super) distance: Ring<f32, Ix1>,
    pub(super) waypoint_index: Ring<i32, Ix1>,
    pub(super) episode_step: Ring<i32, Ix1>,
    pub(super) reset: Ring<bool, Ix1>,
    pub(super) masks: [Ring<bool, Ix1>; 6],
}

/// An observation layout as a dict: column name to `(start, stop)`, in column order.
pub(crate) fn layout_dict<'py>(
    py: Python<'py>,
    layout: &[ObsColumns],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, start, stop) in layout {
        d.set_item(name, (start, stop))?;
    }
    Ok(d)
}

/// The observation layout of every task under its default config, by task name (module
/// constant `OBS_LAYOUT`).
pub(crate) fn default_layouts(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    for kind in TaskKind::ALL {
        let task = Task::new(&EnvConfig::for_task(kind).task_config());
        d.set_item(kind.name(), layout_dict(py, &task.obs_layout())?)?;
    }
    Ok(d)
}
