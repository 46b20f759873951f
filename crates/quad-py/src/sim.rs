//! `quad_gym.Sim`: raw access to a `QuadBatch` for validation and power users (no task, no
//! reward). See docs/sim-api.md.

use crate::convert::{c_f64, rows};
use crate::errors::{guard, value_error, IntoPy};
use crate::params::{parse, to_dict, PyQuadParams};
use numpy::ndarray::Array;
use numpy::{IntoPyArray, PyArray2, PyArray3, PyUntypedArrayMethods};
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

fn quantity_array<'py>(py: Python<'py>, b: &QuadBatch, q: Quantity) -> Bound<'py, PyAny> {
    let n = b.len();
    let mut v = vec![0.0; n * q.dim()];
    b.read(q, &mut v);
    if q == Quantity::Rotation {
        let a = Array::from_shape_vec((n, 3, 3), v).expect("length matches");
        let arr: Bound<'py, PyArray3<f64>> = a.into_pyarray(py);
        arr.into_any()
    } else {
        let a = Array::from_shape_vec((n, q.dim()), v).expect("length matches");
        let arr: Bound<'py, PyArray2<f64>> = a.into_pyarray(py);
        arr.into_any()
    }
}

const QUANTITIES: [Quantity; 5] = [
    Quantity::Position,
    Quantity::Velocity,
    Quantity::Rotation,
    Quantity::BodyRates,
    Quantity::MotorSpeeds,
];

#[pymethods]
impl PySim {
    #[new]
    #[pyo3(signature = (params = None, n = 1, dt = 0.002, model = "rigid", integrator = "euler", num_threads = None))]
    fn new(
        py: Python<'_>,
        params: Option<&Bound<'_, PyAny>>,
        n: i64,
        dt: f64,
        model: &str,
        integrator: &str,
        num_threads: Option<i64>,
    ) -> PyResult<Self> {
        let p = parse(py, params)?;
        if n < 1 {
            return Err(value_error(
                py,
                format!("n: expected at least 1 quadcopter, got {n}"),
            ));
        }
        let threads = match num_threads {
            None => 0,
            Some(t) if t >= 1 => t as usize,
            Some(t) => {
                return Err(value_error(
                    py,
                    format!("num_threads: expected None or >= 1, got {t}"),
                ))
            }
        };
        let model: Model = model.parse().py_err(py)?;
        let integ: Integrator = integrator.parse().py_err(py)?;
        let batch = guard(py, || {
            QuadBatch::new(&p, n as usize, dt, model, integ, threads).py_err(py)
        })?;
        let cmd = vec![0.0; 4 * batch.len()];
        Ok(Self { batch, cmd })
    }

