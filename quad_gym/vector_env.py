"""``QuadVectorEnv``: N quadcopters as one ``gymnasium.vector.VectorEnv`` (one native call
per step for all N).

Made by ``gymnasium.make_vec("Quad-v0", num_envs=N)`` (the registered vector entry point);
never a Sync/Async wrapper of single envs. Spaces, rewards and episode end are those of
:class:`quad_gym.env.QuadEnv`.
"""

from __future__ import annotations

import copy
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from quad_gym import _config
from quad_gym._errors import QuadGymInputError


class QuadVectorEnv(VectorEnv):
    """N independent quadcopters stepped together by the native core.

    Each instance behaves exactly like :class:`quad_gym.env.QuadEnv` (same spaces,
    reward, termination and truncation; see its docs), with next-step autoreset
    (``metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP``): an instance that
    terminated or truncated on step t is reset on step t + 1, where its action is ignored
    and it returns its first observation with reward 0 and terminated/truncated False.
    The observation returned on step t is the final observation of the ended episode
    (no ``final_obs`` key is needed in this mode).

    Args:
        num_envs: Number of instances N (>= 1).
        **kwargs: The keyword arguments of :class:`quad_gym.env.QuadEnv`
            (``render_mode`` here is None or ``"rgb_array"``).

    Seeding: ``reset(seed=s)`` seeds instance i with ``s + i`` (only the instances it
    resets), so it matches N ``QuadEnv`` reset with s, s + 1, ... The rollout is bitwise
    independent of N and of the thread count.

    Partial reset: ``reset(options={"reset_mask": mask})`` with a bool array of shape
    (N,) and at least one True resets only those instances (and cancels their pending
    autoreset); the returned observation still covers all N, the info only the reset
    ones.

    Exact start: ``reset(options={"state": {...}})`` starts the instances reset from the
    given ``position``, ``velocity``, ``rotation``, ``body_rates`` and/or ``motor_speeds``
    (world frame and units of ``core.get_state()``; one row per instance reset, in index
    order, or one row for all) instead of drawing them; parts left out are drawn as usual.
    Every random draw still happens, so the rest of the episode (airframe, wind, noise) is
    that of the same seed's plain reset.

    Info (``reset`` and ``step``): arrays of shape (N,) with a ``_key`` bool mask each,
    Gymnasium's vector convention: ``success``, ``crashed``, ``distance`` (float32, m),
    ``waypoint_index`` (int32), ``episode_step`` (int32) and ``reset`` (the instance was
    autoreset on this step). No returned array is shared with anything the caller holds:
    the native core rewrites an array from an earlier step only once nothing references it
    any more (Python's reference count), so this is unobservable and saves allocating,
    zero-filling and wrapping about 16 arrays per step.

    ``render()`` returns a tuple of N RGB frames in ``"rgb_array"`` mode, which is what
    ``gymnasium.wrappers.vector.RecordVideo`` expects (each frame takes tens of
    milliseconds to draw, so record with small N).

    Attributes:
        core: The native ``quad_gym._native.VecCore`` (autoreset "next_step").
    """

    metadata: ClassVar[dict[str, Any]] = {
        "render_modes": ["rgb_array"],
        "render_fps": 100,
        "autoreset_mode": AutoresetMode.NEXT_STEP,
    }

    def __init__(self, num_envs: int = 1, **kwargs: Any) -> None:
        s = _config.setup(
            "QuadVectorEnv", num_envs, kwargs, self.metadata["render_modes"], "next_step"
        )
        self.core = s.core
        self.num_envs = self.core.num_envs
        self.render_mode = s.render_mode
        self.single_observation_space = s.observation_space
        self.single_action_space = s.action_space
        self.observation_space = batch_box(self.single_observation_space, self.num_envs)
        self.action_space = batch_box(self.single_action_space, self.num_envs)
        self.metadata = {**type(self).metadata, "render_fps": s.render_fps}
        self._shape = (self.num_envs, 4)
        self._bound = s.action_bound
        self._renderer = s.renderer
        self._history = s.history
        self._life = _config.Lifecycle("QuadVectorEnv")

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset all instances, or those of ``options["reset_mask"]``, from
        ``options["state"]`` where given; see the class docs."""
        self._life.check_open("reset")
        mask, state = self._reset_options(options)
        seed = _config.check_seed(seed, self.num_envs)
        obs = self.core.reset(seed=seed, mask=mask, state=state)
        super().reset(seed=seed)
        self._life.was_reset = True
        info = self.core.info()
        if self._history is not None:
            restart = np.ones(self.num_envs, dtype=bool) if mask is None else mask
            self._history.append(self.core.get_state()["position"], restart)
        return obs, _with_masks(info, mask)

    def _reset_options(self, options: dict[str, Any] | None) -> tuple[np.ndarray | None, Any]:
        options = _config.check_options("QuadVectorEnv", options)
        unknown = sorted(set(options) - {"reset_mask", "state"})
        if unknown:
            raise QuadGymInputError(
                f"options: expected any of 'reset_mask', 'state', got unknown keys {unknown}"
            )
        state = options.get("state")
        if "reset_mask" not in options:
            return None, state
        mask = _config.check_mask(options["reset_mask"], self.num_envs, "options['reset_mask']")
        return mask, state

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Step all N instances with actions of shape (N, 4); see the class docs."""
        self._life.check_step()
        a = _config.as_actions(actions, self._shape, self._bound)
        obs, reward, terminated, truncated, info = self.core.step_with_info(a)
        if self._history is not None:
            self._history.append(self.core.get_state()["position"], info["reset"])
        return obs, reward, terminated, truncated, info

    def set_external_force(self, forces: Any) -> None:
        """Push each instance with a world-frame force, N: shape (N, 3), or (3,) for all,
        any real dtype, finite. It acts on every physics step, added to the wind force,
        through resets, until set again (zeros remove it). Through wrappers:
        ``envs.unwrapped.set_external_force(f)``.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_force")
        self.core.set_external_force(forces)

    def set_external_torque(self, torques: Any) -> None:
        """Twist each instance with a body-frame torque, N m: shape (N, 3), or (3,) for all,
        any real dtype, finite. It is added to the rotors' torque on every physics step,
        through resets, until set again (zeros remove it). Through wrappers:
        ``envs.unwrapped.set_external_torque(t)``.

        Raises:
            QuadGymInputError: A wrong shape or a non-finite value (nothing changes).
            QuadGymTypeError: Not real numbers.
        """
        self._life.check_open("set_external_torque")
        self.core.set_external_torque(torques)

    def render(self) -> tuple[np.ndarray, ...] | None:
        """A tuple of N (480, 480, 3) uint8 frames in ``"rgb_array"`` mode, else None."""
        if self._renderer is None:
            gym.logger.warn(
                "render: called without a render_mode; pass render_mode='rgb_array' "
                "when creating the environment"
            )
            return None
        from quad_gym.render import scenes

        return tuple(self._renderer.frame(s) for s in scenes(self.core, self._history))

    def close_extras(self, **kwargs: Any) -> None:
        """Release the renderer; ``step`` and ``reset`` raise ``QuadGymClosedError``
        afterwards."""
        self._life.closed = True
        if self._renderer is not None:
            self._renderer.close()


def batch_box(space: gym.spaces.Box, n: int) -> gym.spaces.Box:
    """``gymnasium.vector.utils.batch_space(space, n)`` with the bounds stored once.

    The batched space equals Gymnasium's (same shape, dtype, bounds and RNG state), but
    its ``low``, ``high``, ``bounded_below`` and ``bounded_above`` are read-only views of
    the single space's arrays broadcast along the first axis (stride 0), instead of N
    copies: those take 260 bytes per instance for the observation and action spaces
    together, 260 MB at N = 1,000,000.
    """
    if not isinstance(space, gym.spaces.Box):
        return batch_space(space, n)
    out = copy.deepcopy(space)
    shape = (n, *space.shape)
    out._shape = shape
    for name in ("low", "high", "bounded_below", "bounded_above"):
        setattr(out, name, np.broadcast_to(getattr(space, name), shape))
    return out


def _with_masks(info: dict[str, np.ndarray], present: np.ndarray | None) -> dict[str, Any]:
    """Add Gymnasium's ``_key`` masks (fresh arrays; all True where ``present`` is None)."""
    n = len(next(iter(info.values())))
    # One allocation for all masks; each key gets its own row, so none aliases another.
    masks = np.empty((len(info), n), dtype=bool)
    masks[:] = True if present is None else present
    out: dict[str, Any] = {}
    for j, (key, value) in enumerate(info.items()):
        out[key] = value
        out["_" + key] = masks[j]
    return out
