"""Env steps/s against N, log-log, one line per simulator and entry point:
``python -m benchmarks.plot [results.json] [out.png]`` (defaults under benchmarks/results).

One panel per (threads, substeps) configuration of the run; peers measured only with all
cores (crazyflow) appear in the 2-thread panels.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

STYLE = {
    "quad_gym VectorEnv": ("tab:blue", "-", "o"),
    "quad_gym SB3 VecEnv": ("tab:cyan", "-", "s"),
    "quad_gym Sim": ("tab:purple", "-", "^"),
    "l2f vector env": ("tab:orange", "--", "o"),
    "l2f SB3 VecEnv": ("tab:brown", "--", "s"),
    "l2f physics": ("tab:red", "--", "^"),
    "crazyflow vector env": ("tab:green", ":", "o"),
    "crazyflow physics": ("tab:olive", ":", "^"),
}


def plot(result: dict[str, Any], path: Path) -> Path:
    """Draw ``result["steps"]`` (the JSON of ``benchmarks.run``) into ``path`` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = result["steps"]
    threads = sorted({r["threads"] for r in rows if r["threads"] is not None})
    substeps = sorted({r["substeps"] for r in rows})
    if not rows:
        threads, substeps = [1], [1]
    fig, axes = plt.subplots(
        len(threads),
        len(substeps),
        figsize=(6.2 * len(substeps), 4.6 * len(threads)),
        squeeze=False,
        sharex=True,
        sharey=True,
    )
    for i, t in enumerate(threads):
        for j, s in enumerate(substeps):
            ax = axes[i][j]
            sims = [k for k in STYLE if any(r["sim"] == k for r in rows)]
            sims += sorted({r["sim"] for r in rows} - set(sims))
            for sim in sims:
                pts = sorted(
                    (r["n"], r["env_steps_per_s"])
                    for r in rows
                    if r["sim"] == sim and r["threads"] == t and r["substeps"] == s
                )
                if not pts:
                    continue
                color, ls, marker = STYLE.get(sim, (None, "-", "x"))
                ax.plot(*zip(*pts, strict=True), ls=ls, marker=marker, color=color, label=sim)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(True, which="both", alpha=0.3)
            shown = "default threads" if t == 0 else f"{t} thread{'s' * (t > 1)}"
            ax.set_title(f"{shown}, {s} physics substep{'s' * (s > 1)} / step")
            if i == len(threads) - 1:
                ax.set_xlabel("N (parallel environments)")
            if j == 0:
                ax.set_ylabel("env steps / s (100 Hz control)")
            ax.legend(fontsize=8, loc="lower right")
    m = result.get("machine", {})
    fig.suptitle(
        f"{m.get('cpu_model', '?')}, {m.get('usable_cpus', '?')} cpus, "
        f"load {result.get('load_start')} -> {result.get('load_end')}, "
        f"quad_gym {result.get('versions', {}).get('quad_gym')}, {result.get('started', '')}",
        fontsize=9,
    )
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> None:
    import json

    args = sys.argv[1:] if argv is None else argv
    here = Path(__file__).resolve().parent / "results"
    src = Path(args[0]) if args else here / "results.json"
    dst = Path(args[1]) if len(args) > 1 else src.with_name("steps_per_second.png")
    print(plot(json.loads(src.read_text()), dst))


if __name__ == "__main__":
    main()
