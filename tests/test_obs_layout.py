"""The observation layout the core exports (``quad_gym._native.OBS_LAYOUT``,
``VecCore.obs_layout``) names the columns where the env writes each quantity."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from quad_gym import _native

TASKS = ["hover", "waypoint", "square", "takeoff-forward", "track", "takeoff_landing"]


def _core(task: str, **config) -> _native.VecCore:
    core = _native.VecCore(4, {"task": task, **config}, "disabled", 1)
    core.reset(seed=3)
    return core


def _cols(obs: np.ndarray, layout: dict, name: str) -> np.ndarray:
    return obs[:, slice(*layout[name])].astype(np.float64)


@pytest.mark.parametrize("task", TASKS)
def test_the_layout_covers_each_column_once_and_matches_the_core(task):
    core = _core(task)
    layout = core.obs_layout
    assert layout == _native.OBS_LAYOUT[task]
    ranges = list(layout.values())
    assert ranges[0][0] == 0 and ranges[-1][1] == core.obs_dim
    assert all(a[1] == b[0] for a, b in itertools.pairwise(ranges)), ranges


@pytest.mark.parametrize("task", TASKS)
def test_the_shared_columns_hold_the_state_and_the_previous_action(task):
    core = _core(task)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.5, (4, 4)).astype(np.float32)
    obs = core.step(actions)[0]
    layout, s = core.obs_layout, core.get_state()
    atol = 1e-5
    np.testing.assert_allclose(
        _cols(obs, layout, "position_error") + core.targets(), s["position"], atol=atol
    )
    np.testing.assert_allclose(_cols(obs, layout, "velocity"), s["velocity"], atol=atol)
    np.testing.assert_allclose(
        _cols(obs, layout, "rotation"), s["rotation"].reshape(-1, 9), atol=atol
    )
    np.testing.assert_allclose(_cols(obs, layout, "body_rates"), s["body_rates"], atol=atol)
    np.testing.assert_array_equal(obs[:, slice(*layout["previous_action"])], actions)


def test_the_track_lookahead_columns_hold_the_reference_ahead():
    """Lookahead ``i`` at step ``t`` is the reference position ahead minus the position, and
    the reference velocity ahead: the target and reference velocity ``tau`` later."""
    core = _core("track", control_hz=100.0, lookahead=[0.1, 0.2])
    hover = np.zeros((4, 4), np.float32)
    obs = core.step(hover)[0]
    layout = core.obs_layout
    position = core.get_state()["position"]
    ahead = [position + _cols(obs, layout, f"lookahead_{i}_position") for i in range(2)]
    velocity_ahead = [_cols(obs, layout, f"lookahead_{i}_velocity") for i in range(2)]
    for i, steps in enumerate([10, 10]):
        for _ in range(steps):
            later = core.step(hover)[0]
        np.testing.assert_allclose(core.targets(), ahead[i], atol=1e-4)
        np.testing.assert_allclose(
            _cols(later, layout, "reference_velocity"), velocity_ahead[i], atol=1e-5
        )


def test_the_landing_height_column_is_the_height():
    core = _core("takeoff_landing")
    obs = core.step(np.zeros((4, 4), np.float32))[0]
    height = _cols(obs, core.obs_layout, "height")[:, 0]
    np.testing.assert_allclose(height, core.get_state()["position"][:, 2], atol=1e-5)
