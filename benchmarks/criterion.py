"""The Rust criterion table: runs ``cargo bench -p quad-sim --bench physics`` and turns
``target/criterion/physics_<integrator>/<threads>t/<N>/new/*.json`` into
``criterion.md`` (physics steps/s = instances x substeps per second, from criterion's
median time per iteration)."""

from __future__ import annotations

import json
import os
import subprocess
import time
from pathlib import Path
from typing import Any


def parse(root: Path) -> list[dict[str, Any]]:
    """Rows ``{integrator, threads, n, median_s, physics_steps_per_s, ...}`` from the last
    criterion run under ``root/target/criterion``."""
    rows = []
    for bench in sorted((root / "target" / "criterion").glob("physics_*/*t/*/new/benchmark.json")):
        meta = json.loads(bench.read_text())
        est = json.loads((bench.parent / "estimates.json").read_text())
        elements = meta["throughput"]["Elements"]
        n = int(meta["value_str"])
        med = est["median"]["point_estimate"] * 1e-9
        lo = est["median"]["confidence_interval"]["lower_bound"] * 1e-9
        hi = est["median"]["confidence_interval"]["upper_bound"] * 1e-9
        rows.append(
            {
                "integrator": meta["group_id"].split("/")[-1],
                "threads": int(meta["function_id"].rstrip("t")),
                "n": n,
                "substeps": elements // n,
                "median_s": med,
                "median_ci_s": [lo, hi],
                "physics_steps_per_s": elements / med,
                "ns_per_physics_step": med / elements * 1e9,
                "measured": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(bench.stat().st_mtime)),
            }
        )
    rows.sort(key=lambda r: (r["integrator"], r["threads"], r["n"]))
    return rows


def markdown(rows: list[dict[str, Any]], load: list[float], machine: str) -> str:
    """The criterion table: one row per integrator and thread count, one column per N."""
    ns = sorted({r["n"] for r in rows})
    idx = {(r["integrator"], r["threads"], r["n"]): r for r in rows}
    lines = [
        "# Rust criterion: `cargo bench -p quad-sim --bench physics`",
        "",
        "`QuadBatch::step(10)` (10 physics steps per call, dt = 2 ms, rigid model, slightly",
        "off-hover commands), physics steps/s = N x 10 / criterion's median time per call",
        "(95% interval of the median in the JSON). Machine: " + machine + ";",
        f"load average (1, 5, 15 min) after the run: {load}. The machine is shared, so",
        "compare rows of one run only.",
        "",
    ]

    def per_thread_table(cell: Any) -> None:
        # One row per integrator and thread count; `cell(row)` formats a measured cell.
        lines.append("| integrator | threads | " + " | ".join(f"N = {n}" for n in ns) + " |")
        lines.append("|---|---|" + "---|" * len(ns))
        for integ in sorted({r["integrator"] for r in rows}):
            for threads in sorted({r["threads"] for r in rows}):
                cells = []
                for n in ns:
                    r = idx.get((integ, threads, n))
                    cells.append("-" if r is None else cell(r))
                lines.append(f"| {integ} | {threads} | " + " | ".join(cells) + " |")

    per_thread_table(lambda r: f"{r['physics_steps_per_s'] / 1e6:.1f} M/s")
    lines += ["", "Thread scaling (2 threads / 1 thread):", ""]
    lines.append("| integrator | " + " | ".join(f"N = {n}" for n in ns) + " |")
    lines.append("|---|" + "---|" * len(ns))
    for integ in sorted({r["integrator"] for r in rows}):
        cells = []
        for n in ns:
            a, b = idx.get((integ, 1, n)), idx.get((integ, 2, n))
            cells.append(
                "-"
                if a is None or b is None
                else f"{b['physics_steps_per_s'] / a['physics_steps_per_s']:.2f}x"
            )
        lines.append(f"| {integ} | " + " | ".join(cells) + " |")
    lines += ["", "ns per physics step (one core's view: x threads for CPU time):", ""]
    per_thread_table(lambda r: f"{r['ns_per_physics_step']:.1f}")
    return "\n".join(lines) + "\n"


def run(root: Path, out: Path, run_cargo: bool = True) -> dict[str, Any]:
    """Run the criterion bench (unless ``run_cargo`` is False), parse it and write
    ``out/criterion.md``; returns ``{"rows", "load", "returncode"}`` for the JSON."""
    from benchmarks.run import machine

    rc = None
    load_before = [round(x, 2) for x in os.getloadavg()]
    if run_cargo:
        r = subprocess.run(
            ["cargo", "bench", "-p", "quad-sim", "--bench", "physics"],
            cwd=root,
            capture_output=True,
            text=True,
        )
        rc = r.returncode
        if rc != 0:
            print(r.stderr[-2000:])
    rows = parse(root)
    load = [round(x, 2) for x in os.getloadavg()]
    m = machine()
    desc = f"{m.get('cpu_model')}, {m['usable_cpus']} usable cpus"
    out.mkdir(parents=True, exist_ok=True)
    if rows:
        (out / "criterion.md").write_text(markdown(rows, load, desc))
        print(f"  wrote {out / 'criterion.md'} ({len(rows)} rows)")
    return {"rows": rows, "load_before": load_before, "load_after": load, "returncode": rc}
