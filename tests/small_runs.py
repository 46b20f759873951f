"""Arguments of the small, quiet fast-trainer runs that tests train."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from train.ppo import TrainArgs


def small_run_args(
    out: Path,
    task: str = "hover_fast",
    timesteps: int = 1024,
    seed: int = 0,
    fast: dict[str, Any] | None = None,
    overrides: dict[str, Any] | None = None,
    **args: Any,
) -> TrainArgs:
    """A fast-trainer run of ``task`` into ``out``: no progress bar, TensorBoard, output or
    criterion; ``fast`` is the config's ``fast:`` section (envs and PPO sizes), ``overrides``
    the rest of the config's changes, ``args`` further ``TrainArgs`` fields."""
    return TrainArgs(
        task=task,
        trainer="fast",
        timesteps=timesteps,
        seed=seed,
        out=out,
        progress_bar=False,
        tensorboard=False,
        verbose=0,
        overrides={"fast": fast or {}, "criterion": {"always": False}, **(overrides or {})},
        **args,
    )
