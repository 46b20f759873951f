"""Training and evaluation: configs, save/load, metrics, shipped policies, learnability.

The shipped-policy tests are regression tests of the success criteria in
docs/training.md; the learnability test trains PPO from scratch on hover.
"""

from __future__ import annotations

import base64
import contextlib
import json
import os
import pickle
import sys
import types
import warnings
import zipfile
from pathlib import Path
from unittest import mock

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")
pytest.importorskip("yaml")

from quad_gym.baselines import geometric
from train import evaluate as ev
from train import metrics
from train.config import CONFIG_DIR, ConfigError, check_config, config_names, load_config
from train.policy import FORMAT, UntrustedFileError, load_statistics, save_policy
from train.ppo import (
    Interface,
    TrainArgs,
    env_kwargs,
    load_policy,
    make_vec_env,
    train,
)
from train.robust import ROBUST_SCENARIOS

ROBUST_SQUARE = ROBUST_SCENARIOS["square"]

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"


def _has_core() -> bool:
    from quad_gym import _native

    return hasattr(_native, "VecCore")


needs_core = pytest.mark.skipif(not _has_core(), reason="quad_gym._native.VecCore not built")


pytestmark = pytest.mark.usefixtures("one_torch_thread")


# ----------------------------------------------------------------------- configs


CONFIGS = [
    "hover",
    "hover_ctbr",
    "hover_ctbr_transfer",
    "hover_fast",
    "hover_long",
    "hover_observer",
    "hover_residual",
    "hover_robust",
    "hover_transfer",
    "landing_ctbr",
    "track_ctbr",
    "waypoint",
    "waypoint_ctbr",
    "waypoint_fast",
    "waypoint_observer",
    "waypoint_residual",
    "waypoint_task_ctbr",
]


def test_every_config_is_tested():
    assert config_names() == sorted(CONFIGS)


@pytest.mark.parametrize("task", CONFIGS)
def test_config_loads_and_overrides(task):
    config = load_config(task, {"ppo": {"n_epochs": 3}, "env": {"gust_std": 0.1}})
    assert config["name"] == task
    assert config["ppo"]["n_epochs"] == 3
    assert config["env"]["gust_std"] == 0.1
    assert config["timesteps"] > 0 and config["num_envs"] > 0
    assert (CONFIG_DIR / f"{task}.yaml").is_file()


@pytest.mark.parametrize("task", CONFIGS)
def test_shipped_configs_pass_the_key_check(task):
    check_config(load_config(task))


#: Shipped policies whose recorded config is not their committed recipe, and why.
_RETRAINED_BEFORE_A_RECIPE_CHANGE = {
    "hover_residual": "trained for 3 M env steps, before the recipe's budget became 1 M",
    "landing_ctbr": "its record names the policy it started from (`trained`)",
    "track_ctbr": "trained before its base hover_ctbr gained the heading and PI rate loops, "
    "the 60 deg starts and the 128-128 network",
}


@pytest.mark.parametrize(
    "model", sorted(p.name for p in MODELS.iterdir() if (p / "config.yaml").is_file())
)
def test_a_shipped_policy_was_trained_from_its_committed_recipe(model):
    """Each models/<name>/config.yaml (what the run resolved, less its record) equals its
    committed config resolved today: a base config's change that would alter a shipped
    recipe is pinned in the configs that inherit it."""
    import yaml

    recorded = yaml.safe_load((MODELS / model / "config.yaml").read_text())
    if model in _RETRAINED_BEFORE_A_RECIPE_CHANGE:
        pytest.skip(_RETRAINED_BEFORE_A_RECIPE_CHANGE[model])
    got = {k: v for k, v in recorded.items() if k not in ("run", "best")}
    want = load_config(recorded["name"])
    assert got == want, sorted(k for k in {*got, *want} if got.get(k) != want.get(k))


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"heading_frme": False}, r"^config: unknown key 'heading_frme' \(did you mean 'heading_"),
        ({"criterion": {"evry": 5}}, r"^criterion: unknown key 'evry' \(did you mean 'every'\?\)"),
        ({"ppo": {"n_step": 3}}, r"^ppo: unknown key 'n_step' \(did you mean 'n_steps'\?\)"),
        ({"ppo": {"seed": 3}}, r"^ppo: unknown key 'seed'"),
        ({"policy": {"net_arc": [8]}}, r"^policy: unknown key 'net_arc' \(did you mean 'net_a"),
        ({"normalize": {"clip": 5}}, r"^normalize: unknown key 'clip' \(did you mean 'clip_"),
        ({"env": {"wind_sped": 1}}, r"^env: unknown key 'wind_sped' \(did you mean 'wind_sp"),
        ({"criterion": {"confirm": {"abve": 1}}}, r"^criterion.confirm: unknown key 'abve'"),
        (
            {"criterion": {"scenarios": {"gusty": {"gust_sd": 1}}}},
            r"^criterion.scenarios.gusty: unknown key 'gust_sd' \(did you mean 'gust_std'\?\)",
        ),
        ({"ppo": 1}, r"^ppo: expected a mapping of keys, got 1$"),
        ({"criterion": {"also": [{"epsiodes": 8}]}}, r"^criterion.also\[0\]: unknown key 'eps"),
        (
            {"criterion": {"also": [{"scenarios": {"w": {"wind_sped": 1}}}]}},
            r"^criterion.also\[0\].scenarios.w: unknown key 'wind_sped'",
        ),
        ({"criterion": {"also": {"task": "square"}}}, r"^criterion.also: expected a list"),
        ({"criterion": {"also": [3]}}, r"^criterion.also\[0\]: expected a mapping"),
    ],
)
def test_config_typos_are_rejected_with_a_suggestion(overrides, message):
    with pytest.raises(ConfigError, match=message):
        load_config("hover", overrides)


def test_the_command_line_names_every_config_typo(capsys):
    from train.__main__ import main

    with pytest.raises(SystemExit) as exit_info:
        main(["hover", "--set", "heading_frme=false", "criterion.evry=5", "--quiet"])
    message = str(exit_info.value)
    assert message.startswith("python -m train hover: config: unknown key 'heading_frme'")
    assert "criterion: unknown key 'evry' (did you mean 'every'?)" in message


def test_a_config_with_a_base_is_the_base_with_its_changes(tmp_path):
    (tmp_path / "a.yaml").write_text("timesteps: 5\nenv: {task: hover, substeps: 5}\n")
    (tmp_path / "b.yaml").write_text(f"base: {tmp_path / 'a.yaml'}\nenv: {{substeps: 10}}\n")
    config = load_config(tmp_path / "b.yaml", {"ppo": {"n_epochs": 2}})
    assert config == {
        "timesteps": 5,
        "env": {"task": "hover", "substeps": 10},
        "name": "b",
        "ppo": {"n_epochs": 2},
    }
    fast, observer = load_config("hover_fast"), load_config("hover_observer")
    assert fast["env"]["control_hz"] == 20 and observer["env"]["control_hz"] == 50
    assert fast["criterion"] == observer["criterion"] and fast["policy"] == observer["policy"]
    # The fast recipes change only the control rate (keeping the physics step, the episode
    # duration and the discount horizon) and the schedule.
    for name, base_name in (
        ("hover_fast", "hover_observer"),
        ("waypoint_fast", "waypoint_observer"),
    ):
        recipe, base = load_config(name), load_config(base_name)
        env, env0 = recipe["env"], base["env"]
        hz0 = env0.get("control_hz", 100)
        assert env["control_hz"] * env["substeps"] == hz0 * env0.get("substeps", 5) == 500
        default_steps = 500 if env0["task"] == "hover" else 1500
        seconds0 = env0.get("max_episode_steps", default_steps) / hz0
        assert env["max_episode_steps"] / env["control_hz"] == seconds0
        horizon = np.log(recipe["ppo"]["gamma"]) * env["control_hz"]
        assert horizon == pytest.approx(np.log(base["ppo"]["gamma"]) * hz0, rel=0.03)
        assert recipe["criterion"] == base["criterion"] and recipe["policy"] == base["policy"]


@pytest.mark.parametrize("name", ["/tmp/x", "../..", "a/b", ".", "..", ".hidden", "", 3, "-x"])
def test_run_names_that_are_not_one_plain_path_component_are_rejected(name):
    with pytest.raises(ConfigError, match=r"^name: expected a plain name"):
        load_config("hover", {"name": name})


def test_a_config_file_cannot_name_or_base_its_way_out(tmp_path):
    (tmp_path / "a.yaml").write_text("name: ../../escaped\n")
    with pytest.raises(ConfigError, match=r"^name: expected a plain name"):
        load_config(tmp_path / "a.yaml")
    (tmp_path / "b.yaml").write_text("base: ../../hover\n")
    with pytest.raises(ConfigError, match=r"^base: expected a plain name"):
        load_config(tmp_path / "b.yaml")
    with pytest.raises(ConfigError, match=r"^task: expected a plain name"):
        load_config("../configs/hover")
    (tmp_path / "c.yaml").write_text("base: /etc/passwd\n")
    with pytest.raises(ConfigError, match=r"^base: expected a plain name"):
        load_config(tmp_path / "c.yaml")
    (tmp_path / "c.yaml").write_text("base: /etc/ld.so.conf\n")
    with pytest.raises(ConfigError, match=r"^base: expected a config name or a .yaml path"):
        load_config(tmp_path / "c.yaml")
    # A relative base path is relative to the config naming it, not to the working dir.
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "d.yaml").write_text("base: ../e.yaml\n")
    (tmp_path / "e.yaml").write_text("timesteps: 7\nenv: {task: hover}\n")
    assert load_config(tmp_path / "sub" / "d.yaml") == {
        "timesteps": 7,
        "env": {"task": "hover"},
        "name": "d",
    }


