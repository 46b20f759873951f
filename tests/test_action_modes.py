"""Action modes "ctbr" and "thrust_torque" (docs/environment.md, Action Space): bounds, the
thrust map, the torque the inverse mixer produces, saturation, the rate loop's step
response, determinism and config errors."""

from __future__ import annotations

import numpy as np
import pytest

import quad_gym
from quad_gym.env import QuadEnv
from quad_gym.vector_env import QuadVectorEnv

MODES = ("ctbr", "thrust_torque")
CALM = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0, "init_rate_range": 0.0}
# Level and at rest at the target: the start the step responses are measured from.
LEVEL = {"rotation": np.eye(3), "body_rates": np.zeros(3), "velocity": np.zeros(3)}


def wrench(core, speeds):
    """(T, tau_x, tau_y, tau_z) that signed motor speeds (n, 4) produce, by the mixer."""
    mixer = np.array(quad_gym.QuadParams(**core.params_of(0)).mixer())
    return (mixer @ (np.abs(speeds) * speeds).T).T


def thrust_of(core, a):
    """The documented thrust map, N."""
    p = core.params_of(0)
    th = p["mass"] * p["gravity"]
    tmax = 4 * p["k2"] * p["max_motor_speed"] ** 2
    return np.where(a >= 0, th + a * (tmax - th), th * (1 + a))


@pytest.mark.parametrize("mode", MODES)
def test_action_spaces_are_unit_boxes(mode):
    venv = QuadVectorEnv(3, action_mode=mode)
    env = QuadEnv(action_mode=mode)
    for space in (venv.single_action_space, env.action_space):
        assert space.shape == (4,) and space.dtype == np.float32
        assert np.all(space.low == -1.0) and np.all(space.high == 1.0)
    assert venv.action_space.shape == (3, 4)
    np.testing.assert_array_equal(venv.core.hover_action(), np.zeros(4, np.float32))


def test_sb3_vec_env_accepts_the_modes():
    pytest.importorskip("stable_baselines3")
    from quad_gym.sb3 import QuadVecEnv

    for mode in MODES:
        venv = QuadVecEnv(num_envs=2, action_mode=mode)
        assert venv.action_space.low.tolist() == [-1.0] * 4
        venv.reset()
        venv.step(np.zeros((2, 4), np.float32))


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("params", ["generic", "crazyflie"])
def test_hover_action_holds_hover_exactly(mode, params):
    env = QuadVectorEnv(2, action_mode=mode, params=params, **CALM)
    env.reset(seed=0)
    start = env.core.get_state()
    for _ in range(200):
        obs, *_ = env.step(np.zeros((2, 4), np.float32))
    state = env.core.get_state()
    np.testing.assert_array_equal(state["motor_speeds"], start["motor_speeds"])
    np.testing.assert_allclose(state["position"], start["position"], atol=1e-9)
    np.testing.assert_allclose(state["body_rates"], 0.0, atol=1e-12)
    np.testing.assert_array_equal(obs[:, 18:22], 0.0)


@pytest.mark.parametrize("mode", MODES)
def test_thrust_map_is_exact(mode):
    a = np.float32([-1.0, -0.5, 0.0, 0.3, 1.0])
    env = QuadVectorEnv(5, action_mode=mode, **CALM)
    env.reset(seed=0, options={"state": LEVEL})
    actions = np.zeros((5, 4), np.float32)
    actions[:, 0] = a
    obs, *_ = env.step(actions)
    got = wrench(env.core, env.core.get_state()["motor_speeds"])
    np.testing.assert_allclose(got[:, 0], thrust_of(env.core, a.astype(np.float64)), rtol=1e-12)
    np.testing.assert_allclose(got[:, 1:], 0.0, atol=1e-12)
    # The observation's previous-action columns hold the action as sent.
    np.testing.assert_array_equal(obs[:, 18:22], actions)


