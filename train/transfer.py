"""Transfer, simulated: every controller with the effects of a real flight on at once.

Three families of scenarios, each flown by the geometric controller and the shipped
policies on the same seeds:

* **generic** (:data:`train.evaluate.TRANSFER_SCENARIOS`): the 1 kg airframe with
  :data:`train.evaluate.TRANSFER` (ground effect, rotor drag, the thrust curve, a 30 ms
  motor lag, 20 ms latency and sensor noise) on the hover criterion's starts in 2 m/s wind
  and on the square in 2 m/s wind with the mass 20% off;
* **beyond** (:data:`BEYOND`): that hover case with every effect at 1.5x the top of the
  range ``models/hover_transfer`` was trained on (train/configs/hover_transfer.yaml): a
  60 ms lag, 30 ms latency, 1.5x the noise, 2.25x the rotor drag, ground-effect ``k`` 2;
* **crazyflie** (:func:`crazyflie_scenarios`): preset ``"crazyflie_full"`` (thrust curve,
  voltage cap and battery, ground effect and rotor drag as published) with the same lag,
  latency, noise and wind, and the battery anywhere in a 5-minute flight: each episode
  starts at a charge drawn between full and what 5 minutes of hover leave
  (:func:`charge_after`). The controllers keep the ideal ``"crazyflie"`` as their model.
  Policies that command motor speeds for the 1 kg airframe cannot fly it and are left out.

``python -m train transfer`` writes ``transfer.md`` and ``transfer.json`` (``--out``,
default ``runs/transfer``); every success rate comes with its 95% Wilson interval.
"""

from __future__ import annotations

import functools
import time
from pathlib import Path
from typing import Any

from train.controllers import Controller, Geometric
from train.evaluate import (
    _HOVER_STARTS,
    TRANSFER,
    TRANSFER_SCENARIOS,
    fly_scenarios,
    learned_controllers,
)
from train.robust import write_report

#: The transfer hover case with each effect at 1.5x the top of its training range in
#: train/configs/hover_transfer.yaml (tests/test_transfer.py derives each value from it);
#: ground effect stops at 2, the largest ``k`` allowed.
BEYOND: dict[str, Any] = {
    "params_set": {
        **TRANSFER["params_set"],
        "ground_effect": 2.0,
        "rotor_drag": tuple(2.25 * c for c in TRANSFER["params_set"]["rotor_drag"]),
    },
    "motor_time_constant": 0.06,
    "action_delay": 3,
    "obs_noise": {k: 1.5 * v for k, v in TRANSFER["obs_noise"].items()},
}

#: The minutes of flight over which the Crazyflie scenarios meet their battery.
FLIGHT_MINUTES = 5.0


@functools.cache
def charge_after(minutes: float, preset: str = "crazyflie_full") -> float:
    """The battery's state of charge after ``minutes`` of hover from full, in [0, 1]: the
    airframe's battery model run at its hover speeds."""
    import numpy as np

    import quad_gym

    sim = quad_gym.Sim(preset, n=1, dt=0.002)
    speeds = np.array([sim.params.hover_speeds()])
    steps = round(minutes * 60.0 / 0.002)
    # The drain depends on the motor speeds alone, so the vehicle need not be held.
    while steps > 0:
        k = min(steps, 5000)
        sim.step(speeds, substeps=k)
        steps -= k
    return float(sim.battery_charge[0])


def crazyflie_scenarios(task: str) -> dict[str, list[dict[str, Any]]]:
    """Scenarios of ``task`` (``"hover"`` or ``"square"``) on preset ``"crazyflie_full"``:
    nominal, wind 2 m/s, and that with :data:`train.evaluate.TRANSFER`'s lag, latency and
    noise plus the battery anywhere in a :data:`FLIGHT_MINUTES` flight."""
    starts = _HOVER_STARTS if task == "hover" else {}
    # The setpoint action modes' controller knows the ideal airframe, as the baselines do.
    model = {**starts, "action_params": "crazyflie"}
    effects = {k: v for k, v in TRANSFER.items() if k != "params_set"}
    battery = {"battery_charge": (charge_after(FLIGHT_MINUTES), 1.0)}
    return {
        "nominal": [model],
        "wind 2": [{**model, "wind_speed": 2.0}],
        f"wind 2 + transfer + battery over {FLIGHT_MINUTES:g} min": [
            {**model, "wind_speed": 2.0, **effects, **battery}
        ],
    }