def test_the_command_line_rejects_a_run_name_outside_runs(tmp_path, monkeypatch):
    from train.__main__ import main

    monkeypatch.chdir(tmp_path)
    for name in (str(tmp_path / "abs"), "../up"):
        with pytest.raises(SystemExit, match="name: expected a plain name"):
            main(["hover", "--set", f"name={name}", "--timesteps", "1", "--quiet"])
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_configs_naming_each_other_as_base_are_rejected(tmp_path):
    (tmp_path / "a.yaml").write_text(f"base: {tmp_path / 'b.yaml'}\n")
    (tmp_path / "b.yaml").write_text(f"base: {tmp_path / 'a.yaml'}\n")
    with pytest.raises(ValueError, match=r"base: .* cycle \(a -> b -> a\)"):
        load_config(tmp_path / "a.yaml")


def test_unknown_config_names_the_choices():
    with pytest.raises(FileNotFoundError, match="task: expected one of"):
        load_config("no-such-task")


@needs_core
@pytest.mark.parametrize("task", CONFIGS)
def test_config_env_keys_are_valid(task):
    from quad_gym.sb3 import QuadVecEnv

    config = load_config(task)
    venv = QuadVecEnv(num_envs=2, **env_kwargs(config))
    assert venv.reset().shape[0] == 2
    venv.close()


# ------------------------------------------------------------------- action map


def test_nominal_actions_round_trip():
    amap = Interface("generic", nominal_actions=True)
    a = np.array([[-1.0, -0.5, 0.0, 1.0], [0.3, -0.2, 0.7, -0.9]], dtype=np.float32)
    w = amap.act(a)
    assert np.all(np.sign(w[:, [0, 2]]) >= 0) and np.all(np.sign(w[:, [1, 3]]) <= 0)
    np.testing.assert_allclose(np.abs(amap.act(np.zeros((1, 4)))), amap.w_hover, rtol=1e-6)
    np.testing.assert_allclose(np.abs(w[0, 3]), amap.w_max, rtol=1e-6)
    # rad_s observations carry command / w_max in the previous-action columns.
    obs = np.zeros((2, 22), dtype=np.float32)
    obs[:, 18:22] = w / amap.w_max
    np.testing.assert_allclose(amap.observe(obs)[0][:, 18:22], a, atol=1e-5)
    assert np.all(obs[:, 18:22] == w / amap.w_max), "observe must not modify its input"


@needs_core
def test_residual_with_zero_actions_flies_the_geometric_controller():
    """Residual mode: a zero correction gives the geometric controller's commands, step
    after step (its integrator included), and a correction moves rotor thrust by
    ``residual_scale`` of the range above hover."""
    from quad_gym.sb3 import QuadVecEnv

    config = load_config("hover_residual")
    interface = Interface.from_config(config)
    venv = QuadVecEnv(num_envs=12, **{**env_kwargs(config), "domain_randomization": None})
    venv.seed(3)
    obs = venv.reset()
    geo = ev.Geometric("hover")
    _, memory = interface.observe(obs)
    for step in range(60):
        ours = interface.act(np.zeros((12, 4), np.float32), memory)
        theirs = geo.act(obs, venv.core, step)
        # float32 observations vs the float64 state: tiny differences, largest near 0 rad/s.
        np.testing.assert_allclose(ours, theirs, rtol=1e-5, atol=0.05)
        obs, _, dones, _ = venv.step(ours)
        assert not dones.any()
        _, memory = interface.observe(obs, memory)
    assert np.abs(memory.base_integral).max() > 1e-3, "the base integrator never moved"
    base = interface.act(np.zeros((12, 4)), memory.copy())
    plus = interface.act(np.full((12, 4), 0.5), memory.copy())
    gain = interface.residual_scale * 0.5 * (interface.u_max - interface.u_hover)
    change = plus.astype(np.float64) ** 2 - base.astype(np.float64) ** 2
    free = base.astype(np.float64) ** 2 + gain < 0.999 * interface.u_max  # not saturated
    assert free.sum() >= 40
    np.testing.assert_allclose(change[free], gain, rtol=1e-3)


def test_residual_mode_needs_memory_and_thrust_actions():
    interface = Interface("generic", nominal_actions="thrust", residual="geometric")
    assert interface.stateful
    with pytest.raises(ValueError, match="memory"):
        interface.act(np.zeros((2, 4)))
    with pytest.raises(ValueError, match="residual: needs nominal_actions: thrust"):
        Interface("generic", nominal_actions="speed", residual="geometric")
    with pytest.raises(ValueError, match="residual: expected"):
        Interface("generic", nominal_actions="thrust", residual="pid")


def test_precision_bonus_shapes_rewards_by_distance():
    interface = Interface(precision_bonus=2.0, precision_radius=0.05)
    assert not interface.identity, "the training wrapper must apply the bonus"
    obs = np.zeros((3, 22), dtype=np.float32)
    obs[1, 0:3] = [0.03, 0.0, 0.04]  # 5 cm away
    obs[2, 0:3] = [0.0, 1.0, 0.0]
    rewards = np.array([1.0, 1.0, -1.0])
    shaped = interface.shape_rewards(rewards, obs)
    np.testing.assert_allclose(shaped, [3.0, 1.0 + 2.0 * np.exp(-1.0), -1.0], rtol=1e-6)
    assert rewards.tolist() == [1.0, 1.0, -1.0], "the input is not modified"
    assert Interface().shape_rewards(rewards, obs) is rewards
    with pytest.raises(ValueError, match="precision_radius"):
        Interface(precision_bonus=1.0, precision_radius=0.0)