@pytest.mark.parametrize("params", ["generic", "crazyflie"])
@pytest.mark.parametrize("layout", ["plus", "x"])
def test_thrust_torque_produces_the_commanded_torque(params, layout):
    base = quad_gym.QuadParams.preset(params).to_dict()
    env = QuadVectorEnv(64, action_mode="thrust_torque", params={**base, "layout": layout})
    env.reset(seed=1)
    rng = np.random.default_rng(0)
    # Within half of each axis's room beside a thrust near hover: no rotor saturates.
    actions = np.float32(rng.uniform(-1, 1, (64, 4)) * [0.05, 0.3, 0.3, 0.3])
    env.step(actions)
    got = wrench(env.core, env.core.get_state()["motor_speeds"])
    max_torque = np.array(env.core.config["max_torque"])
    a = actions.astype(np.float64)
    want = np.column_stack([thrust_of(env.core, a[:, 0]), a[:, 1:] * max_torque])
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * want[:, 0].max())


@pytest.mark.parametrize("mode", MODES)
def test_saturation_keeps_thrust_and_motor_limits(mode):
    env = QuadVectorEnv(256, action_mode=mode, max_body_rate=20.0)
    env.reset(seed=2)
    w_max = env.core.params_of(0)["max_motor_speed"]
    rng = np.random.default_rng(3)
    for _ in range(5):
        actions = np.float32(rng.uniform(-1.2, 1.2, (256, 4)))
        env.step(actions)
        speeds = env.core.get_state()["motor_speeds"]
        assert np.all(np.isfinite(speeds)) and np.all(np.abs(speeds) <= w_max)
        # Each rotor turns its flight direction (thrust >= 0) or stands.
        assert np.all(speeds * np.array([1, -1, 1, -1]) >= 0)
        got = wrench(env.core, speeds)
        want = thrust_of(env.core, np.clip(actions[:, 0], -1, 1).astype(np.float64))
        np.testing.assert_allclose(got[:, 0], want, rtol=1e-9, atol=1e-9)


def test_thrust_torque_saturation_keeps_roll_pitch_direction():
    env = QuadVectorEnv(1, action_mode="thrust_torque", max_torque=10.0, **CALM)
    env.reset(seed=0, options={"state": LEVEL})
    env.step(np.float32([[0.0, 0.6, -0.3, 0.5]]))
    got = wrench(env.core, env.core.get_state()["motor_speeds"])[0]
    assert got[1] / got[2] == pytest.approx(-2.0, rel=1e-9)
    assert abs(got[1]) < 6.0  # scaled down to fit beside the thrust


def rise_time(t, y, target):
    """10-90% rise time of samples y(t) toward target, linearly interpolated, s."""

    def crossing(level):
        k = int(np.argmax(y >= level * target))
        return t[k - 1] + (level * target - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1])

    return crossing(0.9) - crossing(0.1)


def roll_step(params="generic", rate_gain=20.0, tau_m=None, axis=0, steps=400):
    """Body rate about `axis` after a step command of 0.1 max_body_rate at 1 kHz."""
    env = QuadVectorEnv(
        1,
        action_mode="ctbr",
        params=params,
        rate_gain=rate_gain,
        control_hz=1000.0,
        substeps=1,
        motor_time_constant=tau_m,
        max_episode_steps=0,
        max_tilt_deg=180.0,
        **CALM,
    )
    env.reset(seed=0, options={"state": LEVEL})
    action = np.zeros((1, 4), np.float32)
    action[0, 1 + axis] = 0.1
    rates = [0.0]
    for _ in range(steps):
        env.step(action)
        rates.append(env.core.get_state()["body_rates"][0, axis])
    target = 0.1 * env.core.config["max_body_rate"][axis]
    return np.arange(steps + 1) * 1e-3, np.array(rates), target


@pytest.mark.parametrize("params", ["generic", "crazyflie"])
@pytest.mark.parametrize("axis,gain", [(0, 20.0), (1, 35.0), (2, 10.0)])
def test_ctbr_rate_step_is_first_order_with_time_constant_one_over_gain(params, axis, gain):
    t, y, target = roll_step(params, gain, axis=axis, steps=int(1.0 / gain * 8e3))
    # Discrete at the physics step dt: time constant -dt / ln(1 - k dt), near 1 / k.
    dt = 1e-3
    rise = rise_time(t, y, target)
    assert rise == pytest.approx(np.log(9) * dt / -np.log1p(-gain * dt), rel=5e-3)
    assert rise == pytest.approx(np.log(9) / gain, rel=gain * dt)
    assert y.max() <= target * (1 + 1e-9)  # first order: no overshoot
    assert y[-1] == pytest.approx(target, rel=1e-3)


