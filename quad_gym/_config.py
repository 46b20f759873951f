"""Keyword arguments, spaces and action conversion shared by every quad_gym entry point.

``QuadEnv``, ``QuadVectorEnv`` and ``quad_gym.sb3.QuadVecEnv`` accept the same keyword
arguments: the config keys of the native core (docs/env-core.md, ``max_episode_steps``
among them) plus ``num_threads`` and ``render_mode``. The native core is the one source of
the valid config keys, their defaults and their checks; this module only splits off the
two wrapper-level arguments, names unknown ones, builds the core, the spaces (from the
normalized config) and the renderer, and turns actions into the float32 C-contiguous
array the core requires.
"""

from __future__ import annotations

import difflib
import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces

from quad_gym import _native
from quad_gym._errors import (
    QuadGymClosedError,
    QuadGymInputError,
    QuadGymResetNeeded,
    QuadGymTypeError,
)

#: Arguments the Python wrappers consume; everything else goes to the core as config.
WRAPPER_KEYS = ("num_threads", "render_mode")

#: Stand-in for an infinite bound. Gymnasium's ``check_env`` warns about infinite Box
#: bounds, so unbounded observation fields use the largest float32, as Gymnasium's own
#: CartPole does for its velocities.
UNBOUNDED = float(np.finfo(np.float32).max)

#: Observation index ranges (docs/env-core.md, "Observation"), as the core lays them out.
ROTATION = slice(*_native.OBS_LAYOUT["hover"]["rotation"])
PREVIOUS_ACTION = slice(*_native.OBS_LAYOUT["hover"]["previous_action"])

_NUMERIC_KINDS = frozenset("fiu")


@functools.cache
def config_keys() -> frozenset[str]:
    """The native core's config keys, read once from a default one-instance core."""
    return frozenset(_native.VecCore(1, {}, "disabled", 1).config)


@dataclass(frozen=True)
class EnvArgs:
    """Keyword arguments of an entry point, split by consumer.

    Attributes:
        config: Config dict for ``VecCore`` (only the keys the caller gave).
        num_threads: Worker threads of the core, None = all cores.
        render_mode: None or one of the entry point's ``metadata["render_modes"]``.
    """

    config: dict[str, Any]
    num_threads: int | None
    render_mode: str | None


def parse_kwargs(owner: str, kwargs: Mapping[str, Any], render_modes: Sequence[str]) -> EnvArgs:
    """Check an entry point's keyword arguments and split them.

    Args:
        owner: Name of the entry point, for messages (``"QuadEnv"``).
        kwargs: The keyword arguments as given.
        render_modes: Render modes the entry point supports.

    Returns:
        The arguments split into core config and wrapper arguments.

    Raises:
        QuadGymTypeError: An argument name is unknown (the message names it).
        QuadGymInputError: ``render_mode`` is not one of ``render_modes``.
    """
    valid = config_keys().union(WRAPPER_KEYS)
    unknown = sorted(set(kwargs) - valid)
    if unknown:
        hints = []
        for name in unknown:
            close = difflib.get_close_matches(name, valid, n=1)
            hints.append(f"{name!r} (did you mean {close[0]!r}?)" if close else repr(name))
        raise QuadGymTypeError(
            f"{owner}: unexpected keyword argument {', '.join(hints)}; "
            f"expected any of {', '.join(sorted(valid))}"
        )
    config = {k: v for k, v in kwargs.items() if k not in WRAPPER_KEYS}
    render_mode = kwargs.get("render_mode")
    # Only a string can be a mode; `in` on other objects (arrays) may raise or broadcast.
    if render_mode is not None and (
        not isinstance(render_mode, str) or render_mode not in render_modes
    ):
        raise QuadGymInputError(
            f"render_mode: expected None or one of {list(render_modes)}, got {render_mode!r}"
        )
    return EnvArgs(config, kwargs.get("num_threads"), render_mode)


