"""Type stubs of the native module ``quad_gym._native`` (built from crates/quad-py)."""

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

__version__: str
LANES: int
#: Flight spin direction of motors 1-4, +1 counter-clockwise seen from above (the sign of
#: each motor's speed, and of its thrust per unit |w| w, when it lifts).
MOTOR_SPINS: tuple[float, float, float, float]
#: Keys of a parameter dict (``QuadParams.to_dict``), in field order.
PARAM_KEYS: tuple[str, ...]
#: The keys that describe the airframe itself: needed unless a preset supplies them.
REQUIRED_PARAM_KEYS: tuple[str, ...]
#: The keys of the effects beyond the ideal rotor (motor lag, drag, ground effect, rotor
#: drag), each off unless given.
OPTIONAL_PARAM_KEYS: tuple[str, ...]
#: The env config keys of an action mode: ``action_mode`` and its options.
ACTION_KEYS: tuple[str, ...]
#: Each task's observation columns under its default config: task name to column name to
#: ``(start, stop)``, in column order (``VecCore.obs_layout`` for a given config).
OBS_LAYOUT: dict[str, dict[str, tuple[int, int]]]

def _panic_in(method: str | None) -> None:
    """For tests: calls of ``method`` ("Sim.set_state", ...) panic inside their guard."""

def check_seed(seed: Any, num_envs: int = 1) -> int | None:
    """A reset seed as a plain int (None stays None), as every env's ``reset`` checks it."""

def check_mask(mask: Any, num_envs: int, name: str = "mask") -> npt.NDArray[np.bool_]:
    """A reset mask as every env's ``reset`` checks it, returned as given: a numpy bool
    array of shape (num_envs,) with at least one True; the messages name ``name``."""

_ArrayLike = npt.ArrayLike
_EnvIds = int | Sequence[int] | npt.NDArray[np.integer[Any]] | npt.NDArray[np.bool_] | None

class QuadParams:
    """Physical parameters of one quadcopter (SI units; see docs/conventions.md)."""

    def __init__(self, preset: str = "generic", **overrides: Any) -> None: ...
    @staticmethod
    def preset(name: str) -> QuadParams: ...
    @staticmethod
    def presets() -> list[str]: ...
    @staticmethod
    def from_dict(d: dict[str, Any]) -> QuadParams: ...
    def to_dict(self) -> dict[str, Any]: ...
    def validate(self) -> None: ...
    def hover_speed(self) -> float:
        """Motor speed magnitude that carries the weight, rad/s."""
    def hover_speeds(self) -> list[float]:
        """Signed hover speeds (+wh, -wh, +wh, -wh), rad/s."""
    def hover_thrust(self) -> float:
        """Thrust needed to hover, N."""
    def max_rotor_thrust(self) -> float:
        """Largest thrust of one rotor, at max_motor_speed, N."""
    def thrust_to_weight(self) -> float: ...
    def mixer(self) -> list[list[float]]:
        """Rows (T, tau_x, tau_y, tau_z) per unit |w_i| w_i, columns motors 1..4."""
    def allocation(self) -> list[list[float]]:
        """Rows (T, tau_x, tau_y, tau_z) per unit rotor thrust k2 sigma_i |w_i| w_i (N),
        sigma = MOTOR_SPINS, columns motors 1..4."""
    @property
    def mass(self) -> float:
        """kg."""
    @property
    def inertia(self) -> tuple[float, float, float]:
        """Body diagonal (I11, I22, I33), kg m^2."""
    @property
    def arm_length(self) -> float:
        """m."""
    @property
    def k1(self) -> float:
        """Reaction torque coefficient, N m s^2."""
    @property
    def k2(self) -> float:
        """Thrust coefficient, N s^2."""
    @property
    def gravity(self) -> float:
        """m/s^2."""
    @property
    def max_motor_speed(self) -> float:
        """rad/s."""
    @property
    def motor_time_constant(self) -> float | tuple[float, float, float, float]:
        """s (0 = instant): one float when all four motors share it, else motors 1..4."""
    @property
    def drag(self) -> tuple[float, float, float]:
        """Linear body drag, N s/m."""
    @property
    def layout(self) -> Literal["plus", "x"]: ...
    @property
    def ground_effect(self) -> float:
        """Ground-effect strength k (1 = Cheeseman-Bennett, 0 = off)."""
    @property
    def rotor_radius(self) -> float:
        """m (the ground effect's length scale)."""
    @property
    def rotor_drag(self) -> tuple[float, float, float]:
        """Rotor drag (c1, c2, c3), N s/m per rad/s of summed rotor speed (0 = off)."""
    @property
    def motor_scale(self) -> tuple[float, float, float, float]:
        """Per-motor thrust and torque multipliers (1 = nominal rotor)."""
    def ground_effect_gain(self, z: float) -> float:
        """Thrust gain of the ground effect at height z (m) over z = 0."""
    @property
    def thrust_curve(self) -> tuple[float, float]:
        """Thrust-curve shape (c1, c2), dimensionless ((0, 0) = constant coefficients)."""
    @property
    def motor_kv(self) -> float:
        """Motor speed per volt of the voltage cap, rad/s/V (0 = no cap)."""
    @property
    def battery_capacity(self) -> float:
        """Battery charge when full, C (A s; 0 = never drains)."""
    @property
    def battery_resistance(self) -> float:
        """Battery internal resistance, ohm (0 = no sag)."""
    @property
    def battery_ocv(self) -> list[float]:
        """Open-circuit voltage at states of charge 0, 0.1, ..., 1, V (11 values)."""
    @property
    def power_draw(self) -> tuple[float, float]:
        """Electrical power (P0 W, kappa W/N): P = P0 + kappa * total rotor thrust."""
    def rotor_thrust(self, w: float) -> float:
        """Thrust of one nominal rotor at speed w (rad/s), N, with the thrust curve."""
    def reachable_speed(self, v: float) -> float:
        """Largest motor speed magnitude at supply voltage v (V), rad/s."""
    def battery_voltage(
        self, charge: float, motor_speeds: tuple[float, float, float, float] | list[float]
    ) -> tuple[float, float]:
        """(terminal voltage V, current A) at state of charge `charge` and rotor speeds."""

