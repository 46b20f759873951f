"""Training configs (``train/configs/<name>.yaml``): finding, loading, merging, checking.

The keys are described in ``docs/training.md``; a config may name another as its ``base``
and list only what it changes. Every key is checked against what reads it, so a typo is
an error with a suggestion instead of a setting silently ignored: the env section against
the native core's config keys, ``ppo`` against ``stable_baselines3.PPO``'s parameters,
``policy`` against ``ActorCriticPolicy``'s, ``normalize`` against ``VecNormalize``'s and
the interface keys against :class:`train.interface.Interface`'s.
"""

from __future__ import annotations

import copy
import difflib
import functools
import inspect
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

CONFIG_DIR = Path(__file__).resolve().parent / "configs"

#: Top-level keys other than the sections and the interface's.
RUN_KEYS = (
    "base",
    "name",
    "timesteps",
    "num_envs",
    "checkpoint_every",
    "learnability_timesteps",
)
#: What :func:`train.ppo.train` records in a run's ``config.yaml``.
RECORD_KEYS = ("run", "best")
#: The ``fast`` section: keys of this config that the fast trainer (train/fast.py) uses
#: instead, merged over the rest; its ``ppo`` may also hold the keys below.
FAST_SECTION = "fast"
FAST_PPO_KEYS = ("desired_kl", "learner", "rollout", "privileged_critic")
#: The ``criterion`` section: :func:`train.evaluate.check_criterion`'s spec, plus when it
#: runs during training (``every`` env steps; ``always``, not only with
#: ``--stop-on-criterion``).
#: The keys of one evaluation of the criterion; each spec of ``criterion.also`` (a further
#: criterion, for another task) has these.
ALSO_KEYS = ("task", "episodes", "success_rate", "radius", "seed", "scenarios")
CRITERION_KEYS = (*ALSO_KEYS, "confirm", "also")
CRITERION_RUN_KEYS = ("every", "always")
#: ``criterion.confirm``: the spec's keys for the second evaluation, and its threshold.
CONFIRM_KEYS = ("above", *ALSO_KEYS)
#: Set by :func:`train.ppo.train` itself (from the arguments), so not config keys.
_PPO_SET_BY_TRAIN = ("self", "policy", "env", "policy_kwargs", "tensorboard_log", "verbose")
_PPO_SET_BY_TRAIN += ("seed", "device", "_init_setup_model")


#: A run name, config name or base name: one plain path component.
_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+-]*")


class ConfigError(ValueError):
    """A config key is unknown, a section is not a mapping, or a name is not plain."""


def check_name(name: Any, key: str = "name") -> str:
    """``name`` if it is one plain path component, so that ``runs/<name>/...`` and
    ``train/configs/<name>.yaml`` stay inside their directories.

    Raises:
        ConfigError: It is not a string of letters, digits and ``_ . + -`` that starts
            with a letter, digit or ``_`` (no ``/``, no ``..``, not absolute).
    """
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ConfigError(
            f"{key}: expected a plain name (letters, digits, _ . + -; not starting with . "
            f"or -), got {name!r}; runs go to runs/<name>/seed<S>, and --out writes "
            "anywhere else"
        )
    return name


#: Env instance seeds each run seed owns: run seed s seeds its envs from ``s * ENV_SEED_BLOCK``.
ENV_SEED_BLOCK = 2**32


def env_seed(seed: int, num_envs: int) -> int:
    """The base env seed of a run: instance i of run seed ``seed`` is seeded with
    ``seed * 2**32 + i`` (docs/training.md, "Seeds").

    Within one VectorEnv this keeps Gymnasium's ``seed + i``; across runs each seed owns
    its own block of 2^32 instance seeds, so no two runs of different seeds share an env
    stream (with ``seed + i`` seeds 4 and 5 shared all but one of their instances).
    Seed 0 keeps the streams it always had.

    Args:
        seed: The run's seed, an int in [0, 2^32).
        num_envs: Env instances of the run, in [1, 2^32].

    Raises:
        TypeError: ``seed`` or ``num_envs`` is not an int.
        ValueError: Either is out of its range.
    """
    for name, value in (("seed", seed), ("num_envs", num_envs)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer):
            raise TypeError(f"{name}: expected an int, got {type(value).__name__}")
    if not 0 <= seed < ENV_SEED_BLOCK:
        raise ValueError(
            f"seed: expected a run seed in [0, 2**32), got {seed}; each seed owns 2**32 "
            "env instance seeds below 2**64"
        )
    if not 1 <= num_envs <= ENV_SEED_BLOCK:
        raise ValueError(
            f"num_envs: expected 1 to 2**32 instances (one run's block of env seeds), "
            f"got {num_envs}"
        )
    return int(seed) * ENV_SEED_BLOCK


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
        ConfigError: A key is unknown (:func:`check_config`), or ``name`` or ``base`` is
            not a plain name (:func:`check_name`; ``base`` may also be a ``.yaml`` path,
            relative to the config that names it).
    """
    config = _merge(_load(task, ()), overrides or {})
    check_name(config["name"])
    check_config(config)
    return config


def _parameters(fn: Any, skip: Iterable[str]) -> set[str]:
    skip = set(skip)
    names = inspect.signature(fn).parameters
    return {n for n in names if n not in skip and not n.endswith("_class")}


@functools.cache
def section_keys() -> dict[str, frozenset[str]]:
    """The valid keys of each section, read from what consumes them."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.policies import ActorCriticPolicy
    from stable_baselines3.common.vec_env import VecNormalize

    from quad_gym._config import WRAPPER_KEYS, config_keys
    from train.interface import Interface

    interface = _parameters(Interface.__init__, ("self", "params", "control_dt"))
    # The policy's spaces and schedule come from the env and ppo; use_sde from ppo.
    policy = _parameters(
        ActorCriticPolicy.__init__,
        ("self", "observation_space", "action_space", "lr_schedule", "use_sde"),
    )
    policy = {n for n in policy if not n.endswith("_kwargs")}
    return {
        "": frozenset({*RUN_KEYS, *RECORD_KEYS, *SECTIONS, FAST_SECTION, *interface}),
        "env": frozenset({*config_keys(), *WRAPPER_KEYS}),
        # gamma comes from ppo.gamma.
        "normalize": frozenset(_parameters(VecNormalize.__init__, ("self", "venv", "gamma"))),
        "ppo": frozenset({*_parameters(PPO.__init__, _PPO_SET_BY_TRAIN), "lr_final"}),
        "policy": frozenset(policy),
        "criterion": frozenset({*CRITERION_KEYS, *CRITERION_RUN_KEYS}),
        "criterion.confirm": frozenset(CONFIRM_KEYS),
        "criterion.also": frozenset(ALSO_KEYS),
        # Scenario overrides are env config keys, plus a scale of the nominal airframe's
        # fields or values set on it.
        "scenario": frozenset({*config_keys(), "params_scale", "params_set"}),
    }