@dataclass(frozen=True)
class Setup:
    """What every entry point builds from its keyword arguments.

    Attributes:
        core: The native ``VecCore``.
        render_mode: None or a checked render mode.
        observation_space: Single-instance observation space.
        action_space: Single-instance action space.
        action_bound: Largest action magnitude (see :func:`action_bound`).
        renderer: A ``quad_gym.render.QuadRenderer``, None without a render mode.
        history: A ``quad_gym.render.PathHistory`` of all instances, None without one.
    """

    core: Any
    render_mode: str | None
    observation_space: spaces.Box
    action_space: spaces.Box
    action_bound: float
    renderer: Any
    history: Any

    @property
    def render_fps(self) -> float:
        """Frames per second of a rendering: one frame per env step."""
        return float(self.core.config["control_hz"])


def setup(
    owner: str,
    num_envs: int,
    kwargs: Mapping[str, Any],
    render_modes: Sequence[str],
    autoreset: str,
) -> Setup:
    """Check an entry point's keyword arguments and build its core, spaces and renderer.

    Args:
        owner: Name of the entry point, for messages.
        num_envs: Number of instances of the core.
        kwargs: The entry point's keyword arguments (see :func:`parse_kwargs`).
        render_modes: Render modes the entry point supports.
        autoreset: Autoreset mode of the core.
    """
    args = parse_kwargs(owner, kwargs, render_modes)
    core = _native.VecCore(num_envs, args.config, autoreset, args.num_threads)
    renderer = history = None
    if args.render_mode is not None:
        from quad_gym.render import PathHistory, QuadRenderer

        renderer = QuadRenderer(args.render_mode, core.config["control_hz"])
        history = PathHistory(core.num_envs)
    return Setup(
        core=core,
        render_mode=args.render_mode,
        observation_space=observation_space(core),
        action_space=action_space(core),
        action_bound=action_bound(core),
        renderer=renderer,
        history=history,
    )


def action_bound(core: Any) -> float:
    """Largest action magnitude: 1 in "normalized" mode, ``max_motor_speed`` in "rad_s"."""
    if core.config["action_mode"] == "rad_s":
        return float(core.params_of(0)["max_motor_speed"])
    return 1.0


def action_space(core: Any) -> spaces.Box:
    """Single-instance action space: ``Box(-b, b, (4,), float32)``, ``b = action_bound``."""
    bound = action_bound(core)
    return spaces.Box(-bound, bound, shape=(4,), dtype=np.float32)


def _noise_on(obs_noise: Any, field: str) -> bool:
    if isinstance(obs_noise, Mapping):
        return bool(obs_noise.get(field, 0.0))
    return bool(obs_noise)


def observation_space(core: Any) -> spaces.Box:
    """Single-instance observation space (see the table in docs/environment.md).

    Rotation entries lie in [-1, 1] unless rotation noise is on; the previous action lies
    in [-1, 1]; every other field is unbounded (``UNBOUNDED``).
    """
    high = np.full(core.obs_dim, UNBOUNDED, dtype=np.float32)
    if not _noise_on(core.config["obs_noise"], "rotation"):
        high[ROTATION] = 1.0
    high[PREVIOUS_ACTION] = 1.0
    return spaces.Box(-high, high, dtype=np.float32)


def check_seed(seed: Any, num_envs: int = 1) -> int | None:
    """A reset seed as a plain int (None stays None), checked by the core
    (``quad_gym._native.check_seed``) as ``VecCore.reset`` checks it.

    Instance i gets ``seed + i``, so ``seed + num_envs - 1`` must stay below 2^64.

    Raises:
        QuadGymTypeError: Not an integer (e.g. a list: instance i always gets seed + i), or
            a bool.
        QuadGymInputError: Negative, or ``seed + num_envs - 1`` beyond 64 bits.
    """
    from quad_gym._native import check_seed as native_check

    return native_check(seed, num_envs)


def check_mask(mask: Any, num_envs: int, name: str = "mask") -> np.ndarray:
    """A reset mask, checked by the core (``quad_gym._native.check_mask``) as
    ``VecCore.reset`` checks it, and returned as given.

    Raises:
        QuadGymTypeError: Not a numpy bool array.
        QuadGymInputError: Not of shape ``(num_envs,)``, or all False.
    """
    from quad_gym._native import check_mask as native_check

    return native_check(mask, num_envs, name)


