//! `PpoLearner`: the native PPO update of `quad-learn` on numpy arrays.

use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quad_learn::{ActorCritic, Hyper, Learner, Mlp, Rollout};

use crate::convert::{integer_in, number, shape_str, threads, type_name};
use crate::errors::{entry_mut, type_error, value_error};

/// PPO's update for a tanh MLP actor-critic whose parameters are one flat float32 array.
///
/// ``PpoLearner(actor_sizes, critic_sizes, num_threads=None, eps=1e-5)``: layer widths
/// input first (the critic's last is 1); ``num_threads`` None uses every core. The layout
/// (:attr:`layout`) is torch's ``nn.Linear`` stacks, actor then critic, then the action
/// log standard deviations, so torch tensors can be views of the same array.
#[pyclass(name = "PpoLearner", module = "quad_gym._native")]
pub struct PyPpoLearner {
    learner: Learner,
}

impl PyPpoLearner {
    /// The learner, for rollouts collected natively.
    pub(crate) fn learner_mut(&mut self) -> &mut Learner {
        &mut self.learner
    }
}

fn sizes(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<usize>> {
    let items: Vec<Bound<'_, PyAny>> = v
        .try_iter()
        .map_err(|_| {
            type_error(
                py,
                format!(
                    "{key}: expected a list of layer widths, got {}",
                    type_name(v)
                ),
            )
        })?
        .collect::<PyResult<_>>()?;
    if items.len() < 2 {
        return Err(value_error(
            py,
            format!("{key}: expected at least an input and an output width, got {v}"),
        ));
    }
    items
        .iter()
        .map(|s| integer_in(py, key, s, 1, 1 << 16).map(|s| s as usize))
        .collect()
}

/// A float32 array of `shape` (`None`: any length), named `key` in errors.
fn array<'py, D: numpy::ndarray::Dimension>(
    py: Python<'py>,
    key: &str,
    v: &Bound<'py, PyAny>,
    shape: &[Option<usize>],
) -> PyResult<numpy::PyReadonlyArray<'py, f32, D>> {
    let want = shape
        .iter()
        .map(|d| d.map_or("n".to_string(), |d| d.to_string()))
        .collect::<Vec<_>>()
        .join(", ");
    let want = if shape.len() == 1 {
        format!("({want},)")
    } else {
        format!("({want})")
    };
    let a = v.cast::<numpy::PyArray<f32, D>>().map_err(|_| {
        type_error(
            py,
            format!(
                "{key}: expected a float32 numpy array of shape {want}, got {}",
                type_name(v)
            ),
        )
    })?;
    let got = a.shape();
    if got
        .iter()
        .zip(shape)
        .any(|(g, w)| w.is_some_and(|w| w != *g))
    {
        return Err(value_error(
            py,
            format!("{key}: expected shape {want}, got {}", shape_str(got)),
        ));
    }
    Ok(a.readonly())
}

fn column<'py>(
    py: Python<'py>,
    key: &str,
    v: &Bound<'py, PyAny>,
    n: usize,
) -> PyResult<PyReadonlyArray1<'py, f32>> {
    array(py, key, v, &[Some(n)])
}

fn matrix<'py>(
    py: Python<'py>,
    key: &str,
    v: &Bound<'py, PyAny>,
    cols: usize,
) -> PyResult<PyReadonlyArray2<'py, f32>> {
    array(py, key, v, &[None, Some(cols)])
}

fn finite<'a>(
    py: Python<'_>,
    key: &str,
    s: Result<&'a [f32], numpy::NotContiguousError>,
) -> PyResult<&'a [f32]> {
    let s = s.map_err(|_| {
        value_error(
            py,
            format!("{key}: expected a C-contiguous array; pass np.ascontiguousarray({key})"),
        )
    })?;
    if let Some(i) = s.iter().position(|x| !x.is_finite()) {
        return Err(value_error(
            py,
            format!("{key}: element {i} is {}, not a finite number", s[i]),
        ));
    }
    Ok(s)
}

