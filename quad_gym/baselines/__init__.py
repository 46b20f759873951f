"""Classical baselines for comparison with learned policies (pure numpy).

* :mod:`~quad_gym.baselines.mixer`: signed motor speeds <-> thrust and body torque,
  with a saturating inverse.
* :mod:`~quad_gym.baselines.geometric`: Lee-Leok-McClamroch SE(3) tracking controller.
* :mod:`~quad_gym.baselines.patterns`: the paper's square and takeoff-forward
  patterns and their smooth reference trajectories.
* :mod:`~quad_gym.baselines.open_loop`: open-loop motor-speed schedules for those
  patterns from differential flatness plus iterative learning control.

Conventions (frames, motor numbering, signs) are those of ``docs/conventions.md``.
"""

from .geometric import TUNED_GAINS, GeometricController
from .mixer import (
    MOTOR_SPINS,
    VehicleParams,
    allocation_matrix,
    as_params,
    motor_speeds_to_wrench,
    wrench_to_motor_speeds,
    wrench_to_rotor_thrusts,
)
from .open_loop import (
    OpenLoopSchedule,
    corner_errors,
    fit_open_loop_schedule,
    flatness_schedule,
    flatness_wrench,
    sim_rollout,
)
from .patterns import PATTERNS, Pattern, Reference, get_pattern, reference

__all__ = [
    "MOTOR_SPINS",
    "PATTERNS",
    "TUNED_GAINS",
    "GeometricController",
    "OpenLoopSchedule",
    "Pattern",
    "Reference",
    "VehicleParams",
    "allocation_matrix",
    "as_params",
    "corner_errors",
    "fit_open_loop_schedule",
    "flatness_schedule",
    "flatness_wrench",
    "get_pattern",
    "motor_speeds_to_wrench",
    "reference",
    "sim_rollout",
    "wrench_to_motor_speeds",
    "wrench_to_rotor_thrusts",
]