def test_heading_frame_removes_yaw():
    """Two states that differ by a turn about e3 give the same observation."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(0)
    tilt = Rotation.from_rotvec([0.3, -0.2, 0.0])
    frame = Interface(heading_frame=True)
    rows = []
    for yaw in (0.0, 1.0, -2.5):
        turn = Rotation.from_euler("z", yaw)
        obs = np.zeros(25, dtype=np.float32)
        obs[0:3] = turn.apply([0.4, -0.1, 0.2])
        obs[3:6] = turn.apply([0.1, 0.3, -0.2])
        obs[6:15] = (turn * tilt * Rotation.from_euler("z", 0.7)).as_matrix().reshape(9)
        obs[15:22] = rng.normal(size=7) if not rows else rows[0][15:22]
        obs[22:25] = turn.apply([1.0, 0.5, 0.0])
        rows.append(frame.observe(obs)[0])
    for row in rows[1:]:
        np.testing.assert_allclose(row, rows[0], atol=1e-5)
    r = rows[0][6:15].reshape(3, 3)
    assert abs(r[1, 0]) < 1e-6 and r[0, 0] > 0, "the heading of b1 is along the first axis"


@pytest.mark.parametrize("task", ["hover_fast", "waypoint_observer", "hover_residual"])
def test_one_observe_of_last_and_first_rows_equals_two(task):
    """The fast trainer's stepper observes the last rows of every instance and, appended,
    the first rows of the episodes that start (``Memory.with_rows``, ``starts``): bitwise
    what observing them in two calls gives, outputs and state."""
    from scipy.spatial.transform import Rotation

    interface = Interface.from_config(load_config(task))
    rng = np.random.default_rng(1)
    n, width = 12, 25 if task.startswith("waypoint") else 22

    def rows(k):
        obs = rng.normal(0.0, 0.5, (k, width)).astype(np.float32)
        obs[:, 6:15] = (
            Rotation.random(k, random_state=rng.integers(1 << 30)).as_matrix().reshape(k, 9)
        )
        obs[:, 18:22] = rng.uniform(-1, 1, (k, 4))
        return obs

    _, memory = interface.observe(rows(n))
    for _ in range(3):
        last, done = rows(n), np.array([1, 4, 5, 11])
        first = rows(done.size)
        want, want_memory = interface.observe(last, memory)
        want_first, first_memory = interface.observe(first)
        starts = np.arange(n + done.size) >= n
        both, got = interface.observe(np.concatenate([last, first]), memory.with_rows(done), starts)
        np.testing.assert_array_equal(both[:n], want)
        np.testing.assert_array_equal(both[n:], want_first)
        for mine, theirs in zip(got.head(n)._fields(), want_memory._fields(), strict=True):
            if theirs is not None:
                np.testing.assert_array_equal(mine, theirs)
        for mine, theirs in zip(got.tail(n)._fields(), first_memory._fields(), strict=True):
            if theirs is not None:
                np.testing.assert_array_equal(mine, theirs)
        memory = want_memory
        memory.set_rows(done, first_memory)


# ---------------------------------------------------------------------- metrics


def _flight(positions: np.ndarray, target: np.ndarray, crashed=None, end=None) -> ev.Flight:
    steps, n = positions.shape[0] - 1, positions.shape[1]
    return ev.Flight(
        position=positions.astype(np.float32),
        target=np.broadcast_to(target, positions.shape).astype(np.float32),
        motor_speeds=np.full((steps, n, 4), 700.0, dtype=np.float32),
        end=np.full(n, steps) if end is None else np.asarray(end),
        crashed=np.zeros(n, bool) if crashed is None else np.asarray(crashed),
        w_hover=700.0,
    )


def test_hover_metrics_on_synthetic_flights():
    t = np.linspace(0.0, 1.0, 101)[:, None]
    target = np.array([0.0, 0.0, 2.0])
    offset = np.stack([1.0 - t[:, 0], np.zeros(101), 2.0 + 0 * t[:, 0]], axis=-1)
    good = offset  # flies from 1 m off straight onto the target
    bad = offset + np.array([0.2, 0.0, 0.0])  # stops 20 cm short
    m = ev.hover_metrics(_flight(np.stack([good, bad], axis=1), target))
    assert m["success_rate"] == 0.5 and m["crash_rate"] == 0.0
    assert m["motor_effort"] == pytest.approx(1.0)
    m = ev.hover_metrics(_flight(np.stack([good, bad], axis=1), target, crashed=[False, True]))
    assert m["crash_rate"] == 0.5 and m["success_rate"] == 0.5
    assert m["final_error_m"] == pytest.approx(0.0, abs=1e-6)


def test_the_settling_time_counts_an_overshoot_and_the_first_pass_does_not():
    """Flights from 1 m at 1 m/s: one stops on the target, one passes through it to 19.5 cm
    beyond and comes back. Both first come within 10 cm at 0.91 s; they settle within 5 cm
    at 0.96 s and 1.35 s; one that ends outside never settles."""
    t = np.arange(201) * 0.01
    x_stop = np.maximum(1.005 - t, 0.0)
    x_over = np.where(t < 1.2, 1.005 - t, -0.195 + (t - 1.2))
    x_over = np.where(t >= 1.4, 0.0, x_over)
    x_out = np.where(t < 1.5, x_stop, 0.3)
    target = np.array([0.0, 0.0, 2.0])
    paths = [np.stack([x, 0 * t, 2.0 + 0 * t], axis=-1) for x in (x_stop, x_over, x_out)]
    m = ev.hover_metrics(_flight(np.stack(paths, axis=1), target))
    assert m["time_to_reach_s"] == pytest.approx(0.91)
    assert m["settled_rate"] == pytest.approx(2 / 3)
    settle = metrics.settling_time(
        np.abs(np.stack([x_stop, x_over, x_out], axis=1)), np.full(3, 200), 0.05
    )
    np.testing.assert_allclose(settle[:2], [0.96, 1.35])
    assert settle[2] == np.inf
    assert m["settling_time_s"] == pytest.approx(np.median(settle[:2]))


def test_waypoint_metrics_read_each_flights_own_waypoints():
    """Two waypoints per flight, given as the env gives them (the target steps to the next
    one once the vehicle is within 10 cm): flight 0 flies straight through both; flight 1
    passes the first, then bows 30 cm off the path and ends 20 cm short of the second;
    flight 2 is flight 0 ended by a crash."""
    u = np.linspace(0.0, 1.0, 51)[:, None]
    start, w1, w2 = np.array([0.0, 0, 2]), np.array([1.0, 0, 2]), np.array([1.0, 1, 2])
    short = w2 - np.array([0.0, 0.2, 0.0])
    straight = np.vstack([start + (w1 - start) * u, (w1 + (w2 - w1) * u)[1:]])
    bow = np.vstack([start + (w1 - start) * u, (w1 + (short - w1) * u)[1:]])
    bow[51:, 2] += 0.3 * np.sin(np.pi * u[1:, 0])
    pos = np.stack([straight, bow, straight], axis=1)
    # w1 until the first step within 10 cm of it (the same for all three), then w2.
    switch = int(np.argmax(np.linalg.norm(straight - w1, axis=1) <= 0.1))
    target = np.where(np.arange(101)[:, None, None] < switch, w1, w2)
    flight = _flight(pos, w1, crashed=[False, False, True])
    flight.target = np.broadcast_to(target, pos.shape).astype(np.float32)
    m = metrics.waypoint_metrics(flight, count=2)
    assert m["success_rate"] == pytest.approx(1 / 3) and m["crash_rate"] == pytest.approx(1 / 3)
    # Flight 0 comes within 10 cm of w2 five steps of 2 cm before it, at about 0.95 s.
    assert m["time_to_reach_s"] == pytest.approx(0.95, abs=0.011)
    # Median RMS over the flights without a crash: 0 (straight) and the bow's.
    bow_rms = np.sqrt(np.mean(metrics.path_distance(bow, np.vstack([start, w1, w2])) ** 2))
    assert bow_rms > 0.1
    assert m["rms_error_m"] == pytest.approx(bow_rms / 2, rel=1e-4)
    # A flight given only one of its two waypoints is not a success.
    one = metrics.waypoint_metrics(_flight(straight[:51, None, :], w1), count=2)
    assert one["success_rate"] == 0.0 and one["final_error_m"] == pytest.approx(0.0, abs=1e-6)


def test_corner_passes_respect_the_order():
    corners = np.array([[1.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    # Start at the last corner, go to the first, come back: both passed exactly.
    path = np.array([[0.0, 0.0, 1.0], [0.5, 0.0, 1.0], [1.0, 0.0, 1.0], [0.5, 0.0, 1.0], [0, 0, 1]])
    errors, when = metrics.corner_passes(_flight(path[:, None, :], corners[-1]), corners)
    np.testing.assert_allclose(errors, [[0.0, 0.0]], atol=1e-6)
    np.testing.assert_array_equal(when, [[2, 4]])
    # Stopping at the first corner never passes the last one after it.
    errors, _ = metrics.corner_passes(_flight(path[:3, None, :], corners[-1]), corners)
    assert errors[0, 1] == pytest.approx(1.0)


# ------------------------------------------------------------- train, save, load


@needs_core
def test_train_save_load_predict(tmp_path):
    out = train(
        TrainArgs(
            task="hover",
            timesteps=2048,
            num_envs=16,
            out=tmp_path / "run",
            progress_bar=False,
            tensorboard=False,
            checkpoint_every=1024,
            verbose=0,
            overrides={"ppo": {"n_steps": 32, "batch_size": 256, "n_epochs": 1}},
        )
    )
    for name in ("policy.pt", "normalize.json", "config.yaml", "optimizer.pt"):
        assert (out / name).is_file()
    assert not list(out.rglob("*.zip")) and not list(out.rglob("*.pkl"))
    policy = load_policy(out)
    assert policy.config["run"]["env_steps"] >= 2048
    from quad_gym.sb3 import QuadVecEnv

    venv = QuadVecEnv(num_envs=3, **policy.env_kwargs)
    obs = venv.reset()
    actions, state = policy.predict(obs, deterministic=True)
    assert actions.shape == (3, 4)
    assert (state is not None) == policy.stateful  # the hover config integrates its error
    # The state carries the integral: the next call continues it, a fresh one restarts.
    obs2 = venv.step(actions)[0]
    again, _ = policy.predict(obs2, state)
    assert again.shape == (3, 4)
    bound = venv.action_space.high
    assert np.all(np.abs(actions) <= bound)
    # The normalization is applied: the same as the model on normalized inputs.
    inputs = policy.normalize(policy.interface.observe(obs)[0])
    raw, _ = policy.model.predict(inputs, deterministic=True)
    expected = policy.interface.act(raw)
    np.testing.assert_allclose(actions, expected)
    venv.close()
    checkpoint = sorted((out / "checkpoints").iterdir())[-1]
    assert checkpoint.name == "hover_1024_steps"
    assert load_policy(checkpoint).predict(obs)[0].shape == (3, 4)


@pytest.mark.skipif(not (MODELS / "hover" / "policy.pt").is_file(), reason="no shipped policy")
def test_deterministic_actions_equal_sb3_predict_bit_for_bit():
    from train.policy import _mean_actions, _mean_path

    model = load_policy(MODELS / "hover").model
    assert _mean_path(model)
    rng = np.random.default_rng(0)
    rows = rng.normal(scale=3.0, size=(64, model.observation_space.shape[0]))
    for obs in (rows.astype(np.float32), rows, rows[0].astype(np.float32)):
        expected, _ = model.predict(obs, deterministic=True)
        got = _mean_actions(model, obs)
        assert got.shape == expected.shape and got.dtype == expected.dtype
        assert np.array_equal(got, expected)
    # Means beyond the action bounds come back clipped, as predict clips them.
    assert np.abs(_mean_actions(model, rows * 100)).max() <= model.action_space.high.max()
    model.set_training_mode(True)
    assert not _mean_path(model)


@needs_core
def test_evaluate_writes_table_json_and_plots(tmp_path):
    results = ev.evaluate(
        hover_policy=None,
        waypoint_policy=None,
        hover_residual_policy=None,
        hover_ctbr_policy=None,
        waypoint_ctbr_policy=None,
        waypoint_residual_policy=None,
        out=tmp_path,
        hover_episodes=4,
        square_episodes=2,
        verbose=False,
    )
    for name in ("evaluation.md", "evaluation.json", "square_3d.png", "error_vs_time.png"):
        assert (tmp_path / name).is_file()
    assert set(results) == {"hover", "square"}
    assert set(results["square"]["nominal"]) == {"open-loop", "geometric", "geometric, corners"}


def test_evaluate_writes_outside_the_committed_results_by_default():
    import inspect
    import shutil
    import subprocess

    from train.__main__ import build_parser

    default = build_parser().parse_args(["evaluate"]).out
    assert default == Path("runs/evaluate")
    assert inspect.signature(ev.evaluate).parameters["out"].default == str(default)
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    ignored = subprocess.run(
        ["git", "check-ignore", "-q", str(default / "evaluation.md")], cwd=ROOT, check=False
    )
    assert ignored.returncode == 0, "the default evaluation output is not ignored by git"


@needs_core
@pytest.mark.skipif(not (MODELS / "hover" / "policy.pt").is_file(), reason="no shipped policy")
def test_render_writes_a_video_of_the_policy_flying(tmp_path, capsys):
    import imageio.v2 as imageio

    from train.__main__ import main

    out = tmp_path / "hover.mp4"
    # models/hover acts at 50 Hz: 0.1 s is 5 steps, 6 frames with the start.
    assert main(["render", str(MODELS / "hover"), "--out", str(out), "--seconds", "0.1"]) == 0
    assert f"wrote {out} (6 frames)" in capsys.readouterr().out
    reader = imageio.get_reader(out)
    assert reader.count_frames() == 6
    first, last = reader.get_data(0), reader.get_data(5)
    reader.close()
    assert first.shape == (480, 480, 3)
    assert not np.array_equal(first, last), "the vehicle did not move"
    from train.video import render_policy

    assert render_policy(MODELS / "hover", tmp_path / "a.gif", seconds=0.04, seed=3) == 3
    assert len(imageio.mimread(tmp_path / "a.gif")) == 3
    with pytest.raises(ValueError, match=r"seconds: expected a flight time > 0 s, got 0"):
        render_policy(MODELS / "hover", tmp_path / "b.gif", seconds=0)


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_render_flies_another_task_when_asked(tmp_path, capsys):
    """`render --task waypoint` films models/waypoint_ctbr (trained on task hover) flying to
    its waypoints: the same seed's film differs from the training task's, whose target
    never moves."""
    import imageio.v2 as imageio

    from train.__main__ import main

    films = {}
    for task in (None, "waypoint"):
        out = tmp_path / f"{task}.gif"
        args = ["render", str(MODELS / "waypoint_ctbr"), "--out", str(out), "--seconds", "1"]
        assert main(args + (["--task", task] if task else [])) == 0
        assert f"wrote {out} (21 frames)" in capsys.readouterr().out
        films[task] = np.stack(imageio.mimread(out))
    assert not np.array_equal(films[None], films["waypoint"])


@needs_core
def test_scenarios_are_identical_across_controllers():
    """The same seed gives the same starts in rad_s and normalized mode."""
    from quad_gym import _native

    config = ev._scenario_config("hover", ev.SCENARIOS["hover"]["offsets"][0], "generic", 10)
    starts = []
    for mode in ("rad_s", "normalized"):
        core = _native.VecCore(5, {**config, "action_mode": mode}, "disabled", 1)
        core.reset(seed=123)
        starts.append(core.get_state()["position"])
    np.testing.assert_array_equal(*starts)


# --------------------------------------------------------------- success criteria


@needs_core
def test_geometric_flies_the_square_where_open_loop_fails():
    groups = ev.SCENARIOS["square"]["wind 2 + mass +-20%"]
    geo = ev.square_metrics(ev.fly(ev.Geometric("square"), "square", groups, 8, 1))
    assert geo["success_rate"] == 1.0
    ol = ev.square_metrics(ev.fly(ev.OpenLoop("square"), "square", groups, 8, 1))
    assert ol["success_rate"] == 0.0


HOVER_SPEC = {
    "episodes": 1000,
    "seed": 20_000,
    "scenarios": {"nominal": {}, "wind2": {"wind_speed": 2.0}},
}


@needs_core
def test_geometric_controller_meets_the_hover_criterion():
    """>= 99% of 1000 seeded starts (1 m, 30 deg) end within 5 cm, nominal and 2 m/s wind."""

    geo = ev.Geometric("hover")
    for name, overrides in HOVER_SPEC["scenarios"].items():
        group = {**ev.SCENARIOS["hover"]["offsets"][0], **overrides}
        m = ev.hover_metrics(ev.fly(geo, "hover", [group], 1000, HOVER_SPEC["seed"]))
        assert m["success_rate"] >= 0.99, (name, m)


@needs_core
@pytest.mark.skipif(not (MODELS / "hover" / "policy.pt").is_file(), reason="no shipped policy")
def test_shipped_hover_policy_keeps_its_measured_success():
    """Regression guard for models/hover at its measured level (docs/experiments.md).

    The policy flies alone (no controller in the loop; `train/configs/hover_observer.yaml`,
    acting at 50 Hz in these 100 Hz scenarios) and meets the target, >= 99% within 5 cm in
    nominal and in 2 m/s wind: it ends 99.6% (nominal) and 99.9% (wind) of these 1000
    episodes within 5 cm and 100% within 10 cm, without a crash. The evaluation is
    deterministic, so these numbers reproduce exactly; the bounds leave a few episodes' room
    for platform rounding in torch.
    """
    policy = load_policy(MODELS / "hover")
    assert policy.env_kwargs["control_hz"] == 50
    at_5cm = ev.check_criterion(policy, {**HOVER_SPEC, "radius": 0.05})["success"]
    at_10cm = ev.check_criterion(policy, {**HOVER_SPEC, "radius": 0.10})["success"]
    assert at_5cm["nominal"] >= 0.993 and at_5cm["wind2"] >= 0.996, at_5cm
    assert at_10cm["nominal"] >= 0.998 and at_10cm["wind2"] >= 0.998, at_10cm


@needs_core
@pytest.mark.skipif(not (MODELS / "hover" / "policy.pt").is_file(), reason="no shipped policy")
def test_criterion_confirmation_runs_only_after_the_screen_and_decides():
    """`confirm` reruns the criterion larger (its own episodes and seed) once the screen
    reaches `above`, and its rates, not the screen's, decide `passed`."""
    policy = load_policy(MODELS / "hover")
    screen = {**HOVER_SPEC, "episodes": 16, "seed": 7, "radius": 0.05, "success_rate": 0.9}
    confirm = {"episodes": 64, "seed": 9, "above": 0.5}
    direct = ev.check_criterion(policy, {**screen, "episodes": 64, "seed": 9})
    result = ev.check_criterion(policy, {**screen, "confirm": confirm})
    assert result["success"] == ev.check_criterion(policy, screen)["success"]
    assert result["confirm"] == direct["success"]
    assert result["passed"] == direct["passed"]
    # A screen below `above`: no confirmation, not passed, even if the screen alone would.
    skipped = ev.check_criterion(policy, {**screen, "confirm": {**confirm, "above": 1.01}})
    assert "confirm" not in skipped and not skipped["passed"]
    # A confirmation stricter than the screen can fail a policy the screen passes.
    strict = ev.check_criterion(
        policy, {**screen, "confirm": {**confirm, "radius": 0.001, "above": 0.0}}
    )
    assert min(strict["confirm"].values()) < 0.9 and not strict["passed"]


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_criterion_also_holds_a_policy_to_each_task():
    """`also` adds further specs, here the waypoint task (scored by `waypoint_metrics`), to
    the main one: their rates join under `<task>/<scenario>`, each exactly what that spec
    gives alone, and any part that fails fails the whole."""
    policy = load_policy(MODELS / "waypoint_ctbr")
    square = {"task": "square", "episodes": 8, "seed": 3, "success_rate": 0.5}
    square["scenarios"] = {"nominal": {}}
    calm = {"waypoint_range": 1.5, "init_pos_range": 1.0}
    waypoint = {"task": "waypoint", "episodes": 16, "seed": 5, "success_rate": 0.5}
    waypoint["scenarios"] = {"calm": calm, "heavy": {**calm, "params_scale": {"mass": 2.9}}}
    alone = ev.check_criterion(policy, waypoint)["success"]
    # At 2.9 times its nominal mass the vehicle barely hovers: no flight reaches all four.
    assert alone["calm"] >= 0.9 and alone["heavy"] == 0.0, alone
    both = ev.check_criterion(policy, {**square, "also": [waypoint]})
    assert both["success"] == {
        **ev.check_criterion(policy, square)["success"],
        "waypoint/calm": alone["calm"],
        "waypoint/heavy": alone["heavy"],
    }
    assert not both["passed"]
    easy = {**waypoint, "scenarios": {"calm": calm}}
    assert ev.check_criterion(policy, {**square, "also": [easy]})["passed"]


