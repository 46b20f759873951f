"""Training configs (``train/configs/<name>.yaml``): finding, loading and merging them.

The keys are described in ``docs/training.md``; a config may name another as its ``base``
and list only what it changes.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

CONFIG_DIR = Path(__file__).resolve().parent / "configs"


def env_kwargs(config: dict[str, Any]) -> dict[str, Any]:
    """The ``QuadVecEnv`` keyword arguments of a config (rad_s mode with nominal actions)."""
    kwargs = dict(config["env"])
    if config.get("nominal_actions", False):
        kwargs["action_mode"] = "rad_s"
    return kwargs


def config_names() -> list[str]:
    """The names of the configs in :data:`CONFIG_DIR`, sorted (the CLI's tasks)."""
    return sorted(p.stem for p in CONFIG_DIR.glob("*.yaml"))


def _merge(base: dict[str, Any], extra: dict[str, Any]) -> dict[str, Any]:
    """Recursive dict merge; values of ``extra`` win, nested dicts are merged."""
    out = copy.deepcopy(base)
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_config(task: str | Path, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """Read ``train/configs/<task>.yaml`` (or a YAML path) and apply overrides.

    Args:
        task: Config name or path.
        overrides: Nested dict merged into the loaded config.

    Returns:
        The config dict with keys ``timesteps``, ``num_envs``, ``env``, ``normalize``,
        ``ppo``, ``policy`` and optionally ``checkpoint_every`` and ``criterion``. A config
        with ``base: <name>`` is that config with its own keys merged on top.

    Raises:
        FileNotFoundError: Neither a config of that name nor a file at that path exists.
    """
    return _merge(_load(task, ()), overrides or {})


def _load(task: str | Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    path = Path(task)
    if not path.suffix:
        path = CONFIG_DIR / f"{task}.yaml"
    if not path.is_file():
        names = config_names()
        raise FileNotFoundError(f"task: expected one of {names} or a YAML path, got {task!r}")
    path = path.resolve()
    if path in chain:
        cycle = " -> ".join(p.stem for p in (*chain, path))
        raise ValueError(f"base: the configs name each other as base in a cycle ({cycle})")
    config = yaml.safe_load(path.read_text()) or {}
    base = config.pop("base", None)
    if base is not None:
        # A config may name another as its base and list only what it changes.
        parent = _load(str(base), (*chain, path))
        parent.pop("name", None)
        config = _merge(parent, config)
    config.setdefault("name", path.stem)
    return config
