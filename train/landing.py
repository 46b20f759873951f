"""Task ``takeoff_landing`` flown by the geometric controller and by a trained policy:
success rate and touchdown speed.

``python -m train.landing [--episodes 200] [--seed 0] [--policy models/landing_ctbr]``
prints one row per scenario (:data:`SCENARIOS`: nominal, ground effect on, 2 m/s wind,
both, ...) and controller, the figures docs/environment.md reports.

The controller (:class:`LandingController`) tracks the task's reference (position from
``core.targets()``, velocity and acceleration from the observation's columns 22-27) and adds
what a flight controller's landing logic does: once the reference has landed it keeps
descending slowly until the floor is felt, then stops the motors. A policy
(:func:`train.policy.load_policy`) flies alone, in the action mode it was trained in, at
its own control rate (:class:`train.controllers.Learned`).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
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
        cols = core.obs_layout
        ref_vel = obs[:, slice(*cols["reference_velocity"])].astype(np.float64)
        ref_acc = obs[:, slice(*cols["reference_acceleration"])].astype(np.float64)
        time_to_land = obs[:, cols["time_to_land"][0]]
        after = time_to_land <= 0.0
        # After the reference has landed it goes on down through the floor, slowly, so that
        # the position loop and its integrator push through the ground effect's cushion.
        self.after += np.where(after, self.dt, 0.0)
        ref_pos[after, 2] = -FINAL_DESCENT * self.after[after]
        ref_vel[after, 2] = -FINAL_DESCENT
        on_floor = s["position"][:, 2] <= 0.0
        assert self.landed is not None
        self.landed |= on_floor & (ref_pos[:, 2] < CUTOFF_HEIGHT) & (time_to_land < 1.0)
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
    scenario: str = "nominal",
    episodes: int = 200,
    seed: int = 0,
    policy: Any = None,
    **overrides: Any,
) -> LandingResult:
    """Fly ``episodes`` episodes of ``takeoff_landing`` in ``scenario`` (a key of
    :data:`SCENARIOS`), all at once, seeds ``seed + i``.

    Args:
        scenario: The scenario's name.
        episodes: Episodes, flown as one batch.
        seed: Seed of the first episode.
        policy: None: :class:`LandingController`; else a policy directory
            (:func:`train.policy.load_policy`) or anything
            :class:`train.controllers.Learned` accepts, flown in its training action mode.
        overrides: Env config keys on top of the scenario's.

    Returns:
        The scenario's figures: success is the task's ``info["success"]`` on each
        episode's last step, the touchdown speed the episode's fastest
        (``core.touchdown_speed()``).
    """
    config = {
        "task": "takeoff_landing",
        "action_mode": "rad_s",
        **SCENARIOS[scenario],
        **overrides,
    }
    learned = None if policy is None else _learned(policy)
    if learned is not None:
        config.update(learned.action_config)
    core = VecCore(episodes, config, autoreset="disabled")
    obs = core.reset(seed=seed)
    if learned is None:
        ctrl = LandingController(core.config["params"])
        ctrl.reset(episodes)
    else:
        learned.reset(core)
    done = np.zeros(episodes, dtype=bool)
    success = np.zeros(episodes, dtype=bool)
    crashed = np.zeros(episodes, dtype=bool)
    touchdown = np.zeros(episodes)
    for k in range(int(core.config["max_episode_steps"])):
        actions = ctrl.act(obs, core) if learned is None else learned.act(obs, core, k)
        obs, _, terminated, truncated, info = core.step_with_info(actions)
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


def _learned(policy: Any) -> Any:
    """``policy`` as a :class:`train.controllers.Learned` controller, loading a directory."""
    from train.controllers import Learned

    if isinstance(policy, Learned):
        return policy
    if isinstance(policy, str | Path):
        from train.policy import load_policy

        policy = load_policy(policy)
    return Learned(policy)


def check_criterion(policy: Any, spec: dict[str, Any]) -> dict[str, Any]:
    """The landing success criterion of a training config (``criterion:`` with ``task:
    takeoff_landing``), as :func:`train.evaluate.check_criterion` returns it.

    Args:
        policy: Anything :class:`train.controllers.Learned` accepts.
        spec: ``episodes`` (per scenario, default 128), ``seed`` (default 10_000),
            ``success_rate`` (default 0.95) and ``scenarios``: name -> env config
            overrides on top of the task's defaults (a list of them is flown as one
            group each, its episodes split evenly).

    Returns:
        ``{"success": {scenario: rate}, "passed": bool}``, the rates ``info["success"]``
        on the episodes' last steps.
    """
    episodes = int(spec.get("episodes", 128))
    seed = int(spec.get("seed", 10_000))
    rates = {}
    for name, overrides in spec.get("scenarios", {"nominal": {}}).items():
        groups = overrides if isinstance(overrides, list) else [overrides or {}]
        counts = np.diff(np.linspace(0, episodes, len(groups) + 1).round().astype(int))
        hits = 0
        for g, (group, count) in enumerate(zip(groups, counts, strict=True)):
            if count:
                r = fly("nominal", int(count), seed + g * episodes, policy, **group)
                hits += round(r.success * count)
        rates[name] = hits / episodes
    passed = all(r >= float(spec.get("success_rate", 0.95)) for r in rates.values())
    return {"success": rates, "passed": bool(passed)}


def main(argv: list[str] | None = None) -> None:
    """Print the figures of every scenario, for the geometric controller and the policy."""
    parser = argparse.ArgumentParser(prog="python -m train.landing", description=__doc__)
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--policy", type=Path, help="also fly this policy directory (e.g. models/landing_ctbr)"
    )
    args = parser.parse_args(argv)
    controllers: list[tuple[str, Any]] = [("geometric", None)]
    if args.policy is not None:
        controllers.append((args.policy.name, _learned(args.policy)))
    print("| scenario | controller | success | crashed | touchdown speed, median [max] (m/s) |")
    print("|---|---|---:|---:|---:|")
    for name in SCENARIOS:
        for label, policy in controllers:
            r = fly(name, args.episodes, args.seed, policy)
            print(
                f"| {name} | {label} | {100 * r.success:.1f}% | {100 * r.crashed:.1f}% "
                f"| {r.touchdown_median:.3f} [{r.touchdown_max:.3f}] |",
                flush=True,
            )


if __name__ == "__main__":
    main()
