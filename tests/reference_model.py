"""Independent NumPy/SciPy reference of the quadcopter equations of motion.

Implements docs/conventions.md ("Equations of motion") without sharing code with the
Rust core, so that tests can compare ``quad_gym.Sim`` against it. The state of one
quadcopter is a flat float64 vector of length 22:

======  =====================  ==========================================
index   quantity               unit / frame
======  =====================  ==========================================
0:3     position ``p``         m, world
3:6     velocity ``v``         m/s, world
6:15    rotation ``R``         body -> world, row-major ``R.reshape(9)``
15:18   body rates ``Omega``   rad/s, body (theta, beta, alpha)
18:22   motor speeds ``w``     rad/s, signed (+ = counter-clockwise from above)
======  =====================  ==========================================

The attitude is integrated as a plain 3x3 matrix ODE ``dR/dt = R hat(Omega)`` with a
tight-tolerance DOP853 and is never re-projected onto SO(3); the orthonormality error
of the result is reported instead, so that it bounds the reference's own error.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

STATE_SIZE = 22
P = slice(0, 3)
V = slice(3, 6)
R = slice(6, 15)
OMEGA = slice(15, 18)
W = slice(18, 22)

#: Thrust sign of each motor along b3 (paper eqs. 3-6): motors 1, 3 push up for w > 0.
THRUST_SIGN = np.array([1.0, -1.0, 1.0, -1.0])

_C = 1.0 / math.sqrt(2.0)
#: Motor positions in body coordinates divided by the arm length (conventions.md, Motors).
ARMS = {
    "plus": np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]),
    "x": np.array([[_C, _C, 0.0], [-_C, _C, 0.0], [-_C, -_C, 0.0], [_C, -_C, 0.0]]),
}

_FIELDS = (
    "mass",
    "inertia",
    "arm_length",
    "k1",
    "k2",
    "gravity",
    "max_motor_speed",
    "motor_time_constant",
    "drag",
    "layout",
    "ground_effect",
    "rotor_radius",
    "rotor_drag",
    "motor_scale",
)


@dataclass(frozen=True)
class RefParams:
    """Physical parameters, in SI units, as in ``quad_gym.QuadParams``."""

    mass: float
    inertia: np.ndarray
    arm_length: float
    k1: float
    k2: float
    gravity: float
    max_motor_speed: float
    motor_time_constant: float | np.ndarray = 0.0
    drag: np.ndarray = field(default_factory=lambda: np.zeros(3))
    layout: str = "plus"
    ground_effect: float = 0.0
    rotor_radius: float = 0.1
    rotor_drag: np.ndarray = field(default_factory=lambda: np.zeros(3))
    motor_scale: np.ndarray = field(default_factory=lambda: np.ones(4))

    def hover_speed(self) -> float:
        """Magnitude of each motor's hover speed, rad/s: ``sqrt(M g / (4 k2))``."""
        return math.sqrt(self.mass * self.gravity / (4.0 * self.k2))


def _lags(tau: Any) -> float | np.ndarray:
    """A motor time constant as given (s): one float for all motors, or four (motors 1..4)."""
    if tau is None:
        return 0.0
    if np.ndim(tau) == 0:
        return float(tau)
    return np.asarray(tau, dtype=np.float64).reshape(4)


def as_params(params: Any) -> RefParams:
    """Build :class:`RefParams` from a dict or an object with the documented attributes.

    Args:
        params: a mapping with the keys of ``QuadParams.to_dict()`` or any object with
            attributes ``mass, inertia, arm_length, k1, k2, gravity, max_motor_speed``
            and optionally ``motor_time_constant, drag, layout``.

    Returns:
        The parameters as plain floats and float64 arrays.
    """
    if isinstance(params, RefParams):
        return params
    if isinstance(params, Mapping):
        get = params.get
    else:

        def get(name: str, default: Any = None) -> Any:
            return getattr(params, name, default)

    missing = [f for f in _FIELDS[:7] if get(f) is None]
    if missing:
        raise ValueError(f"params: missing {missing}")
    inertia = np.asarray(get("inertia"), dtype=np.float64).reshape(3)
    drag = get("drag")
    drag = np.zeros(3) if drag is None else np.asarray(drag, dtype=np.float64).reshape(3)
    layout = str(get("layout") or "plus").lower()
    if layout not in ARMS:
        raise ValueError(f"layout: expected 'plus' or 'x', got {layout!r}")
    tau_m = get("motor_time_constant")
    rotor_drag = get("rotor_drag")
    rotor_drag = np.zeros(3) if rotor_drag is None else np.asarray(rotor_drag, float).reshape(3)
    motor_scale = get("motor_scale")
    motor_scale = np.ones(4) if motor_scale is None else np.asarray(motor_scale, float).reshape(4)
    return RefParams(
        mass=float(get("mass")),
        inertia=inertia,
        arm_length=float(get("arm_length")),
        k1=float(get("k1")),
        k2=float(get("k2")),
        gravity=float(get("gravity")),
        max_motor_speed=float(get("max_motor_speed")),
        motor_time_constant=_lags(tau_m),
        drag=drag,
        layout=layout,
        ground_effect=float(get("ground_effect") or 0.0),
        rotor_radius=float(get("rotor_radius") or 0.1),
        rotor_drag=rotor_drag,
        motor_scale=motor_scale,
    )


