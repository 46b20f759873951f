"""The fast trainer (train/fast.py): the same PPO as SB3 on the same objects.

Pinned against SB3 piece by piece (the env seen through the interface and the
normalisation, the advantages, the activation), then end to end: a run saves a policy
directory that loads safely, is reproducible, and learns hover.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from small_runs import small_run_args

from train import evaluate as ev
from train.config import ConfigError
from train.fast import fast_config, fast_tanh_module, train_fast
from train.policy import POLICY_FILE, find_normalize, load_policy, load_weights
from train.ppo import TrainArgs, make_vec_env, run_record
from train.rollout import Stepper as _Stepper
from train.rollout import gae as _gae

torch = pytest.importorskip("torch")


pytestmark = pytest.mark.usefixtures("one_torch_thread")


def test_fast_tanh_is_tanh_with_its_derivative():
    x = torch.linspace(-30.0, 30.0, 200_001, requires_grad=True)
    y = fast_tanh_module()()(x)
    np.testing.assert_allclose(y.detach(), torch.tanh(x.detach()), rtol=0, atol=1e-6)
    (grad,) = torch.autograd.grad(y.sum(), x)
    expected = 1.0 - torch.tanh(x.detach()) ** 2
    np.testing.assert_allclose(grad, expected, rtol=0, atol=1e-6)


def test_advantages_equal_sb3_rollout_buffers():
    from gymnasium import spaces
    from stable_baselines3.common.buffers import RolloutBuffer

    steps, n, gamma, lam = 7, 5, 0.96, 0.9
    rng = np.random.default_rng(3)
    rewards = rng.normal(size=(steps, n)).astype(np.float32)
    values = rng.normal(size=(steps, n)).astype(np.float32)
    starts = (rng.random((steps, n)) < 0.3).astype(np.float32)
    last_values = rng.normal(size=n).astype(np.float32)
    last_dones = (rng.random(n) < 0.5).astype(np.float32)
    box = spaces.Box(-1, 1, (2,), np.float32)
    buf = RolloutBuffer(steps, box, box, n_envs=n, gamma=gamma, gae_lambda=lam)
    for t in range(steps):
        buf.add(
            np.zeros((n, 2)),
            np.zeros((n, 2)),
            rewards[t],
            starts[t],
            torch.as_tensor(values[t]),
            torch.zeros(n),
        )
    buf.compute_returns_and_advantage(torch.as_tensor(last_values), last_dones)
    ours = _gae(
        torch.as_tensor(rewards),
        torch.as_tensor(values),
        torch.as_tensor(starts),
        torch.as_tensor(last_dones),
        torch.as_tensor(last_values),
        gamma,
        lam,
    )
    np.testing.assert_allclose(ours.numpy(), buf.advantages, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize(
    ("task", "extra"), [("hover_fast", {}), ("waypoint", {}), ("hover_ctbr", {"history": 2})]
)
def test_the_stepper_sees_what_sb3s_wrappers_give(task, extra):
    """Same actions into the SB3 chain (QuadVecEnv, interface, VecMonitor, VecNormalize)
    and into the fast trainer's stepper: equal observations, rewards, dones and final
    observations of truncated episodes, over episode ends of both kinds. (The SB3 chain's
    terminal observations once were the new episodes' first ones.) With a history, the
    rows of new episodes restart theirs in both."""
    config = fast_config(task, {"env": {"max_episode_steps": 7}, **extra})
    n, gamma = 16, 0.96
    chain = make_vec_env(config, n, 5)
    fast_venv = make_vec_env(config, n, 5)
    stepper = _Stepper(fast_venv, config, gamma)
    np.testing.assert_allclose(stepper.reset(), chain.reset(), rtol=1e-6, atol=1e-6)
    rng = np.random.default_rng(0)
    ended = truncated_seen = 0
    for _ in range(30):
        actions = rng.uniform(-1.5, 1.5, (n, 4)).astype(np.float32)
        obs, rewards, dones, cut, final = stepper.step(actions)
        ref_obs, ref_rewards, ref_dones, infos = chain.step(np.clip(actions, -1, 1))
        np.testing.assert_array_equal(dones, ref_dones)
        np.testing.assert_allclose(obs, ref_obs, rtol=1e-5, atol=1e-5)
        np.testing.assert_allclose(rewards, ref_rewards, rtol=1e-5, atol=1e-5)
        want = [i for i, info in enumerate(infos) if info.get("TimeLimit.truncated")]
        assert cut.tolist() == want
        for row, i in zip(final, cut, strict=True):
            np.testing.assert_allclose(row, infos[i]["terminal_observation"], atol=1e-5)
        ended += int(dones.sum())
        truncated_seen += len(cut)
    assert truncated_seen > 0
    if task != "waypoint":
        assert ended > truncated_seen, "crashes too were exercised"
    np.testing.assert_allclose(
        find_normalize(fast_venv).ret_rms.var, find_normalize(chain).ret_rms.var, rtol=1e-6
    )


def _run(
    out: Path,
    timesteps: int,
    seed: int = 0,
    init: Path | None = None,
    torch_threads: int | None = None,
    **overrides,
) -> Path:
    fast = {"num_envs": 32, "ppo": {"n_steps": 16, "batch_size": 256, "n_epochs": 2}}
    fast.update(overrides.pop("fast", {}))
    args = small_run_args(
        out,
        timesteps=timesteps,
        seed=seed,
        fast=fast,
        overrides=overrides,
        init=init,
        torch_threads=torch_threads,
    )
    return train_fast(args)


def test_a_run_saves_a_policy_that_loads_safely_and_acts(tmp_path):
    out = _run(tmp_path / "run", 2048)
    record = run_record(out)
    assert record["trainer"] == "fast"
    assert record["env_steps"] == 2048
    policy = load_policy(out)  # the safe format: no trust needed
    obs = np.zeros((3, 22), np.float32)
    obs[:, 6:15] = np.eye(3).reshape(9)  # level attitude
    actions, _ = policy.predict(obs, deterministic=True)
    assert actions.shape == (3, 4) and np.isfinite(actions).all()


def test_the_same_seed_gives_the_same_weights(tmp_path):
    a, b, c = (
        load_weights(_run(tmp_path / name, 1536, seed=seed) / POLICY_FILE)
        for name, seed in (("a", 3), ("b", 3), ("c", 4))
    )
    state_a, state_b, state_c = (w["state_dict"] for w in (a, b, c))
    for key in state_a:
        assert torch.equal(state_a[key], state_b[key]), key
    assert any(not torch.equal(state_a[k], state_c[k]) for k in state_a)


def test_the_weights_do_not_depend_on_the_thread_count(tmp_path):
    """The policy's initialisation, the native learner and its rollouts all give the same
    bits on one thread as on two."""
    one, two = (
        load_weights(_run(tmp_path / str(t), 1536, seed=2, torch_threads=t) / POLICY_FILE)
        for t in (1, 2)
    )
    for key, value in one["state_dict"].items():
        assert torch.equal(value, two["state_dict"][key]), key


def test_init_starts_from_a_saved_policy(tmp_path):
    src = _run(tmp_path / "src", 1024, seed=1)
    # Learning rate 0: the network must be exactly the one it started from.
    frozen = {"ppo": {"learning_rate": 0.0, "lr_final": 0.0}}
    out = _run(tmp_path / "tuned", 1024, seed=2, init=src, fast=frozen)
    before = load_weights(src / POLICY_FILE)["state_dict"]
    after = load_weights(out / POLICY_FILE)["state_dict"]
    for key in before:
        assert torch.equal(before[key], after[key]), key


def test_options_it_lacks_are_refused_by_name(tmp_path):
    for name in ("resume", "checkpoint_every"):
        args = TrainArgs(task="hover_fast", trainer="fast", out=tmp_path)
        setattr(args, name, tmp_path if name == "resume" else 1000)
        with pytest.raises(ValueError, match=f"^{name}: the fast trainer"):
            train_fast(args)


def test_the_adaptive_learning_rate_follows_the_kl(tmp_path):
    out = _run(tmp_path / "kl", 4096, fast={"ppo": {"desired_kl": 1e-9, "learning_rate": 1e-3}})
    lrs = [row["learning_rate"] for row in run_record(out)["history"]]
    # A KL target far below any step's KL divides the rate at every minibatch step.
    assert lrs[-1] < lrs[0] < 1e-3


def test_fast_only_keys_belong_in_the_fast_section():
    with pytest.raises(ConfigError, match="desired_kl"):
        fast_config("hover_fast", {"ppo": {"desired_kl": 0.01}})
    with pytest.raises(ConfigError, match="did you mean 'desired_kl'"):
        fast_config("hover_fast", {"fast": {"ppo": {"desird_kl": 0.01}}})
    assert fast_config("hover_fast", {"fast": {"num_envs": 8}})["num_envs"] == 8


@pytest.mark.slow
def test_the_fast_trainer_learns_hover_from_scratch(tmp_path):
    """A short run clearly beats its own initial policy (crashes and distance)."""
    out = _run(
        tmp_path / "learn",
        600_000,
        fast={"num_envs": 256, "ppo": {"n_steps": 64, "batch_size": 2048, "n_epochs": 10}},
    )
    groups = [{**ev.SCENARIOS["hover"]["offsets"][0]}]
    after = ev.hover_metrics(ev.fly(ev.Learned(load_policy(out)), "hover", groups, 128, 7))
    assert after["crash_rate"] <= 0.05, after
    assert after["final_error_m"] <= 0.2, after


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a GPU that torch sees")
@pytest.mark.parametrize("trainer", ["fast", "sb3"])
def test_the_learner_runs_on_the_gpu_where_there_is_one(tmp_path, trainer):
    from train.ppo import learner_device, train

    assert learner_device() == "cuda"
    args = TrainArgs(
        task="hover_fast",
        trainer=trainer,
        timesteps=2048,
        num_envs=32,
        out=tmp_path / trainer,
        progress_bar=False,
        tensorboard=False,
        verbose=0,
        overrides={"criterion": {"always": False}, "ppo": {"n_steps": 64, "batch_size": 512}},
    )
    out = train(args)
    policy = load_policy(out, device="cuda")
    assert next(policy.model.parameters()).device.type == "cuda"


def test_the_learner_is_on_the_cpu_without_a_gpu(monkeypatch):
    from train.ppo import learner_device

    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert learner_device() == "cpu"
