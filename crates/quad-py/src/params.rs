//! `quad_gym.QuadParams`: the airframe parameters, and parsing of the forms Python callers
//! may pass (`"generic"`, a `QuadParams`, a dict).

use crate::convert::{name, number, type_name, Arg};
use crate::errors::{guard, type_error, value_error, IntoPy};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyString, PyTuple};
use quad_sim::{Layout, QuadParams};

/// Keys of `QuadParams::KEYS` a parameter set must give when no preset supplies them.
pub fn required_keys() -> Vec<&'static str> {
    QuadParams::KEYS
        .into_iter()
        .filter(|k| !QuadParams::OPTIONAL_KEYS.contains(k))
        .collect()
}

/// Physical parameters of one quadcopter (SI units; see docs/conventions.md).
///
/// Construct from a preset and overrides: `QuadParams("crazyflie", mass=0.03)`, or with
/// `QuadParams.preset(name)` / `QuadParams.from_dict(d)`.
#[pyclass(name = "QuadParams", module = "quad_gym", eq)]
#[derive(Clone, PartialEq)]
pub struct PyQuadParams {
    pub inner: QuadParams,
}

/// `N` numbers for key `key` from a sequence or array; `what` says what is expected.
fn numbers<const N: usize>(
    py: Python<'_>,
    key: &str,
    v: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<[f64; N]> {
    if v.is_instance_of::<PyString>() {
        return Err(type_error(py, format!("{key}: expected {what}, got str")));
    }
    let xs: Vec<f64> = v
        .extract()
        .or_else(|_| v.call_method0("tolist").and_then(|l| l.extract()))
        .map_err(|_| type_error(py, format!("{key}: expected {what}")))?;
    xs.try_into().map_err(|xs: Vec<f64>| {
        value_error(py, format!("{key}: expected {what}, got {}", xs.len()))
    })
}

/// True for what a key taking one number or a sequence reads as one number: anything
/// without a length (a str is reported as "expected a number").
pub fn is_scalar(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyString>() || v.len().is_err()
}

/// Per-motor values `v` as Python gets them back: one float when all four motors share it
/// (the scalar form), else the four values, a list when `list` and a tuple otherwise.
pub fn per_motor<'py>(py: Python<'py>, v: [f64; 4], list: bool) -> PyResult<Bound<'py, PyAny>> {
    Ok(if v.iter().all(|&x| x == v[0]) {
        PyFloat::new(py, v[0]).into_any()
    } else if list {
        PyList::new(py, v)?.into_any()
    } else {
        PyTuple::new(py, v)?.into_any()
    })
}

fn set_key(py: Python<'_>, p: &mut QuadParams, key: &str, v: &Bound<'_, PyAny>) -> PyResult<()> {
    let f = |v: &Bound<'_, PyAny>| -> PyResult<f64> { number(py, key, v) };
    let f3 = |v: &Bound<'_, PyAny>| numbers::<3>(py, key, v, "3 numbers");
    let f4 = |v: &Bound<'_, PyAny>| numbers::<4>(py, key, v, "4 numbers, one per motor");
    match key {
        "mass" => p.mass = f(v)?,
        "inertia" => p.inertia = f3(v)?,
        "arm_length" => p.arm_length = f(v)?,
        "k1" => p.k1 = f(v)?,
        "k2" => p.k2 = f(v)?,
        "gravity" => p.gravity = f(v)?,
        "max_motor_speed" => p.max_motor_speed = f(v)?,
        "motor_time_constant" => {
            p.motor_time_constant = if is_scalar(v) { [f(v)?; 4] } else { f4(v)? }
        }
        "drag" => p.drag = f3(v)?,
        "ground_effect" => p.ground_effect = f(v)?,
        "rotor_radius" => p.rotor_radius = f(v)?,
        "rotor_drag" => p.rotor_drag = f3(v)?,
        "motor_scale" => p.motor_scale = f4(v)?,
        "thrust_curve" => p.thrust_curve = numbers::<2>(py, key, v, "2 numbers (c1, c2)")?,
        "motor_kv" => p.motor_kv = f(v)?,
        "battery_capacity" => p.battery_capacity = f(v)?,
        "battery_resistance" => p.battery_resistance = f(v)?,
        "battery_ocv" => {
            p.battery_ocv = numbers::<11>(
                py,
                key,
                v,
                "11 numbers, the open-circuit voltage at charge 0, 0.1, ..., 1",
            )?
        }
        "power_draw" => p.power_draw = numbers::<2>(py, key, v, "2 numbers (P0, kappa)")?,
        "layout" => {
            let s: String = v
                .extract()
                .map_err(|_| type_error(py, "layout: expected 'plus' or 'x'"))?;
            p.layout = s.parse::<Layout>().py_err(py)?;
        }
        _ => {
            return Err(value_error(
                py,
                format!(
                    "params: unknown key {key:?}; expected one of preset, {}",
                    QuadParams::KEYS.join(", ")
                ),
            ))
        }
    }
    Ok(())
}

