"""The policy interface (``train.interface.Interface`` over ``quad_gym._native
.PolicyInterface``) against the independent NumPy reference of tests/reference_interface.py,
over episodes with restarts, for every option; and its inputs refused by name."""

from __future__ import annotations

import numpy as np
import pytest
import reference_interface as ref

from quad_gym import _native
from train.interface import Interface

#: Interface options: each transform on, in the combinations the configs use.
OPTIONS = {
    "thrust_external_integral_frame": {
        "nominal_actions": "thrust",
        "acceleration": "external",
        "error_integral": 0.3,
        "heading_frame": True,
    },
    "speed_measured_radius": {
        "nominal_actions": "speed",
        "acceleration": "measured",
        "error_integral": 0.05,
        "integral_radius": 0.4,
    },
    "hold_bonus_frame": {
        "nominal_actions": "thrust",
        "heading_frame": True,
        "heading_hold": 0.5,
        "heading_target": 1.2,
        "precision_bonus": 1.0,
        "precision_radius": 0.2,
    },
    "env_actions": {"heading_frame": True, "error_integral": 0.2},
    "thrust_command_external": {
        "thrust_command": True,
        "acceleration": "external",
        "error_integral": 0.3,
        "heading_frame": True,
    },
    "target_clip_hover_inputs": {
        "thrust_command": True,
        "acceleration": "measured",
        "error_integral": 2.0,
        "error_clip": 0.3,
        "heading_frame": True,
        "target_clip": 0.4,
        "hover_inputs": True,
    },
}


def _interface(options: dict) -> tuple[Interface, ref.Settings]:
    iface = Interface("generic", control_dt=0.05, **options)
    nominal = options.get("nominal_actions") or None
    acceleration = options.get("acceleration") or None
    settings = ref.Settings(
        w_hover=iface.w_hover,
        w_max=iface.w_max,
        k2_over_mass=iface.k2_over_mass,
        gravity=iface.gravity,
        nominal=nominal,
        heading_frame=bool(options.get("heading_frame")),
        acceleration=acceleration,
        error_integral=options.get("error_integral", 0.0),
        control_dt=0.05,
        error_clip=options.get("error_clip", 0.1),
        integral_radius=options.get("integral_radius", 0.0),
        target_clip=options.get("target_clip", 0.0),
        hover_inputs=bool(options.get("hover_inputs")),
        precision_bonus=options.get("precision_bonus", 0.0),
        precision_radius=options.get("precision_radius", 0.05),
        heading_hold=options.get("heading_hold", 0.0),
        heading_target=options.get("heading_target", 0.0),
        thrust_command=bool(options.get("thrust_command")),
    )
    return iface, settings


def _observations(rng: np.random.Generator, n: int, d: int, w_max: float) -> np.ndarray:
    """Env-like rows: small errors and velocities, a random rotation, signed commands."""
    obs = rng.normal(0.0, 0.3, (n, d)).astype(np.float32)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    rot = np.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        axis=1,
    )  # fmt: skip
    obs[:, 6:15] = rot
    speeds = rng.uniform(0.2, 1.0, (n, 4)) * ref.SPINS
    obs[:, 18:22] = speeds
    return obs


@pytest.mark.parametrize("name", sorted(OPTIONS))
@pytest.mark.parametrize("d", [22, 25])
def test_observe_act_and_shaping_equal_the_numpy_reference(name, d):
    iface, settings = _interface(OPTIONS[name])
    rng = np.random.default_rng(3)
    n = 16
    memory, state = None, None
    for step in range(12):
        obs = _observations(rng, n, d, iface.w_max)
        if iface.thrust_command:
            # Collective-thrust actions either side of hover.
            obs[:, 18] = rng.uniform(-1.0, 1.0, n)
        starts = rng.random(n) < 0.2 if step else None
        got, memory = iface.observe(obs, memory, starts)
        fresh = np.ones(n, bool) if starts is None else starts
        want, state = ref.observe(settings, obs, state, fresh)
        width = 22 if iface.hover_inputs else d
        assert got.dtype == np.float32 and got.shape == (n, width + iface.extra_dims())
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-5)
        if iface.stateful:
            np.testing.assert_allclose(memory.integral, state["integral"], atol=1e-12)
            np.testing.assert_allclose(
                memory.acceleration, state["acceleration"], rtol=1e-9, atol=1e-9
            )
        else:
            assert memory is None
        actions = rng.uniform(-1.3, 1.3, (n, 4)).astype(np.float32)
        np.testing.assert_array_equal(iface.act(actions), ref.act(settings, actions))
        rewards = rng.normal(size=n).astype(np.float32)
        np.testing.assert_allclose(
            iface.shape_rewards(rewards, obs),
            (rewards + ref.shaping(settings, obs)).astype(np.float32),
            rtol=1e-6,
        )


