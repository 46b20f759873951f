"""Open-loop motor-speed schedules for the paper's flight patterns.

The paper found its open-loop inputs by trial and error; here they are derived in two
systematic steps.

1. **Differential flatness** (:func:`flatness_wrench`). Position and yaw are flat
   outputs of the quadrotor. From the reference position derivatives up to snap:
   the thrust vector ``f = M (a + g e3) + R D R^T v`` (drag resolved by fixed-point
   iteration) gives ``T = |f|`` and ``b3 = f / T``; ``b1, b2`` follow from the yaw as in the
   geometric controller; differentiating the frame twice (jerk and snap enter
   through ``f'`` and ``f''``) gives ``Omega = vee(R^T R')`` and
   ``Omega' = vee(skew(R^T R''))``; the rigid-body Euler equation gives
   ``tau = I Omega' + Omega x I Omega`` (model ``"seed"``: ``tau = I Omega'``).
   :func:`flatness_schedule` turns thrust and torque into motor speeds with the
   inverse mixer, one value per control period: the rotor thrusts (linear in thrust
   and torque) are averaged over the period by 3-point Gauss-Legendre quadrature, so
   the held command delivers the same impulse as the continuous feed-forward. A
   first-order motor lag, if the vehicle has one, is inverted as
   ``w_cmd = w + tau_m dw/dt``, each motor with its own ``tau_m``.
2. **Iterative learning control** (:func:`fit_open_loop_schedule`). The nominal
   simulator flies the schedule open loop; the position and yaw tracking error is
   projected by least squares onto uniform quintic B-splines (C4, knots
   ``basis_spacing`` apart), and the *reference fed to the flatness map* is shifted
   by minus that fit (``r_{j+1} = r_j - P e_j``), with step halving if a rollout
   gets worse. Because the flat inverse is exact up to time discretisation and the
   remainder of the motor-lag inversion,
   the map from reference shift to flown path is close to the identity and a few
   iterations remove the residual drift. Only the nominal model is used; at run time
   the schedule is a pure function of time.

The result is open loop: with wind, a mass error or any other mismatch it drifts,
which is the point of comparing it with feedback controllers.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from .mixer import MOTOR_SPINS, as_params, wrench_to_rotor_thrusts
from .patterns import Pattern, Reference, get_pattern

_E3 = np.array([0.0, 0.0, 1.0])

#: Rollout signature: (commands (K, 4) rad/s, start position (3,) m, control period
#: s) -> dict with "position" (K + 1, 3) and "rotation" (K + 1, 3, 3) at the control
#: instants 0, h, ..., K h.
Rollout = Callable[[np.ndarray, np.ndarray, float], dict[str, np.ndarray]]

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(3)
# Cardinal quintic B-spline N(x) = 1/5! sum_k (-1)^k C(6, k) (x - k)_+^5 on [0, 6]:
# C4 (its snap is continuous), a partition of unity that reproduces polynomials up to
# degree 5, so smooth drifts are fitted without ripple in their fourth derivative.
_SPLINE_SIGNS = np.array([1.0, -6.0, 15.0, -20.0, 15.0, -6.0, 1.0]) / 120.0
_SPLINE_FACTORS = (1.0, 5.0, 20.0, 60.0, 120.0)  # 5! / (5 - r)!


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def _vee_skew(matrix: np.ndarray) -> np.ndarray:
    skew = 0.5 * (matrix - np.swapaxes(matrix, -1, -2))
    return np.stack([skew[..., 2, 1], skew[..., 0, 2], skew[..., 1, 0]], axis=-1)


def _frame(
    f0: np.ndarray, f1: np.ndarray, f2: np.ndarray, ref: Reference
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Thrust (..., 1) and R, R', R'' (..., 3, 3) from the thrust vector f = T b3 and
    its first two time derivatives, with b1, b2 from the reference yaw."""
    thrust = np.linalg.norm(f0, axis=-1, keepdims=True)
    b3 = f0 / thrust
    t1 = _dot(f1, b3)
    b3_1 = (f1 - t1 * b3) / thrust
    t2 = _dot(f2, b3) + _dot(f1, b3_1)
    b3_2 = (f2 - t2 * b3 - 2.0 * t1 * b3_1) / thrust

    yaw = np.asarray(ref.yaw, dtype=np.float64)[..., None]
    rate = np.asarray(ref.yaw_rate, dtype=np.float64)[..., None]
    acc = np.asarray(ref.yaw_acc, dtype=np.float64)[..., None]
    zero = np.zeros_like(yaw)
    heading = np.concatenate([np.cos(yaw), np.sin(yaw), zero], axis=-1)
    across = np.concatenate([-np.sin(yaw), np.cos(yaw), zero], axis=-1)
    c1 = rate * across
    c2 = acc * across - rate**2 * heading

    # b2 = n / |n| with n = b3 x heading, as in the geometric controller.
    n0 = np.cross(b3, heading)
    n1 = np.cross(b3_1, heading) + np.cross(b3, c1)
    n2 = np.cross(b3_2, heading) + 2.0 * np.cross(b3_1, c1) + np.cross(b3, c2)
    nu = np.linalg.norm(n0, axis=-1, keepdims=True)
    b2 = n0 / nu
    nu1 = _dot(b2, n1)
    b2_1 = (n1 - b2 * nu1) / nu
    nu2 = _dot(b2_1, n1) + _dot(b2, n2)
    b2_2 = (n2 - b2_1 * nu1 - b2 * nu2) / nu - (n1 - b2 * nu1) * nu1 / nu**2
    b1 = np.cross(b2, b3)
    b1_1 = np.cross(b2_1, b3) + np.cross(b2, b3_1)
    b1_2 = np.cross(b2_2, b3) + 2.0 * np.cross(b2_1, b3_1) + np.cross(b2, b3_2)
    return (
        thrust,
        np.stack([b1, b2, b3], axis=-1),
        np.stack([b1_1, b2_1, b3_1], axis=-1),
        np.stack([b1_2, b2_2, b3_2], axis=-1),
    )


