"""Tests of the classical baselines: mixer, geometric controller, open-loop schedules.

Closed- and open-loop flights run in ``quad_gym.Sim`` (rigid model, dt = 0.002 s,
5 substeps per 100 Hz control step, no disturbances unless stated).
"""

from __future__ import annotations

from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quad_gym
from quad_gym.baselines import (
    MOTOR_SPINS,
    PATTERNS,
    TUNED_GAINS,
    GeometricController,
    Pattern,
    as_params,
    corner_errors,
    fit_open_loop_schedule,
    flatness_schedule,
    flatness_wrench,
    geometric,
    motor_speeds_to_wrench,
    sim_rollout,
    wrench_to_motor_speeds,
    wrench_to_rotor_thrusts,
)
from quad_gym.baselines.geometric import limit_force, vee

pytestmark = pytest.mark.filterwarnings("error")

PRESETS = ("generic", "crazyflie")
DT = 0.002
SUBSTEPS = 5
CONTROL_DT = DT * SUBSTEPS
# The presets have no drag, so "2 m/s wind" is applied as the force an assumed linear
# drag of 0.4 N s/m per kg of vehicle would give: 0.8 N/kg, a 4.7 deg equilibrium lean.
WIND_SPEED = 2.0
WIND_DRAG_PER_KG = 0.4


def make_sim(params, n=1):
    """A nominal rigid-model ``quad_gym.Sim`` with dt = 0.002 s."""
    return quad_gym.Sim(params=as_params(params).to_dict(), n=n, dt=DT, model="rigid")


