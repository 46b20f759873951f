"""Tests of the evaluation's controllers (train/controllers.py): what they measure."""

from __future__ import annotations

import numpy as np
import pytest

from train import controllers as ctl
from train import evaluate as ev

pytestmark = pytest.mark.filterwarnings("error")

NOISE = {"position": 0.005, "velocity": 0.02, "rotation": 0.005, "body_rates": 0.02}
STARTS = ev.SCENARIOS["hover"]["offsets"][0]


def core_of(task, group, n=16, seed=3):
    """A seeded ``VecCore`` of a scenario group, in the baselines' rad/s mode."""
    from quad_gym import _native

    config = ev._scenario_config(task, group, "generic", 100)
    config["action_mode"] = "rad_s"
    core = _native.VecCore(n, config, "disabled")
    return core, core.reset(seed=seed)


def old_act(geo, core, step):
    """The geometric controller's command from the true state (what it flew before)."""
    s = core.get_state()
    ref = geo.pattern.reference(step * ctl.CONTROL_DT) if geo.pattern else None
    w = geo.ctrl(
        s["position"],
        s["velocity"],
        s["rotation"],
        s["body_rates"],
        core.targets() if ref is None else ref.position,
        None if ref is None else ref.velocity,
        None if ref is None else ref.acceleration,
    )
    return np.ascontiguousarray(w, dtype=np.float32)


@pytest.mark.parametrize("task", ["hover", "square"])
def test_geometric_acts_on_the_noisy_observation(task):
    """With obs_noise the geometric controller acts on the observation, as the learned
    policies do: its commands are those computed from the observation, not from the
    true state."""
    group = {**STARTS, "obs_noise": NOISE} if task == "hover" else {"obs_noise": NOISE}
    core, obs = core_of(task, group)
    geo, truth = ev.Geometric(task), ev.Geometric(task)
    geo.reset(core)
    truth.reset(core)
    for step in range(30):
        measured = ctl.measured_state(obs, core)
        state = core.get_state()
        np.testing.assert_allclose(measured["position"] - state["position"], 0.0, atol=0.05)
        np.testing.assert_array_equal(
            measured["rotation"], obs[:, 6:15].astype(np.float64).reshape(-1, 3, 3)
        )
        before = geo.ctrl.integral
        ours = geo.act(obs, core, step)
        ref = geo.pattern.reference(step * ctl.CONTROL_DT) if geo.pattern else None
        truth.ctrl.integral = before
        expected = truth.ctrl(
            measured["position"],
            obs[:, 3:6],
            obs[:, 6:15].reshape(-1, 3, 3),
            obs[:, 15:18],
            core.targets() if ref is None else ref.position,
            None if ref is None else ref.velocity,
            None if ref is None else ref.acceleration,
        )
        np.testing.assert_array_equal(ours, expected.astype(np.float32))
        # The noise reaches the commands: far from those of the true state.
        clean = ev.Geometric(task)
        clean.ctrl.integral = before
        assert np.abs(old_act(clean, core, step) - ours).max() > 1.0
        obs, *_ = core.step(ours)


@pytest.mark.parametrize("task", ["hover", "square"])
def test_geometric_without_noise_flies_as_from_the_true_state(task):
    """Without obs_noise the commands are bitwise those computed from the true state."""
    group = STARTS if task == "hover" else ev.SCENARIOS["square"]["offsets"][0]
    for noise in (None, 0.0, {"velocity": 0.0}):
        core, obs = core_of(task, {**group, **({} if noise is None else {"obs_noise": noise})})
        geo, old = ev.Geometric(task), ev.Geometric(task)
        geo.reset(core)
        old.reset(core)
        for step in range(50):
            ours = geo.act(obs, core, step)
            np.testing.assert_array_equal(ours, old_act(old, core, step))
            obs, *_ = core.step(ours)


def test_measured_state_reads_the_observation_layout():
    """Position = error + target, the rotation row-major, each field from its columns."""
    core, obs = core_of("hover", {**STARTS, "obs_noise": 1e-9})
    s = ctl.measured_state(obs, core)
    truth = core.get_state()
    for key in ("position", "velocity", "rotation", "body_rates"):
        assert s[key].dtype == np.float64
        np.testing.assert_allclose(s[key], truth[key], atol=1e-5, err_msg=key)


def test_geometric_measures_through_sensor_latency_across_waypoint_switches():
    """With obs_delay = k the geometric controller flies on the position of k steps
    earlier, relative to that step's target: no jump when the square's target moves."""
    from quad_gym import _native

    k, steps = 4, 700
    config = ev._scenario_config("square", {"obs_delay": k}, "generic", steps)
    config["action_mode"] = "rad_s"
    core = _native.VecCore(2, config, "disabled")
    obs = core.reset(seed=0)
    geo = ev.Geometric("square")
    geo.reset(core)
    seen, truth = [], []
    ctrl = geo.ctrl
    geo.ctrl = lambda position, *rest: seen.append(position) or ctrl(position, *rest)
    targets = [core.targets()]
    for step in range(steps):
        truth.append(core.get_state()["position"])
        obs, *_ = core.step(geo.act(obs, core, step))
        targets.append(core.targets())
    assert len({tuple(t[0]) for t in targets}) > 1, "the target should move"
    for step, position in enumerate(seen):
        np.testing.assert_allclose(position, truth[max(step - k, 0)], atol=1e-5, err_msg=step)


def test_geometric_corner_to_corner_flies_to_the_envs_waypoints():
    """``corners``: the set point is the env's current waypoint, stepping at each corner:
    every corner passed, in order, sooner than along the timed reference, and further
    from the path between them (it cuts towards each next corner)."""
    timed = ctl.Geometric("square")
    corners = ctl.Geometric("square", corners=True)
    assert corners.name == "geometric, corners" and corners.pattern is None
    results = ev.fly_scenarios(
        "square", {"nominal": ev.SCENARIOS["square"]["nominal"]}, [timed, corners], 4, 11
    )["nominal"]
    a, b = results["geometric"], results["geometric, corners"]
    assert a["success_rate"] == b["success_rate"] == 1.0
    assert b["time_to_reach_s"] < 0.75 * a["time_to_reach_s"]
    assert b["rms_error_m"] > 10 * a["rms_error_m"]
