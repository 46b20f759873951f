"""quad_gym: fast, correct quadcopter environments for reinforcement learning.

The physics runs in Rust (``quad_gym._native``); this package exposes it as

* :class:`Sim`: raw batched physics (no task, no reward), for validation and power users;
* :class:`QuadParams`: airframe parameters and presets ("generic", "crazyflie").

Conventions (frames, motor numbering, spin directions, units) are in docs/conventions.md.
"""

from quad_gym._errors import (
    QuadGymError,
    QuadGymInputError,
    QuadGymInternalError,
    QuadGymTypeError,
)
from quad_gym._native import QuadParams, Sim, __version__

__all__ = [
    "QuadGymError",
    "QuadGymInputError",
    "QuadGymInternalError",
    "QuadGymTypeError",
    "QuadParams",
    "Sim",
    "__version__",
]
