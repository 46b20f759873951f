"""Ray at small scale: a Tune sweep on a local Ray of 2 CPUs, a trial killed and restarted,
and RLlib PPO on the native VectorEnv. Skipped when Ray is not installed
(``pip install ".[ray]"``; scripts/setup.sh installs it)."""

from __future__ import annotations

import json
import os
import signal
import threading
import time

import numpy as np
import pytest

pytest.importorskip("ray")
pytest.importorskip("ray.tune")
pytest.importorskip("stable_baselines3")

import ray

from train import sweep as sw
from train.policy import load_policy

#: A trial of a few seconds: 2048 env steps of 16 envs, one epoch, a final check of 16
#: episodes per scenario.
TINY = {"fast": {"ppo": {"n_steps": 64, "batch_size": 256, "n_epochs": 1}}}
TINY_ARGS = {"timesteps": 2048, "num_envs": 16, "final_episodes": 16, "verbose": False}


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray of 2 CPUs for the module's tests, shut down after them."""
    if ray.is_initialized():
        ray.shutdown()
    # A new local Ray even where a cluster is running on this machine.
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_seeds_and_grid_parse():
    assert sw.parse_seeds("0-3,7") == [0, 1, 2, 3, 7]
    assert sw.parse_seeds("5") == [5]
    for bad in ("3-1", "a", "-1", "0-"):
        with pytest.raises(ValueError, match="seeds: expected"):
            sw.parse_seeds(bad)
    fixed, axes = sw.grid(
        {"ppo": {"learning_rate": ["3e-4", 1.0e-3], "n_epochs": 5}, "policy": {"x": [[8, 8]]}}
    )
    assert fixed == {"ppo": {"n_epochs": 5}}
    assert axes == {"ppo.learning_rate": [3e-4, 1e-3], "policy.x": [[8, 8]]}
    trials = sw.combinations([0, 1], axes)
    assert len(trials) == 4
    assert trials[0] == {"ppo.learning_rate": 3e-4, "policy.x": [8, 8], "seed": 0}
    with pytest.raises(ValueError, match=r"--set ppo\.gamma: an empty list"):
        sw.grid({"ppo": {"gamma": []}})


def test_wilson_interval():
    lo, hi = sw.wilson(99, 100)
    # Reference values of the Wilson score interval (z = 1.96) for 99 of 100.
    assert lo == pytest.approx(0.9455, abs=1e-4) and hi == pytest.approx(0.9982, abs=1e-4)
    assert sw.wilson(0, 10)[0] == 0.0 and sw.wilson(10, 10)[1] == pytest.approx(1.0)
    assert sw.wilson(5, 10)[0] == pytest.approx(1 - sw.wilson(5, 10)[1])
    with pytest.raises(ValueError, match="n: expected at least one trial"):
        sw.wilson(0, 0)
    with pytest.raises(ValueError, match="successes: expected between 0 and n"):
        sw.wilson(11, 10)


def test_the_table_groups_seeds_and_counts_unmet_ones_as_slowest():
    trials = [
        {
            "params": {"seed": s, "ppo.lr": lr},
            "met_at_steps": met,
            "train_seconds": t,
            "success/nominal": rate,
            "episodes/nominal": 100,
        }
        for s, lr, met, t, rate in [
            (0, 1, 1000, 10.0, 1.0),
            (1, 1, None, 50.0, 0.9),
            (2, 1, 3000, 30.0, 0.99),
            (0, 2, None, 60.0, 0.5),
            (1, 2, None, 60.0, 0.4),
            (2, 2, 2000, 20.0, 1.0),
        ]
    ]
    groups = {g["values"]["ppo.lr"]: g for g in sw.summarize(trials, ["ppo.lr"])["groups"]}
    one, two = groups[1], groups[2]
    assert (one["met"], one["trials"], two["met"]) == (2, 3, 1)
    assert one["median_seconds_to_criterion"] == 30.0
    assert two["median_seconds_to_criterion"] is None
    assert one["seconds_met"] == {"median": 20.0, "min": 10.0, "max": 30.0}
    assert one["success"]["nominal"]["pooled"] == pytest.approx(289 / 300)
    assert one["met_ci"] == sw.wilson(2, 3)
    table = sw.markdown({"groups": list(groups.values())})
    assert "| ppo.lr=1 | 2/3" in table and "not met" in table


def _check_results(summary, seeds):
    trials = summary["trials"]
    assert sorted(t["seed"] for t in trials) == seeds, trials
    for trial in trials:
        assert "error" not in trial, trial
        assert trial["env_steps"] >= 2048
        assert trial["episodes/nominal"] == 16
        assert 0.0 <= trial["success/nominal"] <= 1.0