    /// Number of quadcopters.
    #[getter]
    fn n(&self) -> usize {
        self.batch.len()
    }
    /// Physics step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.batch.dt()
    }
    /// Simulated time since construction, s.
    #[getter]
    fn time(&self) -> f64 {
        self.batch.time()
    }
    /// "rigid" or "seed".
    #[getter]
    fn model(&self) -> &'static str {
        self.batch.model().name()
    }
    /// "euler" or "rk4".
    #[getter]
    fn integrator(&self) -> &'static str {
        self.batch.integrator().name()
    }
    /// Parameters of instance 0 (all instances unless changed with `set_params`).
    #[getter]
    fn params(&self) -> PyQuadParams {
        PyQuadParams {
            inner: self.batch.params(0).clone(),
        }
    }
    /// Threads `step` runs on: the count set (None = every core), capped at the cores this
    /// process may use.
    #[getter]
    fn get_num_threads(&self) -> usize {
        self.batch.num_threads()
    }
    #[setter]
    fn set_num_threads(&mut self, py: Python<'_>, t: Option<i64>) -> PyResult<()> {
        match t {
            None => self.batch.set_num_threads(0),
            Some(t) if t >= 1 => self.batch.set_num_threads(t as usize),
            Some(t) => {
                return Err(value_error(
                    py,
                    format!("num_threads: expected None or >= 1, got {t}"),
                ))
            }
        }
        Ok(())
    }

    /// Parameters of instance `i` as a dict.
    fn params_of<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyDict>> {
        if i >= self.batch.len() {
            return Err(value_error(
                py,
                format!("i: expected an index in 0..{}, got {i}", self.batch.len()),
            ));
        }
        to_dict(py, self.batch.params(i))
    }

    /// Replaces the parameters of the selected instances (all by default); state is kept.
    #[pyo3(signature = (params, env_ids = None))]
    fn set_params(
        &mut self,
        py: Python<'_>,
        params: &Bound<'_, PyAny>,
        env_ids: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let p = parse(py, Some(params))?;
        let ids = crate::convert::env_ids(py, env_ids, self.batch.len())?
            .unwrap_or_else(|| (0..self.batch.len()).collect());
        for i in ids {
            self.batch.set_params(i, &p).py_err(py)?;
        }
        Ok(())
    }

    /// Full state as a dict of fresh float64 arrays: position (n,3) m world, velocity (n,3)
    /// m/s world, rotation (n,3,3) body to world, body_rates (n,3) rad/s body, motor_speeds
    /// (n,4) signed rad/s.
    fn get_state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for q in QUANTITIES {
            d.set_item(q.name(), quantity_array(py, &self.batch, q))?;
        }
        Ok(d)
    }

    /// Positions (n,3), m, world frame.
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        quantity_array(py, &self.batch, Quantity::Position)
    }
    /// Velocities (n,3), m/s, world frame.
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        quantity_array(py, &self.batch, Quantity::Velocity)
    }
    /// Rotations (n,3,3), body to world.
    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        quantity_array(py, &self.batch, Quantity::Rotation)
    }
    /// Body rates (n,3), rad/s, body frame.
    #[getter]
    fn body_rates<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        quantity_array(py, &self.batch, Quantity::BodyRates)
    }
    /// Motor speeds (n,4), signed rad/s.
    #[getter]
    fn motor_speeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        quantity_array(py, &self.batch, Quantity::MotorSpeeds)
    }

    /// Sets any subset of the state for `env_ids` (all by default). Arrays have one row per
    /// selected env, or a single row that is broadcast. Everything is checked before anything
    /// is written.
    #[pyo3(signature = (position = None, velocity = None, rotation = None, body_rates = None, motor_speeds = None, env_ids = None))]
    #[allow(clippy::too_many_arguments)]
    fn set_state(
        &mut self,
        py: Python<'_>,
        position: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        body_rates: Option<&Bound<'_, PyAny>>,
        motor_speeds: Option<&Bound<'_, PyAny>>,
        env_ids: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let ids = crate::convert::env_ids(py, env_ids, self.batch.len())?;
        if let Some(e) = &ids {
            self.batch.check_env_list(e).py_err(py)?;
        }
        let k = ids.as_ref().map_or(self.batch.len(), Vec::len);
        let inputs = [position, velocity, rotation, body_rates, motor_speeds];
        let mut staged = Vec::new();
        for (q, obj) in QUANTITIES.iter().zip(inputs) {
            let Some(obj) = obj.filter(|o| !o.is_none()) else {
                continue;
            };
            let dims: &[usize] = if *q == Quantity::Rotation {
                &[3, 3]
            } else {
                &[q.dim()]
            };
            let v = rows(py, obj, q.name(), k, dims, true)?;
            self.batch.check_write(*q, ids.as_deref(), &v).py_err(py)?;
            staged.push((*q, v));
        }
        for (q, v) in staged {
            self.batch.write(q, ids.as_deref(), &v).py_err(py)?;
        }
        Ok(())
    }

    /// Puts the selected envs (all by default) back to rest at the origin: level, motors at
    /// hover speed, commands at hover, no external force.
    #[pyo3(signature = (env_ids = None))]
    fn reset(&mut self, py: Python<'_>, env_ids: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let ids = crate::convert::env_ids(py, env_ids, self.batch.len())?
            .unwrap_or_else(|| (0..self.batch.len()).collect());
        self.batch.check_env_list(&ids).py_err(py)?;
        for i in ids {
            self.batch.reset_env(i).py_err(py)?;
        }
        Ok(())
    }

    /// Holds the signed motor commands `motor_speeds` (n,4) rad/s (clipped to the speed limit)
    /// for `substeps` physics steps of `dt`. The GIL is released while stepping.
    #[pyo3(signature = (motor_speeds, substeps = 1))]
    fn step(
        &mut self,
        py: Python<'_>,
        motor_speeds: &Bound<'_, PyAny>,
        substeps: i64,
    ) -> PyResult<()> {
        if !(1..=1_000_000).contains(&substeps) {
            return Err(value_error(
                py,
                format!("substeps: expected an integer in 1..=1000000, got {substeps}"),
            ));
        }
        let n = self.batch.len();
        let substeps = substeps as usize;
        // A float64 C-contiguous (n, 4) array, the common case, is copied as it is and
        // checked in the same pass, with the GIL held (Python may write it once released);
        // anything else is converted by `rows` first. The commands are then written with the
        // GIL released, by the threads that step them: `cmd` is our own copy.
        let same = c_f64(motor_speeds).filter(|a| a.shape() == [n, 4]);
        if let Some(w) = same.as_ref().and_then(|a| a.as_slice().ok()) {
            let cmd = Finite::copy("motor_speeds", w, &mut self.cmd).py_err(py)?;
            let batch = &mut self.batch;
            return guard(py, || {
                py.detach(|| batch.step_with_finite_commands(cmd, substeps))
                    .py_err(py)
            });
        }
        drop(same);
        self.cmd = rows(py, motor_speeds, "motor_speeds", n, &[4], false)?;
        let (batch, cmd) = (&mut self.batch, &self.cmd);
        guard(py, || {
            py.detach(|| batch.step_with_commands(cmd, substeps))
                .py_err(py)
        })
    }

    /// Sets the world-frame external force (n,3) or (3,), N, held until changed (e.g. wind).
    fn set_external_force(&mut self, py: Python<'_>, force: &Bound<'_, PyAny>) -> PyResult<()> {
        let n = self.batch.len();
        let f = rows(py, force, "force", n, &[3], true)?;
        for i in 0..n {
            self.batch
                .set_external_force(i, [f[3 * i], f[3 * i + 1], f[3 * i + 2]])
                .py_err(py)?;
        }
        Ok(())
    }

    /// External force (n,3), N, world frame.
    fn external_force<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let n = self.batch.len();
        let v: Vec<f64> = (0..n).flat_map(|i| self.batch.external_force(i)).collect();
        Array::from_shape_vec((n, 3), v)
            .expect("length")
            .into_pyarray(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "Sim(n={}, dt={}, model='{}', integrator='{}')",
            self.batch.len(),
            self.batch.dt(),
            self.batch.model(),
            self.batch.integrator()
        )
    }
}
