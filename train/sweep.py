"""Sweeps over seeds and hyperparameters with Ray Tune: ``python -m train sweep``.

::

    python -m train sweep hover_fast --seeds 0-9 --set ppo.learning_rate=[3.0e-4,1.0e-3]

runs one Tune trial per combination of a seed and the values of every ``--set`` key whose
value is a list (a grid; ``--set policy.net_arch=[[32,32]]`` sets a list-valued key to one
value), on whatever cluster ``ray.init`` finds, or on a local Ray when there is none. Each
trial is one run of the project's own trainer (``train.ppo.train``; the fast trainer by
default) with ``--stop-on-criterion``, then a final evaluation of the policy it saved on the
criterion's scenarios. Its policy directory goes to Tune's storage as the trial's
checkpoint, so the policies of trials on other nodes are there too.

Tune's fault tolerance restarts a trial whose process or node died (``--max-failures``
times, from the start of its training), and ``--resume --name NAME`` continues a sweep
whose driver stopped, re-running only the trials that had not finished.

The results table (:func:`summarize`, :func:`markdown`) has, per combination: how many
seeds met the criterion, with a 95% Wilson interval; the median and range of the training
time (seconds, the criterion's own checks excluded) and env steps to the criterion; and
the final success rate of each scenario, median and range over seeds and pooled over all
their episodes, with a 95% Wilson interval.
"""

from __future__ import annotations

import itertools
import json
import os
import re
import statistics
import time
from pathlib import Path
from typing import Any

# `train.sweep.wilson` still works; the interval is the evaluation's too.
from train.metrics import wilson

#: Default storage of sweeps: ``runs/sweeps/<name>``.
DEFAULT_STORAGE = Path("runs") / "sweeps"
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def parse_seeds(text: str) -> list[int]:
    """``"0-9"``, ``"0,3,5"`` or ``"0-2,7"`` -> a sorted list of distinct run seeds.

    Raises:
        ValueError: Not such a list of non-negative ints, or a range that runs backwards.
    """
    seeds: set[int] = set()
    for part in str(text).split(","):
        first, dash, last = part.strip().partition("-")
        try:
            lo = int(first)
            hi = int(last) if dash else lo
        except ValueError:
            raise ValueError(
                f"seeds: expected ranges and numbers like 0-9 or 0,3,5, got {text!r}"
            ) from None
        if lo < 0 or hi < lo:
            raise ValueError(f"seeds: expected 0 <= first <= last in {part.strip()!r}")
        seeds.update(range(lo, hi + 1))
    return sorted(seeds)


def _numbers(value: Any) -> Any:
    """YAML 1.1 reads ``3e-4`` as a string: such strings become floats (recursively)."""
    if isinstance(value, str) and _NUMBER.fullmatch(value.strip()):
        return float(value)
    if isinstance(value, list):
        return [_numbers(v) for v in value]
    if isinstance(value, dict):
        return {k: _numbers(v) for k, v in value.items()}
    return value


