"""Task ``takeoff_landing``: spaces, the floor, determinism, config errors, the geometric
controller's landings against a controller that never lands and one that slams down, and
the shipped landing policy at its measured level."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env

from quad_gym import _native
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.vector_env import QuadVectorEnv
from train.landing import SCENARIOS, LandingController, fly

register_envs()


def test_spaces_dtypes_and_check_env():
    env = gym.make("Quad-v0", task="takeoff_landing")
    obs, _ = env.reset(seed=0)
    assert obs.shape == (30,) and obs.dtype == np.float32
    assert env.observation_space.shape == (30,) and env.observation_space.contains(obs)
    # On the ground at rest: no error, no height, the whole profile (3 + 3 + 4 s) ahead.
    np.testing.assert_array_equal(obs[:6], 0.0)
    assert obs[28] == 0.0 and obs[29] == pytest.approx(10.0)
    assert env.unwrapped.core.get_state()["motor_speeds"].tolist() == [[0.0] * 4]
    assert env.unwrapped.core.config["max_episode_steps"] == 1200
    gym_check_env(env.unwrapped, skip_render_check=True)
    env.close()
    envs = gym.make_vec("Quad-v0", num_envs=3, task="takeoff_landing")
    obs, _ = envs.reset(seed=1)
    assert obs.shape == (3, 30)
    envs.close()
    from quad_gym.sb3 import QuadVecEnv

    venv = QuadVecEnv(num_envs=2, task="takeoff_landing", max_episode_steps=3)
    assert venv.reset().shape == (2, 30)
    for _ in range(3):
        _, _, done, infos = venv.step(np.zeros((2, 4), dtype=np.float32))
    assert done.all() and all("terminal_observation" in i for i in infos)
    venv.close()


def test_motors_off_rest_on_the_floor_without_ending_the_episode():
    env = QuadEnv(task="takeoff_landing", action_mode="rad_s", max_episode_steps=300)
    env.reset(seed=0, options={"state": {"position": [0.1, 0.0, 0.2]}})
    heights = []
    for _ in range(300):
        obs, _, terminated, truncated, _ = env.step(np.zeros(4, dtype=np.float32))
        heights.append(env.core.get_state()["position"][0, 2])
        assert not terminated
    assert truncated and min(heights) == 0.0 and heights[-1] == 0.0
    assert obs[28] == 0.0 and np.all(obs[3:6] == 0.0)
    # Free fall from 0.2 m: sqrt(2 g h), within one step's fall.
    v = np.sqrt(2 * 9.81 * 0.2)
    assert v - 1e-3 <= env.core.touchdown_speed()[0] <= v + 0.1
    env.close()


def test_same_seed_same_trajectory_for_any_thread_count_and_batch_size():
    def rollout(n, threads):
        envs = QuadVectorEnv(
            n, task="takeoff_landing", num_threads=threads, init_pos_range=0.2, wind_speed=1.0
        )
        obs, _ = envs.reset(seed=5)
        rng = np.random.default_rng(0)
        out = [obs[:2].copy()]
        for k in range(200):
            a = np.zeros((n, 4), dtype=np.float32)
            # Up, then down onto the floor: touchdowns are part of the trajectory.
            a[:2] = rng.uniform(-0.3, 0.6, (2, 4)) if k < 60 else rng.uniform(-0.6, -0.2, (2, 4))
            out.append(envs.step(a)[0][:2].copy())
        td = envs.core.touchdown_speed()[:2]
        envs.close()
        return np.stack(out), td

    base, td = rollout(2, 1)
    assert np.all(td > 0)
    for n, threads in [(2, 2), (300, 2), (300, 1)]:
        other, td2 = rollout(n, threads)
        assert np.array_equal(base, other) and np.array_equal(td, td2)


@pytest.mark.parametrize(
    "key, value",
    [
        ("takeoff_height", 0.0),
        ("takeoff_height", float("nan")),
        ("climb_time", -1.0),
        ("hold_time", 0.0),
        ("land_time", float("inf")),
        ("landing_speed", 0.0),
        ("landing_crash_speed", -1.0),
        ("landing_radius", 0.0),
    ],
)
def test_bad_values_raise_value_error_naming_the_key(key, value):
    with pytest.raises(ValueError, match=f"^{key}: expected"):
        QuadEnv(task="takeoff_landing", **{key: value})
    with pytest.raises(ValueError, match=f"^{key}: expected"):
        _native.VecCore(2, {"task": "takeoff_landing", key: value}, "disabled", 1)


def test_unknown_keys_still_raise_and_the_config_round_trips():
    with pytest.raises(TypeError, match="did you mean 'landing_speed'"):
        QuadEnv(task="takeoff_landing", landing_sped=0.2)
    with pytest.raises(ValueError, match="reward"):
        QuadEnv(task="takeoff_landing", reward={"touchdwn": 1.0})
    core = _native.VecCore(1, {"task": "takeoff_landing", "takeoff_height": 1.5}, "disabled", 1)
    cfg = core.config
    assert cfg["takeoff_height"] == 1.5 and cfg["landing_speed"] == 0.3
    assert cfg["reward"]["touchdown"] == 10.0
    assert _native.VecCore(1, cfg, "disabled", 1).config == cfg


def test_the_reference_is_the_documented_profile():
    env = QuadEnv(task="takeoff_landing", climb_time=2.0, hold_time=1.0, land_time=2.0)
    env.reset(seed=0)

    def s(u):
        return 10 * u**3 - 15 * u**4 + 6 * u**5

    for k in range(1, 700):
        obs, *_ = env.step(np.zeros(4, dtype=np.float32))
        t = k / 100
        if t < 2:
            z = s(t / 2)
        elif t < 3:
            z = 1.0
        elif t < 5:
            z = 1 - s((t - 3) / 2)
        else:
            z = 0.0
        assert env.core.targets()[0, 2] == pytest.approx(z, abs=1e-12)
        assert obs[29] == pytest.approx(max(5 - t, 0), abs=1e-5)
    env.close()


def _fly(controller, episodes=8, **config):
    core = _native.VecCore(
        episodes,
        {"task": "takeoff_landing", "action_mode": "rad_s", "init_pos_range": 0.05, **config},
        "disabled",
        1,
    )
    obs = core.reset(seed=3)
    controller.reset(episodes)
    done = np.zeros(episodes, dtype=bool)
    success = np.zeros(episodes, dtype=bool)
    for _ in range(int(core.config["max_episode_steps"])):
        obs, _, term, trunc, info = core.step_with_info(controller.act(obs, core))
        end = (term | trunc) & ~done
        success[end] = info["success"][end]
        done |= end
    return success, core.touchdown_speed()


def test_the_geometric_controller_lands_softly():
    success, td = _fly(LandingController())
    assert success.all() and np.all(td < 0.3)
    r = fly("ground effect + wind 2 m/s", episodes=16)
    assert r.success >= 0.95 and r.touchdown_median < 0.3


class _Hoverer(LandingController):
    """Holds the hover point forever: never lands."""

    def act(self, obs, core):
        ref = np.array([[0.0, 0.0, 1.0]] * len(obs))
        s = core.get_state()
        w = self.ctrl(s["position"], s["velocity"], s["rotation"], s["body_rates"], ref)
        return np.ascontiguousarray(w, dtype=np.float32)


class _Slammer(LandingController):
    """Follows the reference, but cuts its motors 0.4 m above the floor on the way down."""

    def act(self, obs, core):
        w = super().act(obs, core)
        z = core.get_state()["position"][:, 2]
        descending = obs[:, 24] < 0
        self.cut = getattr(self, "cut", np.zeros(len(obs), dtype=bool)) | (descending & (z < 0.4))
        return np.where(self.cut[:, None], 0.0, w).astype(np.float32)


def test_never_landing_or_slamming_down_fails():
    success, td = _fly(_Hoverer())
    assert not success.any() and np.all(td == 0.0)
    success, td = _fly(_Slammer())
    assert not success.any() and np.all(td > 0.3)


class _Grounded:
    """A ctbr "policy" that never lifts off: no thrust, no rates."""

    action_mode = "ctbr"

    def predict(self, obs, state=None, deterministic=True):
        actions = np.zeros((len(obs), 4), dtype=np.float32)
        actions[:, 0] = -1.0
        return actions, state


def test_the_landing_criterion_scores_the_tasks_own_success():
    """`criterion: {task: takeoff_landing}` flies train.landing.check_criterion: a policy
    that stays on the floor never reaches the hover point, so it fails in every scenario."""
    from train.evaluate import check_criterion

    spec = {"task": "takeoff_landing", "episodes": 2, "scenarios": {"a": {}, "b": [{}, {}]}}
    result = check_criterion(_Grounded(), spec)
    assert result == {"success": {"a": 0.0, "b": 0.0}, "passed": False}


MODEL = Path(__file__).resolve().parents[1] / "models" / "landing_ctbr"


@pytest.mark.skipif(not (MODEL / "policy.pt").is_file(), reason="no shipped landing policy")
def test_the_shipped_landing_policy_keeps_its_measured_success(capsys, monkeypatch):
    """models/landing_ctbr (`train/configs/landing_ctbr.yaml`, seed 2), flying alone in ctbr
    mode at 25 Hz: measured on 200 episodes per scenario (seeds 0-199), 100% success
    without and with ground effect and 99.0% with ground effect, 2 m/s wind and 0.5 m/s
    gusts, no crash, touchdowns at most 0.10 m/s (docs/environment.md). Without wind
    every episode is the same flight, so a few stand for all; the gusty case flies 64."""
    from train import landing
    from train.evaluate import check_criterion
    from train.policy import load_policy

    policy = load_policy(MODEL)
    assert policy.action_mode == "ctbr"
    spec = {
        "task": "takeoff_landing",
        "episodes": 4,
        "seed": 0,
        "success_rate": 1.0,
        "scenarios": {"nominal": {}, "ground_effect": SCENARIOS["ground effect"]},
    }
    result = check_criterion(policy, spec)
    assert result["passed"], result
    r = fly("ground effect + wind 2 m/s + gusts 0.5 m/s", 64, 0, policy)
    assert r.success >= 0.95 and r.crashed == 0.0 and r.touchdown_max < 0.15, r
    monkeypatch.setattr(landing, "SCENARIOS", {"nominal": SCENARIOS["nominal"]})
    landing.main(["--episodes", "2", "--policy", str(MODEL)])
    rows = capsys.readouterr().out.splitlines()
    assert rows[2].startswith("| nominal | geometric | 100.0% | 0.0% |"), rows
    assert rows[3].startswith("| nominal | landing_ctbr | 100.0% | 0.0% |"), rows
