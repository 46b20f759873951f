"""Metrics of recorded flights: what :func:`train.evaluate.fly` records
(:class:`Flight`), and success, errors, time to reach and effort per episode.

:func:`hover_metrics` and :func:`square_metrics` summarise a flight as the evaluation's
tables and the training criterion read it; :mod:`train.report` plots flights.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from train.controllers import CONTROL_DT

#: Hover success: no crash and the final distance to the target below this, m.
HOVER_RADIUS = 0.05
#: Square success: no crash and every corner passed within this distance, m.
CORNER_RADIUS = 0.10


@dataclass
class Flight:
    """Recorded flights of one controller in one scenario (n episodes, T steps).

    Attributes:
        position: World positions at steps 0..T, m, (T + 1, n, 3).
        target: The env's current target at steps 0..T, m, (T + 1, n, 3).
        motor_speeds: Commanded motor speeds actually applied, rad/s, (T, n, 4).
        end: Number of steps each episode ran before it ended (T if it never ended).
        crashed: The episode ended by the env's termination, (n,).
        w_hover: Nominal hover speed, rad/s (for the effort metric).
    """

    position: np.ndarray
    target: np.ndarray
    motor_speeds: np.ndarray
    end: np.ndarray
    crashed: np.ndarray
    w_hover: float
    groups: list[str] = field(default_factory=list)


def alive_mask(flight: Flight) -> np.ndarray:
    """(T + 1, n) True while an episode is running (steps 0..end)."""
    steps = np.arange(flight.position.shape[0])[:, None]
    return steps <= flight.end[None, :]


def _effort(flight: Flight) -> np.ndarray:
    """Per episode: mean over motors and live steps of (w / w_hover)^2."""
    alive = alive_mask(flight)[1:]
    ratio = (flight.motor_speeds.astype(np.float64) / flight.w_hover) ** 2
    per_step = ratio.mean(axis=-1)
    return (per_step * alive).sum(axis=0) / np.maximum(alive.sum(axis=0), 1)


def _finite_median(values: np.ndarray) -> float:
    """The median of the finite ``values`` (nan if none)."""
    values = values[np.isfinite(values)]
    return float(np.median(values)) if values.size else float("nan")


def _summary(
    success: np.ndarray,
    crashed: np.ndarray,
    final: np.ndarray,
    rms: np.ndarray,
    reach: np.ndarray,
    effort: np.ndarray,
    extra: dict[str, float] | None = None,
) -> dict[str, float]:
    ok = ~crashed

    def mean(values: np.ndarray) -> float:
        values = values[np.isfinite(values)]
        return float(values.mean()) if values.size else float("nan")

    out = {
        "episodes": int(success.size),
        "success_rate": float(success.mean()),
        "crash_rate": float(crashed.mean()),
        "final_error_m": _finite_median(final[ok]),
        "final_error_p95_m": float(np.percentile(final[ok], 95)) if ok.any() else float("nan"),
        "rms_error_m": _finite_median(rms[ok]),
        "time_to_reach_s": _finite_median(reach[ok]),
        "reached_rate": float(np.isfinite(reach).mean()),
        "motor_effort": mean(effort[ok]),
    }
    out.update(extra or {})
    return out


def hover_metrics(flight: Flight, radius: float = HOVER_RADIUS) -> dict[str, float]:
    """Success (no crash, final distance < ``radius``), errors, time to reach 0.1 m, time
    to settle within ``radius``.

    Final error: distance at the last step; RMS error: over the whole episode; time to
    reach: first time within 0.1 m of the target; time to settle: the time from which the
    distance stays below ``radius`` to the episode's end, so an overshoot after the first
    pass counts (medians over episodes without a crash; ``settled_rate``: the fraction of
    those that settle).
    """
    dist = np.linalg.norm(flight.position - flight.target, axis=-1).astype(np.float64)
    n = dist.shape[1]
    final = dist[flight.end, np.arange(n)]
    alive = alive_mask(flight)
    rms = np.sqrt((dist**2 * alive).sum(axis=0) / alive.sum(axis=0))
    within = (dist < CORNER_RADIUS) & alive
    reach = np.where(within.any(axis=0), within.argmax(axis=0) * CONTROL_DT, np.inf)
    success = ~flight.crashed & (final < radius)
    settle = settling_time(dist, flight.end, radius)
    ok = ~flight.crashed
    extra = {
        "settling_time_s": _finite_median(settle[ok]),
        "settled_rate": float(np.isfinite(settle[ok]).mean()) if ok.any() else float("nan"),
    }
    return _summary(success, flight.crashed, final, rms, reach, _effort(flight), extra)


def settling_time(dist: np.ndarray, end: np.ndarray, radius: float) -> np.ndarray:
    """Per episode, the time (s) from which ``dist`` (T + 1, n) stays below ``radius``
    through step ``end``: 0 if it never leaves, inf if it is outside at ``end``."""
    steps = np.arange(dist.shape[0])[:, None]
    outside = (dist >= radius) & (steps <= end[None, :])
    last = np.where(outside.any(axis=0), dist.shape[0] - 1 - outside[::-1].argmax(axis=0), -1)
    return np.where(last < end, (last + 1) * CONTROL_DT, np.inf)


def path_distance(points: np.ndarray, path: np.ndarray) -> np.ndarray:
    """Distance from points (..., 3) to the polyline ``path`` (k, 3)."""
    a, b = path[:-1], path[1:]
    ab = b - a
    rel = points[..., None, :] - a
    s = np.clip(np.sum(rel * ab, axis=-1) / np.sum(ab * ab, axis=-1), 0.0, 1.0)
    nearest = a + s[..., None] * ab
    return np.linalg.norm(points[..., None, :] - nearest, axis=-1).min(axis=-1)


def corner_passes(flight: Flight, corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest approach to each corner, in order.

    Corner j's window starts at the step of the closest approach to corner j - 1 (step
    0 for the first), so the corners must be visited in order, and the last corner of
    the square (the start) is not counted as passed at the start.

    Returns:
        ``(errors, steps)``: distance (m) and step of each closest approach, (n, k).
    """
    pos = flight.position.astype(np.float64)
    alive = alive_mask(flight)
    n = pos.shape[1]
    errors = np.empty((n, len(corners)))
    when = np.empty((n, len(corners)), dtype=np.int64)
    start = np.zeros(n, dtype=np.int64)
    steps = np.arange(pos.shape[0])[:, None]
    for j, corner in enumerate(corners):
        dist = np.linalg.norm(pos - corner, axis=-1)
        dist = np.where(alive & (steps >= start[None, :]), dist, np.inf)
        when[:, j] = dist.argmin(axis=0)
        errors[:, j] = dist[when[:, j], np.arange(n)]
        start = when[:, j]
    return errors, when


