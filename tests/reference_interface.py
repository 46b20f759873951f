"""Independent NumPy reference of the policy interface (docs/training.md, "Policy
interface"), written from its documentation without sharing code with the native one
(``quad_learn::Interface``), so that tests can compare ``train.interface.Interface``
against it. The heading turn takes ``psi = atan2(R21, R11)`` and its cosine and sine in
float64; everything else follows the docs' formulas column by column.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Observation columns of the hover and waypoint layouts (docs/env-core.md).
POSITION, VELOCITY, ROTATION, PREV_ACTION = slice(0, 3), slice(3, 6), slice(6, 15), slice(18, 22)
NEXT_WAYPOINT = slice(22, 25)
SPINS = np.array([1.0, -1.0, 1.0, -1.0])
DISTURBANCE_GAIN = 0.25


@dataclass
class Settings:
    """The interface's settings (meanings as ``train.interface.Interface``'s)."""

    w_hover: float
    w_max: float
    k2_over_mass: float
    gravity: float = 9.81
    nominal: str | None = None
    heading_frame: bool = False
    acceleration: str | None = None
    error_integral: float = 0.0
    control_dt: float = 0.05
    error_clip: float = 0.1
    integral_radius: float = 0.0
    target_clip: float = 0.0
    hover_inputs: bool = False
    precision_bonus: float = 0.0
    precision_radius: float = 0.05
    heading_hold: float = 0.0
    heading_target: float = 0.0
    thrust_command: bool = False


def act(s: Settings, actions: np.ndarray) -> np.ndarray:
    """Policy actions (n, 4) to env actions, float32."""
    if s.nominal is None:
        return np.asarray(actions, dtype=np.float32)
    a = np.clip(np.asarray(actions, dtype=np.float64), -1.0, 1.0)
    wh, wm = s.w_hover, s.w_max
    if s.nominal == "thrust":
        speed = np.sqrt(np.clip(wh**2 + a * (wm**2 - wh**2), 0.0, wm**2))
    else:
        speed = np.where(a >= 0.0, wh + a * (wm - wh), wh * (1.0 + a))
    return (SPINS * speed).astype(np.float32)


def heading_error(s: Settings, obs: np.ndarray) -> np.ndarray:
    """``atan2(R21, R11) - heading_target``, float64 (n,)."""
    return np.arctan2(obs[:, 9].astype(np.float64), obs[:, 6].astype(np.float64)) - (
        s.heading_target
    )


def shaping(s: Settings, obs: np.ndarray) -> np.ndarray:
    """The reward's precision bonus less the heading-hold cost, float64 (n,)."""
    out = np.zeros(obs.shape[0])
    if s.precision_bonus:
        d2 = np.sum(obs[:, POSITION].astype(np.float64) ** 2, axis=1)
        out += s.precision_bonus * np.exp(-d2 / s.precision_radius**2)
    if s.heading_hold:
        out -= s.heading_hold * (1.0 - np.cos(heading_error(s, obs)))
    return out


def observe(s: Settings, obs: np.ndarray, state: dict | None, fresh: np.ndarray):
    """Env observations float32 (n, d) to policy observations, and the new state (a dict
    of float64 (n, 3) arrays ``velocity``, ``integral``, ``acceleration``, ``b3``)."""
    obs = np.array(obs, dtype=np.float32)
    if s.hover_inputs:
        obs = obs[:, : NEXT_WAYPOINT.start]
    n = obs.shape[0]
    velocity = obs[:, VELOCITY].astype(np.float64)
    error = obs[:, POSITION].astype(np.float64)
    b3 = obs[:, ROTATION].reshape(n, 3, 3)[:, :, 2].astype(np.float64)
    thrust_acc = np.zeros(n)
    if s.nominal is not None:
        speed = SPINS * obs[:, PREV_ACTION].astype(np.float64) * s.w_max
        thrust_acc = s.k2_over_mass * np.sum(speed * np.abs(speed), axis=1)
        wh, wm = s.w_hover, s.w_max
        if s.nominal == "thrust":
            a = (np.sign(speed) * speed**2 - wh**2) / (wm**2 - wh**2)
        else:
            a = np.where(speed >= wh, (speed - wh) / (wm - wh), speed / wh - 1.0)
        obs[:, PREV_ACTION] = np.clip(a, -1.0, 1.0)
    elif s.thrust_command:
        # docs/environment.md, ctbr: T = M g (1 + a) below hover, up to 4 k2 w_max^2 above.
        a = obs[:, PREV_ACTION.start].astype(np.float64)
        top = 4.0 * s.k2_over_mass * s.w_max**2
        thrust_acc = np.where(a < 0.0, s.gravity * (1.0 + a), s.gravity + a * (top - s.gravity))
    if state is None:
        state = {k: np.zeros((n, 3)) for k in ("velocity", "integral", "acceleration", "b3")}
        fresh = np.ones(n, dtype=bool)
    state = {k: v.copy() for k, v in state.items()}
    state["velocity"][fresh] = velocity[fresh]
    state["b3"][fresh] = b3[fresh]
    state["integral"][fresh] = 0.0
    state["acceleration"][fresh] = 0.0
    accel = (velocity - state["velocity"]) / s.control_dt
    if s.acceleration == "external":
        predicted = thrust_acc[:, None] * 0.5 * (b3 + state["b3"])
        predicted[:, 2] -= s.gravity
        filtered = state["acceleration"] + DISTURBANCE_GAIN * (
            accel - predicted - state["acceleration"]
        )
        state["acceleration"] = np.where(fresh[:, None], 0.0, filtered)
    else:
        state["acceleration"] = accel
    step = np.clip(error, -s.error_clip, s.error_clip) * s.control_dt
    if s.integral_radius > 0.0:
        step *= (np.linalg.norm(error, axis=1) < s.integral_radius)[:, None]
    limit = s.error_integral
    state["integral"] = np.clip(state["integral"] + step, -limit, limit)
    state["velocity"], state["b3"] = velocity, b3
    extra = []
    if s.acceleration:
        extra.append(state["acceleration"])
    if s.error_integral > 0.0:
        extra.append(state["integral"])
    vectors = obs.shape[1] + 3 * len(extra)
    if s.heading_hold:
        e = heading_error(s, obs)
        extra.append(np.stack([np.sin(e), np.cos(e)], axis=1))
    out = np.concatenate([obs.astype(np.float64), *extra], axis=1)
    if s.target_clip > 0.0:
        norm = np.linalg.norm(out[:, POSITION], axis=1, keepdims=True)
        out[:, POSITION] *= np.minimum(1.0, s.target_clip / np.maximum(norm, 1e-300))
    if s.heading_frame:
        psi = np.arctan2(out[:, 9], out[:, 6])
        c, si = np.cos(psi)[:, None], np.sin(psi)[:, None]
        xs = [0, 3] + ([NEXT_WAYPOINT.start] if obs.shape[1] >= NEXT_WAYPOINT.stop else [])
        xs += list(range(obs.shape[1], vectors, 3))
        pairs = [(x, x + 1) for x in xs] + [(6 + j, 9 + j) for j in range(3)]
        turned = out.copy()
        for x, y in pairs:
            turned[:, x] = (c * out[:, [x]] + si * out[:, [y]])[:, 0]
            turned[:, y] = (c * out[:, [y]] - si * out[:, [x]])[:, 0]
        out = turned
    return out.astype(np.float32), state
