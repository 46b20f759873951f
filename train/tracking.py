"""Trajectory tracking (task ``track``): RMS position error of the geometric controller and
learned policies on the figure-8 and the circle at several speeds.

Each flight starts on the reference and lasts 15 s at 100 Hz; its RMS error is
``sqrt(mean_k |p_k - p_r(t_k)|^2)`` over its steps. The geometric controller takes the
reference's position, velocity and acceleration from the observation
(:func:`train.controllers.track_reference`), as the policies see it.

Run ``python -m train tracking --help``; results go to ``runs/tracking/`` (``--out``) as
``tracking.md`` and ``tracking.json``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from train.controllers import Controller, Geometric
from train.evaluate import fly, learned_controllers
from train.metrics import Flight

#: Flight length, steps at 100 Hz.
TRACK_STEPS = 1500
#: Scenarios: name -> env config group.
TRACK_SCENARIOS: dict[str, dict[str, Any]] = {
    "figure-8, 10 s lap": {"trajectory": "lemniscate", "trajectory_period": 10.0},
    "figure-8, 8 s lap": {"trajectory": "lemniscate", "trajectory_period": 8.0},
    "figure-8, 6 s lap": {"trajectory": "lemniscate", "trajectory_period": 6.0},
    "figure-8, 8 s lap, wind 2 m/s": {
        "trajectory": "lemniscate",
        "trajectory_period": 8.0,
        "wind_speed": 2.0,
    },
    "circle, 8 s lap": {"trajectory": "circle", "trajectory_period": 8.0},
}


def rms_errors(flight: Flight) -> np.ndarray:
    """Per-episode RMS distance to the reference over the flight's steps 1.., m, (n,)."""
    error = np.linalg.norm(flight.position[1:] - flight.target[1:], axis=2)
    return np.sqrt(np.mean(np.square(error, dtype=np.float64), axis=0))


def tracking(
    policy: str | Path | None = "models/track_ctbr",
    out: str | Path = "runs/tracking",
    episodes: int = 16,
    seed: int = 50_000,
    verbose: bool = True,
) -> dict[str, dict[str, dict[str, float]]]:
    """The geometric controller and the tracking policy on :data:`TRACK_SCENARIOS`.

    Args:
        policy: Run directory of a tracking policy (None or missing: geometric only).
        out: Results directory.
        episodes: Flights per scenario and controller.
        seed: Base seed.
        verbose: Print the table.

    Returns:
        ``{scenario: {controller: {"rms_m": median, "rms_max_m": max, "crash_rate": ...}}}``.
    """
    controllers: list[Controller] = [Geometric("track"), *learned_controllers({"ppo": policy})]
    results: dict[str, dict[str, dict[str, float]]] = {}
    for name, group in TRACK_SCENARIOS.items():
        results[name] = {}
        for ctrl in controllers:
            flight = fly(ctrl, "track", [group], episodes, seed, steps=TRACK_STEPS)
            rms = rms_errors(flight)
            results[name][ctrl.name] = {
                "rms_m": float(np.median(rms)),
                "rms_max_m": float(rms.max()),
                "crash_rate": float(flight.crashed.mean()),
                "episodes": episodes,
            }
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "tracking.json").write_text(json.dumps(results, indent=2))
    lines = [
        "# Tracking: RMS position error over 15 s",
        "",
        f"Median (max) over {episodes} flights per scenario, seed {seed}; scenarios in "
        "`train/tracking.py`.",
        "",
        "| scenario | controller | RMS error (cm) | crash |",
        "|---|---|---:|---:|",
    ]
    for name, by_ctrl in results.items():
        for ctrl_name, m in by_ctrl.items():
            lines.append(
                f"| {name} | {ctrl_name} | {100 * m['rms_m']:.1f} ({100 * m['rms_max_m']:.1f}) "
                f"| {100 * m['crash_rate']:.0f}% |"
            )
    table = "\n".join(lines) + "\n"
    (out / "tracking.md").write_text(table)
    if verbose:
        print(table)
    return results