def test_ctbr_rate_step_with_motor_lag_matches_the_second_order_loop():
    gain, tau = 20.0, 0.02
    t, y, target = roll_step("crazyflie", gain, tau_m=tau)
    # tau w'' + w' = k (w_cmd - w), integrated finely.
    dt, w, dw, ref = 1e-6, 0.0, 0.0, [0.0]
    for _ in range(1, len(t)):
        for _ in range(1000):
            dw += dt * (gain * (target - w) - dw) / tau
            w += dt * dw
        ref.append(w)
    expected = rise_time(t, np.array(ref), target)
    assert expected > np.log(9) / gain * 0.6  # the lag changes it noticeably
    assert rise_time(t, y, target) == pytest.approx(expected, rel=0.05)


@pytest.mark.parametrize("mode", MODES)
def test_results_do_not_depend_on_batch_size_or_threads(mode):
    rng = np.random.default_rng(4)
    actions = [np.float32(rng.uniform(-1, 1, (300, 4))) for _ in range(20)]
    runs = []
    for n, threads in [(300, 1), (300, 2)]:
        env = QuadVectorEnv(n, action_mode=mode, num_threads=threads, wind_speed=1.0)
        env.reset(seed=7)
        out = [env.step(a)[0] for a in actions]
        runs.append(np.stack(out))
    np.testing.assert_array_equal(runs[0], runs[1])
    for i in (0, 13, 299):
        env = QuadVectorEnv(1, action_mode=mode, wind_speed=1.0)
        env.reset(seed=7 + i)
        single = np.stack([env.step(a[i : i + 1])[0][0] for a in actions])
        np.testing.assert_array_equal(single, runs[0][:, i])


def test_config_reports_the_options():
    cfg = QuadVectorEnv(1, action_mode="ctbr", max_body_rate=4.0).core.config
    assert cfg["max_body_rate"] == (4.0, 4.0, 4.0)
    assert cfg["rate_gain"] == (20.0, 20.0, 10.0)
    tt = QuadVectorEnv(1, action_mode="thrust_torque").core.config["max_torque"]
    assert tt[0] == pytest.approx(2 * 0.23 * 9.81 / 4) and tt[0] == tt[1]