def _flatten(tree: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            out.update(_flatten(value, name + "."))
        else:
            out[name] = value
    return out


def _nest(flat: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in flat.items():
        node = out
        *parents, leaf = key.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return out


def grid(overrides: dict[str, Any]) -> tuple[dict[str, Any], dict[str, list[Any]]]:
    """Split ``--set`` overrides (a nested dict) into fixed keys and grid axes.

    Returns:
        ``(fixed, axes)``: ``fixed`` the nested overrides every trial gets, ``axes`` the
        dotted keys whose value was a list, each with its values.

    Raises:
        ValueError: A grid axis is an empty list.
    """
    fixed: dict[str, Any] = {}
    axes: dict[str, list[Any]] = {}
    for key, value in _flatten(_numbers(overrides)).items():
        if isinstance(value, list):
            if not value:
                raise ValueError(f"--set {key}: an empty list gives no trial; give values")
            axes[key] = value
        else:
            fixed[key] = value
    return _nest(fixed), axes


def combinations(seeds: list[int], axes: dict[str, list[Any]]) -> list[dict[str, Any]]:
    """Every trial's parameters: ``{"seed": s, <dotted key>: value, ...}``, seed last."""
    keys = list(axes)
    return [
        {**dict(zip(keys, values, strict=True)), "seed": seed}
        for values in itertools.product(*(axes[k] for k in keys))
        for seed in seeds
    ]


# ---------------------------------------------------------------------------- trials


def run_trial(params: dict[str, Any], setup: dict[str, Any], out: Path) -> dict[str, Any]:
    """One trial without Tune: train to the criterion, then evaluate the saved policy.

    Args:
        params: ``seed`` and the dotted keys of the grid (:func:`combinations`).
        setup: ``task``, ``trainer``, ``overrides`` (fixed, nested), ``timesteps``,
            ``num_envs``, ``threads`` (torch threads), ``final_episodes``.
        out: The run directory.

    Returns:
        The trial's metrics: ``met_at_steps`` (None: not met), ``wall_seconds`` (checks
        included), ``train_seconds`` (without them), ``env_steps``, and per criterion
        scenario ``success/<name>`` and ``episodes/<name>`` of the final evaluation.
    """
    from train.config import _merge
    from train.evaluate import check_criterion
    from train.policy import load_policy
    from train.ppo import TrainArgs, run_record, train

    grid_values = {k: v for k, v in params.items() if k != "seed"}
    overrides = _merge(setup.get("overrides") or {}, _nest(grid_values))
    args = TrainArgs(
        task=setup["task"],
        timesteps=setup.get("timesteps"),
        seed=int(params["seed"]),
        num_envs=setup.get("num_envs"),
        out=out,
        torch_threads=int(setup.get("threads", 1)),
        env_threads=1,
        stop_on_criterion=True,
        progress_bar=False,
        tensorboard=False,
        verbose=0,
        overrides=overrides,
        trainer=setup.get("trainer", "fast"),
    )
    run = train(args)
    record = run_record(run)
    policy = load_policy(run)
    spec = dict(policy.config.get("criterion") or {})
    spec.pop("confirm", None)
    if setup.get("final_episodes"):
        spec["episodes"] = int(setup["final_episodes"])
    final = check_criterion(policy, spec) if spec else {"success": {}}
    episodes = int(spec.get("episodes", 256))
    metrics: dict[str, Any] = {
        "seed": int(params["seed"]),
        "met_at_steps": record.get("criterion_met_at_steps"),
        "wall_seconds": record.get("wall_seconds"),
        "train_seconds": record.get("train_seconds_without_eval", record.get("wall_seconds")),
        "env_steps": record.get("env_steps"),
    }
    for name, rate in final["success"].items():
        metrics[f"success/{name}"] = float(rate)
        metrics[f"episodes/{name}"] = episodes
    return metrics


def _tune_trial(params: dict[str, Any], setup: dict[str, Any]) -> None:
    """The Tune function trainable: :func:`run_trial` in a fresh directory, its policy
    reported as the trial's checkpoint."""
    import tempfile

    from ray import tune

    record = {"pid": os.getpid(), "node": os.uname().nodename, "started": time.time()}
    marker = setup.get("pid_file")
    if marker:
        # Which process runs the trial (the fault-tolerance test kills it).
        Path(marker).parent.mkdir(parents=True, exist_ok=True)
        Path(f"{marker}.{os.getpid()}").write_text(json.dumps(record))
    with tempfile.TemporaryDirectory(prefix="quad_gym-trial-") as tmp:
        out = Path(tmp) / "run"
        metrics = run_trial(params, setup, out)
        tune.report(metrics, checkpoint=tune.Checkpoint.from_directory(out))


# --------------------------------------------------------------------------- sweeps


def sweep(
    task: str,
    seeds: list[int],
    overrides: dict[str, Any] | None = None,
    *,
    trainer: str = "fast",
    timesteps: int | None = None,
    num_envs: int | None = None,
    name: str | None = None,
    storage: str | Path = DEFAULT_STORAGE,
    resume: bool = False,
    cpus_per_trial: int = 1,
    max_failures: int = 2,
    final_episodes: int | None = None,
    address: str | None = None,
    num_cpus: int | None = None,
    verbose: bool = True,
    pid_file: str | Path | None = None,
) -> dict[str, Any]:
    """Run a sweep with Ray Tune and write its results table.

    Args:
        task: A config name or path (as for ``python -m train <task>``).
        seeds: Run seeds; every combination of the grid runs once per seed.
        overrides: ``--set`` as a nested dict; list values are grid axes (:func:`grid`).
        trainer: ``"fast"`` (default) or ``"sb3"``.
        timesteps: Env steps per trial, the budget if the criterion is not met (default:
            the config's).
        num_envs: Envs per trial (default: the config's).
        name: The experiment's name under ``storage`` (default ``<config>-<UTC time>``).
        storage: Tune's storage: a local directory, or on a cluster one every node
            reaches (a shared file system, ``s3://...``).
        resume: Continue the sweep ``storage/name`` (its unfinished and errored trials)
            with the arguments it was started with (saved in its ``sweep_setup.json``);
            this call's task, seeds, overrides and trial settings are then not used.
        cpus_per_trial: CPUs Tune reserves per trial (its torch threads).
        max_failures: Times Tune restarts a trial whose process or node died.
        final_episodes: Episodes per scenario of each trial's final evaluation (default:
            the criterion's).
        address: Ray address; None: the cluster ``ray.init`` finds, else a local Ray.
        num_cpus: CPUs of a local Ray (only when no cluster is running).
        verbose: Print Tune's progress and the table.
        pid_file: Each trial writes ``<pid_file>.<pid>`` (its pid and node) as it starts.

    Returns:
        ``{"trials": [...metrics...], "groups": [...]}`` (:func:`summarize`), also written
        to ``storage/name/sweep.json`` and as a table to ``sweep.md``.

    Raises:
        ValueError: No seeds, ``cpus_per_trial`` or ``max_failures`` out of range,
            ``resume`` without ``name`` or of a sweep that is not there.
    """
    import ray
    from ray import tune

    from train.config import load_config
    from train.ppo import TRAINERS

    if not seeds:
        raise ValueError("seeds: expected at least one seed, e.g. --seeds 0-9")
    if trainer not in TRAINERS:
        raise ValueError(f"trainer: expected one of {TRAINERS}, got {trainer!r}")
    if cpus_per_trial < 1:
        raise ValueError(f"cpus_per_trial: expected at least 1, got {cpus_per_trial}")
    if max_failures < 0:
        raise ValueError(f"max_failures: expected 0 or more, got {max_failures}")
    if resume and not name:
        raise ValueError("resume: give the name of the sweep to continue (--resume --name NAME)")
    storage = str(storage) if "://" in str(storage) else str(Path(storage).resolve())
    if resume:
        # The sweep goes on as it was started, whatever this call's other arguments.
        saved = _load_setup(f"{storage}/{name}")
        task, trainer, seeds = saved["task"], saved["trainer"], saved["seeds"]
        from train.config import _merge

        overrides = _merge(saved["fixed"], _nest(saved["axes"]))
        timesteps, num_envs = saved["timesteps"], saved["num_envs"]
        cpus_per_trial, final_episodes = saved["threads"], saved["final_episodes"]
    fixed, axes = grid(overrides or {})
    config = load_config(task, _merge_first(fixed, axes))
    if not config.get("criterion"):
        raise ValueError(
            f"task: {task!r} has no criterion, which a sweep's trials stop on and report; "
            "add a criterion section or pick a config with one"
        )
    name = name or f"{config['name']}-{time.strftime('%Y%m%d-%H%M%S', time.gmtime())}"
    setup = {
        "task": str(task),
        "trainer": trainer,
        "overrides": fixed,
        "timesteps": timesteps,
        "num_envs": num_envs,
        "threads": cpus_per_trial,
        "final_episodes": final_episodes,
        "pid_file": None if pid_file is None else str(Path(pid_file).resolve()),
    }
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"address": address, "log_to_driver": verbose}
        if num_cpus is not None:
            kwargs["num_cpus"] = num_cpus
        ray.init(**kwargs)
    trainable = tune.with_resources(
        tune.with_parameters(_tune_trial, setup=setup), {"cpu": cpus_per_trial}
    )
    path = f"{storage}/{name}"
    if resume:
        if not tune.Tuner.can_restore(path):
            raise ValueError(f"resume: no sweep to continue at {path}; check --name/--storage")
        tuner = tune.Tuner.restore(path, trainable=trainable, resume_errored=True)
    else:
        _save_setup(path, {**setup, "seeds": list(seeds), "fixed": fixed, "axes": axes})
        space: dict[str, Any] = {k: tune.grid_search(v) for k, v in axes.items()}
        space["seed"] = tune.grid_search(list(seeds))
        tuner = tune.Tuner(
            trainable,
            param_space=space,
            run_config=tune.RunConfig(
                name=name,
                storage_path=storage,
                failure_config=tune.FailureConfig(max_failures=max_failures),
                verbose=1 if verbose else 0,
            ),
        )
    started = time.perf_counter()
    results = tuner.fit()
    trials = []
    for result in results:
        if result.error is not None or not result.metrics:
            trials.append({"params": _params(result), "error": str(result.error)})
            continue
        trials.append({"params": _params(result), **_plain_metrics(result.metrics)})
    # Tune returns trials in the order they finished; the table lists them by the grid.
    trials.sort(key=_order)
    summary = summarize(trials, list(axes))
    summary["meta"] = {
        "task": str(task),
        "trainer": trainer,
        "seeds": list(seeds),
        "fixed": fixed,
        "axes": axes,
        "path": path,
        "seconds": round(time.perf_counter() - started, 1),
        "cluster_cpus": ray.cluster_resources().get("CPU"),
    }
    table = markdown(summary)
    if "://" not in path:
        Path(path).mkdir(parents=True, exist_ok=True)
        (Path(path) / "sweep.json").write_text(json.dumps(summary, indent=1) + "\n")
        (Path(path) / "sweep.md").write_text(table)
    if verbose:
        print(table)
        print(f"sweep {name}: {len(trials)} trials in {summary['meta']['seconds']:.0f} s; {path}")
    return summary


#: What a sweep saves of its arguments beside Tune's state, for ``resume``.
SETUP_FILE = "sweep_setup.json"


def _save_setup(path: str, setup: dict[str, Any]) -> None:
    if "://" in path:
        return
    Path(path).mkdir(parents=True, exist_ok=True)
    (Path(path) / SETUP_FILE).write_text(json.dumps(setup, indent=1) + "\n")


def _load_setup(path: str) -> dict[str, Any]:
    if "://" in path:
        raise ValueError(f"resume: continues sweeps in local or shared directories, not {path}")
    file = Path(path) / SETUP_FILE
    if not file.is_file():
        raise ValueError(
            f"resume: no sweep to continue at {path} (no {SETUP_FILE}); check --name/--storage"
        )
    return json.loads(file.read_text())


def _merge_first(fixed: dict[str, Any], axes: dict[str, list[Any]]) -> dict[str, Any]:
    """The overrides of the grid's first combination (to check the config's keys)."""
    from train.config import _merge

    return _merge(fixed, _nest({k: v[0] for k, v in axes.items()}))


def _order(trial: dict[str, Any]) -> tuple[str, int]:
    params = trial["params"]
    rest = {k: v for k, v in params.items() if k != "seed"}
    return json.dumps(rest, sort_keys=True), int(params.get("seed", 0))


def _params(result: Any) -> dict[str, Any]:
    config = dict(result.config or {})
    return {k: config[k] for k in sorted(config)}


def _plain_metrics(metrics: dict[str, Any]) -> dict[str, Any]:
    keep = ("seed", "met_at_steps", "wall_seconds", "train_seconds", "env_steps")
    out = {k: metrics.get(k) for k in keep}
    for key, value in metrics.items():
        if key.startswith(("success/", "episodes/")):
            out[key] = value
    return out


# --------------------------------------------------------------------------- table


def _spread(values: list[float]) -> dict[str, float] | None:
    if not values:
        return None
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def summarize(trials: list[dict[str, Any]], axes: list[str]) -> dict[str, Any]:
    """Group trials by their grid values (all seeds of a combination together).

    Args:
        trials: ``{"params": {...}, <metrics of run_trial>}``; a trial with ``"error"``
            counts as run but not met and has no final success.
        axes: The dotted keys of the grid.

    Returns:
        ``{"trials": trials, "groups": [...]}``: per group ``values`` (of the axes),
        ``trials``, ``met`` and ``met_ci`` (Wilson 95%), ``median_seconds_to_criterion``
        (an unmet seed counting as slowest: None when at most half met it),
        ``seconds_met`` and ``steps_met`` (median, min, max over the seeds that met it),
        and per scenario ``success``: the median and range over seeds, the pooled rate
        over their episodes and its Wilson 95% interval.
    """
    groups: dict[tuple, list[dict[str, Any]]] = {}
    for trial in trials:
        key = tuple(json.dumps(trial["params"].get(a)) for a in axes)
        groups.setdefault(key, []).append(trial)
    out = []
    for key, members in groups.items():
        met = [t for t in members if t.get("met_at_steps")]
        inf = float("inf")
        seconds = [float(t["train_seconds"]) if t.get("met_at_steps") else inf for t in members]
        median = statistics.median_high(seconds)
        scenarios = sorted({k[len("success/") :] for t in members for k in t if "success/" in k})
        success = {}
        for name in scenarios:
            rated = [t for t in members if f"success/{name}" in t]
            rates = [float(t[f"success/{name}"]) for t in rated]
            episodes = [int(t[f"episodes/{name}"]) for t in rated]
            wins = sum(round(r * n) for r, n in zip(rates, episodes, strict=True))
            total = sum(episodes)
            success[name] = {
                **_spread(rates),
                "pooled": wins / total,
                "pooled_ci": wilson(wins, total),
                "episodes": total,
            }
        out.append(
            {
                "values": {a: json.loads(k) for a, k in zip(axes, key, strict=True)},
                "trials": len(members),
                "met": len(met),
                "met_ci": wilson(len(met), len(members)),
                "errors": sum(1 for t in members if "error" in t),
                "median_seconds_to_criterion": None if median == inf else median,
                "seconds_met": _spread([float(t["train_seconds"]) for t in met]),
                "steps_met": _spread([float(t["met_at_steps"]) for t in met]),
                "success": success,
            }
        )
    return {"trials": trials, "groups": out}


def _range(spread: dict[str, float] | None, scale: float = 1.0, fmt: str = "{:.0f}") -> str:
    if spread is None:
        return "-"
    med, lo, hi = (fmt.format(spread[k] * scale) for k in ("median", "min", "max"))
    return f"{med} [{lo}, {hi}]"


def markdown(summary: dict[str, Any]) -> str:
    """The results table of :func:`summarize`, one row per combination of the grid."""
    lines = [
        "| combination | seeds met (95% CI) | median training s to criterion (unmet = slowest) "
        "| training s to criterion, met: median [min, max] | M env steps to it, met "
        "| final success: median [min, max]; pooled (95% CI) |",
        "|---|---|---|---|---|---|",
    ]
    for g in summary["groups"]:
        values = ", ".join(f"{k}={v}" for k, v in g["values"].items()) or "(config)"
        lo, hi = g["met_ci"]
        met = f"{g['met']}/{g['trials']} ({lo:.0%}-{hi:.0%})"
        if g["errors"]:
            met += f", {g['errors']} errored"
        median = g["median_seconds_to_criterion"]
        median_text = "not met" if median is None else f"{median:.0f}"
        success = "; ".join(
            f"{name} {_range(s, 100, '{:.1f}')}%; {s['pooled']:.1%} "
            f"({s['pooled_ci'][0]:.1%}-{s['pooled_ci'][1]:.1%}, {s['episodes']} ep.)"
            for name, s in g["success"].items()
        )
        lines.append(
            f"| {values} | {met} | {median_text} | {_range(g['seconds_met'])} "
            f"| {_range(g['steps_met'], 1e-6, '{:.2f}')} | {success or '-'} |"
        )
    return "\n".join(lines) + "\n"