class Sim:
    """A batch of n quadcopters (see docs/sim-api.md)."""

    def __init__(
        self,
        params: str | QuadParams | dict[str, Any] | None = None,
        n: int = 1,
        dt: float = 0.002,
        model: Literal["rigid", "seed"] = "rigid",
        integrator: Literal["euler", "rk4"] = "euler",
        num_threads: int | None = None,
    ) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def dt(self) -> float:
        """Physics step, s."""
    @property
    def time(self) -> float:
        """Simulated time since construction, s."""
    @property
    def model(self) -> str: ...
    @property
    def integrator(self) -> str: ...
    @property
    def params(self) -> QuadParams: ...
    num_threads: int | None
    def params_of(self, i: int) -> dict[str, Any]: ...
    def set_params(
        self, params: str | QuadParams | dict[str, Any], env_ids: _EnvIds = None
    ) -> None: ...
    def get_state(self) -> dict[str, npt.NDArray[np.float64]]:
        """position (n,3) m, velocity (n,3) m/s, rotation (n,3,3), body_rates (n,3) rad/s,
        motor_speeds (n,4) rad/s."""
    @property
    def position(self) -> npt.NDArray[np.float64]: ...
    @property
    def velocity(self) -> npt.NDArray[np.float64]: ...
    @property
    def rotation(self) -> npt.NDArray[np.float64]: ...
    @property
    def body_rates(self) -> npt.NDArray[np.float64]: ...
    @property
    def motor_speeds(self) -> npt.NDArray[np.float64]: ...
    def finite(self) -> npt.NDArray[np.bool_]:
        """bool (n,): each instance's state is finite (stepping never checks it)."""
    @property
    def battery_charge(self) -> npt.NDArray[np.float64]:
        """(n,) state of charge in [0, 1] (1 = full; `reset` refills it)."""
    @property
    def battery_voltage(self) -> npt.NDArray[np.float64]:
        """(n,) battery terminal voltage, V, under the load of the current motor speeds."""
    def set_battery_charge(self, charge: float | _ArrayLike, env_ids: _EnvIds = None) -> None:
        """State of charge in [0, 1] for `env_ids` (all by default): one number or one each."""
    def set_state(
        self,
        position: _ArrayLike | None = None,
        velocity: _ArrayLike | None = None,
        rotation: _ArrayLike | None = None,
        body_rates: _ArrayLike | None = None,
        motor_speeds: _ArrayLike | None = None,
        env_ids: _EnvIds = None,
    ) -> None: ...
    def reset(self, env_ids: _EnvIds = None) -> None: ...
    def step(self, motor_speeds: _ArrayLike, substeps: int = 1) -> None:
        """Hold signed motor commands (n,4) rad/s for `substeps` physics steps."""
    def set_external_force(self, force: _ArrayLike) -> None:
        """World-frame force (n,3) or (3,), N."""
    def external_force(self) -> npt.NDArray[np.float64]: ...
    def set_external_torque(self, torque: _ArrayLike) -> None:
        """Body-frame torque (n,3) or (3,), N m, added to the rotors' torque."""
    def external_torque(self) -> npt.NDArray[np.float64]: ...

