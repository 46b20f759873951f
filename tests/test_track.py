"""Task ``track``: spaces, the reference against its documented closed form, determinism,
config errors and success semantics, through every entry point."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env

from quad_gym import _native
from quad_gym.baselines.geometric import GeometricController
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.vector_env import QuadVectorEnv

register_envs()

TRAJECTORIES = ["lemniscate", "circle", "takeoff_forward"]


def reference(trajectory, t, centre=(0.0, 0.0, 2.0), size=1.0, period=8.0):
    """Position, velocity and acceleration of the reference at times ``t`` (any shape), as
    docs/environment.md ("Task track") states them: arrays of shape ``t.shape + (3,)``."""
    t = np.asarray(t, dtype=np.float64)
    c, a = np.asarray(centre, dtype=np.float64), size
    w = 2 * np.pi / period
    th = w * t
    zero = np.zeros_like(t)
    if trajectory == "lemniscate":
        p = np.stack([a * np.sin(th), a / 2 * np.sin(2 * th), zero], -1) + c
        v = np.stack([a * w * np.cos(th), a * w * np.cos(2 * th), zero], -1)
        acc = np.stack([-a * w**2 * np.sin(th), -2 * a * w**2 * np.sin(2 * th), zero], -1)
    elif trajectory == "circle":
        p = np.stack([a * np.cos(th), a * np.sin(th), zero], -1) + c
        v = np.stack([-a * w * np.sin(th), a * w * np.cos(th), zero], -1)
        acc = -(w**2) * (p - c)
    else:
        points = a * np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [2.0, 0.0, 1.0]])
        legs = [period / 3, 2 * period / 3]
        first = (t < legs[0])[..., None]
        start = np.where(first, 0.0, legs[0])
        dur = np.where(first, legs[0], legs[1])
        u = np.clip((t[..., None] - start) / dur, 0.0, 1.0)
        p0 = np.where(first, points[0], points[1])
        span = np.where(first, points[1] - points[0], points[2] - points[1])
        p = p0 + span * (10 * u**3 - 15 * u**4 + 6 * u**5)
        v = span * (30 * u**2 * (1 - u) ** 2) / dur
        acc = span * (60 * u * (1 - u) * (1 - 2 * u)) / dur**2
    return p, v, acc


@pytest.mark.parametrize("trajectory", TRAJECTORIES)
def test_make_gives_the_documented_spaces_and_passes_check_env(trajectory):
    env = gym.make("Quad-v0", task="track", trajectory=trajectory)
    space = env.observation_space
    assert space.shape == (43,) and space.dtype == np.float32
    assert np.all(space.high[22:] == np.finfo(np.float32).max)
    assert np.all(space.low[22:] == -np.finfo(np.float32).max)
    obs, info = env.reset(seed=3)
    assert obs.dtype == np.float32 and space.contains(obs)
    assert info["success"] is False and info["waypoint_index"] == 0
    for _ in range(20):
        obs, reward, *_, info = env.step(env.action_space.sample())
        assert space.contains(obs) and isinstance(reward, float)
    gym_check_env(env.unwrapped)
    env.close()


def test_observation_length_follows_lookahead():
    for times, dim in [([], 25), ([0.3], 31), ([0.0, 0.1, 0.2, 0.4, 0.8], 55)]:
        env = QuadEnv(task="track", lookahead=times)
        assert env.observation_space.shape == (dim,)
        assert env.reset(seed=0)[0].shape == (dim,)
        assert env.core.config["lookahead"] == times


@pytest.mark.parametrize("trajectory", TRAJECTORIES)
def test_observed_reference_matches_the_closed_form_at_every_step(trajectory):
    centre, size, period, hz = (0.5, -1.0, 2.5), 0.7, 5.0, 50.0
    lookahead = [0.0, 0.13, 1.1]
    envs = QuadVectorEnv(
        3,
        task="track",
        trajectory=trajectory,
        target=centre,
        trajectory_size=size,
        trajectory_period=period,
        control_hz=hz,
        substeps=4,
        lookahead=lookahead,
        init_pos_range=0.05,
        init_vel_range=0.05,
    )
    assert envs.single_observation_space.shape == (25 + 6 * len(lookahead),)
    obs, info = envs.reset(seed=11)
    rng = np.random.default_rng(0)
    resets = 0
    for k in range(400):
        if k:
            step = envs.step(rng.uniform(-0.1, 0.1, (3, 4)).astype(np.float32))
            obs, info = step[0], step[4]
            resets += int(info["reset"].sum())
        state = envs.core.get_state()
        # Each instance's own episode time: autoresets start it again at 0.
        t = info["episode_step"] / hz
        p_now, v_now, _ = reference(trajectory, t, centre, size, period)
        np.testing.assert_allclose(obs[:, 0:3], state["position"] - p_now, atol=2e-6)
        np.testing.assert_allclose(obs[:, 3:6], state["velocity"], rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(obs[:, 22:25], v_now, atol=2e-6)
        np.testing.assert_allclose(envs.core.targets(), p_now, atol=1e-12)
        for i, tau in enumerate(lookahead):
            p, v, _ = reference(trajectory, t + tau, centre, size, period)
            col = 25 + 6 * i
            np.testing.assert_allclose(obs[:, col : col + 3], p - state["position"], atol=2e-6)
            np.testing.assert_allclose(obs[:, col + 3 : col + 6], v, atol=2e-6)
    assert resets > 0, "the run should cover autoresets too"
    envs.close()


@pytest.mark.parametrize("trajectory", TRAJECTORIES)
def test_an_episode_starts_on_the_reference(trajectory):
    env = QuadEnv(task="track", trajectory=trajectory, trajectory_size=1.5)
    env.reset(seed=0)
    state = env.core.get_state()
    p0, v0, _ = reference(trajectory, 0.0, size=1.5)
    np.testing.assert_allclose(state["position"][0], p0, atol=1e-12)
    np.testing.assert_allclose(state["velocity"][0], v0, atol=1e-12)
    np.testing.assert_allclose(state["rotation"][0], np.eye(3))


def test_same_seed_gives_bitwise_the_same_rollout_at_any_thread_count():
    kwargs = dict(
        task="track",
        trajectory="lemniscate",
        init_pos_range=0.2,
        init_vel_range=0.2,
        init_tilt_deg=10.0,
        wind_speed=1.0,
        max_episode_steps=60,
    )
    runs = []
    for threads in (1, 2):
        envs = QuadVectorEnv(600, num_threads=threads, **kwargs)
        rng = np.random.default_rng(5)
        obs, _ = envs.reset(seed=7)
        out = [obs.copy()]
        for _ in range(130):
            step = envs.step(rng.uniform(-1, 1, (600, 4)).astype(np.float32))
            out += [step[0].copy(), step[1].copy(), step[4]["success"].copy()]
        runs.append(out)
        envs.close()
    for a, b in zip(*runs, strict=True):
        assert a.tobytes() == b.tobytes()
    # One instance alone, seeded as the batch seeds it, flies the same episode.
    single = QuadVectorEnv(1, **kwargs)
    rng = np.random.default_rng(5)
    obs, _ = single.reset(seed=7 + 599)
    assert obs[0].tobytes() == runs[0][0][599].tobytes()
    actions = rng.uniform(-1, 1, (130, 600, 4)).astype(np.float32)
    for k in range(130):
        obs = single.step(actions[k, 599:600])[0]
        assert obs[0].tobytes() == runs[0][1 + 3 * k][599].tobytes()


@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        ("trajectory", "figure8", "trajectory"),
        ("trajectory_period", 0.0, "trajectory_period"),
        ("trajectory_period", float("inf"), "trajectory_period"),
        ("trajectory_size", -1.0, "trajectory_size"),
        ("lookahead", [0.1, -0.1], "lookahead"),
        ("lookahead", [0.1, float("nan")], "lookahead"),
        ("lookahead", [[0.1, 0.2]], "lookahead"),
        ("lookahead", [0.1] * 17, "lookahead"),
        ("track_success_rms", 0.0, "track_success_rms"),
    ],
)
def test_bad_values_raise_value_error_naming_the_key(key, value, match):
    with pytest.raises(ValueError, match=f"^{match}: expected"):
        QuadEnv(task="track", **{key: value})
    with pytest.raises(ValueError, match=f"^{match}: expected"):
        _native.VecCore(2, {"task": "track", key: value}, "disabled", 1)


def test_wrong_types_and_unknown_keys_are_still_rejected():
    with pytest.raises(TypeError, match="trajectory"):
        QuadEnv(task="track", trajectory=3)
    with pytest.raises(TypeError, match="lookahead"):
        QuadEnv(task="track", lookahead="0.1")
    with pytest.raises(TypeError, match="did you mean 'trajectory_period'"):
        QuadEnv(task="track", trajectory_perod=4.0)
    with pytest.raises(ValueError, match='unknown key "trajectory_speed"'):
        _native.VecCore(1, {"task": "track", "trajectory_speed": 1.0}, "disabled", 1)


def test_normalized_config_round_trips():
    core = _native.VecCore(
        2, {"task": "track", "trajectory": "circle", "lookahead": [0.2]}, "disabled", 1
    )
    cfg = core.config
    assert cfg["trajectory"] == "circle" and cfg["lookahead"] == [0.2]
    assert cfg["trajectory_period"] == 8.0 and cfg["track_success_rms"] == 0.1
    assert cfg["max_episode_steps"] == 1500 and core.obs_dim == 31
    assert _native.VecCore(2, cfg, "disabled", 1).config == cfg


def _fly(env, act, steps):
    """Flies ``steps`` steps of ``env`` (reset with seed 0) with ``act(env, k)``; returns the
    observations of steps 1.., and the last info."""
    obs = [env.reset(seed=0)[0]]
    for k in range(steps):
        o, _, terminated, truncated, info = env.step(act(env, k))
        obs.append(o)
        assert not terminated
    assert truncated
    return np.array(obs[1:]), info


def test_holding_still_on_a_circle_fails():
    env = QuadEnv(task="track", trajectory="circle", max_episode_steps=400)
    obs, info = _fly(env, lambda env, k: env.core.hover_action(), 400)
    rms = np.sqrt(np.mean(np.sum(obs[:, 0:3].astype(np.float64) ** 2, axis=1)))
    assert rms > 0.5 and info["success"] is False and info["crashed"] is False


@pytest.mark.parametrize(
    ("trajectory", "period"), [("circle", 8.0), ("lemniscate", 10.0), ("takeoff_forward", 6.0)]
)
def test_the_geometric_controller_given_the_reference_succeeds(trajectory, period):
    hz = 100.0
    env = QuadEnv(
        task="track",
        trajectory=trajectory,
        trajectory_period=period,
        action_mode="rad_s",
        max_episode_steps=1000,
    )
    ctrl = GeometricController("generic")

    def act(env, k):
        s = env.core.get_state()
        # The action is computed from step k's state, at episode time k / control_hz.
        p, v, acc = reference(trajectory, k / hz, period=period)
        return ctrl(
            s["position"][0], s["velocity"][0], s["rotation"][0], s["body_rates"][0], p, v, acc
        ).astype(np.float32)

    obs, info = _fly(env, act, 1000)
    rms = np.sqrt(np.mean(np.sum(obs[:, 0:3].astype(np.float64) ** 2, axis=1)))
    threshold = env.core.config["track_success_rms"]
    assert rms < threshold, rms
    assert info["success"] is True
    # The same flight judged against a threshold below its RMS error fails.
    strict = QuadEnv(
        task="track",
        trajectory=trajectory,
        trajectory_period=period,
        action_mode="rad_s",
        max_episode_steps=1000,
        track_success_rms=0.5 * rms,
    )
    assert _fly(strict, act, 1000)[1]["success"] is False


def test_info_success_is_the_rms_error_so_far():
    env = QuadEnv(task="track", trajectory="lemniscate", max_episode_steps=300)
    rng = np.random.default_rng(1)
    env.reset(seed=2)
    errors = []
    threshold = env.core.config["track_success_rms"]
    for _ in range(300):
        obs, _, terminated, _, info = env.step(rng.uniform(-0.02, 0.02, 4).astype(np.float32))
        assert not terminated
        errors.append(np.sum(obs[0:3].astype(np.float64) ** 2))
        rms = np.sqrt(np.mean(errors))
        if abs(rms - threshold) > 1e-4:
            assert info["success"] is bool(rms <= threshold)
        assert info["distance"] == pytest.approx(np.sqrt(errors[-1]), rel=1e-5)
    assert any(np.sqrt(np.cumsum(errors) / np.arange(1, 301)) <= threshold)
    assert np.sqrt(np.mean(errors)) > threshold and info["success"] is False


def test_sb3_vec_env_runs_track():
    from quad_gym.sb3 import QuadVecEnv

    venv = QuadVecEnv(num_envs=4, task="track", trajectory="circle", max_episode_steps=5)
    obs = venv.reset()
    assert obs.shape == (4, 43) and obs.dtype == np.float32
    for _ in range(5):
        obs, _, done, infos = venv.step(np.zeros((4, 4), dtype=np.float32))
    assert done.all() and all("terminal_observation" in i for i in infos)
    assert all(isinstance(i["is_success"], bool) for i in infos)
    venv.close()


@pytest.mark.parametrize("trajectory", ["lemniscate", "circle"])
def test_the_controllers_reference_is_the_closed_form(trajectory):
    """`train.controllers.track_reference` reads the reference's velocity and, from the
    lookahead velocities, its acceleration (a second-order difference: an error of the
    order of the jerk's derivative times h1 h2)."""
    from train.controllers import track_reference

    core = _native.VecCore(2, {"task": "track", "trajectory": trajectory}, "disabled", 1)
    obs = core.reset(seed=0)
    hold = np.tile(core.hover_action(), (2, 1)).astype(np.float32)
    for k in range(60):
        vel, acc = track_reference(obs, core)
        _, v, a = reference(trajectory, k / 100.0)
        np.testing.assert_allclose(vel, np.tile(v, (2, 1)), atol=1e-5)
        # The lemniscate's y-acceleration changes fastest: 2 a w^2 (2 w)^2 h1 h2 / 3.
        np.testing.assert_allclose(acc, np.tile(a, (2, 1)), atol=0.01)
        obs = core.step(hold)[0]


def test_the_tracking_table_ranks_the_geometric_controller_and_the_policy(tmp_path):
    """`python -m train tracking`: the geometric controller and models/track_ctbr on the
    figure-8. Measured (seed 50000): geometric 0.8 / 1.6 cm RMS at a 10 / 8 s lap, the
    policy (trained at 8 s only) 2.8 / 3.4 cm; no crash. Bounds leave room for rounding."""
    from pathlib import Path

    from train import tracking

    policy = Path(__file__).resolve().parents[1] / "models" / "track_ctbr"
    if not (policy / "policy.pt").is_file():
        pytest.skip("no shipped tracking policy")
    scenarios = {k: v for k, v in tracking.TRACK_SCENARIOS.items() if "wind" not in k}
    scenarios = {k: scenarios[k] for k in ("figure-8, 10 s lap", "figure-8, 8 s lap")}
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tracking, "TRACK_SCENARIOS", scenarios)
        results = tracking.tracking(policy, tmp_path, episodes=2, verbose=False)
    fast, slow = results["figure-8, 8 s lap"], results["figure-8, 10 s lap"]
    assert slow["geometric"]["rms_m"] < 0.012 and fast["geometric"]["rms_m"] < 0.02
    assert slow["ppo"]["rms_m"] < 0.035 and fast["ppo"]["rms_m"] < 0.042
    assert all(m["crash_rate"] == 0.0 for r in results.values() for m in r.values())
    assert "| figure-8, 8 s lap | ppo |" in (tmp_path / "tracking.md").read_text()