@pytest.mark.timeout(240)
def test_a_two_trial_sweep_runs_the_projects_trainer(local_ray, tmp_path, capsys):
    """``python -m train sweep`` with two seeds, one trial each, on the local Ray; each
    trial's policy is in Tune's storage and loads like any run's; trained with different
    seeds, their weights differ."""
    from train.__main__ import main

    argv = ["sweep", "hover_fast", "--seeds", "0-1", "--timesteps", "2048", "--num-envs", "16"]
    argv += ["--final-episodes", "16", "--storage", str(tmp_path), "--name", "two", "--quiet"]
    argv += ["--set", "fast.ppo.n_steps=64", "fast.ppo.batch_size=256", "fast.ppo.n_epochs=1"]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "\n| combination | seeds met" in printed and printed.endswith("32 ep.) |\n")
    summary = json.loads((tmp_path / "two" / "sweep.json").read_text())
    _check_results(summary, [0, 1])
    assert summary["groups"][0]["trials"] == 2
    assert summary["meta"]["fixed"] == TINY
    saved = sorted((tmp_path / "two").glob("*/checkpoint_000000"))
    assert len(saved) == 2
    policies = [load_policy(p) for p in saved]
    assert {p.config["run"]["args"]["seed"] for p in policies} == {0, 1}
    obs = np.zeros((1, policies[0].model.observation_space.shape[0]), np.float32)
    first, second = (p.model.predict(obs, deterministic=True)[0] for p in policies)
    assert not np.allclose(first, second)
    # Resumed, a finished sweep runs nothing again and gives the same table.
    (tmp_path / "two" / "sweep.json").unlink()
    assert main(["sweep", "other", "--resume", "--name", "two", "--storage", str(tmp_path)]) == 0
    again = json.loads((tmp_path / "two" / "sweep.json").read_text())
    assert again["trials"] == summary["trials"] and again["meta"]["task"] == "hover_fast"


def test_the_sweep_command_line_rejects_bad_input(local_ray, tmp_path):
    from train.__main__ import main

    with pytest.raises(SystemExit, match="--seeds: expected ranges"):
        main(["sweep", "hover_fast", "--seeds", "x"])
    with pytest.raises(SystemExit, match="resume: no sweep to continue"):
        main(["sweep", "hover_fast", "--resume", "--name", "none", "--storage", str(tmp_path)])
    with pytest.raises(SystemExit, match="cpus_per_trial: expected at least 1"):
        main(["sweep", "hover_fast", "--cpus-per-trial", "0"])
    with pytest.raises(SystemExit, match="num_env_runners: expected 0 or more"):
        main(["hover_fast", "--backend", "rllib", "--num-env-runners", "-1"])
    with pytest.raises(SystemExit, match="stop_on_criterion: the rllib backend does not"):
        main(["hover_fast", "--backend", "rllib", "--stop-on-criterion"])


@pytest.mark.timeout(240)
def test_a_killed_trial_is_restarted_by_tune(local_ray, tmp_path, capsys):
    """SIGKILL the process of the sweep's trial as it starts: Tune restarts it
    (FailureConfig) and the sweep ends with the trial's result."""
    pids = tmp_path / "pids" / "trial"
    killed: list[int] = []

    def kill_first() -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not killed:
            found = sorted(pids.parent.glob("trial.*")) if pids.parent.is_dir() else []
            if found:
                pid = json.loads(found[0].read_text())["pid"]
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
            time.sleep(0.05)

    watcher = threading.Thread(target=kill_first, daemon=True)
    watcher.start()
    summary = sw.sweep(
        "hover_fast", [3], TINY, storage=tmp_path, name="ft", pid_file=pids, **TINY_ARGS
    )
    watcher.join(timeout=5)
    assert len(killed) == 1
    started = [json.loads(p.read_text())["pid"] for p in pids.parent.glob("trial.*")]
    assert len(started) == 2 and killed[0] in started, started
    _check_results(summary, [3])
    with capsys.disabled():
        print(
            f"\nfault tolerance: killed trial process {killed[0]} (SIGKILL); Tune restarted "
            f"the trial in process {next(p for p in started if p != killed[0])}, which "
            f"finished: {summary['trials'][0]}"
        )


# ----------------------------------------------------------------------------- RLlib


