//! `Collector`: PPO rollouts of a `VecCore` by a `PpoLearner` policy, collected in Rust
//! (`quad_learn::rollout`), for the fast trainer.

use numpy::ndarray::{Ix1, Ix2};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyReadwriteArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quad_learn::{BatchEnv, Buffers, Collector, Normalizer, RunningMeanStd};
use quad_sim::env::{AutoReset, InfoRows, StepInfo, StepOut, VecEnvCore};

use crate::convert::{f32_rows, input, integer_in, number, type_name};
use crate::env::PyVecCore;
use crate::errors::{entry_mut, type_error, value_error};
use crate::interface::{flag, real, settings};
use crate::learn::PyPpoLearner;

/// A `VecEnvCore` as `quad_learn`'s batch env; `info` is scratch for the success flags.
struct CoreEnv<'a> {
    core: &'a mut VecEnvCore,
    info: &'a mut StepInfo,
}

impl BatchEnv for CoreEnv<'_> {
    fn num_envs(&self) -> usize {
        self.core.num_envs()
    }

    fn obs_dim(&self) -> usize {
        self.core.obs_dim()
    }

    fn step(
        &mut self,
        actions: &[f32],
        obs: &mut [f32],
        reward: &mut [f64],
        terminated: &mut [bool],
        truncated: &mut [bool],
    ) -> Result<(), String> {
        self.core
            .step(actions, StepOut::new(obs, reward, terminated, truncated))
            .map_err(|e| e.to_string())
    }

    fn final_obs(&mut self, out: &mut [f32]) -> Result<(), String> {
        self.core.final_obs(out).map_err(|e| e.to_string())
    }

    fn success(&mut self, out: &mut [bool]) -> Result<(), String> {
        self.core
            .write_info(InfoRows::of(self.info))
            .map_err(|e| e.to_string())?;
        out.copy_from_slice(&self.info.success);
        Ok(())
    }
}

/// The rollout state of the fast trainer: the policy interface, the observation and return
/// normalisation and the action noise's generator.
///
/// ``Collector(num_envs, env_dim, interface, normalize, gamma, gae_lambda, seed)``:
/// ``interface`` a dict of ``train.interface.Interface``'s settings (keys as its
/// attributes: ``nominal`` None, "speed" or "thrust"; ``w_hover``, ``w_max`` rad/s;
/// ``spins``; ``heading_frame``; ``acceleration`` None, "measured" or "external";
/// ``k2_over_mass``; ``gravity``; ``error_integral``; ``control_dt`` s; ``error_clip``;
/// ``integral_radius``; ``target_clip`` m; ``precision_bonus``; ``precision_radius``; ``heading_hold``;
/// ``heading_target`` rad; ``low`` and ``high``, the action bounds), ``normalize`` None or a dict of ``VecNormalize``'s settings
/// (``norm_obs``, ``norm_reward``, ``gamma``, ``clip_obs``, ``clip_reward``, ``epsilon``).
#[pyclass(name = "Collector", module = "quad_gym._native")]
pub struct PyCollector {
    inner: Collector,
    n: usize,
    env_dim: usize,
    info: StepInfo,
}

fn normalizer(
    py: Python<'_>,
    d: Option<&Bound<'_, PyDict>>,
    n: usize,
    dim: usize,
) -> PyResult<Normalizer> {
    let mut norm = Normalizer {
        obs: None,
        ret: None,
        returns: vec![0.0; n],
        gamma: 0.99,
        clip_obs: f64::INFINITY,
        clip_reward: f64::INFINITY,
        epsilon: 1e-8,
    };
    let Some(d) = d else { return Ok(norm) };
    if flag(py, d, "norm_obs")? {
        norm.obs = Some(RunningMeanStd::new(dim));
    }
    if flag(py, d, "norm_reward")? {
        norm.ret = Some(RunningMeanStd::new(1));
    }
    norm.gamma = real(py, d, "gamma")?;
    norm.clip_obs = real(py, d, "clip_obs")?;
    norm.clip_reward = real(py, d, "clip_reward")?;
    norm.epsilon = real(py, d, "epsilon")?;
    Ok(norm)
}

/// A writable float32 C-contiguous array of `len` values, named `key` in errors.
fn buffer<'py>(
    py: Python<'py>,
    key: &str,
    a: &Bound<'py, PyAny>,
    len: usize,
) -> PyResult<PyReadwriteArrayDyn<'py, f32>> {
    let arr = a.cast::<PyArrayDyn<f32>>().map_err(|_| {
        type_error(
            py,
            format!(
                "{key}: expected a float32 numpy array, got {}",
                type_name(a)
            ),
        )
    })?;
    let bad = || {
        value_error(
            py,
            format!("{key}: expected a writable C-contiguous array of {len} values"),
        )
    };
    if arr.len() != len || !arr.is_c_contiguous() {
        return Err(bad());
    }
    arr.try_readwrite().map_err(|_| bad())
}

