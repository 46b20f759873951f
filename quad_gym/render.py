"""3D view of a quadcopter for ``render()``: frame arms, rotors, target and recent path.

Frames are drawn with matplotlib's Agg canvas, so ``render_mode="rgb_array"`` needs no
display. ``render_mode="human"`` opens a pyplot window; where pyplot has no interactive
backend (no display, no GUI toolkit) it logs one message and draws nothing.

The view is a cube centred between the vehicle and its target, at least 2 m wide. A
real airframe (0.1-0.3 m arms) would be a few pixels in it, so the airframe is drawn
enlarged (the factor is printed in the title when it is not 1). Rotors are circles in the
rotor plane, blue for counter-clockwise motors (1, 3) and orange for clockwise ones
(2, 4); the short line above each rotor is its thrust as a fraction of full thrust; the
red line points along the body x axis (forward); the grey dot is the vehicle's ground
shadow.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

_log = logging.getLogger("quad_gym")

#: Side of a rendered frame, pixels.
FRAME_SIZE = 480
#: Positions kept per instance for the path trace (2 s at 100 Hz).
PATH_LENGTH = 200

_SPIN_COLORS = ("tab:blue", "tab:orange", "tab:blue", "tab:orange")
_NON_INTERACTIVE = frozenset({"agg", "cairo", "pdf", "pgf", "ps", "svg", "template"})
_C = 1.0 / np.sqrt(2.0)
_MOTOR_DIRS = {
    "plus": np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0], [0, -1.0, 0]]),
    "x": np.array([[_C, _C, 0], [-_C, _C, 0], [-_C, -_C, 0], [_C, -_C, 0]]),
}
_CIRCLE = np.linspace(0.0, 2.0 * np.pi, 25)


class PathHistory:
    """Ring buffer of the last ``length`` positions of each instance.

    Args:
        num_envs: Number of instances.
        length: Positions kept per instance.
    """

    def __init__(self, num_envs: int, length: int = PATH_LENGTH) -> None:
        self._buf = np.zeros((length, num_envs, 3))
        self._count = np.zeros(num_envs, dtype=np.int64)
        self._head = 0

    def append(self, positions: np.ndarray, restart: np.ndarray | None = None) -> None:
        """Record one position per instance; ``restart`` marks instances whose episode
        began with this position, so their earlier path is dropped."""
        if restart is not None:
            self._count[restart] = 0
        self._head = (self._head + 1) % len(self._buf)
        self._buf[self._head] = positions
        np.minimum(self._count + 1, len(self._buf), out=self._count)

    def path(self, i: int) -> np.ndarray:
        """Positions of instance ``i``, oldest first, shape (k, 3)."""
        k = int(self._count[i])
        rows = (self._head - k + 1 + np.arange(k)) % len(self._buf)
        return self._buf[rows, i]


@dataclass(frozen=True)
class Scene:
    """What one frame shows (world frame, SI units).

    Attributes:
        position: Vehicle position, m, (3,).
        rotation: Body-to-world rotation matrix, (3, 3).
        motor_speeds: Signed motor speeds, rad/s, (4,).
        target: Current target, m, (3,).
        path: Recent positions, oldest first, m, (k, 3).
        arm_length: Rotor distance from the centre, m.
        layout: ``"plus"`` or ``"x"``.
        max_motor_speed: Full motor speed, rad/s.
        label: Title prefix, e.g. ``"env 3"``.
    """

    position: np.ndarray
    rotation: np.ndarray
    motor_speeds: np.ndarray
    target: np.ndarray
    path: np.ndarray
    arm_length: float
    layout: str
    max_motor_speed: float
    label: str = ""


def scenes(core: Any, history: PathHistory, indices: Any = None) -> list[Scene]:
    """Scenes of the given instances (all by default) of a native ``VecCore``."""
    state = core.get_state()
    targets = core.targets()
    if indices is None:
        indices = range(core.num_envs)
    out = []
    for i in indices:
        params = core.params_of(i)
        out.append(
            Scene(
                position=state["position"][i],
                rotation=state["rotation"][i],
                motor_speeds=state["motor_speeds"][i],
                target=targets[i],
                path=history.path(i),
                arm_length=float(params["arm_length"]),
                layout=str(params["layout"]),
                max_motor_speed=float(params["max_motor_speed"]),
                label=f"env {i}" if core.num_envs > 1 else "",
            )
        )
    return out


class QuadRenderer:
    """Draws :class:`Scene` objects into a reused matplotlib figure.

    Args:
        render_mode: ``"rgb_array"`` (off-screen frames) or ``"human"`` (a window).
        fps: Frames per second of a human window (sets its pause per frame).
        size: Frame side, pixels.
    """

    def __init__(self, render_mode: str, fps: float = 100.0, size: int = FRAME_SIZE) -> None:
        self.render_mode = render_mode
        self._fps = float(fps)
        self._size = size
        self._fig: Any = None
        self._canvas: Any = None
        self._window: bool | None = None  # human mode: None = not tried yet

    def frame(self, scene: Scene) -> np.ndarray:
        """Draw ``scene`` off-screen and return it as a fresh (size, size, 3) uint8 array."""
        if self._fig is None:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            fig = Figure(figsize=(self._size / 100, self._size / 100), dpi=100)
            self._canvas = FigureCanvasAgg(fig)
            self._build(fig)
        self._update(scene)
        self._canvas.draw()
        return np.asarray(self._canvas.buffer_rgba())[:, :, :3].copy()

    def has_window(self) -> bool:
        """Human mode: open the window on first use; False where none can be shown (no
        interactive backend, or the user closed it)."""
        if self._window is None:
            self._window = self._open_window()
        if not self._window:
            return False
        import matplotlib.pyplot as plt

        return plt.fignum_exists(self._fig.number)

    def show(self, scene: Scene) -> None:
        """Draw ``scene`` in the human window (call when :meth:`has_window` is True)."""
        import matplotlib.pyplot as plt

        self._update(scene)
        self._fig.canvas.draw_idle()
        plt.pause(1.0 / self._fps)

    def close(self) -> None:
        """Release the figure (and close the window); safe to call more than once."""
        if self._window and self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
        self._fig = self._canvas = None
        self._window = None

    def _open_window(self) -> bool:
        import matplotlib
        import matplotlib.pyplot as plt

        backend = str(matplotlib.get_backend()).lower()
        if backend in _NON_INTERACTIVE:
            _log.warning(
                "render_mode='human': matplotlib backend %r cannot open a window "
                "(no display or GUI toolkit); nothing will be shown. "
                "Use render_mode='rgb_array' to get frames.",
                backend,
            )
            return False
        fig = plt.figure(figsize=(self._size / 100, self._size / 100), dpi=100)
        self._build(fig)
        plt.show(block=False)
        return True

    def _build(self, fig: Any) -> None:
        self._fig = fig
        fig.subplots_adjust(left=0.02, right=0.95, bottom=0.04, top=0.98)
        ax = fig.add_subplot(projection="3d")
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")

        def line(**style: Any) -> Any:
            return ax.plot([], [], [], **style)[0]

        self._ax = ax
        self._path = line(color="tab:cyan", lw=1.0)
        self._target = line(color="tab:green", marker="*", ms=14, ls="none")
        self._shadow = line(color="0.6", marker="o", ms=6, ls="none")
        self._arms = [line(color="0.2", lw=3.0) for _ in range(4)]
        self._rotors = [line(color=c, lw=1.5) for c in _SPIN_COLORS]
        self._thrusts = [line(color=c, lw=2.0) for c in _SPIN_COLORS]
        self._heading = line(color="tab:red", lw=2.0)
        self._title = ax.set_title("", fontsize=10)

    def _update(self, scene: Scene) -> None:
        p = np.asarray(scene.position, dtype=np.float64)
        rot = np.asarray(scene.rotation, dtype=np.float64)
        target = np.asarray(scene.target, dtype=np.float64)
        centre = 0.5 * (p + target)
        half = max(1.0, 0.6 * float(np.linalg.norm(p - target)) + 0.3)
        if not np.all(np.isfinite(centre)):
            centre, half = target, 1.0
        scale = max(1.0, 0.12 * half / scene.arm_length)
        arm = scale * scene.arm_length

        def world(body_points: np.ndarray) -> np.ndarray:
            return p + body_points @ rot.T

        def put(artist: Any, points: np.ndarray) -> None:
            points = np.atleast_2d(points)
            artist.set_data_3d(points[:, 0], points[:, 1], points[:, 2])

        dirs = _MOTOR_DIRS.get(scene.layout, _MOTOR_DIRS["plus"])
        thrust = np.clip(np.abs(scene.motor_speeds) / scene.max_motor_speed, 0.0, 1.0) ** 2
        circle = np.stack([np.cos(_CIRCLE), np.sin(_CIRCLE), 0 * _CIRCLE], axis=1)
        for k in range(4):
            hub = arm * dirs[k]
            put(self._arms[k], world(np.stack([np.zeros(3), hub])))
            put(self._rotors[k], world(hub + 0.45 * arm * circle))
            put(self._thrusts[k], world(np.stack([hub, hub + np.array([0, 0, arm * thrust[k]])])))
        put(self._heading, world(np.array([[0, 0, 0], [1.3 * arm, 0, 0]])))
        put(self._target, target)
        put(self._shadow, [p[0], p[1], 0.0] if centre[2] - half <= 0.0 else np.empty((0, 3)))
        path = scene.path if len(scene.path) else np.empty((0, 3))
        put(self._path, path)
        for axis, c in zip("xyz", centre, strict=True):
            getattr(self._ax, f"set_{axis}lim")(c - half, c + half)
        title = f"{scene.label}   " if scene.label else ""
        title += f"|p - target| = {np.linalg.norm(p - target):.2f} m"
        if scale > 1.0:
            title += f"   (airframe x{scale:.0f})"
        self._title.set_text(title)