@pytest.mark.parametrize(
    "kwargs,error,match",
    [
        ({"action_mode": "ctbrr"}, ValueError, "action_mode.*'ctbr', 'thrust_torque'"),
        ({"max_body_rate": 0.0}, ValueError, r"max_body_rate: expected finite values > 0 rad/s"),
        ({"max_body_rate": (1.0, 2.0)}, ValueError, r"max_body_rate: expected a number or 3"),
        ({"rate_gain": -1.0}, ValueError, "rate_gain: expected finite values > 0"),
        ({"max_torque": (1.0, np.nan, 1.0)}, ValueError, "max_torque: expected finite"),
        ({"rate_gain": "fast"}, TypeError, "rate_gain"),
        ({"action_mode": "ctbr", "heading_gain": -0.5}, ValueError, r"heading_gain: .*\[0, 10\]"),
        ({"action_mode": "ctbr", "heading_gain": 11.0}, ValueError, r"heading_gain: .*\[0, 10\]"),
        ({"heading_gain": 1.0}, ValueError, r"heading_gain: .*action_mode='ctbr'"),
        (
            {"action_mode": "ctbr", "heading_gain": "on"},
            TypeError,
            "heading_gain: expected a number",
        ),
        ({"action_mode": "ctbr", "heading_target": np.inf}, ValueError, "heading_target: expected"),
        (
            {"action_mode": "ctbr", "rate_integral_gain": -1.0},
            ValueError,
            r"rate_integral_gain: expected gains in \[0, rate_gain\^2\] = \[0, \(400, 400, 100\)\]",
        ),
        (
            {"action_mode": "ctbr", "rate_integral_gain": (1.0, np.nan, 1.0)},
            ValueError,
            "rate_integral_gain: expected finite",
        ),
        ({"rate_integral_gain": 25.0}, ValueError, r"rate_integral_gain: .*action_mode='ctbr'"),
        (
            {"action_mode": "ctbr", "setpoint_delay": 6},
            ValueError,
            r"setpoint_delay: expected .*substeps = 5 \(a longer latency is action_delay's",
        ),
        (
            {"action_mode": "ctbr", "setpoint_delay": (3, 1)},
            ValueError,
            r"setpoint_delay: .*\(3, 1\)",
        ),
        ({"setpoint_delay": 2}, ValueError, r"setpoint_delay: .*action_mode='ctbr'"),
        (
            {"action_mode": "ctbr", "setpoint_delay": (1, 2, 3)},
            ValueError,
            "setpoint_delay: expected a",
        ),
        ({"action_mode": "ctbr", "setpoint_delay": 1.5}, TypeError, "setpoint_delay"),
        (
            {"action_mode": "ctbr", "rate_integral_gain": "high"},
            TypeError,
            "rate_integral_gain",
        ),
        (
            {"action_mode": "ctbr", "rate_gain": 600.0},
            ValueError,
            r"rate_gain: expected gains in \(0, 1 / physics_dt\] = \(0, 500\] 1/s"
            r".*raise control_hz",
        ),
    ],
)
def test_bad_options_raise_naming_the_key(kwargs, error, match):
    with pytest.raises(error, match=match):
        QuadVectorEnv(1, **kwargs)


def test_a_large_gain_is_fine_outside_ctbr_mode():
    QuadVectorEnv(1, rate_gain=600.0)


@pytest.mark.parametrize("mode", ["ctbr", "thrust_torque"])
def test_action_params_is_the_airframe_the_controller_assumes(mode):
    """`action_params`: the setpoint modes' controller is built for it, not for `params`. A
    vehicle 20% heavier than the airframe the controller knows sinks at g (1 - 1 / 1.2)
    under the hover action; told its true airframe (the default), it hovers."""
    from quad_gym import _native
    from quad_gym.baselines import as_params

    heavy = {**as_params("generic").to_dict(), "mass": 1.2}
    still = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0}
    base = {"task": "hover", "action_mode": mode, "params": heavy, **still, "init_rate_range": 0.0}
    velocities = {}
    for known in (None, "generic"):
        core = _native.VecCore(2, {**base, "action_params": known}, "disabled", 1)
        core.reset(seed=0)
        for _ in range(10):
            core.step(np.zeros((2, 4), np.float32))
        velocities[known] = core.get_state()["velocity"]
        assert _native.VecCore(2, core.config, "disabled", 1).config == core.config
    np.testing.assert_array_equal(velocities[None], 0.0)
    expected = -9.81 * (1 - 1 / 1.2) * 0.1
    np.testing.assert_allclose(velocities["generic"][:, 2], expected, rtol=1e-9)
    np.testing.assert_array_equal(velocities["generic"][:, :2], 0.0)
    with pytest.raises(ValueError, match="mass: expected a finite value > 0"):
        _native.VecCore(1, {**base, "action_params": {**heavy, "mass": -1.0}}, "disabled", 1)


def headings(core):
    """Heading psi = atan2(R21, R11) of each instance, rad."""
    r = core.get_state()["rotation"]
    return np.arctan2(r[:, 1, 0], r[:, 0, 0])