def check_options(owner: str, options: Any) -> Mapping[str, Any]:
    """Reset ``options`` as a mapping (None is empty).

    Raises:
        QuadGymTypeError: Neither None nor a mapping.
    """
    if options is None:
        return {}
    if not isinstance(options, Mapping):
        raise QuadGymTypeError(
            f"options: {owner}.reset expected a dict or None, got {type(options).__name__}"
        )
    return options


class Lifecycle:
    """Whether an env has been reset and whether it is closed, for the errors Gymnasium's own
    envs raise: stepping before the first reset, or using an env after ``close()``.

    Args:
        owner: Name of the env, for messages (``"QuadEnv"``).
    """

    def __init__(self, owner: str) -> None:
        self.owner = owner
        self.was_reset = False
        self.closed = False

    def check_open(self, method: str) -> None:
        """Raise unless the env is open.

        Raises:
            QuadGymClosedError: ``close()`` was called.
        """
        if self.closed:
            raise QuadGymClosedError(
                f"{method}: this {self.owner} is closed; make a new one to keep simulating"
            )

    def check_step(self, method: str = "step") -> None:
        """Raise unless the env is open and was reset.

        Raises:
            QuadGymClosedError: ``close()`` was called.
            QuadGymResetNeeded: ``reset()`` was never called.
        """
        if not self.was_reset or self.closed:
            self.check_open(method)
            raise QuadGymResetNeeded(
                f"{method}: called before reset(); call reset() first, as with any Gymnasium env"
            )


def _shape_text(shape: tuple[int, ...]) -> str:
    if len(shape) == 2:
        return f"(num_envs, 4) = {shape}"
    return str(shape)


def as_actions(actions: Any, shape: tuple[int, ...], bound: float) -> np.ndarray:
    """Turn actions into the float32 C-contiguous array of ``shape`` the core takes.

    Any numeric dtype, stride or memory order is accepted; the caller's array is never
    written (the result is either a new array or the caller's own float32 C-contiguous
    array, which the core only reads). Values wider than float32 are checked for inf and
    clipped to ``[-bound, bound]`` while cast, so that none overflows; NaN and the float32
    values are checked, and the latter clipped, by the core.

    Raises:
        QuadGymTypeError: Not numeric (strings, None, objects, bools, complex).
        QuadGymInputError: Wrong shape, or inf in values wider than float32 (the core raises
            the same error for NaN and for non-finite float32 values).
    """
    arr = actions if type(actions) is np.ndarray else _to_array(actions, shape)
    dtype = arr.dtype
    if dtype.kind not in _NUMERIC_KINDS:
        raise QuadGymTypeError(
            f"actions: expected a real numeric array of shape {_shape_text(shape)}, "
            f"got dtype {dtype}"
        )
    if arr.shape != shape:
        raise QuadGymInputError(f"actions: expected shape {_shape_text(shape)}, got {arr.shape}")
    if dtype.kind == "f" and dtype.itemsize > 4:
        # Clipping would turn inf into a valid action, so reject it first; NaN survives the
        # clip and cast, and the core rejects it.
        inf = np.isinf(arr)
        if inf.any():
            i = int(np.flatnonzero(inf.ravel())[0])
            raise QuadGymInputError(
                f"actions: expected finite values, got {float(arr.ravel()[i])} at index {i}"
            )
        # minimum/maximum: half the cost of np.clip on small arrays; NaN passes through
        return np.minimum(np.maximum(arr, -bound), bound).astype(np.float32, order="C")
    return np.ascontiguousarray(arr, dtype=np.float32)


def _to_array(actions: Any, shape: tuple[int, ...]) -> np.ndarray:
    try:
        return np.asarray(actions)
    except (ValueError, TypeError) as e:
        raise QuadGymTypeError(
            f"actions: expected a numeric array of shape {_shape_text(shape)}, "
            f"got {type(actions).__name__} ({e})"
        ) from None
