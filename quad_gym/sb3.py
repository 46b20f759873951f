"""``QuadVecEnv``: a stable-baselines3 ``VecEnv`` over the native core (same-step autoreset).

Importing this module imports stable-baselines3 (and torch); ``import quad_gym`` alone
does not, as the package loads ``quad_gym.sb3`` on first use.

>>> from quad_gym.sb3 import QuadVecEnv
>>> venv = QuadVecEnv(num_envs=4, task="hover")
>>> obs = venv.reset()
>>> obs.shape
(4, 22)
>>> venv.close()
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from quad_gym import _config
from quad_gym._errors import QuadGymInputError, QuadGymTypeError

__all__ = ["QuadVecEnv"]


class QuadVecEnv(VecEnv):
    """N quadcopters as a stable-baselines3 ``VecEnv``, stepped in one native call.

    Spaces, reward and episode end are those of :class:`quad_gym.env.QuadEnv`;
    ``observation_space``/``action_space`` are per instance, as SB3 expects.
    Autoreset is same-step: an instance that ends on a step is reset within it, the
    returned observation is the first of its new episode, and its info holds
    ``terminal_observation`` (the last observation of the ended episode) and
    ``TimeLimit.truncated`` (truncated and not terminated), so SB3 bootstraps
    truncated episodes from the terminal observation. Works under ``VecMonitor``
    and ``VecNormalize``.

    Args:
        num_envs: Number of instances N (>= 1).
        **kwargs: The keyword arguments of :class:`quad_gym.env.QuadEnv`
            (``render_mode`` here is None or ``"rgb_array"``).

    ``step_wait`` returns ``(obs float32 (N, D), rewards float32 (N,), dones bool
    (N,), infos)`` with one dict per instance holding ``TimeLimit.truncated``; where
    an episode ended it also holds ``terminal_observation``, ``is_success`` (SB3's
    key for success, read by its logger and by ``VecMonitor``), ``crashed``,
    ``distance``, ``waypoint_index`` and ``episode_step`` (steps of the episode that
    just ran). The per-step values of those keys for every instance are in
    ``venv.core.info()``. Values are Python scalars. (Per-instance dicts are built
    only where something ended because SB3's list-of-dicts interface otherwise
    dominates the step time at large N.)

    Seeding follows SB3: ``seed(s)`` makes the next ``reset()`` seed instance i with
    ``s + i`` (the same as ``QuadEnv`` reset with ``s + i``); ``seed(None)`` draws
    s at random. The core has no reset options, so ``set_options`` accepts only
    empty dicts.

    ``get_attr``/``env_method`` address the adapter itself, returning one entry per
    requested index, except that ``get_attr("params")`` gives each instance's
    (possibly randomized) airframe dict and ``env_method("render")`` each
    instance's frame. ``set_attr`` sets an adapter attribute and, as every instance
    shares it, accepts only all indices. ``env_is_wrapped`` is always False (no
    gymnasium wrappers inside).

    Attributes:
        core: The native ``quad_gym._native.VecCore`` (autoreset "same_step").
    """

    def __init__(self, num_envs: int = 1, **kwargs: Any) -> None:
        s = _config.setup("QuadVecEnv", num_envs, kwargs, ["rgb_array"], "same_step")
        self.core = s.core
        self.render_mode = s.render_mode
        self._bound = s.action_bound
        self._shape = (self.core.num_envs, 4)
        self._actions: np.ndarray | None = None
        self._renderer = s.renderer
        self._history = s.history
        super().__init__(self.core.num_envs, s.observation_space, s.action_space)
        self.metadata["render_fps"] = s.render_fps
        self._life = _config.Lifecycle("QuadVecEnv")

    def seed(self, seed: int | None = None) -> list[int | None]:
        """Seed the next ``reset()``: instance i gets ``seed + i`` (None: a random seed).

        Raises:
            QuadGymTypeError: ``seed`` is not an int (or is a bool).
            QuadGymInputError: Negative, or ``seed + num_envs - 1`` beyond 64 bits.
        """
        return list(super().seed(_config.check_seed(seed, self.num_envs)))

    def set_options(self, options: list[dict] | dict | None = None) -> None:
        """Options of the next ``reset()``: the core takes none, so only empty dicts.

        Raises:
            QuadGymTypeError: An entry is neither a dict nor None.
        """
        for o in options if isinstance(options, list) else [options]:
            _config.check_options("QuadVecEnv", o)
        super().set_options(options)

    def reset(self) -> np.ndarray:
        """Reset every instance (seeded by a preceding ``seed()``, if any)."""
        self._life.check_open("reset")
        if any(self._options):
            raise QuadGymInputError(
                f"options: QuadVecEnv.reset takes no options, got {self._options}"
            )
        obs = self.core.reset(seed=_config.check_seed(self._seeds[0], self.num_envs))
        self._life.was_reset = True
        info = self.core.info()
        self.reset_infos = _infos(info, np.arange(self.num_envs))
        self._reset_seeds()
        self._reset_options()
        if self._history is not None:
            self._history.append(
                self.core.get_state()["position"], np.ones(self.num_envs, dtype=bool)
            )
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        """Check and store the actions of the next ``step_wait``."""
        self._life.check_step("step_async")
        self._actions = _config.as_actions(actions, self._shape, self._bound)

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict]]:
        """Step all instances with the stored actions (see the class docs)."""
        actions, self._actions = self._actions, None
        if actions is None:
            # As for a call without its required argument: a TypeError.
            raise QuadGymTypeError("step_wait: no actions given; call step_async(actions) first")
        obs, reward, terminated, truncated = self.core.step(actions)
        dones = terminated | truncated
        infos = [{"TimeLimit.truncated": t} for t in (truncated & ~terminated).tolist()]
        if dones.any():
            done_idx = np.flatnonzero(dones)
            final = self.core.final_obs()
            for i, extra in zip(done_idx.tolist(), _infos(self.core.info(), done_idx), strict=True):
                infos[i].update(extra)
                infos[i]["terminal_observation"] = final[i]
        if self._history is not None:
            self._history.append(self.core.get_state()["position"], dones)
        return obs, reward.astype(np.float32), dones, infos

    def close(self) -> None:
        """Release the renderer; safe to call more than once. ``step``, ``step_async`` and
        ``reset`` raise ``QuadGymClosedError`` afterwards."""
        self._life.closed = True
        if self._renderer is not None:
            self._renderer.close()

    def get_images(self) -> list[np.ndarray | None]:
        """One RGB frame per instance (``render_mode="rgb_array"``), else Nones."""
        return self._frames(range(self.num_envs))

    def _frames(self, indices: Any) -> list[np.ndarray | None]:
        if self._renderer is None:
            return [None for _ in indices]
        from quad_gym.render import scenes

        return [self._renderer.frame(s) for s in scenes(self.core, self._history, indices)]

    def set_external_force(self, forces: Any) -> None:
        """Push each instance with a world-frame force, N: shape (N, 3), or (3,) for all,
        any real dtype, finite. It acts on every physics step, added to the wind force,
        through resets, until set again (zeros remove it). ``VecNormalize`` and
        ``VecMonitor`` pass the call through.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_force")
        self.core.set_external_force(forces)

    def set_external_torque(self, torques: Any) -> None:
        """Twist each instance with a body-frame torque, N m: shape (N, 3), or (3,) for all,
        any real dtype, finite. It is added to the rotors' torque on every physics step,
        through resets, until set again (zeros remove it). ``VecNormalize`` and
        ``VecMonitor`` pass the call through.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_torque")
        self.core.set_external_torque(torques)

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        """Attribute of the adapter (or ``"params"`` per instance), one per index."""
        idx = list(self._get_indices(indices))
        if attr_name == "params":
            return [self.core.params_of(i) for i in idx]
        value = getattr(self, attr_name)
        return [value for _ in idx]

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        """Set an adapter attribute; all instances share it, so indices must be all."""
        idx = sorted(self._get_indices(indices))
        if idx != list(range(self.num_envs)):
            raise QuadGymInputError(
                f"indices: QuadVecEnv instances share attribute {attr_name!r}; "
                f"expected all {self.num_envs} indices (None), got {idx}"
            )
        setattr(self, attr_name, value)

    def env_method(
        self, method_name: str, *method_args: Any, indices: Any = None, **method_kwargs: Any
    ) -> list[Any]:
        """Call an adapter method once per index (``"render"``: each instance's frame)."""
        idx = list(self._get_indices(indices))
        if method_name == "render":
            return self._frames(idx)
        method = getattr(self, method_name)
        return [method(*method_args, **method_kwargs) for _ in idx]

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        """No instance is a gymnasium env, so none is wrapped."""
        return [False for _ in self._get_indices(indices)]


def _infos(info: dict[str, Any], idx: np.ndarray) -> list[dict[str, Any]]:
    """One dict per instance in ``idx`` from the core's per-instance info arrays."""
    # "reset" only concerns next-step autoreset; SB3's logger reads success as "is_success"
    columns = {
        ("is_success" if k == "success" else k): v[idx].tolist()
        for k, v in info.items()
        if k != "reset"
    }
    keys = tuple(columns)
    # All columns have len(idx) entries; strict zips cost twice as much per instance.
    return [dict(zip(keys, row, strict=False)) for row in zip(*columns.values(), strict=False)]
