"""The robustness suite: every controller beyond the range the policies were trained on.

:data:`ROBUST_SCENARIOS` broadens :data:`train.evaluate.SCENARIOS` the way a real vehicle
departs from its training distribution. The learned policies were trained with wind of
0-3 m/s, gusts of 0.4 m/s, mass and k2 within +-20%, inertia and k1 within +-10%, no motor
lag, no latency and starts within 1 m / 30 deg / 0.5 m/s; the suite goes 1.5-2x past
each, one at a time, on the hover criterion's starts:

* steady wind of 4.5, 6 and 10 m/s, and 2 m/s with gusts of 0.8 m/s;
* mass and k2 +-40%, +-50% and +-60%, inertia and k1 +-20% (a quarter of the episodes at
  each end of each; the ctbr hover policy trains with mass and k2 within +-40%, so +-60%
  is 1.5x past its range);
* a first-order motor lag of 60 and 80 ms;
* 40 ms of latency (4 steps at 100 Hz) with the transfer scenario's sensor noise;
* 40 ms of sensor latency alone (``obs_delay``: every controller measures the state of 4
  steps earlier, its commands act at once);
* a wind step from calm to 4 m/s at 2 s (``wind_schedule``; +x, +y, -x, -y for a quarter
  of the episodes each);
* a push at 2 s of half the weight for 0.2 s (about 1 m/s; ``set_external_force``),
  horizontal, each episode in its own direction;
* one rotor 15% weaker in thrust and torque (each rotor for a quarter of the episodes);
* starts up to 2 m away, 60 deg of tilt and 2 m/s (body rates as the criterion's), any yaw.

A second family flies every controller on other airframes (:data:`AIRFRAMES`): the
``generic`` (1 kg) and ``crazyflie`` (27 g) presets and airframes of 0.02-2 kg on the line
between them (:func:`airframe`), each in calm air and in 2 m/s wind. The geometric
controller is built for the airframe it flies, as a flight controller is configured for its
vehicle; a policy gets nothing but its observations.

The square gets steady wind of 4, 6 and 10 m/s, 2 m/s with gusts of 0.8 m/s, 3 m/s wind
with 25% more mass, mass and k2 +-40%, inertia and k1 +-20%, motor lags of 60 and 80 ms,
the 40 ms latency with noise, the 40 ms sensor latency, a wind step from calm to 3 m/s at
5 s, the push (at 3 s, in each flight's own direction) and the weak rotor. Each success
rate comes with its 95% Wilson interval.

Run ``python -m train robustness --help``; results go to ``runs/robustness/`` (``--out``)
as ``robustness.md`` and ``robustness.json``.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from train.controllers import Geometric
from train.evaluate import (
    TRANSFER,
    fly_scenarios,
    geometric_controllers,
    learned_controllers,
    task_policies,
)
from train.metrics import wilson

_STARTS = {
    "init_pos_range": 1.0,
    "init_vel_range": 0.5,
    "init_tilt_deg": 30.0,
    "init_rate_range": 1.0,
}
_NOISE = {"obs_noise": TRANSFER["obs_noise"]}


def _both_ends(base: dict[str, Any], key: str, spread: float) -> list[dict[str, Any]]:
    """Two groups: ``key`` of the nominal airframe scaled by ``1 - spread`` and
    ``1 + spread``."""
    return [{**base, "params_scale": {key: 1.0 + sign * spread}} for sign in (-1.0, 1.0)]


def _wind_step(base: dict[str, Any], at: float, speed: float) -> list[dict[str, Any]]:
    """Four groups: calm until ``at`` s, then ``speed`` m/s along +x, +y, -x, -y."""
    dirs = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))
    return [
        {**base, "wind_schedule": [(at, (0.0, 0.0, 0.0)), (at, (speed * x, speed * y, 0.0))]}
        for x, y in dirs
    ]


def _weak_rotor(base: dict[str, Any], scale: float) -> list[dict[str, Any]]:
    """Four groups: each motor in turn at ``scale`` of its thrust and torque."""
    return [{**base, "motor_scale": [scale if j == i else 1.0 for j in range(4)]} for i in range(4)]


#: Task -> scenario name -> config groups (as :data:`train.evaluate.SCENARIOS`).
ROBUST_SCENARIOS: dict[str, dict[str, list[dict[str, Any]]]] = {
    "hover": {
        "wind 4.5 m/s": [{**_STARTS, "wind_speed": 4.5}],
        "wind 6 m/s": [{**_STARTS, "wind_speed": 6.0}],
        "wind 10 m/s": [{**_STARTS, "wind_speed": 10.0}],
        "wind 2 + gusts 0.8": [{**_STARTS, "wind_speed": 2.0, "gust_std": 0.8}],
        "mass/k2 +-40%": _both_ends(_STARTS, "mass", 0.4) + _both_ends(_STARTS, "k2", 0.4),
        "mass/k2 +-50%": _both_ends(_STARTS, "mass", 0.5) + _both_ends(_STARTS, "k2", 0.5),
        "mass/k2 +-60%": _both_ends(_STARTS, "mass", 0.6) + _both_ends(_STARTS, "k2", 0.6),
        "inertia/k1 +-20%": _both_ends(_STARTS, "inertia", 0.2) + _both_ends(_STARTS, "k1", 0.2),
        "motor lag 60 ms": [{**_STARTS, "motor_time_constant": 0.06}],
        "motor lag 80 ms": [{**_STARTS, "motor_time_constant": 0.08}],
        "latency 40 ms + noise": [{**_STARTS, "action_delay": 4, **_NOISE}],
        "sensor latency 40 ms": [{**_STARTS, "obs_delay": 4}],
        "wind step 0 -> 4 m/s at 2 s": _wind_step(_STARTS, 2.0, 4.0),
        "push 0.5 weight x 0.2 s at 2 s": [
            {**_STARTS, "push": {"start": 2.0, "duration": 0.2, "weight": 0.5}}
        ],
        "one rotor 15% weaker": _weak_rotor(_STARTS, 0.85),
        "starts 2 m / 60 deg / 2 m/s": [
            {**_STARTS, "init_pos_range": 2.0, "init_tilt_deg": 60.0, "init_vel_range": 2.0}
        ],
    },
    "square": {
        "wind 4 m/s": [{"wind_speed": 4.0}],
        "wind 6 m/s": [{"wind_speed": 6.0}],
        "wind 10 m/s": [{"wind_speed": 10.0}],
        "wind 2 + gusts 0.8": [{"wind_speed": 2.0, "gust_std": 0.8}],
        "wind 3 + mass +25%": [{"wind_speed": 3.0, "params_scale": {"mass": 1.25}}],
        "mass/k2 +-40%": _both_ends({}, "mass", 0.4) + _both_ends({}, "k2", 0.4),
        "inertia/k1 +-20%": _both_ends({}, "inertia", 0.2) + _both_ends({}, "k1", 0.2),
        "motor lag 60 ms": [{"motor_time_constant": 0.06}],
        "motor lag 80 ms": [{"motor_time_constant": 0.08}],
        "latency 40 ms + noise": [{"action_delay": 4, **_NOISE}],
        "sensor latency 40 ms": [{"obs_delay": 4}],
        "wind step 0 -> 3 m/s at 5 s": _wind_step({}, 5.0, 3.0),
        "push 0.5 weight x 0.2 s at 3 s": [
            {"push": {"start": 3.0, "duration": 0.2, "weight": 0.5}}
        ],
        "one rotor 15% weaker": _weak_rotor({}, 0.85),
    },
}
# Task waypoint: four random waypoints in the box of half-width 1.5 m about (0, 0, 2) per
# flight (the waypoint policies' training range, which keeps them 0.5 m above the ground),
# from the criterion's starts, with the square's disturbances.
_WAYPOINTS = {**_STARTS, "waypoint_range": 1.5}
ROBUST_SCENARIOS["waypoint"] = {
    "calm": [dict(_WAYPOINTS)],
    **{
        name: [{**_WAYPOINTS, **group} for group in groups]
        for name, groups in ROBUST_SCENARIOS["square"].items()
    },
}


#: Airframe fields that :func:`airframe` places on the line between the presets.
_SCALED_FIELDS = ("mass", "inertia", "arm_length", "k1", "k2", "max_motor_speed", "rotor_radius")


def airframe(mass: float) -> dict[str, Any]:
    """An airframe of ``mass`` kg on the line through the ``crazyflie`` and ``generic``
    presets: every field of :data:`_SCALED_FIELDS` is log-linear in the log of the mass
    (a power law through both presets, extended beyond them), the rest as ``generic``
    (the ``plus`` layout). Thrust-to-weight goes from 2.25 (27 g) to 2.94 (1 kg) this way.

    Args:
        mass: Total mass, kg, > 0.

    Returns:
        The airframe as a parameter dict (``QuadParams.from_dict``).
    """
    from quad_gym.baselines import as_params

    if not mass > 0:
        raise ValueError(f"mass: expected a mass > 0 kg, got {mass}")
    small, large = as_params("crazyflie").to_dict(), as_params("generic").to_dict()
    x = np.log(mass / small["mass"]) / np.log(large["mass"] / small["mass"])
    out = dict(large)
    for key in _SCALED_FIELDS:
        lo, hi = np.asarray(small[key], float), np.asarray(large[key], float)
        value = np.exp(np.log(lo) + x * (np.log(hi) - np.log(lo)))
        out[key] = value.tolist() if value.ndim else float(value)
    out["mass"] = float(mass)
    return out


#: The airframe family: name -> preset name or parameter dict.
AIRFRAMES: dict[str, Any] = {
    "generic (1 kg)": "generic",
    "crazyflie (27 g, x)": "crazyflie",
    **{f"{m:g} kg": airframe(m) for m in (0.02, 0.05, 0.1, 0.25, 0.5, 2.0)},
}

#: Scenarios flown on every airframe of :data:`AIRFRAMES`, by task.
AIRFRAME_SCENARIOS: dict[str, dict[str, list[dict[str, Any]]]] = {
    "hover": {"calm": [dict(_STARTS)], "wind 2 m/s": [{**_STARTS, "wind_speed": 2.0}]},
    "square": {"calm": [{}], "wind 2 m/s": [{"wind_speed": 2.0}]},
    "waypoint": {"calm": [dict(_WAYPOINTS)], "wind 2 m/s": [{**_WAYPOINTS, "wind_speed": 2.0}]},
}


def fly_airframes(
    task: str,
    learned: list[Any],
    episodes: int,
    seed: int,
    num_threads: int | None = None,
) -> dict[str, dict[str, dict[str, float]]]:
    """The geometric controller, built for each airframe, and the ``learned``
    controllers on every airframe of :data:`AIRFRAMES` and scenario of
    :data:`AIRFRAME_SCENARIOS`.

    Returns:
        ``{"<airframe>, <scenario>": {controller name: metrics}}``.
    """
    results: dict[str, dict[str, dict[str, float]]] = {}
    for frame, params in AIRFRAMES.items():
        controllers = [Geometric(task, params), *learned]
        by_scenario = fly_scenarios(
            task, AIRFRAME_SCENARIOS[task], controllers, episodes, seed, num_threads, params=params
        )
        for scenario, row in by_scenario.items():
            results[f"{frame}, {scenario}"] = row
    return results


def robustness(
    hover_policy: str | Path | None = "models/hover",
    waypoint_policy: str | Path | None = "models/waypoint",
    hover_residual_policy: str | Path | None = "models/hover_residual",
    waypoint_residual_policy: str | Path | None = "models/waypoint_residual",
    hover_ctbr_policy: str | Path | None = "models/hover_ctbr",
    waypoint_ctbr_policy: str | Path | None = "models/waypoint_ctbr",
    hover_transfer_policy: str | Path | None = "models/hover_transfer",
    out: str | Path = "runs/robustness",
    hover_episodes: int = 1000,
    square_episodes: int = 100,
    seed: int = 40_000,
    tasks: tuple[str, ...] = ("hover", "square", "waypoint"),
    num_threads: int | None = None,
    verbose: bool = True,
) -> dict[str, Any]:
    """The geometric controller and the learned policies on :data:`ROBUST_SCENARIOS`.

    Args:
        hover_policy, waypoint_policy: Run directories of the policies flying alone
            (None or missing: skipped).
        hover_residual_policy, waypoint_residual_policy: Residual policies (likewise).
        hover_ctbr_policy, waypoint_ctbr_policy: Policies flying alone in the env's
            ``ctbr`` action mode (likewise).
        hover_transfer_policy: The hover policy trained for the transfer effects
            (:mod:`train.transfer`; likewise), as ``"transfer-trained"``; it commands the
            generic airframe's motors, so it does not fly the airframe family.
        out: Results directory (``robustness.md``, ``robustness.json``).
        hover_episodes: Episodes per hover scenario.
        square_episodes: Flights per square scenario.
        seed: Base seed of the scenarios, the same for every controller (another range
            than the evaluation's 20000 and the criterion's 10000 and 30000).
        tasks: Which of ``"hover"``, ``"square"``, ``"waypoint"`` to run; each also runs
            on the airframe family (results under ``"<task> airframes"``).
        num_threads: Rust worker threads.
        verbose: Print the table.

    Returns:
        ``{task: {scenario: {controller: metrics}}}`` and ``{"<task> airframes":
        {"<airframe>, <scenario>": {controller: metrics}}}``; each metrics dict also holds
        ``success_ci``, the 95% Wilson interval of ``success_rate``.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    results: dict[str, Any] = {}
    for task in tasks:
        policies = task_policies(
            task,
            (hover_policy, waypoint_policy),
            (hover_residual_policy, waypoint_residual_policy),
            (hover_ctbr_policy, waypoint_ctbr_policy),
        )
        if task == "hover":
            policies["transfer-trained"] = hover_transfer_policy
        learned = learned_controllers(policies)
        episodes = hover_episodes if task == "hover" else square_episodes
        results[task] = fly_scenarios(
            task,
            ROBUST_SCENARIOS[task],
            [*geometric_controllers(task), *learned],
            episodes,
            seed,
            num_threads,
        )
        alone = [c for c in learned if c.name not in ("residual", "transfer-trained")]
        results[f"{task} airframes"] = fly_airframes(task, alone, episodes, seed, num_threads)
    meta = {
        "seed": seed,
        "hover_episodes": hover_episodes,
        "square_episodes": square_episodes,
        "seconds": round(time.perf_counter() - started, 1),
    }
    write_report(out / "robustness", results, meta, verbose=verbose)
    return results