@pytest.mark.timeout(240)
def test_rllib_ppo_trains_on_the_native_vector_env_and_exports_a_policy(local_ray, tmp_path):
    """Two env runners, each holding one native Quad-v0 VectorEnv (not N sub-envs) with
    its own block of seeds; a few PPO iterations; the exported policy directory loads with
    load_policy, acts as the RLlib module does, and flies in train/evaluate.py."""
    import torch

    from quad_gym.vector_env import QuadVectorEnv
    from train import evaluate as ev
    from train.config import load_config
    from train.rllib import (
        algorithm_config,
        describe_runner,
        export_policy,
        runner_seed,
        sb3_state_dict,
    )

    overrides = {"ppo": {"n_steps": 32, "batch_size": 256, "n_epochs": 2}}
    config = load_config("hover_fast", overrides)
    config["num_envs"] = 8
    algo = algorithm_config(config, seed=4, num_env_runners=2).build_algo()
    try:
        found = algo.env_runner_group.foreach_env_runner(describe_runner, local_env_runner=False)
        assert sorted(found) == [
            (k, QuadVectorEnv.__name__, 8, runner_seed(4, k, 8)) for k in (1, 2)
        ]
        steps = [int(algo.train()["num_env_steps_sampled_lifetime"]) for _ in range(3)]
        assert steps[-1] >= 3 * 32 * 8 * 2 and steps == sorted(steps)
        out = tmp_path / "rllib"
        export_policy(algo, out, config)
        policy = load_policy(out)
        # The exported network and normalisation act as the RLlib module and its filter.
        rng = np.random.default_rng(0)
        raw = rng.normal(0.0, 1.0, (5, policy.model.observation_space.shape[0]))
        module = algo.learner_group._learner.module["default_policy"]
        weights = {k: v.detach().numpy() for k, v in module.state_dict().items()}
        state = sb3_state_dict(weights, 2)
        for key, value in policy.model.state_dict().items():
            torch.testing.assert_close(value, state[key])
        inputs = torch.as_tensor(policy.normalize(raw))
        with torch.no_grad():
            mean = module.forward_inference({"obs": inputs})["action_dist_inputs"][:, :4]
        ours, _ = policy.model.predict(policy.normalize(raw), deterministic=True)
        np.testing.assert_allclose(ours, np.clip(mean.numpy(), -1, 1), rtol=1e-5, atol=1e-6)
        from ray.rllib.connectors.env_to_module import MeanStdFilter

        pipeline = algo.env_runner_group.local_env_runner._env_to_module
        (connector,) = [c for c in pipeline.connectors if isinstance(c, MeanStdFilter)]
        (merged,) = connector._filters.values()
        np.testing.assert_allclose(
            policy.normalize(raw), merged(raw, update=False), rtol=1e-4, atol=1e-4
        )
        assert np.all(policy.obs_var >= 0) and np.any(policy.obs_mean != 0)
    finally:
        algo.stop()
    groups = [{**ev.SCENARIOS["hover"]["offsets"][0]}]
    metrics = ev.hover_metrics(ev.fly(ev.Learned(policy), "hover", groups, 8, 7))
    assert metrics["episodes"] == 8
    # Through the command line too: one env runner, until 600 env steps are sampled.
    from train.__main__ import main

    argv = ["hover_fast", "--backend", "rllib", "--num-env-runners", "1", "--quiet"]
    argv += ["--timesteps", "600", "--num-envs", "8", "--out", str(tmp_path / "cli")]
    argv += ["--set", "ppo.n_steps=32", "ppo.batch_size=256", "ppo.n_epochs=1"]
    assert main(argv) == 0
    record = load_policy(tmp_path / "cli").config["run"]
    assert record["backend"] == "rllib" and record["env_steps"] >= 600


@pytest.mark.parametrize("task", ["hover_fast", "waypoint"])
def test_the_rllib_env_sees_what_the_sb3_chain_gives(task):
    """The same actions into RLlib's env (native VectorEnv, next-step autoreset, through
    InterfaceVectorEnv) and into the trainers' SB3 chain (same-step autoreset): equal
    observations, rewards and final observations over three episodes, so the interface's
    state (error integral, disturbance estimate) restarts where each episode does."""
    from train.config import load_config
    from train.ppo import make_vec_env
    from train.rllib import make_env

    config = load_config(task, {"env": {"max_episode_steps": 7}, "normalize": None})
    n, close = 6, {"rtol": 1e-5, "atol": 1e-5}
    chain = make_vec_env(config, n, 5, num_threads=1)
    ours = make_env({"config": config, "seed": 5, "num_envs": n, "env_threads": 1})
    ref = chain.reset()
    obs, _ = ours.reset()
    np.testing.assert_allclose(obs, ref, **close)
    rng = np.random.default_rng(0)
    for _ in range(3):
        for t in range(7):
            # Small actions: no crash, so every episode ends by truncation at step 7.
            actions = rng.uniform(-0.2, 0.2, (n, 4)).astype(np.float32)
            ref, ref_rewards, dones, infos = chain.step(actions)
            obs, rewards, terminated, truncated, _ = ours.step(actions)
            np.testing.assert_allclose(rewards, ref_rewards, **close)
            assert not terminated.any()
            if t < 6:
                assert not dones.any() and not truncated.any()
                np.testing.assert_allclose(obs, ref, **close)
            else:
                assert dones.all() and truncated.all()
                final = np.stack([info["terminal_observation"] for info in infos])
                np.testing.assert_allclose(obs, final, **close)
        # The next-step reset: actions ignored, the new episodes' first observations.
        obs, *_ = ours.step(rng.uniform(-1, 1, (n, 4)).astype(np.float32))
        np.testing.assert_allclose(obs, ref, **close)
    ours.close()
    chain.close()