def test_a_single_row_and_a_batch_of_one_agree():
    iface, _ = _interface(OPTIONS["thrust_external_integral_frame"])
    obs = _observations(np.random.default_rng(0), 1, 22, iface.w_max)
    row, m1 = iface.observe(obs[0])
    batch, m2 = iface.observe(obs)
    np.testing.assert_array_equal(row, batch[0])
    np.testing.assert_array_equal(m1.state, m2.state)
    # Any array-like of numbers: float64, a list, a Fortran-ordered or strided array.
    for other in (obs.astype(np.float64), obs.tolist(), np.asfortranarray(obs), obs[:, ::1]):
        np.testing.assert_array_equal(iface.observe(other)[0], batch)
    wide = np.repeat(obs, 2, axis=1)[:, ::2]
    np.testing.assert_array_equal(iface.observe(wide)[0], batch)
    np.testing.assert_array_equal(iface.act(np.full(4, 0.2)), iface.act(np.full((1, 4), 0.2))[0])


def test_a_new_heading_target_moves_the_heading_columns_only():
    iface, _ = _interface(OPTIONS["hold_bonus_frame"])
    obs = _observations(np.random.default_rng(1), 8, 22, iface.w_max)
    before, _ = iface.observe(obs)
    iface.heading_target = -0.4
    after, _ = iface.observe(obs)
    np.testing.assert_array_equal(before[:, :22], after[:, :22])
    e = np.arctan2(obs[:, 9].astype(float), obs[:, 6].astype(float)) + 0.4
    np.testing.assert_allclose(after[:, 22:], np.stack([np.sin(e), np.cos(e)], 1), atol=1e-6)


def _settings(**changes):
    return {**Interface("generic", nominal_actions="thrust").settings(), **changes}


@pytest.mark.parametrize(
    ("changes", "error", "match"),
    [
        ({"acceleration": "external", "nominal": None}, ValueError, "^acceleration: 'external'"),
        ({"heading_hold": -1.0}, ValueError, "^heading_hold: expected a finite weight"),
        ({"precision_bonus": 1.0, "precision_radius": 0.0}, ValueError, "^precision_radius"),
        ({"w_hover": 2000.0}, ValueError, "^w_hover: expected below w_max"),
        ({"nominal": "torque"}, ValueError, "^nominal: expected None, 'speed' or 'thrust'"),
        ({"spins": [1.0, -1.0]}, ValueError, "^spins: expected 4 numbers, got 2"),
        ({"heading_frame": "yes"}, TypeError, "^heading_frame: expected a bool"),
        ({"control_dt": float("nan")}, ValueError, "^control_dt: expected a finite number"),
    ],
)
def test_bad_settings_are_refused_by_name(changes, error, match):
    with pytest.raises(error, match=match):
        _native.PolicyInterface(_settings(**changes))


def test_bad_arrays_are_refused_by_name():
    native = _native.PolicyInterface(_settings(acceleration="external", error_integral=0.3))
    obs = np.zeros((3, 22), np.float32)
    obs[:, 6] = obs[:, 10] = obs[:, 14] = 1.0
    _, state = native.observe(obs)
    assert state.shape == (3, _native.PolicyInterface.STATE_WIDTH)
    cases = [
        (lambda: native.observe(obs.astype(np.float64)), TypeError, "^obs: expected a float32"),
        (lambda: native.observe(obs[:, :20].copy()), ValueError, "^obs_dim: expected at least 22"),
        (lambda: native.observe(obs, state[:2].copy()), ValueError, r"^state: .*\(3, 12\)"),
        (lambda: native.observe(obs, state, np.ones(2, bool)), ValueError, r"^starts: .*\(3,\)"),
        (lambda: native.observe(obs, state, np.ones(3)), TypeError, "^starts: expected a bool"),
        (lambda: native.act(np.zeros((3, 5), np.float32)), ValueError, r"^actions: .*\(3, 4\)"),
        (lambda: native.act([0.0] * 4), TypeError, "^actions: expected a float32"),
        (lambda: native.shaping(obs[:, ::2]), ValueError, "^obs"),
    ]
    for call, error, match in cases:
        with pytest.raises(error, match=match):
            call()