class VecCore:
    """N task instances on the native batch (see docs/env-core.md)."""

    def __init__(
        self,
        num_envs: int,
        config: dict[str, Any] | None = None,
        autoreset: Literal["next_step", "same_step", "disabled"] = "next_step",
        num_threads: int | None = None,
    ) -> None: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    @property
    def obs_layout(self) -> dict[str, tuple[int, int]]:
        """The observation's columns: name to ``(start, stop)``, in column order."""
    @property
    def num_threads(self) -> int:
        """Threads a step runs on (the count asked for, capped at the available cores)."""
    @property
    def config(self) -> dict[str, Any]: ...
    @property
    def autoreset(self) -> str: ...
    def reset(
        self,
        seed: int | None = None,
        mask: npt.NDArray[np.bool_] | None = None,
        state: dict[str, _ArrayLike] | None = None,
    ) -> npt.NDArray[np.float32]:
        """Fresh (num_envs, obs_dim) float32 observations; instance i is seeded with seed + i.

        `state` gives any of position, velocity, rotation, body_rates, motor_speeds of the
        instances reset (one row each, or one row for all) instead of drawing them."""
    def step(
        self, actions: npt.NDArray[np.float32]
    ) -> tuple[
        npt.NDArray[np.float32],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        npt.NDArray[np.bool_],
    ]:
        """float32 C-contiguous (num_envs, 4) actions -> obs, reward, terminated, truncated."""
    def step_with_info(
        self, actions: npt.NDArray[np.float32]
    ) -> tuple[
        npt.NDArray[np.float32],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        npt.NDArray[np.bool_],
        dict[str, npt.NDArray[Any]],
    ]:
        """``step`` plus the step's info dict with Gymnasium's ``_key`` masks."""
    def final_obs(self) -> npt.NDArray[np.float32]: ...
    def info(self) -> dict[str, npt.NDArray[Any]]: ...
    def get_state(self) -> dict[str, npt.NDArray[np.float64]]: ...
    def targets(self) -> npt.NDArray[np.float64]: ...
    def touchdown_speed(self) -> npt.NDArray[np.float32]:
        """takeoff_landing: each episode's fastest touchdown so far, (num_envs,) m/s."""
    def wind(self) -> npt.NDArray[np.float64]: ...
    def set_external_force(self, forces: _ArrayLike) -> None:
        """World-frame force per instance, N: (num_envs, 3) or (3,) for all; held till set again."""
    def external_force(self) -> npt.NDArray[np.float64]:
        """(num_envs, 3) float64: the force set per instance (zeros when none)."""
    def set_external_torque(self, torques: _ArrayLike) -> None:
        """Body-frame torque per instance, N m: (num_envs, 3) or (3,) for all; held till set."""
    def external_torque(self) -> npt.NDArray[np.float64]:
        """(num_envs, 3) float64: the torque set per instance (zeros when none)."""
    def params_of(self, i: int) -> dict[str, Any]: ...
    def hover_action(self) -> npt.NDArray[np.float32]: ...

class PpoLearner:
    """PPO's update for a tanh MLP actor-critic on one flat float32 parameter array
    (layout: :attr:`layout`)."""
    def __init__(
        self,
        actor_sizes: list[int],
        critic_sizes: list[int],
        num_threads: int | None = None,
        eps: float | None = None,
    ) -> None: ...
    @property
    def n_params(self) -> int: ...
    @property
    def steps(self) -> int:
        """Adam steps taken so far."""
    @property
    def layout(self) -> list[tuple[str, list[int]]]: ...
    def act(
        self,
        params: npt.NDArray[np.float32],
        obs: npt.NDArray[np.float32],
        noise: npt.NDArray[np.float32] | None = None,
    ) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.float32], npt.NDArray[np.float32]]:
        """(n, obs_dim) -> actions (n, act_dim), values (n,), log-probabilities (n,)."""
    def update(
        self,
        params: npt.NDArray[np.float32],
        obs: npt.NDArray[np.float32],
        actions: npt.NDArray[np.float32],
        logp_old: npt.NDArray[np.float32],
        advantages: npt.NDArray[np.float32],
        returns: npt.NDArray[np.float32],
        seed: int | None = None,
        **settings: Any,
    ) -> dict[str, float]:
        """``n_epochs`` of minibatch steps; ``params`` updated in place."""
    def loss_and_gradient(
        self,
        params: npt.NDArray[np.float32],
        obs: npt.NDArray[np.float32],
        actions: npt.NDArray[np.float32],
        logp_old: npt.NDArray[np.float32],
        advantages: npt.NDArray[np.float32],
        returns: npt.NDArray[np.float32],
        **settings: Any,
    ) -> tuple[float, npt.NDArray[np.float32]]: ...
