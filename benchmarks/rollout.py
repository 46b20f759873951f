"""The fast trainer's rollouts, numpy stepper against the native collector, in one run.

::

    python -m benchmarks.rollout [--task hover_fast] [--num-envs 256] [--steps 64]
        [--repeats 7] [--threads 2] [--out FILE]

Both collect the same ``--steps`` x ``--num-envs`` rollout of the task's fast recipe with
the native learner's policy on ``--threads`` threads and the env on one:
``train.rollout.PythonRollout`` (the interface and normalisation in numpy, one Python
round trip per step) and ``train.rollout.NativeRollout`` (``quad_gym._native.Collector``,
the whole rollout in Rust). Rounds alternate the two, so a change of the machine's load
hits both; the medians of the rounds are reported in microseconds per env step. Writes
JSON (``--out``) and prints a table.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time
from pathlib import Path
from typing import Any


def _rollouts(task: str, num_envs: int, steps: int, threads: int) -> dict[str, Any]:
    import torch
    from stable_baselines3 import PPO

    from train.fast import fast_config
    from train.native import NativeLearner
    from train.policy import policy_kwargs
    from train.ppo import make_vec_env
    from train.rollout import NativeRollout, PythonRollout

    config = fast_config(task)
    gamma, lam = float(config["ppo"]["gamma"]), float(config["ppo"].get("gae_lambda", 0.95))
    torch.set_num_threads(1)
    out = {}
    for name in ("python", "native"):
        venv = make_vec_env(config, num_envs, 0, num_threads=1)
        kwargs = policy_kwargs(config.get("policy", {}))
        model = PPO("MlpPolicy", venv, n_steps=1, batch_size=num_envs, policy_kwargs=kwargs)
        learner = NativeLearner(model.policy, num_threads=threads)
        if name == "python":
            rollout = PythonRollout(venv, config, model.policy, learner, steps, gamma, lam, 0)
        else:
            rollout = NativeRollout(venv, config, learner, steps, gamma, lam, 0)
        rollout.reset()
        rollout.collect()  # warm-up
        out[name] = rollout
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark (see the module docstring)."""
    p = argparse.ArgumentParser(prog="python -m benchmarks.rollout", description=__doc__)
    p.add_argument("--task", default="hover_fast", help="fast-trainer config")
    p.add_argument("--num-envs", type=int, default=256)
    p.add_argument("--steps", type=int, default=64, help="rollout steps per env")
    p.add_argument("--repeats", type=int, default=7, help="alternating rounds")
    p.add_argument("--threads", type=int, default=2, help="learner threads")
    p.add_argument("--out", type=Path, default=Path("benchmarks/results/rollout.json"))
    ns = p.parse_args(argv)
    for name in ("num_envs", "steps", "repeats", "threads"):
        if getattr(ns, name) < 1:
            p.error(f"--{name.replace('_', '-')}: expected at least 1")
    rollouts = _rollouts(ns.task, ns.num_envs, ns.steps, ns.threads)
    rows = ns.num_envs * ns.steps
    times: dict[str, list[float]] = {k: [] for k in rollouts}
    for _ in range(ns.repeats):
        for name, rollout in rollouts.items():
            start = time.perf_counter()
            rollout.collect()
            times[name].append((time.perf_counter() - start) / rows * 1e6)
    median = {k: statistics.median(v) for k, v in times.items()}
    result = {
        "machine": f"{platform.processor() or platform.machine()}, {platform.node()}",
        "task": ns.task,
        "num_envs": ns.num_envs,
        "steps": ns.steps,
        "threads": ns.threads,
        "us_per_env_step": {k: [round(x, 3) for x in v] for k, v in times.items()},
        "median_us_per_env_step": {k: round(v, 3) for k, v in median.items()},
        "speedup": round(median["python"] / median["native"], 2),
    }
    ns.out.parent.mkdir(parents=True, exist_ok=True)
    ns.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{'rollout':<8} {'median us/env step':>20}  rounds")
    for name, values in times.items():
        rounds = " ".join(f"{x:.2f}" for x in values)
        print(f"{name:<8} {median[name]:>20.3f}  {rounds}")
    print(f"native is {result['speedup']:.2f}x faster; written to {ns.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