def flatness_wrench(ref: Reference, params: Any, model: str = "rigid") -> dict[str, np.ndarray]:
    """Thrust, torque and attitude that make the vehicle fly a reference exactly.

    Inverts the equations of motion of ``docs/conventions.md`` without external force,
    including the body drag ``R D R^T v``; because the drag depends on the attitude,
    it is resolved by fixed-point iteration from its isotropic part (each pass shrinks
    the error by about |D v| / (M g); iterated to rounding level).

    Args:
        ref: Reference sample with position derivatives up to snap and yaw up to its
            second derivative, fields of shape (..., 3) (yaw fields (...)).
        params: Vehicle parameters in any form
            :func:`quad_gym.baselines.mixer.as_params` accepts.
        model: ``"rigid"`` (Euler's equations, gyroscopic term) or ``"seed"``.

    Returns:
        Dict with ``thrust`` (N, shape (...)), ``torque`` (N m, (..., 3)),
        ``rotation`` ((..., 3, 3), body to world), ``body_rates`` (rad/s, (..., 3))
        and ``body_acc`` (rad/s^2, (..., 3)).
    """
    p = as_params(params)
    if model not in ("rigid", "seed"):
        raise ValueError(f"model: expected 'rigid' or 'seed', got {model!r}")
    v, a, j = ref.velocity, ref.acceleration, ref.jerk
    g0 = p.mass * (a + p.gravity * _E3)
    g1 = p.mass * j
    g2 = p.mass * ref.snap
    mean_drag = float(np.mean(p.drag))
    d0, d1, d2 = mean_drag * v, mean_drag * a, mean_drag * j
    # Each pass shrinks the error by about |D v| / (M g); stop at rounding level.
    for _ in range(20 if np.ptp(p.drag) > 0.0 else 0):
        _, r0, r1, r2 = _frame(g0 + d0, g1 + d1, g2 + d2, ref)
        # G = R D R^T and its derivatives by the product rule.
        r0d, r1d = r0 * p.drag, r1 * p.drag
        r0t, r1t, r2t = (np.swapaxes(m, -1, -2) for m in (r0, r1, r2))
        m0 = r0d @ r0t
        m1 = r1d @ r0t + r0d @ r1t
        m2 = (r2 * p.drag) @ r0t + 2.0 * r1d @ r1t + r0d @ r2t
        previous = d0
        d0 = np.einsum("...ij,...j->...i", m0, v)
        d1 = np.einsum("...ij,...j->...i", m1, v) + np.einsum("...ij,...j->...i", m0, a)
        d2 = (
            np.einsum("...ij,...j->...i", m2, v)
            + 2.0 * np.einsum("...ij,...j->...i", m1, a)
            + np.einsum("...ij,...j->...i", m0, j)
        )
        if np.all(np.abs(d0 - previous) <= 1e-13 * p.mass * p.gravity):
            break
    thrust, rotation, rotation_1, rotation_2 = _frame(g0 + d0, g1 + d1, g2 + d2, ref)
    rt = np.swapaxes(rotation, -1, -2)
    body_rates = _vee_skew(rt @ rotation_1)
    # d/dt(R^T R') = R'^T R' + R^T R''; the first term is symmetric, so only the
    # skew part of R^T R'' contributes to hat(Omega').
    body_acc = _vee_skew(rt @ rotation_2)
    torque = p.inertia * body_acc
    if model == "rigid":
        torque = torque + np.cross(body_rates, p.inertia * body_rates)
    return {
        "thrust": thrust[..., 0],
        "torque": torque,
        "rotation": rotation,
        "body_rates": body_rates,
        "body_acc": body_acc,
    }


