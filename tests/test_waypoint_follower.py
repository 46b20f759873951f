"""A hover policy on the waypoint tasks (``target_clip`` and ``hover_inputs`` in a training
config, :class:`train.interface.Interface`): the position error it sees is shortened to the
clip, the next-waypoint offset is dropped, bad values are refused by name, and a config
that would train on inputs it then drops is refused."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from train.interface import HOVER_COLUMNS, Interface
from train.session import make_vec_env

#: A ctbr interface as waypoint_ctbr.yaml's.
SETTINGS = {
    "heading_frame": True,
    "acceleration": "measured",
    "error_integral": 2.0,
    "control_dt": 0.05,
    "error_clip": 0.3,
    "thrust_command": True,
}


def _waypoint_rows(n: int, seed: int, reach: float) -> np.ndarray:
    """Waypoint-task observations (n, 25): position errors up to ``reach`` m, proper
    rotations, next-waypoint offsets."""
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(n, 25)).astype(np.float32)
    obs[:, :3] = rng.uniform(-reach, reach, (n, 3))
    for row in obs:
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        row[6:15] = (q * np.sign(np.linalg.det(q))).ravel()
    return obs


def test_hover_inputs_see_a_waypoint_row_as_its_hover_columns_over_an_episode():
    """Every step, with restarts: the policy inputs of a waypoint-task row are those of its
    first 22 columns, whatever the next-waypoint offset says."""
    follower = Interface(**SETTINGS, hover_inputs=True)
    hover = Interface(**SETTINGS)
    rng = np.random.default_rng(1)
    m1 = m2 = None
    for step in range(20):
        obs = _waypoint_rows(8, step, 2.0)
        starts = rng.random(8) < 0.2 if step else None
        got, m1 = follower.observe(obs, m1, starts)
        want, m2 = hover.observe(obs[:, :HOVER_COLUMNS], m2, starts)
        np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(m1.state, m2.state)
    assert got.shape == (8, HOVER_COLUMNS + follower.extra_dims())
    # Without the flag the offset is an input.
    assert Interface(**SETTINGS).observe(obs)[0].shape[1] == 25 + follower.extra_dims()


def test_the_target_clip_shortens_far_errors_keeps_directions_and_the_integral():
    clip = 0.8
    clipped = Interface(**{**SETTINGS, "heading_frame": False}, target_clip=clip)
    plain = Interface(**{**SETTINGS, "heading_frame": False})
    obs = _waypoint_rows(64, 0, 1.0)
    got, m1 = clipped.observe(obs)
    want, m2 = plain.observe(obs)
    e, seen = obs[:, :3].astype(np.float64), got[:, :3].astype(np.float64)
    norm = np.linalg.norm(e, axis=1)
    far = norm > clip
    assert 0 < far.sum() < len(far)
    np.testing.assert_allclose(np.linalg.norm(seen[far], axis=1), clip, rtol=1e-6)
    np.testing.assert_allclose(seen[far] / clip, e[far] / norm[far, None], atol=1e-6)
    np.testing.assert_array_equal(got[~far], want[~far])
    np.testing.assert_array_equal(got[:, 3:], want[:, 3:])
    # The error integral integrates the true error.
    np.testing.assert_array_equal(m1.integral, m2.integral)


@pytest.mark.parametrize(
    ("changes", "error", "match"),
    [
        ({"target_clip": -0.5}, ValueError, "^target_clip: expected a finite distance >= 0"),
        ({"target_clip": float("inf")}, ValueError, "^target_clip: expected a finite number"),
        ({"target_clip": "1 m"}, TypeError, "^target_clip: expected a number"),
        ({"target_clip": True}, TypeError, "^target_clip: expected a number"),
        ({"hover_inputs": "yes"}, TypeError, "^hover_inputs: expected true or false"),
        ({"hover_inputs": 1}, TypeError, "^hover_inputs: expected true or false"),
    ],
)
def test_bad_values_are_refused_by_name(changes, error, match):
    with pytest.raises(error, match=match):
        Interface(**SETTINGS, **changes)


def test_training_hover_inputs_on_a_waypoint_task_is_refused_by_name():
    from train.config import load_config

    config = load_config("waypoint_ctbr", {"env": {"task": "waypoint"}})
    with pytest.raises(ValueError, match=r"^hover_inputs: trains on env\.task 'hover'"):
        make_vec_env(config, num_envs=2, seed=0)
    # The recipe as committed trains on task hover.
    venv = make_vec_env(load_config("waypoint_ctbr"), num_envs=2, seed=0)
    assert venv.observation_space.shape[0] == HOVER_COLUMNS + 6
    venv.close()


def test_a_policy_given_more_columns_than_it_reads_names_the_fix():
    """models/hover_ctbr on a waypoint-task row is refused by name; models/waypoint_ctbr (the
    same recipe with `hover_inputs`) flies the same row as its hover columns."""
    from train.policy import has_policy, load_policy

    root = Path(__file__).resolve().parents[1] / "models"
    if not (has_policy(root / "hover_ctbr") and has_policy(root / "waypoint_ctbr")):
        pytest.skip("no shipped policy")
    obs = _waypoint_rows(3, 2, 1.0)
    with pytest.raises(ValueError, match=r"^obs: the policy reads 22 env .* got 25.*hover_inputs"):
        load_policy(root / "hover_ctbr").predict(obs)
    follower = load_policy(root / "waypoint_ctbr")
    np.testing.assert_array_equal(follower.predict(obs)[0], follower.predict(obs[:, :22])[0])
