"""The benchmark suite: ``python -m benchmarks.run [--quick] [--out benchmarks/results]``.

Measures env steps/s and physics steps/s of quad_gym's entry points (native Gymnasium
VectorEnv, SB3 VecEnv, raw ``quad_gym.Sim``) and of the installed peer simulators
(``pip install .[bench]``: l2f, crazyflow) at 100 Hz control with random actions, for
N in {1, 16, 256, 4096, 65536}, the default thread count first (no ``num_threads``
argument, as a user's first ``gymnasium.make``), then 1 and 2 threads, 1 and 5 physics
substeps per control step; peak memory; SB3 PPO training frames/s; optionally the Rust
criterion table.
Prints tables and writes ``results.json`` and ``steps_per_second.png`` to ``--out``.
See benchmarks/README.md for the method and the meaning of every field.
"""

from __future__ import annotations

import argparse
import datetime
import gc
import itertools
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from benchmarks import criterion, peers
from benchmarks.ours import our_cases
from benchmarks.peers import Case, NotInstalled, Unsupported

DEFAULT_NS = (1, 16, 256, 4096, 65536)
#: Thread settings, in the order measured: 0 is the default (no ``num_threads`` argument).
DEFAULT_THREADS = (0, 1, 2)
DEFAULT_SUBSTEPS = (1, 5)
DEFAULT_TRAIN_NS = (16, 64, 256)
MEMORY_N = 1_000_000
ROOT = Path(__file__).resolve().parents[1]

#: (ours, peer) pairs whose ratios are reported: same entry point kind.
PAIRS = (
    ("quad_gym VectorEnv", "l2f vector env"),
    ("quad_gym SB3 VecEnv", "l2f SB3 VecEnv"),
    ("quad_gym Sim", "l2f physics"),
    ("quad_gym VectorEnv", "crazyflow vector env"),
    ("quad_gym Sim", "crazyflow physics"),
)


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m benchmarks.run", description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="N in {1, 256, 4096}, short blocks")
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    p.add_argument("--ns", type=int, nargs="+", help=f"batch sizes (default {DEFAULT_NS})")
    p.add_argument(
        "--threads",
        type=int,
        nargs="+",
        default=list(DEFAULT_THREADS),
        help="thread counts; 0 = the default, no num_threads argument (default: 0 1 2)",
    )
    p.add_argument("--substeps", type=int, nargs="+", default=list(DEFAULT_SUBSTEPS))
    p.add_argument("--repeats", type=int, default=5, help="timed repeats after warm-up")
    p.add_argument("--min-time", type=float, help="seconds per timed repeat (0.3; quick 0.05)")
    p.add_argument(
        "--peers", nargs="*", default=list(peers.PEERS), help="peers to run (none: --peers)"
    )
    p.add_argument("--no-ours", action="store_true", help="skip quad_gym's own cases")
    p.add_argument("--memory-n", type=int, default=MEMORY_N, help="N of the state memory probe")
    p.add_argument("--memory-ns", type=int, nargs="*", help="N of the per-case peak RSS probes")
    p.add_argument("--no-memory", action="store_true", help="skip the memory probes")
    p.add_argument("--train-ns", type=int, nargs="*", help=f"PPO batch sizes {DEFAULT_TRAIN_NS}")
    p.add_argument("--train-iters", type=int, help="timed PPO iterations (5; quick 2)")
    p.add_argument("--train-n-steps", type=int, default=128, help="PPO n_steps per env")
    p.add_argument("--no-train", action="store_true", help="skip the PPO throughput")
    p.add_argument(
        "--criterion",
        action="store_true",
        help="also run `cargo bench -p quad-sim --bench physics` and write criterion.md",
    )
    p.add_argument(
        "--criterion-parse-only",
        action="store_true",
        help="write criterion.md from the existing target/criterion without running cargo",
    )
    p.add_argument("--no-plot", action="store_true")
    p.add_argument(
        "--probe", nargs=4, metavar=("CASE", "N", "THREADS", "SUBSTEPS"), help=argparse.SUPPRESS
    )
    a = p.parse_args(argv)
    if a.ns is None:
        a.ns = [1, 256, 4096] if a.quick else list(DEFAULT_NS)
    if a.min_time is None:
        a.min_time = 0.05 if a.quick else 0.3
    if a.train_ns is None:
        a.train_ns = [16] if a.quick else list(DEFAULT_TRAIN_NS)
    if a.train_iters is None:
        a.train_iters = 2 if a.quick else 5
    if a.memory_ns is None:
        a.memory_ns = [4096] if a.quick else [1, 4096, 65536]
    return a


