"""Heading hold (train/interface.py, ``heading_hold`` and ``heading_target``): the
heading-error columns and the reward shaping on real env observations, checked against
``atan2(R21, R11)`` computed here; its config checks; off, it is the old interface."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")
pytest.importorskip("yaml")

from train.config import env_kwargs, load_config
from train.interface import Interface
from train.session import interface_wrapper

#: hover_fast has every vector column (external acceleration, error integral) and the
#: heading frame, so the appended scalars must be told from the vectors.
TASK = "hover_fast"
HOLD = {"heading_hold": 0.5, "heading_target": 0.7}


def _flight(task: str = TASK, n: int = 32, steps: int = 30, seed: int = 3):
    """Random-action flights: a list of (env obs (n, d) float32, starts (n,), rewards of
    the step that led there (n,), or None on the reset)."""
    from quad_gym.sb3 import QuadVecEnv

    config = load_config(task)
    venv = QuadVecEnv(num_envs=n, **env_kwargs(config))
    venv.seed(seed)
    face = Interface.from_config(config)
    rng = np.random.default_rng(seed)
    obs = venv.reset()
    rows = [(obs, np.ones(n, bool), None)]
    for _ in range(steps):
        actions = face.act(rng.uniform(-1.0, 1.0, (n, 4)))
        obs, rewards, dones, _ = venv.step(actions)
        rows.append((obs, dones.copy(), rewards))
    return config, rows


@pytest.fixture(scope="module")
def flight():
    return _flight()


def _heading(obs: np.ndarray) -> np.ndarray:
    return np.arctan2(obs[:, 9].astype(np.float64), obs[:, 6].astype(np.float64))


@pytest.mark.parametrize("heading_frame", [False, True])
def test_the_columns_are_sin_and_cos_of_the_heading_error_and_nothing_else_changes(
    flight, heading_frame
):
    config, rows = flight
    config = {**config, "heading_frame": heading_frame}
    base = Interface.from_config(config)
    hold = Interface.from_config({**config, **HOLD})
    assert base.stateful and base.extra_dims() == 6
    assert hold.extra_dims() == base.extra_dims() + 2
    m_base = m_hold = None
    seen = []
    for obs, starts, _ in rows:
        want, m_base = base.observe(obs, m_base, starts)
        got, m_hold = hold.observe(obs, m_hold, starts)
        assert got.shape == (obs.shape[0], obs.shape[1] + 8) and got.dtype == np.float32
        np.testing.assert_array_equal(got[:, :-2], want)
        error = _heading(obs) - 0.7
        np.testing.assert_allclose(got[:, -2], np.sin(error), rtol=0, atol=1e-7)
        np.testing.assert_allclose(got[:, -1], np.cos(error), rtol=0, atol=1e-7)
        seen.append(_heading(obs))
    # Starts have a uniform random yaw: the check covers every quadrant.
    assert np.ptp(np.concatenate(seen)) > 6.0


def test_a_deployed_policy_holds_the_target_its_interface_is_given(flight):
    from train.policy import Policy

    config, rows = flight
    policy = Policy(None, None, None, config={**config, **HOLD})
    obs = rows[-1][0]
    policy.interface.heading_target = -2.0
    got, _ = policy.interface.observe(obs)
    np.testing.assert_allclose(got[:, -2], np.sin(_heading(obs) + 2.0), rtol=0, atol=1e-7)
    with pytest.raises(ValueError, match=r"^heading_target: expected a finite number"):
        policy.interface.heading_target = float("nan")
    assert policy.interface.heading_target == -2.0


def test_the_shaped_reward_is_the_reward_less_w_times_one_minus_cos_error(flight):
    _, rows = flight
    hold = Interface(heading_hold=0.5, heading_target=0.7)
    assert not hold.identity, "the training wrapper must apply the shaping"
    for obs, _, rewards in rows[1:]:
        shaped = hold.shape_rewards(rewards, obs)
        cost = 0.5 * (1.0 - np.cos(_heading(obs) - 0.7))
        np.testing.assert_array_equal(shaped, (rewards - cost).astype(rewards.dtype))
        assert shaped.dtype == rewards.dtype
    assert np.max(cost) > 0.5, "some instances face well away from the target"
    assert Interface().shape_rewards(rewards, obs) is rewards


def test_the_training_wrapper_shapes_with_the_observation_the_reward_accompanies():
    """The SB3 wrapper: a reward and the env observation after its step, the final one
    where the episode ended (heading hold with the precision bonus)."""
    from quad_gym.sb3 import QuadVecEnv

    config = {**load_config(TASK), **HOLD, "precision_bonus": 1.0}
    kwargs = {**env_kwargs(load_config(TASK)), "max_episode_steps": 5}
    raw, wrapped = (QuadVecEnv(num_envs=8, **kwargs) for _ in range(2))
    face = Interface.from_config(config)
    env = interface_wrapper(wrapped, face)
    assert env.observation_space.shape == (raw.observation_space.shape[0] + 8,)
    for v in (raw, wrapped):
        v.seed(1)
    raw.reset()
    env.reset()
    rng = np.random.default_rng(0)
    ended = 0
    for _ in range(12):
        actions = rng.uniform(-1.0, 1.0, (8, 4)).astype(np.float32)
        obs, rewards, dones, infos = raw.step(face.act(actions))
        _, got, got_dones, _ = env.step(actions)
        last = obs.copy()
        for i in np.flatnonzero(dones):
            last[i] = infos[i]["terminal_observation"]
        d2 = np.sum(np.square(last[:, :3], dtype=np.float64), axis=1)
        bonus = np.exp(-d2 / face.precision_radius**2)
        cost = 0.5 * (1.0 - np.cos(_heading(last) - 0.7))
        np.testing.assert_array_equal(got_dones, dones)
        np.testing.assert_array_equal(got, (rewards + (bonus - cost)).astype(rewards.dtype))
        ended += int(dones.sum())
    assert ended > 0


def test_heading_hold_zero_is_the_old_interface_bit_for_bit(flight):
    config, rows = flight
    old = Interface.from_config(config)
    off = Interface.from_config({**config, "heading_hold": 0.0, "heading_target": 1.3})
    assert off.extra_dims() == old.extra_dims() and off.identity == old.identity
    assert Interface(heading_hold=0).identity
    m_old = m_off = None
    for obs, starts, rewards in rows:
        want, m_old = old.observe(obs, m_old, starts)
        got, m_off = off.observe(obs, m_off, starts)
        np.testing.assert_array_equal(got, want)
        if rewards is not None:
            assert off.shape_rewards(rewards, obs) is rewards


def test_the_config_check_knows_the_keys():
    config = load_config("hover", {"heading_hold": 0.25, "heading_target": -1.5})
    face = Interface.from_config(config)
    assert (face.heading_hold, face.heading_target) == (0.25, -1.5)


@pytest.mark.parametrize(
    ("changes", "error", "match"),
    [
        ({"heading_hold": -0.1}, ValueError, r"^heading_hold: expected a finite weight >= 0"),
        ({"heading_hold": float("nan")}, ValueError, "^heading_hold: expected a finite number"),
        ({"heading_hold": float("inf")}, ValueError, "^heading_hold: expected a finite number"),
        ({"heading_hold": "0.5"}, TypeError, "^heading_hold: expected a number, got str"),
        ({"heading_hold": True}, TypeError, "^heading_hold: expected a number, got bool"),
        ({"heading_hold": None}, TypeError, "^heading_hold: expected a number, got NoneType"),
        ({"heading_target": float("inf")}, ValueError, "^heading_target: expected a finite"),
        ({"heading_target": float("-nan")}, ValueError, "^heading_target: expected a finite"),
        ({"heading_target": "north"}, TypeError, "^heading_target: expected a number, got str"),
        ({"heading_target": [0.0]}, TypeError, "^heading_target: expected a number, got list"),
    ],
)
def test_bad_values_are_refused_by_name(changes, error, match):
    with pytest.raises(error, match=match):
        Interface.from_config({**load_config(TASK), **changes})
