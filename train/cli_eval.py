"""The evaluation subcommands of ``python -m train``: ``evaluate``, ``robustness``,
``transfer`` and ``tracking``, their options (the policy directories, the scenario counts and
seeds) and the call of each to its module (``train/evaluate.py``, ``train/robust.py``,
``train/transfer.py``, ``train/tracking.py``); ``demo`` shares their scenario options."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from train.cli_args import _add_trust_arg

#: The subcommands this module adds and runs.
EVAL_COMMANDS = ("evaluate", "robustness", "transfer", "tracking")


def _suite_args(ns: argparse.Namespace) -> dict[str, Any]:
    """The keyword arguments of ``evaluate`` and ``robustness`` that their commands share."""
    return {
        "hover_policy": ns.hover,
        "waypoint_policy": ns.waypoint,
        "hover_residual_policy": ns.hover_residual,
        "waypoint_residual_policy": ns.waypoint_residual,
        "hover_ctbr_policy": ns.hover_ctbr,
        "waypoint_ctbr_policy": ns.waypoint_ctbr,
        "out": ns.out,
        "hover_episodes": ns.episodes,
        "square_episodes": ns.square_episodes,
        "seed": ns.eval_seed,
        "tasks": tuple(ns.tasks),
    }


#: The policy directories of ``evaluate`` and ``robustness``: (option, models/ name, help).
_POLICY_ARGS = (
    ("--hover", "hover", "hover policy dir"),
    ("--waypoint", "waypoint", "waypoint policy dir"),
    (
        "--hover-residual",
        "hover_residual",
        "residual hover policy dir (geometric controller + learned correction)",
    ),
    ("--waypoint-residual", "waypoint_residual", "residual waypoint policy dir, on the square"),
    ("--hover-ctbr", "hover_ctbr", "hover policy dir acting in ctbr mode (thrust, body rates)"),
    ("--waypoint-ctbr", "waypoint_ctbr", "waypoint policy dir in ctbr mode, on the square"),
)


#: The policy options of ``transfer``: (option, task, controller name, models/ name).
_TRANSFER_POLICY_ARGS = (
    ("--hover", "hover", "learned", "hover"),
    ("--hover-ctbr", "hover", "ctbr", "hover_ctbr"),
    ("--hover-transfer", "hover", "transfer-trained", "hover_transfer"),
    ("--hover-ctbr-transfer", "hover", "ctbr transfer-trained", "hover_ctbr_transfer"),
    ("--waypoint", "square", "learned", "waypoint"),
    ("--waypoint-ctbr", "square", "ctbr", "waypoint_ctbr"),
)


def _transfer_policies(ns: argparse.Namespace) -> dict[str, dict[str, Path]]:
    """``transfer``'s policies: task -> controller name -> directory."""
    policies: dict[str, dict[str, Path]] = {"hover": {}, "square": {}}
    for flag, task, name, _ in _TRANSFER_POLICY_ARGS:
        policies[task][name] = getattr(ns, flag[2:].replace("-", "_"))
    return policies


def _add_tasks_arg(
    p: argparse.ArgumentParser, tasks: tuple[str, ...] = ("hover", "square")
) -> None:
    p.add_argument("--tasks", nargs="+", default=list(tasks), choices=list(tasks))


def _add_policy_args(
    p: argparse.ArgumentParser, tasks: tuple[str, ...] = ("hover", "square")
) -> None:
    for flag, name, text in _POLICY_ARGS:
        p.add_argument(flag, type=Path, default=Path("models") / name, help=text)
    _add_tasks_arg(p, tasks)


def _add_eval_args(
    p: argparse.ArgumentParser,
    out: str = "runs/evaluate",
    seed: str = "--seed",
    default_seed: int = 20_000,
    plots: bool = True,
) -> None:
    p.add_argument("--out", type=Path, default=Path(out), help=f"results dir (default {out})")
    p.add_argument("--episodes", type=int, default=1000, help="episodes per hover scenario")
    p.add_argument(
        "--square-episodes",
        type=int,
        default=100,
        help="flights per square (and waypoint) scenario",
    )
    p.add_argument(
        seed, dest="eval_seed", type=int, default=default_seed, help="base seed of the scenarios"
    )
    if plots:
        p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")


def _add_eval_parsers(sub: Any) -> None:
    """The parsers of the evaluation subcommands, into ``sub``."""
    ev = sub.add_parser("evaluate", help="open-loop vs geometric vs learned, table and plots")
    _add_policy_args(ev)
    _add_eval_args(ev)
    _add_trust_arg(ev)

    robust = sub.add_parser(
        "robustness", help="geometric vs learned beyond the training range (train/robust.py)"
    )
    _add_policy_args(robust, ("hover", "square", "waypoint"))
    robust.add_argument(
        "--hover-transfer",
        type=Path,
        default=Path("models/hover_transfer"),
        help="hover policy dir trained for the transfer effects (train/transfer.py)",
    )
    _add_eval_args(robust, out="runs/robustness", default_seed=40_000, plots=False)

    tr = sub.add_parser(
        "transfer",
        help="every controller with a real flight's effects at once, on the generic airframe "
        "and the Crazyflie (train/transfer.py)",
    )
    for flag, task, name, directory in _TRANSFER_POLICY_ARGS:
        help_text = f"{task} policy dir, as controller {name!r}"
        tr.add_argument(flag, type=Path, default=Path("models") / directory, help=help_text)
    _add_tasks_arg(tr)
    _add_eval_args(tr, out="runs/transfer", plots=False)

    track = sub.add_parser(
        "tracking", help="RMS error on the figure-8 and the circle (train/tracking.py)"
    )
    track.add_argument(
        "--policy", type=Path, default=Path("models/track_ctbr"), help="tracking policy dir"
    )
    track.add_argument("--out", type=Path, default=Path("runs/tracking"), help="results dir")
    track.add_argument("--episodes", type=int, default=16, help="flights per scenario")
    track.add_argument("--seed", dest="eval_seed", type=int, default=50_000, help="base seed")


def _run_eval(ns: argparse.Namespace) -> int:
    """Runs the evaluation subcommand ``ns.command``, one of ``EVAL_COMMANDS``."""
    if ns.command == "evaluate":
        from train.evaluate import evaluate

        evaluate(**_suite_args(ns), plots=not ns.no_plots, trusted=ns.trust_pickle)
        return 0
    if ns.command == "robustness":
        from train.robust import robustness

        robustness(**_suite_args(ns), hover_transfer_policy=ns.hover_transfer)
        return 0
    if ns.command == "transfer":
        from train.transfer import transfer

        transfer(
            _transfer_policies(ns),
            ns.out,
            ns.episodes,
            ns.square_episodes,
            ns.eval_seed,
            tuple(ns.tasks),
        )
        return 0
    from train.tracking import tracking

    tracking(ns.policy, ns.out, ns.episodes, ns.eval_seed)
    return 0
