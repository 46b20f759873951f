//! `quad_gym._native.VecCore`: the environment core (`quad_sim::env::VecEnvCore`) with the
//! Python API of docs/env-core.md. Inputs are checked and copied while attached; the GIL is
//! released around each core call; the core writes the outputs straight into numpy arrays,
//! which are recycled once Python drops them (`recycle.rs`): the caller never sees an array it
//! holds change. Panics surface as `QuadGymInternalError`.
//!
//! Threading: `num_threads` (None = one per core) sizes the core's worker pools; results do
//! not depend on it. After `fork` (SB3 subprocess envs) the pools are rebuilt on first use.

mod config;
mod inputs;
mod outputs;
mod recycle;
mod timed;

use crate::convert::{alloc, index, integer, name, shape_str, threads, type_name, Arg};
use crate::errors::{entry, entry_mut, guard, type_error, value_error, IntoPy};
use crate::params::to_dict;
use config::{config_dict, parse_config};
pub use inputs::{check_mask, check_seed};
use inputs::{parse_mask, parse_seed, parse_state};
use numpy::ndarray::{Array, Ix1};
use numpy::{
    dtype, IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayDescrMethods, PyArrayMethods,
    PyUntypedArray, PyUntypedArrayMethods,
};
pub(crate) use outputs::default_layouts;
use outputs::{info_dict, rows_f32, rows_f64, Outputs, Rings};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quad_sim::env::{AutoReset, GivenStart, InfoRows, StepInfo, StepOut, VecEnvCore};
use quad_sim::{Finite, Quantity};
use recycle::slice_mut;

/// N environment instances stepped together in Rust: tasks, rewards, terminations,
/// autoreset and realism options (docs/env-core.md).
///
/// Args:
///     num_envs: number of instances.
///     config: dict of config keys (docs/env-core.md); unknown keys raise ValueError.
///     autoreset: "next_step" (Gymnasium), "same_step" (SB3) or "disabled".
///     num_threads: worker threads, None = one per core this process may use; a larger
///         count is capped at those cores. Results do not depend on it; after fork the
///         pools are rebuilt.
#[pyclass(name = "VecCore", module = "quad_gym._native")]
pub struct PyVecCore {
    core: VecEnvCore,
    actions: Vec<f32>,
    rings: Rings,
}

impl PyVecCore {
    /// The core, for rollouts collected natively.
    pub(crate) fn core_mut(&mut self) -> &mut VecEnvCore {
        &mut self.core
    }

    /// Checks `actions` (float32, C-contiguous, (n, 4), finite) and copies them into `buf`,
    /// which the core reads while the GIL is released: the values are checked in the pass
    /// that copies them ([`Finite::copy`]).
    fn take_actions<'b>(
        py: Python<'_>,
        n: usize,
        buf: &'b mut Vec<f32>,
        actions: &Bound<'_, PyAny>,
    ) -> PyResult<Finite<'b, f32>> {
        // Built only on the error paths: a `format!` per step was 3% of a step at N = 1.
        let want = || format!("a float32 C-contiguous array of shape (num_envs, 4) = ({n}, 4)");
        let arr = actions.cast::<PyUntypedArray>().map_err(|_| {
            type_error(
                py,
                format!("actions: expected {}, got {}", want(), type_name(actions)),
            )
        })?;
        if !arr.dtype().is_equiv_to(&dtype::<f32>(py)) {
            let dt: String = arr.dtype().str()?.extract()?;
            return Err(type_error(
                py,
                format!("actions: expected {}, got dtype {dt}", want()),
            ));
        }
        if arr.shape() != [n, 4] {
            return Err(value_error(
                py,
                format!(
                    "actions: expected shape (num_envs, 4) = ({n}, 4), got {}",
                    shape_str(arr.shape())
                ),
            ));
        }
        if !arr.is_c_contiguous() {
            return Err(value_error(
                py,
                format!("actions: expected {}, got a non-contiguous array", want()),
            ));
        }
        {
            let typed = actions
                .cast::<PyArray2<f32>>()
                .map_err(|_| type_error(py, format!("actions: expected {}", want())))?;
            let ro = typed.readonly();
            let src = ro
                .as_slice()
                .map_err(|_| value_error(py, format!("actions: expected {}", want())))?;
            Finite::copy("actions", src, buf).py_err(py)
        }
    }
}