def hat(w: np.ndarray) -> np.ndarray:
    """Skew-symmetric matrix with ``hat(u) @ v == cross(u, v)`` (paper eqs. 21, 24)."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def exp_so3(w: np.ndarray) -> np.ndarray:
    """Rodrigues' formula ``exp(hat(w))`` (paper eq. 55)."""
    w = np.asarray(w, dtype=np.float64)
    th = float(np.linalg.norm(w))
    K = hat(w)
    if th < 1e-8:
        # Taylor series; the dropped terms are below 1e-33.
        return np.eye(3) + K + 0.5 * (K @ K)
    return np.eye(3) + (math.sin(th) / th) * K + ((1.0 - math.cos(th)) / th**2) * (K @ K)


def rot_z(yaw: float) -> np.ndarray:
    """Rotation by ``yaw`` rad about e3 (body -> world)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def orthonormality_error(rot: np.ndarray) -> float:
    """Largest entry of ``|R^T R - I|`` over one (3, 3) or a stack (..., 3, 3)."""
    rot = np.asarray(rot, dtype=np.float64).reshape(-1, 3, 3)
    gram = np.einsum("kji,kjl->kil", rot, rot)
    return float(np.max(np.abs(gram - np.eye(3))))


def thrust_and_torque(params: Any, w: np.ndarray) -> tuple[float, np.ndarray]:
    """Total thrust along b3 (N) and body torque (N m) for signed motor speeds ``w``.

    The plus layout uses the paper's explicit eqs. 40-42; the x layout sums
    ``r_i x (f_i b3)`` over the motor positions of conventions.md.
    """
    p = as_params(params)
    w = np.asarray(w, dtype=np.float64)
    # A scaled rotor gives motor_scale times its nominal thrust and torque.
    s = p.motor_scale * np.abs(w) * w
    thrust = p.k2 * (s[0] - s[1] + s[2] - s[3])  # eqs. 3-6
    tau_z = -p.k1 * (s[0] + s[1] + s[2] + s[3])  # eqs. 7-10, 42
    if p.layout == "plus":
        tau = np.array(
            [
                p.arm_length * p.k2 * (s[3] - s[1]),  # eq. 40
                p.arm_length * p.k2 * (s[2] - s[0]),  # eq. 41
                tau_z,
            ]
        )
    else:
        forces = p.k2 * THRUST_SIGN * s
        arms = p.arm_length * ARMS[p.layout]
        tau = np.cross(arms, np.outer(forces, [0.0, 0.0, 1.0])).sum(axis=0)
        tau[2] += tau_z
    return float(thrust), tau


def derivative(
    y: np.ndarray,
    params: Any,
    w_cmd: np.ndarray,
    *,
    model: str = "rigid",
    external_force: np.ndarray | None = None,
    gyroscopic_sign: float = -1.0,
) -> np.ndarray:
    """Time derivative of the 22-vector state (conventions.md, Equations of motion).

    Args:
        y: state vector, see the module docstring.
        params: anything :func:`as_params` accepts.
        w_cmd: signed motor commands (4,), rad/s, clipped to ``[-w_max, w_max]``.
        model: ``"rigid"`` (Euler's equations) or ``"seed"`` (no gyroscopic term).
        external_force: world-frame force (3,), N.
        gyroscopic_sign: sign of ``Omega x (I Omega)`` on the right-hand side; only
            tests that check a test can catch a wrong sign pass anything but -1.

    Returns:
        dy/dt, shape (22,).
    """
    p = as_params(params)
    if model not in ("rigid", "seed"):
        raise ValueError(f"model: expected 'rigid' or 'seed', got {model!r}")
    cmd = np.clip(np.asarray(w_cmd, dtype=np.float64), -p.max_motor_speed, p.max_motor_speed)
    dy = np.zeros(STATE_SIZE)
    tau = np.broadcast_to(p.motor_time_constant, (4,))
    lag = tau > 0.0
    # A motor without lag follows its command; its state entry is left unused.
    w = np.where(lag, y[W], cmd)
    dy[W] = np.where(lag, (cmd - y[W]) / np.where(lag, tau, 1.0), 0.0)
    rot = y[R].reshape(3, 3)
    v = y[V]
    omega = y[OMEGA]
    thrust, tau = thrust_and_torque(p, w)
    # Ground effect (Cheeseman-Bennett, conventions.md "Air effects"): every rotor's
    # thrust, so the collective and the roll and pitch torques, at the clamped height.
    height = max(y[2], 0.5 * p.rotor_radius)
    gain = 1.0 / (1.0 - p.ground_effect * (p.rotor_radius / (4.0 * height)) ** 2)
    thrust *= gain
    tau = np.array([tau[0] * gain, tau[1] * gain, tau[2]])
    force = thrust * rot[:, 2] - p.mass * p.gravity * np.array([0.0, 0.0, 1.0])
    # Body drag plus rotor drag, proportional to the summed rotor speeds.
    drag = p.drag + p.rotor_drag * np.abs(w).sum()
    force -= rot @ (drag * (rot.T @ v))
    if external_force is not None:
        force += np.asarray(external_force, dtype=np.float64)
    dy[P] = v
    dy[V] = force / p.mass
    dy[R] = (rot @ hat(omega)).reshape(9)
    if model == "rigid":
        tau = tau + gyroscopic_sign * np.cross(omega, p.inertia * omega)
    dy[OMEGA] = tau / p.inertia
    return dy


def state_vector(
    position: Any = (0.0, 0.0, 0.0),
    velocity: Any = (0.0, 0.0, 0.0),
    rotation: Any = None,
    body_rates: Any = (0.0, 0.0, 0.0),
    motor_speeds: Any = (0.0, 0.0, 0.0, 0.0),
) -> np.ndarray:
    """Pack one quadcopter's state into the 22-vector (rotation defaults to identity)."""
    y = np.zeros(STATE_SIZE)
    y[P] = np.asarray(position, dtype=np.float64).reshape(3)
    y[V] = np.asarray(velocity, dtype=np.float64).reshape(3)
    rot = np.eye(3) if rotation is None else np.asarray(rotation, dtype=np.float64)
    y[R] = rot.reshape(9)
    y[OMEGA] = np.asarray(body_rates, dtype=np.float64).reshape(3)
    y[W] = np.asarray(motor_speeds, dtype=np.float64).reshape(4)
    return y


def state_from_sim(state: Mapping[str, np.ndarray], env: int = 0) -> np.ndarray:
    """The 22-vector of env ``env`` from a ``Sim.get_state()`` dict."""
    return state_vector(
        state["position"][env],
        state["velocity"][env],
        state["rotation"][env],
        state["body_rates"][env],
        state["motor_speeds"][env],
    )


def hover_state(params: Any, position: Any = (0.0, 0.0, 0.0)) -> np.ndarray:
    """Hover equilibrium: R = I, at rest, motors at ``(+wh, -wh, +wh, -wh)``."""
    wh = as_params(params).hover_speed()
    return state_vector(position=position, motor_speeds=wh * THRUST_SIGN)


@dataclass(frozen=True)
class PiecewiseConstant:
    """Motor commands ``commands[k]`` held on ``[times[k], times[k + 1])``.

    ``times[0]`` must be 0; the last command is held until the end of the simulation.
    """

    times: np.ndarray
    commands: np.ndarray

    @classmethod
    def uniform(cls, commands: Any, hold: float) -> PiecewiseConstant:
        """Commands (K, 4) each held for ``hold`` seconds, starting at t = 0."""
        commands = np.asarray(commands, dtype=np.float64).reshape(-1, 4)
        return cls(np.arange(len(commands)) * float(hold), commands)


@dataclass(frozen=True)
class ReferenceResult:
    """Output of :func:`simulate_reference`.

    Attributes:
        t: output times (m,), s.
        y: states at ``t`` (m, 22).
        orthonormality_error: largest ``|R^T R - I|`` entry over ``y`` (the reference
            never re-projects R, so this is a measure of its own accuracy).
        nfev: number of right-hand-side evaluations.
    """

    t: np.ndarray
    y: np.ndarray
    orthonormality_error: float
    nfev: int

    @property
    def final(self) -> np.ndarray:
        """State at the last output time (22,)."""
        return self.y[-1]


def simulate_reference(
    params: Any,
    state0: Any,
    commands: Callable[[float], Any] | PiecewiseConstant | Sequence[float] | np.ndarray,
    t_final: float,
    *,
    model: str = "rigid",
    external_force: Any = None,
    t_eval: Any = None,
    rtol: float = 1e-12,
    atol: float = 1e-12,
    gyroscopic_sign: float = -1.0,
) -> ReferenceResult:
    """Integrate one quadcopter from ``state0`` to ``t_final`` with DOP853.

    Args:
        params: anything :func:`as_params` accepts (dict, ``QuadParams``, ...).
        state0: the 22-vector, or a dict with the keys of ``Sim.get_state()`` holding
            one env's rows.
        commands: a callable ``cmd(t) -> (4,)``, a :class:`PiecewiseConstant`, or one
            (4,) command held throughout. Piecewise-constant commands are integrated
            segment by segment so that no step straddles a jump.
        t_final: end time, s.
        model: ``"rigid"`` or ``"seed"``.
        external_force: constant world-frame force (3,), N.
        t_eval: output times in ``[0, t_final]``; default ``[0, t_final]``.
        rtol: relative tolerance of DOP853.
        atol: absolute tolerance of DOP853.
        gyroscopic_sign: see :func:`derivative`.

    Returns:
        A :class:`ReferenceResult`. Without motor lag the motor-speed entries hold
        the clipped command in force just before each output time (the one a
        ``Sim.step`` ending there would report).
    """
    p = as_params(params)
    if isinstance(state0, Mapping):
        y0 = state_vector(**{k: np.asarray(v) for k, v in state0.items()})
    else:
        y0 = np.array(state0, dtype=np.float64).reshape(STATE_SIZE)
    t_final = float(t_final)
    t_out = np.array([0.0, t_final] if t_eval is None else t_eval, dtype=np.float64)
    if callable(commands):
        breaks = np.array([0.0])
        cmd_at = commands
    else:
        if not isinstance(commands, PiecewiseConstant):
            commands = PiecewiseConstant(np.array([0.0]), np.asarray(commands).reshape(1, 4))
        if commands.times[0] != 0.0:
            raise ValueError("commands: times[0] must be 0")
        breaks = commands.times
        table = commands.commands

        def cmd_at(t: float, k: int = 0) -> np.ndarray:
            return table[k]

    if np.any(t_out < 0.0) or np.any(t_out > t_final) or np.any(np.diff(t_out) < 0.0):
        raise ValueError("t_eval: expected sorted times in [0, t_final]")
    clip = p.max_motor_speed
    edges = np.append(breaks[breaks < t_final], t_final)
    y = y0.copy()
    ys = np.empty((len(t_out), STATE_SIZE))
    ys[t_out == 0.0] = y0
    nfev = 0
    for k in range(len(edges) - 1):
        t0, t1 = float(edges[k]), float(edges[k + 1])
        w_seg = None if callable(commands) else cmd_at(t0, k)

        def rhs(t: float, yy: np.ndarray, w_seg: np.ndarray | None = w_seg) -> np.ndarray:
            return derivative(
                yy,
                p,
                cmd_at(t) if w_seg is None else w_seg,
                model=model,
                external_force=external_force,
                gyroscopic_sign=gyroscopic_sign,
            )

        inside = (t_out > t0) & (t_out <= t1)
        seg_eval = np.union1d(t_out[inside], [t1])
        sol = solve_ivp(rhs, (t0, t1), y, method="DOP853", t_eval=seg_eval, rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed on [{t0}, {t1}]: {sol.message}")
        nfev += sol.nfev
        y = sol.y[:, -1].copy()
        idx = np.flatnonzero(inside)
        ys[idx] = sol.y.T[np.searchsorted(seg_eval, t_out[idx])]
        instant = np.broadcast_to(p.motor_time_constant, (4,)) == 0.0
        if instant.any():
            for i in idx:
                w_now = cmd_at(t_out[i]) if w_seg is None else w_seg
                ys[i, W] = np.where(instant, np.clip(w_now, -clip, clip), ys[i, W])
    return ReferenceResult(
        t=t_out,
        y=ys,
        orthonormality_error=orthonormality_error(ys[:, R].reshape(-1, 3, 3)),
        nfev=nfev,
    )
