"""quad_gym: fast, correct quadcopter environments for reinforcement learning.

The physics runs in Rust (``quad_gym._native``); this package exposes it as

* :class:`Sim`: raw batched physics (no task, no reward), for validation and power users;
* :class:`QuadParams`: airframe parameters and presets ("generic", "crazyflie");
* the Gymnasium environment ``Quad-v0`` (registered on import): :class:`QuadEnv` via
  ``gymnasium.make``, the native :class:`QuadVectorEnv` via ``gymnasium.make_vec``;
* ``quad_gym.sb3.QuadVecEnv``: a stable-baselines3 ``VecEnv`` (imports SB3 on first use);
* ``quad_gym.baselines``: open-loop schedules and the geometric SE(3) controller.

Conventions (frames, motor numbering, spin directions, units) are in docs/conventions.md.
"""

from quad_gym._errors import (
    QuadGymBusyError,
    QuadGymClosedError,
    QuadGymError,
    QuadGymInputError,
    QuadGymInternalError,
    QuadGymMemoryError,
    QuadGymResetNeeded,
    QuadGymTypeError,
)
from quad_gym._native import QuadParams, Sim, __version__
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.vector_env import QuadVectorEnv

register_envs()


def __getattr__(name: str):
    # `quad_gym.sb3` and `quad_gym.baselines` load on first use so that importing the
    # package stays cheap (SB3 pulls in torch).
    if name in ("sb3", "baselines"):
        import importlib

        return importlib.import_module(f"quad_gym.{name}")
    raise AttributeError(f"module 'quad_gym' has no attribute {name!r}")


__all__ = [
    "QuadEnv",
    "QuadGymBusyError",
    "QuadGymClosedError",
    "QuadGymError",
    "QuadGymInputError",
    "QuadGymInternalError",
    "QuadGymMemoryError",
    "QuadGymResetNeeded",
    "QuadGymTypeError",
    "QuadParams",
    "QuadVectorEnv",
    "Sim",
    "__version__",
]
