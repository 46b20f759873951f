"""Where one step's time goes at N = 1: ``python -m benchmarks.per_step [--repeats 7]``.

Each entry point at default settings (no ``num_threads``), 100 Hz control, 5 physics
substeps (the env default), hover task, zero actions, beside the native call it makes
(``VecCore.step`` with the same configuration): the difference is the Python wrapper's
time. Interleaved repeats, median per case; prints a table and writes ``per_step.json`` to
``--out``. See benchmarks/README.md ("Per-step cost at N = 1").
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def cases(realism: bool = False) -> dict[str, Callable[[], Any]]:
    """One step function per entry point (N = 1, default threads), built and reset."""
    import gymnasium as gym

    import quad_gym
    from quad_gym import _native
    from quad_gym.sb3 import QuadVecEnv

    extra: dict[str, Any] = (
        {"wind_speed": [0.0, 2.0], "gust_std": 0.3, "obs_noise": 0.01, "action_delay": 2}
        if realism
        else {}
    )
    out: dict[str, Callable[[], Any]] = {}
    core = _native.VecCore(1, extra, "next_step")
    core.reset(seed=0)
    zeros = np.zeros((1, 4), np.float32)
    out["native VecCore.step"] = lambda: core.step(zeros)

    venv = gym.make_vec("Quad-v0", num_envs=1, vectorization_mode="vector_entry_point", **extra)
    venv.reset(seed=0)
    out["VectorEnv.step"] = lambda: venv.step(zeros)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = gym.make("Quad-v0", **extra)
    env.reset(seed=0)
    single = np.zeros(4, np.float32)

    def env_step() -> None:
        _, _, terminated, truncated, _ = env.step(single)
        if terminated or truncated:
            env.reset()

    out["gym.make Env.step"] = env_step

    sb3 = QuadVecEnv(num_envs=1, **extra)
    sb3.seed(0)
    sb3.reset()
    out["SB3 QuadVecEnv.step"] = lambda: sb3.step(zeros)

    sim = quad_gym.Sim(n=1)
    hover = np.tile(sim.params.hover_speeds(), (1, 1))
    out["Sim.step (5 substeps)"] = lambda: sim.step(hover, 5)
    return out


def measure(steps: dict[str, Callable[[], Any]], repeats: int, calls: int) -> dict[str, float]:
    """Median microseconds per call of each case over interleaved repeats."""
    for step in steps.values():
        for _ in range(200):
            step()
    times: dict[str, list[float]] = {name: [] for name in steps}
    for _ in range(repeats):
        for name, step in steps.items():
            t0 = time.perf_counter()
            for _ in range(calls):
                step()
            times[name].append((time.perf_counter() - t0) / calls * 1e6)
    return {name: statistics.median(ts) for name, ts in times.items()}


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    p = argparse.ArgumentParser(prog="python -m benchmarks.per_step", description=__doc__)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--calls", type=int, default=20_000, help="calls per timed repeat")
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = p.parse_args(argv)
    result: dict[str, Any] = {"repeats": args.repeats, "calls": args.calls}
    for label, realism in (("plain", False), ("realism", True)):
        us = measure(cases(realism), args.repeats, args.calls)
        native = us["native VecCore.step"]
        result[label] = us
        print(f"\nN = 1, {label} (median us per call over {args.repeats} interleaved repeats)")
        print(f"{'entry point':<26}{'us/call':>9}{'native':>9}{'python':>9}")
        for name, value in us.items():
            own = name.startswith("native") or name.startswith("Sim")
            py = 0.0 if own else value - native
            print(f"{name:<26}{value:>9.2f}{(value if own else native):>9.2f}{py:>9.2f}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "per_step.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


if __name__ == "__main__":
    main()
