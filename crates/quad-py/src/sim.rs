//! `quad_gym.Sim`: raw access to a `QuadBatch` for validation and power users (no task, no
//! reward). See docs/sim-api.md.

use crate::convert::{alloc, c_f64, index, integer, integer_in, name, number, rows, threads, Arg};
use crate::errors::{entry, entry_mut, guard, value_error, IntoPy};
use crate::params::{parse, to_dict, PyQuadParams};
use numpy::ndarray::Array;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quad_sim::{Finite, Integrator, Model, QuadBatch, Quantity};

/// A batch of `n` quadcopters integrated by the chosen model and integrator.
///
/// Args:
///     params: preset name, `QuadParams` or dict (see docs/sim-api.md).
///     n: number of quadcopters.
///     dt: physics step, s.
///     model: "rigid" (Euler's equations, default) or "seed" (paper eqs. 47-52 as printed).
///     integrator: "euler" (paper's scheme, default) or "rk4" (RKMK4).
///     num_threads: worker threads, None = one per core this process may use; a larger
///         count is capped at those cores. Results do not depend on it.
#[pyclass(name = "Sim", module = "quad_gym")]
pub struct PySim {
    batch: QuadBatch,
    /// The commands of the last `step`, `(n, 4)`: copied into a buffer kept from step to
    /// step rather than a fresh one.
    cmd: Vec<f64>,
}

/// Quantity `q` of every instance as a fresh array; `method` names the caller in a
/// `MemoryError`.
fn quantity_array<'py>(
    py: Python<'py>,
    method: &str,
    b: &QuadBatch,
    q: Quantity,
) -> PyResult<Bound<'py, PyAny>> {
    let n = b.len();
    let mut v = alloc(py, method, n * q.dim(), 0.0)?;
    b.read(q, &mut v);
    Ok(if q == Quantity::Rotation {
        let a = Array::from_shape_vec((n, 3, 3), v).expect("length matches");
        let arr: Bound<'py, PyArray3<f64>> = a.into_pyarray(py);
        arr.into_any()
    } else {
        let a = Array::from_shape_vec((n, q.dim()), v).expect("length matches");
        let arr: Bound<'py, PyArray2<f64>> = a.into_pyarray(py);
        arr.into_any()
    })
}

/// The most `substeps` one `step` call takes.
const MAX_SUBSTEPS: i64 = 1_000_000;

