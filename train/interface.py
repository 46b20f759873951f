"""What the policy network sees of the env and how its actions reach the env.

:class:`Interface` bundles optional transforms between ``quad_gym.sb3.QuadVecEnv`` and the
network, switched on by top-level keys of a training config (docs/training.md):

* ``nominal_actions``: actions are mapped to rad/s through the *nominal* airframe;
* ``heading_frame``: the observation is expressed in the vehicle's heading frame;
* ``acceleration``: the observation gains the finite-difference acceleration;
* ``error_integral``: the observation gains the integral of the position error;
* ``precision_bonus``: training reward shaping, a bonus for being within a few cm;
* ``heading_hold``: the observation gains the heading error, and training rewards a
  heading;
* ``history``: the observation gains the velocity, body rates and previous action of the
  last few steps;
* ``target_clip``: the position error the network sees is shortened to at most a length;
* ``hover_inputs``: on the waypoint tasks the network reads the hover task's columns only;
* ``residual``: the policy's action corrects the geometric controller's command.

The acceleration, the integral and the residual need the previous step, so the interface
then carries a small state per instance (previous velocity, integrated error), reset at
the start of each episode. The same object serves training
(:func:`train.session.interface_wrapper`, an SB3 ``VecEnvWrapper``) and deployment
(:class:`train.ppo.Policy`), so both compute identical network inputs. The transforms
themselves are computed in Rust (``quad_gym._native.PolicyInterface``, the same code the
fast trainer's collector runs); this class maps a config onto them and adds the residual
mode's base controller.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from quad_gym import _native
from quad_gym.baselines import MOTOR_SPINS

#: Observation columns (docs/env-core.md, "Observation"), as the core lays them out
#: (``quad_gym._native.OBS_LAYOUT``).
POSITION, VELOCITY, ROTATION, BODY_RATES, PREV_ACTION, NEXT_WAYPOINT = (
    slice(*_native.OBS_LAYOUT[task][name])
    for task, name in [
        ("hover", "position_error"),
        ("hover", "velocity"),
        ("hover", "rotation"),
        ("hover", "body_rates"),
        ("hover", "previous_action"),
        ("waypoint", "next_waypoint_offset"),
    ]
)
#: Env action modes whose action column 0 is a collective thrust.
THRUST_COMMAND_MODES = ("ctbr", "thrust_torque")
#: Gain of the first-order low-pass on the external-acceleration estimate, per step, as the
#: native interface applies it.
_DISTURBANCE_GAIN = _native.PolicyInterface.DISTURBANCE_GAIN
#: Flight spin direction of motors 1-4 (docs/conventions.md), as the simulator defines it.
SPINS = MOTOR_SPINS
#: Env observation columns of task hover, the start of every task's layout: what a policy
#: with ``hover_inputs`` reads.
HOVER_COLUMNS = _native.PolicyInterface.MIN_ENV_DIM
#: The longest observation history (:class:`Interface`), steps.
MAX_HISTORY = 16
#: Policy-observation columns an observation history keeps of each earlier step: velocity
#: (3), body rates (3) and previous action (4), what relates a command to its effect.
HISTORY_COLUMNS = np.r_[VELOCITY, BODY_RATES, PREV_ACTION]


@dataclass
class Memory:
    """Per-instance state of a stateful :class:`Interface`.

    Attributes:
        state: The native interface's state, float64 (n, 12): world-frame velocity of the
            latest observation m/s, integrated position error m s, the acceleration input
            m/s^2 (measured, or the filtered external-acceleration estimate) and the
            thrust axis of the latest observation (columns 0-2, 3-5, 6-8, 9-11).
        raw: The latest env observation (residual mode: the base controller's input),
            (n, obs_dim), float64.
        base_integral: The base controller's integrated position error, m s, (n, 3).
        history: The :data:`HISTORY_COLUMNS` of the policy observations of the last
            ``history`` steps, newest first, (n, 10 history), float32.
    """

    state: np.ndarray
    raw: np.ndarray | None = None
    base_integral: np.ndarray | None = None
    history: np.ndarray | None = None

    @property
    def velocity(self) -> np.ndarray:
        """World-frame velocity of the latest observation, m/s, (n, 3) (a view)."""
        return self.state[:, 0:3]

    @property
    def integral(self) -> np.ndarray:
        """Integrated world-frame position error, m s, (n, 3) (a view)."""
        return self.state[:, 3:6]

    @property
    def acceleration(self) -> np.ndarray:
        """The acceleration input, world frame, m/s^2, (n, 3) (a view)."""
        return self.state[:, 6:9]

    def copy(self) -> Memory:
        """A deep copy."""
        return Memory(*(None if x is None else x.copy() for x in self._fields()))

    def _fields(self) -> tuple:
        return tuple(getattr(self, f.name) for f in fields(self))

    def with_rows(self, rows: np.ndarray) -> Memory:
        """A copy with copies of the rows ``rows`` appended: (n + len(rows)) rows."""
        return Memory(
            *(None if x is None else np.concatenate([x, x[rows]]) for x in self._fields())
        )

    def head(self, n: int) -> Memory:
        """The first ``n`` rows (views)."""
        return Memory(*(None if x is None else x[:n] for x in self._fields()))

    def tail(self, n: int) -> Memory:
        """The rows from ``n`` on (views)."""
        return Memory(*(None if x is None else x[n:] for x in self._fields()))

    def set_rows(self, rows: np.ndarray, other: Memory) -> None:
        """Overwrite the rows ``rows`` with ``other``'s (one row per selected instance)."""
        for mine, theirs in zip(self._fields(), other._fields(), strict=True):
            if mine is not None and theirs is not None:
                mine[rows] = theirs


class Interface:
    """Transforms between env and policy network (see the module docstring).

    **Nominal actions.** The env's "normalized" action mode scales around each
    instance's own (randomized) hover speed, which tells the policy the true mass and
    thrust coefficient. With ``nominal_actions`` the env runs in "rad_s" mode and the
    action ``a`` in [-1, 1]^4 is mapped through the *nominal* airframe, signs
    (+, -, +, -), so a mass or k2 error is a model error the policy must correct, as it
    is for the geometric controller:

    * ``"speed"`` (or true): the env's own map, speed ``wh + a (w_max - wh)`` for a >= 0
      and ``wh (1 + a)`` for a < 0;
    * ``"thrust"``: linear in rotor thrust, ``w^2 = wh^2 + a (w_max^2 - wh^2)`` (clipped
      at 0, so a below ``-wh^2 / (w_max^2 - wh^2)`` stops the motor). Thrust and torque
      are linear in ``w^2``, so zero-mean exploration noise on ``a`` adds zero-mean
      force and torque. Through the kinked, quadratic speed map it adds a mean thrust
      and torque offset, which the policy learns to cancel during training and which
      then reappears as a steady position error (a few cm) when it acts
      deterministically.

    The previous-action columns (rad_s mode: command / w_max) are mapped back to these
    units.

    **Heading frame.** The world-frame vectors (position error, velocity, next-waypoint
    offset, and the added acceleration and error integral) and the rotation matrix are
    expressed in the frame turned by the heading ``psi = atan2(R21, R11)`` about e3:
    ``x -> Rz(psi)^T x``, ``R -> Rz(psi)^T R``. No task rewards a heading (unless heading
    hold is on, below), so nothing is lost, and the network need not learn one control
    law per yaw angle (starts have a uniform random yaw). This was the largest single
    speed-up of hover training.

    **Heading hold** (``heading_hold > 0``) gives the yaw back as an error: the columns
    ``sin(psi - psi_t)`` and ``cos(psi - psi_t)`` for the heading ``psi`` above and the
    target ``psi_t`` (:attr:`heading_target`) are appended last, not turned by the heading
    frame (they are scalars), and the training reward loses
    ``heading_hold * (1 - cos(psi - psi_t))`` per step. A deployed policy holds another
    heading when its interface's ``heading_target`` is set (``policy.interface
    .heading_target = 1.57``); the trained one is the config's.

    **History** (``history = k > 0``) appends, after every other column, the
    :data:`HISTORY_COLUMNS` (velocity, body rates, previous action; heading frame if on) of
    the policy observations of the ``k`` previous steps, newest first: ``10 k`` columns. At
    an episode's start the earlier steps repeat its first observation. From a command and
    the motion that followed over several steps a policy can estimate thrust and drag
    where the acceleration input is one noisy sample (rapid motor adaptation, Kumar et al.,
    RSS 2021). Computed here in Python, so only the Python rollout trains with it, and the
    C export writes ``policy_eval`` alone (the caller keeps the history), as for a residual.

    **Target clip** (``target_clip = r > 0``, m) shortens the position-error columns to at
    most ``r``, keeping their direction: ``e -> e min(1, r / |e|)``, the carrot of
    pure-pursuit guidance. A waypoint 3 m away then looks like one ``r`` away, which a hover
    policy trained on starts farther than ``r`` knows how to fly to; the error integral
    still integrates the true error.

    **Hover inputs** (``hover_inputs``) makes the network read the hover task's columns
    only (:data:`HOVER_COLUMNS`): on the waypoint tasks the next-waypoint offset is
    dropped and the current waypoint is the target, so a policy trained on task hover
    flies waypoint, square and takeoff-forward one waypoint at a time. The C export reads
    the same first columns of the env's observation.

    **Acceleration** ``(v_t - v_{t-1}) / dt`` (zero on an episode's first step) and the
    **error integral** ``sum_k clip(e_k, +-error_clip) dt`` (clipped to
    ``+-error_integral`` m s per axis)
    are appended, in that order, after the env's columns. Without them a feed-forward
    policy cannot tell a steady wind or mass error from its own manoeuvres and is left
    with a steady position error; with either, it can cancel it.

    Args:
        params: The nominal airframe, in any form ``quad_gym.baselines.as_params`` takes.
        nominal_actions: Map actions through the nominal airframe (env in rad_s mode).
        heading_frame: Express the observation in the heading frame.
        acceleration: Append an acceleration, m/s^2: true or ``"measured"``, the finite
            difference of the velocity; ``"external"`` (needs ``nominal_actions`` or
            ``thrust_command``), the low-passed difference between it and the
            acceleration the nominal model predicts from the last command: an estimate of
            the wind and model-error acceleration.
        error_integral: Append the integrated position error, clipped to this, m s
            (0 = off).
        control_dt: Env step, s (for the acceleration and the integral).
        error_clip: The integrand is the position error clipped to this per axis, m, so
            that the large errors right after a start do not wind the integral up.
        integral_radius: If positive, integrate only while the distance to the target
            is below this, m (conditional integration, a second anti-windup measure).
        precision_bonus: Training only: reward added per step,
            ``precision_bonus * exp(-(d / precision_radius)^2)`` for distance ``d`` (m)
            to the target. The env's linear distance penalty barely tells 1 cm from
            5 cm once rewards are normalized; this makes the last centimetres pay.
        precision_radius: Width of that bonus, m.
        residual: ``"geometric"``: residual policy. The env command is the geometric
            controller's (``quad_gym.baselines.GeometricController`` with
            :data:`quad_gym.baselines.TUNED_GAINS`, set point = the env's target, run on
            the observation and the nominal airframe) with the policy's action added in
            rotor-thrust units: ``w^2 = w_geo^2 + residual_scale * a (w_max^2 - wh^2)``.
            Needs ``nominal_actions: thrust``. None (default): the policy flies alone.
        residual_scale: Authority of the residual, a fraction of the thrust range above
            hover per motor.
        heading_hold: Weight ``W`` >= 0 of the heading hold (0 = off): append the
            heading-error columns and, in training, add ``-W (1 - cos(psi - psi_t))``
            per step to the reward.
        heading_target: The heading to hold ``psi_t``, rad (0: b1 along world +x).
        thrust_command: The env's action column 0 is a collective thrust (action modes
            ``ctbr`` and ``thrust_torque``; :meth:`from_config` sets it from the env's
            mode): the ``"external"`` acceleration predicts the thrust from it.
        history: Earlier steps appended to the observation (0 = off), at most
            :data:`MAX_HISTORY`.
        target_clip: The longest position error the network sees, m (0 = off).
        hover_inputs: Read only the hover task's observation columns on every task.
    """

    def __init__(
        self,
        params: Any = "generic",
        nominal_actions: bool | str = False,
        heading_frame: bool = False,
        acceleration: bool | str = False,
        error_integral: float = 0.0,
        control_dt: float = 0.01,
        error_clip: float = 0.1,
        integral_radius: float = 0.0,
        precision_bonus: float = 0.0,
        precision_radius: float = 0.05,
        residual: str | None = None,
        residual_scale: float = 0.1,
        heading_hold: float = 0.0,
        heading_target: float = 0.0,
        thrust_command: bool = False,
        history: int = 0,
        target_clip: float = 0.0,
        hover_inputs: bool = False,
    ) -> None:
        """Read the nominal hover and maximum motor speeds (rad/s)."""
        from quad_gym.baselines import as_params

        p = as_params(params)
        self.w_max = float(p.max_motor_speed)
        self.w_hover = p.hover_speed()
        if nominal_actions not in (False, True, "speed", "thrust"):
            raise ValueError(
                f"nominal_actions: expected false, true, 'speed' or 'thrust', "
                f"got {nominal_actions!r}"
            )
        self.nominal_actions = bool(nominal_actions)
        self.thrust_actions = nominal_actions == "thrust"
        # Rotor thrust over k2 (rad^2/s^2) at hover and at full speed.
        self.u_hover, self.u_max = self.w_hover**2, self.w_max**2
        self.heading_frame = bool(heading_frame)
        if acceleration not in (False, True, "measured", "external"):
            raise ValueError(
                f"acceleration: expected false, true, 'measured' or 'external', "
                f"got {acceleration!r}"
            )
        self.acceleration = bool(acceleration)
        self.external = acceleration == "external"
        self.thrust_command = bool(thrust_command) and not self.nominal_actions
        self.k2_over_mass = float(p.k2 / p.mass)
        self.gravity = float(p.gravity)
        self.error_integral = float(error_integral or 0.0)
        self.control_dt = float(control_dt)
        self.error_clip = float(error_clip)
        self.integral_radius = float(integral_radius or 0.0)
        self.precision_bonus = float(precision_bonus or 0.0)
        self.precision_radius = float(precision_radius)
        if residual not in (None, False, "geometric"):
            raise ValueError(f"residual: expected null or 'geometric', got {residual!r}")
        self.residual = residual or None
        self.residual_scale = float(residual_scale)
        self.base = None
        if self.residual:
            if not self.thrust_actions:
                raise ValueError("residual: needs nominal_actions: thrust")
            if not 0.0 < self.residual_scale <= 1.0:
                raise ValueError(f"residual_scale: expected in (0, 1], got {residual_scale!r}")
            from quad_gym.baselines import TUNED_GAINS, GeometricController

            self.base = GeometricController(p, dt=self.control_dt, **TUNED_GAINS)
        self.heading_hold = _number("heading_hold", heading_hold)
        if isinstance(history, bool) or not isinstance(history, int | np.integer):
            raise TypeError(f"history: expected a whole number of steps, got {history!r}")
        if not 0 <= history <= MAX_HISTORY:
            raise ValueError(f"history: expected 0 to {MAX_HISTORY} steps, got {history}")
        self.history = int(history)
        self.target_clip = _number("target_clip", target_clip)
        if not isinstance(hover_inputs, bool | np.bool_):
            raise TypeError(f"hover_inputs: expected true or false, got {hover_inputs!r}")
        self.hover_inputs = bool(hover_inputs)
        # Builds the native interface, which checks the settings.
        self.heading_target = heading_target

    @property
    def heading_target(self) -> float:
        """The heading the policy holds, rad; settable on a deployed policy."""
        return self._heading_target

    @heading_target.setter
    def heading_target(self, value: float) -> None:
        self._heading_target = _number("heading_target", value)
        self._native = _native.PolicyInterface(self.settings())

    def settings(self, low: Any = None, high: Any = None) -> dict[str, Any]:
        """The native interface's settings (``quad_gym._native.PolicyInterface``,
        ``Collector``): this interface's, with the action bounds ``low`` and ``high`` (4
        values each) for a policy without nominal actions (default: unbounded); nominal
        actions are bounded to [-1, 1]."""
        nominal = None
        if self.nominal_actions:
            nominal = "thrust" if self.thrust_actions else "speed"
            low = high = None
        acceleration = None
        if self.acceleration:
            acceleration = "external" if self.external else "measured"
        bound = 1.0 if self.nominal_actions else np.inf
        return {
            "nominal": nominal,
            "w_hover": self.w_hover,
            "w_max": self.w_max,
            "spins": [float(x) for x in SPINS],
            "heading_frame": self.heading_frame,
            "acceleration": acceleration,
            "thrust_command": self.thrust_command,
            "k2_over_mass": self.k2_over_mass,
            "gravity": self.gravity,
            "error_integral": self.error_integral,
            "control_dt": self.control_dt,
            "error_clip": self.error_clip,
            "integral_radius": self.integral_radius,
            "target_clip": self.target_clip,
            "precision_bonus": self.precision_bonus,
            "precision_radius": self.precision_radius,
            "heading_hold": self.heading_hold,
            "heading_target": self.heading_target,
            "low": [-bound] * 4 if low is None else [float(x) for x in low],
            "high": [bound] * 4 if high is None else [float(x) for x in high],
        }

    @classmethod
    def from_config(cls, config: dict[str, Any]) -> Interface:
        """The interface a training config asks for."""
        env = config.get("env", {})
        return cls(
            env.get("params", "generic"),
            config.get("nominal_actions", False),
            config.get("heading_frame", False),
            config.get("acceleration", False),
            config.get("error_integral", 0.0),
            1.0 / float(env.get("control_hz", 100.0)),
            config.get("error_clip", 0.1),
            config.get("integral_radius", 0.0),
            config.get("precision_bonus", 0.0),
            config.get("precision_radius", 0.05),
            config.get("residual"),
            config.get("residual_scale", 0.1),
            config.get("heading_hold", 0.0),
            config.get("heading_target", 0.0),
            env.get("action_mode") in THRUST_COMMAND_MODES,
            config.get("history", 0),
            config.get("target_clip", 0.0),
            config.get("hover_inputs", False),
        )

    @property
    def identity(self) -> bool:
        """True when no transform is on."""
        return not (
            self.nominal_actions
            or self.heading_frame
            or self.stateful
            or self.precision_bonus
            or self.heading_hold
            or self.target_clip
            or self.hover_inputs
        )

    @property
    def stateful(self) -> bool:
        """True when observations or actions depend on earlier steps (acceleration,
        integral, the residual's base controller, a history)."""
        return (
            self.acceleration
            or self.error_integral > 0.0
            or self.residual is not None
            or self.history > 0
        )

    def extra_dims(self) -> int:
        """Columns appended after the env's observation."""
        native = self._vector_dims() + 2 * int(self.heading_hold > 0.0)
        return native + len(HISTORY_COLUMNS) * self.history

    def _vector_dims(self) -> int:
        """The appended columns that are world-frame 3-vectors (the heading frame turns
        them)."""
        return 3 * int(self.acceleration) + 3 * int(self.error_integral > 0.0)

    def act(self, actions: np.ndarray, memory: Memory | None = None) -> np.ndarray:
        """Policy actions (n, 4) (or (4,)) to env actions: rad/s with nominal actions,
        float32.

        Residual mode needs ``memory``, the state :meth:`observe` returned for the
        observations the actions answer; it advances the base controller's integrator
        in it.
        """
        if not self.nominal_actions:
            return np.asarray(actions, dtype=np.float32)
        single = np.ndim(actions) == 1
        if self.residual:
            if memory is None or memory.raw is None:
                raise ValueError(
                    "memory: a residual policy's actions need the state observe() returned "
                    "for the same observations"
                )
            a = np.clip(np.asarray(actions, dtype=np.float64), -1.0, 1.0)
            base = self._base_thrust(memory)
            span = self.residual_scale * (self.u_max - self.u_hover)
            u = np.clip(base + np.reshape(a, base.shape) * span, 0.0, self.u_max)
            out = (SPINS * np.sqrt(u)).astype(np.float32)
            return out[0] if single else out
        rows = np.ascontiguousarray(np.reshape(actions, (-1, 4)), dtype=np.float32)
        out = self._native.act(rows)
        return out[0] if single else out

    def _base_thrust(self, memory: Memory) -> np.ndarray:
        """Squared motor speeds (n, 4) the base controller commands for ``memory.raw``."""
        raw = memory.raw
        n = raw.shape[0]
        self.base.integral = memory.base_integral
        w = self.base(
            raw[:, POSITION],
            raw[:, VELOCITY],
            raw[:, ROTATION].reshape(n, 3, 3),
            raw[:, BODY_RATES],
            target_pos=np.zeros(3),
        )
        memory.base_integral = self.base.integral
        return np.square(w)

    def shape_rewards(self, rewards: np.ndarray, obs: np.ndarray) -> np.ndarray:
        """Rewards (n,) plus the precision bonus and minus the heading-hold cost for env
        observations ``obs`` (n, d)."""
        if not (self.precision_bonus or self.heading_hold):
            return rewards
        shaping = self._native.shaping(_rows(obs))
        return (rewards + shaping).astype(rewards.dtype)

    def heading_error(self, obs: np.ndarray) -> np.ndarray:
        """``psi - psi_t``, rad, float64 (n,), for env observations ``obs`` (n, d): the
        heading ``psi = atan2(R21, R11)`` less :attr:`heading_target`, not wrapped."""
        return self._native.heading_error(_rows(obs))

    def observe(
        self,
        obs: np.ndarray,
        memory: Memory | None = None,
        starts: np.ndarray | None = None,
    ) -> tuple[np.ndarray, Memory | None]:
        """Env observations to policy observations.

        Args:
            obs: Env observations, (n, obs_dim) (or (obs_dim,)); not modified.
            memory: The state after the previous observation; None = every instance
                starts an episode here.
            starts: Bool (n,): instances whose episode starts with this observation.

        Returns:
            ``(policy_obs, memory)``: float32 (n, obs_dim + extra_dims()) and the new
            state (None for a stateless interface).
        """
        single = np.ndim(obs) == 1
        rows = _rows(obs)
        if self.hover_inputs:
            rows = np.ascontiguousarray(rows[:, :HOVER_COLUMNS])
        n = rows.shape[0]
        fresh = None if starts is None else np.ascontiguousarray(starts, dtype=bool)
        state = None if memory is None else memory.state
        out, state = self._native.observe(rows, state, fresh)
        if self.stateful:
            if state is None:
                state = np.zeros((n, _native.PolicyInterface.STATE_WIDTH))
            new = Memory(state)
            if self.residual:
                restart = np.ones(n, dtype=bool) if memory is None else fresh
                integral = np.zeros((n, 3)) if memory is None else memory.base_integral.copy()
                if restart is not None:
                    integral[restart] = 0.0
                new.raw = rows.astype(np.float64)
                new.base_integral = integral
            if self.history:
                out = self._stack(out, memory, fresh, new)
            memory = new
        else:
            memory = None
        return (out[0] if single else out), memory

    def _stack(
        self, out: np.ndarray, memory: Memory | None, fresh: np.ndarray | None, new: Memory
    ) -> np.ndarray:
        """``out`` with the history appended; ``new.history`` advanced by one step."""
        now = out[:, HISTORY_COLUMNS]
        start = np.tile(now, (1, self.history))
        if memory is None or memory.history is None:
            past = start
        else:
            past = memory.history.copy()
            if fresh is not None:
                past[fresh] = start[fresh]
        new.history = np.concatenate([now, past[:, : -len(HISTORY_COLUMNS)]], axis=1)
        return np.concatenate([out, past], axis=1)


def _rows(obs: np.ndarray) -> np.ndarray:
    """``obs`` as a C-contiguous float32 (n, d) array (a (d,) row becomes (1, d))."""
    rows = np.asarray(obs, dtype=np.float32)
    return np.ascontiguousarray(rows[None] if rows.ndim == 1 else rows)


def _number(key: str, value: Any) -> float:
    """``value`` as a finite float.

    Raises:
        TypeError: It is not a real number (a bool is not one).
        ValueError: It is not finite.
    """
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"{key}: expected a number, got {type(value).__name__}")
    x = float(value)
    if not np.isfinite(x):
        raise ValueError(f"{key}: expected a finite number, got {value!r}")
    return x
