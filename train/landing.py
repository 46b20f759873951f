"""Task ``takeoff_landing`` flown by the geometric controller: success rate and touchdown speed.

``python -m train.landing [--episodes 200] [--seed 0]`` prints one row per scenario
(:data:`SCENARIOS`: nominal, ground effect on, 2 m/s wind, both, ...), the figures
docs/environment.md reports.

The controller (:class:`LandingController`) tracks the task's reference (position from
``core.targets()``, velocity and acceleration from the observation's columns 22-27) and adds
what a flight controller's landing logic does: once the reference has landed it keeps
descending slowly until the floor is felt, then stops the motors.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from typing import Any

import numpy as np

from quad_gym._native import VecCore

#: Descent speed after the reference has landed, until the floor is felt, m/s.
FINAL_DESCENT = 0.15
#: Below this reference height a vehicle on the floor stops its motors, m.
CUTOFF_HEIGHT = 0.02

SCENARIOS: dict[str, dict[str, Any]] = {
    "nominal": {},
    "ground effect": {"params": {"preset": "generic", "ground_effect": 1.0}},
    "wind 2 m/s": {"wind_speed": 2.0},
    "ground effect + wind 2 m/s": {
        "params": {"preset": "generic", "ground_effect": 1.0},
        "wind_speed": 2.0,
    },
    "ground effect + wind 2 m/s + gusts 0.5 m/s": {
        "params": {"preset": "generic", "ground_effect": 1.0},
        "wind_speed": 2.0,
        "gust_std": 0.5,
    },
    "mass +-20%": {"domain_randomization": {"mass": 0.2}},
    "crazyflie_aero (ground effect, rotor drag)": {"params": "crazyflie_aero"},
}


class LandingController:
    """:class:`quad_gym.baselines.GeometricController` (tuned gains, with its integral
    term) on the task's reference, with a landing detector that stops the motors."""

    def __init__(self, params: Any = "generic", dt: float = 0.01) -> None:
        from quad_gym.baselines import TUNED_GAINS, GeometricController

        self.ctrl = GeometricController(params, dt=dt, **TUNED_GAINS)
        self.dt = dt
        self.landed: np.ndarray | None = None
        self.after = np.zeros(0)

    def reset(self, n: int) -> None:
        """Clear the integrator and the landed flags of ``n`` instances."""
        self.ctrl.reset()
        self.landed = np.zeros(n, dtype=bool)
        self.after = np.zeros(n)

    def act(self, obs: np.ndarray, core: Any) -> np.ndarray:
        """Motor speeds (rad/s, float32 (n, 4)) from the observations ``obs`` of ``core``."""
        s = core.get_state()
        ref_pos = core.targets()
        ref_vel = obs[:, 22:25].astype(np.float64)
        ref_acc = obs[:, 25:28].astype(np.float64)
        after = obs[:, 29] <= 0.0
        # After the reference has landed it goes on down through the floor, slowly, so that
        # the position loop and its integrator push through the ground effect's cushion.
        self.after += np.where(after, self.dt, 0.0)
        ref_pos[after, 2] = -FINAL_DESCENT * self.after[after]
        ref_vel[after, 2] = -FINAL_DESCENT
        on_floor = s["position"][:, 2] <= 0.0
        assert self.landed is not None
        self.landed |= on_floor & (ref_pos[:, 2] < CUTOFF_HEIGHT) & (obs[:, 29] < 1.0)
        w = self.ctrl(
            s["position"], s["velocity"], s["rotation"], s["body_rates"], ref_pos, ref_vel, ref_acc
        )
        w = np.where(self.landed[:, None], 0.0, w)
        return np.ascontiguousarray(w, dtype=np.float32)


@dataclass
class LandingResult:
    """Figures of one scenario."""

    scenario: str
    episodes: int
    success: float
    crashed: float
    touchdown_median: float
    touchdown_max: float


def fly(
    scenario: str = "nominal", episodes: int = 200, seed: int = 0, **overrides: Any
) -> LandingResult:
    """Fly ``episodes`` episodes of ``takeoff_landing`` in ``scenario`` (a key of
    :data:`SCENARIOS`) with :class:`LandingController`, all at once, seeds ``seed + i``.

    Success is the task's ``info["success"]`` on each episode's last step; the touchdown
    speed is the episode's fastest (``core.touchdown_speed()``).
    """
    config = {
        "task": "takeoff_landing",
        "action_mode": "rad_s",
        **SCENARIOS[scenario],
        **overrides,
    }
    core = VecCore(episodes, config, autoreset="disabled")
    ctrl = LandingController(core.config["params"])
    obs = core.reset(seed=seed)
    ctrl.reset(episodes)
    done = np.zeros(episodes, dtype=bool)
    success = np.zeros(episodes, dtype=bool)
    crashed = np.zeros(episodes, dtype=bool)
    touchdown = np.zeros(episodes)
    for _ in range(int(core.config["max_episode_steps"])):
        obs, _, terminated, truncated, info = core.step_with_info(ctrl.act(obs, core))
        end = (terminated | truncated) & ~done
        success[end] = info["success"][end]
        crashed[end] = info["crashed"][end]
        touchdown[end] = core.touchdown_speed()[end]
        done |= end
        if done.all():
            break
    return LandingResult(
        scenario,
        episodes,
        float(success.mean()),
        float(crashed.mean()),
        float(np.median(touchdown)),
        float(touchdown.max()),
    )


def main(argv: list[str] | None = None) -> None:
    """Print the figures of every scenario."""
    parser = argparse.ArgumentParser(prog="python -m train.landing", description=__doc__)
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    print("| scenario | success | crashed | touchdown speed, median [max] (m/s) |")
    print("|---|---:|---:|---:|")
    for name in SCENARIOS:
        r = fly(name, args.episodes, args.seed)
        print(
            f"| {name} | {100 * r.success:.1f}% | {100 * r.crashed:.1f}% "
            f"| {r.touchdown_median:.3f} [{r.touchdown_max:.3f}] |"
        )


if __name__ == "__main__":
    main()
