"""Rendering: rgb_array frames, the human fallback without a display, RecordVideo for the
single and the vector env, SB3 images, and the path history."""

from __future__ import annotations

import logging
import os

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.wrappers import RecordVideo
from gymnasium.wrappers import vector as vw

from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.render import FRAME_SIZE, PathHistory
from quad_gym.sb3 import QuadVecEnv

register_envs()

GREEN = np.array([44, 160, 44])  # matplotlib "tab:green": the target marker


def has_color(frame, color, tol=30):
    return bool(np.any(np.abs(frame.astype(int) - color).max(axis=-1) < tol))


def test_rgb_array_frame():
    env = QuadEnv(render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (FRAME_SIZE, FRAME_SIZE, 3) and frame.dtype == np.uint8
    assert has_color(frame, GREEN)
    for _ in range(20):
        env.step(np.full(4, 0.2, np.float32))
    later = env.render()
    assert not np.array_equal(frame, later)
    assert env.render() is not later  # fresh array each call
    env.close()
    env.close()


def test_render_without_mode_warns():
    env = QuadEnv()
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None


def test_human_mode_without_display_falls_back(caplog, monkeypatch):
    import matplotlib

    monkeypatch.setattr(matplotlib, "get_backend", lambda: "agg")  # as on a headless box
    env = QuadEnv(render_mode="human")
    with caplog.at_level(logging.WARNING, logger="quad_gym"):
        env.reset(seed=0)
        env.step(np.zeros(4, np.float32))
        assert env.render() is None
    assert sum("cannot open a window" in r.message for r in caplog.records) == 1
    env.close()


@pytest.mark.filterwarnings("ignore:.*non-interactive:UserWarning")
def test_human_mode_draws_into_a_pyplot_figure(monkeypatch):
    import matplotlib.pyplot as plt

    import quad_gym.render

    monkeypatch.setattr(quad_gym.render, "_NON_INTERACTIVE", frozenset())  # Agg as a "window"
    env = QuadEnv(render_mode="human")
    env.reset(seed=0)
    env.step(np.zeros(4, np.float32))
    assert env.render() is None
    assert len(plt.get_fignums()) == 1
    env.close()
    assert plt.get_fignums() == []


def test_record_video_single_env(tmp_path):
    env = gym.make("Quad-v0", render_mode="rgb_array", max_episode_steps=8)
    env = RecordVideo(env, str(tmp_path / "v"), episode_trigger=lambda e: e == 0)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, term, trunc, _ = env.step(env.action_space.sample() * 0.1)
        done = term or trunc
    env.close()
    videos = [f for f in os.listdir(tmp_path / "v") if f.endswith(".mp4")]
    assert len(videos) == 1 and os.path.getsize(tmp_path / "v" / videos[0]) > 0


def test_vector_render_and_record_video(tmp_path):
    envs = gym.make_vec("Quad-v0", num_envs=2, render_mode="rgb_array", max_episode_steps=5)
    frames = (envs.reset(seed=0), envs.render())[1]
    assert isinstance(frames, tuple) and len(frames) == 2
    assert all(f.shape == (FRAME_SIZE, FRAME_SIZE, 3) and f.dtype == np.uint8 for f in frames)
    assert not np.array_equal(frames[0], frames[1])
    envs = vw.RecordVideo(envs, str(tmp_path / "v"), episode_trigger=lambda e: e == 0)
    envs.reset(seed=0)
    for _ in range(7):  # 5 steps, the autoreset step, one more: the first episode ends
        envs.step(np.zeros((2, 4), np.float32))
    envs.close()
    videos = [f for f in os.listdir(tmp_path / "v") if f.endswith(".mp4")]
    assert len(videos) == 1


def test_vector_env_render_modes():
    with pytest.raises(ValueError, match="render_mode"):
        gym.make_vec("Quad-v0", num_envs=2, render_mode="human")


def test_sb3_images():
    venv = QuadVecEnv(num_envs=3, render_mode="rgb_array")
    venv.reset()
    venv.step(np.zeros((3, 4), np.float32))
    images = venv.get_images()
    assert len(images) == 3 and images[0].shape == (FRAME_SIZE, FRAME_SIZE, 3)
    tiled = venv.render(mode="rgb_array")
    assert tiled.dtype == np.uint8 and tiled.shape[2] == 3
    assert tiled.shape[0] >= 2 * FRAME_SIZE
    assert len(venv.env_method("render", indices=[1])) == 1
    venv.close()


def test_path_history_order_and_restart():
    hist = PathHistory(2, length=3)
    for k in range(5):
        hist.append(np.full((2, 3), float(k)), restart=np.array([k == 3, False]))
    np.testing.assert_array_equal(hist.path(0)[:, 0], [3.0, 4.0])
    np.testing.assert_array_equal(hist.path(1)[:, 0], [2.0, 3.0, 4.0])
    assert PathHistory(1).path(0).shape == (0, 3)


def test_path_follows_episode_restarts():
    env = gym.make_vec("Quad-v0", num_envs=2, render_mode="rgb_array", max_episode_steps=3)
    env.reset(seed=0)
    hist = env.unwrapped._history
    for _ in range(3):
        env.step(np.zeros((2, 4), np.float32))
    assert len(hist.path(0)) == 4
    env.step(np.zeros((2, 4), np.float32))  # autoreset step starts a new path
    assert len(hist.path(0)) == 1