@needs_core
@pytest.mark.skipif(
    not (MODELS / "hover_residual" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_residual_hover_policy_meets_the_hover_criterion():
    """models/hover_residual: >= 99% of the 1000 seeded starts within 5 cm, nominal and
    2 m/s wind (issue 4's hover target), with no crash."""
    policy = load_policy(MODELS / "hover_residual")
    assert policy.interface.residual == "geometric"
    result = ev.check_criterion(policy, {**HOVER_SPEC, "radius": 0.05, "success_rate": 0.99})
    assert result["passed"], result


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_residual" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_residual_waypoint_policy_meets_the_square_criterion():
    """models/waypoint_residual passes every corner of the square within 10 cm in 2 m/s
    wind with the mass off by +-20% (issue 4's square target), in every seeded flight."""
    policy = load_policy(MODELS / "waypoint_residual")
    assert policy.interface.residual == "geometric"
    groups = ev.SCENARIOS["square"]["wind 2 + mass +-20%"]
    m = ev.square_metrics(ev.fly(ev.Learned(policy), "square", groups, 100, 20_000))
    assert m["success_rate"] == 1.0 and m["crash_rate"] == 0.0, m


@needs_core
@pytest.mark.skipif(not (MODELS / "waypoint" / "policy.pt").is_file(), reason="no shipped policy")
def test_shipped_waypoint_policy_flies_the_square():
    """models/waypoint passes every corner within 10 cm on the nominal square.

    Under 2 m/s wind and +-20% mass (the target: every corner within 10 cm) all of the
    evaluation's 100 flights succeed (docs/experiments.md); this guards that level, with room
    for platform rounding.
    """
    policy = load_policy(MODELS / "waypoint")
    nominal = ev.square_metrics(
        ev.fly(ev.Learned(policy), "square", ev.SCENARIOS["square"]["nominal"], 4, 20_000)
    )
    assert nominal["success_rate"] == 1.0, nominal
    groups = ev.SCENARIOS["square"]["wind 2 + mass +-20%"]
    m = ev.square_metrics(ev.fly(ev.Learned(policy), "square", groups, 100, 20_000))
    assert m["success_rate"] >= 0.98 and m["crash_rate"] == 0.0, m


@needs_core
@pytest.mark.skipif(not (MODELS / "hover_ctbr" / "policy.pt").is_file(), reason="no shipped policy")
def test_shipped_ctbr_hover_policy_holds_on_the_generic_and_crazyflie_airframes():
    """models/hover_ctbr (`train/configs/hover_ctbr.yaml`, seed 2), the policy flying alone
    in ctbr mode, trained on `generic` only: on the criterion's 1000 starts (seed 20000)
    it ends 100% (calm) and 100% (2 m/s wind) within 5 cm on `generic`, and 100% in wind
    on the crazyflie, 37 times lighter, without a crash (docs/experiments.md). The policy
    with the generic nominal motor map crashes there in every episode."""
    from train.robust import AIRFRAME_SCENARIOS

    policy = load_policy(MODELS / "hover_ctbr")
    assert policy.action_mode == "ctbr"
    # Flown with the rate loop it was trained behind, integral included, and without the
    # training's latency, which is the env's and not the controller's.
    assert tuple(policy.action_config["rate_integral_gain"]) == (25.0, 25.0, 6.25)
    assert "setpoint_delay" not in policy.action_config
    assert tuple(policy.env_kwargs["setpoint_delay"]) == (0, 18)
    assert tuple(policy.env_kwargs["wind_speed"]) == (0.0, 12.0)
    rates = ev.check_criterion(policy, {**HOVER_SPEC, "radius": 0.05})["success"]
    assert rates["nominal"] >= 0.995 and rates["wind2"] >= 0.995, rates
    groups = AIRFRAME_SCENARIOS["hover"]["wind 2 m/s"]
    m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 1000, 20_000, "crazyflie"))
    assert m["success_rate"] >= 0.995 and m["crash_rate"] == 0.0, m


