"""``QuadEnv`` (single gymnasium.Env over the native core): API checks, spaces, actions,
seeding, arguments and registration."""

from __future__ import annotations

import doctest
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import quad_gym.env
from quad_gym import QuadGymInputError, QuadGymTypeError
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs

register_envs()

INFO_KEYS = ["crashed", "distance", "episode_step", "success", "waypoint_index"]


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        out.append(env.step(a)[0])
    return np.array(out)


@pytest.mark.parametrize("task", ["hover", "waypoint", "square", "takeoff-forward"])
def test_gymnasium_check_env_passes_without_warnings(task):
    env = gym.make("Quad-v0", task=task)
    gym_check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("task", ["hover", "waypoint"])
def test_sb3_check_env_passes_without_warnings(task):
    env = QuadEnv(task=task)
    sb3_check_env(env, warn=True)


def test_make_builds_quad_env_without_time_limit():
    env = gym.make("Quad-v0")
    assert isinstance(env.unwrapped, QuadEnv)
    assert env.spec.max_episode_steps is None
    wrapper = env
    while isinstance(wrapper, gym.Wrapper):
        assert not isinstance(wrapper, gym.wrappers.TimeLimit)
        wrapper = wrapper.env
    assert env.unwrapped.core.num_envs == 1
    assert env.unwrapped.core.autoreset == "disabled"


def test_core_truncates_at_max_episode_steps():
    env = QuadEnv(max_episode_steps=3, init_pos_range=0.0, init_tilt_deg=0.0)
    env.reset(seed=0)
    hover = env.core.hover_action()
    flags = [env.step(hover)[2:4] for _ in range(3)]
    assert flags == [(False, False), (False, False), (False, True)]


def test_make_max_episode_steps_adds_gymnasium_time_limit():
    """gymnasium.make consumes max_episode_steps itself (documented in QuadEnv)."""
    env = gym.make("Quad-v0", max_episode_steps=2, init_tilt_deg=0.0)
    assert env.spec.max_episode_steps == 2
    env.reset(seed=0)
    hover = env.unwrapped.core.hover_action()
    assert env.step(hover)[3] is False
    assert env.step(hover)[3] is True


def test_render_modes_declared():
    assert QuadEnv.metadata["render_modes"] == ["human", "rgb_array"]
    assert QuadEnv().metadata["render_fps"] == 100.0


@pytest.mark.parametrize("task, dim", [("hover", 22), ("waypoint", 25)])
def test_spaces_and_step_types(task, dim):
    env = QuadEnv(task=task)
    assert env.action_space == gym.spaces.Box(-1.0, 1.0, (4,), np.float32)
    space = env.observation_space
    assert space.shape == (dim,) and space.dtype == np.float32
    assert np.all(space.low[6:15] == -1.0) and np.all(space.high[6:15] == 1.0)
    assert np.all(space.low[18:22] == -1.0) and np.all(space.high[18:22] == 1.0)
    unbounded = np.r_[0:6, 15:18, 22:dim]
    assert np.all(space.high[unbounded] == np.finfo(np.float32).max)
    obs, info = env.reset(seed=1)
    assert obs.shape == (dim,) and obs.dtype == np.float32 and obs in space
    assert sorted(info) == INFO_KEYS
    env.action_space.seed(1)
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs in space
        assert type(reward) is float and type(terminated) is bool and type(truncated) is bool
        assert sorted(info) == INFO_KEYS
        assert [type(info[k]) for k in INFO_KEYS] == [bool, float, int, bool, int]


def test_observation_matches_state():
    env = QuadEnv()
    obs, _ = env.reset(seed=2)
    obs, *_ = env.step(np.array([0.1, -0.2, 0.3, -0.4], dtype=np.float32))
    st = env.core.get_state()
    np.testing.assert_allclose(obs[0:3], st["position"][0] - env.core.targets()[0], atol=1e-6)
    np.testing.assert_allclose(obs[3:6], st["velocity"][0], atol=1e-6)
    np.testing.assert_allclose(obs[6:15], st["rotation"][0].reshape(9), atol=1e-6)
    np.testing.assert_allclose(obs[15:18], st["body_rates"][0], atol=1e-5)
    np.testing.assert_allclose(obs[18:22], [0.1, -0.2, 0.3, -0.4], atol=1e-7)


def test_info_has_no_wall_clock_and_is_reproducible():
    def infos(seed):
        env = QuadEnv()
        env.reset(seed=seed)
        return [env.step(np.full(4, 0.1))[4] for _ in range(10)]

    assert infos(5) == infos(5)