def _spline(x: np.ndarray, order: int) -> np.ndarray:
    """Derivative ``order`` (0..4) of the cardinal quintic B-spline at ``x``."""
    ramps = np.clip(x[..., None] - np.arange(7.0), 0.0, None) ** (5 - order)
    value = _SPLINE_FACTORS[order] * (ramps @ _SPLINE_SIGNS)
    # Outside the support the sum cancels only to rounding; make it exactly zero.
    return np.where((x > 0.0) & (x < 6.0), value, 0.0)


@dataclass(frozen=True, eq=False)
class _Correction:
    """Reference shift sum_j c_j N((t - t_j) / spacing); c: (m, 4) for x, y, z, yaw."""

    starts: np.ndarray
    spacing: float
    coefficients: np.ndarray

    def design(self, t: np.ndarray, order: int = 0) -> np.ndarray:
        x = (t[:, None] - self.starts[None, :]) / self.spacing
        return _spline(x, order) / self.spacing**order

    def apply(self, ref: Reference, t: np.ndarray) -> Reference:
        shifts = [self.design(t, k) @ self.coefficients for k in range(5)]
        return replace(
            ref,
            position=ref.position + shifts[0][:, :3],
            velocity=ref.velocity + shifts[1][:, :3],
            acceleration=ref.acceleration + shifts[2][:, :3],
            jerk=ref.jerk + shifts[3][:, :3],
            snap=ref.snap + shifts[4][:, :3],
            yaw=ref.yaw + shifts[0][:, 3],
            yaw_rate=ref.yaw_rate + shifts[1][:, 3],
            yaw_acc=ref.yaw_acc + shifts[2][:, 3],
        )


@dataclass(frozen=True, eq=False)
class OpenLoopSchedule:
    """Piecewise-constant motor-speed schedule, a function of time only.

    Attributes:
        motor_speeds: Signed command held over each control period, rad/s,
            shape (K, 4); row k covers ``[k h, (k + 1) h)``.
        control_dt: Control period h, s.
        pattern: The pattern the schedule flies.
        history: Largest corner error (m, see :func:`corner_errors`) of each nominal
            rollout made while learning, the first one being the pure flatness
            schedule's; empty without learning.
    """

    motor_speeds: np.ndarray
    control_dt: float
    pattern: Pattern
    history: tuple[float, ...] = field(default=())

    def __post_init__(self) -> None:
        """Freeze the table so that the schedule cannot change after it is built."""
        table = np.array(self.motor_speeds, dtype=np.float64)
        if table.ndim != 2 or table.shape[1] != 4:
            raise ValueError(f"motor_speeds: expected shape (K, 4), got {table.shape}")
        table.setflags(write=False)
        object.__setattr__(self, "motor_speeds", table)

    @property
    def duration(self) -> float:
        """Length of the table, s; later times repeat the last (hover) row."""
        return self.motor_speeds.shape[0] * self.control_dt

    def table(self, t: np.ndarray) -> np.ndarray:
        """Vectorised lookup.

        Args:
            t: Times since the pattern began, s, shape (...).

        Returns:
            Signed motor speeds, rad/s, shape (..., 4). Times before 0 give the first
            row, times past :attr:`duration` the last.
        """
        index = np.floor(np.asarray(t, dtype=np.float64) / self.control_dt + 1e-9)
        index = np.clip(index, 0, self.motor_speeds.shape[0] - 1).astype(np.int64)
        return np.take(self.motor_speeds, index, axis=0)

    def __call__(self, t: float) -> np.ndarray:
        """Signed motor speeds at time ``t`` (s), rad/s, shape (4,)."""
        return self.table(np.float64(t))


