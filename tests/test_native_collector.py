"""The native rollout (``quad_gym._native.Collector``, train/rollout.py's NativeRollout)
against the numpy stepper it replaces in the fast trainer: the same env view step by step
for every interface option it computes, then whole rollouts pinned to those steps."""

from __future__ import annotations

import numpy as np
import pytest

from quad_gym._native import Collector
from train.fast import fast_config
from train.policy import find_normalize
from train.ppo import make_vec_env
from train.rollout import NativeRollout, Stepper, gae

torch = pytest.importorskip("torch")

pytestmark = pytest.mark.usefixtures("one_torch_thread")

#: Interface variants: every option the collector computes, on and off.
VARIANTS = {
    "hover_fast": ("hover_fast", {}),
    "waypoint_fast": ("waypoint_fast", {}),
    "speed_measured_radius_bonus": (
        "hover_fast",
        {
            "nominal_actions": "speed",
            "acceleration": "measured",
            "integral_radius": 0.5,
            "precision_bonus": 1.0,
            "precision_radius": 0.2,
        },
    ),
    "env_actions_no_transforms": (
        "hover_fast",
        {
            "nominal_actions": False,
            "acceleration": False,
            "heading_frame": False,
            "error_integral": 0.0,
        },
    ),
    "no_normalisation": ("waypoint", {"normalize": {"norm_obs": False, "norm_reward": False}}),
    "heading_hold_frame_target_bonus": (
        "hover_fast",
        {
            "heading_frame": True,
            "heading_hold": 0.3,
            "heading_target": 2.5,
            "precision_bonus": 1.0,
            "precision_radius": 0.2,
        },
    ),
    "heading_hold_waypoint": ("waypoint_fast", {"heading_hold": 1.0, "heading_target": -1.0}),
    # ctbr, the target clip (its starts reach 2 m) and the hover inputs.
    "waypoint_ctbr": ("waypoint_ctbr", {}),
}


def _pair(name: str, n: int, max_steps: int = 7):
    task, overrides = VARIANTS[name]
    config = fast_config(task, {**overrides, "env": {"max_episode_steps": max_steps}})
    return config, make_vec_env(config, n, 5), make_vec_env(config, n, 5)


