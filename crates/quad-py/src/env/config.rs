//! Config dicts of `VecCore`: parsing a Python dict into an `EnvConfig` (every error names
//! its key: unknown keys and bad values raise ValueError, wrong types TypeError) and the
//! normalized dict `VecCore.config` returns (every key, defaults filled in).

use crate::convert::{floats, integer, name, number, shape_str, type_name};
use crate::errors::{type_error, value_error, IntoPy};
use crate::params::{is_scalar, parse as parse_params, per_motor, to_dict};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyTuple};
use quad_sim::env::{
    ActionMode, DomainRandomization, EnvConfig, GustBurst, ObsNoise, RewardWeights, TaskKind,
    Trajectory, WindKnot,
};
use quad_sim::{Integrator, Model};

fn opt_number(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
    if v.is_none() {
        Ok(None)
    } else {
        number(py, key, v).map(Some)
    }
}

fn boolean(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<bool> {
    if v.is_instance_of::<PyBool>() || type_name(v) == "bool" {
        return v.is_truthy();
    }
    Err(type_error(
        py,
        format!("{key}: expected True or False, got {}", type_name(v)),
    ))
}

fn vec3(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let f = floats(py, v, key)?;
    if f.shape != [3] {
        return Err(value_error(
            py,
            format!(
                "{key}: expected 3 numbers (x, y, z), got shape {}",
                shape_str(&f.shape)
            ),
        ));
    }
    Ok([f.data[0], f.data[1], f.data[2]])
}

fn vec4(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; 4]> {
    let f = floats(py, v, key)?;
    if f.shape != [4] {
        return Err(value_error(
            py,
            format!(
                "{key}: expected 4 numbers, one per motor, got shape {}",
                shape_str(&f.shape)
            ),
        ));
    }
    Ok([f.data[0], f.data[1], f.data[2], f.data[3]])
}

/// A number for all three body axes, or one per axis (roll, pitch, yaw).
fn per_axis(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let f = floats(py, v, key)?;
    match f.shape.as_slice() {
        [] => Ok([f.data[0]; 3]),
        [3] => Ok([f.data[0], f.data[1], f.data[2]]),
        s => Err(value_error(
            py,
            format!(
                "{key}: expected a number or 3 numbers (roll, pitch, yaw), got shape {}",
                shape_str(s)
            ),
        )),
    }
}

fn points(py: Python<'_>, key: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 3]>> {
    let f = floats(py, v, key)?;
    if f.shape.len() != 2 || f.shape[1] != 3 || f.shape[0] == 0 {
        return Err(value_error(
            py,
            format!(
                "{key}: expected a (k, 3) list of positions with k >= 1, got shape {}",
                shape_str(&f.shape)
            ),
        ));
    }
    Ok(f.data.chunks(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// Applies the `(key, value)` pairs of a nested dict through `set`, naming `outer.key`.
fn nested(
    py: Python<'_>,
    outer: &str,
    v: &Bound<'_, PyAny>,
    keys: &[&str],
    mut set: impl FnMut(&str, f64) -> quad_sim::Result<()>,
) -> PyResult<()> {
    let d = v.cast::<PyDict>().map_err(|_| {
        type_error(
            py,
            format!("{outer}: expected a dict or a number, got {}", type_name(v)),
        )
    })?;
    for (k, x) in d.iter() {
        let k: String = k
            .extract()
            .map_err(|_| type_error(py, format!("{outer}: keys must be str")))?;
        if !keys.contains(&k.as_str()) {
            return Err(value_error(
                py,
                format!(
                    "{outer}: unknown key {k:?}; expected any of {}",
                    keys.join(", ")
                ),
            ));
        }
        let x = number(py, &format!("{outer}.{k}"), &x)?;
        set(&k, x).py_err(py)?;
    }
    Ok(())
}

/// Builds an `EnvConfig` from a config dict; every error names its key.
pub(super) fn parse_config(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
) -> PyResult<EnvConfig> {
    let mut cfg = EnvConfig::default();
    let Some(obj) = config.filter(|c| !c.is_none()) else {
        return Ok(cfg);
    };
    let d = obj.cast::<PyDict>().map_err(|_| {
        type_error(
            py,
            format!("config: expected a dict, got {}", type_name(obj)),
        )
    })?;
    // The task first: other keys' defaults depend on it.
    if let Some(t) = d.get_item("task")? {
        cfg.task = name(py, "task", &t)?.parse::<TaskKind>().py_err(py)?;
    }
    for (k, v) in d.iter() {
        let key: String = k.extract().map_err(|_| {
            type_error(
                py,
                format!("config: keys must be str, got {}", type_name(&k)),
            )
        })?;
        let v = &v;
        match key.as_str() {
            "task" => {}
            "params" => cfg.params = parse_params(py, Some(v))?,
            "action_params" => {
                cfg.action_params = if v.is_none() {
                    None
                } else {
                    Some(parse_params(py, Some(v))?)
                }
            }
            "model" => cfg.model = name(py, "model", v)?.parse::<Model>().py_err(py)?,
            "integrator" => {
                cfg.integrator = name(py, "integrator", v)?
                    .parse::<Integrator>()
                    .py_err(py)?
            }
            "control_hz" => cfg.control_hz = number(py, "control_hz", v)?,
            "substeps" => cfg.substeps = integer(py, "substeps", v, 1)? as usize,
            "max_episode_steps" => {
                cfg.max_episode_steps = Some(if v.is_none() {
                    0
                } else {
                    integer(py, "max_episode_steps", v, 0)?
                })
            }
            "action_mode" => {
                cfg.action_mode = name(py, "action_mode", v)?
                    .parse::<ActionMode>()
                    .py_err(py)?
            }
            "max_body_rate" => cfg.action_options.max_body_rate = per_axis(py, "max_body_rate", v)?,
            "rate_gain" => cfg.action_options.rate_gain = per_axis(py, "rate_gain", v)?,
            "max_torque" => {
                cfg.action_options.max_torque = if v.is_none() {
                    None
                } else {
                    Some(per_axis(py, "max_torque", v)?)
                }
            }
            "heading_gain" => cfg.action_options.heading_gain = number(py, "heading_gain", v)?,
            "heading_target" => {
                cfg.action_options.heading_target = number(py, "heading_target", v)?
            }
            "rate_integral_gain" => {
                cfg.action_options.rate_integral_gain = per_axis(py, "rate_integral_gain", v)?
            }
            "target" => cfg.target = vec3(py, "target", v)?,
            "init_pos_range" => cfg.init_pos_range = opt_number(py, "init_pos_range", v)?,
            "init_vel_range" => cfg.init_vel_range = opt_number(py, "init_vel_range", v)?,
            "init_tilt_deg" => cfg.init_tilt_deg = opt_number(py, "init_tilt_deg", v)?,
            "init_rate_range" => cfg.init_rate_range = opt_number(py, "init_rate_range", v)?,
            "waypoints" => {
                cfg.waypoints = if v.is_none() {
                    None
                } else {
                    Some(points(py, "waypoints", v)?)
                }
            }
            "num_waypoints" => cfg.num_waypoints = integer(py, "num_waypoints", v, 1)? as usize,
            "waypoint_range" => cfg.waypoint_range = number(py, "waypoint_range", v)?,
            "waypoint_radius" => cfg.waypoint_radius = number(py, "waypoint_radius", v)?,
            "success_radius" => cfg.success_radius = number(py, "success_radius", v)?,
            "trajectory" => {
                cfg.track.trajectory = name(py, "trajectory", v)?
                    .parse::<Trajectory>()
                    .py_err(py)?
            }
            "trajectory_period" => cfg.track.period = number(py, "trajectory_period", v)?,
            "trajectory_size" => cfg.track.size = number(py, "trajectory_size", v)?,
            "lookahead" => {
                let f = floats(py, v, "lookahead")?;
                if f.shape.len() != 1 {
                    return Err(value_error(
                        py,
                        format!(
                            "lookahead: expected a list of times in s, e.g. [0.1, 0.2, 0.5], \
                             got shape {}",
                            shape_str(&f.shape)
                        ),
                    ));
                }
                cfg.track.lookahead = f.data;
            }
            "track_success_rms" => cfg.track.success_rms = number(py, "track_success_rms", v)?,
            "takeoff_height" => cfg.landing.height = number(py, "takeoff_height", v)?,
            "climb_time" => cfg.landing.climb_time = number(py, "climb_time", v)?,
            "hold_time" => cfg.landing.hold_time = number(py, "hold_time", v)?,
            "land_time" => cfg.landing.land_time = number(py, "land_time", v)?,
            "landing_speed" => cfg.landing.landing_speed = number(py, "landing_speed", v)?,
            "landing_crash_speed" => {
                cfg.landing.crash_speed = number(py, "landing_crash_speed", v)?
            }
            "landing_radius" => cfg.landing.radius = number(py, "landing_radius", v)?,
            "reward" => {
                if !v.is_none() {
                    let mut w = RewardWeights::default();
                    nested(py, "reward", v, &RewardWeights::KEYS, |k, x| w.set(k, x))?;
                    cfg.reward = w;
                }
            }
            "max_tilt_deg" => cfg.max_tilt_deg = number(py, "max_tilt_deg", v)?,
            "max_distance" => cfg.max_distance = number(py, "max_distance", v)?,
            "ground" => cfg.ground = boolean(py, "ground", v)?,
            "domain_randomization" => {
                cfg.domain_randomization = if v.is_none() {
                    DomainRandomization::default()
                } else if v.is_instance_of::<PyDict>() {
                    let mut dr = DomainRandomization::default();
                    nested(
                        py,
                        "domain_randomization",
                        v,
                        &DomainRandomization::KEYS,
                        |k, x| dr.set(k, x),
                    )?;
                    dr
                } else {
                    DomainRandomization::uniform(number(py, "domain_randomization", v)?)
                }
            }
            "motor_time_constant" => {
                let key = "motor_time_constant";
                cfg.motor_time_constant = if v.is_none() {
                    None
                } else if is_scalar(v) {
                    Some([number(py, key, v)?; 4])
                } else {
                    Some(vec4(py, key, v)?)
                }
            }
            "motor_scale" => {
                cfg.motor_scale = if v.is_none() {
                    None
                } else {
                    Some(vec4(py, "motor_scale", v)?)
                }
            }
            "wind_speed" => cfg.wind_speed = range(py, v, "wind_speed", "a speed")?,
            "gust_std" => cfg.gust_std = number(py, "gust_std", v)?,
            "gust_tau" => cfg.gust_tau = number(py, "gust_tau", v)?,
            "wind_coefficient" => cfg.wind_coefficient = number(py, "wind_coefficient", v)?,
            "wind_schedule" => cfg.wind_schedule = super::timed::wind_schedule(py, v)?,
            "gust_bursts" => cfg.gust_bursts = super::timed::gust_bursts(py, v)?,
            "obs_noise" => {
                cfg.obs_noise = if v.is_none() {
                    ObsNoise::default()
                } else if v.is_instance_of::<PyDict>() {
                    let mut n = ObsNoise::default();
                    nested(py, "obs_noise", v, &ObsNoise::KEYS, |k, x| n.set(k, x))?;
                    n
                } else {
                    ObsNoise::uniform(number(py, "obs_noise", v)?)
                }
            }
            "action_delay" => {
                (cfg.action_delay_min, cfg.action_delay) = delay_range(py, "action_delay", v)?;
            }
            "setpoint_delay" => {
                (cfg.setpoint_delay_min, cfg.setpoint_delay) =
                    delay_range(py, "setpoint_delay", v)?;
            }
            "obs_delay" => cfg.obs_delay = integer(py, "obs_delay", v, 0)? as usize,
            "battery_charge" => {
                cfg.battery_charge = range(py, v, "battery_charge", "a state of charge")?
            }
            _ => {
                return Err(value_error(
                    py,
                    format!(
                        "config: unknown key {key:?}; expected any of {}",
                        EnvConfig::KEYS.join(", ")
                    ),
                ))
            }
        }
    }
    cfg.validate().py_err(py)?;
    Ok(cfg)
}

/// The normalized config as a dict: every key, defaults filled in (round-trips through the
/// constructor).
pub(super) fn config_dict<'py>(py: Python<'py>, c: &EnvConfig) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("task", c.task.name())?;
    d.set_item("params", to_dict(py, &c.params)?)?;
    d.set_item("model", c.model.name())?;
    d.set_item("integrator", c.integrator.name())?;
    d.set_item("control_hz", c.control_hz)?;
    d.set_item("substeps", c.substeps)?;
    d.set_item("max_episode_steps", c.max_episode_steps_resolved())?;
    d.set_item("action_mode", c.action_mode.name())?;
    let a = &c.action_options;
    d.set_item("max_body_rate", PyTuple::new(py, a.max_body_rate)?)?;
    d.set_item("rate_gain", PyTuple::new(py, a.rate_gain)?)?;
    let max_torque = a.max_torque_resolved(&c.effective_params());
    d.set_item("max_torque", PyTuple::new(py, max_torque)?)?;
    d.set_item("heading_gain", a.heading_gain)?;
    d.set_item("heading_target", a.heading_target)?;
    d.set_item(
        "rate_integral_gain",
        PyTuple::new(py, a.rate_integral_gain)?,
    )?;
    d.set_item("target", PyTuple::new(py, c.target)?)?;
    d.set_item("init_pos_range", c.init_pos_range_resolved())?;
    d.set_item("init_vel_range", c.init_vel_range_resolved())?;
    d.set_item("init_tilt_deg", c.init_tilt_deg_resolved())?;
    d.set_item("init_rate_range", c.init_rate_range_resolved())?;
    match &c.waypoints {
        Some(w) => d.set_item(
            "waypoints",
            w.iter().map(|p| p.to_vec()).collect::<Vec<_>>(),
        )?,
        None => d.set_item("waypoints", py.None())?,
    }
    d.set_item("num_waypoints", c.num_waypoints)?;
    d.set_item("waypoint_range", c.waypoint_range)?;
    d.set_item("waypoint_radius", c.waypoint_radius)?;
    d.set_item("success_radius", c.success_radius)?;
    d.set_item("trajectory", c.track.trajectory.name())?;
    d.set_item("trajectory_period", c.track.period)?;
    d.set_item("trajectory_size", c.track.size)?;
    d.set_item("lookahead", c.track.lookahead.clone())?;
    d.set_item("track_success_rms", c.track.success_rms)?;
    let l = &c.landing;
    d.set_item("takeoff_height", l.height)?;
    d.set_item("climb_time", l.climb_time)?;
    d.set_item("hold_time", l.hold_time)?;
    d.set_item("land_time", l.land_time)?;
    d.set_item("landing_speed", l.landing_speed)?;
    d.set_item("landing_crash_speed", l.crash_speed)?;
    d.set_item("landing_radius", l.radius)?;
    let r = PyDict::new(py);
    for (k, v) in RewardWeights::KEYS.iter().zip(c.reward.values()) {
        r.set_item(k, v)?;
    }
    d.set_item("reward", r)?;
    d.set_item("max_tilt_deg", c.max_tilt_deg)?;
    d.set_item("max_distance", c.max_distance)?;
    d.set_item("ground", c.ground)?;
    if c.domain_randomization.enabled() {
        let r = PyDict::new(py);
        for (k, v) in DomainRandomization::KEYS
            .iter()
            .zip(c.domain_randomization.values())
        {
            r.set_item(k, v)?;
        }
        d.set_item("domain_randomization", r)?;
    } else {
        d.set_item("domain_randomization", py.None())?;
    }
    match c.motor_time_constant {
        Some(tau) => d.set_item("motor_time_constant", per_motor(py, tau, true)?)?,
        None => d.set_item("motor_time_constant", py.None())?,
    }
    d.set_item("motor_scale", c.motor_scale.map(|s| s.to_vec()))?;
    match &c.action_params {
        Some(p) => d.set_item("action_params", to_dict(py, p)?)?,
        None => d.set_item("action_params", py.None())?,
    }
    set_range(&d, "wind_speed", c.wind_speed)?;
    d.set_item("gust_std", c.gust_std)?;
    d.set_item("gust_tau", c.gust_tau)?;
    d.set_item("wind_coefficient", c.wind_coefficient)?;
    d.set_item(
        "wind_schedule",
        c.wind_schedule
            .iter()
            .map(|k: &WindKnot| (k.time, k.wind.to_vec()))
            .collect::<Vec<_>>(),
    )?;
    d.set_item(
        "gust_bursts",
        c.gust_bursts
            .iter()
            .map(|b: &GustBurst| (b.start, b.duration, b.std))
            .collect::<Vec<_>>(),
    )?;
    let n = c.obs_noise.values();
    if n.iter().all(|&x| x == n[0]) {
        d.set_item("obs_noise", n[0])?;
    } else {
        let r = PyDict::new(py);
        for (k, v) in ObsNoise::KEYS.iter().zip(n) {
            r.set_item(k, v)?;
        }
        d.set_item("obs_noise", r)?;
    }
    set_delay(&d, "setpoint_delay", c.setpoint_delay_min, c.setpoint_delay)?;
    set_delay(&d, "action_delay", c.action_delay_min, c.action_delay)?;
    d.set_item("obs_delay", c.obs_delay)?;
    set_range(&d, "battery_charge", c.battery_charge)?;
    Ok(d)
}

/// A number, or a `(lo, hi)` range of them, of key `key` (`what` names the number in the
/// error); a number `x` is the range `(x, x)`.
fn range(py: Python<'_>, v: &Bound<'_, PyAny>, key: &str, what: &str) -> PyResult<[f64; 2]> {
    let f = floats(py, v, key)?;
    match f.shape.as_slice() {
        [] => Ok([f.data[0], f.data[0]]),
        [2] => Ok([f.data[0], f.data[1]]),
        s => Err(value_error(
            py,
            format!(
                "{key}: expected {what} or a (lo, hi) range, got shape {}",
                shape_str(s)
            ),
        )),
    }
}

/// Puts the range `[lo, hi]` under `key` in `d`: the number when `lo == hi`, else the pair.
fn set_range(d: &Bound<'_, PyDict>, key: &str, [lo, hi]: [f64; 2]) -> PyResult<()> {
    if lo == hi {
        d.set_item(key, lo)
    } else {
        d.set_item(key, PyTuple::new(d.py(), [lo, hi])?)
    }
}

/// Key `key` of `d`: the delay `hi`, or the range `(lo, hi)` it was given as (`delay_range`).
fn set_delay(d: &Bound<'_, PyDict>, key: &str, lo: Option<usize>, hi: usize) -> PyResult<()> {
    match lo {
        Some(lo) => d.set_item(key, PyTuple::new(d.py(), [lo, hi])?),
        None => d.set_item(key, hi),
    }
}

/// Key `key` (`action_delay`, `setpoint_delay`): a number of steps, or a `(lo, hi)` range of
/// them drawn per episode (returned as `(Some(lo), hi)`).
fn delay_range(
    py: Python<'_>,
    key: &str,
    v: &Bound<'_, PyAny>,
) -> PyResult<(Option<usize>, usize)> {
    if v.is_instance_of::<PyTuple>() || v.is_instance_of::<PyList>() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        if items.len() != 2 {
            return Err(value_error(
                py,
                format!(
                    "{key}: expected a number of steps or a (lo, hi) range, got {} values",
                    items.len()
                ),
            ));
        }
        let lo = integer(py, key, &items[0], 0)? as usize;
        let hi = integer(py, key, &items[1], 0)? as usize;
        return Ok((Some(lo), hi));
    }
    Ok((None, integer(py, key, v, 0)? as usize))
}