def test_rad_s_action_mode():
    env = QuadEnv(
        action_mode="rad_s",
        init_pos_range=0.0,
        init_vel_range=0.0,
        init_tilt_deg=0.0,
        init_rate_range=0.0,
    )
    w_max = env.core.params_of(0)["max_motor_speed"]
    assert env.action_space == gym.spaces.Box(-w_max, w_max, (4,), np.float32)
    env.reset(seed=0)
    hover = env.core.hover_action()
    assert hover.shape == (4,) and hover.dtype == np.float32
    np.testing.assert_array_equal(np.sign(hover), [1, -1, 1, -1])
    for _ in range(50):
        obs, *_ = env.step(hover)
    assert np.linalg.norm(obs[0:3]) < 1e-3
    obs, *_ = env.step(np.full(4, 10 * w_max))  # clipped to +w_max
    np.testing.assert_allclose(obs[18:22], 1.0)


# -- actions ----------------------------------------------------------------------------


ACTION = np.array([0.3, -0.5, 0.9, -0.1], dtype=np.float32)


def _alternatives():
    wide = np.zeros((4, 3), dtype=np.float64)
    wide[:, 1] = ACTION
    ro = ACTION.copy()
    ro.flags.writeable = False
    yield "float64", ACTION.astype(np.float64)
    yield "strided", wide[:, 1]
    yield "read-only", ro
    yield "list", ACTION.tolist()
    yield "reversed view", ACTION[::-1].copy()[::-1]


@pytest.mark.parametrize("name, action", list(_alternatives()))
def test_action_forms_give_same_result(name, action):
    ref = rollout(QuadEnv(), 3, [ACTION] * 3)
    before = np.array(action, copy=True)
    got = rollout(QuadEnv(), 3, [action] * 3)
    np.testing.assert_array_equal(got, ref)
    np.testing.assert_array_equal(np.asarray(action), before)


def test_integer_actions_accepted():
    ref = rollout(QuadEnv(), 3, [np.array([1, 0, -1, 0], dtype=np.float32)] * 2)
    got = rollout(QuadEnv(), 3, [np.array([1, 0, -1, 0])] * 2)
    np.testing.assert_array_equal(got, ref)


def test_out_of_range_actions_are_clipped_and_caller_array_kept():
    big = np.array([5.0, -7.0, 1e30, -1e300])
    kept = big.copy()
    ref = rollout(QuadEnv(), 4, [np.array([1, -1, 1, -1], dtype=np.float32)] * 3)
    got = rollout(QuadEnv(), 4, [big] * 3)
    np.testing.assert_array_equal(got, ref)
    np.testing.assert_array_equal(big, kept)


BAD_ACTIONS = [
    (np.zeros(3, np.float32), ValueError, r"actions: expected shape \(4,\), got \(3,\)"),
    (np.zeros((1, 4), np.float32), ValueError, r"actions: expected shape \(4,\)"),
    (np.zeros((2, 4)), ValueError, r"actions: expected shape"),
    (np.array([0, np.nan, 0, 0], np.float32), ValueError, "actions"),
    (np.array([0, np.inf, 0, 0], np.float32), ValueError, "actions"),
    (np.array([0, -np.inf, 0, 0]), ValueError, "actions: expected finite values, got -inf at"),
    (
        np.array([0, 0, np.nan, 0]),
        ValueError,
        "actions: expected finite values, got NaN at index 2",
    ),
    ("abcd", TypeError, "actions"),
    (None, TypeError, "actions"),
    (np.array([0.0, 0.0, 0.0, None], dtype=object), TypeError, "actions"),
    (np.zeros(4, dtype=object), TypeError, "actions"),
    ([[0, 0], [0]], TypeError, "actions"),
    (np.zeros(4, dtype=bool), TypeError, "actions"),
    (np.zeros(4, dtype=complex), TypeError, "actions"),
    ({"a": 1}, TypeError, "actions"),
]


@pytest.mark.parametrize("bad, error, match", BAD_ACTIONS)
def test_bad_actions_raise_and_step_nothing(bad, error, match):
    env = QuadEnv()
    env.reset(seed=6)
    env.step(ACTION)
    before = env.core.get_state()
    info_before = env.core.info()
    with pytest.raises(error, match=match):
        env.step(bad)
    after = env.core.get_state()
    for key in before:
        np.testing.assert_array_equal(after[key], before[key])
    assert env.core.info()["episode_step"][0] == info_before["episode_step"][0]
    # the env still works and continues from where it was
    ref = QuadEnv()
    ref.reset(seed=6)
    ref.step(ACTION)
    np.testing.assert_array_equal(env.step(ACTION)[0], ref.step(ACTION)[0])