def square_metrics(flight: Flight, pattern: str = "square") -> dict[str, float]:
    """Success (no crash, every corner within 10 cm, in order), errors, time to finish.

    Final error: distance to the last corner at the end; RMS error: distance to the
    square's path (start -> corners), over the flight; time to reach: first time within
    10 cm of the last corner after passing the others (successful flights).
    """
    from quad_gym.baselines import get_pattern

    pat = get_pattern(pattern)
    corners = np.asarray(pat.waypoints)
    errors, when = corner_passes(flight, corners)
    n = errors.shape[0]
    final = np.linalg.norm(flight.position[flight.end, np.arange(n)] - corners[-1], axis=-1)
    path = np.vstack([pat.start, corners])
    alive = alive_mask(flight)
    cross = path_distance(flight.position.astype(np.float64), path)
    rms = np.sqrt((cross**2 * alive).sum(axis=0) / alive.sum(axis=0))
    worst = errors.max(axis=1)
    success = ~flight.crashed & (worst <= CORNER_RADIUS)
    # Time to reach: first step within the corner radius of the last corner, after the
    # pass of the one before it.
    dist_last = np.linalg.norm(flight.position.astype(np.float64) - corners[-1], axis=-1)
    steps = np.arange(dist_last.shape[0])[:, None]
    inside = (dist_last <= CORNER_RADIUS) & alive & (steps >= when[:, -2][None, :])
    first = np.where(inside.any(axis=0), inside.argmax(axis=0), -1)
    reach = np.where(success & (first >= 0), first * CONTROL_DT, np.inf)
    # Corner errors count every flight: a crashed one by its approach before the crash.
    worst = np.where(np.isfinite(worst), worst, np.nan)
    extra = {
        "max_corner_error_m": float(np.nanmedian(worst)) if np.isfinite(worst).any() else np.nan,
        "max_corner_error_p95_m": float(np.nanpercentile(worst, 95))
        if np.isfinite(worst).any()
        else np.nan,
    }
    return _summary(success, flight.crashed, final, rms, reach, _effort(flight), extra)


def waypoint_metrics(flight: Flight, count: int = 4) -> dict[str, float]:
    """Task waypoint, random waypoints per episode: success (no crash, all ``count``
    waypoints reached, in order), errors, time to finish.

    An episode's waypoints are the targets it was given, in order: the env moves the
    target on once the vehicle is within the waypoint radius (10 cm by default, the
    square's corner radius), so the last one is reached when it comes within
    :data:`CORNER_RADIUS` of it. Final error: distance to the episode's last target at its
    end; RMS error: distance to the path start -> waypoints, over the flight; time to
    reach: first time within :data:`CORNER_RADIUS` of the last waypoint (successful
    flights).
    """
    pos = flight.position.astype(np.float64)
    tgt = flight.target.astype(np.float64)
    n = pos.shape[1]
    success = np.zeros(n, dtype=bool)
    final, rms = np.empty(n), np.empty(n)
    reach = np.full(n, np.inf)
    for j in range(n):
        end = int(flight.end[j])
        p, t = pos[: end + 1, j], tgt[: end + 1, j]
        starts = np.concatenate([[0], np.flatnonzero(np.any(t[1:] != t[:-1], axis=1)) + 1])
        waypoints = t[starts]
        rms[j] = np.sqrt(np.mean(path_distance(p, np.vstack([p[0], waypoints])) ** 2))
        final[j] = np.linalg.norm(p[-1] - waypoints[-1])
        inside = np.linalg.norm(p[starts[-1] :] - waypoints[-1], axis=-1) <= CORNER_RADIUS
        if len(waypoints) >= count and inside.any() and not flight.crashed[j]:
            success[j] = True
            reach[j] = (starts[-1] + int(inside.argmax())) * CONTROL_DT
    return _summary(success, flight.crashed, final, rms, reach, _effort(flight))


#: The standard normal quantile of a two-sided 95% interval.
Z95 = 1.959963984540054


def wilson(successes: float, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a success rate ``successes / n`` (95% by default).

    Raises:
        ValueError: ``n`` is below 1, or ``successes`` is outside ``[0, n]``.
    """
    if n < 1:
        raise ValueError(f"n: expected at least one trial, got {n}")
    if not 0 <= successes <= n:
        raise ValueError(f"successes: expected between 0 and n = {n}, got {successes}")
    p = successes / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)