#[pymethods]
impl PyCollector {
    #[new]
    #[pyo3(signature = (num_envs, env_dim, interface, normalize, gamma, gae_lambda, seed))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        num_envs: &Bound<'_, PyAny>,
        env_dim: &Bound<'_, PyAny>,
        interface: &Bound<'_, PyDict>,
        normalize: Option<&Bound<'_, PyDict>>,
        gamma: f64,
        gae_lambda: f64,
        seed: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let n = integer_in(py, "num_envs", num_envs, 1, 1 << 24)? as usize;
        let env_dim = integer_in(py, "env_dim", env_dim, 1, 1 << 10)? as usize;
        let seed = integer_in(py, "seed", seed, 0, i64::MAX)? as u64;
        let iface = settings(py, interface)?;
        let dim = env_dim + iface.extra_dims();
        let norm = normalizer(py, normalize, n, dim)?;
        let inner = Collector::new(
            iface,
            norm,
            n,
            env_dim,
            gamma as f32,
            gae_lambda as f32,
            seed,
        )
        .map_err(|e| value_error(py, e))?;
        Ok(Self {
            inner,
            n,
            env_dim,
            info: StepInfo {
                success: vec![false; n],
                crashed: vec![false; n],
                distance: vec![0.0; n],
                waypoint_index: vec![0; n],
                episode_step: vec![0; n],
                reset: vec![false; n],
            },
        })
    }

    /// Policy observation width.
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// The current normalised policy observations, a fresh float32 (num_envs, dim) array.
    #[getter]
    fn obs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f32>> {
        f32_rows(py, self.inner.observations(), self.inner.dim())
    }

    /// Every instance starts an episode with ``obs``, float32 (num_envs, env_dim), just
    /// reset: returns the normalised policy observations (num_envs, dim).
    fn start<'py>(
        slf: &Bound<'py, Self>,
        obs: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let py = slf.py();
        entry_mut(slf, "Collector.start", |s| {
            let ro = input::<f32, Ix2>(py, "obs", obs, &[s.n, s.env_dim])?;
            let raw = ro.as_slice().expect("checked C-contiguous");
            let d = s.inner.dim();
            let out = s.inner.start(raw).map_err(|e| value_error(py, e))?;
            Ok(f32_rows(py, out, d))
        })
    }

    /// One step of ``core`` for policy actions float32 (num_envs, 4): ``(obs, rewards,
    /// dones, cut, final_obs)`` as ``train.rollout.Stepper.step`` returns them.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        slf: &Bound<'py, Self>,
        core: &Bound<'py, PyVecCore>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f32>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray2<f32>>,
    )> {
        let py = slf.py();
        let mut c = core
            .try_borrow_mut()
            .map_err(|_| value_error(py, "core: in use"))?;
        entry_mut(slf, "Collector.step", |s| {
            let ro = input::<f32, Ix2>(py, "actions", actions, &[s.n, 4])?;
            let acts = ro.as_slice().expect("checked C-contiguous");
            let d = s.inner.dim();
            let mut env = CoreEnv {
                core: c.core_mut(),
                info: &mut s.info,
            };
            let step = s
                .inner
                .step(&mut env, acts)
                .map_err(|e| value_error(py, e))?;
            let cut: Vec<i64> = step.cut.iter().map(|&i| i as i64).collect();
            Ok((
                f32_rows(py, step.obs, d),
                step.rewards.to_vec().into_pyarray(py),
                step.dones.to_vec().into_pyarray(py),
                cut.into_pyarray(py),
                f32_rows(py, step.final_obs, d),
            ))
        })
    }

    /// One rollout of ``steps`` steps of ``core`` by ``learner``'s stochastic policy
    /// (``params``) into float32 buffers (written in place, step-major): ``obs`` (steps,
    /// num_envs, dim), ``actions`` (steps, num_envs, 4), and ``logp``, ``values``,
    /// ``rewards``, ``starts``, ``advantages``, ``returns`` (steps, num_envs). The GIL is
    /// released while it runs.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (core, learner, params, steps, obs, actions, logp, values, rewards, starts, advantages, returns))]
    fn collect(
        slf: &Bound<'_, Self>,
        core: &Bound<'_, PyVecCore>,
        learner: &Bound<'_, PyPpoLearner>,
        params: &Bound<'_, PyAny>,
        steps: &Bound<'_, PyAny>,
        obs: &Bound<'_, PyAny>,
        actions: &Bound<'_, PyAny>,
        logp: &Bound<'_, PyAny>,
        values: &Bound<'_, PyAny>,
        rewards: &Bound<'_, PyAny>,
        starts: &Bound<'_, PyAny>,
        advantages: &Bound<'_, PyAny>,
        returns: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let py = slf.py();
        let mut c = core
            .try_borrow_mut()
            .map_err(|_| value_error(py, "core: in use"))?;
        if c.core_mut().autoreset() != AutoReset::SameStep {
            return Err(value_error(
                py,
                "core: expected a VecCore with autoreset='same_step'",
            ));
        }
        let mut l = learner
            .try_borrow_mut()
            .map_err(|_| value_error(py, "learner: in use"))?;
        entry_mut(slf, "Collector.collect", |s| {
            let steps = integer_in(py, "steps", steps, 1, 1 << 20)? as usize;
            let (n, d) = (s.n, s.inner.dim());
            let r = steps * n;
            let n_params = l.learner_mut().net().n_params();
            let pro = input::<f32, Ix1>(py, "params", params, &[n_params])?;
            let params = pro.as_slice().expect("checked C-contiguous");
            let mut arrays = [
                buffer(py, "obs", obs, r * d)?,
                buffer(py, "actions", actions, r * 4)?,
                buffer(py, "logp", logp, r)?,
                buffer(py, "values", values, r)?,
                buffer(py, "rewards", rewards, r)?,
                buffer(py, "starts", starts, r)?,
                buffer(py, "advantages", advantages, r)?,
                buffer(py, "returns", returns, r)?,
            ];
            let mut slices = arrays
                .iter_mut()
                .map(|a| a.as_slice_mut().expect("checked contiguous"));
            let mut next = || slices.next().expect("eight buffers");
            let mut buf = Buffers {
                obs: next(),
                actions: next(),
                logp: next(),
                values: next(),
                rewards: next(),
                starts: next(),
                advantages: next(),
                returns: next(),
            };
            let inner = &mut s.inner;
            let mut env = CoreEnv {
                core: c.core_mut(),
                info: &mut s.info,
            };
            let learner = l.learner_mut();
            py.detach(|| inner.collect(&mut env, learner, params, steps, &mut buf))
                .map_err(|e| value_error(py, e))
        })
    }

    /// The episodes that ended since the last call: ``(returns, lengths, successes)``
    /// arrays (float64, int64, bool).
    #[allow(clippy::type_complexity)]
    fn finished<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<bool>>,
    )> {
        let py = slf.py();
        entry_mut(slf, "Collector.finished", |s| {
            let eps = s.inner.take_finished();
            Ok((
                eps.iter()
                    .map(|e| e.ret)
                    .collect::<Vec<_>>()
                    .into_pyarray(py),
                eps.iter()
                    .map(|e| e.length as i64)
                    .collect::<Vec<_>>()
                    .into_pyarray(py),
                eps.iter()
                    .map(|e| e.success)
                    .collect::<Vec<_>>()
                    .into_pyarray(py),
            ))
        })
    }

    /// The normalisation state as fresh arrays: ``obs_mean``, ``obs_var`` (dim,),
    /// ``obs_count``, ``ret_mean``, ``ret_var`` (1,), ``ret_count`` (absent when not
    /// normalised), ``returns`` (num_envs,).
    fn stats<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        entry_mut(slf, "Collector.stats", |s| {
            let norm = s.inner.normalizer();
            let d = PyDict::new(py);
            for (name, rms) in [("obs", &norm.obs), ("ret", &norm.ret)] {
                if let Some(rms) = rms {
                    d.set_item(format!("{name}_mean"), rms.mean.clone().into_pyarray(py))?;
                    d.set_item(format!("{name}_var"), rms.var.clone().into_pyarray(py))?;
                    d.set_item(format!("{name}_count"), rms.count)?;
                }
            }
            d.set_item("returns", norm.returns.clone().into_pyarray(py))?;
            Ok(d)
        })
    }

    /// Sets the normalisation state from a dict of :meth:`stats`'s keys (those given).
    fn set_stats(slf: &Bound<'_, Self>, stats: &Bound<'_, PyDict>) -> PyResult<()> {
        let py = slf.py();
        entry_mut(slf, "Collector.set_stats", |s| {
            let n = s.n;
            let norm = s.inner.normalizer_mut();
            for (key, v) in stats.iter() {
                let key: String = key.extract()?;
                let vector = |want: usize| -> PyResult<Vec<f64>> {
                    let xs: Vec<f64> = v.extract().map_err(|_| {
                        type_error(
                            py,
                            format!("{key}: expected numbers, got {}", type_name(&v)),
                        )
                    })?;
                    if xs.len() != want || xs.iter().any(|x| !x.is_finite()) {
                        return Err(value_error(
                            py,
                            format!("{key}: expected {want} finite numbers, got {}", xs.len()),
                        ));
                    }
                    Ok(xs)
                };
                let (rms, field) = match key.split_once('_') {
                    Some(("obs", f)) => (norm.obs.as_mut(), f.to_string()),
                    Some(("ret", f)) => (norm.ret.as_mut(), f.to_string()),
                    _ if key == "returns" => {
                        norm.returns = vector(n)?;
                        continue;
                    }
                    _ => {
                        return Err(value_error(
                            py,
                            format!(
                                "{key}: not a statistic; expected obs_mean, obs_var, \
                                     obs_count, ret_mean, ret_var, ret_count or returns"
                            ),
                        ))
                    }
                };
                let Some(rms) = rms else {
                    return Err(value_error(
                        py,
                        format!("{key}: that statistic is not kept"),
                    ));
                };
                match field.as_str() {
                    "mean" => rms.mean = vector(rms.mean.len())?,
                    "var" => rms.var = vector(rms.var.len())?,
                    "count" => rms.count = number(py, &key, &v)?,
                    _ => return Err(value_error(py, format!("{key}: not a statistic"))),
                }
            }
            Ok(())
        })
    }
}