@needs_core
@pytest.mark.skipif(not (MODELS / "hover_ctbr" / "policy.pt").is_file(), reason="no shipped policy")
@pytest.mark.parametrize(
    "scenario,floor",
    [
        ("wind 4.5 m/s", 0.97),
        ("wind 6 m/s", 0.97),
        ("wind 10 m/s", 0.97),
        ("wind step 0 -> 4 m/s at 2 s", 0.97),
        ("wind 2 + gusts 0.8", 0.97),
        ("mass/k2 +-40%", 0.95),
        ("inertia/k1 +-20%", 0.97),
        ("motor lag 60 ms", 0.97),
        ("motor lag 80 ms", 0.95),
        ("one rotor 15% weaker", 0.97),
        ("latency 40 ms + noise", 0.97),
        ("sensor latency 40 ms", 0.97),
        ("push 0.5 weight x 0.2 s at 2 s", 0.97),
        ("starts 2 m / 60 deg / 2 m/s", 0.97),
        ("mass/k2 +-50%", 0.96),
    ],
)
def test_shipped_ctbr_hover_policy_holds_beyond_its_training_range(scenario, floor):
    """models/hover_ctbr (a 128-128 network trained from starts up to 2 m / 60 deg / 2 m/s, in
    steady wind to 12 m/s, with an error integral that can grow to what it needs, behind a
    proportional-integral rate loop, with 0-36 ms of setpoint latency, with mass and k2
    within +-40%) on every case of the robustness suite (results/robustness/robustness.md,
    1000 episodes) but +-60%: 200 episodes each, seed 40000, success at its measured level
    (98.5-100%; 97.5% with the 80 ms motor lag) within sampling slack; no crash (at mass and
    k2 +-50%, 0.5%). With the proportional rate loop alone the weak rotor left a steady 7-11
    cm offset in every episode; without the latency in training 40 ms of latency held 24-66%
    per seed; with the 64-64 network the large starts held 65-85% per seed, with up to 27%
    crashes; with the rate cost of 0.25 gusts held 66-76%; trained in wind to 8 m/s with the
    integral limit of 1 m s, it held 10 m/s in 41.5% (docs/experiments.md)."""
    policy = load_policy(MODELS / "hover_ctbr")
    groups = ROBUST_SCENARIOS["hover"][scenario]
    m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 200, 40_000))
    crashes = 0.02 if scenario == "mass/k2 +-50%" else 0.0
    assert m["success_rate"] >= floor and m["crash_rate"] <= crashes, m


@needs_core
@pytest.mark.skipif(not (MODELS / "hover_ctbr" / "policy.pt").is_file(), reason="no shipped policy")
def test_shipped_ctbr_hover_policy_at_mass_and_k2_errors_of_sixty_percent():
    """models/hover_ctbr with mass and k2 +-60%, 1.5x its training range: measured 79.5% of
    200 episodes at seed 40000, with 20.5% crashes, nearly all at k2 -40%, where the rotors
    at full speed lift 1.14 times the weight. On the validation seed (50000) the geometric
    controller holds 25%, and the policy trained with mass and k2 +-20% 48%."""
    policy = load_policy(MODELS / "hover_ctbr")
    groups = ROBUST_SCENARIOS["hover"]["mass/k2 +-60%"]
    m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 200, 40_000))
    assert m["success_rate"] >= 0.72 and m["crash_rate"] <= 0.27, m


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
@pytest.mark.parametrize("scenario", list(ROBUST_SQUARE))
def test_shipped_ctbr_waypoint_policy_flies_the_square_beyond_its_training_range(scenario):
    """models/waypoint_ctbr (waypoint_ctbr.yaml: hover_ctbr.yaml's recipe with the target
    seen at most 1 m away and the hover task's inputs, seed 0, 10 M env steps on task hover)
    passes every corner within 10 cm, without a crash, in every square case of the
    robustness suite (100 of 100 flights each at seed 40000 when measured; the geometric
    controller 75% with mass and k2 +-40%). The recipe trained on the waypoint task before it
    held these too but, trained past its criterion, raced and crashed in 94% with 40 ms of
    latency (docs/experiments.md)."""
    controller = ev.Learned(load_policy(MODELS / "waypoint_ctbr"))
    groups = ROBUST_SQUARE[scenario]
    m = ev.square_metrics(ev.fly(controller, "square", groups, 100, 40_000))
    assert m["success_rate"] >= 0.97 and m["crash_rate"] == 0.0, m


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
@pytest.mark.parametrize(
    "scenario,floor,crashes",
    [
        ("calm", 0.97, 0.0),
        ("wind 4 m/s", 0.97, 0.0),
        ("wind 6 m/s", 0.97, 0.0),
        ("wind 10 m/s", 0.96, 0.0),
        ("wind 2 + gusts 0.8", 0.97, 0.0),
        ("wind 3 + mass +25%", 0.97, 0.0),
        ("mass/k2 +-40%", 0.94, 0.04),
        ("inertia/k1 +-20%", 0.97, 0.0),
        ("motor lag 60 ms", 0.97, 0.0),
        ("motor lag 80 ms", 0.97, 0.0),
        ("latency 40 ms + noise", 0.97, 0.0),
        ("sensor latency 40 ms", 0.97, 0.0),
        ("wind step 0 -> 3 m/s at 5 s", 0.97, 0.0),
        ("push 0.5 weight x 0.2 s at 3 s", 0.97, 0.0),
        ("one rotor 15% weaker", 0.97, 0.0),
    ],
)
def test_shipped_ctbr_waypoint_policy_on_random_waypoints(scenario, floor, crashes):
    """models/waypoint_ctbr on the robustness suite's waypoint task (four random waypoints
    per flight in its training box, from the criterion's starts), flying to one waypoint at
    a time with its target clipped to 1 m: 100 flights at seed 40000, success at its
    measured level (100% but 99% in 10 m/s of wind and 97% with 2% crashes with mass and k2
    +-40%) within a few flights of slack. The policy trained on the waypoint task before it
    held 92% in 10 m/s of wind, where the geometric controller holds 99%; the geometric
    controller, its set point stepping from waypoint to waypoint, holds 54% with the 80 ms
    motor lag and 67% with mass and k2 +-40%."""
    controller = ev.Learned(load_policy(MODELS / "waypoint_ctbr"))
    groups = ROBUST_SCENARIOS["waypoint"][scenario]
    m = metrics.waypoint_metrics(ev.fly(controller, "waypoint", groups, 100, 40_000))
    assert m["success_rate"] >= floor and m["crash_rate"] <= crashes, m


def _headings(policy, task: str, groups: dict, steps: int, at: tuple[int, ...], n: int = 32):
    """Fly ``policy`` ``n`` episodes of ``task`` (one scenario group); its headings
    ``atan2(R21, R11)`` (rad, (n,)) after each step in ``at``, the heading it holds, and
    the distances to the target at the end, m."""
    from quad_gym import _native

    controller = ev.Learned(policy)
    config = {**ev._scenario_config(task, groups, "generic", steps), **controller.action_config}
    core = _native.VecCore(n, config, "disabled", 1)
    obs = core.reset(seed=777)
    controller.reset(core)
    out = []
    for k in range(steps):
        obs, _, terminated, _ = core.step(controller.act(obs, core, k))
        assert not terminated.any(), f"crash at step {k}"
        if k + 1 in at:
            r = core.get_state()["rotation"]
            out.append(np.arctan2(r[:, 1, 0], r[:, 0, 0]))
    dist = np.linalg.norm(core.get_state()["position"] - core.targets(), axis=1)
    return out, core.config["heading_target"], dist


def _wrapped_deg(angle: np.ndarray) -> np.ndarray:
    return np.degrees(np.abs(np.angle(np.exp(1j * angle))))


