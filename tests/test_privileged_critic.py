"""The fast trainer's asymmetric critic (``ppo.privileged_critic``, train/privileged.py):
its inputs are the simulator's wind and airframe, its values drive the advantages, and the
actor it trains saves and loads as any policy."""

from __future__ import annotations

import numpy as np
import pytest
from small_runs import small_run_args

from train.fast import _update, train_fast
from train.policy import POLICY_FILE, load_policy, load_weights
from train.ppo import make_vec_env, run_record
from train.privileged import (
    AIRFRAME_FIELDS,
    DIM,
    WIND_SCALE,
    NativeCritic,
    Privileged,
    make_critic,
)

torch = pytest.importorskip("torch")

pytestmark = pytest.mark.usefixtures("one_torch_thread")


def _venv(n: int = 6, **env):
    config = {
        "env": {
            "task": "hover",
            "wind_speed": [1.0, 5.0],
            "domain_randomization": {"mass": 0.3, "k2": 0.2, "inertia": 0.1, "k1": 0.1},
            **env,
        },
        "normalize": None,
        "ppo": {"gamma": 0.99},
    }
    return make_vec_env(config, n, seed=4)


def test_the_features_are_the_wind_in_the_heading_frame_and_the_airframe_ratios():
    venv = _venv()
    core = venv.unwrapped.core
    venv.reset()
    priv = Privileged(core, core.config["params"])
    core.step(np.zeros((core.num_envs, 4), np.float32))
    feats = priv.features()
    assert feats.shape == (core.num_envs, DIM) and feats.dtype == np.float32
    rot = core.get_state()["rotation"]
    wind = core.wind()
    for i in range(core.num_envs):
        yaw = np.arctan2(rot[i, 1, 0], rot[i, 0, 0])
        c, s = np.cos(yaw), np.sin(yaw)
        heading = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        np.testing.assert_allclose(feats[i, :3], heading.T @ wind[i] / WIND_SCALE, atol=1e-6)
        p, nom = core.params_of(i), core.config["params"]
        ratios = [p[k] / nom[k] - 1 for k in AIRFRAME_FIELDS]
        np.testing.assert_allclose(feats[i, 3 : 3 + len(AIRFRAME_FIELDS)], ratios, atol=1e-6)
    # The horizontal wind is 1-5 m/s and the mass is randomised: neither part is empty.
    assert (np.linalg.norm(feats[:, :2], axis=1) > 0.05).all()
    assert np.ptp(feats[:, 3]) > 0.01


def test_refresh_reads_the_new_episodes_airframe():
    venv = _venv()
    core = venv.unwrapped.core
    venv.reset()
    priv = Privileged(core, core.config["params"])
    before = priv.features()[:, 3:].copy()
    core.reset(seed=99)
    priv.refresh(np.array([2]))
    after = priv.features()[:, 3:]
    assert not np.allclose(after[2], before[2])
    np.testing.assert_array_equal(np.delete(after, 2, 0), np.delete(before, 2, 0))


def test_the_update_trains_the_critic_and_not_the_policys_value_head():
    venv = _venv()
    from stable_baselines3 import PPO

    model = PPO("MlpPolicy", venv, n_steps=1, batch_size=6, seed=0, device="cpu")
    policy = model.policy
    critic = make_critic(22, [16, 16], "cpu")
    policy.optimizer = torch.optim.Adam(list(policy.parameters()) + list(critic.parameters()))
    n_steps, n = 4, 6
    g = torch.Generator().manual_seed(0)
    obs = torch.randn(n_steps, n, 22, generator=g)
    actions = torch.randn(n_steps, n, 4, generator=g).clamp(-1, 1)
    with torch.no_grad():
        _, logp, _ = policy.evaluate_actions(obs.reshape(-1, 22), actions.reshape(-1, 4))
    returns = torch.randn(n_steps, n, generator=g)
    priv = torch.randn(n_steps, n, DIM, generator=g)
    adv = torch.randn(n_steps, n, generator=g)
    critic_before = [p.detach().clone() for p in critic.parameters()]
    head_before = policy.value_net.weight.detach().clone()
    actor_before = policy.action_net.weight.detach().clone()
    ppo = {
        "clip_range": 0.2,
        "ent_coef": 0.0,
        "vf_coef": 0.5,
        "max_grad_norm": 0.5,
        "n_epochs": 2,
        "normalize_advantage": True,
        "target_kl": None,
        "desired_kl": None,
    }
    _update(
        policy,
        ppo,
        1e-3,
        12,
        obs,
        actions,
        logp.reshape(n_steps, n),
        adv,
        returns,
        priv,
        critic=critic,
    )
    assert any(
        not torch.equal(a, b) for a, b in zip(critic_before, critic.parameters(), strict=True)
    )
    assert torch.equal(policy.value_net.weight, head_before)
    assert not torch.equal(policy.action_net.weight, actor_before)


def _args(tmp_path, **ppo):
    fast = {"num_envs": 16, "ppo": {"n_steps": 16, "batch_size": 128, "n_epochs": 2, **ppo}}
    return small_run_args(tmp_path, seed=1, fast=fast)


@pytest.mark.parametrize("learner", ["native", "torch"])
def test_a_privileged_run_saves_an_actor_that_loads_and_is_reproducible(tmp_path, learner):
    a = train_fast(_args(tmp_path / "a", privileged_critic=True, learner=learner))
    b = train_fast(_args(tmp_path / "b", privileged_critic=True, learner=learner))
    plain = train_fast(_args(tmp_path / "plain", learner=learner, rollout="python"))
    assert run_record(a)["learner"] == learner
    wa, wb, wp = (load_weights(p / POLICY_FILE)["state_dict"] for p in (a, b, plain))
    for key in wa:
        assert torch.equal(wa[key], wb[key]), key
    # Other advantages, so another actor.
    assert any(not torch.equal(wa[k], wp[k]) for k in wa if k.startswith("action_net"))
    policy = load_policy(a)
    obs = np.zeros((2, 22), np.float32)
    obs[:, 6:15] = np.eye(3).reshape(9)
    actions, _ = policy.predict(obs, deterministic=True)
    assert actions.shape == (2, 4) and np.isfinite(actions).all()


def test_the_native_critic_is_the_torch_critic_and_its_update_fits_the_returns():
    torch.manual_seed(5)
    native = NativeCritic(22, [32, 32])
    torch.manual_seed(5)
    reference = make_critic(22, [32, 32], "cpu")
    g = torch.Generator().manual_seed(1)
    obs = torch.randn(8, 64, 22, generator=g)
    priv = torch.randn(8, 64, DIM, generator=g)
    x = torch.cat([obs, priv], dim=2).reshape(-1, 22 + DIM)
    with torch.no_grad():
        np.testing.assert_allclose(native(x), reference(x), rtol=1e-5, atol=1e-5)
    # Returns that only the privileged part explains.
    returns = 2.0 * priv[..., 0] - priv[..., 5]
    ppo = {"n_epochs": 10, "clip_range": 0.2, "vf_coef": 0.5, "max_grad_norm": 0.5}
    first = native.update(ppo, 3e-3, 128, obs, priv, returns, seed=0)
    for k in range(1, 20):
        last = native.update(ppo, 3e-3, 128, obs, priv, returns, seed=k)
    assert last < 0.2 * first
    # Its zero actor never moves.
    assert not native.params[: 4 * (22 + DIM) + 4].any() and not native.params[-4:].any()


def test_the_native_rollout_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match=r"^ppo\.rollout: the privileged critic"):
        train_fast(_args(tmp_path, privileged_critic=True, rollout="native"))
