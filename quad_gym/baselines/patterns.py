"""The paper's two flight patterns and a smooth reference trajectory through them.

Both patterns are waypoint lists in the world frame (z up, m). The reference visits
them in order with a rest-to-rest polynomial per segment, so velocity, acceleration,
jerk and snap are zero at every corner, and holds still for ``dwell`` seconds at the
start and at every waypoint.

Each segment uses the degree-9 rest-to-rest polynomial
``s(x) = 126 x^5 - 420 x^6 + 540 x^7 - 315 x^8 + 70 x^9`` (``x = t / duration``),
the minimiser of the integrated squared fifth derivative between rest states. It is
one degree above minimum snap on purpose: its snap is continuous (zero at both
ends), and since body torque follows snap under differential flatness, the open-loop
motor speeds derived from it (:mod:`quad_gym.baselines.open_loop`) are continuous too.
Peak speed is ``630 / 256 ~= 2.46`` times distance / duration.

Timeline of a pattern with ``k`` waypoints::

    [0, dwell)                      hold at start
    segment i (i = 0..k-1)          start -> waypoint 0 -> ... -> waypoint k-1
    [corner_times[i], + dwell)      hold at waypoint i
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Coefficients of s(x) for x^5 .. x^9; s and its first four derivatives vanish at
# x = 0 and its first four derivatives vanish at x = 1, with s(1) = 1.
_SEGMENT = np.polynomial.Polynomial([0, 0, 0, 0, 0, 126, -420, 540, -315, 70])
_SEGMENT_DERIVS = [_SEGMENT.deriv(k) for k in range(5)]


@dataclass(frozen=True, eq=False)
class Reference:
    """Reference trajectory sample; every field has shape (..., 3) in the world frame.

    Attributes:
        position: m.
        velocity: m/s.
        acceleration: m/s^2.
        jerk: m/s^3.
        snap: m/s^4.
        yaw: Desired heading, rad, shape (...); constant zero for the paper's patterns.
        yaw_rate: d(yaw)/dt, rad/s, shape (...).
        yaw_acc: d^2(yaw)/dt^2, rad/s^2, shape (...).
    """

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray
    snap: np.ndarray
    yaw: np.ndarray
    yaw_rate: np.ndarray
    yaw_acc: np.ndarray


@dataclass(frozen=True, eq=False)
class Pattern:
    """A waypoint flight pattern with its timing.

    Attributes:
        name: Key in :data:`PATTERNS`.
        start: Start position, m, shape (3,); the vehicle starts at rest there, level.
        waypoints: Positions visited in order, m, shape (k, 3).
        segment_durations: Travel time of each segment, s, shape (k,).
        dwell: Hold time at the start and at each waypoint, s.
    """

    name: str
    start: np.ndarray
    waypoints: np.ndarray
    segment_durations: np.ndarray
    dwell: float = 1.0

    def __post_init__(self) -> None:
        """Convert to read-only float arrays and check shapes and durations."""
        start = np.asarray(self.start, dtype=np.float64)
        waypoints = np.asarray(self.waypoints, dtype=np.float64)
        durations = np.asarray(self.segment_durations, dtype=np.float64)
        if start.shape != (3,) or waypoints.ndim != 2 or waypoints.shape[1] != 3:
            raise ValueError(
                f"start, waypoints: expected shapes (3,), (k, 3), got {start.shape}, "
                f"{waypoints.shape}"
            )
        if durations.shape != (len(waypoints),) or not np.all(durations > 0):
            raise ValueError(
                f"segment_durations: expected {len(waypoints)} positive values, got {durations}"
            )
        for name, value in (
            ("start", start),
            ("waypoints", waypoints),
            ("segment_durations", durations),
        ):
            value.setflags(write=False)
            object.__setattr__(self, name, value)

    @property
    def corner_times(self) -> np.ndarray:
        """Arrival time at each waypoint, s, shape (k,)."""
        travel = np.cumsum(self.segment_durations)
        return travel + self.dwell * np.arange(1, len(travel) + 1)

    @property
    def duration(self) -> float:
        """Total time including the hold at the last waypoint, s."""
        return float(self.corner_times[-1] + self.dwell)

    def reference(self, t: np.ndarray | float) -> Reference:
        """Sample the reference trajectory.

        Args:
            t: Time since the pattern began, s, any shape (...). Times before 0 give
                the start, times after the end give the last waypoint, both at rest.

        Returns:
            The :class:`Reference` at ``t``, fields of shape (..., 3).
        """
        t = np.asarray(t, dtype=np.float64)
        points = np.vstack([self.start, self.waypoints])
        starts = self.corner_times - self.segment_durations
        # Index of the segment that began last before t (-1: still at the start).
        seg = np.searchsorted(starts, t, side="right") - 1
        index = np.clip(seg, 0, len(starts) - 1)
        duration = self.segment_durations[index]
        x = np.clip((t - starts[index]) / duration, 0.0, 1.0)
        x = np.where(seg < 0, 0.0, x)
        delta = points[index + 1] - points[index]
        derivs = [
            _SEGMENT_DERIVS[k](x)[..., None] * delta / duration[..., None] ** k for k in range(5)
        ]
        position = points[index] + derivs[0]
        # Inside a hold the polynomial sits at x = 1 (or 0), where all derivatives
        # vanish exactly, so no separate branch is needed for rest phases.
        return Reference(
            position=position,
            velocity=derivs[1],
            acceleration=derivs[2],
            jerk=derivs[3],
            snap=derivs[4],
            yaw=np.zeros(t.shape),
            yaw_rate=np.zeros(t.shape),
            yaw_acc=np.zeros(t.shape),
        )


PATTERNS: dict[str, Pattern] = {
    "square": Pattern(
        name="square",
        start=np.array([0.0, 0.0, 1.0]),
        waypoints=np.array([[1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [0.0, 1.0, 1.0], [0.0, 0.0, 1.0]]),
        segment_durations=np.array([3.0, 3.0, 3.0, 3.0]),
        dwell=1.0,
    ),
    "takeoff-forward": Pattern(
        name="takeoff-forward",
        start=np.array([0.0, 0.0, 0.0]),
        waypoints=np.array([[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]]),
        segment_durations=np.array([3.0, 4.0]),
        dwell=1.0,
    ),
}
"""The paper's flight patterns by name (``"square"``, ``"takeoff-forward"``)."""


def reference(pattern: str | Pattern, t: np.ndarray | float) -> Reference:
    """Sample a pattern's reference trajectory (see :meth:`Pattern.reference`).

    Args:
        pattern: A :class:`Pattern` or a key of :data:`PATTERNS`.
        t: Time since the pattern began, s, shape (...).

    Returns:
        The :class:`Reference` at ``t``.
    """
    return get_pattern(pattern).reference(t)


def get_pattern(pattern: str | Pattern) -> Pattern:
    """Look up a pattern by name or pass a :class:`Pattern` through.

    Args:
        pattern: A :class:`Pattern` or a key of :data:`PATTERNS`.

    Returns:
        The :class:`Pattern`.

    Raises:
        ValueError: If the name is not in :data:`PATTERNS`.
    """
    if isinstance(pattern, Pattern):
        return pattern
    if pattern not in PATTERNS:
        raise ValueError(f"pattern: expected one of {sorted(PATTERNS)}, got {pattern!r}")
    return PATTERNS[pattern]