/// Builds parameters from a dict (`preset` plus field overrides) and validates them.
pub fn from_dict(py: Python<'_>, d: &Bound<'_, PyDict>) -> PyResult<QuadParams> {
    let mut p = match d.get_item("preset")? {
        Some(name) => {
            let name: String = name
                .extract()
                .map_err(|_| type_error(py, "preset: expected a preset name"))?;
            QuadParams::preset(&name).py_err(py)?
        }
        None => QuadParams::generic(),
    };
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| type_error(py, "params: dict keys must be strings"))?;
        if key != "preset" {
            set_key(py, &mut p, &key, &v)?;
        }
    }
    p.validate().py_err(py)?;
    Ok(p)
}

/// Accepts a preset name, a `QuadParams`, a dict or `None` (generic).
pub fn parse(py: Python<'_>, obj: Option<&Bound<'_, PyAny>>) -> PyResult<QuadParams> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(QuadParams::generic());
    };
    if let Ok(name) = obj.extract::<String>() {
        return QuadParams::preset(&name).py_err(py);
    }
    if let Ok(p) = obj.extract::<PyQuadParams>() {
        p.inner.validate().py_err(py)?;
        return Ok(p.inner);
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        return from_dict(py, d);
    }
    Err(type_error(
        py,
        format!(
            "params: expected a preset name ({}), a QuadParams or a dict, got {}",
            QuadParams::PRESETS.join(", "),
            obj.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ),
    ))
}

/// The dict form of `p` (round-trips through `from_dict`).
pub fn to_dict<'py>(py: Python<'py>, p: &QuadParams) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("mass", p.mass)?;
    d.set_item("inertia", p.inertia.to_vec())?;
    d.set_item("arm_length", p.arm_length)?;
    d.set_item("k1", p.k1)?;
    d.set_item("k2", p.k2)?;
    d.set_item("gravity", p.gravity)?;
    d.set_item("max_motor_speed", p.max_motor_speed)?;
    d.set_item(
        "motor_time_constant",
        per_motor(py, p.motor_time_constant, true)?,
    )?;
    d.set_item("drag", p.drag.to_vec())?;
    d.set_item("layout", p.layout.name())?;
    d.set_item("ground_effect", p.ground_effect)?;
    d.set_item("rotor_radius", p.rotor_radius)?;
    d.set_item("rotor_drag", p.rotor_drag.to_vec())?;
    d.set_item("motor_scale", p.motor_scale.to_vec())?;
    d.set_item("thrust_curve", p.thrust_curve.to_vec())?;
    d.set_item("motor_kv", p.motor_kv)?;
    d.set_item("battery_capacity", p.battery_capacity)?;
    d.set_item("battery_resistance", p.battery_resistance)?;
    d.set_item("battery_ocv", p.battery_ocv.to_vec())?;
    d.set_item("power_draw", p.power_draw.to_vec())?;
    Ok(d)
}

