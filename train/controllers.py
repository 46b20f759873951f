"""The controllers :mod:`train.evaluate` flies: open-loop schedules, the geometric SE(3)
controller and learned policies, behind one interface (:class:`Controller`).

Each acts on a batch of instances of a ``quad_gym._native.VecCore`` at the control period
:data:`CONTROL_DT`; the baselines command rad/s motor speeds from the nominal airframe.
Every feedback controller measures the vehicle through the env's observation, with its
``obs_noise`` (:func:`measured_state`), as a learned policy does.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from typing import Any

import numpy as np

from train.interface import BODY_RATES, POSITION, ROTATION, VELOCITY

#: Control period of every scenario, s (the env's default 100 Hz).
CONTROL_DT = 0.01


def measured_state(
    obs: np.ndarray, core: Any, targets: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """What a controller measures of the vehicle: the env's observation as a state.

    The observation (docs/env-core.md, "Observation") holds the position error, the
    velocity, the rotation matrix (row-major) and the body rates, each with the scenario's
    ``obs_noise``; the position is the error plus the instance's target. Without noise the
    observation is the state rounded to float32, so the state itself (float64) is
    returned then: the same measurement, with noiseless results as before. With sensor
    latency (``obs_delay``) the observation is an earlier state's, so it is read, and its
    position error is relative to that time's target (``targets``).

    Args:
        obs: The env's observations, (n, obs_dim) float32.
        core: The ``VecCore`` they came from (for the targets and the noise setting).
        targets: The targets (n, 3) the observed position errors are relative to, m;
            None: the current ones.

    Returns:
        ``position`` (n, 3) m, ``velocity`` (n, 3) m/s, ``rotation`` (n, 3, 3) and
        ``body_rates`` (n, 3) rad/s, float64.
    """
    config = core.config
    noise = config["obs_noise"]
    noisy = any(float(v) for v in (noise.values() if isinstance(noise, Mapping) else [noise]))
    if not noisy and not config["obs_delay"]:
        return core.get_state()
    obs = np.asarray(obs, dtype=np.float64)
    return {
        "position": obs[:, POSITION] + (core.targets() if targets is None else targets),
        "velocity": obs[:, VELOCITY],
        "rotation": obs[:, ROTATION].reshape(-1, 3, 3),
        "body_rates": obs[:, BODY_RATES],
    }


class Controller:
    """A controller flying a batch of quadcopters through a ``VecCore``.

    Attributes:
        name: Label in tables and plots.
        action_mode: The env action mode of the commands :meth:`act` returns.
    """

    name = "controller"
    action_mode = "rad_s"

    @property
    def action_config(self) -> dict[str, Any]:
        """Env keys the commands need: ``action_mode`` and its options."""
        return {"action_mode": self.action_mode}

    def reset(self, core: Any) -> None:
        """Start of a batch of episodes (clears integrators and the like)."""

    def act(self, obs: np.ndarray, core: Any, step: int) -> np.ndarray:
        """Commands for all instances at control step ``step``, float32 (n, 4)."""
        raise NotImplementedError


class OpenLoop(Controller):
    """Open-loop motor speeds: the nominal hover speeds (hover), or the square's schedule.

    The square's schedule is :func:`quad_gym.baselines.fit_open_loop_schedule` for the
    nominal airframe: differential flatness refined by iterative learning control on the
    nominal simulator.
    """

    name = "open-loop"

    def __init__(self, task: str, params: Any = "generic") -> None:
        """Build the schedule of ``task`` for the nominal airframe ``params``."""
        from quad_gym.baselines import as_params, fit_open_loop_schedule

        p = as_params(params)
        self.schedule = None
        self.hover = p.hover_motor_speeds().astype(np.float32)
        if task != "hover":
            self.schedule = fit_open_loop_schedule(task, p, control_dt=CONTROL_DT)

    def act(self, obs: np.ndarray, core: Any, step: int) -> np.ndarray:
        """The schedule's row for this step, the same for every instance."""
        row = self.hover if self.schedule is None else self.schedule(step * CONTROL_DT)
        return np.ascontiguousarray(np.broadcast_to(row, (core.num_envs, 4)), dtype=np.float32)