def _scenarios(task: str) -> dict[str, list[dict[str, Any]]]:
    """The generic airframe's scenarios of ``task``: the transfer ones, and for hover
    :data:`BEYOND`."""
    scenarios = dict(TRANSFER_SCENARIOS[task])
    if task == "hover":
        scenarios["transfer at 1.5x the training range"] = [
            {**_HOVER_STARTS, "wind_speed": 2.0, **BEYOND}
        ]
    return scenarios


def _setpoint(controllers: list[Controller]) -> list[Controller]:
    """The controllers that command thrust and rates or torques, whose meaning does not
    depend on the airframe."""
    modes = ("ctbr", "thrust_torque")
    return [c for c in controllers if c.action_config.get("action_mode") in modes]


def transfer(
    policies: dict[str, dict[str, str | Path | None]] | None = None,
    out: str | Path = "runs/transfer",
    hover_episodes: int = 1000,
    square_episodes: int = 100,
    seed: int = 20_000,
    tasks: tuple[str, ...] = ("hover", "square"),
    num_threads: int | None = None,
    verbose: bool = True,
) -> dict[str, Any]:
    """The geometric controller and the learned policies on the transfer scenarios.

    Args:
        policies: Task -> controller name -> policy directory (None or missing: skipped);
            default :data:`POLICIES`.
        out: Results directory (``transfer.md``, ``transfer.json``).
        hover_episodes: Episodes per hover scenario.
        square_episodes: Flights per square scenario.
        seed: Base seed of the scenarios, the same for every controller.
        tasks: Which of ``"hover"``, ``"square"`` to run.
        num_threads: Rust worker threads.
        verbose: Print the table.

    Returns:
        ``{"<task>": {scenario: {controller: metrics}}, "<task>, crazyflie": ...}``; each
        metrics dict also holds ``success_ci``, the 95% Wilson interval of
        ``success_rate``.
    """
    policies = POLICIES if policies is None else policies
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    results: dict[str, Any] = {}
    for task in tasks:
        learned = learned_controllers(policies.get(task, {}))
        episodes = hover_episodes if task == "hover" else square_episodes
        results[task] = fly_scenarios(
            task, _scenarios(task), [Geometric(task), *learned], episodes, seed, num_threads
        )
        results[f"{task}, crazyflie"] = fly_scenarios(
            task,
            crazyflie_scenarios(task),
            [Geometric(task, "crazyflie"), *_setpoint(learned)],
            episodes,
            seed,
            num_threads,
            params="crazyflie_full",
        )
    meta = {
        "seed": seed,
        "hover_episodes": hover_episodes,
        "square_episodes": square_episodes,
        "seconds": round(time.perf_counter() - started, 1),
    }
    write_report(
        out / "transfer",
        results,
        meta,
        title="Transfer, simulated: the effects of a real flight at once",
        source="`train/transfer.py`",
        verbose=verbose,
    )
    return results


#: The shipped policies :func:`transfer` flies by default: task -> name -> directory.
POLICIES: dict[str, dict[str, str | Path | None]] = {
    "hover": {
        "learned": "models/hover",
        "ctbr": "models/hover_ctbr",
        "transfer-trained": "models/hover_transfer",
        "ctbr transfer-trained": "models/hover_ctbr_transfer",
    },
    "square": {"learned": "models/waypoint", "ctbr": "models/waypoint_ctbr"},
}
