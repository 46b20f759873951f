//! `PolicyInterface`: the transforms between the env and a policy network
//! (`quad_learn::Interface`) for numpy batches, so that `train.interface.Interface`, the
//! fast trainer's collector and deployment compute them once, in Rust.

use numpy::ndarray::{Ix1, Ix2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quad_learn::{Acceleration, Interface, Memory, NominalMap};

use crate::convert::{f32_rows, input, number, type_name};
use crate::errors::{entry, type_error, value_error};

/// Rows and columns of a 2-D float array argument.
fn dims(v: &Bound<'_, PyAny>) -> Option<(usize, usize)> {
    let a = v.cast::<numpy::PyUntypedArray>().ok()?;
    match a.shape() {
        [n, d] => Some((*n, *d)),
        _ => None,
    }
}

/// The policy interface of a training config: ``PolicyInterface(settings)`` with
/// ``settings`` the dict ``train.interface.Interface.settings`` writes (the keys of
/// ``Collector``'s ``interface``). Observations are float32 (n, env_dim) with env_dim at
/// least the hover layout's 22 columns; the state is float64 (n, 12) per instance:
/// velocity m/s, error integral m s, acceleration input m/s^2 and thrust axis, world frame.
#[pyclass(name = "PolicyInterface", module = "quad_gym._native", frozen)]
pub struct PyInterface {
    inner: Interface,
}

#[pymethods]
impl PyInterface {
    /// Gain of the external-acceleration estimate's low-pass, per step.
    #[classattr]
    const DISTURBANCE_GAIN: f64 = quad_learn::interface::DISTURBANCE_GAIN;

    /// The fewest env observation columns an interface reads: the hover task's layout.
    #[classattr]
    const MIN_ENV_DIM: usize = quad_learn::interface::MIN_ENV_DIM;

    /// Columns of the per-instance state.
    #[classattr]
    const STATE_WIDTH: usize = Memory::WIDTH;

    #[new]
    fn new(py: Python<'_>, settings: &Bound<'_, PyDict>) -> PyResult<Self> {
        let inner = self::settings(py, settings)?;
        inner
            .validate(quad_learn::interface::MIN_ENV_DIM)
            .map_err(|e| value_error(py, e))?;
        Ok(Self { inner })
    }

    /// Columns appended after the env's.
    #[getter]
    fn extra_dims(&self) -> usize {
        self.inner.extra_dims()
    }

    /// True when observations depend on earlier steps (then ``observe`` returns a state).
    #[getter]
    fn stateful(&self) -> bool {
        self.inner.stateful()
    }

    /// Env observations float32 (n, env_dim) to policy observations float32 (n, env_dim +
    /// extra_dims). ``state``: float64 (n, 12) after the previous observation, or None
    /// (every instance starts an episode); ``starts``: bool (n,), the instances whose
    /// episode starts here (None: none). Returns ``(obs, state)``, the new state a fresh
    /// array (None for a stateless interface).
    #[pyo3(signature = (obs, state=None, starts=None))]
    #[allow(clippy::type_complexity)]
    fn observe<'py>(
        slf: &Bound<'py, Self>,
        obs: &Bound<'py, PyAny>,
        state: Option<&Bound<'py, PyAny>>,
        starts: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyArray2<f32>>, Option<Bound<'py, PyArray2<f64>>>)> {
        let py = slf.py();
        entry(slf, "PolicyInterface.observe", |s| {
            let iface = &s.inner;
            let (n, d) = dims(obs).ok_or_else(|| {
                type_error(
                    py,
                    format!(
                        "obs: expected a float32 (n, env_dim) array, got {}",
                        type_name(obs)
                    ),
                )
            })?;
            let ro = input::<f32, Ix2>(py, "obs", obs, &[n, d])?;
            iface.validate(d).map_err(|e| value_error(py, e))?;
            let raw = ro.as_slice().expect("checked C-contiguous");
            let mut memory = match state {
                None => None,
                Some(v) => {
                    let st = input::<f64, Ix2>(py, "state", v, &[n, Memory::WIDTH])?;
                    let st = st.as_slice().expect("checked C-contiguous");
                    Some(
                        st.chunks(Memory::WIDTH)
                            .map(Memory::from_row)
                            .collect::<Vec<_>>(),
                    )
                }
            };
            let fresh = match starts {
                None => vec![memory.is_none(); n],
                Some(v) => {
                    let f = input::<bool, Ix1>(py, "starts", v, &[n])?;
                    let f = f.as_slice().expect("checked C-contiguous");
                    f.iter().map(|&x| x || memory.is_none()).collect()
                }
            };
            let memory = memory.get_or_insert_with(|| vec![Memory::default(); n]);
            let w = d + iface.extra_dims();
            let mut out = vec![0.0f32; n * w];
            for (i, row) in raw.chunks(d.max(1)).enumerate().take(n) {
                iface.observe(row, &mut memory[i], fresh[i], &mut out[i * w..(i + 1) * w]);
            }
            let state = iface.stateful().then(|| {
                let flat: Vec<f64> = memory.iter().flat_map(|m| m.as_row()).collect();
                numpy::ndarray::Array::from_shape_vec(Ix2(n, Memory::WIDTH), flat)
                    .expect("length is n * WIDTH")
                    .into_pyarray(py)
            });
            Ok((f32_rows(py, &out, w), state))
        })
    }

    /// Policy actions float32 (n, 4) to env actions float32 (n, 4): clipped to the
    /// bounds, then through the nominal airframe to signed rad/s where it maps them.
    fn act<'py>(
        slf: &Bound<'py, Self>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let py = slf.py();
        entry(slf, "PolicyInterface.act", |s| {
            let n = dims(actions).map_or(0, |(n, _)| n);
            let ro = input::<f32, Ix2>(py, "actions", actions, &[n, 4])?;
            let acts = ro.as_slice().expect("checked C-contiguous");
            let mut out = vec![0.0f32; n * 4];
            for (a, o) in acts.chunks(4).zip(out.chunks_mut(4)) {
                s.inner.act(a, o);
            }
            Ok(f32_rows(py, &out, 4))
        })
    }

    /// The training reward's shaping per instance, float64 (n,), for env observations
    /// float32 (n, env_dim): the precision bonus less the heading-hold cost.
    fn shaping<'py>(
        slf: &Bound<'py, Self>,
        obs: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        per_row(slf, "PolicyInterface.shaping", obs, Interface::shaping)
    }

    /// ``psi - heading_target``, rad, float64 (n,), not wrapped, for env observations
    /// float32 (n, env_dim).
    fn heading_error<'py>(
        slf: &Bound<'py, Self>,
        obs: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        per_row(
            slf,
            "PolicyInterface.heading_error",
            obs,
            Interface::heading_error,
        )
    }
}

