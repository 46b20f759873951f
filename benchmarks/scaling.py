"""Env-runner throughput of RLlib against the single-process path, in one run.

::

    python -m benchmarks.scaling [--num-envs 256] [--steps 64] [--repeats 3] [--out FILE]

Three ways to collect the same rollouts of the ``hover_fast`` recipe (policy inference on
one torch thread, the native env on one Rust thread, the policy interface and observation
normalisation), interleaved round by round so a change of the machine's load hits all:

* ``single process``: the fast trainer's rollout (``train.rollout.Stepper`` and the SB3
  policy network), no Ray;
* ``rllib K=1`` and ``rllib K=2``: ``sample()`` on K remote RLlib env runners in parallel,
  each holding one native ``Quad-v0`` VectorEnv of ``--num-envs`` instances.

Then one PPO iteration (sample + update) of each, for the end-to-end rate, and what
crosses the network per iteration: the serialized size of one env runner's sampled
episodes and of the module weights sent back. Writes JSON (``--out``) and prints a table.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import platform
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np


def _single_process(config: dict[str, Any], num_envs: int, steps: int) -> Any:
    """A function that collects ``steps`` x ``num_envs`` env steps as the fast trainer's
    rollout does and returns the seconds it took."""
    import torch
    from stable_baselines3 import PPO

    from train.policy import policy_kwargs
    from train.ppo import make_vec_env
    from train.rollout import Stepper as _Stepper

    venv = make_vec_env(config, num_envs, 0, num_threads=1)
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=1,
        batch_size=num_envs,
        policy_kwargs=policy_kwargs(config.get("policy", {})),
        device="cpu",
    )
    stepper = _Stepper(venv, config, float(config["ppo"]["gamma"]))
    obs = torch.as_tensor(stepper.reset())

    def run() -> tuple[float, float]:
        nonlocal obs
        start, cpu = time.perf_counter(), time.process_time()
        with torch.no_grad():
            for _ in range(steps):
                actions, _, _ = model.policy(obs)
                nxt, *_ = stepper.step(actions.numpy())
                obs = torch.as_tensor(nxt)
        return time.perf_counter() - start, time.process_time() - cpu

    return run


def _fast_iterations(num_envs: int, steps: int, iterations: int) -> dict[str, Any]:
    """``iterations`` PPO iterations of the fast trainer (one torch thread, one env
    thread): its end-to-end env steps per second."""
    import tempfile

    from train.ppo import TrainArgs, run_record, train

    with tempfile.TemporaryDirectory() as tmp:
        args = TrainArgs(
            task="hover_fast",
            timesteps=iterations * steps * num_envs,
            num_envs=num_envs,
            out=Path(tmp),
            torch_threads=1,
            env_threads=1,
            progress_bar=False,
            tensorboard=False,
            verbose=0,
            overrides={"ppo": {"n_steps": steps}},
            trainer="fast",
        )
        record = run_record(train(args))
    return {
        "seconds": round(record["wall_seconds"] / iterations, 3),
        "env_steps": steps * num_envs,
        "env_steps_per_second": record["env_steps_per_second"],
    }


def _sample(runner: Any, num_timesteps: int) -> tuple[float, int, int, float]:
    """On an env runner: seconds for ``num_timesteps`` env steps, the steps, the
    serialized bytes of the sampled episodes (what goes back to the driver) and the CPU
    seconds the runner's process spent sampling (the per-core cost, whatever the load)."""
    start, cpu = time.perf_counter(), time.process_time()
    episodes = runner.sample(num_timesteps=num_timesteps, explore=True)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    steps = sum(len(e) for e in episodes)
    return seconds, steps, len(pickle.dumps(episodes, protocol=5)), cpu


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark (see the module docstring)."""
    p = argparse.ArgumentParser(prog="python -m benchmarks.scaling", description=__doc__)
    p.add_argument("--num-envs", type=int, default=256, help="envs per env runner")
    p.add_argument("--steps", type=int, default=64, help="rollout steps per env and round")
    p.add_argument("--repeats", type=int, default=3, help="interleaved rounds")
    p.add_argument("--out", type=Path, default=Path("benchmarks/results/scaling.json"))
    ns = p.parse_args(argv)
    for name in ("num_envs", "steps", "repeats"):
        if getattr(ns, name) < 1:
            raise SystemExit(f"--{name.replace('_', '-')}: expected at least 1")

    import ray
    import torch

    from train.config import load_config
    from train.rllib import algorithm_config

    torch.set_num_threads(1)
    config = load_config("hover_fast")
    config.pop("fast", None)
    config["num_envs"] = ns.num_envs
    config["ppo"]["n_steps"] = ns.steps
    per_round = ns.steps * ns.num_envs
    # Logical CPUs for all three runners at once (1 + 2), one set idle while another samples.
    ray.init(address="local", num_cpus=3, include_dashboard=False, log_to_driver=False)
    single = _single_process(config, ns.num_envs, ns.steps)
    algos = {k: algorithm_config(config, 0, k).build_algo() for k in (1, 2)}
    rates: dict[str, list[float]] = {"single process": [], "rllib K=1": [], "rllib K=2": []}
    per_cpu: dict[str, list[float]] = {k: [] for k in rates}
    payload = {}
    for algo in algos.values():
        # Warm-up: the first sample builds the episodes and connectors.
        algo.env_runner_group.foreach_env_runner(
            lambda r: _sample(r, per_round), local_env_runner=False
        )
    single()
    for _ in range(ns.repeats):
        wall, cpu = single()
        rates["single process"].append(per_round / wall)
        per_cpu["single process"].append(per_round / cpu)
        for k, algo in algos.items():
            start = time.perf_counter()
            out = algo.env_runner_group.foreach_env_runner(
                lambda r: _sample(r, per_round), local_env_runner=False
            )
            wall = time.perf_counter() - start
            rates[f"rllib K={k}"].append(sum(o[1] for o in out) / wall)
            per_cpu[f"rllib K={k}"].append(sum(o[1] for o in out) / sum(o[3] for o in out))
            payload[k] = {
                "episode_bytes_per_runner": int(statistics.median(o[2] for o in out)),
                "steps_per_runner": int(statistics.median(o[1] for o in out)),
                "runner_seconds": [round(o[0], 3) for o in out],
                "runner_cpu_seconds": [round(o[3], 3) for o in out],
            }
    # One PPO iteration each (sample + update): the end-to-end rate.
    iteration = {}
    for k, algo in algos.items():
        algo.train()
        start = time.perf_counter()
        result = algo.train()
        wall = time.perf_counter() - start
        weights = algo.learner_group.get_weights()["default_policy"]
        params = int(sum(np.asarray(v).size for v in weights.values()))
        iteration[k] = {
            "seconds": round(wall, 3),
            "env_steps": int(result["env_runners"]["num_env_steps_sampled"]),
            "env_steps_per_second": round(result["env_runners"]["num_env_steps_sampled"] / wall, 1),
            "weights_bytes": len(pickle.dumps(weights, protocol=5)),
            "parameters": params,
        }
        algo.stop()
    ray.shutdown()
    iteration["single process"] = _fast_iterations(ns.num_envs, ns.steps, 3)
    summary = {
        "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
        "measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "num_envs_per_runner": ns.num_envs,
        "steps_per_round": ns.steps,
        "sample_env_steps_per_second": {k: statistics.median(v) for k, v in rates.items()},
        "sample_rounds": rates,
        "sample_env_steps_per_cpu_second": {k: statistics.median(v) for k, v in per_cpu.items()},
        "load_average": os.getloadavg(),
        "sample_payload": payload,
        "iteration": iteration,
    }
    ns.out.parent.mkdir(parents=True, exist_ok=True)
    ns.out.write_text(json.dumps(summary, indent=1) + "\n")
    base = summary["sample_env_steps_per_second"]["single process"]
    print(f"sampling {ns.num_envs} envs x {ns.steps} steps per runner, median of {ns.repeats}:")
    for name, rate in summary["sample_env_steps_per_second"].items():
        cpu = summary["sample_env_steps_per_cpu_second"][name]
        print(
            f"  {name:>15}: {rate:>10,.0f} env steps/s ({rate / base:.2f}x single process); "
            f"{cpu:,.0f} per CPU second"
        )
    for k, it in iteration.items():
        name = k if isinstance(k, str) else f"rllib K={k}"
        line = (
            f"  {name} PPO iteration: {it['seconds']:.2f} s for {it['env_steps']:,d} "
            f"steps ({it['env_steps_per_second']:,.0f}/s)"
        )
        if k in payload:
            line += (
                f"; weights {it['weights_bytes']:,d} B; episodes per runner "
                f"{payload[k]['episode_bytes_per_runner']:,d} B"
            )
        print(line)
    print(f"wrote {ns.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
