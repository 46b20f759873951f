"""Watch a trained policy fly: one flight rendered to a video (``python -m train render``).

The policy flies the env it was trained on (``quad_gym.sb3.QuadVecEnv`` with its
``env_kwargs``: airframe randomization and wind included; another task if asked, such as
``waypoint`` for ``models/waypoint_ctbr``), one instance, seeded, acting
deterministically; each control step is one frame of ``quad_gym.render`` (the airframe,
rotors with their thrust, the target and the recent path). The file type follows the name:
``.mp4`` (ffmpeg, from the ``imageio-ffmpeg`` package) or ``.gif``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any


def render_policy(
    policy_path: str | Path,
    out: str | Path,
    seconds: float | None = None,
    seed: int = 0,
    fps: float | None = None,
    trusted: bool = False,
    task: str | None = None,
) -> int:
    """Fly the policy at ``policy_path`` once and write the frames to ``out``.

    Args:
        policy_path: A policy directory (:func:`train.policy.load_policy`).
        out: The video file; its suffix picks the format (``.mp4``, ``.gif``).
        seconds: Flight time to record; default until the episode ends.
        seed: Seed of the start state, airframe and wind.
        fps: Frames per second of the video; default the policy's control rate (real
            time).
        trusted: Allow a policy in the pickle format (see ``train.policy``).
        task: The env's task in place of the training one (None: the training one).

    Returns:
        The number of frames written (the start plus one per control step).
    """
    import imageio.v2 as imageio
    import numpy as np

    from quad_gym.sb3 import QuadVecEnv
    from train.policy import load_policy

    if seconds is not None and not seconds > 0:
        raise ValueError(f"seconds: expected a flight time > 0 s, got {seconds!r}")
    policy = load_policy(policy_path, trusted=trusted)
    kwargs = dict(policy.env_kwargs)
    if task is not None:
        kwargs["task"] = task
    venv = QuadVecEnv(num_envs=1, render_mode="rgb_array", **kwargs)
    control_hz = float(venv.core.config["control_hz"])
    steps = venv.core.config["max_episode_steps"] or int(10 * control_hz)
    if seconds is not None:
        steps = min(steps, max(1, round(seconds * control_hz)))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rate = fps or control_hz
    if out.suffix.lower() == ".gif":
        # Pillow's GIF writer takes the frame time in ms, and loops forever with loop=0.
        writer: Any = imageio.get_writer(out, duration=1000.0 / rate, loop=0)
    else:
        writer = imageio.get_writer(out, fps=rate)
    frames = 0
    try:
        venv.seed(seed)
        obs, state = venv.reset(), None
        writer.append_data(venv.get_images()[0])
        frames += 1
        for _ in range(steps):
            actions, state = policy.predict(obs, state, deterministic=True)
            obs, _, dones, _ = venv.step(np.asarray(actions, dtype=np.float32))
            # At an episode's end the env has already reset: its frame is the next start.
            if dones[0]:
                break
            writer.append_data(venv.get_images()[0])
            frames += 1
    finally:
        writer.close()
        venv.close()
    return frames
