"""Geometric tracking controller on SE(3) (Lee, Leok and McClamroch, 2010).

T. Lee, M. Leok, N. H. McClamroch, "Geometric tracking control of a quadrotor UAV on
SE(3)", IEEE CDC 2010. The paper uses a z-down world frame with thrust along -b3;
here it is rewritten for ``docs/conventions.md`` (z up, thrust along +b3, gravity
``-g e3``), which flips the sign of the gravity and thrust terms:

    f_d    = -kx ex - kv ev - ki int(ex) + M g e3 + M a_d        (desired force, N)
    b3d    = f_d / |f_d|,  b2d = b3d x b1c / |b3d x b1c|,  b1d = b2d x b3d
    eR     = 1/2 vee(Rd^T R - R^T Rd),  eOmega = Omega - R^T Rd Omega_d
    M      = -kR eR - kOmega eOmega + Omega x I Omega           (body torque, N m)
    T      = f_d . R e3                                         (thrust, N)

with ``ex = p - p_d``, ``ev = v - v_d`` and ``b1c = (cos yaw, sin yaw, 0)``. The
desired body rate ``Omega_d`` is taken as zero (a set-point/slow-reference
simplification: the ``Omega_d`` and ``dOmega_d/dt`` feed-forward terms of the
paper's moment law are dropped).
Thrust and torque go through the saturating inverse mixer
(:func:`quad_gym.baselines.mixer.wrench_to_motor_speeds`).

The paper leaves ``f_d`` unbounded. Far above the target (``kx ez + kv vz > g``; at rest
``g / kx`` = 0.91 m above it with :data:`TUNED_GAINS`) it points down, ``b3d`` with it, and
the controller steers towards an inverted attitude. So, as implemented controllers do
(PX4's multicopter position controller: a tilt limit and a minimum thrust), ``f_d`` is
bounded before ``b3d`` is taken from it (:func:`limit_force`): its vertical component to
at least ``M min_lift`` and its angle from ``e3`` to at most ``max_tilt_deg``, by
shortening its horizontal part. The thrust ``T`` is clipped at 0 (rotors only push).
Within the bounds, which ordinary flight stays in, nothing changes.

Gains are given per unit mass and per unit inertia (the applied gains are
``M kx``, ``M kv``, ``M ki`` and ``I_ii kR``, ``I_ii kOmega``), so the closed loop has
the same natural frequencies on every airframe and one set of defaults serves both
the ~1 kg ``generic`` and the 27 g ``crazyflie`` presets. The defaults give a
position loop of about 2 rad/s (damping ~0.9) and an attitude loop of about
16 rad/s (damping ~0.9), well separated as the paper's stability proof requires and
well below the 100 Hz control rate.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .mixer import as_params, wrench_to_motor_speeds

_E3 = np.array([0.0, 0.0, 1.0])


def vee(matrix: np.ndarray) -> np.ndarray:
    """Inverse of the hat map for (skew-symmetric) matrices.

    Args:
        matrix: Shape (..., 3, 3).

    Returns:
        The vector ``(m32, m13, m21)``, shape (..., 3).
    """
    return np.stack([matrix[..., 2, 1], matrix[..., 0, 2], matrix[..., 1, 0]], axis=-1)


def _as_batch(value: Any, name: str, shape: tuple[int, ...], n: int) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64)
    if array.shape == shape:
        array = np.broadcast_to(array, (n, *shape))
    if array.shape != (n, *shape):
        raise ValueError(f"{name}: expected shape {(n, *shape)} or {shape}, got {array.shape}")
    return array


def _unit(vectors: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(vectors, axis=-1, keepdims=True)
    ok = norm > 1e-9
    return np.where(ok, vectors / np.where(ok, norm, 1.0), fallback)


def limit_force(force: np.ndarray, mass: float, max_tilt_deg: float, min_lift: float) -> np.ndarray:
    """The desired force with its vertical part raised and its tilt bounded.

    The vertical component is raised to at least ``mass * min_lift``; then, if the
    force leans more than ``max_tilt_deg`` from ``e3``, its horizontal part is shortened
    (its direction kept) until it leans exactly that much. Vertical first, as in PX4's
    multicopter position controller: holding height wins over correcting position.
    A force within both bounds is returned unchanged, bit for bit.

    Args:
        force: Desired force, world frame, N, shape (n, 3).
        mass: Vehicle mass, kg.
        max_tilt_deg: Largest angle from ``e3``, deg, in (0, 90).
        min_lift: Smallest vertical component per unit mass, m/s^2, > 0.

    Returns:
        The bounded force, N, shape (n, 3).
    """
    lift = np.maximum(force[:, 2], mass * min_lift)
    horizontal = force[:, :2]
    length = np.linalg.norm(horizontal, axis=-1)
    room = lift * np.tan(np.deg2rad(max_tilt_deg))
    over = length > room
    scale = np.where(over, room / np.where(over, length, 1.0), 1.0)
    return np.concatenate([horizontal * scale[:, None], lift[:, None]], axis=-1)


#: Gains placed for this project's hover and square comparison (train/evaluate.py,
#: docs/training.md): position poles at 2.5 rad/s with damping 0.9 and an integrator pole
#: at 1 rad/s, per unit mass; the integral may command up to 5 m/s^2 per axis.
TUNED_GAINS = {"kx": 10.75, "kv": 5.5, "ki": 6.25, "integral_limit": 5.0}

#: Default largest tilt of the desired thrust axis from e3, deg: beyond every tilt the
#: evaluation's nominal, wind and model-error flights ask for.
MAX_TILT_DEG = 60.0
#: Default smallest vertical component of the desired force per unit mass, m/s^2 (about
#: g / 10): enough to keep the desired thrust axis in the upper half-space, small since
#: the mixer keeps roll and pitch authority even at zero thrust.
MIN_LIFT = 1.0


class GeometricController:
    """Lee-Leok-McClamroch SE(3) tracking controller, batched and mixer-saturated.

    Args:
        params: Vehicle parameters in any form
            :func:`quad_gym.baselines.mixer.as_params` accepts (preset name, dict,
            ``quad_gym.QuadParams``).
        kx: Position gain per unit mass, 1/s^2.
        kv: Velocity gain per unit mass, 1/s.
        kR: Attitude gain per unit inertia, 1/s^2 (rad/s^2 per unit of eR).
        kOmega: Body-rate gain per unit inertia, 1/s.
        yaw: Default desired heading, rad (angle of b1 about e3).
        ki: Integral position gain per unit mass, 1/s^3; 0 (default) disables the
            integrator and makes the controller stateless. With ``ki > 0`` every call
            advances the integrator by ``dt`` (one call per control step), and
            :meth:`reset` must be called between episodes.
        integral_limit: Largest acceleration the integral term may command on each
            world axis, m/s^2 (anti-windup: the integrated error is clamped to
            ``integral_limit / ki``).
        dt: Control period used to integrate the position error, s (only with ki).
        max_tilt_deg: Largest angle between the desired thrust axis ``b3d`` and ``e3``,
            deg, in (0, 90) (see :func:`limit_force`).
        min_lift: Smallest vertical component of the desired force per unit mass,
            m/s^2, > 0.

    Example:
        >>> import numpy as np
        >>> ctrl = GeometricController("generic")
        >>> w = ctrl(np.zeros((2, 3)), np.zeros((2, 3)), np.eye(3), np.zeros(3),
        ...          target_pos=np.zeros(3))
        >>> w.shape
        (2, 4)
    """

    def __init__(
        self,
        params: Any,
        kx: float = 4.0,
        kv: float = 3.6,
        kR: float = 250.0,
        kOmega: float = 28.0,
        yaw: float = 0.0,
        ki: float = 0.0,
        integral_limit: float = 2.0,
        dt: float = 0.01,
        max_tilt_deg: float = MAX_TILT_DEG,
        min_lift: float = MIN_LIFT,
    ) -> None:
        """Store the parameters and gains (see the class docstring)."""
        self.params = as_params(params)
        self.kx = float(kx)
        self.kv = float(kv)
        self.kR = float(kR)
        self.kOmega = float(kOmega)
        self.yaw = float(yaw)
        self.ki = float(ki)
        self.integral_limit = float(integral_limit)
        self.dt = float(dt)
        if not 0.0 < max_tilt_deg < 90.0:
            raise ValueError(f"max_tilt_deg: expected in (0, 90) deg, got {max_tilt_deg!r}")
        if not min_lift > 0.0:
            raise ValueError(f"min_lift: expected > 0 m/s^2, got {min_lift!r}")
        self.max_tilt_deg = float(max_tilt_deg)
        self.min_lift = float(min_lift)
        self._integral: np.ndarray | None = None

    def reset(self) -> None:
        """Clear the integrated position error (no-op when ``ki == 0``)."""
        self._integral = None

    @property
    def integral(self) -> np.ndarray | None:
        """Integrated world-frame position error, m s, (n, 3); None before the first call
        with ``ki > 0`` or after :meth:`reset`. Settable (e.g. to zero the rows of
        instances that start a new episode, or to swap per-batch states)."""
        return self._integral

    @integral.setter
    def integral(self, value: np.ndarray | None) -> None:
        self._integral = None if value is None else np.array(value, dtype=np.float64)

    def wrench(
        self,
        position: np.ndarray,
        velocity: np.ndarray,
        rotation: np.ndarray,
        body_rates: np.ndarray,
        target_pos: np.ndarray,
        target_vel: np.ndarray | None = None,
        target_acc: np.ndarray | None = None,
        target_yaw: np.ndarray | float | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Desired thrust and body torque before mixing and saturation.

        Arguments are as for :meth:`__call__`, but ``position`` must be batched.

        Returns:
            ``(thrust, torque)``: thrust along +b3 in N, shape (n,), and body torque
            in N m, shape (n, 3).
        """
        p = self.params
        position = np.asarray(position, dtype=np.float64)
        if position.ndim != 2 or position.shape[1] != 3:
            raise ValueError(f"position: expected shape (n, 3), got {position.shape}")
        n = position.shape[0]
        velocity = _as_batch(velocity, "velocity", (3,), n)
        rotation = _as_batch(rotation, "rotation", (3, 3), n)
        body_rates = _as_batch(body_rates, "body_rates", (3,), n)
        target_pos = _as_batch(target_pos, "target_pos", (3,), n)
        target_vel = _as_batch(
            np.zeros(3) if target_vel is None else target_vel, "target_vel", (3,), n
        )
        target_acc = _as_batch(
            np.zeros(3) if target_acc is None else target_acc, "target_acc", (3,), n
        )
        yaw = np.broadcast_to(
            np.asarray(self.yaw if target_yaw is None else target_yaw, dtype=np.float64),
            (n,),
        )

        ex = position - target_pos
        ev = velocity - target_vel
        force = p.mass * (-self.kx * ex - self.kv * ev + p.gravity * _E3 + target_acc)
        if self.ki > 0.0:
            if self._integral is None or self._integral.shape != ex.shape:
                self._integral = np.zeros_like(ex)
            bound = self.integral_limit / self.ki
            self._integral = np.clip(self._integral + ex * self.dt, -bound, bound)
            force -= p.mass * self.ki * self._integral
        force = limit_force(force, p.mass, self.max_tilt_deg, self.min_lift)

        b3d = _unit(force, _E3)
        b1c = np.stack([np.cos(yaw), np.sin(yaw), np.zeros(n)], axis=-1)
        # When b3d is parallel to the commanded heading, fall back to the current b1
        # so that Rd stays defined (and continuous with the present attitude).
        b2d = _unit(np.cross(b3d, b1c), _unit(np.cross(b3d, rotation[:, :, 0]), b1c))
        b1d = np.cross(b2d, b3d)
        rd = np.stack([b1d, b2d, b3d], axis=-1)

        rdt_r = np.swapaxes(rd, -1, -2) @ rotation
        e_r = 0.5 * vee(rdt_r - np.swapaxes(rdt_r, -1, -2))
        e_omega = body_rates  # Omega_d = 0, see the module docstring.
        inertia = p.inertia
        torque = (
            -self.kR * inertia * e_r
            - self.kOmega * inertia * e_omega
            + np.cross(body_rates, inertia * body_rates)
        )
        # Rotors cannot push down; the mixer would clip a negative request anyway.
        thrust = np.maximum(np.einsum("ni,ni->n", force, rotation[:, :, 2]), 0.0)
        return thrust, torque

    def __call__(
        self,
        position: np.ndarray,
        velocity: np.ndarray,
        rotation: np.ndarray,
        body_rates: np.ndarray,
        target_pos: np.ndarray,
        target_vel: np.ndarray | None = None,
        target_acc: np.ndarray | None = None,
        target_yaw: np.ndarray | float | None = None,
    ) -> np.ndarray:
        """Motor speed command for the current state.

        Args:
            position: Position in the world frame, m, shape (n, 3) or (3,).
            velocity: World-frame velocity, m/s, shape (n, 3) or (3,).
            rotation: Body-to-world rotation R, shape (n, 3, 3) or (3, 3).
            body_rates: Body rates Omega, rad/s, shape (n, 3) or (3,).
            target_pos: Desired position, m, shape (n, 3) or (3,).
            target_vel: Desired velocity, m/s, shape (n, 3) or (3,); default zero.
            target_acc: Desired acceleration (feed-forward), m/s^2, shape (n, 3) or
                (3,); default zero.
            target_yaw: Desired heading, rad, shape (n,) or scalar; default
                ``self.yaw``.

        Returns:
            Signed motor speeds, rad/s, shape (n, 4), or (4,) when ``position`` has
            shape (3,); within ``[-max_motor_speed, max_motor_speed]``.
        """
        position = np.asarray(position, dtype=np.float64)
        single = position.ndim == 1
        thrust, torque = self.wrench(
            position[None] if single else position,
            velocity,
            rotation,
            body_rates,
            target_pos,
            target_vel,
            target_acc,
            target_yaw,
        )
        speeds = wrench_to_motor_speeds(thrust, torque, self.params)
        return speeds[0] if single else speeds