@needs_core
@pytest.mark.skipif(not (MODELS / "hover_ctbr" / "policy.pt").is_file(), reason="no shipped policy")
def test_shipped_ctbr_hover_policy_holds_its_heading():
    """models/hover_ctbr flies with the env's heading loop (`heading_gain` 1 1/s in
    hover_ctbr.yaml): from the criterion's random-yaw starts it faces `heading_target`
    within a few degrees by 5 s and stays there for a minute (measured: 1.4 deg at most
    at 5 s and over 5-60 s), still near the target; the first policy without the loop
    turned 21 deg (median) over the same minute (docs/experiments.md)."""
    policy = load_policy(MODELS / "hover_ctbr")
    assert policy.action_config["heading_gain"] > 0.0
    (at5, at60), target, dist = _headings(policy, "hover", ev._HOVER_STARTS, 6000, (500, 6000))
    assert np.max(_wrapped_deg(at5 - target)) < 5.0
    assert np.max(_wrapped_deg(at60 - at5)) < 5.0
    assert np.median(dist) < 0.05, dist


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_ctbr_waypoint_policy_holds_its_heading_round_the_square():
    """models/waypoint_ctbr (`heading_gain` 1 1/s in waypoint_ctbr.yaml) flies the square
    in gusty wind facing `heading_target`: within a few degrees while it manoeuvres
    (measured: 5.2 at most; 5.6 for the policy trained on the waypoint task before it, 2.1
    for the slower 64-64 one before that) and within a degree once it holds the last
    corner."""
    policy = load_policy(MODELS / "waypoint_ctbr")
    assert policy.action_config["heading_gain"] > 0.0
    groups = ev.SCENARIOS["square"]["wind"][0]
    heads, target, dist = _headings(policy, "square", groups, 1700, tuple(range(50, 1701, 50)))
    errors = np.array([np.max(_wrapped_deg(h - target)) for h in heads])
    assert errors.max() < 8.0, errors
    assert errors[-1] < 1.0, errors
    assert np.max(dist) < 0.1, dist


@needs_core
@pytest.mark.skipif(
    not (MODELS / "hover_transfer" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_transfer_policy_holds_with_a_real_flights_effects_at_once():
    """models/hover_transfer (`hover_transfer.yaml`: models/hover fine-tuned, seed 4, 409,600
    env steps) in train.evaluate's transfer case (ground effect, rotor drag, the thrust
    curve, 30 ms lag, 20 ms latency, sensor noise, 2 m/s wind; 1000 episodes, seed 20000):
    97.1% within 5 cm, 0.5% crashes, where models/hover holds 13.7%; on the criterion it
    keeps 99.8% (calm) and 98.6% (2 m/s wind) (docs/deployment.md)."""
    policy = load_policy(MODELS / "hover_transfer")
    groups = ev.TRANSFER_SCENARIOS["hover"]["transfer"]
    m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 1000, 20_000))
    assert m["success_rate"] >= 0.965 and m["crash_rate"] <= 0.01, m
    rates = ev.check_criterion(policy, {**HOVER_SPEC, "radius": 0.05})["success"]
    assert rates["nominal"] >= 0.993 and rates["wind2"] >= 0.981, rates


@needs_core
@pytest.mark.skipif(
    not (MODELS / "hover_ctbr_transfer" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_ctbr_transfer_policy_holds_at_one_and_a_half_times_its_training_range():
    """models/hover_ctbr_transfer (`hover_ctbr_transfer.yaml`, seed 0: hover_ctbr trained
    over hover_transfer's range of every effect, with the external-acceleration input that
    reads its thrust command) within 5 cm and without a crash in the transfer case and in
    train.transfer.BEYOND, every effect at 1.5x the top of its training range (200
    episodes, seed 20000; measured 100% and 100% of 1000, where models/hover_ctbr holds
    93.0% at 1.5x), and on the Crazyflie with its battery anywhere in a 5-minute flight
    (docs/deployment.md)."""
    from train.transfer import BEYOND, FLIGHT_MINUTES, crazyflie_scenarios

    policy = load_policy(MODELS / "hover_ctbr_transfer")
    assert policy.interface.external and policy.interface.thrust_command
    beyond = [{**ev._HOVER_STARTS, "wind_speed": 2.0, **BEYOND}]
    for groups in (ev.TRANSFER_SCENARIOS["hover"]["transfer"], beyond):
        m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 200, 20_000))
        assert m["success_rate"] >= 0.97 and m["crash_rate"] == 0.0, m
    case = f"wind 2 + transfer + battery over {FLIGHT_MINUTES:g} min"
    groups = crazyflie_scenarios("hover")[case]
    m = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 200, 20_000, "crazyflie_full"))
    assert m["success_rate"] >= 0.95, m


@needs_core
@pytest.mark.skipif(
    not (MODELS / "waypoint_ctbr" / "policy.pt").is_file(), reason="no shipped policy"
)
def test_shipped_ctbr_waypoint_policy_flies_the_square_on_other_airframes():
    """models/waypoint_ctbr (`waypoint_ctbr.yaml`, seed 0) passes every corner within
    10 cm in 2 m/s wind on `generic`, on the crazyflie and on a 2 kg airframe of the
    robustness suite's family (all 20 flights each when measured)."""
    from train.robust import AIRFRAME_SCENARIOS, airframe

    controller = ev.Learned(load_policy(MODELS / "waypoint_ctbr"))
    groups = AIRFRAME_SCENARIOS["square"]["wind 2 m/s"]
    for params in ("generic", "crazyflie", airframe(2.0)):
        m = ev.square_metrics(ev.fly(controller, "square", groups, 20, 20_000, params))
        assert m["success_rate"] >= 0.95 and m["crash_rate"] == 0.0, m


# ------------------------------------------------------------------ learnability


@needs_core
@pytest.mark.timeout(600)
def test_ppo_learns_hover_from_scratch(tmp_path):
    """A short PPO run clearly beats its own initial policy (crashes and distance)."""
    config = load_config("hover")
    budget = int(config.get("learnability_timesteps", 300_000))
    spec = {"episodes": 128, "seed": 7, "radius": 0.1, "scenarios": {"nominal": {}}}

    def score(policy):
        groups = [{**ev.SCENARIOS["hover"]["offsets"][0]}]
        return ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 128, spec["seed"]))

    out = train(
        TrainArgs(
            task="hover",
            timesteps=budget,
            out=tmp_path / "run",
            progress_bar=False,
            tensorboard=False,
            checkpoint_every=0,
            verbose=0,
        )
    )
    after = score(load_policy(out))
    assert after["crash_rate"] <= 0.05, after
    assert after["final_error_m"] <= 0.15, after


TINY_PPO = {"n_steps": 32, "batch_size": 256, "n_epochs": 1}


def _tiny_run(out, timesteps=512, task="hover", ppo=TINY_PPO, overrides_extra=None, **kwargs):
    """A few PPO updates on 16 envs, quietly (a run directory to load or start from)."""
    kwargs = {"progress_bar": False, "tensorboard": False, "verbose": 0, **kwargs}
    overrides = {"ppo": ppo, **(overrides_extra or {})}
    args = TrainArgs(task=task, timesteps=timesteps, num_envs=16, out=out, overrides=overrides)
    for key, value in kwargs.items():
        setattr(args, key, value)
    return train(args)


def test_init_starts_from_a_saved_run(tmp_path):
    src = _tiny_run(tmp_path / "a", timesteps=1024, seed=1)
    # Learning rate 0: the fine-tuned network must be exactly the one it started from.
    frozen = {**TINY_PPO, "learning_rate": 0.0, "lr_final": 0.0}
    a = load_policy(src)
    b = load_policy(_tiny_run(tmp_path / "b", seed=2, init=src, ppo=frozen))
    c = load_policy(_tiny_run(tmp_path / "c", seed=2, ppo=frozen))
    weights = [p.model.state_dict() for p in (a, b, c)]
    for name, x in weights[0].items():
        np.testing.assert_array_equal(x.numpy(), weights[1][name].numpy(), err_msg=name)
    assert any(not np.array_equal(x.numpy(), weights[2][k].numpy()) for k, x in weights[0].items())
    # The normalization continues from the saved statistics: their sample count goes on.
    counts = {run: load_statistics(tmp_path / run)["obs_count"] for run in ("a", "b", "c")}
    assert counts["b"] > counts["a"] + 0.9 * counts["c"]
    assert counts["c"] < counts["a"]


def test_init_rejects_a_policy_of_another_task(tmp_path):
    src = _tiny_run(tmp_path / "a")
    with pytest.raises(ValueError, match="init: the policy at"):
        _tiny_run(tmp_path / "b", task="waypoint", init=src)


def _progress(run):
    """What optimizer.pt holds: Adam's step count, the last learning rate, counters."""
    import torch

    state = torch.load(run / "optimizer.pt", weights_only=True)
    adam = state["optimizer"]
    return {
        "steps": state["num_timesteps"],
        "updates": state["n_updates"],
        "adam_steps": int(adam["state"][0]["step"]),
        "lr": adam["param_groups"][0]["lr"],
    }


@needs_core
def test_resume_from_a_checkpoint_ends_where_the_whole_run_ends(tmp_path):
    """A run of 2048 steps and one resumed at its 1024-step checkpoint end with the same
    step and update counts, Adam's step count and learning rate, and statistics counts."""
    whole = _tiny_run(tmp_path / "whole", timesteps=2048)
    first = _tiny_run(tmp_path / "first", timesteps=2048, checkpoint_every=1024)
    checkpoint = first / "checkpoints" / "hover_1024_steps"
    assert _progress(checkpoint)["steps"] == 1024
    resumed = _tiny_run(tmp_path / "resumed", timesteps=None, resume=checkpoint)
    assert _progress(resumed) == _progress(whole)
    assert _progress(resumed)["adam_steps"] == 2 * _progress(checkpoint)["adam_steps"]
    # Both count the samples of 2048 steps; the resumed run also its second reset's 16.
    counts = [load_statistics(run)["obs_count"] for run in (whole, resumed)]
    assert counts[0] + 16 == pytest.approx(counts[1])
    assert load_statistics(resumed)["ret_count"] > load_statistics(checkpoint)["ret_count"]
    record = yaml.safe_load((resumed / "config.yaml").read_text())["run"]
    assert record["resumed_from"] == {"env_steps": 1024, "state": str(checkpoint)}
    assert record["env_steps"] == 2048