/// The hyperparameters, each checked and named.
fn hyper(py: Python<'_>, kw: Option<&Bound<'_, PyDict>>) -> PyResult<Hyper> {
    let mut h = Hyper::default();
    let Some(kw) = kw else { return Ok(h) };
    let positive = |key: &str, v: &Bound<'_, PyAny>| -> PyResult<f32> {
        let x = number(py, key, v)?;
        if !(x.is_finite() && x > 0.0) {
            return Err(value_error(
                py,
                format!("{key}: expected a finite number > 0, got {x}"),
            ));
        }
        Ok(x as f32)
    };
    for (k, v) in kw.iter() {
        let key: String = k.extract()?;
        match key.as_str() {
            "learning_rate" => {
                let x = number(py, &key, &v)?;
                if !(x.is_finite() && x >= 0.0) {
                    return Err(value_error(
                        py,
                        format!("{key}: expected a finite number >= 0, got {x}"),
                    ));
                }
                h.learning_rate = x as f32
            }
            "clip_range" => h.clip_range = positive(&key, &v)?,
            "max_grad_norm" => h.max_grad_norm = positive(&key, &v)?,
            "vf_coef" | "ent_coef" => {
                let x = number(py, &key, &v)?;
                if !(x.is_finite() && x >= 0.0) {
                    return Err(value_error(
                        py,
                        format!("{key}: expected a finite number >= 0, got {x}"),
                    ));
                }
                if key == "vf_coef" {
                    h.vf_coef = x as f32
                } else {
                    h.ent_coef = x as f32
                }
            }
            "n_epochs" => h.n_epochs = integer_in(py, &key, &v, 0, 1 << 20)? as usize,
            "batch_size" => h.batch_size = integer_in(py, &key, &v, 1, 1 << 40)? as usize,
            "normalize_advantage" => {
                h.normalize_advantage = v.extract::<bool>().map_err(|_| {
                    type_error(
                        py,
                        format!(
                            "normalize_advantage: expected a bool, got {}",
                            type_name(&v)
                        ),
                    )
                })?
            }
            "target_kl" | "desired_kl" => {
                let x = if v.is_none() {
                    None
                } else {
                    Some(positive(&key, &v)?)
                };
                if key == "target_kl" {
                    h.target_kl = x
                } else {
                    h.desired_kl = x
                }
            }
            _ => {
                return Err(type_error(
                    py,
                    format!(
                        "{key}: not a PpoLearner setting; expected learning_rate, n_epochs, \
                         batch_size, clip_range, ent_coef, vf_coef, max_grad_norm, \
                         normalize_advantage, target_kl or desired_kl"
                    ),
                ))
            }
        }
    }
    Ok(h)
}

/// The rollout arrays of `update` and `loss_and_gradient`, each checked by name.
struct Arrays<'py> {
    obs: PyReadonlyArray2<'py, f32>,
    actions: PyReadonlyArray2<'py, f32>,
    columns: [PyReadonlyArray1<'py, f32>; 3],
}

impl<'py> Arrays<'py> {
    const COLUMNS: [&'static str; 3] = ["logp_old", "advantages", "returns"];

    fn read(py: Python<'py>, net: &ActorCritic, args: [&Bound<'py, PyAny>; 5]) -> PyResult<Self> {
        let [obs, actions, columns @ ..] = args;
        let obs = matrix(py, "obs", obs, net.obs_dim())?;
        let n = obs.shape()[0];
        let actions = matrix(py, "actions", actions, net.act_dim())?;
        if actions.shape()[0] != n {
            return Err(value_error(
                py,
                format!(
                    "actions: expected {n} rows as obs has, got {}",
                    actions.shape()[0]
                ),
            ));
        }
        let [a, b, c] = columns;
        let [ka, kb, kc] = Self::COLUMNS;
        let columns = [
            column(py, ka, a, n)?,
            column(py, kb, b, n)?,
            column(py, kc, c, n)?,
        ];
        Ok(Self {
            obs,
            actions,
            columns,
        })
    }