#[pymethods]
impl PyQuadParams {
    #[new]
    #[pyo3(signature = (preset = Arg::Default, **overrides), text_signature = "(preset='generic', **overrides)")]
    fn new(
        py: Python<'_>,
        preset: Arg<'_>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        guard(py, || {
            let preset = preset
                .given()
                .map_or(Ok("generic".into()), |v| name(py, "preset", v))?;
            let mut p = QuadParams::preset(&preset).py_err(py)?;
            if let Some(d) = overrides {
                for (k, v) in d.iter() {
                    let key: String = k.extract()?;
                    set_key(py, &mut p, &key, &v)?;
                }
            }
            p.validate().py_err(py)?;
            Ok(Self { inner: p })
        })
    }

    /// A preset by name: "generic" (1 kg, 0.23 m arms, plus layout), "crazyflie",
    /// "crazyflie_aero" (the Crazyflie with its ground effect and rotor drag on) or
    /// "crazyflie_full" (those, its thrust curve, voltage cap and battery too).
    #[staticmethod]
    #[pyo3(signature = (name))]
    fn preset(py: Python<'_>, name: &Bound<'_, PyAny>) -> PyResult<Self> {
        let name = crate::convert::name(py, "name", name)?;
        Ok(Self {
            inner: QuadParams::preset(&name).py_err(py)?,
        })
    }

    /// Names of the presets.
    #[staticmethod]
    fn presets() -> Vec<&'static str> {
        QuadParams::PRESETS.to_vec()
    }

    /// From a dict of fields, optionally with a base `"preset"`.
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = d.cast::<PyDict>().map_err(|_| {
            type_error(
                py,
                format!("d: expected a dict of parameters, got {}", type_name(d)),
            )
        })?;
        guard(py, || {
            Ok(Self {
                inner: from_dict(py, d)?,
            })
        })
    }

    /// The fields as a dict (inertia and drag as lists).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        to_dict(py, &self.inner)
    }

    /// Raises ValueError naming the first invalid field.
    fn validate(&self, py: Python<'_>) -> PyResult<()> {
        self.inner.validate().py_err(py)
    }

    /// Motor speed magnitude that carries the weight, rad/s.
    fn hover_speed(&self) -> f64 {
        self.inner.hover_speed()
    }

    /// Signed hover speeds (+wh, -wh, +wh, -wh), rad/s.
    fn hover_speeds(&self) -> [f64; 4] {
        self.inner.hover_speeds()
    }

    /// Thrust needed to hover, N.
    fn hover_thrust(&self) -> f64 {
        self.inner.hover_thrust()
    }

    /// Largest thrust of one rotor, at max_motor_speed, N.
    fn max_rotor_thrust(&self) -> f64 {
        self.inner.max_rotor_thrust()
    }

    /// Maximum total thrust over weight.
    fn thrust_to_weight(&self) -> f64 {
        self.inner.thrust_to_weight()
    }

    /// Rows (T, tau_x, tau_y, tau_z) per unit s_i = |w_i| w_i, columns motors 1..4.
    fn mixer(&self) -> [[f64; 4]; 4] {
        self.inner.mixer()
    }

    /// Rows (T, tau_x, tau_y, tau_z) per unit rotor thrust u_i = k2 sigma_i |w_i| w_i (N),
    /// sigma = MOTOR_SPINS, columns motors 1..4: `mixer()` with column i over k2 sigma_i.
    fn allocation(&self) -> [[f64; 4]; 4] {
        self.inner.allocation()
    }

    /// Mass, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// Body inertia diagonal (I11, I22, I33), kg m^2.
    #[getter]
    fn inertia(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.inner.inertia;
        (a, b, c)
    }
    /// Arm length l, m.
    #[getter]
    fn arm_length(&self) -> f64 {
        self.inner.arm_length
    }
    /// Reaction torque coefficient k1, N m s^2.
    #[getter]
    fn k1(&self) -> f64 {
        self.inner.k1
    }
    /// Thrust coefficient k2, N s^2.
    #[getter]
    fn k2(&self) -> f64 {
        self.inner.k2
    }
    /// Gravity g, m/s^2.
    #[getter]
    fn gravity(&self) -> f64 {
        self.inner.gravity
    }
    /// Motor speed limit, rad/s.
    #[getter]
    fn max_motor_speed(&self) -> f64 {
        self.inner.max_motor_speed
    }
    /// First-order motor time constant, s (0 = none): one float when the four motors share
    /// it, else a tuple of four (motors 1..4).
    #[getter]
    fn motor_time_constant<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        per_motor(py, self.inner.motor_time_constant, false)
    }
    /// Linear body drag (d1, d2, d3), N s/m.
    #[getter]
    fn drag(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.inner.drag;
        (a, b, c)
    }
    /// Motor layout, "plus" or "x".
    #[getter]
    fn layout(&self) -> &'static str {
        self.inner.layout.name()
    }
    /// Ground-effect strength k (1 = Cheeseman-Bennett, 0 = off).
    #[getter]
    fn ground_effect(&self) -> f64 {
        self.inner.ground_effect
    }
    /// Rotor radius R, m (the ground effect's length scale).
    #[getter]
    fn rotor_radius(&self) -> f64 {
        self.inner.rotor_radius
    }
    /// Rotor drag (c1, c2, c3), N s/m per rad/s of summed rotor speed (0 = off).
    #[getter]
    fn rotor_drag(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.inner.rotor_drag;
        (a, b, c)
    }
    /// Per-motor thrust and torque multipliers (1 = nominal rotor).
    #[getter]
    fn motor_scale(&self) -> (f64, f64, f64, f64) {
        let [a, b, c, d] = self.inner.motor_scale;
        (a, b, c, d)
    }
    /// Thrust gain of the ground effect at height z (m) over z = 0.
    fn ground_effect_gain(&self, z: f64) -> f64 {
        self.inner.ground_effect_gain(z)
    }
    /// Thrust-curve shape (c1, c2): coefficients times (1 + c1 x + c2 x^2) / (1 + c1 + c2),
    /// x = |w| / max_motor_speed ((0, 0) = constant).
    #[getter]
    fn thrust_curve(&self) -> (f64, f64) {
        let [a, b] = self.inner.thrust_curve;
        (a, b)
    }
    /// Motor speed per volt of the voltage cap, rad/s/V (0 = no cap).
    #[getter]
    fn motor_kv(&self) -> f64 {
        self.inner.motor_kv
    }
    /// Battery charge when full, C (A s; 0 = never drains).
    #[getter]
    fn battery_capacity(&self) -> f64 {
        self.inner.battery_capacity
    }
    /// Battery internal resistance, ohm (0 = no sag under load).
    #[getter]
    fn battery_resistance(&self) -> f64 {
        self.inner.battery_resistance
    }
    /// Open-circuit voltage at states of charge 0, 0.1, ..., 1, V (11 values).
    #[getter]
    fn battery_ocv(&self) -> Vec<f64> {
        self.inner.battery_ocv.to_vec()
    }
    /// Electrical power (P0, kappa): P = P0 + kappa * total rotor thrust, W and W/N.
    #[getter]
    fn power_draw(&self) -> (f64, f64) {
        let [a, b] = self.inner.power_draw;
        (a, b)
    }
    /// Thrust of one nominal rotor at speed w (rad/s), N, with the thrust curve.
    fn rotor_thrust(&self, w: f64) -> f64 {
        self.inner.rotor_thrust(w)
    }
    /// Largest motor speed magnitude at supply voltage v (V), rad/s.
    fn reachable_speed(&self, v: f64) -> f64 {
        self.inner.reachable_speed(v)
    }
    /// (terminal voltage V, current A) of the battery at state of charge `charge` with the
    /// rotors at signed speeds `motor_speeds` (4 values, rad/s).
    fn battery_voltage(&self, charge: f64, motor_speeds: [f64; 4]) -> (f64, f64) {
        self.inner.battery_voltage(charge, motor_speeds)
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        let t = p.motor_time_constant;
        let tau = if t.iter().all(|&x| x == t[0]) {
            format!("{}", t[0])
        } else {
            format!("{t:?}")
        };
        format!(
            "QuadParams(mass={}, inertia={:?}, arm_length={}, k1={:e}, k2={:e}, gravity={}, max_motor_speed={}, motor_time_constant={tau}, drag={:?}, layout='{}', ground_effect={}, rotor_radius={}, rotor_drag={:?}, motor_scale={:?}, thrust_curve={:?}, motor_kv={}, battery_capacity={}, battery_resistance={}, battery_ocv={:?}, power_draw={:?})",
            p.mass, p.inertia, p.arm_length, p.k1, p.k2, p.gravity, p.max_motor_speed,
            p.drag, p.layout, p.ground_effect, p.rotor_radius, p.rotor_drag,
            p.motor_scale, p.thrust_curve, p.motor_kv, p.battery_capacity, p.battery_resistance,
            p.battery_ocv, p.power_draw
        )
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let py = slf.py();
        let cls = py.get_type::<PyQuadParams>();
        let d = to_dict(py, &slf.borrow().inner)?;
        Ok((cls.getattr("from_dict")?, (d,)))
    }
}