def _interval_commands(
    ref_at: Callable[[np.ndarray], Reference],
    params: Any,
    count: int,
    control_dt: float,
    model: str,
) -> np.ndarray:
    p = as_params(params)
    starts = np.arange(count) * control_dt
    offsets = 0.5 * control_dt * (1.0 + _GAUSS_NODES)
    t = (starts[:, None] + offsets[None, :]).reshape(-1)
    flat = flatness_wrench(ref_at(t), p, model)
    rotor = wrench_to_rotor_thrusts(flat["thrust"], flat["torque"], p, saturate=False)
    rotor = rotor.reshape(count, len(offsets), 4)
    mean = 0.5 * np.einsum("q,kqi->ki", _GAUSS_WEIGHTS, rotor)
    mean = np.clip(mean, 0.0, p.max_rotor_thrust())
    speeds = np.sqrt(mean / p.k2)
    # One lag for all motors, or one per motor (a column each).
    tau = np.asarray(p.motor_time_constant, dtype=np.float64)
    if np.any(tau > 0.0):
        speeds = speeds + tau * np.gradient(speeds, control_dt, axis=0)
    speeds = np.clip(speeds, 0.0, p.max_motor_speed)
    return MOTOR_SPINS * speeds


def flatness_schedule(
    pattern: str | Pattern,
    params: Any,
    control_dt: float = 0.01,
    model: str = "rigid",
) -> OpenLoopSchedule:
    """Open-loop schedule from differential flatness alone (step 1 above).

    Args:
        pattern: A :class:`~quad_gym.baselines.patterns.Pattern` or a key of
            :data:`~quad_gym.baselines.patterns.PATTERNS`.
        params: Vehicle parameters in any form
            :func:`quad_gym.baselines.mixer.as_params` accepts.
        control_dt: Control period h, s (the simulator's ``dt * substeps``).
        model: Dynamics model the feed-forward inverts, ``"rigid"`` or ``"seed"``.

    Returns:
        The schedule over ``[0, pattern.duration]``.
    """
    pattern = get_pattern(pattern)
    count = int(np.ceil(pattern.duration / control_dt - 1e-9))
    table = _interval_commands(pattern.reference, params, count, control_dt, model)
    return OpenLoopSchedule(table, float(control_dt), pattern)


def sim_rollout(
    params: Any,
    dt: float = 0.002,
    model: str = "rigid",
    sim_factory: Callable[..., Any] | None = None,
) -> Rollout:
    """Nominal open-loop rollout through ``quad_gym.Sim`` (or a compatible class).

    Args:
        params: Vehicle parameters in any form
            :func:`quad_gym.baselines.mixer.as_params` accepts.
        dt: Physics step, s; each command is held for ``round(control_dt / dt)``
            substeps.
        model: Simulator dynamics model.
        sim_factory: Callable ``(params=, n=, dt=, model=)`` returning an object
            with the ``quad_gym.Sim`` methods ``set_state``, ``step``, ``position``
            and ``rotation``; default ``quad_gym.Sim``.

    Returns:
        A rollout callable, see :data:`Rollout`. The vehicle starts at rest, level,
        at the start position, motors at hover speed.
    """
    p = as_params(params)
    if sim_factory is None:
        from quad_gym import Sim

        sim_factory = Sim

    def rollout(
        commands: np.ndarray, start: np.ndarray, control_dt: float
    ) -> dict[str, np.ndarray]:
        substeps = round(control_dt / dt)
        if abs(substeps * dt - control_dt) > 1e-9 * control_dt:
            raise ValueError(f"control_dt: expected a multiple of dt = {dt}, got {control_dt}")
        sim = sim_factory(params=p.to_dict(), n=1, dt=dt, model=model)
        sim.set_state(
            position=np.asarray(start, dtype=np.float64),
            velocity=np.zeros(3),
            rotation=np.eye(3),
            body_rates=np.zeros(3),
            motor_speeds=p.hover_motor_speeds(),
        )
        positions = [np.array(sim.position)[0]]
        rotations = [np.array(sim.rotation)[0]]
        for command in commands:
            sim.step(command[None, :], substeps=substeps)
            positions.append(np.array(sim.position)[0])
            rotations.append(np.array(sim.rotation)[0])
        return {"position": np.stack(positions), "rotation": np.stack(rotations)}

    return rollout


def _heading(rotation: np.ndarray) -> np.ndarray:
    # Yaw in the sense of the flatness construction: the horizontal heading c is
    # perpendicular to b2, so c is along b2 x e3 = (b2_y, -b2_x, 0).
    return np.arctan2(-rotation[..., 0, 1], rotation[..., 1, 1])


