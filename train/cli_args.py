"""The options the training subcommands of ``python -m train`` share: the training run's
(``--timesteps``, ``--seed``, ``--trainer``, ``--set`` and the rest), the backend's, and
``--trust-pickle``, which the evaluation subcommands take too; ``--set``'s parser and the
``TrainArgs`` a training subcommand's namespace gives."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import yaml

from train.ppo import TRAINERS, TrainArgs


def _set(pairs: list[str]) -> dict[str, Any]:
    """``["ppo.n_steps=32", "env.wind_speed=[0, 2]"]`` -> nested dict (YAML values).

    Raises:
        SystemExit: A pair is not ``KEY=VALUE`` with a dotted key of non-empty parts, its
            value is not YAML, or it sets a key inside a value an earlier pair set (or
            replaces keys an earlier pair set inside it).
    """
    out: dict[str, Any] = {}
    for pair in pairs:
        key, sep, text = pair.partition("=")
        parts = key.split(".")
        if not sep or not all(part.strip() for part in parts):
            raise SystemExit(
                f"--set: expected KEY=VALUE with a key like ppo.n_epochs, got {pair!r}"
            )
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as err:
            problem = getattr(err, "problem", None) or "unreadable"
            raise SystemExit(
                f"--set: the value of {pair!r} is not YAML ({problem}); quote it for a string"
            ) from None
        node = out
        *parents, leaf = parts
        for i, part in enumerate(parents):
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                inside = ".".join(parts[: i + 1])
                raise SystemExit(
                    f"--set: {pair!r} sets a key inside {inside}, which an earlier --set "
                    f"gave the value {node!r}; drop one of the two"
                )
        if isinstance(node.get(leaf), dict):
            raise SystemExit(
                f"--set: {pair!r} replaces {key}, whose keys an earlier --set set; "
                "drop one of the two"
            )
        node[leaf] = value
    return out


def _add_train_args(p: argparse.ArgumentParser, out: str = "--out") -> None:
    p.add_argument("--timesteps", type=int, help="total env steps (default: the config's)")
    p.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    p.add_argument("--num-envs", type=int, help="parallel envs (default: the config's)")
    p.add_argument(
        out, dest="train_out", type=Path, help="run directory (default runs/<task>/seed<S>)"
    )
    p.add_argument(
        "--trainer",
        choices=TRAINERS,
        default="sb3",
        help="sb3: stable-baselines3 PPO (default); fast: the batched trainer of train/fast.py",
    )
    p.add_argument(
        "--torch-threads",
        type=int,
        help="torch threads (default: 1 with sb3, all cores with the fast trainer)",
    )
    p.add_argument(
        "--env-threads",
        type=int,
        help="Rust env threads (default: all cores with sb3, one with the fast trainer)",
    )
    p.add_argument("--checkpoint-every", type=int, help="env steps between checkpoints")
    p.add_argument(
        "--stop-on-criterion",
        action="store_true",
        help="evaluate periodically and stop once the config's criterion is met",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--no-tensorboard", action="store_true", help="no TensorBoard logs")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.add_argument(
        "--init",
        type=Path,
        help="start from this run's weights and normalization (fine-tuning)",
    )
    _add_trust_arg(p)
    p.add_argument(
        "--resume",
        type=Path,
        metavar="RUN",
        help="continue the run in RUN where it stopped (steps, schedule, optimizer, "
        "normalization); --timesteps is then the total to reach",
    )
    p.add_argument(
        "--set",
        nargs="+",
        action="extend",
        default=[],
        metavar="KEY=VALUE",
        help="override config keys, e.g. ppo.n_epochs=3 env.gust_std=0.5 (repeatable)",
    )


def _add_backend_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--backend",
        choices=("local", "rllib"),
        default="local",
        help="local: --trainer in this process (default); rllib: RLlib PPO on Ray "
        "(train/rllib.py; pip install '.[ray]')",
    )
    p.add_argument(
        "--num-env-runners",
        type=int,
        default=1,
        help="rllib: env runners, each one native VectorEnv of --num-envs (default 1)",
    )


def _add_trust_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--trust-pickle",
        action="store_true",
        help="also load policies in the pickle format of earlier runs (model.zip, "
        "vecnormalize.pkl), which can run code from the files: only from sources you trust",
    )


def _train_args(task: str, ns: argparse.Namespace, **changes: Any) -> TrainArgs:
    args = TrainArgs(
        task=task,
        timesteps=ns.timesteps,
        seed=ns.seed,
        num_envs=ns.num_envs,
        out=ns.train_out,
        torch_threads=ns.torch_threads,
        env_threads=ns.env_threads,
        checkpoint_every=ns.checkpoint_every,
        stop_on_criterion=ns.stop_on_criterion,
        progress_bar=not ns.no_progress,
        tensorboard=not ns.no_tensorboard,
        verbose=0 if ns.quiet else 1,
        overrides=_set(ns.set),
        init=ns.init,
        trust_pickle=ns.trust_pickle,
        resume=ns.resume,
        trainer=ns.trainer,
    )
    for key, value in changes.items():
        setattr(args, key, value)
    return args