@needs_core
def test_an_interrupted_run_saves_and_resumes_in_place(tmp_path, monkeypatch):
    from stable_baselines3 import PPO

    original, calls = PPO.train, []

    def interrupted_second_update(self):
        calls.append(self.num_timesteps)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return original(self)

    monkeypatch.setattr(PPO, "train", interrupted_second_update)
    run = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        _tiny_run(run, timesteps=1536, tensorboard=True)
    # Saved at the steps its weights learnt from: the interrupted rollout is not counted.
    assert _progress(run)["steps"] == 512 and calls == [512, 1024]
    assert yaml.safe_load((run / "config.yaml").read_text())["run"]["interrupted"] is True
    monkeypatch.setattr(PPO, "train", original)
    assert _tiny_run(None, timesteps=None, resume=run, tensorboard=True) == run
    assert _progress(run)["steps"] == 1536
    assert [p.name for p in (run / "tb").iterdir()] == ["ppo_1"], "a second TensorBoard run"
    assert len(list((run / "tb" / "ppo_1").iterdir())) == 2


@needs_core
def test_resume_says_what_is_wrong_with_the_run(tmp_path):
    run = _tiny_run(tmp_path / "run")
    with pytest.raises(ValueError, match=r"resume: the run at .* has trained 512 of its 512 env"):
        _tiny_run(None, timesteps=None, resume=run)
    with pytest.raises(ValueError, match=r"resume: the run at .* trained config 'hover', not 'w"):
        _tiny_run(None, task="waypoint", resume=run, timesteps=1024)
    with pytest.raises(FileNotFoundError, match=r"resume: expected a run directory with a saved"):
        _tiny_run(None, timesteps=None, resume=tmp_path / "nothing")
    with pytest.raises(ValueError, match=r"resume: the network saved in .* does not fit"):
        _tiny_run(None, resume=run, timesteps=1024, overrides_extra={"policy": {"net_arch": [8]}})
    from train.__main__ import _train_args, build_parser

    ns = build_parser().parse_args(["hover", "--resume", str(run)])
    assert _train_args("hover", ns).resume == run


# ------------------------------------------------------------------ policy files

SHIPPED = ["hover", "hover_residual", "waypoint", "waypoint_residual"]


@needs_core
@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_policies_load_without_trust_and_act_as_their_pickles_did(name):
    """Each shipped policy loads from policy.pt and normalize.json, and gives the actions
    recorded for it on 12 steps of 8 flights (within 2e-4 of full speed): for the policies
    converted from pickles, those their pickle version gave; for models/waypoint, trained
    in the safe format, those it gave when it was shipped."""
    run = MODELS / name
    assert not list(run.rglob("*.zip")) and not list(run.rglob("*.pkl")), "pickles shipped"
    reference = np.load(ROOT / "tests" / "data" / "shipped_policy_actions.npz")
    policy = load_policy(run)
    state = None
    # The residual policies' actions were recorded while the base controller's desired
    # force was unbounded, and some of these flights start far enough off to reach a bound.
    unbounded = mock.patch.object(geometric, "limit_force", lambda force, *_: force)
    with unbounded if name.endswith("_residual") else contextlib.nullcontext():
        for obs, expected in zip(
            reference[f"{name}/obs"], reference[f"{name}/actions"], strict=True
        ):
            actions, state = policy.predict(obs, state, deterministic=True)
            # Within 2e-4 of full speed: the heading turn's rounding, which normalisation
            # amplifies in the turned R21 column (docs/deployment.md), is not the pickles'.
            atol = 2e-4 * policy.interface.w_max
            np.testing.assert_allclose(actions, expected, rtol=1e-6, atol=atol)


def _pickle_run(tmp_path):
    """A run directory in the pickle format of earlier runs, and the PPO model in it."""
    from stable_baselines3 import PPO

    config = load_config("hover")
    venv = make_vec_env(config, 4, seed=0)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=32, device="cpu")
    run = tmp_path / "old"
    run.mkdir()
    model.save(run / "model.zip")
    venv.save(str(run / "vecnormalize.pkl"))
    (run / "config.yaml").write_text(yaml.safe_dump(config))
    return run, model, venv


@needs_core
def test_pickle_format_loads_only_when_trusted_and_matches_the_safe_format(tmp_path):
    run, model, venv = _pickle_run(tmp_path)
    with pytest.raises(UntrustedFileError, match=r"trusted=True \(command line: --trust-pickle\)"):
        load_policy(run)
    old = load_policy(run, trusted=True)
    save_policy(tmp_path / "new", model, venv, load_config("hover"))
    new = load_policy(tmp_path / "new")
    from quad_gym.sb3 import QuadVecEnv

    raw = QuadVecEnv(num_envs=4, **old.env_kwargs)
    obs = raw.reset()
    np.testing.assert_array_equal(old.predict(obs)[0], new.predict(obs)[0])
    assert load_statistics(run, trusted=True) == load_statistics(tmp_path / "new")
    venv.close()
    raw.close()
    from train.__main__ import main

    args = ["evaluate", "--hover", str(run), "--hover-residual", str(tmp_path / "none")]
    args += ["--tasks", "hover", "--episodes", "2", "--no-plots", "--out", str(tmp_path / "e")]
    with pytest.raises(UntrustedFileError):
        main(args)
    assert main([*args, "--trust-pickle"]) == 0
    assert "| learned |" in (tmp_path / "e" / "evaluation.md").read_text()


class _Payload:
    """Unpickling this creates the directory ``marker``: a stand-in for any code."""

    def __init__(self, marker: Path) -> None:
        self.marker = str(marker)

    def __reduce__(self):
        return (os.mkdir, (self.marker,))


def test_crafted_pickle_files_run_no_code_when_loaded_without_trust(tmp_path):
    marker = tmp_path / "code-ran"
    payload = pickle.dumps(_Payload(marker))
    run = tmp_path / "run"
    run.mkdir()
    (run / "vecnormalize.pkl").write_bytes(payload)
    # SB3's model.zip: the JSON "data" entry holds base64 pickles, unpickled by PPO.load.
    serialized = {":type:": "<class 'x'>", ":serialized:": base64.b64encode(payload).decode()}
    with zipfile.ZipFile(run / "model.zip", "w") as z:
        z.writestr("data", json.dumps({"policy_class": serialized}))
    (run / "config.yaml").write_text(yaml.safe_dump(load_config("hover")))
    for path in (run, run / "model.zip"):
        with pytest.raises(UntrustedFileError, match="pickle format"):
            load_policy(path)
    with pytest.raises(UntrustedFileError):
        load_statistics(run)
    with pytest.raises(UntrustedFileError):
        _tiny_run(tmp_path / "b", init=run)
    assert not marker.exists()
    # The files are real attacks: the loaders that unpickle run the payload.
    pickle.loads((run / "vecnormalize.pkl").read_bytes())
    assert marker.is_dir()
    marker.rmdir()
    from stable_baselines3.common.save_util import load_from_zip_file

    with warnings.catch_warnings(), contextlib.suppress(Exception):
        warnings.simplefilter("ignore")
        load_from_zip_file(run / "model.zip")
    assert marker.is_dir()


def test_a_policy_file_holding_objects_is_refused_unexecuted(tmp_path):
    import torch

    marker = tmp_path / "code-ran"
    run = tmp_path / "run"
    run.mkdir()
    torch.save({"format": FORMAT, "state_dict": _Payload(marker)}, run / "policy.pt")
    (run / "normalize.json").write_text('{"norm_obs": false}')
    (run / "config.yaml").write_text(yaml.safe_dump(load_config("hover")))
    with pytest.raises(ValueError, match="holds objects other than tensors and plain values"):
        load_policy(run)
    assert not marker.exists()
    torch.save({"state_dict": {}}, run / "policy.pt")
    with pytest.raises(ValueError, match="expected a 'quad_gym-policy-1' file"):
        load_policy(run)
    (run / "policy.pt").unlink()
    with pytest.raises(FileNotFoundError, match="path: expected a policy directory"):
        load_policy(run)


@needs_core
def test_the_criterions_best_policy_is_a_policy_directory(tmp_path):
    out = _tiny_run(
        tmp_path / "run",
        timesteps=1024,
        overrides_extra={"criterion": {"every": 512, "episodes": 2}},
    )
    best = yaml.safe_load((out / "best" / "config.yaml").read_text())["best"]
    assert best["timesteps"] >= 512
    assert load_policy(out / "best").predict(np.zeros((1, 22), np.float32))[0].shape == (1, 4)


def test_timing_median_counts_unmet_seeds_as_slowest():
    from train.__main__ import _median_time

    def run(steps: int | None, seconds: float) -> dict:
        return {
            "criterion_met_at_steps": steps,
            "train_seconds_without_eval": seconds,
            "wall_seconds": seconds + 10,
        }

    three = [run(300, 30.0), run(None, 99.0), run(100, 10.0)]
    assert _median_time(three).startswith("30.0 s training (40.0 s with evaluations), 300 env")
    # One of two met: the median is the unmet one, however fast the other.
    assert _median_time([run(100, 10.0), run(None, 5.0)]).startswith("not met")
    assert _median_time([run(None, 1.0)] * 3).startswith("not met")


def test_lr_schedule_stays_between_its_ends_past_the_total():
    from train.ppo import _lr_schedule

    schedule = _lr_schedule({"learning_rate": 5e-4, "lr_final": 1e-4})
    assert schedule(1.0) == 5e-4 and schedule(0.0) == 1e-4
    assert schedule(0.5) == pytest.approx(3e-4)
    # A last rollout that overshoots the total: progress below 0, far below for tiny runs.
    assert schedule(-0.2) == 1e-4 and schedule(-511.0) == 1e-4
    assert schedule(1.5) == 5e-4
    assert _lr_schedule({"learning_rate": 2e-4}) == 2e-4