    fn rollout(&self, py: Python<'_>) -> PyResult<Rollout<'_>> {
        let [a, b, c] = &self.columns;
        let [ka, kb, kc] = Self::COLUMNS;
        Ok(Rollout {
            obs: finite(py, "obs", self.obs.as_slice())?,
            actions: finite(py, "actions", self.actions.as_slice())?,
            logp_old: finite(py, ka, a.as_slice())?,
            advantages: finite(py, kb, b.as_slice())?,
            returns: finite(py, kc, c.as_slice())?,
        })
    }
}

#[pymethods]
impl PyPpoLearner {
    #[new]
    #[pyo3(signature = (actor_sizes, critic_sizes, num_threads = None, eps = None))]
    fn new(
        py: Python<'_>,
        actor_sizes: &Bound<'_, PyAny>,
        critic_sizes: &Bound<'_, PyAny>,
        num_threads: Option<&Bound<'_, PyAny>>,
        eps: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let actor = sizes(py, "actor_sizes", actor_sizes)?;
        let critic = sizes(py, "critic_sizes", critic_sizes)?;
        let net = ActorCritic::new(Mlp::new(&actor), Mlp::new(&critic))
            .map_err(|e| value_error(py, format!("critic_sizes: {e}")))?;
        let requested = threads(py, num_threads)?;
        let cores = quad_sim::pool::available_cores();
        let n_threads = if requested == 0 {
            cores
        } else {
            requested.min(cores)
        };
        let eps = match eps {
            None => 1e-5,
            Some(e) => {
                let x = number(py, "eps", e)?;
                if !(x.is_finite() && x > 0.0) {
                    return Err(value_error(
                        py,
                        format!("eps: expected a finite number > 0, got {x}"),
                    ));
                }
                x as f32
            }
        };
        let learner = Learner::new(net, n_threads, eps)
            .map_err(|e| value_error(py, format!("num_threads: {e}")))?;
        Ok(Self { learner })
    }

    /// Length of the flat parameter array.
    #[getter]
    fn n_params(&self) -> usize {
        self.learner.net().n_params()
    }

    /// Adam steps taken so far.
    #[getter]
    fn steps(&self) -> u64 {
        self.learner.steps()
    }

    /// ``[(name, shape), ...]`` in the flat array's order: ``actor.{l}.weight`` (out, in),
    /// ``actor.{l}.bias`` (out,), the same for ``critic``, then ``log_std`` (act_dim,).
    #[getter]
    fn layout(&self) -> Vec<(String, Vec<usize>)> {
        let net = self.learner.net();
        let mut out = Vec::new();
        for (name, mlp) in [("actor", net.actor()), ("critic", net.critic())] {
            for (l, w) in mlp.sizes().windows(2).enumerate() {
                out.push((format!("{name}.{l}.weight"), vec![w[1], w[0]]));
                out.push((format!("{name}.{l}.bias"), vec![w[1]]));
            }
        }
        out.push(("log_std".into(), vec![net.act_dim()]));
        out
    }

    /// ``n_epochs`` passes of minibatch steps over one rollout of ``n`` rows, rows shuffled
    /// by ``seed``; ``params`` (float32, (n_params,)) is updated in place. ``obs`` (n,
    /// obs_dim), ``actions`` (n, act_dim), ``logp_old``, ``advantages`` and ``returns``
    /// (n,) are float32. Settings as keywords (SB3's meanings). Returns the means over
    /// minibatches of ``policy_loss``, ``value_loss``, ``kl``, ``clip_fraction``, the final
    /// ``learning_rate`` and the count of ``minibatches``. The GIL is released meanwhile.
    #[pyo3(signature = (params, obs, actions, logp_old, advantages, returns, seed = None, **settings))]
    #[allow(clippy::too_many_arguments)]
    fn update<'py>(
        slf: &Bound<'py, Self>,
        params: &Bound<'py, PyAny>,
        obs: &Bound<'py, PyAny>,
        actions: &Bound<'py, PyAny>,
        logp_old: &Bound<'py, PyAny>,
        advantages: &Bound<'py, PyAny>,
        returns: &Bound<'py, PyAny>,
        seed: Option<&Bound<'py, PyAny>>,
        settings: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let h = hyper(py, settings)?;
        let seed = match seed {
            None => 0,
            Some(s) => integer_in(py, "seed", s, 0, i64::MAX)? as u64,
        };
        let stats = entry_mut(slf, "PpoLearner.update", |s| {
            let arrays = Arrays::read(
                py,
                s.learner.net(),
                [obs, actions, logp_old, advantages, returns],
            )?;
            let np_ = s.learner.net().n_params();
            let p = params.cast::<PyArray1<f32>>().map_err(|_| {
                type_error(
                    py,
                    format!(
                        "params: expected a float32 numpy array of shape ({np_},), got {}",
                        type_name(params)
                    ),
                )
            })?;
            if p.shape()[0] != np_ {
                return Err(value_error(
                    py,
                    format!("params: expected shape ({np_},), got ({},)", p.shape()[0]),
                ));
            }
            let mut p = p.try_readwrite().map_err(|_| {
                value_error(
                    py,
                    "params: the array is not writeable or is borrowed elsewhere",
                )
            })?;
            let rollout = arrays.rollout(py)?;
            let p = p
                .as_slice_mut()
                .map_err(|_| value_error(py, "params: expected a C-contiguous array"))?;
            finite(py, "params", Ok(&*p))?;
            let learner = &mut s.learner;
            Ok(py.detach(|| learner.update(p, &rollout, &h, seed)))
        })?;
        let d = PyDict::new(py);
        d.set_item("policy_loss", stats.policy_loss)?;
        d.set_item("value_loss", stats.value_loss)?;
        d.set_item("kl", stats.kl)?;
        d.set_item("clip_fraction", stats.clip_fraction)?;
        d.set_item("learning_rate", f64::from(stats.learning_rate))?;
        d.set_item("minibatches", stats.minibatches)?;
        Ok(d)
    }