# ---------------------------------------------------------------------------------------
# machine, versions, load
# ---------------------------------------------------------------------------------------


def load() -> list[float]:
    """``os.getloadavg()``, rounded: 1, 5 and 15 minute load averages."""
    return [round(x, 2) for x in os.getloadavg()]


def machine() -> dict[str, Any]:
    info: dict[str, Any] = {
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "logical_cpus": os.cpu_count(),
        "usable_cpus": len(os.sched_getaffinity(0)),
    }
    try:
        text = Path("/proc/cpuinfo").read_text()
        models = [
            ln.split(":", 1)[1].strip() for ln in text.splitlines() if ln.startswith("model name")
        ]
        flags = next(
            (ln.split(":", 1)[1].split() for ln in text.splitlines() if ln.startswith("flags")), []
        )
        info["cpu_model"] = models[0] if models else platform.processor()
        info["simd"] = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f") if f in flags]
        cores = {
            ln.split(":", 1)[1].strip() for ln in text.splitlines() if ln.startswith("core id")
        }
        info["physical_cores_per_socket"] = len(cores) or None
    except OSError:
        info["cpu_model"] = platform.processor()
    try:
        mem = Path("/proc/meminfo").read_text().split("\n", 1)[0].split()
        info["mem_total_bytes"] = int(mem[1]) * 1024
    except (OSError, IndexError, ValueError):
        pass
    return info


