"""Gymnasium registration of the quad_gym environments."""

from __future__ import annotations

import gymnasium as gym

#: Registered environment ids.
ENV_IDS = ("Quad-v0",)


def register_envs() -> None:
    """Register ``Quad-v0`` with Gymnasium; calling it again does nothing.

    ``gymnasium.make("Quad-v0", **kwargs)`` builds :class:`quad_gym.env.QuadEnv` and
    ``gymnasium.make_vec("Quad-v0", num_envs=N, **kwargs)`` builds
    :class:`quad_gym.vector_env.QuadVectorEnv` (the vector entry point, used by default).
    No ``max_episode_steps`` is registered: truncation lives in the native core, so
    ``make`` adds no ``TimeLimit`` wrapper unless the caller passes ``max_episode_steps``
    to ``make`` itself.
    """
    if "Quad-v0" in gym.registry:
        return
    gym.register(
        id="Quad-v0",
        entry_point="quad_gym.env:QuadEnv",
        vector_entry_point="quad_gym.vector_env:QuadVectorEnv",
        max_episode_steps=None,
        nondeterministic=False,
    )