#: The sections (mappings) of a config; ``normalize`` and ``criterion`` may be null (off).
SECTIONS = ("env", "normalize", "ppo", "policy", "criterion")


def _unknown(where: str, given: Iterable[Any], valid: frozenset[str]) -> list[str]:
    """A message naming the unknown keys of ``given``, each with the closest valid key."""
    unknown = sorted(set(map(str, given)) - valid)
    if not unknown:
        return []
    hints = []
    for key in unknown:
        close = difflib.get_close_matches(key, valid, n=1)
        hints.append(f"{key!r} (did you mean {close[0]!r}?)" if close else repr(key))
    return [
        f"{where or 'config'}: unknown key {', '.join(hints)}; "
        f"expected any of {', '.join(sorted(valid))}"
    ]


def check_config(config: Mapping[str, Any]) -> None:
    """Check every key of a config against the keys its consumers take.

    Raises:
        ConfigError: Naming each unknown key with the closest valid one, or a section
            that is not a mapping.
    """
    errors = _errors(config, fast=False)
    fast = config.get(FAST_SECTION)
    if fast is not None:
        if not isinstance(fast, Mapping):
            errors.append(f"{FAST_SECTION}: expected a mapping of keys, got {fast!r}")
        else:
            merged = _merge({k: v for k, v in config.items() if k != FAST_SECTION}, dict(fast))
            errors += [
                f"{FAST_SECTION}: {e}" for e in _errors(merged, fast=True) if e not in errors
            ]
    if errors:
        raise ConfigError("\n".join(errors))


def _errors(config: Mapping[str, Any], fast: bool) -> list[str]:
    """The messages of :func:`check_config` for one config (``fast``: as the fast trainer
    reads it, with its own ``ppo`` keys)."""
    keys = dict(section_keys())
    if fast:
        keys["ppo"] = keys["ppo"] | frozenset(FAST_PPO_KEYS)
        keys[""] = keys[""] - {FAST_SECTION}
    errors = _unknown("", config, keys[""])
    for section in SECTIONS:
        value = config.get(section)
        if value is None and section in ("normalize", "criterion"):
            continue
        if value is None and section not in config:
            continue
        if not isinstance(value, Mapping):
            errors.append(f"{section}: expected a mapping of keys, got {value!r}")
            continue
        errors += _unknown(section, value, keys[section])
    criterion = config.get("criterion")
    if isinstance(criterion, Mapping):
        confirm = criterion.get("confirm")
        if isinstance(confirm, Mapping):
            errors += _unknown("criterion.confirm", confirm, keys["criterion.confirm"])
        specs = [("criterion", criterion), ("criterion.confirm", confirm)]
        also = criterion.get("also")
        if also is not None and not isinstance(also, list):
            errors.append(f"criterion.also: expected a list of criterion specs, got {also!r}")
            also = None
        for k, part in enumerate(also or []):
            if not isinstance(part, Mapping):
                errors.append(f"criterion.also[{k}]: expected a mapping of keys, got {part!r}")
                continue
            errors += _unknown(f"criterion.also[{k}]", part, keys["criterion.also"])
            specs.append((f"criterion.also[{k}]", part))
        for where, spec in specs:
            scenarios = spec.get("scenarios") if isinstance(spec, Mapping) else None
            for name, groups in (scenarios or {}).items():
                for group in groups if isinstance(groups, list) else [groups or {}]:
                    errors += _unknown(f"{where}.scenarios.{name}", group, keys["scenario"])
    return errors


def _load(task: str | Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    key = "base" if chain else "task"
    path = Path(task)
    if not path.suffix:
        path = CONFIG_DIR / f"{check_name(str(task), key)}.yaml"
    elif path.suffix not in (".yaml", ".yml"):
        raise ConfigError(f"{key}: expected a config name or a .yaml path, got {str(task)!r}")
    elif chain and not path.is_absolute():
        # A base path means the same file wherever the training is started from.
        path = chain[-1].parent / path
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