#[pymethods]
impl PyVecCore {
    #[new]
    #[pyo3(signature = (num_envs, config = None, autoreset = Arg::Default, num_threads = None), text_signature = "(num_envs, config=None, autoreset='next_step', num_threads=None)")]
    fn new(
        py: Python<'_>,
        num_envs: &Bound<'_, PyAny>,
        config: Option<&Bound<'_, PyAny>>,
        autoreset: Arg<'_>,
        num_threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        guard(py, || {
            let n = integer(py, "num_envs", num_envs, 1)?;
            let n = usize::try_from(n).map_err(|_| {
                value_error(
                    py,
                    format!("num_envs: expected at most {}, got {n}", usize::MAX),
                )
            })?;
            let mode: AutoReset = autoreset
                .given()
                .map_or(Ok("next_step".into()), |v| name(py, "autoreset", v))?
                .parse()
                .py_err(py)?;
            let threads = threads(py, num_threads)?;
            let cfg = parse_config(py, config)?;
            let core = py
                .detach(|| VecEnvCore::new(cfg, n, mode, threads))
                .py_err(py)?;
            Ok(Self {
                core,
                actions: alloc(py, "VecCore", n * 4, 0.0)?,
                rings: Rings::default(),
            })
        })
    }

    /// Number of instances.
    #[getter]
    fn num_envs(slf: &Bound<'_, Self>) -> PyResult<usize> {
        entry(slf, "VecCore.num_envs", |s| Ok(s.core.num_envs()))
    }

    /// Observation length: 22 for hover, 25 for the waypoint tasks.
    #[getter]
    fn obs_dim(slf: &Bound<'_, Self>) -> PyResult<usize> {
        entry(slf, "VecCore.obs_dim", |s| Ok(s.core.obs_dim()))
    }

