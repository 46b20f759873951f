"""The robustness suite (train/robust.py): its scenarios are valid env configs that go
past the training range, and a run reports rates with their Wilson intervals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from train import evaluate as ev
from train import robust
from train.config import load_config
from train.metrics import wilson

pytestmark = pytest.mark.usefixtures("one_torch_thread")


@pytest.mark.parametrize("task", ["hover", "square", "waypoint"])
def test_every_scenario_builds_an_env(task):
    from quad_gym import _native

    for name, groups in robust.ROBUST_SCENARIOS[task].items():
        for group in groups:
            config = ev._scenario_config(task, group, "generic", 10)
            core = _native.VecCore(2, config, "disabled", 1)
            core.reset(seed=0)
            obs = core.step(np.zeros((2, 4), np.float32))[0]
            assert np.isfinite(obs).all(), name


def test_scenarios_lie_past_the_training_range():
    """Each scaled airframe field and the wind go beyond what hover_observer.yaml trained on."""
    env = load_config("hover_observer")["env"]
    spread = env["domain_randomization"]
    hover = robust.ROBUST_SCENARIOS["hover"]
    for name, groups in hover.items():
        for group in groups:
            for key, factor in group.get("params_scale", {}).items():
                assert abs(factor - 1.0) >= 1.5 * spread[key] - 1e-12, (name, key)
    winds = [g["wind_speed"] for gs in hover.values() for g in gs if "wind_speed" in g]
    assert min(w for w in winds if w > 2.0) >= 1.5 * env["wind_speed"][1]
    gusts = [g["gust_std"] for gs in hover.values() for g in gs if "gust_std" in g]
    assert min(gusts) >= 1.5 * env["gust_std"]
    weak = hover["one rotor 15% weaker"]
    assert sorted(int(np.argmin(g["motor_scale"])) for g in weak) == [0, 1, 2, 3]


def test_vector_fields_scale_per_component():
    group = {"params_scale": {"inertia": 1.2}}
    config = ev._scenario_config("hover", group, "generic", 10)
    from quad_gym.baselines import as_params

    nominal = as_params("generic").to_dict()["inertia"]
    np.testing.assert_allclose(config["params"]["inertia"], np.multiply(nominal, 1.2))
    # The controllers inside ctbr and thrust_torque keep the nominal airframe.
    assert config["action_params"] == "generic"
    assert "action_params" not in ev._scenario_config("hover", {}, "generic", 10)


def test_a_run_reports_rates_with_intervals(tmp_path, monkeypatch):
    scenarios = {
        "hover": {"wind 6 m/s": robust.ROBUST_SCENARIOS["hover"]["wind 6 m/s"]},
        "square": {"wind 4 m/s": robust.ROBUST_SCENARIOS["square"]["wind 4 m/s"]},
        "waypoint": {"calm": robust.ROBUST_SCENARIOS["waypoint"]["calm"]},
    }
    monkeypatch.setattr(robust, "ROBUST_SCENARIOS", scenarios)
    monkeypatch.setattr(robust, "AIRFRAMES", {"crazyflie": "crazyflie"})
    results = robust.robustness(
        hover_policy=None,
        waypoint_policy="models/waypoint",
        hover_residual_policy=None,
        waypoint_residual_policy=None,
        hover_ctbr_policy=None,
        waypoint_ctbr_policy=None,
        hover_transfer_policy="models/hover_transfer",
        out=tmp_path,
        hover_episodes=8,
        square_episodes=2,
        verbose=False,
    )
    assert set(results["square"]["wind 4 m/s"]) == {"geometric", "geometric, corners", "learned"}
    assert set(results["hover"]["wind 6 m/s"]) == {"geometric", "transfer-trained"}
    # A motor-speed policy of the generic airframe is not flown on the others.
    assert set(results["hover airframes"]["crazyflie, calm"]) == {"geometric"}
    assert set(results["square airframes"]) == {"crazyflie, calm", "crazyflie, wind 2 m/s"}
    # The waypoint task: the geometric controller steps its set point as the env does.
    assert set(results["waypoint"]["calm"]) == {"geometric", "learned"}
    assert results["waypoint"]["calm"]["geometric"]["success_rate"] == 1.0
    assert set(results["waypoint airframes"]) == {"crazyflie, calm", "crazyflie, wind 2 m/s"}
    for by_scenario in results.values():
        for metrics in by_scenario.values():
            for m in metrics.values():
                lo, hi = m["success_ci"]
                assert lo <= m["success_rate"] <= hi
                wins = round(m["success_rate"] * m["episodes"])
                assert (lo, hi) == wilson(wins, m["episodes"])
    saved = json.loads((tmp_path / "robustness.json").read_text())
    assert saved["hover"]["wind 6 m/s"]["geometric"]["episodes"] == 8
    table = (tmp_path / "robustness.md").read_text()
    assert "| wind 6 m/s | geometric |" in table and "95% CI" in table


def test_the_command_line_reaches_the_suite(monkeypatch, tmp_path):
    from train.__main__ import build_parser, main

    ns = build_parser([]).parse_args(["robustness"])
    assert ns.eval_seed == 40_000 and ns.out.as_posix() == "runs/robustness"
    seen = {}
    monkeypatch.setattr(robust, "robustness", lambda **kwargs: seen.update(kwargs))
    argv = ["robustness", "--tasks", "square", "--square-episodes", "3", "--out", str(tmp_path)]
    assert main(argv) == 0
    assert seen["tasks"] == ("square",) and seen["square_episodes"] == 3
    assert seen["out"] == tmp_path and seen["seed"] == 40_000
    assert seen["hover_transfer_policy"].as_posix() == "models/hover_transfer"


def test_a_push_acts_during_its_interval_in_its_own_direction():
    """``push`` groups (the external-force hook): the flights equal the unpushed ones until
    the push starts, then each moves away along its direction (spread evenly)."""
    from train.controllers import OpenLoop

    calm = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0}
    calm["init_rate_range"] = 0.0
    push = {"start": 0.5, "duration": 0.2, "weight": 0.5}
    pushed = ev.fly(OpenLoop("hover"), "hover", [{**calm, "push": push}], 4, 0, steps=100)
    plain = ev.fly(OpenLoop("hover"), "hover", [calm], 4, 0, steps=100)
    np.testing.assert_array_equal(pushed.position[:51], plain.position[:51])
    moved = pushed.position[100, :, :2] - plain.position[100, :, :2]
    distance = np.linalg.norm(moved, axis=1)
    angle = 2 * np.pi * np.arange(4) / 4
    np.testing.assert_allclose(
        moved / distance[:, None], np.c_[np.cos(angle), np.sin(angle)], atol=1e-6
    )
    # 0.5 g for 0.2 s, then coasting for 0.3 s: 0.5 g 0.2 (0.1 + 0.3) m.
    np.testing.assert_allclose(distance, 0.5 * 9.81 * 0.2 * 0.4, rtol=0.01)


def test_the_wind_step_blows_each_way_for_a_quarter():
    step = robust.ROBUST_SCENARIOS["hover"]["wind step 0 -> 4 m/s at 2 s"]
    after = sorted(tuple(g["wind_schedule"][1][1]) for g in step)
    assert after == [(-4.0, 0.0, 0.0), (0.0, -4.0, 0.0), (0.0, 4.0, 0.0), (4.0, 0.0, 0.0)]
    assert all(g["wind_schedule"][0] == (2.0, (0.0, 0.0, 0.0)) for g in step)


def test_the_airframe_line_passes_through_both_presets():
    from quad_gym.baselines import as_params

    small, large = as_params("crazyflie").to_dict(), as_params("generic").to_dict()
    for preset in (small, large):
        frame = robust.airframe(preset["mass"])
        for key in robust._SCALED_FIELDS:
            np.testing.assert_allclose(frame[key], preset[key], rtol=1e-12, err_msg=key)
        assert frame["layout"] == "plus"

    def thrust_to_weight(p):
        return 4 * p["k2"] * p["max_motor_speed"] ** 2 / (p["mass"] * p["gravity"])

    masses = [0.02, 0.1, 0.5, 2.0]
    frames = [robust.airframe(m) for m in masses]
    # A power law in the mass: every field and the thrust-to-weight move monotonically.
    for key in ("arm_length", "k2", "mass"):
        values = [f[key] for f in frames]
        assert values == sorted(values), key
    assert 2.1 < thrust_to_weight(frames[0]) < thrust_to_weight(frames[-1]) < 3.2
    np.testing.assert_allclose(thrust_to_weight(small), 2.25, atol=0.01)
    for frame in frames:
        as_params(frame)  # a valid airframe
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match="mass: expected a mass > 0 kg"):
            robust.airframe(bad)


def test_the_geometric_controller_is_built_for_the_airframe_it_flies(monkeypatch):
    """On the crazyflie the controller tuned for it holds; the one built for `generic`
    (what a policy with the generic nominal map would be) does not."""
    monkeypatch.setattr(robust, "AIRFRAMES", {"cf": "crazyflie"})
    monkeypatch.setattr(
        robust,
        "AIRFRAME_SCENARIOS",
        {"hover": {"calm": robust.AIRFRAME_SCENARIOS["hover"]["calm"]}},
    )
    wrong = ev.Geometric("hover", "generic")
    wrong.name = "geometric for generic"
    results = robust.fly_airframes("hover", [wrong], 16, 0)
    assert set(results) == {"cf, calm"}
    assert results["cf, calm"]["geometric"]["success_rate"] == 1.0
    assert results["cf, calm"]["geometric for generic"]["success_rate"] == 0.0
