"""Motor mixer: signed motor speeds <-> collective thrust and body torque.

Sign conventions, motor numbering and both layouts follow ``docs/conventions.md``
(paper eqs. 3-14 and 40-42). Every function here is pure numpy and vectorised over
any leading batch shape.

Internally the mixer works with the *rotor thrust* ``u_i = k2 * sigma_i * |w_i| w_i``
(N), where ``sigma = (+1, -1, +1, -1)`` is each motor's flight spin direction. A motor
spinning its flight direction has ``u_i = k2 w_i^2 >= 0``; the feasible set is the
box ``0 <= u_i <= k2 w_max^2``. In these coordinates the map to thrust and torque is
linear, ``(T, tau_x, tau_y, tau_z) = B u``, and the rows of ``B`` are mutually
orthogonal for both layouts, so roll/pitch and yaw requests never change the
collective thrust.

Saturation scheme of :func:`wrench_to_motor_speeds`. A request that the motors can
deliver is reproduced exactly; otherwise, with priorities highest first:

1. Roll/pitch torque. Kept exactly whenever its motor spread fits inside the motor
   range at *some* collective thrust; only when it cannot fit at any thrust is it
   scaled down, keeping its direction.
2. Collective thrust. The requested thrust is clipped to ``[0, 4 k2 w_max^2]`` and
   then moved by the smallest amount that lets the roll/pitch torque fit (together
   with some non-negative fraction of the yaw request). Thrust yields to roll/pitch
   so that attitude control survives at zero or full throttle; otherwise a quad
   commanded to drop or climb at the limit could not level itself.
3. Yaw torque. Scaled by the largest factor in ``[0, 1]`` that fits at that thrust;
   yaw authority is the cheapest to lose, and thrust is never moved for it.

The result depends continuously on the request. Finally the rotor thrusts are clipped
to the box (rounding only), converted to speeds ``|w_i| = sqrt(u_i / k2)`` and given
the signs ``(+, -, +, -)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from quad_gym import _native

#: Flight spin direction of motors 1-4 (+1 counter-clockwise seen from above), as the
#: simulator defines it; read-only because every module shares it.
MOTOR_SPINS = np.array(_native.MOTOR_SPINS)
MOTOR_SPINS.flags.writeable = False

#: Parameter keys a parameter set must give (unless a preset supplies them), and those it
#: may leave out, both as the simulator defines them.
_REQUIRED_KEYS = _native.REQUIRED_PARAM_KEYS
_OPTIONAL_KEYS = _native.OPTIONAL_PARAM_KEYS


@dataclass(frozen=True, eq=False)
class VehicleParams:
    """Physical constants the baselines need, normalised from any accepted source.

    Attributes:
        mass: Vehicle mass M, kg.
        inertia: Body-frame principal moments (I11, I22, I33), kg m^2, shape (3,).
        arm_length: Distance l from the centre of mass to each rotor, m.
        k1: Rotor reaction-torque coefficient, N m s^2 (paper eq. 1).
        k2: Rotor thrust coefficient, N s^2 (paper eq. 2).
        gravity: Gravitational acceleration g, m/s^2.
        max_motor_speed: Largest motor speed magnitude w_max, rad/s.
        layout: ``"plus"`` or ``"x"`` (see ``docs/conventions.md``).
        motor_time_constant: First-order motor lag tau_m, s (0 = none): one float for all
            motors, or a tuple of four (motors 1..4) for motors that lag differently.
        drag: Linear body-frame drag diagonal D, N s/m, shape (3,).
        ground_effect, rotor_radius, rotor_drag: The air effects of ``quad_gym.QuadParams``
            (None: its default), which the baselines ignore.
        motor_scale: Per-motor thrust and torque multipliers of ``quad_gym.QuadParams``
            (None: all 1), which :func:`allocation_matrix` includes.
        thrust_curve, motor_kv, battery_capacity, battery_resistance, battery_ocv,
            power_draw: The motor and battery model of ``quad_gym.QuadParams`` (None: its
            default), which the baselines ignore (their mixer keeps ``k2`` constant).
    """

    mass: float
    inertia: np.ndarray
    arm_length: float
    k1: float
    k2: float
    gravity: float
    max_motor_speed: float
    layout: str
    motor_time_constant: float | tuple[float, float, float, float] = 0.0
    drag: np.ndarray = field(default_factory=lambda: np.zeros(3))
    ground_effect: float | None = None
    rotor_radius: float | None = None
    rotor_drag: tuple[float, float, float] | None = None
    motor_scale: tuple[float, float, float, float] | None = None
    thrust_curve: tuple[float, float] | None = None
    motor_kv: float | None = None
    battery_capacity: float | None = None
    battery_resistance: float | None = None
    battery_ocv: tuple[float, ...] | None = None
    power_draw: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        """Convert fields to floats and arrays, and validate them with the simulator's own
        rules (``quad_gym.QuadParams``), so the baselines accept exactly the airframes the
        simulator does; the simulator's parameters are kept for the derived values."""
        inertia = np.asarray(self.inertia, dtype=np.float64).reshape(-1)
        drag = np.asarray(self.drag, dtype=np.float64).reshape(-1)
        if inertia.shape != (3,) or drag.shape != (3,):
            raise ValueError(
                f"inertia, drag: expected 3 values each, got {inertia.shape}, {drag.shape}"
            )
        # Frozen dataclass: object.__setattr__ is the sanctioned way to normalise.
        object.__setattr__(self, "inertia", inertia)
        object.__setattr__(self, "drag", drag)
        object.__setattr__(self, "layout", str(self.layout).lower())
        for f in fields(self):
            value = getattr(self, f.name)
            # None stands for the core's default only where it is the field's default.
            if f.name in ("inertia", "drag", "layout") or (value is None and f.default is None):
                continue
            vector = {
                "rotor_drag": "3 numbers",
                "motor_scale": "4 numbers",
                "thrust_curve": "2 numbers",
                "battery_ocv": "11 numbers",
                "power_draw": "2 numbers",
            }
            try:
                if f.name == "motor_time_constant" and np.ndim(value) > 0:
                    # Per motor; the core checks the count.
                    value = tuple(float(x) for x in value)
                elif f.name in vector:
                    value = tuple(float(x) for x in value)
                else:
                    value = float(value)
            except (TypeError, ValueError) as error:
                expected = vector.get(f.name, "a number")
                raise type(error)(f"{f.name}: expected {expected}, got {value!r}") from None
            object.__setattr__(self, f.name, value)
        # Raises QuadGymInputError (a ValueError) naming the first bad field.
        object.__setattr__(self, "_core", _native.QuadParams.from_dict(self.to_dict()))

    def hover_speed(self) -> float:
        """Magnitude of each motor's hover speed, rad/s (the simulator's ``hover_speed``)."""
        return self._core.hover_speed()

    def hover_thrust(self) -> float:
        """Collective thrust that balances gravity, M g, N."""
        return self._core.hover_thrust()

    def max_rotor_thrust(self) -> float:
        """Largest thrust of one rotor, k2 w_max^2, N."""
        return self._core.max_rotor_thrust()

    def hover_motor_speeds(self) -> np.ndarray:
        """Signed hover command (+wh, -wh, +wh, -wh), rad/s, shape (4,)."""
        return np.array(self._core.hover_speeds())

    def to_dict(self) -> dict[str, Any]:
        """Plain-Python dict accepted by ``quad_gym.Sim(params=...)``."""
        values = {name: getattr(self, name) for name in _native.PARAM_KEYS}
        values["inertia"] = tuple(float(x) for x in self.inertia)
        values["drag"] = tuple(float(x) for x in self.drag)
        return {k: v for k, v in values.items() if v is not None}

    def replace(self, **changes: Any) -> VehicleParams:
        """Return a copy with some fields changed (e.g. ``mass=1.2``)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(changes)
        return VehicleParams(**values)


def _preset(name: str) -> VehicleParams:
    # Presets live in the Rust core only.
    return as_params(_native.QuadParams.preset(name))


def as_params(params: Any) -> VehicleParams:
    """Normalise vehicle parameters from any accepted source.

    Args:
        params: A :class:`VehicleParams`; a preset name (``"generic"``,
            ``"crazyflie"``); a ``quad_gym.QuadParams`` or any object with the
            attributes ``mass, inertia, arm_length, k1, k2, gravity,
            max_motor_speed, layout`` (``quad_gym._native.REQUIRED_PARAM_KEYS``; the
            optional ones, such as ``motor_time_constant`` and ``drag``, are read when
            present); or a mapping with those keys, optionally with ``preset`` naming a
            base preset that the other keys override.

    Returns:
        The parameters as a frozen :class:`VehicleParams`.

    Raises:
        ValueError: On unknown preset names (``quad_gym.QuadGymInputError``), unknown or
            missing keys, or invalid values.
        TypeError: If ``params`` is none of the accepted kinds.
    """
    if isinstance(params, VehicleParams):
        return params
    if isinstance(params, str):
        return _preset(params)
    if isinstance(params, Mapping):
        values = dict(params)
        unknown = set(values) - {*_native.PARAM_KEYS, "preset"}
        if unknown:
            raise ValueError(
                f"params: unknown keys {sorted(unknown, key=str)}; expected some of "
                f"preset, {', '.join(_native.PARAM_KEYS)}"
            )
        base = values.pop("preset", None)
        if base is not None:
            return _preset(base).replace(**values)
        missing = [key for key in _REQUIRED_KEYS if key not in values]
        if missing:
            raise ValueError(f"params: missing keys {missing} (or give 'preset')")
        return VehicleParams(**values)
    missing = [key for key in _REQUIRED_KEYS if not hasattr(params, key)]
    if missing:
        raise TypeError(
            f"params: expected VehicleParams, QuadParams, a preset name or a dict, "
            f"got {type(params).__name__} without {missing}"
        )
    values = {key: getattr(params, key) for key in _REQUIRED_KEYS}
    for key in _OPTIONAL_KEYS:
        if hasattr(params, key):
            values[key] = getattr(params, key)
    return VehicleParams(**values)


def allocation_matrix(params: Any) -> np.ndarray:
    """Linear map from rotor thrusts to collective thrust and body torque.

    Args:
        params: Vehicle parameters in any form :func:`as_params` accepts.

    Returns:
        ``B`` of shape (4, 4) with ``(T, tau_x, tau_y, tau_z) = B @ u``, where
        ``u_i = k2 sigma_i |w_i| w_i`` is rotor i's thrust in N, T in N, tau in N m.
    """
    return np.array(as_params(params)._core.allocation())


def motor_speeds_to_wrench(motor_speeds: np.ndarray, params: Any) -> tuple[np.ndarray, np.ndarray]:
    """Forward mixer: signed motor speeds to thrust and body torque.

    Args:
        motor_speeds: Signed motor speeds w, rad/s, shape (..., 4).
        params: Vehicle parameters in any form :func:`as_params` accepts.

    Returns:
        ``(thrust, torque)``: collective thrust along +b3 in N, shape (...), and body
        torque in N m, shape (..., 3).
    """
    w = np.asarray(motor_speeds, dtype=np.float64)
    if w.shape[-1:] != (4,):
        raise ValueError(f"motor_speeds: expected shape (..., 4), got {w.shape}")
    p = as_params(params)
    rotor_thrust = p.k2 * MOTOR_SPINS * np.abs(w) * w
    wrench = rotor_thrust @ allocation_matrix(p).T
    return wrench[..., 0], wrench[..., 1:]


def wrench_to_rotor_thrusts(
    thrust: np.ndarray, torque: np.ndarray, params: Any, saturate: bool = True
) -> np.ndarray:
    """Inverse mixer in rotor-thrust coordinates (see the module docstring).

    Args:
        thrust: Desired collective thrust along +b3, N, shape (...).
        torque: Desired body torque, N m, shape (..., 3).
        params: Vehicle parameters in any form :func:`as_params` accepts.
        saturate: Apply the priority scheme of the module docstring. When False the
            exact (possibly infeasible, negative or too large) solution is returned.

    Returns:
        Rotor thrusts ``u``, N, shape (..., 4); within ``[0, k2 w_max^2]`` when
        ``saturate`` is True.
    """
    p = as_params(params)
    thrust = np.asarray(thrust, dtype=np.float64)
    torque = np.asarray(torque, dtype=np.float64)
    if torque.shape[-1:] != (3,):
        raise ValueError(f"torque: expected shape (..., 3), got {torque.shape}")
    shape = np.broadcast_shapes(thrust.shape, torque.shape[:-1])
    thrust = np.broadcast_to(thrust, shape)
    torque = np.broadcast_to(torque, (*shape, 3))
    inverse = np.linalg.inv(allocation_matrix(p))
    collective = thrust[..., None] * inverse[:, 0]
    roll_pitch = torque[..., :2] @ inverse[:, 1:3].T
    yaw = torque[..., 2:3] * inverse[:, 3]
    if not saturate:
        return collective + roll_pitch + yaw

    u_max = p.max_rotor_thrust()
    collective = np.clip(collective, 0.0, u_max)
    spread = roll_pitch.max(axis=-1) - roll_pitch.min(axis=-1)
    scale = np.minimum(1.0, u_max / np.maximum(spread, 1e-300))
    mixed = collective + roll_pitch * scale[..., None]

    # The yaw column of B^-1 is +-Y on the motor pairs (1, 3) and (2, 4), so yaw
    # raises one pair by z = lambda Y and lowers the other by z. With a collective
    # shift s, pair "up" needs s + z in [a_up, b_up] and pair "down" needs s - z in
    # [a_dn, b_dn]; eliminating z in [0, Y] leaves an interval for s (non-empty: the
    # roll/pitch spread fits), from which the s nearest 0 is taken, then the largest z.
    up = (yaw > 0.0) | ((yaw == 0.0) & (inverse[:, 3] > 0.0))
    big = np.where(up, mixed, -np.inf)
    small = np.where(up, mixed, np.inf)
    a_up, b_up = -small.min(axis=-1), u_max - big.max(axis=-1)
    big = np.where(up, -np.inf, mixed)
    small = np.where(up, np.inf, mixed)
    a_dn, b_dn = -small.min(axis=-1), u_max - big.max(axis=-1)
    y_mag = np.abs(yaw).max(axis=-1)
    low = np.maximum.reduce([0.5 * (a_up + a_dn), a_up - y_mag, a_dn])
    high = np.minimum.reduce([0.5 * (b_up + b_dn), b_dn + y_mag, b_up])
    shift = np.clip(0.0, low, np.maximum(low, high))
    lift = np.clip(np.minimum.reduce([b_up - shift, shift - a_dn, y_mag]), 0.0, None)
    yaw_part = np.where(up, 1.0, -1.0) * lift[..., None]
    return np.clip(mixed + shift[..., None] + yaw_part, 0.0, u_max)


def wrench_to_motor_speeds(
    thrust: np.ndarray, torque: np.ndarray, params: Any, saturate: bool = True
) -> np.ndarray:
    """Inverse mixer: desired thrust and body torque to signed motor speeds.

    Args:
        thrust: Desired collective thrust along +b3, N, shape (...).
        torque: Desired body torque, N m, shape (..., 3).
        params: Vehicle parameters in any form :func:`as_params` accepts.
        saturate: Apply the priority scheme of the module docstring (speeds within
            ``[-w_max, w_max]``, each motor in its flight direction). When False the
            exact inverse is returned, reversing a motor if a rotor thrust must be
            negative and exceeding w_max if needed, so that
            ``motor_speeds_to_wrench`` reproduces any request.

    Returns:
        Signed motor speeds, rad/s, shape (..., 4), signs ``(+, -, +, -)`` in flight.
    """
    p = as_params(params)
    u = wrench_to_rotor_thrusts(thrust, torque, p, saturate=saturate)
    return MOTOR_SPINS * np.sign(u) * np.sqrt(np.abs(u) / p.k2)