@pytest.mark.parametrize("params", ["generic", "crazyflie"])
def test_heading_loop_holds_its_target_from_any_yaw(params):
    """ctbr with `heading_gain`: from random-yaw starts the hover action turns every vehicle
    to `heading_target` and keeps it there; without the loop the heading stays where it
    started."""
    target = -2.0
    runs = {}
    for gain in (0.0, 2.0):
        env = QuadVectorEnv(
            64,
            action_mode="ctbr",
            params=params,
            heading_gain=gain,
            heading_target=target,
            init_pos_range=0.0,
            init_vel_range=0.0,
            init_rate_range=0.0,
            init_tilt_deg=1.0,
        )
        env.reset(seed=3)
        start = headings(env.core)
        for _ in range(500):
            env.step(np.zeros((64, 4), np.float32))
        runs[gain] = (start, headings(env.core))
    start, end = runs[0.0]
    assert np.ptp(start) > 5.0, "starts of every yaw"
    np.testing.assert_allclose(end, start, atol=0.02)
    _, end = runs[2.0]
    err = np.angle(np.exp(1j * (end - target)))
    assert np.max(np.abs(err)) < 1e-3
    assert env.core.config["heading_gain"] == 2.0 and env.core.config["heading_target"] == target


def test_rate_integral_holds_a_weak_rotor_level():
    """ctbr with `rate_integral_gain`: with one rotor at 85% the hover action keeps the body
    rates at zero and the attitude settles; the proportional loop leaves a steady rate, so
    the vehicle keeps turning."""
    base = dict(
        action_mode="ctbr",
        motor_scale=(1.0, 1.0, 0.85, 1.0),
        init_pos_range=0.0,
        init_vel_range=0.0,
        init_rate_range=0.0,
        init_tilt_deg=0.0,
        max_episode_steps=None,
    )
    rates, tilts = {}, {}
    for ki in (0.0, (100.0, 100.0, 25.0)):
        env = QuadVectorEnv(2, rate_integral_gain=ki, **base)
        env.reset(seed=0)
        r33 = []
        # 2 s: the thrust the weak rotor lacks has not brought it to the ground yet.
        for _ in range(200):
            env.step(np.zeros((2, 4), np.float32))
            r33.append(env.core.get_state()["rotation"][0, 2, 2])
        rates[ki] = env.core.get_state()["body_rates"][0]
        tilts[ki] = np.array(r33)
    assert np.linalg.norm(rates[0.0]) > 0.1
    np.testing.assert_allclose(rates[(100.0, 100.0, 25.0)], 0.0, atol=1e-4)
    settled = tilts[(100.0, 100.0, 25.0)]
    assert settled[-1] > 0.99 and abs(settled[-1] - settled[-50]) < 1e-5
    assert tilts[0.0].min() < settled.min() - 0.1


def test_rate_integral_config_round_trips():
    env = QuadVectorEnv(1, action_mode="ctbr", rate_integral_gain=50.0)
    assert env.core.config["rate_integral_gain"] == (50.0, 50.0, 50.0)
    again = QuadVectorEnv(1, **{k: v for k, v in env.core.config.items() if k != "params"})
    assert again.core.config == env.core.config
    assert QuadVectorEnv(1).core.config["rate_integral_gain"] == (0.0, 0.0, 0.0)


def test_setpoint_delay_holds_the_last_setpoint_for_its_physics_steps():
    """ctbr with `setpoint_delay` d: a roll-rate step reaches the rate loop d physics steps
    into the env step, so after one step the roll rate is that of the undelayed loop after
    `substeps - d` physics steps (each a factor 1 - k dt closer to the command)."""
    rates = {}
    for d in (0, 2, 5):
        env = QuadVectorEnv(
            1,
            action_mode="ctbr",
            setpoint_delay=d,
            control_hz=100.0,
            substeps=5,
            init_pos_range=0.0,
            init_vel_range=0.0,
            init_rate_range=0.0,
            init_tilt_deg=0.0,
        )
        env.reset(seed=0)
        env.step(np.array([[0.0, 0.5, 0.0, 0.0]], np.float32))
        rates[d] = env.core.get_state()["body_rates"][0, 0]
        assert env.core.config["setpoint_delay"] == d
    target, k, dt = 0.5 * 6.0, 20.0, 1.0 / 500.0
    for d, w in rates.items():
        assert w == pytest.approx(target * (1 - (1 - k * dt) ** (5 - d)), rel=1e-9)
    assert rates[5] == 0.0
    ranged = QuadVectorEnv(1, action_mode="ctbr", setpoint_delay=(1, 4)).core.config
    assert ranged["setpoint_delay"] == (1, 4)