def versions() -> dict[str, str | None]:
    v: dict[str, str | None] = {}
    for dist in ("quad_gym", "numpy", "gymnasium", "stable_baselines3", "torch"):
        v[dist] = peers.version(dist)
    try:
        import quad_gym

        v["quad_gym"] = quad_gym.__version__
    except Exception:
        pass
    for dists, _ in peers.PEERS.values():
        for d in dists:
            v[d] = peers.version(d)
    try:
        v["rustc"] = subprocess.run(
            ["rustc", "--version"], capture_output=True, text=True, check=True, timeout=30
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        v["rustc"] = None
    return v


# ---------------------------------------------------------------------------------------
# timing
# ---------------------------------------------------------------------------------------


def calibrate(case: Case, min_time: float) -> int:
    """Warm up ``case`` and return the control steps per timed repeat (>= 3) that take
    about ``min_time`` seconds."""
    case.run(2)
    k, t = 2, case.run(2)
    while t < min_time / 5 and k < (1 << 22):
        k *= 4
        t = case.run(k)
    return max(3, math.ceil(k * min_time / max(t, 1e-9)))


def builders_for(name: str, n: int, threads: int, substeps: int) -> list[peers.Builder]:
    if name == "ours":
        return our_cases(n, threads, substeps)
    return peers.PEERS[name][1](n, threads, substeps)


def build_group(
    sources: list[str], n: int, threads_list: list[int], substeps: int, skipped: list[dict]
) -> list[Case]:
    """Every case of one (N, substeps) group, all thread counts; failures go to ``skipped``."""
    cases = []
    for threads in threads_list:
        for src in sources:
            where = {"n": n, "threads": threads, "substeps": substeps}
            try:
                builders = builders_for(src, n, threads, substeps)
            except (NotInstalled, Unsupported) as e:
                skipped.append({"sim": src, **where, "reason": str(e)})
                continue
            for name, build in builders:
                try:
                    cases.append(build())
                except (NotInstalled, Unsupported) as e:
                    skipped.append({"sim": name, **where, "reason": str(e)})
                except Exception as e:  # a peer that breaks must not stop the suite
                    skipped.append(
                        {"sim": name, **where, "reason": f"{type(e).__name__}: {e}".strip()}
                    )
                    traceback.print_exc(limit=3, file=sys.stderr)
    return cases


def measure_group(cases: list[Case], repeats: int, min_time: float) -> list[dict[str, Any]]:
    """Calibrate every case, then time ``repeats`` rounds, each running every case once
    (interleaved, so load changes hit all cases alike)."""
    steps = {id(c): calibrate(c, min_time) for c in cases}
    times: dict[int, list[float]] = {id(c): [] for c in cases}
    cpu: dict[int, list[float]] = {id(c): [] for c in cases}
    loads = []
    for _ in range(repeats):
        loads.append(os.getloadavg()[0])
        for c in cases:
            w0, c0 = time.perf_counter(), time.process_time()
            times[id(c)].append(c.run(steps[id(c)]))
            cpu[id(c)].append((time.process_time() - c0) / (time.perf_counter() - w0))
    rows = []
    for c in cases:
        ts = times[id(c)]
        k = steps[id(c)]
        med = statistics.median(ts)
        env_rate = c.n * k / med
        q = sorted(ts)
        rows.append(
            {
                "sim": c.sim,
                "entry": c.entry,
                "n": c.n,
                "threads": c.threads,
                "substeps": c.substeps,
                "env_steps_per_s": env_rate,
                "physics_steps_per_s": env_rate * c.substeps,
                "us_per_control_step": 1e6 * med / k,
                "steps_per_repeat": k,
                "repeat_times_s": [round(t, 6) for t in ts],
                "spread": (q[-1] - q[0]) / med if med > 0 else None,
                "load_1m": round(statistics.median(loads), 2) if loads else None,
                "cpu_per_wall": round(statistics.median(cpu[id(c)]), 2),
                "note": c.note,
            }
        )
    return rows


def run_steps(args: argparse.Namespace, result: dict[str, Any]) -> None:
    sources = ([] if args.no_ours else ["ours"]) + [p for p in args.peers if p in peers.PEERS]
    result["peers"] = {}
    for name in args.peers:
        if name not in peers.PEERS:
            result["peers"][name] = {"available": False, "note": f"unknown peer {name!r}"}
            continue
        ok, note = peers.peer_status(name)
        result["peers"][name] = {"available": ok, "note": note}
        print(f"peer {name}: {note}", flush=True)
        if not ok:
            sources.remove(name)
    rows, skipped = result["steps"], result["skipped"]
    for substeps in args.substeps:
        for n in args.ns:
            t0 = time.perf_counter()
            cases = build_group(sources, n, args.threads, substeps, skipped)
            print(
                f"  N={n:>6} substeps={substeps}: {len(cases)} cases, load {load()[0]}",
                end="",
                flush=True,
            )
            try:
                rows.extend(measure_group(cases, args.repeats, args.min_time))
            finally:
                for c in cases:
                    try:
                        c.close()
                    except Exception:
                        pass
                del cases
                gc.collect()
            print(f" ({time.perf_counter() - t0:.1f} s)", flush=True)


# ---------------------------------------------------------------------------------------
# memory
# ---------------------------------------------------------------------------------------


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _maxrss_bytes() -> int:
    """Peak resident set size since start or the last :func:`_reset_peak`: ``VmHWM`` of
    /proc/self/status, else ``getrusage`` maxrss (which the reset does not always lower)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _reset_peak() -> bool:
    """Reset the kernel's peak-RSS mark to the current RSS (Linux >= 4.0), so a probe's
    peak is its own and not that of an earlier import; False where unsupported."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _baseline() -> tuple[int, int]:
    """Current RSS and the peak mark after resetting it (the latter falls back to the
    process peak where it cannot be reset)."""
    gc.collect()
    _reset_peak()
    return _rss_bytes(), _maxrss_bytes()


def probe(case_name: str, n: int, threads: int, substeps: int) -> dict[str, Any]:
    """Run in a child process: build one case (or a bare Sim/VecCore for ``"state"``),
    step it, and report its resident and peak memory above the post-import baseline."""
    import numpy as np

    import quad_gym

    out: dict[str, Any] = {"case": case_name, "n": n, "threads": threads, "substeps": substeps}
    if case_name == "state":
        base_rss, base_max = _baseline()
        sim = quad_gym.Sim(n=n, dt=0.002, num_threads=threads)
        sim.step(np.tile(sim.params.hover_speed() * np.array([1.0, -1, 1, -1]), (n, 1)))
        out["rss_delta_bytes"] = _rss_bytes() - base_rss
        out["peak_rss_delta_bytes"] = _maxrss_bytes() - base_max
        st = sim.get_state()
        out["state_array_bytes"] = int(sum(a.nbytes for a in st.values()))
        out["state_fields"] = {k: list(a.shape[1:]) for k, a in st.items()}
        return out
    src = "ours" if case_name.startswith("quad_gym") else case_name.split()[0]
    if src != "ours":
        peers.peer_status(src)  # import first so the baseline includes the library
    import gymnasium  # noqa: F401  (imported by the env cases; keep it out of the delta)

    if "SB3" in case_name:
        import stable_baselines3  # noqa: F401
    peers.POOL_BYTES = 0  # the smallest action pool (4 steps), subtracted below
    build = dict(builders_for(src, n, threads, substeps))[case_name]
    base_rss, base_max = _baseline()
    case = build()
    case.run(10)
    out["rss_delta_bytes"] = _rss_bytes() - base_rss - case.held_bytes
    out["peak_rss_delta_bytes"] = _maxrss_bytes() - base_max - case.held_bytes
    out["action_pool_bytes"] = case.held_bytes
    out["bytes_per_env"] = out["peak_rss_delta_bytes"] / n
    out["peak_reset"] = _reset_peak()
    return out


def run_probe(case_name: str, n: int, threads: int, substeps: int) -> dict[str, Any]:
    cmd = [
        sys.executable,
        "-m",
        "benchmarks.run",
        "--probe",
        case_name,
        str(n),
        str(threads),
        str(substeps),
    ]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=600)
    except subprocess.TimeoutExpired:
        return {"case": case_name, "n": n, "error": "timed out"}
    line = next((ln for ln in reversed(r.stdout.splitlines()) if ln.startswith("{")), None)
    if r.returncode != 0 or line is None:
        err = (r.stderr.strip().splitlines() or ["no output"])[-1]
        return {"case": case_name, "n": n, "error": err}
    return json.loads(line)