    /// Threads a step runs on, the calling one included: the count asked for (None = every
    /// core), capped at the cores this process may use.
    /// The observation's named column ranges: name to `(start, stop)`, in column order
    /// (the shared state and previous-action columns, then the task's own).
    #[getter]
    fn obs_layout<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "VecCore.obs_layout", |s| {
            outputs::layout_dict(py, &s.core.task().obs_layout())
        })
    }

    #[getter]
    fn num_threads(slf: &Bound<'_, Self>) -> PyResult<usize> {
        entry(slf, "VecCore.num_threads", |s| Ok(s.core.num_threads()))
    }

    /// The full normalized config (every key, defaults filled in); a fresh dict.
    #[getter]
    fn config<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        entry(slf, "VecCore.config", |s| {
            config_dict(slf.py(), s.core.config())
        })
    }

    /// "next_step", "same_step" or "disabled".
    #[getter]
    fn autoreset(slf: &Bound<'_, Self>) -> PyResult<&'static str> {
        entry(slf, "VecCore.autoreset", |s| Ok(s.core.autoreset().name()))
    }

    /// Starts new episodes and returns the observation of every instance, fresh float32
    /// (num_envs, obs_dim). `seed`: instance i is reseeded with seed + i (only the instances
    /// reset), so seed + num_envs - 1 must stay below 2^64; None continues each instance's
    /// stream (seeded from OS entropy at creation). `mask`: a numpy bool (num_envs,) array
    /// with at least one True (as `check_mask` checks it), only those instances are reset.
    /// `state`: a dict giving any of the start state's `position`,
    /// `velocity`, `rotation`, `body_rates` and `motor_speeds` (as `get_state` names and
    /// shapes them, one row per instance reset, or one row for all) instead of drawing them.
    #[pyo3(signature = (seed = None, mask = None, state = None))]
    fn reset<'py>(
        slf: &Bound<'py, Self>,
        seed: Option<&Bound<'py, PyAny>>,
        mask: Option<&Bound<'py, PyAny>>,
        state: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let py = slf.py();
        entry_mut(slf, "VecCore.reset", |s| {
            let (n, d) = (s.core.num_envs(), s.core.obs_dim());
            let seed = parse_seed(py, seed, n)?;
            let mask = parse_mask(py, mask, n)?;
            let state = match state.filter(|v| !v.is_none()) {
                Some(v) => {
                    let k = mask
                        .as_ref()
                        .map_or(n, |m| m.iter().filter(|&&b| b).count());
                    Some(parse_state(py, v, k)?)
                }
                None => None,
            };
            let mut obs = alloc(py, "VecCore.reset", n * d, 0.0f32)?;
            let core = &mut s.core;
            match &state {
                Some([p, v, r, w, m]) => {
                    let given = GivenStart {
                        position: p.as_deref(),
                        velocity: v.as_deref(),
                        rotation: r.as_deref(),
                        body_rates: w.as_deref(),
                        motor_speeds: m.as_deref(),
                    };
                    py.detach(|| core.reset_from(seed, mask.as_deref(), &given, &mut obs))
                }
                None => py.detach(|| core.reset(seed, mask.as_deref(), &mut obs)),
            }
            .py_err(py)?;
            Ok(rows_f32(py, obs, n, d))
        })
    }

    /// One env step under `actions` (float32, C-contiguous, (num_envs, 4); clipped, never
    /// modified; NaN/inf raise ValueError and nothing is stepped). Returns obs float32
    /// (n, obs_dim), reward float64 (n,), terminated bool (n,) and truncated bool (n,): arrays
    /// that nothing else references (an array Python has let go of is rewritten rather
    /// than a new one allocated). The GIL is released while stepping.
    fn step<'py>(slf: &Bound<'py, Self>, actions: &Bound<'py, PyAny>) -> PyResult<Outputs<'py>> {
        let py = slf.py();
        entry_mut(slf, "VecCore.step", |s| {
            let n = s.core.num_envs();
            let a = PyVecCore::take_actions(py, n, &mut s.actions, actions)?;
            let out = s.rings.outputs(py, n, s.core.obs_dim())?;
            // SAFETY: arrays just taken from their rings, returned only after the step.
            let (o, rw, te, tr) = unsafe { Rings::slices(&out) };
            let core = &mut s.core;
            py.detach(|| core.step_finite(a, StepOut::new(o, rw, te, tr)))
                .py_err(py)?;
            Ok(out)
        })
    }

    /// `step` that also returns the step's info as a fifth item: a new dict in Gymnasium's
    /// vector layout, the arrays of `info()` each with its all-True `_key` mask. Written by
    /// the threads that step, so cheaper than calling `info()`.
    #[allow(clippy::type_complexity)]
    fn step_with_info<'py>(
        slf: &Bound<'py, Self>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyDict>,
    )> {
        let py = slf.py();
        entry_mut(slf, "VecCore.step_with_info", |s| {
            let n = s.core.num_envs();
            let a = PyVecCore::take_actions(py, n, &mut s.actions, actions)?;
            let out = s.rings.outputs(py, n, s.core.obs_dim())?;
            let r = &mut s.rings;
            let inf = (
                r.success.take(py, Ix1(n))?,
                r.crashed.take(py, Ix1(n))?,
                r.distance.take(py, Ix1(n))?,
                r.waypoint_index.take(py, Ix1(n))?,
                r.episode_step.take(py, Ix1(n))?,
                r.reset.take(py, Ix1(n))?,
            );
            let [m0, m1, m2, m3, m4, m5] = r.masks.each_mut().map(|m| m.take(py, Ix1(n)));
            let masks = [m0?, m1?, m2?, m3?, m4?, m5?];
            // SAFETY: arrays just taken from their rings, returned only after the step.
            unsafe {
                let (o, rw, te, tr) = Rings::slices(&out);
                let rows = InfoRows {
                    success: slice_mut(&inf.0),
                    crashed: slice_mut(&inf.1),
                    distance: slice_mut(&inf.2),
                    waypoint_index: slice_mut(&inf.3),
                    episode_step: slice_mut(&inf.4),
                    reset: slice_mut(&inf.5),
                };
                for m in &masks {
                    slice_mut(m).fill(true);
                }
                let core = &mut s.core;
                let out = StepOut::new(o, rw, te, tr).with_info(rows);
                py.detach(|| core.step_finite(a, out)).py_err(py)?;
            }
            let dict = info_dict(py, inf, Some(masks))?;
            Ok((out.0, out.1, out.2, out.3, dict))
        })
    }

    /// Fresh (num_envs, obs_dim) float32: the terminal observation of the instances whose
    /// episode ended on the last step (same_step autoreset), the current observation for the
    /// others.
    fn final_obs<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let py = slf.py();
        entry(slf, "VecCore.final_obs", |s| {
            let (n, d) = (s.core.num_envs(), s.core.obs_dim());
            let mut out = alloc(py, "VecCore.final_obs", n * d, 0.0f32)?;
            s.core.final_obs(&mut out).py_err(py)?;
            Ok(rows_f32(py, out, n, d))
        })
    }

    /// Fresh arrays describing the last step, shape (num_envs,): success (bool), crashed
    /// (bool: a crash, including a state the observation cannot represent), distance
    /// (float32, m to the current target), waypoint_index (int32), episode_step (int32,
    /// counted before any same-step reset), reset (bool, reset by next_step autoreset on
    /// this step).
    fn info<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "VecCore.info", |s| {
            let n = s.core.num_envs();
            let mut i = StepInfo {
                success: alloc(py, "VecCore.info", n, false)?,
                crashed: alloc(py, "VecCore.info", n, false)?,
                distance: alloc(py, "VecCore.info", n, 0.0)?,
                waypoint_index: alloc(py, "VecCore.info", n, 0)?,
                episode_step: alloc(py, "VecCore.info", n, 0)?,
                reset: alloc(py, "VecCore.info", n, false)?,
            };
            s.core.write_info(InfoRows::of(&mut i)).py_err(py)?;
            let arrays = (
                i.success.into_pyarray(py),
                i.crashed.into_pyarray(py),
                i.distance.into_pyarray(py),
                i.waypoint_index.into_pyarray(py),
                i.episode_step.into_pyarray(py),
                i.reset.into_pyarray(py),
            );
            info_dict(py, arrays, None)
        })
    }

    /// Full state as a dict of fresh float64 arrays: position (n,3) m world, velocity (n,3)
    /// m/s world, rotation (n,3,3) body to world, body_rates (n,3) rad/s body,
    /// motor_speeds (n,4) signed rad/s.
    fn get_state<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "VecCore.get_state", |s| {
            let n = s.core.num_envs();
            let d = PyDict::new(py);
            for q in [
                Quantity::Position,
                Quantity::Velocity,
                Quantity::Rotation,
                Quantity::BodyRates,
                Quantity::MotorSpeeds,
            ] {
                let mut v = alloc(py, "VecCore.get_state", n * q.dim(), 0.0)?;
                s.core.read(q, &mut v).py_err(py)?;
                if q == Quantity::Rotation {
                    let a: Bound<'py, PyArray3<f64>> = Array::from_shape_vec((n, 3, 3), v)
                        .expect("length matches")
                        .into_pyarray(py);
                    d.set_item(q.name(), a)?;
                } else {
                    d.set_item(q.name(), rows_f64(py, v, n, q.dim()))?;
                }
            }
            Ok(d)
        })
    }

    /// Current target per instance, fresh (num_envs, 3) float64, world frame, m.
    fn targets<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "VecCore.targets", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.targets", n * 3, 0.0)?;
            s.core.targets(&mut out).py_err(py)?;
            Ok(rows_f64(py, out, n, 3))
        })
    }

    /// Task takeoff_landing: the fastest touchdown of each instance's current episode (the
    /// one that just ended, until it is reset), fresh (num_envs,) float32, m/s; 0 before any
    /// touchdown and on the other tasks.
    fn touchdown_speed<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        let py = slf.py();
        entry(slf, "VecCore.touchdown_speed", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.touchdown_speed", n, 0.0f32)?;
            s.core.touchdown_speeds(&mut out).py_err(py)?;
            Ok(out.into_pyarray(py))
        })
    }

    /// Sets a world-frame external force per instance, N: `forces` (num_envs, 3), or (3,)
    /// for all, any real dtype, finite. Applied on every physics step, added to the wind
    /// force, through resets, until set again (zeros remove it). Checked before anything
    /// changes; errors name `forces`.
    fn set_external_force(slf: &Bound<'_, Self>, forces: &Bound<'_, PyAny>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "VecCore.set_external_force", |s| {
            let f = inputs::parse_forces(py, forces, s.core.num_envs())?;
            s.core.set_external_force(&f).py_err(py)
        })
    }

    /// The external force set per instance (`set_external_force`), fresh (num_envs, 3)
    /// float64, world frame, N; zeros when none is set.
    fn external_force<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "VecCore.external_force", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.external_force", n * 3, 0.0)?;
            s.core.external_forces(&mut out).py_err(py)?;
            Ok(rows_f64(py, out, n, 3))
        })
    }

    /// Sets a body-frame external torque per instance, N m: `torques` (num_envs, 3), or (3,)
    /// for all, any real dtype, finite. Added to the rotors' torque on every physics step,
    /// through resets, until set again (zeros remove it). Checked before anything changes;
    /// errors name `torques`.
    fn set_external_torque(slf: &Bound<'_, Self>, torques: &Bound<'_, PyAny>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "VecCore.set_external_torque", |s| {
            let t = inputs::parse_torques(py, torques, s.core.num_envs())?;
            s.core.set_external_torque(&t).py_err(py)
        })
    }

    /// The external torque set per instance (`set_external_torque`), fresh (num_envs, 3)
    /// float64, body frame, N m; zeros when none is set.
    fn external_torque<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "VecCore.external_torque", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.external_torque", n * 3, 0.0)?;
            s.core.external_torques(&mut out).py_err(py)?;
            Ok(rows_f64(py, out, n, 3))
        })
    }

    /// Current wind velocity per instance (mean plus gust, plus the scheduled wind of the
    /// last step's start), fresh (num_envs, 3) float64, world frame, m/s.
    fn wind<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "VecCore.wind", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.wind", n * 3, 0.0)?;
            s.core.wind(&mut out).py_err(py)?;
            Ok(rows_f64(py, out, n, 3))
        })
    }

    /// Each instance's battery state of charge, fresh (num_envs,) float64 in [0, 1] (1 =
    /// full; it drains only on an airframe with `battery_capacity`).
    fn battery_charge<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = slf.py();
        entry(slf, "VecCore.battery_charge", |s| {
            let n = s.core.num_envs();
            let mut out = alloc(py, "VecCore.battery_charge", n, 0.0)?;
            for (i, q) in out.iter_mut().enumerate() {
                *q = s.core.battery_charge(i);
            }
            Ok(out.into_pyarray(py))
        })
    }

    /// The (possibly randomized) QuadParams of instance `i` as a dict.
    fn params_of<'py>(
        slf: &Bound<'py, Self>,
        i: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "VecCore.params_of", |s| {
            let i = index(py, "i", i, s.core.num_envs())?;
            to_dict(py, s.core.params_of(i).py_err(py)?)
        })
    }

    /// The (4,) float32 action that holds hover in the current action mode: zeros in
    /// "normalized" mode, the airframe's signed hover speeds (rad/s) in "rad_s" mode.
    fn hover_action<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        entry(slf, "VecCore.hover_action", |s| {
            Ok(PyArray1::from_slice(slf.py(), &s.core.hover_action()))
        })
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        entry(slf, "VecCore.__repr__", |s| {
            Ok(format!(
                "VecCore(num_envs={}, task='{}', autoreset='{}')",
                s.core.num_envs(),
                s.core.config().task,
                s.core.autoreset()
            ))
        })
    }
}