#[pymethods]
impl PySim {
    #[new]
    #[pyo3(
        signature = (params = None, n = Arg::Default, dt = Arg::Default, model = Arg::Default, integrator = Arg::Default, num_threads = None),
        text_signature = "(params=None, n=1, dt=0.002, model='rigid', integrator='euler', num_threads=None)"
    )]
    fn new(
        py: Python<'_>,
        params: Option<&Bound<'_, PyAny>>,
        n: Arg<'_>,
        dt: Arg<'_>,
        model: Arg<'_>,
        integrator: Arg<'_>,
        num_threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        guard(py, || {
            let p = parse(py, params)?;
            let n = match n.given() {
                None => 1,
                Some(v) => integer(py, "n", v, 1)?,
            };
            let n = usize::try_from(n).map_err(|_| {
                value_error(
                    py,
                    format!("n: expected at most {} quadcopters, got {n}", usize::MAX),
                )
            })?;
            let dt = dt.given().map_or(Ok(0.002), |v| number(py, "dt", v))?;
            let model: Model = model
                .given()
                .map_or(Ok("rigid".into()), |v| name(py, "model", v))?
                .parse()
                .py_err(py)?;
            let integ: Integrator = integrator
                .given()
                .map_or(Ok("euler".into()), |v| name(py, "integrator", v))?
                .parse()
                .py_err(py)?;
            let threads = threads(py, num_threads)?;
            let batch = QuadBatch::new(&p, n, dt, model, integ, threads).py_err(py)?;
            let cmd = alloc(py, "Sim", 4 * n, 0.0)?;
            Ok(Self { batch, cmd })
        })
    }

    /// Number of quadcopters.
    #[getter]
    fn n(slf: &Bound<'_, Self>) -> PyResult<usize> {
        entry(slf, "Sim.n", |s| Ok(s.batch.len()))
    }
    /// Physics step, s.
    #[getter]
    fn dt(slf: &Bound<'_, Self>) -> PyResult<f64> {
        entry(slf, "Sim.dt", |s| Ok(s.batch.dt()))
    }
    /// Simulated time since construction, s.
    #[getter]
    fn time(slf: &Bound<'_, Self>) -> PyResult<f64> {
        entry(slf, "Sim.time", |s| Ok(s.batch.time()))
    }
    /// "rigid" or "seed".
    #[getter]
    fn model(slf: &Bound<'_, Self>) -> PyResult<&'static str> {
        entry(slf, "Sim.model", |s| Ok(s.batch.model().name()))
    }
    /// "euler" or "rk4".
    #[getter]
    fn integrator(slf: &Bound<'_, Self>) -> PyResult<&'static str> {
        entry(slf, "Sim.integrator", |s| Ok(s.batch.integrator().name()))
    }
    /// Parameters of instance 0 (all instances unless changed with `set_params`).
    #[getter]
    fn params(slf: &Bound<'_, Self>) -> PyResult<PyQuadParams> {
        entry(slf, "Sim.params", |s| {
            Ok(PyQuadParams {
                inner: s.batch.params(0).clone(),
            })
        })
    }
    /// Threads `step` runs on: the count set (None = every core), capped at the cores this
    /// process may use.
    #[getter]
    fn get_num_threads(slf: &Bound<'_, Self>) -> PyResult<usize> {
        entry(slf, "Sim.num_threads", |s| Ok(s.batch.num_threads()))
    }
    #[setter]
    fn set_num_threads(slf: &Bound<'_, Self>, num_threads: Arg<'_>) -> PyResult<()> {
        let t = threads(slf.py(), num_threads.given())?;
        entry_mut(slf, "Sim.num_threads", |s| {
            s.batch.set_num_threads(t);
            Ok(())
        })
    }

    /// Parameters of instance `i` as a dict.
    fn params_of<'py>(
        slf: &Bound<'py, Self>,
        i: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "Sim.params_of", |s| {
            let i = index(py, "i", i, s.batch.len())?;
            to_dict(py, s.batch.params(i))
        })
    }

    /// Replaces the parameters of the selected instances (all by default; in range and
    /// without repeats); state is kept.
    #[pyo3(signature = (params, env_ids = None))]
    fn set_params(
        slf: &Bound<'_, Self>,
        params: &Bound<'_, PyAny>,
        env_ids: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.set_params", |s| {
            let p = parse(py, Some(params))?;
            let ids = crate::convert::env_ids(py, env_ids, s.batch.len())?;
            if let Some(e) = &ids {
                s.batch.check_env_list(e).py_err(py)?;
            }
            let ids = ids.unwrap_or_else(|| (0..s.batch.len()).collect());
            for i in ids {
                s.batch.set_params(i, &p).py_err(py)?;
            }
            Ok(())
        })
    }

    /// Full state as a dict of fresh float64 arrays: position (n,3) m world, velocity (n,3)
    /// m/s world, rotation (n,3,3) body to world, body_rates (n,3) rad/s body, motor_speeds
    /// (n,4) signed rad/s.
    fn get_state<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry(slf, "Sim.get_state", |s| {
            let d = PyDict::new(py);
            for q in Quantity::ALL {
                d.set_item(q.name(), quantity_array(py, "Sim.get_state", &s.batch, q)?)?;
            }
            Ok(d)
        })
    }

    /// Positions (n,3), m, world frame.
    #[getter]
    fn position<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        entry(slf, "Sim.position", |s| {
            quantity_array(slf.py(), "Sim.position", &s.batch, Quantity::Position)
        })
    }
    /// Velocities (n,3), m/s, world frame.
    #[getter]
    fn velocity<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        entry(slf, "Sim.velocity", |s| {
            quantity_array(slf.py(), "Sim.velocity", &s.batch, Quantity::Velocity)
        })
    }
    /// Rotations (n,3,3), body to world.
    #[getter]
    fn rotation<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        entry(slf, "Sim.rotation", |s| {
            quantity_array(slf.py(), "Sim.rotation", &s.batch, Quantity::Rotation)
        })
    }
    /// Body rates (n,3), rad/s, body frame.
    #[getter]
    fn body_rates<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        entry(slf, "Sim.body_rates", |s| {
            quantity_array(slf.py(), "Sim.body_rates", &s.batch, Quantity::BodyRates)
        })
    }
    /// Motor speeds (n,4), signed rad/s.
    #[getter]
    fn motor_speeds<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        entry(slf, "Sim.motor_speeds", |s| {
            quantity_array(
                slf.py(),
                "Sim.motor_speeds",
                &s.batch,
                Quantity::MotorSpeeds,
            )
        })
    }

    /// Fresh float64 (n,): each instance's battery state of charge in [0, 1] (1 = full).
    /// It drains only with a `battery_capacity`; `reset` refills it.
    #[getter]
    fn battery_charge<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = slf.py();
        entry(slf, "Sim.battery_charge", |s| {
            let mut out = alloc(py, "Sim.battery_charge", s.batch.len(), 0.0)?;
            s.batch.read_charge(&mut out);
            Ok(out.into_pyarray(py))
        })
    }

    /// Fresh float64 (n,): each instance's battery terminal voltage, V, under the load of
    /// its current motor speeds (see docs/conventions.md, "Motors and battery").
    #[getter]
    fn battery_voltage<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let py = slf.py();
        entry(slf, "Sim.battery_voltage", |s| {
            let mut out = alloc(py, "Sim.battery_voltage", s.batch.len(), 0.0)?;
            for (i, v) in out.iter_mut().enumerate() {
                *v = s.batch.battery_voltage(i).0;
            }
            Ok(out.into_pyarray(py))
        })
    }

    /// Sets the battery state of charge of `env_ids` (all by default): `charge` is one
    /// number in [0, 1] or one per selected env. Checked before anything is written.
    #[pyo3(signature = (charge, env_ids = None))]
    fn set_battery_charge(
        slf: &Bound<'_, Self>,
        charge: &Bound<'_, PyAny>,
        env_ids: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.set_battery_charge", |s| {
            let ids = crate::convert::env_ids(py, env_ids, s.batch.len())?;
            if let Some(e) = &ids {
                s.batch.check_env_list(e).py_err(py)?;
            }
            let ids = ids.unwrap_or_else(|| (0..s.batch.len()).collect());
            let values = if charge.is_instance_of::<pyo3::types::PyFloat>()
                || charge.is_instance_of::<pyo3::types::PyInt>()
            {
                vec![number(py, "charge", charge)?; ids.len()]
            } else {
                rows(py, charge, "charge", ids.len(), &[], false)?
            };
            if let Some(bad) = values
                .iter()
                .find(|q| !(q.is_finite() && (0.0..=1.0).contains(*q)))
            {
                return Err(value_error(
                    py,
                    format!("charge: expected a state of charge in [0, 1] (1 = full battery), got {bad}"),
                ));
            }
            for (&i, &q) in ids.iter().zip(&values) {
                s.batch.set_charge(i, q).py_err(py)?;
            }
            Ok(())
        })
    }

    /// Fresh bool (n,): whether each instance's state (position, velocity, rotation, body
    /// rates, motor speeds) is finite. `step` never checks: commands the airframe cannot
    /// follow at a large `dt` diverge to inf and NaN without an error.
    fn finite<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let py = slf.py();
        entry(slf, "Sim.finite", |s| {
            let mut out = alloc(py, "Sim.finite", s.batch.len(), false)?;
            s.batch.finite(&mut out).py_err(py)?;
            Ok(out.into_pyarray(py))
        })
    }

    /// Sets any subset of the state for `env_ids` (all by default). Arrays have one row per
    /// selected env, or a single row that is broadcast. Everything is checked before anything
    /// is written.
    #[pyo3(signature = (position = None, velocity = None, rotation = None, body_rates = None, motor_speeds = None, env_ids = None))]
    #[allow(clippy::too_many_arguments)]
    fn set_state(
        slf: &Bound<'_, Self>,
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        body_rates: Option<&Bound<'_, PyAny>>,
        motor_speeds: Option<&Bound<'_, PyAny>>,
        env_ids: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.set_state", |s| {
            let ids = crate::convert::env_ids(py, env_ids, s.batch.len())?;
            if let Some(e) = &ids {
                s.batch.check_env_list(e).py_err(py)?;
            }
            let k = ids.as_ref().map_or(s.batch.len(), Vec::len);
            let inputs = [position, velocity, rotation, body_rates, motor_speeds];
            let mut staged = Vec::new();
            for (q, obj) in Quantity::ALL.iter().zip(inputs) {
                let Some(obj) = obj.filter(|o| !o.is_none()) else {
                    continue;
                };
                let dims: &[usize] = if *q == Quantity::Rotation {
                    &[3, 3]
                } else {
                    &[q.dim()]
                };
                let v = rows(py, obj, q.name(), k, dims, true)?;
                s.batch.check_write(*q, ids.as_deref(), &v).py_err(py)?;
                staged.push((*q, v));
            }
            for (q, v) in staged {
                s.batch.write(q, ids.as_deref(), &v).py_err(py)?;
            }
            Ok(())
        })
    }

    /// Puts the selected envs (all by default) back to rest at the origin: level, motors at
    /// hover speed, commands at hover, no external force, a full battery.
    #[pyo3(signature = (env_ids = None))]
    fn reset(slf: &Bound<'_, Self>, env_ids: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.reset", |s| {
            let ids = crate::convert::env_ids(py, env_ids, s.batch.len())?;
            if let Some(e) = &ids {
                s.batch.check_env_list(e).py_err(py)?;
            }
            let ids = ids.unwrap_or_else(|| (0..s.batch.len()).collect());
            for i in ids {
                s.batch.reset_env(i).py_err(py)?;
            }
            Ok(())
        })
    }

    /// Holds the signed motor commands `motor_speeds` (n,4) rad/s (clipped to the speed limit)
    /// for `substeps` physics steps of `dt`. The GIL is released while stepping.
    #[pyo3(signature = (motor_speeds, substeps = Arg::Default), text_signature = "(self, motor_speeds, substeps=1)")]
    fn step(
        slf: &Bound<'_, Self>,
        motor_speeds: &Bound<'_, PyAny>,
        substeps: Arg<'_>,
    ) -> PyResult<()> {
        let py = slf.py();
        let substeps = match substeps.given() {
            None => 1,
            Some(v) => integer_in(py, "substeps", v, 1, MAX_SUBSTEPS)? as usize,
        };
        entry_mut(slf, "Sim.step", |s| {
            let n = s.batch.len();
            // A float64 C-contiguous (n, 4) array, the common case, is copied as it is and
            // checked in the same pass, with the GIL held (Python may write it once
            // released); anything else is converted by `rows` first. The commands are then
            // written with the GIL released, by the threads that step them: `cmd` is our own
            // copy.
            let same = c_f64(motor_speeds).filter(|a| a.shape() == [n, 4]);
            if let Some(w) = same.as_ref().and_then(|a| a.as_slice().ok()) {
                let cmd = Finite::copy("motor_speeds", w, &mut s.cmd).py_err(py)?;
                let batch = &mut s.batch;
                return py
                    .detach(|| batch.step_with_finite_commands(cmd, substeps))
                    .py_err(py);
            }
            drop(same);
            s.cmd = rows(py, motor_speeds, "motor_speeds", n, &[4], false)?;
            let (batch, cmd) = (&mut s.batch, &s.cmd);
            py.detach(|| batch.step_with_commands(cmd, substeps))
                .py_err(py)
        })
    }

    /// Sets the world-frame external force (n,3) or (3,), N, held until changed (e.g. wind).
    fn set_external_force(slf: &Bound<'_, Self>, force: &Bound<'_, PyAny>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.set_external_force", |s| {
            let n = s.batch.len();
            let f = rows(py, force, "force", n, &[3], true)?;
            for i in 0..n {
                s.batch
                    .set_external_force(i, [f[3 * i], f[3 * i + 1], f[3 * i + 2]])
                    .py_err(py)?;
            }
            Ok(())
        })
    }

    /// External force (n,3), N, world frame.
    fn external_force<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "Sim.external_force", |s| {
            let n = s.batch.len();
            let mut v = alloc(py, "Sim.external_force", 3 * n, 0.0)?;
            for i in 0..n {
                v[3 * i..3 * i + 3].copy_from_slice(&s.batch.external_force(i));
            }
            Ok(Array::from_shape_vec((n, 3), v)
                .expect("length")
                .into_pyarray(py))
        })
    }

    /// Sets the body-frame external torque (n,3) or (3,), N m, held until changed and added
    /// to the rotors' torque on every physics step; nothing changes when it raises.
    fn set_external_torque(slf: &Bound<'_, Self>, torque: &Bound<'_, PyAny>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Sim.set_external_torque", |s| {
            let n = s.batch.len();
            let t = rows(py, torque, "torque", n, &[3], true)?;
            // Only the call that allocates the torque buffer can fail, before it writes.
            for (i, r) in t.chunks_exact(3).enumerate() {
                s.batch
                    .set_external_torque(i, [r[0], r[1], r[2]])
                    .py_err(py)?;
            }
            Ok(())
        })
    }

    /// External torque (n,3), N m, body frame.
    fn external_torque<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = slf.py();
        entry(slf, "Sim.external_torque", |s| {
            let n = s.batch.len();
            let mut v = alloc(py, "Sim.external_torque", 3 * n, 0.0)?;
            for i in 0..n {
                v[3 * i..3 * i + 3].copy_from_slice(&s.batch.external_torque(i));
            }
            Ok(Array::from_shape_vec((n, 3), v)
                .expect("length")
                .into_pyarray(py))
        })
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        entry(slf, "Sim.__repr__", |s| {
            Ok(format!(
                "Sim(n={}, dt={}, model='{}', integrator='{}')",
                s.batch.len(),
                s.batch.dt(),
                s.batch.model(),
                s.batch.integrator()
            ))
        })
    }
}