def run_memory(args: argparse.Namespace, result: dict[str, Any]) -> None:
    mem: dict[str, Any] = {"state": run_probe("state", args.memory_n, 1, 1)}
    s = mem["state"]
    if "rss_delta_bytes" in s:
        print(
            f"  state of N={args.memory_n}: {s['rss_delta_bytes'] / 2**20:.1f} MiB resident "
            f"({s['rss_delta_bytes'] / args.memory_n:.0f} B/env), peak "
            f"{s['peak_rss_delta_bytes'] / 2**20:.1f} MiB; exposed state arrays "
            f"{s['state_array_bytes'] / 2**20:.1f} MiB",
            flush=True,
        )
    else:
        print(f"  state probe failed: {s.get('error')}", flush=True)
    big = run_probe("quad_gym VectorEnv", args.memory_n, 1, 1)
    mem["vector_env_big"] = big
    if "peak_rss_delta_bytes" in big:
        print(f"  VectorEnv N={args.memory_n}: peak {big['peak_rss_delta_bytes'] / 2**20:.1f} MiB")
    else:
        print(f"  VectorEnv N={args.memory_n} probe failed: {big.get('error')}", flush=True)
    names = [] if args.no_ours else ["quad_gym Sim", "quad_gym VectorEnv", "quad_gym SB3 VecEnv"]
    if "l2f" in args.peers and result["peers"].get("l2f", {}).get("available"):
        names += ["l2f vector env", "l2f physics"]
    if "crazyflow" in args.peers and result["peers"].get("crazyflow", {}).get("available"):
        names += ["crazyflow vector env", "crazyflow physics"]
    cores = len(os.sched_getaffinity(0))
    mem["cases"] = []
    for n in args.memory_ns:
        for name in names:
            threads = cores if name.startswith("crazyflow") else 1
            r = run_probe(name, n, threads, 1)
            mem["cases"].append(r)
    result["memory"] = mem


