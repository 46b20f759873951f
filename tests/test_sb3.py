"""``quad_gym.sb3.QuadVecEnv`` (stable-baselines3 VecEnv, same-step autoreset): infos,
truncation bootstrapping fields, seeding, VecMonitor/VecNormalize and a PPO smoke run."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import VecEnv, VecMonitor, VecNormalize

from quad_gym.env import QuadEnv
from quad_gym.sb3 import QuadVecEnv

INFO_KEYS = [
    "TimeLimit.truncated",
    "crashed",
    "distance",
    "episode_step",
    "is_success",
    "waypoint_index",
]


def actions(n, steps, seed=0, scale=1.0):
    rng = np.random.default_rng(seed)
    return (scale * rng.uniform(-1, 1, (steps, n, 4))).astype(np.float32)


def test_importing_quad_gym_does_not_import_sb3():
    code = "import sys, quad_gym; print('stable_baselines3' in sys.modules)"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


@pytest.mark.parametrize("n", [1, 7, 64])
def test_spaces_shapes_and_infos(n):
    venv = QuadVecEnv(num_envs=n)
    assert isinstance(venv, VecEnv) and venv.num_envs == n
    assert venv.observation_space.shape == (22,)  # per instance, as SB3 expects
    assert venv.action_space.shape == (4,) and venv.action_space.dtype == np.float32
    assert venv.core.autoreset == "same_step"
    obs = venv.reset()
    assert obs.shape == (n, 22) and obs.dtype == np.float32
    assert len(venv.reset_infos) == n
    for a in actions(n, 5):
        obs, rew, done, infos = venv.step(a)
        assert obs.shape == (n, 22) and obs.dtype == np.float32
        assert all(o in venv.observation_space for o in obs)
        assert rew.shape == (n,) and rew.dtype == np.float32
        assert done.shape == (n,) and done.dtype == np.bool_
        assert isinstance(infos, list) and len(infos) == n
        for info, d in zip(infos, done, strict=True):
            assert type(info["TimeLimit.truncated"]) is bool
            assert ("terminal_observation" in info) == bool(d)
            if d:
                keys = sorted(k for k in info if k != "terminal_observation")
                assert keys == INFO_KEYS
                assert type(info["is_success"]) is bool and type(info["distance"]) is float
            else:
                assert list(info) == ["TimeLimit.truncated"]


def test_truncation_fills_terminal_observation_and_time_limit():
    n, steps = 3, 4
    venv = QuadVecEnv(num_envs=n, max_episode_steps=steps)
    venv.seed(20)
    venv.reset()
    acts = actions(n, steps, seed=1, scale=0.1)
    for a in acts:
        obs, _, done, infos = venv.step(a)
    assert done.all()
    for i, info in enumerate(infos):
        assert info["TimeLimit.truncated"] is True and info["crashed"] is False
        assert info["episode_step"] == steps
        term = info["terminal_observation"]
        assert term.shape == (22,) and term.dtype == np.float32
        # same as a single env seeded 20 + i; the returned obs starts the next episode
        single = QuadEnv(max_episode_steps=steps)
        single.reset(seed=20 + i)
        for a in acts[:, i]:
            s_obs, _, _, s_trunc, _ = single.step(a)
        assert s_trunc
        np.testing.assert_array_equal(term, s_obs)
        np.testing.assert_array_equal(obs[i], single.reset()[0])
    obs, _rew, done, infos = venv.step(acts[0])
    assert not done.any() and all("terminal_observation" not in i for i in infos)
    assert all(list(i) == ["TimeLimit.truncated"] for i in infos)
    assert venv.core.info()["episode_step"].tolist() == [1] * n


def test_termination_is_not_time_limit_truncation():
    venv = QuadVecEnv(num_envs=2, max_distance=1e-3)  # every start crashes on step 1
    venv.reset()
    _obs, _rew, done, infos = venv.step(np.zeros((2, 4), np.float32))
    assert done.all()
    for info in infos:
        assert info["TimeLimit.truncated"] is False and info["crashed"] is True
        assert "terminal_observation" in info
        assert np.linalg.norm(info["terminal_observation"][:3]) > 1e-3


def test_seed_semantics():
    venv = QuadVecEnv(num_envs=3)
    assert venv.seed(7) == [7, 8, 9]
    obs = venv.reset()
    for i in range(3):
        np.testing.assert_array_equal(obs[i], QuadEnv().reset(seed=7 + i)[0])
    # seeds are used once: the next reset continues the streams
    again = venv.reset()
    assert not np.array_equal(again, obs)
    other = QuadVecEnv(num_envs=3)
    other.seed(7)
    other.reset()
    np.testing.assert_array_equal(other.reset(), again)
    seeds = venv.seed()
    assert len(seeds) == 3 and all(isinstance(s, int) for s in seeds)
    assert seeds[1] == seeds[0] + 1


def test_set_options_only_empty():
    venv = QuadVecEnv(num_envs=2)
    venv.set_options({})
    venv.reset()
    venv.set_options({"x": 1})
    with pytest.raises(ValueError, match="options"):
        venv.reset()


def test_bad_actions_raise_in_step_async():
    venv = QuadVecEnv(num_envs=2)
    venv.reset()
    with pytest.raises(ValueError, match=r"actions: expected shape \(num_envs, 4\) = \(2, 4\)"):
        venv.step(np.zeros((3, 4), np.float32))
    with pytest.raises(ValueError, match="actions"):
        venv.step(np.full((2, 4), np.nan, np.float32))
    with pytest.raises(TypeError, match="actions"):
        venv.step(None)
    obs, *_ = venv.step(np.zeros((2, 4)))
    assert obs.shape == (2, 22)


def test_attr_and_method_access():
    venv = QuadVecEnv(num_envs=3, domain_randomization=0.1)
    venv.reset()
    assert venv.get_attr("render_mode") == [None, None, None]
    params = venv.get_attr("params", indices=[0, 2])
    assert len(params) == 2 and params[0]["mass"] != params[1]["mass"]
    assert venv.has_attr("core") and not venv.has_attr("nope")
    venv.set_attr("tag", 5)
    assert venv.get_attr("tag", indices=1) == [5]
    with pytest.raises(ValueError, match="indices"):
        venv.set_attr("tag", 6, indices=[0])
    assert venv.env_is_wrapped(Monitor) == [False, False, False]
    assert venv.env_method("render", indices=[0]) == [None]


def test_vec_monitor_records_episodes():
    venv = VecMonitor(QuadVecEnv(num_envs=2, max_episode_steps=3))
    venv.reset()
    total = np.zeros(2)
    for a in actions(2, 3, scale=0.1):
        _obs, rew, done, infos = venv.step(a)
        total += rew
    assert done.all()
    for i, info in enumerate(infos):
        assert info["episode"]["l"] == 3
        np.testing.assert_allclose(info["episode"]["r"], total[i], rtol=1e-5)


def test_vec_normalize_normalizes_terminal_observation():
    venv = VecNormalize(QuadVecEnv(num_envs=4, max_episode_steps=5), clip_obs=5.0)
    venv.reset()
    for a in actions(4, 5, scale=0.1):
        obs, rew, done, infos = venv.step(a)
    assert done.all()
    raw = venv.get_original_obs()
    assert np.abs(obs).max() <= 5.0 and np.isfinite(rew).all()
    for info in infos:
        term = info["terminal_observation"]
        assert term.shape == (22,) and np.abs(term).max() <= 5.0
    assert not np.allclose(raw, obs)


@pytest.fixture
def one_torch_thread():
    """Tiny networks train several times faster on one thread than on two."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def test_ppo_smoke_run(one_torch_thread):
    """A few thousand PPO steps with short episodes, so truncation bootstrapping runs."""
    venv = VecNormalize(VecMonitor(QuadVecEnv(num_envs=8, max_episode_steps=50)))
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=128,
        batch_size=256,
        n_epochs=2,
        seed=0,
        device="cpu",
        policy_kwargs={"net_arch": [32, 32]},
    )
    model.learn(total_timesteps=3072)
    assert model.num_timesteps >= 3072
    assert len(model.ep_info_buffer) > 0
    assert all(np.isfinite(e["r"]) for e in model.ep_info_buffer)
    obs = venv.reset()
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (8, 4)


def test_module_doctest():
    import doctest

    import quad_gym.sb3

    result = doctest.testmod(quad_gym.sb3)
    assert result.attempted > 0 and result.failed == 0