def _learner(config, threads: int = 1):
    """An SB3 policy and its native learner, built on an env of their own (SB3 reseeds
    the env it is given)."""
    from stable_baselines3 import PPO

    from train.native import NativeLearner
    from train.policy import policy_kwargs

    kwargs = policy_kwargs(config.get("policy", {}))
    venv = make_vec_env(config, 2, 0)
    model = PPO("MlpPolicy", venv, n_steps=1, batch_size=2, policy_kwargs=kwargs, seed=1)
    return model.policy, NativeLearner(model.policy, num_threads=threads)


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_each_step_equals_the_numpy_stepper(name):
    """Same actions into the numpy stepper and the collector, on twin envs: equal episode
    ends, truncations and final observations, observations and rewards equal to float32
    rounding, over crashes and time limits; the normalisation statistics agree."""
    n, gamma = 16, 0.96
    config, ref_venv, venv = _pair(name, n)
    stepper = Stepper(ref_venv, config, gamma)
    rollout = NativeRollout(venv, config, None, 8, gamma, 0.95, 0)
    ref = find_normalize(ref_venv)

    def close(got, want):
        # Compared before normalisation: a near-constant column (R21 in the heading frame
        # is rounding noise) is scaled up by its own tiny variance.
        if ref is not None and ref.norm_obs:
            stats = rollout.collector.stats()
            got = got * np.sqrt(stats["obs_var"] + ref.epsilon) + stats["obs_mean"]
            want = want * np.sqrt(ref.obs_rms.var + ref.epsilon) + ref.obs_rms.mean
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5)

    expected = stepper.reset()
    rollout.reset()
    close(rollout.collector.obs, expected)
    rng = np.random.default_rng(0)
    ended = truncated = 0
    for _ in range(40):
        actions = rng.uniform(-1.5, 1.5, (n, 4)).astype(np.float32)
        want = stepper.step(actions)
        got = rollout.collector.step(rollout.core, actions)
        np.testing.assert_array_equal(got[2], want[2])
        np.testing.assert_array_equal(got[3], want[3])
        close(got[0], want[0])
        close(got[4], want[4])
        np.testing.assert_allclose(got[1], want[1], rtol=1e-5, atol=1e-5)
        ended += int(want[2].sum())
        truncated += len(want[3])
    assert truncated > 0
    if config["env"]["task"] == "hover":
        assert ended > truncated, "crashes too were exercised"
    stats = rollout.collector.stats()
    if ref is not None and ref.norm_obs:
        np.testing.assert_allclose(stats["obs_mean"], ref.obs_rms.mean, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(stats["obs_var"], ref.obs_rms.var, rtol=1e-5, atol=1e-9)
        np.testing.assert_allclose(stats["ret_var"][0], ref.ret_rms.var, rtol=1e-6)
        np.testing.assert_allclose(stats["returns"], ref.returns, rtol=1e-5, atol=1e-6)
    returns, lengths, success = rollout.collector.finished()
    done = sorted(zip(lengths.tolist(), success.tolist(), strict=True))
    assert done == sorted((length, ok) for _, length, ok in stepper.finished)
    np.testing.assert_allclose(
        sorted(returns), sorted(r for r, _, _ in stepper.finished), rtol=1e-6
    )


@pytest.mark.parametrize("name", ["hover_fast", "waypoint_fast"])
def test_a_rollout_equals_its_steps_replayed(name):
    """``collect`` on one env, then its recorded actions replayed by ``step`` on a twin:
    the buffers hold what those steps give, with truncated episodes bootstrapped from the
    critic on their final observations, starts where episodes began, the policy's
    log-probabilities and values of the actions taken, and SB3's advantages."""
    n, steps, gamma, lam = 16, 24, 0.96, 0.9
    config, twin_venv, venv = _pair(name, n)
    policy, learner = _learner(config)
    rollout = NativeRollout(venv, config, learner, steps, gamma, lam, 11)
    twin = NativeRollout(twin_venv, config, learner, steps, gamma, lam, 11)
    rollout.reset()
    twin.reset()
    first = twin.collector.obs
    rollout.collect()
    b = rollout.buffers
    np.testing.assert_array_equal(b["obs"][0], first)
    np.testing.assert_array_equal(b["starts"][0], 1.0)
    cut_seen = 0
    for t in range(steps):
        np.testing.assert_array_equal(b["obs"][t], twin.collector.obs)
        _, rewards, dones, cut, final = twin.collector.step(twin.core, b["actions"][t])
        if cut.size:
            rewards = rewards.copy()
            rewards[cut] += gamma * learner.values(torch.from_numpy(final)).numpy().ravel()
            cut_seen += cut.size
        np.testing.assert_array_equal(b["rewards"][t], rewards)
        if t + 1 < steps:
            np.testing.assert_array_equal(b["starts"][t + 1], dones.astype(np.float32))
    assert cut_seen > 0
    with torch.no_grad():
        flat_obs = torch.from_numpy(b["obs"].reshape(-1, b["obs"].shape[-1]))
        values, logp, _ = policy.evaluate_actions(
            flat_obs, torch.from_numpy(b["actions"].reshape(-1, 4))
        )
    np.testing.assert_allclose(b["logp"].ravel(), logp.numpy(), rtol=1e-4, atol=1e-4)
    np.testing.assert_allclose(b["values"].ravel(), values.numpy().ravel(), rtol=1e-4, atol=1e-5)
    last = learner.values(torch.from_numpy(rollout.collector.obs)).ravel()
    expected = gae(
        *(torch.from_numpy(b[k]) for k in ("rewards", "values", "starts")),
        torch.from_numpy(dones.astype(np.float32)),
        last,
        gamma,
        lam,
    )
    np.testing.assert_allclose(b["advantages"], expected.numpy(), rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(b["returns"], b["advantages"] + b["values"], rtol=1e-6)


def test_rollouts_repeat_bitwise_for_a_seed_and_any_thread_count():
    n, steps = 32, 12
    runs = []
    for seed, threads in ((3, 1), (3, 2), (4, 1)):
        config, _, venv = _pair("hover_fast", n)
        _, learner = _learner(config, threads)
        rollout = NativeRollout(venv, config, learner, steps, 0.95, 0.95, seed)
        rollout.reset()
        rollout.collect()
        rollout.collect()
        runs.append({k: v.copy() for k, v in rollout.buffers.items()})
    for key in runs[0]:
        np.testing.assert_array_equal(runs[0][key], runs[1][key], err_msg=key)
    assert not np.array_equal(runs[0]["actions"], runs[2]["actions"])


def test_the_statistics_reach_the_runs_vecnormalize():
    config, _, venv = _pair("hover_fast", 8)
    _, learner = _learner(config)
    rollout = NativeRollout(venv, config, learner, 10, 0.95, 0.95, 0)
    rollout.reset()
    rollout.collect()
    norm = find_normalize(venv)
    stats = rollout.collector.stats()
    np.testing.assert_array_equal(norm.obs_rms.var, stats["obs_var"])
    assert norm.obs_rms.count == stats["obs_count"] == pytest.approx(1e-4 + 8 * 11)
    assert float(norm.ret_rms.var) == stats["ret_var"][0] != 1.0


def _collector(**changes):
    settings = {
        "nominal": "thrust",
        "w_hover": 500.0,
        "w_max": 800.0,
        "spins": [1.0, -1.0, 1.0, -1.0],
        "heading_frame": True,
        "acceleration": "external",
        "thrust_command": False,
        "k2_over_mass": 1e-5,
        "gravity": 9.81,
        "error_integral": 0.3,
        "control_dt": 0.05,
        "error_clip": 0.1,
        "integral_radius": 0.0,
        "target_clip": 0.0,
        "precision_bonus": 0.0,
        "precision_radius": 0.05,
        "heading_hold": 0.0,
        "heading_target": 0.0,
        "low": [-1.0] * 4,
        "high": [1.0] * 4,
    }
    settings.update(changes)
    return Collector(4, 22, settings, None, 0.99, 0.95, 0)


@pytest.mark.parametrize(
    ("changes", "error", "match"),
    [
        ({"nominal": "thrusts"}, ValueError, "^nominal: expected None, 'speed' or 'thrust'"),
        ({"acceleration": 1}, TypeError, "^acceleration: expected None or a str"),
        ({"w_hover": 900.0}, ValueError, "^w_hover: expected below w_max"),
        ({"target_clip": -1.0}, ValueError, "^target_clip: expected a finite distance"),
        ({"control_dt": 0.0}, ValueError, "^control_dt: expected a finite value > 0"),
        ({"spins": [1.0, -1.0]}, ValueError, "^spins: expected 4 numbers, got 2"),
        ({"gravity": float("nan")}, ValueError, "^gravity: expected a finite number"),
        ({"nominal": None}, ValueError, "^acceleration: 'external' needs nominal"),
        ({"heading_hold": -0.5}, ValueError, "^heading_hold: expected a finite weight >= 0"),
        ({"heading_hold": "1"}, TypeError, "^heading_hold: expected a number"),
        ({"heading_target": float("inf")}, ValueError, "^heading_target: expected a finite"),
    ],
)
def test_bad_settings_are_refused_by_name(changes, error, match):
    with pytest.raises(error, match=match):
        _collector(**changes)


def test_bad_arrays_are_refused_by_name():
    c = _collector()
    with pytest.raises(TypeError, match=r"^obs: expected a float32 array"):
        c.start(np.zeros((4, 22)))
    with pytest.raises(ValueError, match=r"^obs: expected a C-contiguous \(4, 22\) array"):
        c.start(np.zeros((4, 21), np.float32))
    with pytest.raises(ValueError, match=r"^returns: expected 4 finite numbers"):
        c.set_stats({"returns": [0.0, 1.0]})
    with pytest.raises(ValueError, match=r"^obs_mean: that statistic is not kept"):
        c.set_stats({"obs_mean": [0.0] * 28})


def test_the_trainer_picks_its_rollouts_by_config():
    from train.fast import PPO_DEFAULTS, _rollouts
    from train.rollout import PythonRollout

    config = fast_config("hover_fast")
    venv = make_vec_env(config, 4, 0)
    policy, learner = _learner(config)
    ppo = {**PPO_DEFAULTS, **config["ppo"], "n_steps": 4}
    pick = lambda mode, learner=learner, cfg=config: _rollouts(  # noqa: E731
        venv, cfg, {**ppo, "rollout": mode}, policy, learner, 0.95, 0.95, 0
    )
    assert isinstance(pick(None), NativeRollout)
    assert isinstance(pick("native"), NativeRollout)
    assert isinstance(pick("python"), PythonRollout)
    assert isinstance(pick(None, learner=None), PythonRollout)
    residual = fast_config("hover_residual")
    assert isinstance(pick(None, cfg=residual), PythonRollout)
    with pytest.raises(ValueError, match=r"^ppo.rollout: 'native' needs the native learner"):
        pick("native", cfg=residual)
    with pytest.raises(ValueError, match=r"^ppo.rollout: expected null, 'native' or 'python'"):
        pick("numpy")