# ---------------------------------------------------------------------------------------
# training throughput
# ---------------------------------------------------------------------------------------


def run_training(args: argparse.Namespace, result: dict[str, Any]) -> None:
    """SB3 PPO frames/s on ``quad_gym.sb3.QuadVecEnv`` (hover task, defaults: 100 Hz, 5
    substeps), per N and torch thread count; the median over timed iterations after one
    warm-up iteration."""
    try:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback

        from quad_gym import sb3
    except Exception as e:
        result["training_skipped"] = f"{type(e).__name__}: {e}"
        print(f"  training skipped: {result['training_skipped']}", flush=True)
        return

    class Clock(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.starts: list[float] = []
            self.ends: list[float] = []

        def _on_rollout_start(self) -> None:
            self.starts.append(time.perf_counter())

        def _on_rollout_end(self) -> None:
            self.ends.append(time.perf_counter())

        def _on_step(self) -> bool:
            return True

    rows = result["training"]
    n_steps = args.train_n_steps
    torch_default = torch.get_num_threads()
    for threads in args.threads:
        for n in args.train_ns:
            torch.set_num_threads(threads or torch_default)
            frames = n * n_steps
            batch = min(512, frames)
            env = sb3.QuadVecEnv(num_envs=n, **({"num_threads": threads} if threads else {}))
            model = PPO(
                "MlpPolicy",
                env,
                n_steps=n_steps,
                batch_size=batch,
                n_epochs=4,
                device="cpu",
                seed=0,
                verbose=0,
            )
            clock = Clock()
            iters = args.train_iters + 1
            t0 = time.perf_counter()
            model.learn(total_timesteps=iters * frames, callback=clock)
            t_end = time.perf_counter()
            env.close()
            starts = [*clock.starts, t_end]
            iter_times = [b - a for a, b in itertools.pairwise(starts[1:])]
            rollout_times = [b - a for a, b in zip(clock.starts[1:], clock.ends[1:], strict=True)]
            if not iter_times:  # only one iteration ran: report it
                iter_times = [starts[1] - starts[0]]
                rollout_times = [clock.ends[0] - clock.starts[0]]
            it = statistics.median(iter_times)
            ro = statistics.median(rollout_times)
            row = {
                "n": n,
                "torch_threads": threads,
                "env_threads": threads,
                "frames_per_iteration": frames,
                "ppo": {
                    "n_steps": n_steps,
                    "batch_size": batch,
                    "n_epochs": 4,
                    "policy": "MlpPolicy",
                },
                "timed_iterations": len(iter_times),
                "frames_per_s": frames / it,
                "rollout_frames_per_s": frames / ro,
                "update_s_per_iteration": it - ro,
                "iteration_times_s": [round(t, 4) for t in iter_times],
                "total_s": round(t_end - t0, 2),
                "load_1m": load()[0],
            }
            rows.append(row)
            print(
                f"  PPO N={n:>4} torch_threads={threads}: {row['frames_per_s']:,.0f} frames/s "
                f"(rollout {row['rollout_frames_per_s']:,.0f}/s), load {row['load_1m']}",
                flush=True,
            )


# ---------------------------------------------------------------------------------------
# ratios, targets, tables
# ---------------------------------------------------------------------------------------


def _index(rows: list[dict]) -> dict[tuple, dict]:
    return {(r["sim"], r["n"], r["threads"], r["substeps"]): r for r in rows}


def _round_ratio(a: dict, b: dict) -> float:
    """Median over rounds of per-round rate ratios a/b (robust to load drift)."""
    ra = [a["n"] * a["steps_per_repeat"] / t for t in a["repeat_times_s"]]
    rb = [b["n"] * b["steps_per_repeat"] / t for t in b["repeat_times_s"]]
    return statistics.median(x / y for x, y in zip(ra, rb, strict=False))


def compute_ratios(rows: list[dict]) -> list[dict]:
    idx = _index(rows)
    out = []
    for ours, peer in PAIRS:
        for (sim, n, threads, substeps), r in idx.items():
            if sim != ours:
                continue
            p = idx.get((peer, n, threads, substeps))
            if p is None:
                continue
            key = "env_steps_per_s"
            out.append(
                {
                    "ours": ours,
                    "peer": peer,
                    "n": n,
                    "threads": threads,
                    "substeps": substeps,
                    "ratio": r[key] / p[key],
                    "ratio_per_round_median": _round_ratio(r, p),
                }
            )
    return out


def _target(name: str, value: float | None, threshold: float, detail: str, unit: str = "") -> dict:
    met = None if value is None else value >= threshold
    return {
        "target": name,
        "value": value,
        "threshold": threshold,
        "unit": unit,
        "met": met,
        "detail": detail,
    }


def _conditions(idx: dict, n: int, threads: int, substeps: int, sims: Sequence[str]) -> str:
    """Load and CPU share of the rows behind a target, to judge how contended they were."""
    parts = []
    for sim in sims:
        r = idx.get((sim, n, threads, substeps))
        if r is not None and r.get("cpu_per_wall") is not None:
            parts.append(f"{sim} cpu/wall {r['cpu_per_wall']}")
    r = idx.get((sims[0], n, threads, substeps))
    if r is not None and r.get("load_1m") is not None:
        parts.append(f"load {r['load_1m']}")
    return ", ".join(parts)


def compute_targets(result: dict[str, Any]) -> list[dict]:
    rows = result["steps"]
    idx = _index(rows)
    ratios = {
        (r["ours"], r["peer"], r["n"], r["threads"], r["substeps"]): r for r in result["ratios"]
    }
    out = []
    for n, thr in ((4096, 10.0), (1, 3.0)):
        for threads in (0, 1, 2):
            r = ratios.get(("quad_gym VectorEnv", "l2f vector env", n, threads, 1))
            t = _target(
                f"N={n}, 100 Hz, 1 substep: VectorEnv / l2f env steps/s >= {thr:g}x "
                f"({thread_label(threads)})",
                None if r is None else r["ratio"],
                thr,
                "not measured (peer or entry point missing)"
                if r is None
                else f"per-round median ratio {r['ratio_per_round_median']:.2f}; "
                + _conditions(idx, n, threads, 1, ("quad_gym VectorEnv", "l2f vector env")),
                "x",
            )
            one = idx.get(("l2f vector env", n, 1, 1))
            two = idx.get(("l2f vector env", n, 2, 1))
            if threads == 2 and one and two and two["env_steps_per_s"] < one["env_steps_per_s"]:
                # A peer slower with 2 threads than with 1 was starved, not beaten.
                t["reliable"] = False
                t["detail"] += (
                    "; UNRELIABLE: l2f is slower with 2 threads than with 1 (OpenMP on a "
                    "shared machine), judge the 1-thread ratio"
                )
            out.append(t)
    for substeps in (1, 5):
        r = idx.get(("quad_gym Sim", 4096, 2, substeps))
        out.append(
            _target(
                f"raw physics N=4096, 2 threads, euler >= 100M physics steps/s "
                f"(quad_gym.Sim from Python, {substeps} substep{'s' * (substeps > 1)} per call)",
                None if r is None else r["physics_steps_per_s"],
                1e8,
                "not measured" if r is None else f"{r['us_per_control_step']:.1f} us per call",
                "steps/s",
            )
        )
    crit = result.get("criterion") or {}
    if crit.get("rows"):
        c = next(
            (
                x
                for x in crit["rows"]
                if x["integrator"] == "euler" and x["threads"] == 2 and x["n"] == 4096
            ),
            None,
        )
        out.append(
            _target(
                "raw physics N=4096, 2 threads, euler >= 100M physics steps/s (criterion, Rust)",
                None if c is None else c["physics_steps_per_s"],
                1e8,
                "criterion QuadBatch::step(10) median",
                "steps/s",
            )
        )
    for sim in ("quad_gym Sim", "quad_gym VectorEnv", "quad_gym SB3 VecEnv"):
        for n in sorted({r["n"] for r in rows if r["n"] >= 4096}):
            for substeps in sorted({r["substeps"] for r in rows}):
                a, b = idx.get((sim, n, 1, substeps)), idx.get((sim, n, 2, substeps))
                if a is None or b is None:
                    continue
                out.append(
                    _target(
                        f"thread scaling 1->2 >= 1.8x: {sim}, N={n}, {substeps} substeps",
                        _round_ratio(b, a),
                        1.8,
                        f"ratio of medians {b['env_steps_per_s'] / a['env_steps_per_s']:.2f}; "
                        f"cpu/wall {a.get('cpu_per_wall')} (1 thread) and "
                        f"{b.get('cpu_per_wall')} (2 threads), load {b.get('load_1m')}",
                        "x",
                    )
                )
    mem = result.get("memory", {})
    for key, label in (("state", "quad_gym.Sim"), ("vector_env_big", "VectorEnv (VecCore)")):
        m = mem.get(key, {})
        v = m.get("peak_rss_delta_bytes")
        out.append(
            {
                "target": f"memory of N={m.get('n', MEMORY_N):,} < 1 GiB: {label} "
                "(peak RSS above baseline)",
                "value": v,
                "threshold": 2**30,
                "unit": "bytes",
                "met": None if v is None else v < 2**30,
                "detail": m.get("error", f"resident after a step: {m.get('rss_delta_bytes')} B"),
            }
        )
    return out


def thread_label(threads: int | None) -> str:
    """A thread setting as the tables and targets print it (0: the default)."""
    if threads == 0:
        return "default threads"
    return f"{threads} thread{'s' * (threads != 1)}"


def fmt_rate(x: float | None) -> str:
    if x is None:
        return "-"
    for unit, f in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if x >= f:
            return f"{x / f:.3g}{unit}"
    return f"{x:.3g}"


def tables(result: dict[str, Any]) -> str:
    rows = result["steps"]
    lines = []
    ns = sorted({r["n"] for r in rows})
    order = [
        "quad_gym VectorEnv",
        "quad_gym SB3 VecEnv",
        "quad_gym Sim",
        "l2f vector env",
        "l2f SB3 VecEnv",
        "l2f physics",
        "crazyflow vector env",
        "crazyflow physics",
    ]
    idx = _index(rows)
    for substeps in sorted({r["substeps"] for r in rows}):
        for metric, label in (
            ("env_steps_per_s", "env steps/s"),
            ("physics_steps_per_s", "physics steps/s"),
        ):
            lines.append(
                f"\n{label}, 100 Hz control, {substeps} physics substep(s) per control step"
            )
            lines.append(
                f"{'simulator / entry point':<24}{'thr':>4}" + "".join(f"{n:>10}" for n in ns)
            )
            sims = [s for s in order if any(r["sim"] == s for r in rows)]
            sims += sorted({r["sim"] for r in rows} - set(sims))
            for sim in sims:
                for threads in sorted(
                    {r["threads"] for r in rows if r["sim"] == sim},
                    key=lambda t: (t is None, t or 0),
                ):
                    cells = [idx.get((sim, n, threads, substeps)) for n in ns]
                    if not any(cells):
                        continue
                    shown = "def" if threads == 0 else str(threads)
                    lines.append(
                        f"{sim:<24}{shown:>4}"
                        + "".join(f"{fmt_rate(c[metric] if c else None):>10}" for c in cells)
                    )
    starved = [r for r in rows if r["threads"] == 1 and r.get("cpu_per_wall", 1.0) < 0.8]
    if starved:
        lines.append(
            f"\nnote: {len(starved)} of {sum(r['threads'] == 1 for r in rows)} 1-thread cases got "
            "less than 0.8 of a core (cpu_per_wall): the machine was shared during this run"
        )
    if result["ratios"]:
        lines.append("\nratios ours / peer (env steps/s, same run; per-round median in brackets)")
        for r in result["ratios"]:
            lines.append(
                f"  {r['ours']:<20} / {r['peer']:<21} N={r['n']:>6} thr={r['threads']} "
                f"sub={r['substeps']}: {r['ratio']:8.2f}x [{r['ratio_per_round_median']:.2f}]"
            )
    if result.get("skipped"):
        seen = set()
        lines.append("\nskipped")
        for s in result["skipped"]:
            key = (s["sim"], s["reason"])
            if key not in seen:
                seen.add(key)
                lines.append(f"  {s['sim']}: {s['reason']}")
    if result.get("training"):
        lines.append("\nSB3 PPO on quad_gym.sb3.QuadVecEnv (hover, 100 Hz, 5 substeps)")
        lines.append(
            f"{'N':>6}{'torch thr':>10}{'frames/s':>12}{'rollout/s':>12}{'update s/it':>12}"
        )
        for r in result["training"]:
            lines.append(
                f"{r['n']:>6}{r['torch_threads']:>10}{r['frames_per_s']:>12,.0f}"
                f"{r['rollout_frames_per_s']:>12,.0f}{r['update_s_per_iteration']:>12.3f}"
            )
    if result.get("targets"):
        lines.append("\ntargets")
        for t in result["targets"]:
            mark = {True: "MET   ", False: "MISSED", None: "n/a   "}[t["met"]]
            if t.get("reliable") is False:
                mark = mark.strip() + "?" + " " * (5 - len(mark.strip()))
            v = t["value"]
            vs = "-" if v is None else (f"{v:.2f}x" if t["unit"] == "x" else fmt_rate(v))
            lines.append(f"  {mark} {t['target']}: {vs} ({t['detail']})")
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------
# main
# ---------------------------------------------------------------------------------------


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    args = parse_args(argv)
    if args.probe:
        name, n, threads, substeps = args.probe
        print(json.dumps(probe(name, int(n), int(threads), int(substeps))))
        return {}
    t_start = time.perf_counter()
    result: dict[str, Any] = {
        "schema": 1,
        "command": "python -m benchmarks.run " + " ".join(sys.argv[1:] if argv is None else argv),
        "started": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine(),
        "versions": versions(),
        "load_start": load(),
        "config": {
            "control_hz": peers.CONTROL_HZ,
            "ns": args.ns,
            "threads": args.threads,
            "substeps": args.substeps,
            "repeats": args.repeats,
            "min_time_s": args.min_time,
            "actions": "uniform random in [-1, 1]^4 (envs; Sim: mapped to rad/s), pre-generated",
            "statistic": "median of the timed repeats after warm-up and calibration",
        },
        "steps": [],
        "skipped": [],
        "training": [],
    }
    m = result["machine"]
    print(
        f"{m.get('cpu_model')}, {m['usable_cpus']} usable cpus, load {result['load_start']}",
        flush=True,
    )
    print("steps/s:", flush=True)
    run_steps(args, result)
    result["ratios"] = compute_ratios(result["steps"])
    if not args.no_memory:
        print("memory:", flush=True)
        run_memory(args, result)
    if not args.no_train:
        print("training:", flush=True)
        run_training(args, result)
    if args.criterion or args.criterion_parse_only:
        print("criterion:", flush=True)
        result["criterion"] = criterion.run(ROOT, args.out, run_cargo=not args.criterion_parse_only)
    result["targets"] = compute_targets(result)
    result["load_end"] = load()
    result["peak_rss_bytes"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    result["duration_s"] = round(time.perf_counter() - t_start, 1)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(result, indent=1) + "\n")
    print(tables(result))
    print(f"\nload start {result['load_start']} end {result['load_end']}")
    print(f"wrote {args.out / 'results.json'}")
    if not args.no_plot:
        from benchmarks import plot

        png = plot.plot(result, args.out / "steps_per_second.png")
        print(f"wrote {png}")
    return result


if __name__ == "__main__":
    main()