class Geometric(Controller):
    """:class:`quad_gym.baselines.GeometricController` with an integral term (a PID).

    Hover and waypoint: set point at the env's target. Track: the reference of the observation
    (:func:`track_reference`). Square: tracks the pattern's reference
    trajectory (position, velocity and acceleration feed-forward) in time; or, with
    ``corners``, flies to the env's current waypoint (a set point that steps to the next
    corner once this one is reached), the task the waypoint policies fly.

    The default gains place the closed position loop ``s^3 + kv s^2 + kx s + ki`` at a
    pair of poles with natural frequency 2.5 rad/s and damping 0.9 and a real pole at
    1 rad/s (``kv = 2 zeta w + a``, ``kx = w^2 + 2 zeta w a``, ``ki = a w^2``), about six
    times slower than the controller's 16 rad/s attitude loop. The integrator removes
    the steady error that wind and a mass or k2 error otherwise leave (without it,
    0.1 m per 1 m/s^2 of unmodelled acceleration); its limit of 5 m/s^2 covers a 20%
    thrust deficit with margin. These gains beat the controller's defaults (kx = 4,
    kv = 3.6, no integrator) in every scenario here.
    """

    name = "geometric"

    def __init__(
        self,
        task: str,
        params: Any = "generic",
        corners: bool = False,
        **gains: float,
    ) -> None:
        """Controller for the nominal airframe ``params``; ``corners``: set points at the
        env's waypoints in place of a pattern's timed reference (named
        ``"geometric, corners"``); ``gains`` (kx, kv, ki, integral_limit, kR, kOmega)
        override :data:`quad_gym.baselines.TUNED_GAINS`."""
        from quad_gym.baselines import PATTERNS, TUNED_GAINS, GeometricController, get_pattern

        self.task = task
        timed = task in PATTERNS and not corners
        self.pattern = get_pattern(task) if timed else None
        if corners:
            self.name = "geometric, corners"
        self.ctrl = GeometricController(params, dt=CONTROL_DT, **{**TUNED_GAINS, **gains})
        self._targets: deque[np.ndarray] | None = None

    def reset(self, core: Any) -> None:
        """Clear the integrator and the targets kept for sensor latency."""
        self.ctrl.reset()
        self._targets = deque(maxlen=int(core.config["obs_delay"]) + 1)

    def act(self, obs: np.ndarray, core: Any, step: int) -> np.ndarray:
        """SE(3) control towards the target (hover) or the reference at ``step``, from the
        measured state (:func:`measured_state`)."""
        # With obs_delay = k the observation is of step max(step - k, 0): the oldest kept.
        if self._targets is None:
            self._targets = deque(maxlen=int(core.config["obs_delay"]) + 1)
        self._targets.append(core.targets())
        s = measured_state(obs, core, self._targets[0])
        if self.task == "track":
            ref_pos, ref_vel, ref_acc = core.targets(), *track_reference(obs, core)
        elif self.pattern is None:
            ref_pos, ref_vel, ref_acc = core.targets(), None, None
        else:
            ref = self.pattern.reference(step * CONTROL_DT)
            ref_pos, ref_vel, ref_acc = ref.position, ref.velocity, ref.acceleration
        w = self.ctrl(
            s["position"], s["velocity"], s["rotation"], s["body_rates"], ref_pos, ref_vel, ref_acc
        )
        return np.ascontiguousarray(w, dtype=np.float32)


def track_reference(obs: np.ndarray, core: Any) -> tuple[np.ndarray, np.ndarray]:
    """Task track: the reference's velocity now (m/s) and acceleration (m/s^2), world frame,
    (n, 3) each, from the observation: the velocity column, and the acceleration from the
    velocities now and at the first two lookahead times ``h1 < h2`` (exact for a
    velocity quadratic in time)."""
    h1, h2 = (float(h) for h in core.config["lookahead"][:2])
    layout = core.obs_layout
    v0, v1, v2 = (
        obs[:, slice(*layout[name])].astype(np.float64)
        for name in ("reference_velocity", "lookahead_0_velocity", "lookahead_1_velocity")
    )
    acc = (h2**2 * (v1 - v0) - h1**2 * (v2 - v0)) / (h1 * h2 * (h2 - h1))
    return v0, acc


class Learned(Controller):
    """A trained policy (:func:`train.ppo.load_policy`), deterministic.

    A policy trained at a lower control rate than the env it flies (``control_hz`` in its
    training config, e.g. 50 Hz in a 100 Hz scenario) acts every ``hold``-th step and its
    action is held in between (zero-order hold), which is what its training env did over
    its longer control period.

    Args:
        policy: Anything with ``predict(obs, deterministic=True) -> (actions, state)``
            and an ``action_mode`` attribute; optionally ``env_kwargs`` (its training
            env's keyword arguments, for ``control_hz``).
        name: Label in tables and plots.
    """

    def __init__(self, policy: Any, name: str = "learned") -> None:
        """Wrap ``policy``."""
        self.policy = policy
        self.name = name
        self.state: Any = None
        self.action_mode = getattr(policy, "action_mode", "normalized")
        self._action_config = dict(getattr(policy, "action_config", None) or {})
        env = getattr(policy, "env_kwargs", None) or {}
        self.control_hz = float(env.get("control_hz", 100.0))
        self.hold = 1
        self.actions: np.ndarray | None = None

    @property
    def action_config(self) -> dict[str, Any]:
        """The policy's training action mode and its options."""
        return {**self._action_config, "action_mode": self.action_mode}

    def reset(self, core: Any) -> None:
        """Forget the policy's state (all episodes start together); match its rate to
        the env's."""
        self.state = None
        self.actions = None
        self.hold = hold_steps(self.control_hz, float(core.config["control_hz"]))

    def act(self, obs: np.ndarray, core: Any, step: int) -> np.ndarray:
        """The policy's mean action, new every ``hold`` steps."""
        if self.actions is None or step % self.hold == 0:
            actions, self.state = self.policy.predict(obs, self.state, deterministic=True)
            self.actions = np.ascontiguousarray(actions, dtype=np.float32)
        return self.actions


def hold_steps(policy_hz: float, env_hz: float) -> int:
    """Env steps per policy step: ``env_hz / policy_hz``, which must be a whole number."""
    ratio = env_hz / policy_hz
    steps = round(ratio)
    if steps < 1 or abs(steps - ratio) > 1e-9 * ratio:
        raise ValueError(
            f"control_hz: the policy acts at {policy_hz} Hz, which does not divide the "
            f"env's {env_hz} Hz; train it at a rate that does (for 100 Hz: 50, 25, 20 Hz)"
        )
    return steps