@needs_core
def test_a_run_shorter_than_one_rollout_trains_at_the_final_rate(tmp_path):
    import torch

    out = _tiny_run(tmp_path / "run", timesteps=1)
    state = torch.load(out / "optimizer.pt", weights_only=True)
    assert state["num_timesteps"] == 512
    assert state["optimizer"]["param_groups"][0]["lr"] == pytest.approx(1e-4)
    weights = torch.load(out / "policy.pt", weights_only=True)["state_dict"]
    assert all(torch.isfinite(w).all() for w in weights.values())


def test_trainer_option_reaches_the_train_args():
    from train.__main__ import _train_args, build_parser

    parser = build_parser()
    assert _train_args("hover", parser.parse_args(["hover"])).trainer == "sb3"
    assert _train_args("hover", parser.parse_args(["hover", "--trainer", "fast"])).trainer == "fast"
    with pytest.raises(SystemExit):
        parser.parse_args(["waypoint", "--trainer", "jax"])


def test_train_hands_a_fast_run_to_train_fast(monkeypatch, tmp_path):
    calls = []
    fake = types.ModuleType("train.fast")
    fake.train_fast = lambda args: calls.append(args) or tmp_path
    monkeypatch.setitem(sys.modules, "train.fast", fake)
    args = TrainArgs(trainer="fast", timesteps=1, out=tmp_path)
    assert train(args) == tmp_path
    assert calls == [args]


def test_train_rejects_an_unknown_trainer():
    with pytest.raises(ValueError, match=r"trainer: expected one of \('sb3', 'fast'\), got 'jax'"):
        train(TrainArgs(trainer="jax"))


def test_set_overrides_accumulate_over_repeated_flags():
    from train.__main__ import _set, build_parser

    ns = build_parser().parse_args(
        ["hover", "--set", "ppo.gamma=0.98", "env.substeps=10", "--set", "timesteps=8"]
    )
    # A repeated --set adds to the earlier ones instead of replacing them.
    assert _set(ns.set) == {"ppo": {"gamma": 0.98}, "env": {"substeps": 10}, "timesteps": 8}


@pytest.mark.parametrize(
    ("pairs", "message"),
    [
        (["ppo=1", "ppo.n=2"], r"'ppo.n=2' sets a key inside ppo, which an earlier --set gave"),
        (["a.b=1", "a.b.c=2"], r"'a.b.c=2' sets a key inside a.b, which an earlier --set gave"),
        (["ppo.n=2", "ppo=1"], r"'ppo=1' replaces ppo, whose keys an earlier --set set"),
        (["=5"], r"^--set: expected KEY=VALUE with a key like ppo.n_epochs, got '=5'$"),
        (["ppo..n=5"], r"expected KEY=VALUE"),
        (["ppo.n_steps"], r"expected KEY=VALUE"),
        (["ppo.gamma=[1,"], r"^--set: the value of 'ppo.gamma=\[1,' is not YAML"),
    ],
)
def test_bad_set_pairs_are_command_line_errors(pairs, message):
    from train.__main__ import _set

    with pytest.raises(SystemExit, match=message):
        _set(pairs)


def test_set_conflicts_exit_cleanly_from_the_command_line():
    from train.__main__ import main

    with pytest.raises(SystemExit, match="sets a key inside ppo"):
        main(["hover", "--set", "ppo=1", "--set", "ppo.n=2", "--quiet"])
    with pytest.raises(SystemExit, match=r"^python -m train hover: ppo: expected a mapping"):
        main(["hover", "--set", "ppo=1", "--quiet"])


class _CountingPolicy:
    """Returns its call count as the action, so a test sees when it was asked."""

    action_mode = "normalized"

    def __init__(self, control_hz: float) -> None:
        self.env_kwargs = {"control_hz": control_hz}
        self.calls = 0

    def predict(self, obs, state=None, deterministic=True):
        self.calls += 1
        return np.full((len(obs), 4), self.calls / 100.0), state


@pytest.mark.parametrize(("policy_hz", "hold"), [(100.0, 1), (50.0, 2), (25.0, 4)])
def test_learned_holds_a_slower_policys_action_over_its_control_period(policy_hz, hold):
    from quad_gym import _native

    core = _native.VecCore(3, {"task": "hover"}, "disabled", 1)
    controller = ev.Learned(_CountingPolicy(policy_hz))
    controller.reset(core)
    obs = core.reset(seed=0)
    seen = [controller.act(obs, core, k)[0, 0] for k in range(8)]
    # A new action at steps 0, hold, 2 hold, ...; the same one in between.
    expected = [np.float32((k // hold + 1) / 100.0) for k in range(8)]
    assert seen == expected
    assert controller.policy.calls == 8 // hold


class _ConstantPolicy:
    """Acts ``action`` in every state, trained (as far as evaluation knows) in ``env``."""

    def __init__(self, action, env) -> None:
        self.action = np.asarray(action, dtype=np.float32)
        self.env_kwargs = env
        self.action_mode = env.get("action_mode", "normalized")
        self.action_config = {k: env[k] for k in ("max_body_rate",) if k in env}

    def predict(self, obs, state=None, deterministic=True):
        return np.tile(self.action, (len(obs), 1)), state


def test_a_policy_flies_in_the_action_mode_and_options_it_was_trained_in():
    from train.policy import Policy

    env = {"action_mode": "ctbr", "max_body_rate": [4.0, 4.0, 2.0], "control_hz": 100}
    policy = Policy(None, None, None, config={"env": env})
    assert policy.action_mode == "ctbr"
    assert policy.action_config == {"action_mode": "ctbr", "max_body_rate": [4.0, 4.0, 2.0]}
    assert ev.Learned(policy).action_config == policy.action_config
    assert Policy(None, None, None, config={"env": {}}).action_config == {
        "action_mode": "normalized"
    }
    nominal = Policy(None, None, None, config={"env": env, "nominal_actions": "speed"})
    assert nominal.action_mode == "rad_s"


def test_evaluation_flies_a_ctbr_policy_through_the_rate_loop():
    from quad_gym.baselines import as_params

    still = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0}
    still["init_rate_range"] = 0.0
    controller = ev.Learned(_ConstantPolicy([0.5, 0.0, 0.0, 0.0], {"action_mode": "ctbr"}))
    flight = ev.fly(controller, "hover", [still], 2, 0, steps=3)
    p = as_params("generic")
    weight = p.mass * p.gravity
    top = 4 * p.k2 * p.max_motor_speed**2
    # ctbr: collective thrust halfway from the weight to full thrust, shared equally.
    speed = np.sqrt((weight + 0.5 * (top - weight)) / (4 * p.k2))
    np.testing.assert_allclose(np.abs(flight.motor_speeds), speed, rtol=1e-5)


def test_learned_rejects_a_rate_that_does_not_divide_the_envs():
    from quad_gym import _native

    core = _native.VecCore(1, {"task": "hover"}, "disabled", 1)
    with pytest.raises(ValueError, match=r"control_hz: the policy acts at 30\.0 Hz"):
        ev.Learned(_CountingPolicy(30.0)).reset(core)


@needs_core
def test_demo_trains_the_fast_recipe_and_evaluates_it(tmp_path, capsys):
    from train.__main__ import DEMO_CONFIG, main

    args = ["demo", "--timesteps", "4096", "--num-envs", "32", "--episodes", "8"]
    args += ["--no-plots", "--no-progress", "--no-tensorboard", "--quiet"]
    args += ["--train-out", str(tmp_path / "run"), "--out", str(tmp_path / "eval")]
    assert main(args) == 0
    run = yaml.safe_load((tmp_path / "run" / "config.yaml").read_text())
    assert run["name"] == DEMO_CONFIG == "hover_fast"
    assert run["run"]["args"]["stop_on_criterion"] is True
    table = (tmp_path / "eval" / "evaluation.md").read_text()
    assert "| offsets | learned |" in table and "| offsets | geometric |" in table
    # 4096 steps are far too few: the demo says so instead of claiming the criterion.
    out = capsys.readouterr().out
    assert "(did not meet it;" in out and "evaluated in" in out
    assert run["run"]["trainer"] == "fast", "the demo takes the fast trainer"


@needs_core
def test_timing_reports_each_seed_from_its_run_record(tmp_path, capsys):
    from train.__main__ import main
    from train.ppo import run_record

    args = ["timing", "--seeds", "3", "--timesteps", "4096", "--num-envs", "32"]
    args += ["--no-progress", "--no-tensorboard", "--quiet", "--out", str(tmp_path)]
    # 4096 steps cannot meet the criterion: the exit status says a seed did not.
    assert main(args) == 1
    record = run_record(tmp_path / "seed3")
    assert record["args"]["seed"] == 3 and record["criterion_met_at_steps"] is None
    out = capsys.readouterr().out
    assert "sb3 seed 3: criterion met at None steps" in out
    assert "sb3: median over 1 seeds (0 met it): not met" in out


@needs_core
def test_timing_runs_trainers_side_by_side_seed_by_seed(tmp_path, capsys):
    import json

    from train.__main__ import main
    from train.ppo import run_record

    args = ["timing", "--seeds", "1", "2", "--trainers", "fast", "sb3", "--timesteps", "2048"]
    args += ["--num-envs", "32", "--no-progress", "--no-tensorboard", "--quiet"]
    assert main([*args, "--out", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    order = [line.split(":")[0] for line in out.splitlines() if " seed " in line]
    assert order == ["fast seed 1", "sb3 seed 1", "fast seed 2", "sb3 seed 2"]
    assert run_record(tmp_path / "fast" / "seed2")["trainer"] == "fast"
    summary = json.loads((tmp_path / "timing.json").read_text())
    assert [r["args"]["seed"] for r in summary["sb3"]] == [1, 2]
