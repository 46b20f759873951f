"""``QuadEnv``: one quadcopter as a ``gymnasium.Env``, backed by the native core with N = 1.

The full reference (spaces, rewards, episode end, arguments) is the class docstring,
mirrored in docs/environment.md.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from quad_gym import _config
from quad_gym._errors import QuadGymInputError


class QuadEnv(gym.Env[np.ndarray, np.ndarray]):
    """A quadcopter that must hover at a target, fly through waypoints or track a reference.

    ## Description
    A rigid-body quadcopter (docs/conventions.md: world z up, body x forward, plus or X
    rotor layout) simulated in Rust at ``control_hz * substeps`` Hz. Each step holds one
    motor command for ``substeps`` physics steps (default 100 Hz control, 500 Hz
    physics). Tasks: ``"hover"`` (reach and hold a fixed target), ``"waypoint"`` (visit
    a list of waypoints, random by default), ``"square"`` and ``"takeoff-forward"`` (the
    paper's flight patterns as fixed waypoint lists), ``"takeoff_landing"`` (from rest on a
    floor, climb to a hover point, hold it and land back softly; docs/environment.md, "Task
    takeoff_landing") and ``"track"`` (follow a reference
    trajectory over episode time: a figure-8, a circle or a smooth take-off-forward;
    docs/environment.md, "Task track"). Optional realism: domain
    randomization of the airframe, first-order motor lag (one for all motors or one per
    motor), constant wind and gusts, wind over episode time (``wind_schedule``,
    ``gust_bursts``), an external force (:meth:`set_external_force`) and body torque
    (:meth:`set_external_torque`), observation noise, action delay and sensor latency
    (``obs_delay``).

    ## Action Space
    ``Box(-1, 1, (4,), float32)``, one entry per motor (motor numbering in
    docs/conventions.md). In ``action_mode="normalized"`` (default) 0 is hover speed,
    -1 stopped and +1 full speed: the speed magnitude is ``wh + a (w_max - wh)`` for
    ``a >= 0`` and ``wh (1 + a)`` for ``a < 0``, with spin signs (+, -, +, -) applied for
    you. In ``action_mode="rad_s"`` the space is ``Box(-w_max, w_max, (4,), float32)``
    and the action is the signed motor speed in rad/s. ``action_mode="ctbr"``:
    ``Box(-1, 1, (4,), float32)`` of collective thrust (-1 none, 0 hover thrust ``M g``,
    +1 all rotors at ``w_max``; N along body ``b3``) and body rates (roll, pitch, yaw)
    ``a * max_body_rate`` (rad/s, body frame), tracked by a rate loop at the physics
    rate; ``action_mode="thrust_torque"``: the same thrust and body torques
    ``a * max_torque`` (N m, body frame); both through the inverse mixer with
    saturation (docs/environment.md). Any numeric dtype, stride and
    memory order is accepted and gives the same result as a float32 C array; the
    caller's array is never modified; out-of-range values are clipped. A wrong shape,
    NaN/inf, strings, None or object arrays raise ``ValueError``/``TypeError`` naming
    ``actions`` and nothing is stepped.

    ## Observation Space
    ``Box(float32)`` of 22 entries (hover), 25 (waypoint tasks), 30 (takeoff_landing) or
    25 + 6 per ``lookahead`` time (track: 43 by default), world frame unless stated. Unbounded
    fields use the largest float32 as bound (Gymnasium's check_env warns about infinite
    bounds); with rotation noise the rotation entries are unbounded too.

    | index | meaning | frame | unit | bounds |
    |---|---|---|---|---|
    | 0-2 | position error ``p - target`` | world | m | unbounded |
    | 3-5 | velocity ``v`` | world | m/s | unbounded |
    | 6-14 | rotation matrix R (body to world), row-major ``R11 R12 ... R33`` | - | - | [-1, 1] |
    | 15-17 | body rates Omega | body | rad/s | unbounded |
    | 18-21 | previous action as sent, clipped (rad_s mode: command / w_max) | - | - | [-1, 1] |
    | 22-24 | waypoint tasks: next waypoint minus target (0 at the last) | world | m | unbounded |
    | 22-24 | track: reference velocity now | world | m/s | unbounded |
    | 25-30, ... | track, each lookahead: ref. p_r minus p, ref. v_r | world | m, m/s | unbounded |
    | 22-27 | takeoff_landing: reference velocity, acceleration | world | m/s, m/s^2 | unbounded |
    | 28-29 | takeoff_landing: height; time until the reference lands | - | m, s | unbounded |

    On task track ``target`` in 0-2 is the reference position at the episode time
    ``t = step / control_hz``.

    With ``obs_delay=k`` every entry but the previous action is the one observed k steps
    earlier in the episode (noise included), the episode's first before that.

    ## Rewards
    Per step ``r = alive - pos |e| - vel |v| - rate |Omega| - action |a|^2
    - smooth |a - a_prev|^2``, plus ``waypoint_bonus`` when a waypoint is reached and
    ``- crash`` on a crash step; ``e`` is the position error, ``a`` the normalized action.
    Default weights (``reward=dict(...)`` overrides any of them): alive 1.0, pos 1.0,
    vel 0.05, rate 0.05, action 0.01, smooth 0.0, crash 10.0, waypoint_bonus 10.0.

    ## Starting State
    Position: the target plus a uniform offset in a ball of radius ``init_pos_range``
    (1 m); velocity uniform in a ball of ``init_vel_range`` (0.5 m/s); attitude tilted
    by up to ``init_tilt_deg`` (30 deg) about a random horizontal axis with a random
    yaw; body rates uniform in a ball of ``init_rate_range`` (1 rad/s); motors at hover
    speed. Task ``"waypoint"`` starts about ``target`` too; ``"square"`` starts hovering at
    (0, 0, 1) and ``"takeoff-forward"`` at rest, level, on the ground at the origin, both
    without randomization unless ``init_*`` are given; ``"takeoff_landing"`` at rest on the
    floor at the origin with its motors stopped; ``"track"`` likewise on its
    reference, at its start position and velocity. ``reset(options={"state": {...}})``
    starts from a given state instead (see :meth:`reset`).

    ## Episode End
    Termination (a crash): a state the observation cannot represent (NaN, inf, or a
    value beyond float32's range: the integration diverged; reward exactly ``-crash``, so
    rewards are always finite), below ground (``z < 0``, with ``ground=True``), tilt
    ``acos(R33)`` beyond ``max_tilt_deg`` (90 deg), or further than ``max_distance``
    (5 m) from the current target. Truncation: the episode reaches
    ``max_episode_steps`` steps (500 for hover, 1500 for waypoint tasks; 0 or None =
    never). Waypoint tasks hold the last waypoint once all are reached (``success``
    turns True) until truncation. Truncation is the core's, so ``gymnasium.make``
    registers no ``TimeLimit``; ``gymnasium.make("Quad-v0", max_episode_steps=k)`` is
    the exception: Gymnasium consumes that argument itself and adds ``TimeLimit(k)``, so
    such an episode ends at the earlier of ``k`` and the core's limit. Pass
    ``max_episode_steps`` to ``QuadEnv``, ``make_vec`` or ``QuadVecEnv`` to set the
    core's limit.

    The info dict of ``reset`` and ``step`` holds Python scalars: ``success`` (bool:
    hover within ``success_radius`` of the target; waypoint tasks all waypoints
    reached; track: RMS position error so far within ``track_success_rms``),
    ``crashed`` (bool), ``distance`` (float, m, to the current target),
    ``waypoint_index`` (int, index of the current target) and ``episode_step`` (int,
    steps taken in this episode). It never holds wall-clock times.

    ## Seeding
    ``reset(seed=s)`` reseeds the vehicle's random stream (start state, waypoints,
    randomized airframe, wind, gusts, noise), so the same seed and actions give the same
    rollout bit for bit, at any thread count; ``reset()`` without a seed continues the
    stream. ``gymnasium.make_vec("Quad-v0", num_envs=N)`` reset with seed s seeds
    instance i with ``s + i``, so it matches N single envs reset with s, s + 1, ...

    ## Arguments
    Every entry point (``QuadEnv``, ``gymnasium.make``, ``gymnasium.make_vec``,
    ``quad_gym.sb3.QuadVecEnv``) takes the same keyword arguments: the core's config
    keys (docs/env-core.md: ``task``, ``params``, ``model``, ``integrator``,
    ``control_hz``, ``substeps``, ``max_episode_steps``, ``action_mode``,
    ``max_body_rate``, ``rate_gain``, ``max_torque``, ``heading_gain``,
    ``heading_target``, ``rate_integral_gain``, ``target``,
    ``init_*``, ``waypoints``, ``num_waypoints``, ``waypoint_range``,
    ``waypoint_radius``, ``success_radius``, ``trajectory``, ``trajectory_period``,
    ``trajectory_size``, ``lookahead``, ``track_success_rms``, ``reward``, ``max_tilt_deg``,
    ``max_distance``, ``ground``, ``domain_randomization``, ``motor_time_constant``,
    ``motor_scale``, ``action_params``, ``wind_speed``, ``gust_std``, ``gust_tau``,
    ``wind_coefficient``, ``wind_schedule``, ``gust_bursts``, ``obs_noise``, ``action_delay``,
    ``setpoint_delay``, ``obs_delay``, ``battery_charge``)
    plus ``num_threads`` (core worker threads, None = all cores) and ``render_mode``
    (None, ``"rgb_array"`` or ``"human"``). An unknown name raises ``TypeError`` naming
    it; a bad value raises ``ValueError``. ``step`` before the first ``reset`` raises
    ``QuadGymResetNeeded``, ``step`` or ``reset`` after ``close`` ``QuadGymClosedError``
    (docs/reliability.md lists every error).

    ## Version History
    * v0: initial release.

    ## Example
    >>> import gymnasium as gym
    >>> import quad_gym
    >>> env = gym.make("Quad-v0", task="hover")
    >>> obs, info = env.reset(seed=0)
    >>> obs.shape, obs.dtype
    ((22,), dtype('float32'))
    >>> obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    >>> type(reward).__name__, terminated, truncated
    ('float', False, False)
    >>> sorted(info)
    ['crashed', 'distance', 'episode_step', 'success', 'waypoint_index']
    >>> env.close()

    Attributes:
        core: The native ``quad_gym._native.VecCore`` (one instance, autoreset
            "disabled"), for state access (``get_state()``, ``targets()``, ``wind()``,
            ``params_of(0)``, ``hover_action()``).
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["human", "rgb_array"], "render_fps": 100}

    def __init__(self, **kwargs: Any) -> None:
        s = _config.setup("QuadEnv", 1, kwargs, self.metadata["render_modes"], "disabled")
        self.core = s.core
        self.render_mode = s.render_mode
        self.observation_space = s.observation_space
        self.action_space = s.action_space
        self.metadata = {**type(self).metadata, "render_fps": s.render_fps}
        self._bound = s.action_bound
        self._renderer = s.renderer
        self._history = s.history
        self._life = _config.Lifecycle("QuadEnv")

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start a new episode; ``seed`` reseeds the vehicle's random stream.

        ``options`` is None or ``{"state": {...}}``: the start state's ``position``,
        ``velocity``, ``rotation``, ``body_rates`` and/or ``motor_speeds`` (the frames and
        units of ``core.get_state()``, one row) instead of drawn ones; every random draw still
        happens, so the rest of the episode is that of the same seed's plain reset.
        """
        self._life.check_open("reset")
        options = _config.check_options("QuadEnv", options)
        unknown = sorted(set(options) - {"state"})
        if unknown:
            raise QuadGymInputError(
                f"options: QuadEnv.reset takes only 'state', got unknown keys {unknown}"
            )
        seed = _config.check_seed(seed)
        obs = self.core.reset(seed=seed, state=options.get("state"))
        super().reset(seed=seed)
        self._life.was_reset = True
        if self._history is not None:
            self._history.append(self.core.get_state()["position"], np.ones(1, dtype=bool))
            if self.render_mode == "human":
                self.render()
        return obs[0], self._info()

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Apply one action for one control period (see the class docs)."""
        self._life.check_step()
        a = _config.as_actions(action, (4,), self._bound)
        obs, reward, terminated, truncated = self.core.step(a[None])
        if self._history is not None:
            self._history.append(self.core.get_state()["position"])
            if self.render_mode == "human":
                self.render()
        return obs[0], reward.item(0), terminated.item(0), truncated.item(0), self._info()

    def set_external_force(self, forces: Any) -> None:
        """Push the vehicle with a world-frame force, N: shape (3,) (or (1, 3)), any real
        dtype, finite. It acts on every physics step, added to the wind force, through
        resets, until set again (zeros remove it). Through wrappers:
        ``env.unwrapped.set_external_force(f)``.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_force")
        self.core.set_external_force(forces)

    def set_external_torque(self, torques: Any) -> None:
        """Twist the vehicle with a body-frame torque, N m: shape (3,) (or (1, 3)), any real
        dtype, finite. It is added to the rotors' torque on every physics step, through
        resets, until set again (zeros remove it). Through wrappers:
        ``env.unwrapped.set_external_torque(t)``.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_torque")
        self.core.set_external_torque(torques)

    def _info(self) -> dict[str, Any]:
        # item(0) gives Python scalars; "reset" is always False without autoreset
        return {k: v.item(0) for k, v in self.core.info().items() if k != "reset"}

    def render(self) -> np.ndarray | None:
        """RGB frame (480, 480, 3) uint8 in ``"rgb_array"`` mode; draws the window and
        returns None in ``"human"`` mode."""
        if self._renderer is None:
            gym.logger.warn(
                "render: called without a render_mode; pass render_mode='rgb_array' or "
                "'human' when creating the environment"
            )
            return None
        from quad_gym.render import scenes

        if self.render_mode == "human":
            if self._renderer.has_window():
                self._renderer.show(scenes(self.core, self._history)[0])
            return None
        return self._renderer.frame(scenes(self.core, self._history)[0])

    def close(self) -> None:
        """Release the renderer; safe to call more than once. ``step`` and ``reset`` raise
        ``QuadGymClosedError`` afterwards."""
        self._life.closed = True
        if self._renderer is not None:
            self._renderer.close()
