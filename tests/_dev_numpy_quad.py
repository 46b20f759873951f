"""Small NumPy quadcopter model with the ``quad_gym.Sim`` interface (test helper).

Implements ``docs/conventions.md`` (models ``rigid`` and ``seed``) with the paper's
scheme: improved Euler (Heun) on body rates and velocity, ``R <- R exp(hat(Omega) dt)``
by Rodrigues' formula (paper eqs. 55, 63) using the step's mean body rate, and the
trapezoid rule on position. It serves as an independent cross-check of the Rust
simulator and as a stand-in where the native module is not built.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from quad_gym.baselines.mixer import as_params, motor_speeds_to_wrench

_E3 = np.array([0.0, 0.0, 1.0])


def hat(vectors: np.ndarray) -> np.ndarray:
    """Skew matrices of vectors (..., 3) -> (..., 3, 3), ``hat(u) v = u x v``."""
    x, y, z = vectors[..., 0], vectors[..., 1], vectors[..., 2]
    zero = np.zeros_like(x)
    return np.stack(
        [
            np.stack([zero, -z, y], axis=-1),
            np.stack([z, zero, -x], axis=-1),
            np.stack([-y, x, zero], axis=-1),
        ],
        axis=-2,
    )


def expm_so3(vectors: np.ndarray) -> np.ndarray:
    """Rodrigues' formula exp(hat(w)), paper eq. 55; (..., 3) -> (..., 3, 3)."""
    angle = np.linalg.norm(vectors, axis=-1)[..., None, None]
    k = hat(vectors)
    small = angle < 1e-8
    safe = np.where(small, 1.0, angle)
    a = np.where(small, 1.0 - angle**2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - angle**2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    return np.eye(3) + a * k + b * (k @ k)


class NumpySim:
    """Batched rigid-body quadcopter, a subset of the ``quad_gym.Sim`` API.

    Args:
        params: Anything :func:`quad_gym.baselines.mixer.as_params` accepts.
        n: Number of vehicles.
        dt: Physics step, s.
        model: ``"rigid"`` (Euler's equations) or ``"seed"`` (no gyroscopic term).
    """

    def __init__(
        self,
        params: Any = "generic",
        n: int = 1,
        dt: float = 0.002,
        model: str = "rigid",
    ) -> None:
        self.params = as_params(params)
        self.n = int(n)
        self.dt = float(dt)
        self.model = model
        self.time = 0.0
        self._force = np.zeros((self.n, 3))
        self.reset()

    def reset(self) -> None:
        """Hover at the origin: p = v = 0, R = I, Omega = 0, motors at hover."""
        self.position = np.zeros((self.n, 3))
        self.velocity = np.zeros((self.n, 3))
        self.rotation = np.broadcast_to(np.eye(3), (self.n, 3, 3)).copy()
        self.body_rates = np.zeros((self.n, 3))
        self.motor_speeds = np.broadcast_to(self.params.hover_motor_speeds(), (self.n, 4)).copy()

    def get_state(self) -> dict[str, np.ndarray]:
        """Copies of position, velocity, rotation, body_rates and motor_speeds."""
        return {
            "position": self.position.copy(),
            "velocity": self.velocity.copy(),
            "rotation": self.rotation.copy(),
            "body_rates": self.body_rates.copy(),
            "motor_speeds": self.motor_speeds.copy(),
        }

    def set_state(self, **state: np.ndarray | None) -> None:
        """Overwrite any subset of the state for all vehicles (rows broadcast)."""
        for name, value in state.items():
            if value is not None:
                current = getattr(self, name)
                setattr(self, name, np.broadcast_to(value, current.shape).astype(float))

    def set_external_force(self, force: np.ndarray) -> None:
        """World-frame force (n, 3) or (3,), N, held until changed."""
        self._force = np.broadcast_to(np.asarray(force, float), (self.n, 3)).copy()

    def _angular_acc(self, omega: np.ndarray, torque: np.ndarray) -> np.ndarray:
        inertia = self.params.inertia
        if self.model == "seed":
            return torque / inertia
        return (torque - np.cross(omega, inertia * omega)) / inertia

    def _linear_acc(
        self, rotation: np.ndarray, velocity: np.ndarray, thrust: np.ndarray
    ) -> np.ndarray:
        p = self.params
        v_body = np.einsum("nji,nj->ni", rotation, velocity)
        drag = np.einsum("nij,nj->ni", rotation, p.drag * v_body)
        return (thrust[:, None] * rotation[:, :, 2] + self._force - drag) / p.mass - p.gravity * _E3

    def step(self, motor_speeds: np.ndarray, substeps: int = 1) -> None:
        """Hold a command for ``substeps`` physics steps.

        Args:
            motor_speeds: Signed commands, rad/s, shape (n, 4) or (4,); clipped to
                ``[-max_motor_speed, max_motor_speed]``.
            substeps: Number of physics steps of ``dt`` each.
        """
        p = self.params
        command = np.clip(
            np.broadcast_to(np.asarray(motor_speeds, float), (self.n, 4)),
            -p.max_motor_speed,
            p.max_motor_speed,
        )
        dt = self.dt
        for _ in range(substeps):
            if p.motor_time_constant > 0.0:
                self.motor_speeds = self.motor_speeds + dt / p.motor_time_constant * (
                    command - self.motor_speeds
                )
            else:
                self.motor_speeds = command.copy()
            thrust, torque = motor_speeds_to_wrench(self.motor_speeds, p)
            omega = self.body_rates
            k1 = self._angular_acc(omega, torque)
            k2 = self._angular_acc(omega + dt * k1, torque)
            omega_new = omega + 0.5 * dt * (k1 + k2)
            rotation_new = self.rotation @ expm_so3(0.5 * (omega + omega_new) * dt)
            a1 = self._linear_acc(self.rotation, self.velocity, thrust)
            a2 = self._linear_acc(rotation_new, self.velocity + dt * a1, thrust)
            velocity_new = self.velocity + 0.5 * dt * (a1 + a2)
            self.position = self.position + 0.5 * dt * (self.velocity + velocity_new)
            self.velocity = velocity_new
            self.rotation = rotation_new
            self.body_rates = omega_new
            self.time += dt
