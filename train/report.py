"""Markdown tables and PNG plots of :func:`train.evaluate.evaluate` results (it imports
this module; this one reads only :mod:`train.metrics`)."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np

from train.controllers import CONTROL_DT
from train.metrics import CORNER_RADIUS, HOVER_RADIUS, Flight, alive_mask, path_distance

_COLUMNS = (
    ("success", "success_rate", lambda v: f"{100 * v:.1f}%"),
    ("crash", "crash_rate", lambda v: f"{100 * v:.1f}%"),
    ("final err (cm)", "final_error_m", lambda v: f"{100 * v:.1f}"),
    ("final p95 (cm)", "final_error_p95_m", lambda v: f"{100 * v:.1f}"),
    ("RMS err (cm)", "rms_error_m", lambda v: f"{100 * v:.1f}"),
    ("time to reach (s)", "time_to_reach_s", lambda v: f"{v:.2f}"),
    ("effort", "motor_effort", lambda v: f"{v:.3f}"),
)
_HOVER_COLUMNS = (("time to settle (s)", "settling_time_s", lambda v: f"{v:.2f}"),)
_SQUARE_COLUMNS = (("max corner err (cm)", "max_corner_error_m", lambda v: f"{100 * v:.1f}"),)


def markdown(results: dict[str, Any], meta: dict[str, Any]) -> str:
    """The results as markdown tables, one per task."""
    lines = []
    notes = {
        "hover": (
            f"Hover at (0, 0, 2) for 5 s, {meta['hover_episodes']} episodes per scenario. "
            f"Success: no crash and final error < {100 * meta['hover_radius_m']:.0f} cm. "
            "Errors are medians over episodes without a crash; time to reach: first time "
            "within 10 cm; time to settle: the time from which it stays within "
            f"{100 * meta['hover_radius_m']:.0f} cm, over the episodes that do."
        ),
        "square": (
            f"The paper's square (1 m, 17 s), {meta['square_episodes']} flights per scenario. "
            f"Success: no crash and every corner passed within "
            f"{100 * meta['corner_radius_m']:.0f} cm, in order. Final error: to the last "
            "corner; RMS error: distance to the square's path; time to reach: first time "
            "within 10 cm of the last corner."
        ),
    }
    for task, scenarios in results.items():
        columns = _COLUMNS + (_SQUARE_COLUMNS if task == "square" else _HOVER_COLUMNS)
        lines += [f"## {task}", "", notes.get(task, ""), ""]
        lines.append("| scenario | controller | " + " | ".join(c[0] for c in columns) + " |")
        lines.append("|---|---|" + "---:|" * len(columns))
        for scenario, by_ctrl in scenarios.items():
            for name, m in by_ctrl.items():
                values = [m.get(key, np.nan) for _, key, _ in columns]
                cells = [
                    fmt(v) if np.isfinite(v) else "-"
                    for v, (_, _, fmt) in zip(values, columns, strict=True)
                ]
                lines.append(f"| {scenario} | {name} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(
        "Motor effort: mean (w / w_hover)^2 over motors and time (1 = nominal hover). "
        f"Seed {meta['seed']}; {meta['seconds']} s."
    )
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------- plots


def plot(flights: dict[str, dict[str, dict[str, Flight]]], out: Path) -> None:
    """``square_3d.png`` (one 3D panel per controller) and ``error_vs_time.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from quad_gym.baselines import get_pattern

    if "square" in flights:
        pat = get_pattern("square")
        path = np.vstack([pat.start, pat.waypoints])
        square = flights["square"]
        names = list(square["nominal"])
        fig = plt.figure(figsize=(5 * len(names), 5))
        shown = [s for s in ("nominal", "wind 2 + mass +-20%") if s in square]
        for i, name in enumerate(names):
            ax = fig.add_subplot(1, len(names), i + 1, projection="3d")
            ax.plot(*path.T, "k--", lw=1, label="square")
            for scenario, color in zip(shown, ("tab:blue", "tab:red"), strict=False):
                flight = square[scenario][name]
                for j in range(min(3, flight.position.shape[1])):
                    p = flight.position[: flight.end[j] + 1, j]
                    ax.plot(*p.T, color=color, lw=1, label=scenario if j == 0 else None)
            ax.set_title(name)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.set_zlabel("z (m)")
            ax.set_xlim(-0.5, 1.5)
            ax.set_ylim(-0.5, 1.5)
            ax.set_zlim(0.0, 2.0)
            ax.legend(loc="upper left", fontsize=8)
        fig.tight_layout()
        fig.savefig(out / "square_3d.png", dpi=110)
        plt.close(fig)

    panels = [
        (task, scenario)
        for task, scenario in (("hover", "offsets + wind 2"), ("square", "wind 2 + mass +-20%"))
        if task in flights and scenario in flights[task]
    ]
    if not panels:
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    for ax, (task, scenario) in zip(axes[0], panels, strict=True):
        for name, flight in flights[task][scenario].items():
            if task == "hover":
                dist = np.linalg.norm(flight.position - flight.target, axis=-1)
            else:
                pat = get_pattern(task)
                path = np.vstack([pat.start, pat.waypoints])
                dist = path_distance(flight.position.astype(np.float64), path)
            dist = np.where(alive_mask(flight), dist, np.nan)
            t = np.arange(dist.shape[0]) * CONTROL_DT
            with warnings.catch_warnings():
                # Steps after every episode ended (all NaN) stay blank in the plot.
                warnings.simplefilter("ignore", RuntimeWarning)
                med = np.nanmedian(dist, axis=1)
                lo, hi = np.nanpercentile(dist, [10, 90], axis=1)
            (line,) = ax.plot(t, med, label=name)
            ax.fill_between(t, lo, hi, color=line.get_color(), alpha=0.2)
        ax.set_yscale("log")
        ax.set_xlabel("time (s)")
        ylabel = "distance to target (m)" if task == "hover" else "distance to the square (m)"
        ax.set_ylabel(ylabel)
        ax.set_title(f"{task}: {scenario} (median, 10-90%)")
        ax.axhline(HOVER_RADIUS if task == "hover" else CORNER_RADIUS, color="k", ls=":", lw=1)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "error_vs_time.png", dpi=110)
    plt.close(fig)