    /// The policy's step on ``obs`` (float32, (n, obs_dim)): ``(actions, values, logp)``,
    /// float32 (n, act_dim), (n,), (n,), the actions ``mean + exp(log_std) * noise`` for
    /// ``noise`` standard normal draws (float32, (n, act_dim)); without ``noise``, the mean.
    #[pyo3(signature = (params, obs, noise = None))]
    #[allow(clippy::type_complexity)]
    fn act<'py>(
        slf: &Bound<'py, Self>,
        params: &Bound<'py, PyAny>,
        obs: &Bound<'py, PyAny>,
        noise: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f32>>,
        Bound<'py, PyArray1<f32>>,
    )> {
        let py = slf.py();
        let (actions, values, logp, n, ad) = entry_mut(slf, "PpoLearner.act", |s| {
            let (od, ad) = (s.learner.net().obs_dim(), s.learner.net().act_dim());
            let o = matrix(py, "obs", obs, od)?;
            let n = o.shape()[0];
            let p = column(py, "params", params, s.learner.net().n_params())?;
            let z = match noise {
                None => None,
                Some(z) => {
                    let z = matrix(py, "noise", z, ad)?;
                    if z.shape()[0] != n {
                        return Err(value_error(
                            py,
                            format!("noise: expected {n} rows as obs has, got {}", z.shape()[0]),
                        ));
                    }
                    Some(z)
                }
            };
            let z = match &z {
                None => None,
                Some(z) => Some(finite(py, "noise", z.as_slice())?),
            };
            let (mut actions, mut values, mut logp) =
                (vec![0.0; n * ad], vec![0.0; n], vec![0.0; n]);
            s.learner.act(
                finite(py, "params", p.as_slice())?,
                finite(py, "obs", o.as_slice())?,
                z,
                &mut actions,
                &mut values,
                &mut logp,
            );
            Ok((actions, values, logp, n, ad))
        })?;
        let actions = PyArray1::from_vec(py, actions).reshape([n, ad])?;
        Ok((
            actions,
            PyArray1::from_vec(py, values),
            PyArray1::from_vec(py, logp),
        ))
    }

    /// The loss over all rows as one minibatch and its gradient, float32 (n_params,), for
    /// checking the update against other implementations (arguments as :meth:`update`).
    #[pyo3(signature = (params, obs, actions, logp_old, advantages, returns, **settings))]
    #[allow(clippy::too_many_arguments)]
    fn loss_and_gradient<'py>(
        slf: &Bound<'py, Self>,
        params: &Bound<'py, PyAny>,
        obs: &Bound<'py, PyAny>,
        actions: &Bound<'py, PyAny>,
        logp_old: &Bound<'py, PyAny>,
        advantages: &Bound<'py, PyAny>,
        returns: &Bound<'py, PyAny>,
        settings: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<(f64, Bound<'py, PyArray1<f32>>)> {
        let py = slf.py();
        let h = hyper(py, settings)?;
        let (loss, grad) = entry_mut(slf, "PpoLearner.loss_and_gradient", |s| {
            let arrays = Arrays::read(
                py,
                s.learner.net(),
                [obs, actions, logp_old, advantages, returns],
            )?;
            let p = column(py, "params", params, s.learner.net().n_params())?;
            let p = finite(py, "params", p.as_slice())?;
            let rollout = arrays.rollout(py)?;
            Ok(s.learner.loss_and_gradient(p, &rollout, &h))
        })?;
        Ok((loss, PyArray1::from_vec(py, grad)))
    }
}