def test_error_classes():
    env = QuadEnv()
    env.reset(seed=0)
    with pytest.raises(QuadGymInputError):
        env.step(np.zeros(5))
    with pytest.raises(QuadGymTypeError):
        env.step("x")


# -- seeding ----------------------------------------------------------------------------


def test_same_seed_same_rollout_different_seed_differs():
    actions = np.random.default_rng(0).uniform(-1, 1, (30, 4)).astype(np.float32)
    a = rollout(QuadEnv(), 10, actions)
    b = rollout(QuadEnv(), 10, actions)
    c = rollout(QuadEnv(), 11, actions)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a[0], c[0])


def test_unseeded_reset_continues_the_stream():
    def starts(env):
        first = env.reset(seed=7)[0]
        return first, env.reset()[0], env.reset()[0]

    s1, s2 = starts(QuadEnv()), starts(QuadEnv())
    for x, y in zip(s1, s2, strict=True):
        np.testing.assert_array_equal(x, y)
    assert not np.array_equal(s1[0], s1[1])


def test_unseeded_envs_differ():
    assert not np.array_equal(QuadEnv().reset()[0], QuadEnv().reset()[0])


def test_np_random_follows_seed():
    env = QuadEnv()
    env.reset(seed=3)
    assert env.np_random_seed == 3


def test_thread_count_does_not_change_results():
    actions = np.random.default_rng(1).uniform(-1, 1, (20, 4))
    a = rollout(QuadEnv(num_threads=1), 2, actions)
    b = rollout(QuadEnv(num_threads=2), 2, actions)
    np.testing.assert_array_equal(a, b)


# -- arguments --------------------------------------------------------------------------


def test_unknown_kwarg_is_named():
    with pytest.raises(
        TypeError,
        match=r"QuadEnv: unexpected keyword argument 'wind_sped' "
        r"\(did you mean 'wind_speed'\?\)",
    ):
        QuadEnv(wind_sped=1.0)
    with pytest.raises(TypeError, match="'bogus'"):
        gym.make("Quad-v0", bogus=1)


def test_bad_values_raise_value_error():
    with pytest.raises(ValueError, match="render_mode"):
        QuadEnv(render_mode="ansi")
    with pytest.raises(ValueError, match="task"):
        QuadEnv(task="loop")
    with pytest.raises(ValueError, match="num_threads"):
        QuadEnv(num_threads=0)


def test_reset_rejects_unknown_options():
    env = QuadEnv()
    env.reset(options={})
    env.reset(options=None)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 1})
    with pytest.raises(TypeError, match="state: expected a dict"):
        env.reset(options={"state": 1})


def test_config_reaches_the_core():
    env = QuadEnv(task="hover", target=(1.0, -1.0, 3.0), control_hz=50.0, max_episode_steps=7)
    cfg = env.core.config
    assert tuple(cfg["target"]) == (1.0, -1.0, 3.0)
    assert cfg["control_hz"] == 50.0 and cfg["max_episode_steps"] == 7
    assert env.metadata["render_fps"] == 50.0
    env.reset(seed=0)
    np.testing.assert_array_equal(env.core.targets()[0], [1.0, -1.0, 3.0])


def test_docstring_example():
    result = doctest.testmod(quad_gym.env, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


# -- registration -----------------------------------------------------------------------


def test_register_envs_is_idempotent():
    register_envs()
    register_envs()
    spec = gym.spec("Quad-v0")
    assert spec.entry_point == "quad_gym.env:QuadEnv"
    assert spec.vector_entry_point == "quad_gym.vector_env:QuadVectorEnv"
    assert spec.max_episode_steps is None


def test_make_with_module_prefix_in_fresh_interpreter():
    code = (
        "import warnings; warnings.simplefilter('error');"
        "import gymnasium as gym;"
        "env = gym.make('quad_gym:Quad-v0');"
        "obs, _ = env.reset(seed=0);"
        "print(type(env.unwrapped).__name__, obs.shape)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["QuadEnv", "(22,)"]


def test_import_quad_gym_registers():
    code = "import gymnasium as gym, quad_gym; print('Quad-v0' in gym.registry)"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "True"
