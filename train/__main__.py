"""Command line: ``python -m train {hover,waypoint,evaluate,render,export,demo,timing} ...``.

Examples::

    python -m train hover --timesteps 1000000 --seed 0 --out runs/hover
    python -m train waypoint --set ppo.learning_rate=5e-4
    python -m train evaluate --hover models/hover --waypoint models/waypoint --out results
    python -m train robustness           # geometric vs learned beyond the training range
    python -m train transfer             # ... with a real flight's effects at once
    python -m train render models/hover --out hover.mp4   # watch a policy fly
    python -m train export models/hover --format all       # ONNX and C for the drone
    python -m train demo                 # train hover_fast to the criterion, then evaluate it
    python -m train timing --seeds 4 5 6 # time to the hover criterion, median of seeds
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

from train.cli_args import _add_backend_args, _add_train_args, _add_trust_arg, _set, _train_args
from train.cli_eval import EVAL_COMMANDS, _add_eval_args, _add_eval_parsers, _run_eval
from train.config import ConfigError, config_names
from train.ppo import TRAINERS

#: What ``python -m train demo`` trains: the fastest recipe to the hover criterion (its
#: measured times are in the README and benchmarks/README.md).
DEMO_CONFIG = "hover_fast"


def build_parser(tasks: list[str] | None = None) -> argparse.ArgumentParser:
    """The command line of ``python -m train``; ``tasks`` (default: every config) get one
    training subcommand each."""
    tasks = config_names() if tasks is None else tasks
    parser = argparse.ArgumentParser(prog="python -m train", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for task in tasks:
        task_parser = sub.add_parser(task, help=f"train PPO on train/configs/{task}.yaml")
        _add_train_args(task_parser)
        _add_backend_args(task_parser)

    _add_eval_parsers(sub)

    render = sub.add_parser("render", help="fly a trained policy once and save it as a video")
    render.add_argument("policy", type=Path, metavar="RUN", help="policy directory (a run)")
    render.add_argument(
        "--out", type=Path, default=Path("flight.mp4"), help="video file, .mp4 or .gif"
    )
    render.add_argument(
        "--seconds", type=float, help="flight time to record (default: one episode)"
    )
    render.add_argument("--seed", type=int, default=0, help="seed of start, airframe and wind")
    render.add_argument("--fps", type=float, help="frame rate (default: the control rate)")
    render.add_argument(
        "--task",
        help="fly this task instead of the training one (waypoint: models/waypoint_ctbr)",
    )
    _add_trust_arg(render)

    export = sub.add_parser("export", help="write a policy as ONNX and C99, checked against torch")
    export.add_argument("policy", type=Path, metavar="RUN", help="policy directory (a run)")
    export.add_argument("--format", choices=["onnx", "c", "all"], default="all")
    export.add_argument("--out", type=Path, help="output directory (default RUN/export)")

    demo = sub.add_parser(
        "demo", help=f"train {DEMO_CONFIG} until the hover criterion is met, then evaluate it"
    )
    _add_train_args(demo, out="--train-out")
    demo.set_defaults(trainer="fast")
    demo.add_argument(
        "--square", action="store_true", help="also fly the square (shipped waypoint policy)"
    )
    _add_eval_args(demo, out="results/demo", seed="--eval-seed")

    timing = sub.add_parser("timing", help="time to the hover criterion over seeds")
    _add_train_args(timing)
    timing.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    timing.add_argument("--task", default=DEMO_CONFIG)
    timing.add_argument(
        "--trainers",
        nargs="+",
        choices=TRAINERS,
        help="time each of these, seed by seed in turn, in one run (default: --trainer)",
    )

    _add_sweep_parser(sub)
    return parser


def _add_sweep_parser(sub: Any) -> None:
    sweep = sub.add_parser(
        "sweep", help="Ray Tune: one trial per seed and --set combination (train/sweep.py)"
    )
    sweep.add_argument("config", help="a config name (train/configs) or a YAML path")
    sweep.add_argument("--seeds", default="0", help="run seeds, e.g. 0-9 or 0,3,5 (default 0)")
    sweep.add_argument(
        "--set",
        nargs="+",
        action="extend",
        default=[],
        metavar="KEY=VALUE",
        help="config overrides; a list value is a grid axis: ppo.learning_rate=[3e-4,1e-3]",
    )
    sweep.add_argument("--trainer", choices=TRAINERS, default="fast", help="default fast")
    sweep.add_argument("--timesteps", type=int, help="env steps per trial (its budget)")
    sweep.add_argument("--num-envs", type=int, help="envs per trial (default: the config's)")
    sweep.add_argument("--name", help="experiment name (default <config>-<UTC time>)")
    sweep.add_argument(
        "--storage", default="runs/sweeps", help="Tune storage; on a cluster a shared path"
    )
    sweep.add_argument("--resume", action="store_true", help="continue the sweep --name")
    sweep.add_argument("--cpus-per-trial", type=int, default=1, help="default 1")
    sweep.add_argument("--max-failures", type=int, default=2, help="restarts of a dead trial")
    sweep.add_argument("--final-episodes", type=int, help="episodes of the final evaluation")
    sweep.add_argument("--address", help="Ray address (default: the cluster ray.init finds)")
    sweep.add_argument("--num-cpus", type=int, help="CPUs of a local Ray (no cluster)")
    sweep.add_argument("--quiet", action="store_true", help="less of Tune's progress output")


def _sweep(ns: argparse.Namespace) -> int:
    try:
        from train.sweep import parse_seeds, sweep
    except ImportError as err:
        raise SystemExit(f"python -m train sweep needs Ray: pip install '.[ray]' ({err})") from None
    try:
        seeds = parse_seeds(ns.seeds)
    except ValueError as err:
        raise SystemExit(f"--{err}") from None
    try:
        summary = _call_sweep(sweep, ns, seeds)
    except ValueError as err:
        raise SystemExit(f"python -m train sweep: {err}") from None
    if ns.quiet:
        from train.sweep import markdown

        print(markdown(summary), end="")
    return 0 if all("error" not in t for t in summary["trials"]) else 1


def _call_sweep(sweep: Any, ns: argparse.Namespace, seeds: list[int]) -> dict[str, Any]:
    return sweep(
        ns.config,
        seeds,
        _set(ns.set),
        trainer=ns.trainer,
        timesteps=ns.timesteps,
        num_envs=ns.num_envs,
        name=ns.name,
        storage=ns.storage,
        resume=ns.resume,
        cpus_per_trial=ns.cpus_per_trial,
        max_failures=ns.max_failures,
        final_episodes=ns.final_episodes,
        address=ns.address,
        num_cpus=ns.num_cpus,
        verbose=not ns.quiet,
    )


def main(argv: list[str] | None = None) -> int:
    """Parse the command line and run the chosen command."""
    tasks = config_names()
    ns = build_parser(tasks).parse_args(argv)
    try:
        return _run(ns, tasks)
    except ConfigError as err:
        raise SystemExit(f"python -m train {ns.command}: {err}") from None


def _run(ns: argparse.Namespace, tasks: list[str]) -> int:
    if ns.command in tasks:
        from train.ppo import train

        if ns.backend == "rllib":
            try:
                import ray  # noqa: F401

                from train.rllib import train_rllib
            except ImportError as err:
                raise SystemExit(
                    f"--backend rllib needs Ray: pip install '.[ray]' ({err})"
                ) from None
            try:
                train_rllib(_train_args(ns.command, ns), ns.num_env_runners)
            except ValueError as err:
                raise SystemExit(f"python -m train {ns.command} --backend rllib: {err}") from None
            return 0
        train(_train_args(ns.command, ns))
        return 0
    if ns.command in EVAL_COMMANDS:
        return _run_eval(ns)
    if ns.command == "render":
        from train.video import render_policy

        frames = render_policy(
            ns.policy, ns.out, ns.seconds, ns.seed, ns.fps, trusted=ns.trust_pickle, task=ns.task
        )
        print(f"wrote {ns.out} ({frames} frames)")
        return 0
    if ns.command == "export":
        from train.export import export, summary

        print(summary(export(ns.policy, ns.out, ns.format)))
        return 0
    if ns.command == "demo":
        return _demo(ns)
    if ns.command == "sweep":
        return _sweep(ns)
    return _timing(ns)


def _demo(ns: argparse.Namespace) -> int:
    from train.evaluate import evaluate
    from train.policy import has_policy
    from train.ppo import run_record, train

    start = time.perf_counter()
    if ns.train_out is None:
        ns.train_out = Path("runs/demo/hover")
    # Until the hover criterion is met, or the config's budget runs out (--timesteps).
    run = train(_train_args(DEMO_CONFIG, ns, stop_on_criterion=True))
    trained = time.perf_counter() - start
    record = run_record(run)
    met = run_record(run).get("criterion_met_at_steps")
    tasks = ("hover", "square") if ns.square else ("hover",)
    # The criterion's best policy (selected on other seeds than the evaluation's).
    best = run / "best"
    evaluate(
        hover_policy=best if has_policy(best) else run,
        hover_residual_policy=None,
        waypoint_residual_policy=None,
        hover_ctbr_policy=None,
        waypoint_ctbr_policy=None,
        out=ns.out,
        hover_episodes=ns.episodes,
        square_episodes=ns.square_episodes,
        seed=ns.eval_seed,
        tasks=tasks,
        plots=not ns.no_plots,
    )
    total = time.perf_counter() - start
    outcome = f"met the hover criterion at {met:,} env steps" if met else "did not meet it"
    checks = record.get("criterion_eval_seconds", 0.0)
    print(
        f"demo ({ns.trainer} trainer): trained in {trained:.0f} s ({outcome}; "
        f"{checks:.0f} s of it the criterion's checks), evaluated in {total - trained:.0f} s, "
        f"{total:.0f} s in all"
    )
    return 0


def _timing(ns: argparse.Namespace) -> int:
    from train.ppo import run_record, train

    trainers = ns.trainers or [ns.trainer]
    out = ns.train_out or Path("runs/timing")
    rows: dict[str, list[dict]] = {t: [] for t in trainers}
    # Seed by seed, each trainer in turn, so a change in the machine's load hits all alike.
    for seed in ns.seeds:
        for trainer in trainers:
            ns.seed, ns.trainer = seed, trainer
            where = out / trainer / f"seed{seed}" if len(trainers) > 1 else out / f"seed{seed}"
            args = _train_args(ns.task, ns, stop_on_criterion=True, out=where)
            run = run_record(train(args))
            rows[trainer].append(run)
            print(
                f"{trainer} seed {seed}: criterion met at {run.get('criterion_met_at_steps')} "
                f"steps, {run['wall_seconds']:.1f} s with its checks "
                f"({run['train_seconds_without_eval']:.1f} s without)",
                flush=True,
            )
    for trainer, runs in rows.items():
        met = sum(1 for r in runs if r.get("criterion_met_at_steps"))
        print(f"{trainer}: median over {len(runs)} seeds ({met} met it): {_median_time(runs)}")
    if len(trainers) > 1:
        walls = {t: _median_wall(r) for t, r in rows.items()}
        first, *others = trainers
        for other in others:
            if walls[first] != float("inf") and walls[other] != float("inf"):
                print(f"median wall time {first} / {other}: {walls[first] / walls[other]:.2f}x")
    summary = {t: [_plain_run(r) for r in runs] for t, runs in rows.items()}
    out.mkdir(parents=True, exist_ok=True)
    (out / "timing.json").write_text(json.dumps(summary, indent=1) + "\n")
    return 0 if all(r.get("criterion_met_at_steps") for rs in rows.values() for r in rs) else 1


def _median_wall(rows: list[dict]) -> float:
    """Median wall time to the criterion, checks included; unmet seeds count as slowest."""
    inf = float("inf")
    return statistics.median_high(
        [float(r["wall_seconds"]) if r.get("criterion_met_at_steps") else inf for r in rows]
    )


def _plain_run(run: dict) -> dict:
    """The timing fields of a run record."""
    keys = ("criterion_met_at_steps", "wall_seconds", "train_seconds_without_eval")
    return {k: run.get(k) for k in (*keys, "criterion_eval_seconds", "env_steps", "args")}


def _median_time(rows: list[dict]) -> str:
    """The median over all seeds, a seed that never met the criterion counting as slowest
    (so it is "not met" unless more than half met it)."""
    inf = float("inf")

    def key(r: dict, field: str) -> float:
        return float(r[field]) if r.get("criterion_met_at_steps") else inf

    seconds = statistics.median_high([key(r, "train_seconds_without_eval") for r in rows])
    steps = statistics.median_high([key(r, "criterion_met_at_steps") for r in rows])
    wall = statistics.median_high([key(r, "wall_seconds") for r in rows])
    if seconds == inf:
        return "not met (at most half of the seeds met the criterion)"
    return (
        f"{seconds:.1f} s training ({wall:.1f} s with evaluations), {steps:,.0f} env steps "
        "(medians of each; the higher middle value for an even count)"
    )


if __name__ == "__main__":
    sys.exit(main())