def corner_errors(positions: np.ndarray, pattern: str | Pattern, control_dt: float) -> np.ndarray:
    """Largest distance from each waypoint while the reference rests there.

    Args:
        positions: Flown positions at the control instants ``k h``, m, shape (K, 3).
        pattern: The flown pattern.
        control_dt: Spacing h of the samples, s.

    Returns:
        For each waypoint, the maximum over ``[corner_time, corner_time + dwell]``
        of the distance to it, m, shape (k,).
    """
    pattern = get_pattern(pattern)
    t = np.arange(positions.shape[0]) * control_dt
    errors = []
    for corner, time in zip(pattern.waypoints, pattern.corner_times, strict=True):
        window = (t >= time - 1e-9) & (t <= time + pattern.dwell + 1e-9)
        if not np.any(window):
            raise ValueError(f"positions: no sample covers the corner at t = {time} s")
        errors.append(np.linalg.norm(positions[window] - corner, axis=-1).max())
    return np.asarray(errors)


def fit_open_loop_schedule(
    pattern: str | Pattern,
    params: Any,
    rollout: Rollout | None = None,
    control_dt: float = 0.01,
    iterations: int = 4,
    basis_spacing: float = 0.5,
    model: str = "rigid",
) -> OpenLoopSchedule:
    """Flatness schedule refined by iterative learning control (steps 1 and 2 above).

    Each iteration flies the current schedule in the nominal rollout. If it tracks the
    reference better than the best schedule so far it becomes the best, and the next
    candidate is the best one's reference shifted by minus its fitted error; if not,
    the step from the best schedule is halved (a safeguard for large model
    corrections, e.g. strongly anisotropic drag). The best schedule flown is returned,
    so it is never worse than the flatness schedule alone.

    Args:
        pattern: A :class:`~quad_gym.baselines.patterns.Pattern` or a key of
            :data:`~quad_gym.baselines.patterns.PATTERNS`.
        params: Vehicle parameters in any form
            :func:`quad_gym.baselines.mixer.as_params` accepts; the *nominal* model.
        rollout: Nominal simulator, see :data:`Rollout`; default
            ``sim_rollout(params, model=model)`` (``quad_gym.Sim``, dt = 0.002 s).
        control_dt: Control period h, s.
        iterations: Number of nominal rollouts (>= 1 to learn anything); 0 returns
            :func:`flatness_schedule` without flying it.
        basis_spacing: Knot spacing of the quintic B-splines that carry the
            correction, s; each spline spans six spacings, so corrections are smooth
            on that time scale.
        model: Dynamics model the flatness feed-forward inverts.

    Returns:
        The best schedule flown; ``history`` lists, for each rollout, the largest
        distance between flown and reference position over the whole flight, m
        (an upper bound on :func:`corner_errors`).
    """
    pattern = get_pattern(pattern)
    p = as_params(params)
    if iterations <= 0:
        return flatness_schedule(pattern, p, control_dt, model)
    if rollout is None:
        rollout = sim_rollout(p, model=model)
    count = int(np.ceil(pattern.duration / control_dt - 1e-9))
    t_grid = np.arange(count + 1) * control_dt
    # Splines start at t >= 0, so the corrected reference still starts at rest in the
    # state every rollout starts from; the last ones reach past the end of the table.
    starts = np.arange(0.0, t_grid[-1], basis_spacing)
    candidate = _Correction(starts, basis_spacing, np.zeros((len(starts), 4)))
    design = candidate.design(t_grid)
    target = pattern.reference(t_grid)
    # A light ridge keeps splines that barely overlap the window well posed.
    gram = design.T @ design + 1e-9 * np.trace(design.T @ design) * np.eye(len(starts))

    def commands(corr: _Correction) -> np.ndarray:
        return _interval_commands(
            lambda t: corr.apply(pattern.reference(t), t), p, count, control_dt, model
        )

    history: list[float] = []
    best, best_table, best_error, step, gain = None, None, np.inf, None, 1.0
    for _ in range(iterations):
        table = commands(candidate)
        flown = rollout(table, pattern.start, control_dt)
        deviation = flown["position"] - target.position
        history.append(float(np.linalg.norm(deviation, axis=-1).max()))
        if history[-1] < best_error:
            best, best_table, best_error, gain = candidate, table, history[-1], 1.0
            error = np.concatenate(
                [deviation, (_heading(flown["rotation"]) - target.yaw)[:, None]], axis=-1
            )
            step = np.linalg.solve(gram, design.T @ error)
        else:
            gain *= 0.5
        candidate = replace(best, coefficients=best.coefficients - gain * step)
    return OpenLoopSchedule(best_table, float(control_dt), pattern, tuple(history))
