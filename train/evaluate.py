"""Compare the open-loop schedule, the geometric controller and learned policies.

Every controller flies the same seeded scenarios through the native env core
(``quad_gym._native.VecCore``, autoreset off): the same seed gives every controller the
same start states, airframes, wind and gusts, since the core draws them from per-instance
streams that do not depend on the action mode. The baselines command rad/s motor speeds
(``action_mode="rad_s"``) from the *nominal* airframe; a learned policy acts in the mode
it was trained in (:class:`train.ppo.Policy`, rad/s through the nominal airframe with
``nominal_actions``), so a mass or k2 error is a model error for all of them.

Tasks and scenarios (:data:`SCENARIOS`):

* ``hover`` (hold (0, 0, 2) for 5 s): ``nominal`` (start at rest at the target),
  ``wind`` (1-3 m/s plus gusts of 0.3 m/s), ``mass/k2 +-20%`` (mass x0.8, x1.2, k2 x0.8,
  x1.2, a quarter of the episodes each), ``offsets`` (starts within 1 m, 0.5 m/s, 30 deg,
  1 rad/s) and ``offsets + wind 2`` (the same starts in a constant 2 m/s wind). The last
  two are the hover success criterion.
* ``square`` (the paper's 1 m square at 1 m altitude, 17 s): the same disturbances, with
  offsets of up to 1 m and 30 deg from the start, plus ``wind 2 + mass +-20%``.
* ``transfer`` (both tasks; :data:`TRANSFER`): what a real flight adds at once, on the
  criterion's starts and wind: rotor drag and ground effect (the airframe's air effects),
  the thrust curve, motor lag, 20 ms latency and sensor noise (which every controller
  measures through, :func:`train.controllers.measured_state`). The controllers still act
  on the nominal, ideal airframe. Not in :data:`SCENARIOS`, so the committed tables are
  unchanged; ``python -m train transfer`` (:mod:`train.transfer`) flies it.

Metrics per controller and scenario (:func:`hover_metrics`, :func:`square_metrics`):
success rate, crash rate (the env's termination: ground or tilt beyond 90 deg), final
and RMS position error, time to reach, and motor effort (mean of ``(w / w_hover)^2``
over motors and time, 1 when hovering nominally).

Run ``python -m train evaluate --help``; results go to ``runs/evaluate/`` (``--out``) as
``evaluation.md``, ``evaluation.json``, ``square_3d.png`` and ``error_vs_time.png``
(:mod:`train.report`). The committed ``results/`` are written with ``--out results``.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

import quad_gym

# The controllers live in train/controllers.py; `train.evaluate.Geometric` etc. still work.
from train.controllers import Controller, Geometric, Learned, OpenLoop

# The metrics live in train/metrics.py; `train.evaluate.hover_metrics` etc. still work.
from train.metrics import (
    CORNER_RADIUS,
    HOVER_RADIUS,
    Flight,
    hover_metrics,
    square_metrics,
    waypoint_metrics,
)
from train.report import markdown, plot

#: Steps of one hover episode (5 s) and one square flight (the pattern's 17 s).
HOVER_STEPS = 500
SQUARE_STEPS = 1700

_AT_REST = {
    "init_pos_range": 0.0,
    "init_vel_range": 0.0,
    "init_tilt_deg": 0.0,
    "init_rate_range": 0.0,
}
_HOVER_STARTS = {
    "init_pos_range": 1.0,
    "init_vel_range": 0.5,
    "init_tilt_deg": 30.0,
    "init_rate_range": 1.0,
}
_SQUARE_OFFSETS = {"init_pos_range": 1.0, "init_tilt_deg": 30.0}


def _model_error(scale: dict[str, float]) -> dict[str, Any]:
    return {"params_scale": scale}


#: Rotor drag of the generic airframe in the transfer scenario, N s/m per rad/s: the
#: Crazyflie's measured drag relative to its weight (2.1% per m/s at hover, Foerster 2015)
#: scaled to the generic hover speed and mass, ``0.021 M g / (4 w_h)``.
GENERIC_ROTOR_DRAG = 7.35e-5
#: The thrust curve of the transfer scenario: the Crazyflie's measured one (preset
#: ``"crazyflie_full"``), whose shape is relative to the top speed, so any airframe can take it.
THRUST_CURVE = tuple(quad_gym.QuadParams("crazyflie_full").thrust_curve)
#: The real-flight effects of the transfer scenario (env config keys, plus ``params_set``:
#: airframe fields set on the nominal airframe): the air effects, the thrust curve, a 30 ms
#: first-order motor lag, 20 ms latency (2 steps at the evaluation's 100 Hz) and sensor
#: noise of the order of an on-board estimator's (mm and cm/s, milliradians, a gyroscope's
#: 0.02 rad/s).
TRANSFER = {
    "params_set": {
        "ground_effect": 1.0,
        "rotor_drag": (GENERIC_ROTOR_DRAG, GENERIC_ROTOR_DRAG, GENERIC_ROTOR_DRAG),
        "thrust_curve": THRUST_CURVE,
    },
    "motor_time_constant": 0.03,
    "action_delay": 2,
    "obs_noise": {"position": 0.005, "velocity": 0.02, "rotation": 0.005, "body_rates": 0.02},
}


#: Scenario name -> list of config groups (episodes are split evenly over the groups).
#: ``params_scale`` multiplies fields of the nominal airframe; other keys are env config.
SCENARIOS: dict[str, dict[str, list[dict[str, Any]]]] = {
    "hover": {
        "nominal": [_AT_REST],
        "wind": [{**_AT_REST, "wind_speed": (1.0, 3.0), "gust_std": 0.3}],
        "mass/k2 +-20%": [
            {**_AT_REST, **_model_error({"mass": 0.8})},
            {**_AT_REST, **_model_error({"mass": 1.2})},
            {**_AT_REST, **_model_error({"k2": 0.8})},
            {**_AT_REST, **_model_error({"k2": 1.2})},
        ],
        "offsets": [_HOVER_STARTS],
        "offsets + wind 2": [{**_HOVER_STARTS, "wind_speed": 2.0}],
    },
    "square": {
        "nominal": [{}],
        "wind": [{"wind_speed": (1.0, 3.0), "gust_std": 0.3}],
        "mass/k2 +-20%": [
            _model_error({"mass": 0.8}),
            _model_error({"mass": 1.2}),
            _model_error({"k2": 0.8}),
            _model_error({"k2": 1.2}),
        ],
        "offsets": [_SQUARE_OFFSETS],
        "wind 2 + mass +-20%": [
            {"wind_speed": 2.0, **_model_error({"mass": 0.8})},
            {"wind_speed": 2.0, **_model_error({"mass": 1.2})},
        ],
    },
}

#: Scenarios of :mod:`train.transfer`: each task's nominal case and ``transfer`` (the criterion
#: case plus :data:`TRANSFER`).
TRANSFER_SCENARIOS: dict[str, dict[str, list[dict[str, Any]]]] = {
    "hover": {
        "nominal": [_AT_REST],
        "offsets + wind 2": [{**_HOVER_STARTS, "wind_speed": 2.0}],
        "transfer": [{**_HOVER_STARTS, "wind_speed": 2.0, **TRANSFER}],
    },
    "square": {
        "nominal": [{}],
        "wind 2 + mass +-20%": SCENARIOS["square"]["wind 2 + mass +-20%"],
        "transfer": [{**group, **TRANSFER} for group in SCENARIOS["square"]["wind 2 + mass +-20%"]],
    },
}


# -------------------------------------------------------------------------- rollouts


#: Scenario group keys that are not env config (see :func:`_scenario_config`, :func:`fly`).
_GROUP_KEYS = ("params_scale", "params_set", "push")


def _scenario_config(task: str, group: dict[str, Any], params: Any, steps: int) -> dict:
    """Env config of one scenario group; ``params_scale`` scales nominal airframe fields,
    ``params_set`` sets them (``push`` is :func:`fly`'s)."""
    from quad_gym.baselines import as_params

    config = {k: v for k, v in group.items() if k not in _GROUP_KEYS}
    config["params"] = params
    if "params_scale" in group or "params_set" in group:
        nominal = as_params(params).to_dict()
        for key, factor in group.get("params_scale", {}).items():
            value = nominal[key]
            # Vector fields (inertia, drag) scale per component.
            nominal[key] = (
                [v * factor for v in value] if isinstance(value, list | tuple) else value * factor
            )
        nominal.update(group.get("params_set", {}))
        config["params"] = nominal
        # A model error: the controllers inside the env's setpoint action modes keep the
        # nominal airframe, as the baselines and the policies' motor maps do.
        config["action_params"] = params
    config["task"] = task
    config["max_episode_steps"] = steps
    # Only a real crash (ground, tilt beyond 90 deg) ends a flight: drifting far away is
    # measured as a position error rather than cut short by the env's 5 m limit.
    config.setdefault("max_distance", 100.0)
    return config


def _push(push: dict[str, float], count: int, params: Any) -> np.ndarray:
    """The external forces of a ``push`` (``weight``: its size in nominal weights), world
    frame, N, (count, 3): horizontal, in directions spread evenly over the episodes."""
    from quad_gym.baselines import as_params

    p = as_params(params)
    angle = 2.0 * np.pi * np.arange(count) / count
    size = push["weight"] * p.mass * p.gravity
    return size * np.stack([np.cos(angle), np.sin(angle), np.zeros(count)], axis=1)


def fly(
    controller: Controller,
    task: str,
    groups: list[dict[str, Any]],
    episodes: int,
    seed: int,
    params: Any = "generic",
    steps: int | None = None,
    num_threads: int | None = None,
) -> Flight:
    """Fly ``episodes`` seeded episodes of one scenario with one controller.

    Args:
        controller: The controller.
        task: Env task (``"hover"``, ``"square"``, ...).
        groups: The scenario's config groups (see :data:`SCENARIOS`); the episodes are
            split evenly over them and group g is seeded with ``seed + g * episodes``. A
            group's ``push`` (``start`` s, ``duration`` s, ``weight``) pushes every
            episode horizontally for that while with that many nominal weights
            (``set_external_force``), each in its own direction.
        episodes: Total episodes.
        seed: Base seed; episode i of a group is instance i seeded with its seed + i.
        params: Nominal airframe (preset name or dict).
        steps: Steps per episode; default 500 (hover) or 1700 (others).
        num_threads: Rust worker threads.

    Returns:
        The recorded :class:`Flight` (groups concatenated along the episode axis).
    """
    from quad_gym import _native
    from quad_gym.baselines import as_params

    steps = steps or (HOVER_STEPS if task == "hover" else SQUARE_STEPS)
    counts = np.diff(np.linspace(0, episodes, len(groups) + 1).round().astype(int))
    parts = []
    for g, (group, count) in enumerate(zip(groups, counts, strict=True)):
        if count == 0:
            continue
        config = _scenario_config(task, group, params, steps)
        config.update(controller.action_config)
        core = _native.VecCore(int(count), config, "disabled", num_threads)
        obs = core.reset(seed=seed + g * episodes)
        controller.reset(core)
        push = group.get("push")
        if push is not None:
            dt = 1.0 / core.config["control_hz"]
            on, off = round(push["start"] / dt), round((push["start"] + push["duration"]) / dt)
            force = _push(push, int(count), config["params"])
        pos = np.empty((steps + 1, count, 3), dtype=np.float32)
        tgt = np.empty((steps + 1, count, 3), dtype=np.float32)
        cmd = np.empty((steps, count, 4), dtype=np.float32)
        pos[0], tgt[0] = core.get_state()["position"], core.targets()
        end = np.full(count, steps, dtype=np.int64)
        crashed = np.zeros(count, dtype=bool)
        live = np.ones(count, dtype=bool)
        for k in range(steps):
            if push is not None and k in (on, off):
                core.set_external_force(force if k == on else np.zeros_like(force))
            actions = controller.act(obs, core, k)
            obs, _, terminated, truncated = core.step(actions)
            cmd[k] = core.get_state()["motor_speeds"]
            pos[k + 1], tgt[k + 1] = core.get_state()["position"], core.targets()
            ended = live & (terminated | truncated)
            end[ended] = k + 1
            crashed |= live & terminated
            live &= ~ended
        parts.append((pos, tgt, cmd, end, crashed))
    return Flight(
        position=np.concatenate([p[0] for p in parts], axis=1),
        target=np.concatenate([p[1] for p in parts], axis=1),
        motor_speeds=np.concatenate([p[2] for p in parts], axis=1),
        end=np.concatenate([p[3] for p in parts]),
        crashed=np.concatenate([p[4] for p in parts]),
        w_hover=float(as_params(params).hover_speed()),
    )


# ------------------------------------------------------------------------- criterion


def check_criterion(policy: Any, spec: dict[str, Any]) -> dict[str, Any]:
    """A success criterion for a policy (used during training).

    Args:
        policy: Anything :class:`Learned` accepts.
        spec: ``task`` (``"hover"``, default, ``"square"``, ``"waypoint"``, or
            ``"takeoff_landing"``: :func:`train.landing.check_criterion`, the task's own
            success), ``episodes`` (per
            scenario), ``success_rate``, ``radius`` (hover success radius, m), ``seed``
            (default 10_000) and ``scenarios``: name -> env config overrides, or a list
            of them (config groups, as in :data:`SCENARIOS`). Hover overrides go on top
            of the starts within 1 m, 0.5 m/s, 30 deg and 1 rad/s; square overrides on
            top of the square's fixed start. Optionally ``confirm``: a dict of these keys
            (``episodes``, ``seed``, ...) for a second, larger evaluation, run only when
            every rate of the first reaches ``confirm["above"]`` (default
            ``success_rate``); it then decides ``passed``. A small first check screens
            cheaply; the confirmation measures the criterion at its full size (1000
            episodes), since 256 episodes at a 99% bar pass a policy just above it only
            about half the time.
            Optionally ``also``: a list of further specs (each with its own ``task``,
            ``scenarios``, ``episodes``, ...), all of which must pass too; their rates are
            named ``"<task>/<scenario>"``. A policy for several tasks is then held to each
            (the waypoint policies: the square and random waypoints).

    Returns:
        ``{"success": {scenario: rate}, "passed": bool}``: passed = all rates >=
        ``success_rate``, or with ``confirm`` the confirmation's, whose rates are under
        ``"confirm"`` when it ran.
    """
    confirm = spec.get("confirm")
    if confirm:
        screen = check_criterion(policy, {k: v for k, v in spec.items() if k != "confirm"})
        above = float(confirm.get("above", spec.get("success_rate", 0.99)))
        if min(screen["success"].values()) < above:
            return {**screen, "passed": False}
        full = {k: v for k, v in {**spec, **confirm}.items() if k not in ("confirm", "above")}
        second = check_criterion(policy, full)
        return {**screen, "confirm": second["success"], "passed": second["passed"]}
    if spec.get("also"):
        result = check_criterion(policy, {k: v for k, v in spec.items() if k != "also"})
        for part in spec["also"]:
            extra = check_criterion(policy, part)
            task = part.get("task", "hover")
            result["success"].update({f"{task}/{k}": v for k, v in extra["success"].items()})
            result["passed"] = result["passed"] and extra["passed"]
        return result
    task = spec.get("task", "hover")
    if task == "takeoff_landing":
        from train.landing import check_criterion as landing_criterion

        return landing_criterion(policy, spec)
    base = _HOVER_STARTS if task == "hover" else {}
    controller = Learned(policy)
    rates = {}
    for name, overrides in spec.get("scenarios", {"nominal": {}}).items():
        groups = overrides if isinstance(overrides, list) else [overrides or {}]
        flight = fly(
            controller,
            task,
            [{**base, **group} for group in groups],
            int(spec.get("episodes", 256)),
            int(spec.get("seed", 10_000)),
            params=getattr(policy, "env_kwargs", {}).get("params", "generic"),
        )
        metrics = task_metrics(task, flight, float(spec.get("radius", HOVER_RADIUS)))
        rates[name] = metrics["success_rate"]
    passed = all(r >= float(spec.get("success_rate", 0.99)) for r in rates.values())
    return {"success": rates, "passed": bool(passed)}


def criterion_rates(result: dict[str, Any]) -> str:
    """One line of a :func:`check_criterion` result's rates (and its confirmation's)."""
    rates = ", ".join(f"{k} {v:.3f}" for k, v in result["success"].items())
    if "confirm" in result:
        full = ", ".join(f"{k} {v:.3f}" for k, v in result["confirm"].items())
        rates += f"; confirmation: {full}"
    return rates


def criterion_score(result: dict[str, Any]) -> float:
    """The worst scenario's rate, from the confirmation when it ran (the larger and so
    better estimate)."""
    return min(result.get("confirm", result["success"]).values())


# ------------------------------------------------------------------------ evaluation


def evaluate(
    hover_policy: str | Path | None = "models/hover",
    waypoint_policy: str | Path | None = "models/waypoint",
    out: str | Path = "runs/evaluate",
    hover_residual_policy: str | Path | None = "models/hover_residual",
    waypoint_residual_policy: str | Path | None = "models/waypoint_residual",
    hover_ctbr_policy: str | Path | None = "models/hover_ctbr",
    waypoint_ctbr_policy: str | Path | None = "models/waypoint_ctbr",
    hover_episodes: int = 1000,
    square_episodes: int = 100,
    seed: int = 20_000,
    tasks: tuple[str, ...] = ("hover", "square"),
    plots: bool = True,
    num_threads: int | None = None,
    verbose: bool = True,
    trusted: bool = False,
) -> dict[str, Any]:
    """Run every controller over every scenario; write the table, JSON and plots.

    Args:
        hover_policy: Run directory of the learned hover policy (None or missing: skip).
        waypoint_policy: Run directory of the learned waypoint policy, flown on the square.
        hover_residual_policy: Run directory of a residual hover policy (the geometric
            controller plus a learned correction; shown as "residual"; None or missing:
            skip).
        waypoint_residual_policy: The same for the waypoint policy, flown on the square.
        hover_ctbr_policy, waypoint_ctbr_policy: Policies flying alone in the env's
            ``ctbr`` action mode (shown as "ctbr"; None or missing: skip).
        out: Results directory.
        hover_episodes: Episodes per hover scenario.
        square_episodes: Flights per square scenario.
        seed: Base seed of the scenarios (the same for every controller).
        tasks: Which of ``"hover"``, ``"square"`` to run.
        plots: Write the PNG plots.
        num_threads: Rust worker threads.
        verbose: Print the tables.
        trusted: Also load policies in the pickle format of earlier runs, whose loading
            can run code from the files (:func:`train.ppo.load_policy`).

    Returns:
        ``{task: {scenario: {controller: metrics}}}`` (also in ``evaluation.json``).
    """

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results: dict[str, Any] = {}
    flights: dict[str, dict[str, dict[str, Flight]]] = {}
    started = time.perf_counter()
    for task in tasks:
        policy_path = hover_policy if task == "hover" else waypoint_policy
        learned = learned_controllers(
            task_policies(
                task,
                (hover_policy, waypoint_policy),
                (hover_residual_policy, waypoint_residual_policy),
                (hover_ctbr_policy, waypoint_ctbr_policy),
            ),
            trusted,
        )
        if verbose and not any(c.name == "learned" for c in learned):
            print(f"{task}: no learned policy at {policy_path}, skipping it")
        controllers = [OpenLoop(task), *geometric_controllers(task), *learned]
        episodes = hover_episodes if task == "hover" else square_episodes
        flights[task] = {}
        results[task] = fly_scenarios(
            task, SCENARIOS[task], controllers, episodes, seed, num_threads, flights[task]
        )
    elapsed = time.perf_counter() - started
    meta = {
        "seed": seed,
        "hover_episodes": hover_episodes,
        "square_episodes": square_episodes,
        "hover_radius_m": HOVER_RADIUS,
        "corner_radius_m": CORNER_RADIUS,
        "seconds": round(elapsed, 1),
    }
    (out / "evaluation.json").write_text(json.dumps({"meta": meta, **results}, indent=2))
    table = markdown(results, meta)
    (out / "evaluation.md").write_text(table)
    if plots:
        plot(flights, out)
    if verbose:
        print(table)
        print(f"wrote {out / 'evaluation.md'}, evaluation.json and plots in {elapsed:.0f} s")
    return results


def geometric_controllers(task: str) -> list[Geometric]:
    """The geometric controller on the task's reference; on the square also corner to
    corner (set-point steps), the task the waypoint policies fly."""
    if task == "square":
        return [Geometric(task), Geometric(task, corners=True)]
    return [Geometric(task)]


def task_policies(
    task: str,
    alone: tuple[Any, Any],
    residual: tuple[Any, Any] = (None, None),
    ctbr: tuple[Any, Any] = (None, None),
) -> dict[str, Any]:
    """The policy directories of one task (``"hover"``: each pair's first, else its
    second), by controller name: "learned", "residual", "ctbr"."""
    i = 0 if task == "hover" else 1
    return {"learned": alone[i], "residual": residual[i], "ctbr": ctbr[i]}


def learned_controllers(
    policies: dict[str, str | Path | None], trusted: bool = False
) -> list[Controller]:
    """A :class:`Learned` controller, named by its key, for each policy directory of
    ``policies`` that holds a policy (None or missing ones are left out)."""
    from train.policy import has_policy, load_policy

    return [
        Learned(load_policy(path, trusted=trusted), name=name)
        for name, path in policies.items()
        if path is not None and has_policy(path)
    ]


def task_metrics(task: str, flight: Flight, radius: float = HOVER_RADIUS) -> dict[str, float]:
    """A flight's metrics for its task: :func:`hover_metrics` (success within ``radius``
    m), :func:`waypoint_metrics`, or :func:`square_metrics` of the task's pattern."""
    if task == "hover":
        return hover_metrics(flight, radius)
    if task == "waypoint":
        return waypoint_metrics(flight)
    return square_metrics(flight, task)


def fly_scenarios(
    task: str,
    scenarios: dict[str, list[dict[str, Any]]],
    controllers: list[Controller],
    episodes: int,
    seed: int,
    num_threads: int | None = None,
    flights: dict[str, dict[str, Flight]] | None = None,
    params: Any = "generic",
) -> dict[str, dict[str, dict[str, float]]]:
    """Every controller over every scenario of one task, on the same seeds, on the
    nominal airframe ``params`` (preset name or dict).

    Returns:
        ``{scenario: {controller name: metrics}}`` (:func:`hover_metrics`,
        :func:`waypoint_metrics` or :func:`square_metrics`); with ``flights``, each
        :class:`Flight` is also put there as ``flights[scenario][name]`` (kept only when
        asked: they are large).
    """
    results: dict[str, dict[str, dict[str, float]]] = {}
    for scenario, groups in scenarios.items():
        results[scenario] = {}
        for ctrl in controllers:
            flight = fly(ctrl, task, groups, episodes, seed, params, num_threads=num_threads)
            results[scenario][ctrl.name] = task_metrics(task, flight)
            if flights is not None:
                flights.setdefault(scenario, {})[ctrl.name] = flight
    return results