def rotation_about(axis, angle):
    """Rodrigues' formula for a unit axis (3,) and an angle in rad."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


# --------------------------------------------------------------------------- mixer


@pytest.mark.parametrize("preset", PRESETS)
def test_hover_speeds_give_weight_and_no_torque(preset):
    p = as_params(preset)
    thrust, torque = motor_speeds_to_wrench(p.hover_motor_speeds(), p)
    assert thrust == pytest.approx(p.mass * p.gravity, rel=1e-12)
    np.testing.assert_allclose(torque, 0.0, atol=1e-15)
    np.testing.assert_allclose(
        wrench_to_motor_speeds(p.mass * p.gravity, np.zeros(3), p),
        p.hover_motor_speeds(),
        rtol=1e-12,
    )
    np.testing.assert_array_equal(np.sign(p.hover_motor_speeds()), [1, -1, 1, -1])


def test_forward_mixer_matches_paper_equations():
    # Paper eqs. 3-14: T = k2 (s1 - s2 + s3 - s4), tau_x = l k2 (s4 - s2),
    # tau_y = l k2 (s3 - s1), tau_z = -k1 (s1 + s2 + s3 + s4), s = |w| w.
    p = as_params("generic")
    w = np.array([[650.0, -720.0, 700.0, -690.0], [-100.0, 300.0, 50.0, 20.0]])
    s = np.abs(w) * w
    thrust, torque = motor_speeds_to_wrench(w, p)
    k1, k2, arm = p.k1, p.k2, p.arm_length
    np.testing.assert_allclose(thrust, k2 * (s[:, 0] - s[:, 1] + s[:, 2] - s[:, 3]))
    np.testing.assert_allclose(torque[:, 0], arm * k2 * (s[:, 3] - s[:, 1]))
    np.testing.assert_allclose(torque[:, 1], arm * k2 * (s[:, 2] - s[:, 0]))
    np.testing.assert_allclose(torque[:, 2], -k1 * s.sum(axis=1))


# Sign of (d tau_x, d tau_y, d tau_z) when motor i speeds up in its flight direction,
# read off the motor positions in docs/conventions.md (torque = r x f b3 + reaction).
MOTOR_TORQUE_SIGNS = {
    "plus": [(0, -1, -1), (1, 0, 1), (0, 1, -1), (-1, 0, 1)],
    "x": [(1, -1, -1), (1, 1, 1), (-1, 1, -1), (-1, -1, 1)],
}


@pytest.mark.parametrize("layout", ["plus", "x"])
@pytest.mark.parametrize("motor", range(4))
def test_each_motor_sign(layout, motor):
    p = as_params({"preset": "generic", "layout": layout})
    base = p.hover_motor_speeds()
    faster = base.copy()
    faster[motor] *= 1.1  # same sign: spins faster in its flight direction
    thrust0, torque0 = motor_speeds_to_wrench(base, p)
    thrust1, torque1 = motor_speeds_to_wrench(faster, p)
    assert thrust1 > thrust0
    signs = np.sign(np.round((torque1 - torque0) / np.abs(torque1 - torque0).max(), 9))
    np.testing.assert_array_equal(signs, MOTOR_TORQUE_SIGNS[layout][motor])


feasible_fractions = st.lists(st.floats(0.0, 1.0, allow_nan=False), min_size=4, max_size=4).map(
    np.array
)


@pytest.mark.parametrize("layout", ["plus", "x"])
@settings(max_examples=150, deadline=None)
@given(fractions=feasible_fractions)
def test_round_trip_feasible_speeds(layout, fractions):
    p = as_params({"preset": "crazyflie", "layout": layout})
    w = MOTOR_SPINS * fractions * p.max_motor_speed
    thrust, torque = motor_speeds_to_wrench(w, p)
    back = wrench_to_motor_speeds(thrust, torque, p)
    # Compare rotor thrusts (the mixer's linear coordinates): sqrt is ill-conditioned
    # near zero speed, the thrusts are not.
    np.testing.assert_allclose(np.abs(back) * back, np.abs(w) * w, atol=1e-9 * p.max_motor_speed**2)


@pytest.mark.parametrize("layout", ["plus", "x"])
@settings(max_examples=100, deadline=None)
@given(
    thrust=st.floats(-50.0, 50.0),
    torque=st.lists(st.floats(-5.0, 5.0), min_size=3, max_size=3).map(np.array),
)
def test_unsaturated_inverse_is_exact(layout, thrust, torque):
    p = as_params({"preset": "generic", "layout": layout})
    w = wrench_to_motor_speeds(thrust, torque, p, saturate=False)
    thrust_back, torque_back = motor_speeds_to_wrench(w, p)
    assert thrust_back == pytest.approx(thrust, abs=1e-9)
    np.testing.assert_allclose(torque_back, torque, atol=1e-9)


@pytest.mark.parametrize("layout", ["plus", "x"])
def test_saturation_limits_and_priorities(layout):
    p = as_params({"preset": "generic", "layout": layout})
    rng = np.random.default_rng(1)
    n = 20000
    weight = p.mass * p.gravity
    thrust = rng.uniform(-1.0, 5.0, n) * weight
    torque = rng.normal(size=(n, 3)) * np.array([1.0, 1.0, 0.2]) * rng.uniform(0, 2, (n, 1))
    w = wrench_to_motor_speeds(thrust, torque, p)
    assert w.shape == (n, 4)
    assert np.all(np.abs(w) <= p.max_motor_speed * (1 + 1e-12))
    assert np.all(MOTOR_SPINS * w >= 0.0), "every motor keeps its flight direction"
    _, torque_out = motor_speeds_to_wrench(w, p)
    # Roll/pitch keep their direction; yaw is a fraction of the request in [0, 1].
    rp_in, rp_out = torque[:, :2], torque_out[:, :2]
    cos = np.sum(rp_in * rp_out, axis=1) / (
        np.linalg.norm(rp_in, axis=1) * np.linalg.norm(rp_out, axis=1) + 1e-300
    )
    assert np.all((cos > 1 - 1e-9) | (np.linalg.norm(rp_out, axis=1) < 1e-12))
    fraction = torque_out[:, 2] / torque[:, 2]
    assert np.all((fraction > -1e-9) & (fraction < 1 + 1e-9))
    # Roll/pitch torque is delivered in full whenever its rotor-thrust spread fits in
    # the motor range (at some collective thrust).
    u_max = p.k2 * p.max_motor_speed**2
    no_yaw = np.c_[rp_in, np.zeros(n)]
    spread = np.ptp(wrench_to_rotor_thrusts(0.0, no_yaw, p, saturate=False), axis=1)
    fits = spread < 0.999 * u_max
    np.testing.assert_allclose(rp_out[fits], rp_in[fits], rtol=1e-9, atol=1e-12)
    # A thrust request inside the range is kept whenever roll/pitch fits around it
    # without any yaw.
    hover = np.full(n, weight)
    w_hover = wrench_to_motor_speeds(hover, np.c_[rp_in * 0.05, torque[:, 2] * 50], p)
    thrust_hover, torque_hover = motor_speeds_to_wrench(w_hover, p)
    np.testing.assert_allclose(thrust_hover, weight, rtol=1e-9)
    np.testing.assert_allclose(torque_hover[:, :2], rp_in * 0.05, rtol=1e-9, atol=1e-12)
    yaw_fraction = torque_hover[:, 2] / (torque[:, 2] * 50)
    assert np.all((yaw_fraction > -1e-9) & (yaw_fraction < 1 + 1e-9))
    assert np.mean(yaw_fraction < 0.99) > 0.5, "the large yaw requests were cut"


def test_zero_thrust_request_keeps_roll_authority():
    p = as_params("generic")
    w = wrench_to_motor_speeds(0.0, np.array([0.3, 0.0, 0.0]), p)
    thrust, torque = motor_speeds_to_wrench(w, p)
    np.testing.assert_allclose(torque, [0.3, 0.0, 0.0], atol=1e-12)
    # The smallest collective that allows 0.3 N m (plus layout): motor 4 at zero,
    # motor 2 at 0.3 / l, motors 1 and 3 halfway.
    assert thrust == pytest.approx(2 * 0.3 / p.arm_length, rel=1e-9)


def test_as_params_sources():
    base = as_params("generic")
    assert as_params(base.to_dict()).to_dict() == base.to_dict()
    native = quad_gym.QuadParams.preset("crazyflie")
    assert as_params(native).to_dict() == as_params(native.to_dict()).to_dict()
    assert as_params(native).layout == "x"
    assert as_params(quad_gym.Sim(params="crazyflie").params).mass == native.mass
    assert as_params({"preset": "generic", "mass": 2.0}).mass == 2.0

    class Attrs:
        mass, inertia, arm_length = 1.0, (0.01, 0.01, 0.02), 0.2
        k1, k2, gravity, max_motor_speed, layout = 1e-7, 4e-6, 9.8, 1000.0, "x"

    assert as_params(Attrs()).layout == "x"
    with pytest.raises(ValueError, match="unknown keys"):
        as_params({"preset": "generic", "massa": 1.0})
    with pytest.raises(ValueError, match="preset"):
        as_params("no-such-preset")
    with pytest.raises(TypeError, match="params"):
        as_params(object())


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"mass": -1.0}, "mass"),
        ({"k2": float("nan")}, "k2"),
        ({"inertia": (1.0, 0.1, 3.0)}, "inertia"),  # violates I11 + I22 >= I33
        ({"layout": "h"}, "layout"),
        ({"drag": (-0.1, 0.0, 0.0)}, "drag"),
    ],
)
def test_baseline_params_are_validated_like_the_simulators(change, field):
    """The baselines reject exactly what quad_gym.QuadParams rejects, naming the field."""
    import quad_gym

    with pytest.raises(ValueError, match=field):
        as_params({"preset": "generic", **change})
    with pytest.raises(ValueError, match=field):
        quad_gym.QuadParams.from_dict({"preset": "generic", **change})


# --------------------------------------------------------------------------- patterns


@pytest.mark.parametrize("name", sorted(PATTERNS))
def test_pattern_reference_visits_corners_at_rest(name):
    pattern = PATTERNS[name]
    ref = pattern.reference(pattern.corner_times)
    np.testing.assert_allclose(ref.position, pattern.waypoints, atol=1e-12)
    for field in (ref.velocity, ref.acceleration, ref.jerk, ref.snap):
        np.testing.assert_allclose(field, 0.0, atol=1e-9)
    start = pattern.reference(0.0)
    np.testing.assert_allclose(start.position, pattern.start)
    # Each derivative is the time derivative of the previous one (central differences).
    t = np.linspace(0.0, pattern.duration, 4001)[1:-1]
    h = 1e-5
    pairs = [
        ("position", "velocity"),
        ("velocity", "acceleration"),
        ("acceleration", "jerk"),
        ("jerk", "snap"),
    ]
    plus, minus, mid = (
        pattern.reference(t + h),
        pattern.reference(t - h),
        pattern.reference(t),
    )
    for low, high in pairs:
        numeric = (getattr(plus, low) - getattr(minus, low)) / (2 * h)
        scale = np.abs(getattr(mid, high)).max()
        np.testing.assert_allclose(numeric, getattr(mid, high), atol=1e-4 * scale)


def test_pattern_geometry():
    square, takeoff = PATTERNS["square"], PATTERNS["takeoff-forward"]
    np.testing.assert_array_equal(square.start, [0, 0, 1])
    np.testing.assert_array_equal(square.waypoints, [[1, 0, 1], [1, 1, 1], [0, 1, 1], [0, 0, 1]])
    np.testing.assert_array_equal(takeoff.start, [0, 0, 0])
    np.testing.assert_array_equal(takeoff.waypoints, [[0, 0, 1], [2, 0, 1]])


DRAGGY = {"preset": "generic", "drag": (0.1, 0.15, 0.4), "motor_time_constant": 0.03}


@pytest.mark.parametrize("params", [*PRESETS, DRAGGY])
def test_flatness_is_consistent_with_its_own_attitude(params):
    # Omega must equal vee(R^T dR/dt), d(Omega)/dt the difference quotient of Omega,
    # and T R e3 = M (a + g e3) + R D R^T v: checks the analytic differentiation of
    # the frame and the drag fixed point, on a pattern flown 3 times faster.
    p = as_params(params)
    fast = PATTERNS["square"]
    pattern = Pattern("fast", fast.start, fast.waypoints, fast.segment_durations / 3, fast.dwell)
    t = np.linspace(0.5, pattern.duration - 0.5, 500)
    h = 1e-5

    def flat(times):
        ref = pattern.reference(times)
        # A varying yaw exercises the yaw terms of the construction.
        ref = type(ref)(
            ref.position,
            ref.velocity,
            ref.acceleration,
            ref.jerk,
            ref.snap,
            0.3 * np.sin(times),
            0.3 * np.cos(times),
            -0.3 * np.sin(times),
        )
        return ref, flatness_wrench(ref, p)

    ref, mid = flat(t)
    _, plus = flat(t + h)
    _, minus = flat(t - h)
    rdot = (plus["rotation"] - minus["rotation"]) / (2 * h)
    np.testing.assert_allclose(
        vee(np.swapaxes(mid["rotation"], -1, -2) @ rdot), mid["body_rates"], atol=1e-7
    )
    omega_dot = (plus["body_rates"] - minus["body_rates"]) / (2 * h)
    np.testing.assert_allclose(omega_dot, mid["body_acc"], atol=1e-6)
    rotation = mid["rotation"]
    drag = rotation @ (p.drag[:, None] * (np.swapaxes(rotation, -1, -2) @ ref.velocity[..., None]))
    np.testing.assert_allclose(
        mid["thrust"][:, None] * rotation[:, :, 2],
        p.mass * (ref.acceleration + p.gravity * np.array([0, 0, 1])) + drag[..., 0],
        rtol=0,
        atol=1e-12 * p.mass * p.gravity,
    )
    yaw = np.arctan2(-mid["rotation"][:, 0, 1], mid["rotation"][:, 1, 1])
    np.testing.assert_allclose(yaw, ref.yaw, atol=1e-12)


# --------------------------------------------------------------------------- geometric


def fly(controller, sim, seconds, target=(0.0, 0.0, 0.0)):
    """Fly closed loop at 100 Hz; positions (steps, n, 3) m, tilts (steps, n) rad."""
    positions, tilts = [], []
    for _ in range(round(seconds / CONTROL_DT)):
        state = sim.get_state()
        command = controller(
            state["position"],
            state["velocity"],
            state["rotation"],
            state["body_rates"],
            target,
        )
        sim.step(command, substeps=SUBSTEPS)
        positions.append(np.array(sim.position))
        tilts.append(np.arccos(np.clip(np.array(sim.rotation)[:, 2, 2], -1.0, 1.0)))
    return np.array(positions), np.array(tilts)


def perturbed_starts():
    """Eight starts 1 m from the target and tilted 30 deg about various axes."""
    offsets = np.array(
        [
            [1, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
            [0, 0, -1],
            [-1, 1, 0],
            [1, 1, 1],
            [0, -1, -1],
            [-1, -1, 1],
        ],
        dtype=float,
    )
    offsets /= np.linalg.norm(offsets, axis=1, keepdims=True)
    axes = [
        [1, 0, 0],
        [0, 1, 0],
        [1, 1, 0],
        [1, -1, 0],
        [0, 1, 0.3],
        [-1, 0, 0.3],
        [1, 0, -0.2],
        [-1, -1, 0],
    ]
    rotations = np.stack([rotation_about(a, np.deg2rad(30)) for a in axes])
    return offsets, rotations


@pytest.mark.parametrize("preset", PRESETS)
def test_geometric_holds_hover(preset):
    p = as_params(preset)
    sim = make_sim(p, n=2)
    target = np.array([0.0, 0.0, 1.0])
    sim.set_state(position=target, motor_speeds=p.hover_motor_speeds())
    positions, tilts = fly(GeometricController(p), sim, 3.0, target)
    assert np.abs(positions - target).max() < 1e-6
    assert tilts.max() < 1e-6


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("wind", [False, True])
def test_geometric_recovers_from_offset_and_tilt(preset, wind):
    p = as_params(preset)
    offsets, rotations = perturbed_starts()
    sim = make_sim(p, n=len(offsets))
    sim.set_state(position=offsets, rotation=rotations)
    force = np.array([WIND_DRAG_PER_KG * p.mass * WIND_SPEED, 0.0, 0.0]) * wind
    sim.set_external_force(force)
    controller = GeometricController(p)
    positions, tilts = fly(controller, sim, 6.0)
    errors = np.linalg.norm(positions, axis=-1)
    t = np.arange(1, len(errors) + 1) * CONTROL_DT
    # Without an integrator the wind leaves the offset F / (M kx) downwind.
    expected = force / (p.mass * controller.kx)
    assert np.all(errors[t <= 0.3].max(axis=0) > 0.5), "starts are really perturbed"
    late = t >= 3.0
    offset = np.linalg.norm(positions - expected, axis=-1)
    assert offset[late].max() < 0.1, "within 10 cm of equilibrium after 3 s"
    assert offset[-1].max() < 0.005
    lean = np.arctan(np.linalg.norm(force) / (p.mass * p.gravity))
    assert np.abs(tilts[late] - lean).max() < np.deg2rad(5)


@pytest.mark.parametrize("preset", PRESETS)
def test_geometric_integral_term_removes_wind_offset(preset):
    p = as_params(preset)
    offsets, rotations = perturbed_starts()
    sim = make_sim(p, n=len(offsets))
    sim.set_state(position=offsets, rotation=rotations)
    sim.set_external_force([WIND_DRAG_PER_KG * p.mass * WIND_SPEED, 0.0, 0.0])
    positions, _ = fly(GeometricController(p, ki=2.0), sim, 8.0)
    errors = np.linalg.norm(positions, axis=-1)
    assert errors[-100:].max() < 0.02


def test_geometric_single_and_batched_agree():
    p = as_params("crazyflie")
    controller = GeometricController(p)
    rotation = rotation_about([1, 2, 3], 0.4)
    single = controller([0.1, -0.2, 0.9], [0.3, 0, 0], rotation, [0.5, -1, 0.2], [0, 0, 1])
    batched = controller(
        np.array([[0.1, -0.2, 0.9]] * 3),
        np.array([[0.3, 0, 0]] * 3),
        rotation,
        [0.5, -1, 0.2],
        [0, 0, 1],
    )
    assert single.shape == (4,) and batched.shape == (3, 4)
    np.testing.assert_allclose(batched, np.broadcast_to(single, (3, 4)))


def far_starts():
    """Starts (offset from the target, m; velocity, m/s): 1.5-3 m above it at rest,
    falling and climbing at 2 m/s, and 3-5 m beside it."""
    starts = [([0, 0, dz], [0, 0, vz]) for dz in (1.5, 2.0, 3.0) for vz in (-2.0, 0.0, 2.0)]
    starts += [([3, 0, 0], [0, 0, 0]), ([3, -3, 1.5], [0, 0, 0]), ([5, 0, 0], [0, 3, 0])]
    offsets, velocities = (np.array(x, dtype=float) for x in zip(*starts, strict=True))
    return offsets, velocities


@pytest.mark.parametrize("preset", PRESETS)
def test_geometric_from_far_away_stays_upright_and_arrives(preset):
    """Far from the target the unbounded desired force points down or sideways and the
    controller would steer towards an inverted attitude; bounded, it never tilts past
    max_tilt_deg (plus the attitude loop's lag), stays well above the ground and arrives."""
    p = as_params(preset)
    offsets, velocities = far_starts()
    target = np.array([0.0, 0.0, 2.0])
    sim = make_sim(p, n=len(offsets))
    # A small tilt, since an exactly level start hides the flip (eR is 0 at 180 deg).
    sim.set_state(
        position=target + offsets,
        velocity=velocities,
        rotation=rotation_about([1, 0, 0], np.deg2rad(5)),
        motor_speeds=p.hover_motor_speeds(),
    )
    controller = GeometricController(p, **TUNED_GAINS)
    positions, tilts = fly(controller, sim, 8.0, target)
    assert np.cos(tilts).min() > np.cos(np.deg2rad(controller.max_tilt_deg + 10))
    assert positions[..., 2].min() > 1.0
    assert np.linalg.norm(positions[-1] - target, axis=-1).max() < 0.01


vectors = st.lists(st.floats(-20.0, 20.0), min_size=3, max_size=3)


@settings(max_examples=200, deadline=None)
@given(
    preset=st.sampled_from(PRESETS),
    position=vectors,
    velocity=vectors,
    axis=vectors.filter(lambda v: np.linalg.norm(v) > 1e-3),
    angle=st.floats(0.0, np.pi),
    rates=vectors,
    acceleration=vectors,
    ki=st.sampled_from([0.0, TUNED_GAINS["ki"]]),
)
def test_geometric_thrust_is_never_negative_nor_the_desired_tilt_beyond_the_limit(
    preset, position, velocity, axis, angle, rates, acceleration, ki
):
    p = as_params(preset)
    controller = GeometricController(p, ki=ki, integral_limit=5.0)
    forces = []

    def recorded(*args):
        forces.append(limit_force(*args))
        return forces[-1]

    with mock.patch.object(geometric, "limit_force", recorded):
        for _ in range(2):  # the second call with a wound-up integrator
            thrust, torque = controller.wrench(
                np.array([position]),
                velocity,
                rotation_about(axis, angle),
                rates,
                np.zeros(3),
                target_acc=acceleration,
            )
            assert thrust.shape == (1,) and thrust[0] >= 0.0
            assert np.all(np.isfinite(torque))
    for force in forces:
        tilt = np.arctan2(np.linalg.norm(force[:, :2], axis=-1), force[:, 2])
        assert np.all(tilt <= np.deg2rad(controller.max_tilt_deg) + 1e-9)
        assert np.all(force[:, 2] >= p.mass * controller.min_lift)


@settings(max_examples=200, deadline=None)
@given(force=vectors, max_tilt=st.floats(1.0, 89.0), min_lift=st.floats(0.1, 5.0))
def test_limit_force_keeps_the_horizontal_direction_and_what_is_within_bounds(
    force, max_tilt, min_lift
):
    force = np.array([force])
    out = limit_force(force, 0.5, max_tilt, min_lift)
    assert out[0, 2] == max(force[0, 2], 0.5 * min_lift)
    tilt = np.arctan2(np.linalg.norm(out[0, :2]), out[0, 2])
    assert tilt <= np.deg2rad(max_tilt) + 1e-9
    # Shortened along itself: the horizontal direction is kept.
    (x, y), (fx, fy) = out[0, :2], force[0, :2]
    assert abs(x * fy - y * fx) <= 1e-9 * max(1.0, np.abs(force).max()) ** 2
    assert np.dot(out[0, :2], force[0, :2]) >= 0.0
    if force[0, 2] >= 0.5 * min_lift and np.linalg.norm(force[0, :2]) < force[0, 2] * np.tan(
        np.deg2rad(max_tilt)
    ):
        np.testing.assert_array_equal(out, force)


def test_geometric_rejects_bounds_out_of_range():
    with pytest.raises(ValueError, match="max_tilt_deg: expected in"):
        GeometricController("generic", max_tilt_deg=90.0)
    with pytest.raises(ValueError, match="min_lift: expected > 0"):
        GeometricController("generic", min_lift=0.0)


# --------------------------------------------------------------------------- open loop


@pytest.fixture(scope="module")
def schedules():
    p = as_params("generic")
    rollout = sim_rollout(p, dt=DT)
    return {
        name: fit_open_loop_schedule(name, p, rollout=rollout, control_dt=CONTROL_DT, iterations=2)
        for name in sorted(PATTERNS)
    }


def fly_open_loop(schedule, params, force=None):
    """Fly a schedule as a pure function of time; positions at the control instants."""
    p = as_params(params)
    sim = make_sim(p)
    pattern = schedule.pattern
    sim.set_state(position=pattern.start, motor_speeds=p.hover_motor_speeds())
    if force is not None:
        sim.set_external_force(force)
    positions = [np.array(sim.position)[0]]
    for k in range(round(pattern.duration / CONTROL_DT)):
        sim.step(schedule(k * CONTROL_DT)[None], substeps=SUBSTEPS)
        positions.append(np.array(sim.position)[0])
    return np.array(positions)


@pytest.mark.parametrize("name", sorted(PATTERNS))
def test_open_loop_meets_corners_in_nominal_model(schedules, name):
    schedule = schedules[name]
    p = as_params("generic")
    positions = fly_open_loop(schedule, p)
    errors = corner_errors(positions, name, CONTROL_DT)
    assert errors.max() < 0.10, f"corner errors {errors} m"
    assert np.all(np.abs(schedule.motor_speeds) <= p.max_motor_speed)
    assert np.all(MOTOR_SPINS * schedule.motor_speeds > 0)


@pytest.mark.parametrize("params", ["generic", "crazyflie", DRAGGY])
@pytest.mark.parametrize("name", sorted(PATTERNS))
def test_flatness_alone_nearly_meets_corners(name, params):
    # Without learning, only time discretisation (and, with motor lag, the approximate
    # lag inversion) separates the feed-forward from the model, so an error in the
    # flatness derivation shows up here.
    p = as_params(params)
    schedule = flatness_schedule(name, p, control_dt=CONTROL_DT)
    errors = corner_errors(fly_open_loop(schedule, p), name, CONTROL_DT)
    assert errors.max() < 0.02, f"corner errors {errors} m"


def test_per_motor_lags_are_inverted_motor_by_motor():
    """With one lag per motor each motor's feed-forward is the one it gets when all four
    motors share its lag: bitwise, column by column."""
    lags = (0.0, 0.02, 0.06, 0.08)
    p = as_params(quad_gym.QuadParams("generic", motor_time_constant=lags))
    assert p.motor_time_constant == lags
    assert p.to_dict()["motor_time_constant"] == lags
    name = sorted(PATTERNS)[0]
    mixed = flatness_schedule(name, p, control_dt=CONTROL_DT).motor_speeds
    for i, tau in enumerate(lags):
        same = flatness_schedule(name, p.replace(motor_time_constant=tau), control_dt=CONTROL_DT)
        np.testing.assert_array_equal(mixed[:, i], same.motor_speeds[:, i])
    with pytest.raises(ValueError, match=r"motor_time_constant\[3\]"):
        p.replace(motor_time_constant=(0.0, 0.0, 0.0, -1.0))


@pytest.mark.parametrize("name", sorted(PATTERNS))
def test_learning_improves_on_flatness_with_drag_and_lag(name):
    p = as_params(DRAGGY)
    flat = flatness_schedule(name, p, control_dt=CONTROL_DT)
    learned = fit_open_loop_schedule(name, p, rollout=sim_rollout(p, dt=DT), iterations=2)
    flat_errors = corner_errors(fly_open_loop(flat, p), name, CONTROL_DT)
    learned_errors = corner_errors(fly_open_loop(learned, p), name, CONTROL_DT)
    assert learned_errors.max() < 0.1 * flat_errors.max()
    assert learned.history[-1] < 0.1 * learned.history[0]


@pytest.mark.parametrize("name", sorted(PATTERNS))
def test_open_loop_misses_corners_with_heavier_vehicle(schedules, name):
    p = as_params("generic")
    heavy = p.replace(mass=1.2 * p.mass)
    errors = corner_errors(fly_open_loop(schedules[name], heavy), name, CONTROL_DT)
    assert errors.max() > 1.0, f"corner errors {errors} m"


def test_open_loop_schedule_is_a_function_of_time():
    schedule = fit_open_loop_schedule(
        "takeoff-forward",
        "generic",
        rollout=sim_rollout("generic", dt=DT),
        iterations=0,
    )
    t = np.array([-1.0, 0.0, 0.004, 0.0099, 0.01, 5.0, 1e3])
    table = schedule.table(t)
    assert table.shape == (len(t), 4)
    for ti, row in zip(t, table, strict=True):
        np.testing.assert_array_equal(schedule(ti), row)
    np.testing.assert_array_equal(table[1], table[3])
    np.testing.assert_allclose(table[-1], as_params("generic").hover_motor_speeds(), rtol=1e-6)
