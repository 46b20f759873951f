"""The transfer suite (train/transfer.py): its scenarios put every effect into the env at the
documented values, the 1.5x case lies past the transfer policy's training range, and a run
reports rates with their Wilson intervals."""

from __future__ import annotations

import json

import numpy as np
import pytest

import quad_gym
from train import evaluate as ev
from train import transfer as tr
from train.config import load_config
from train.metrics import wilson

pytestmark = pytest.mark.usefixtures("one_torch_thread")


def test_the_generic_transfer_case_has_the_crazyflies_thrust_curve():
    config = ev._scenario_config(
        "hover", ev.TRANSFER_SCENARIOS["hover"]["transfer"][0], "generic", 5
    )
    assert tuple(config["params"]["thrust_curve"]) == tuple(
        quad_gym.QuadParams("crazyflie_full").thrust_curve
    )
    core = quad_gym._native.VecCore(1, config, "disabled", 1)
    # The thrust coefficient at hover speed is below k2, so the hover speed rises.
    assert core.params_of(0)["thrust_curve"] != [0.0, 0.0]
    generic = quad_gym.QuadParams("generic")
    assert quad_gym.QuadParams(**config["params"]).hover_speed() > generic.hover_speed()


def test_five_minutes_of_hover_drain_the_crazyflie_battery_as_its_current_says():
    """The charge left after 5 minutes matches the hover current of docs/conventions.md
    (1.9 A from 900 C), and a longer flight leaves less."""
    q5 = tr.charge_after(5.0)
    assert 1.0 - 300.0 * 1.9 / 900.0 == pytest.approx(q5, abs=0.05)
    assert tr.charge_after(1.0) > q5 > 0.0
    # The generic airframe has no battery: it never drains.
    assert tr.charge_after(5.0, "generic") == 1.0


@pytest.mark.parametrize("task", ["hover", "square"])
def test_the_crazyflie_scenarios_give_the_battery_its_flight_and_the_controller_its_model(task):
    from quad_gym import _native

    scenarios = tr.crazyflie_scenarios(task)
    last = list(scenarios.values())[-1][0]
    assert last["battery_charge"] == (tr.charge_after(tr.FLIGHT_MINUTES), 1.0)
    assert last["motor_time_constant"] == ev.TRANSFER["motor_time_constant"]
    assert last["action_delay"] == ev.TRANSFER["action_delay"]
    for groups in scenarios.values():
        config = ev._scenario_config(task, groups[0], "crazyflie_full", 10)
        assert config["action_params"] == "crazyflie"
        core = _native.VecCore(16, {**config, "action_mode": "ctbr"}, "disabled", 1)
        core.reset(seed=3)
        q = core.battery_charge()
        lo, hi = config.get("battery_charge", (1.0, 1.0))
        assert np.all((q >= lo) & (q <= hi))
        assert core.params_of(0)["battery_capacity"] > 0


def test_beyond_is_one_and_a_half_times_the_top_of_the_training_range():
    env = load_config("hover_transfer")["env"]
    dr = env["domain_randomization"]
    lag_top = env["motor_time_constant"] * (1 + dr["motor_time_constant"])
    assert tr.BEYOND["motor_time_constant"] == pytest.approx(1.5 * lag_top, rel=0.01)
    # Latency: the training's largest delay (steps at its control rate) in seconds, 1.5x, in
    # steps of the evaluation's 100 Hz.
    latency_top = max(env["action_delay"]) / env["control_hz"]
    assert tr.BEYOND["action_delay"] == round(1.5 * latency_top * 100)
    drag = env["params"]["rotor_drag"][0] * (1 + dr["rotor_drag"])
    assert tr.BEYOND["params_set"]["rotor_drag"][0] == pytest.approx(1.5 * drag)
    assert tr.BEYOND["params_set"]["ground_effect"] == min(
        2.0, 1.5 * env["params"]["ground_effect"] * (1 + dr["ground_effect"])
    )
    for key, sd in env["obs_noise"].items():
        assert tr.BEYOND["obs_noise"][key] == pytest.approx(1.5 * sd)
    # The training draws the transfer case's values from inside its ranges.
    assert env["motor_time_constant"] * (1 - dr["motor_time_constant"]) < 0.03 < lag_top


def test_a_run_reports_rates_with_intervals(tmp_path, monkeypatch):
    monkeypatch.setattr(tr, "TRANSFER_SCENARIOS", {"hover": {}, "square": {}})
    monkeypatch.setattr(tr, "BEYOND", {"action_delay": 3})
    policies = {"hover": {"learned": "models/hover", "ctbr": "models/hover_ctbr", "gone": None}}
    results = tr.transfer(policies, tmp_path, hover_episodes=6, tasks=("hover",), verbose=False)
    assert set(results) == {"hover", "hover, crazyflie"}
    assert set(results["hover"]["transfer at 1.5x the training range"]) == {
        "geometric",
        "learned",
        "ctbr",
    }
    # Motor-speed policies of the 1 kg airframe do not fly the Crazyflie.
    for row in results["hover, crazyflie"].values():
        assert set(row) == {"geometric", "ctbr"}
    for by_scenario in results.values():
        for metrics in by_scenario.values():
            for m in metrics.values():
                wins = round(m["success_rate"] * m["episodes"])
                assert tuple(m["success_ci"]) == wilson(wins, m["episodes"])
    saved = json.loads((tmp_path / "transfer.json").read_text())
    assert saved["meta"]["hover_episodes"] == 6
    table = (tmp_path / "transfer.md").read_text()
    assert table.startswith("# Transfer, simulated") and "train/transfer.py" in table


def test_the_command_line_reaches_the_suite(monkeypatch, tmp_path):
    from train.__main__ import main

    seen = {}
    monkeypatch.setattr(tr, "transfer", lambda *args: seen.update(args=args))
    argv = ["transfer", "--tasks", "hover", "--episodes", "7", "--hover-ctbr", "x/y"]
    assert main([*argv, "--out", str(tmp_path)]) == 0
    policies, out, episodes, _, seed, tasks = seen["args"]
    assert policies["hover"]["ctbr"].as_posix() == "x/y"
    assert policies["hover"]["learned"].as_posix() == "models/hover"
    assert policies["hover"]["transfer-trained"].as_posix() == "models/hover_transfer"
    want = "models/hover_ctbr_transfer"
    assert policies["hover"]["ctbr transfer-trained"].as_posix() == want
    assert policies["square"]["ctbr"].as_posix() == "models/waypoint_ctbr"
    assert (out, episodes, seed, tasks) == (tmp_path, 7, 20_000, ("hover",))