/// `f` of each row of the env observations `obs`, float32 (n, env_dim), as float64 (n,).
fn per_row<'py>(
    slf: &Bound<'py, PyInterface>,
    method: &'static str,
    obs: &Bound<'py, PyAny>,
    f: fn(&Interface, &[f32]) -> f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let py = slf.py();
    entry(slf, method, |s| {
        let (n, d) = dims(obs).unwrap_or((0, 0));
        let ro = input::<f32, Ix2>(py, "obs", obs, &[n, d])?;
        s.inner.validate(d).map_err(|e| value_error(py, e))?;
        let raw = ro.as_slice().expect("checked C-contiguous");
        let out: Vec<f64> = raw
            .chunks(d.max(1))
            .take(n)
            .map(|r| f(&s.inner, r))
            .collect();
        Ok(out.into_pyarray(py))
    })
}

fn item<'py>(py: Python<'py>, d: &Bound<'py, PyDict>, key: &str) -> PyResult<Bound<'py, PyAny>> {
    d.get_item(key)?
        .ok_or_else(|| value_error(py, format!("interface: missing key {key:?}")))
}

pub(crate) fn real(py: Python<'_>, d: &Bound<'_, PyDict>, key: &str) -> PyResult<f64> {
    let x = number(py, key, &item(py, d, key)?)?;
    if !x.is_finite() {
        return Err(value_error(
            py,
            format!("{key}: expected a finite number, got {x}"),
        ));
    }
    Ok(x)
}

pub(crate) fn flag(py: Python<'_>, d: &Bound<'_, PyDict>, key: &str) -> PyResult<bool> {
    let v = item(py, d, key)?;
    v.extract::<bool>()
        .map_err(|_| type_error(py, format!("{key}: expected a bool, got {}", type_name(&v))))
}

fn four(py: Python<'_>, d: &Bound<'_, PyDict>, key: &str) -> PyResult<[f64; 4]> {
    let v = item(py, d, key)?;
    let xs: Vec<f64> = v.extract().map_err(|_| {
        type_error(
            py,
            format!("{key}: expected 4 numbers, got {}", type_name(&v)),
        )
    })?;
    <[f64; 4]>::try_from(xs.as_slice())
        .map_err(|_| value_error(py, format!("{key}: expected 4 numbers, got {}", xs.len())))
}

fn choice(py: Python<'_>, d: &Bound<'_, PyDict>, key: &str) -> PyResult<Option<String>> {
    let v = item(py, d, key)?;
    if v.is_none() {
        return Ok(None);
    }
    v.extract::<String>().map(Some).map_err(|_| {
        type_error(
            py,
            format!("{key}: expected None or a str, got {}", type_name(&v)),
        )
    })
}

pub(crate) fn settings(py: Python<'_>, d: &Bound<'_, PyDict>) -> PyResult<Interface> {
    let nominal = match choice(py, d, "nominal")?.as_deref() {
        None => None,
        Some("speed") => Some(NominalMap::Speed),
        Some("thrust") => Some(NominalMap::Thrust),
        Some(other) => {
            return Err(value_error(
                py,
                format!("nominal: expected None, 'speed' or 'thrust', got {other:?}"),
            ))
        }
    };
    let acceleration = match choice(py, d, "acceleration")?.as_deref() {
        None => None,
        Some("measured") => Some(Acceleration::Measured),
        Some("external") => Some(Acceleration::External),
        Some(other) => {
            return Err(value_error(
                py,
                format!("acceleration: expected None, 'measured' or 'external', got {other:?}"),
            ))
        }
    };
    let to_f32 = |xs: [f64; 4]| xs.map(|x| x as f32);
    Ok(Interface {
        nominal,
        w_hover: real(py, d, "w_hover")?,
        w_max: real(py, d, "w_max")?,
        spins: four(py, d, "spins")?,
        heading_frame: flag(py, d, "heading_frame")?,
        acceleration,
        thrust_command: flag(py, d, "thrust_command")?,
        k2_over_mass: real(py, d, "k2_over_mass")?,
        gravity: real(py, d, "gravity")?,
        error_integral: real(py, d, "error_integral")?,
        control_dt: real(py, d, "control_dt")?,
        error_clip: real(py, d, "error_clip")?,
        integral_radius: real(py, d, "integral_radius")?,
        target_clip: real(py, d, "target_clip")?,
        precision_bonus: real(py, d, "precision_bonus")?,
        precision_radius: real(py, d, "precision_radius")?,
        heading_hold: real(py, d, "heading_hold")?,
        heading_target: real(py, d, "heading_target")?,
        low: to_f32(four(py, d, "low")?),
        high: to_f32(four(py, d, "high")?),
    })
}