def write_report(
    stem: Path,
    results: dict[str, Any],
    meta: dict[str, Any],
    title: str = "Robustness: beyond the training range",
    source: str = "`train/robust.py`",
    verbose: bool = True,
) -> None:
    """Adds each rate's 95% Wilson interval to ``results`` (as ``success_ci``) and writes
    them with ``meta`` to ``stem.json`` and as :func:`markdown` tables to ``stem.md``."""
    for scenarios in results.values():
        for by_ctrl in scenarios.values():
            for m in by_ctrl.values():
                m["success_ci"] = wilson(round(m["success_rate"] * m["episodes"]), m["episodes"])
    stem.with_suffix(".json").write_text(json.dumps({"meta": meta, **results}, indent=2))
    table = markdown(results, meta, title, source)
    stem.with_suffix(".md").write_text(table)
    if verbose:
        print(table)
        print(f"wrote {stem}.md and {stem.name}.json in {meta['seconds']:.0f} s")


def markdown(
    results: dict[str, Any],
    meta: dict[str, Any],
    title: str = "Robustness: beyond the training range",
    source: str = "`train/robust.py`",
) -> str:
    """One table per task: success (95% interval), crashes, final and RMS error, time to
    reach, per scenario and controller; ``source`` names where the scenarios are."""
    waypoint = "waypoint" in results
    lines = [
        f"# {title}",
        "",
        "Success as in the evaluation (hover: no crash and within 5 cm at 5 s; square: every "
        "corner within 10 cm, in order"
        + (
            "; waypoint: four random waypoints in the box of half-width 1.5 m about (0, 0, 2) "
            "per flight, each within 10 cm, in order, within 17 s"
            if waypoint
            else ""
        )
        + "), with its 95% Wilson interval. Errors and times: medians over episodes without "
        "a crash; time to reach: first time within 10 cm; time to settle (hover): the time "
        "from which the vehicle stays within 5 cm, over the episodes that do. RMS error: "
        "hover, to the target; "
        + ("square and waypoint" if waypoint else "square")
        + f", to the path through the corners. Seed {meta['seed']}; "
        f"{meta['hover_episodes']} hover episodes and {meta['square_episodes']} square "
        + ("and waypoint " if waypoint else "")
        + f"flights per scenario and controller; scenarios in {source}.",
    ]
    for task, scenarios in results.items():
        lines += [
            "",
            f"## {task}",
            "",
            "| scenario | controller | success (95% CI) | crash | final err (cm) "
            "| RMS err (cm) | time to reach (s) | time to settle (s) |",
            "|---|---|---:|---:|---:|---:|---:|---:|",
        ]
        for scenario, by_ctrl in scenarios.items():
            for name, m in by_ctrl.items():
                lo, hi = m["success_ci"]
                lines.append(
                    f"| {scenario} | {name} | {100 * m['success_rate']:.1f}% "
                    f"({100 * lo:.1f}-{100 * hi:.1f}) | {100 * m['crash_rate']:.1f}% "
                    f"| {_cm(m['final_error_m'])} | {_cm(m['rms_error_m'])} "
                    f"| {_s(m['time_to_reach_s'])} | {_s(m.get('settling_time_s', float('nan')))} |"
                )
    return "\n".join(lines) + "\n"


def _cm(value: float) -> str:
    return "-" if value != value else f"{100 * value:.1f}"


def _s(value: float) -> str:
    return "-" if value != value else f"{value:.2f}"
