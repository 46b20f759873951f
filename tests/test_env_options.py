"""Realism and task options change behaviour as documented (docs/environment.md): domain
randomization, motor lag, wind, gusts, observation noise, action delay, reward weights."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import quad_gym
from quad_gym.env import QuadEnv
from quad_gym.vector_env import QuadVectorEnv

CALM = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0, "init_rate_range": 0.0}
BASE = quad_gym.QuadParams.preset("generic").to_dict()
F32_MAX = np.finfo(np.float32).max


def clean_obs(core):
    """The noise-free state part of the observation (indices 0-17) from the true state."""
    st = core.get_state()
    n = core.num_envs
    return np.concatenate(
        [
            st["position"] - core.targets(),
            st["velocity"],
            st["rotation"].reshape(n, 9),
            st["body_rates"],
        ],
        axis=1,
    )


# -- domain randomization -----------------------------------------------------------------


def test_no_randomization_uses_the_preset():
    env = QuadVectorEnv(4)
    env.reset(seed=0)
    for i in range(4):
        p = env.core.params_of(i)
        for key in ("mass", "k1", "k2", "arm_length"):
            assert p[key] == BASE[key]


def test_domain_randomization_float_scales_all_five_within_range():
    env = QuadVectorEnv(64, domain_randomization=0.2)
    env.reset(seed=1)
    params = [env.core.params_of(i) for i in range(64)]
    for key in ("mass", "k1", "k2", "arm_length"):
        ratio = np.array([p[key] for p in params]) / BASE[key]
        assert np.all(np.abs(ratio - 1) <= 0.2 + 1e-12), key
        assert ratio.std() > 0.05, key  # spread over the range, not fixed
    inertia = np.array([p["inertia"] for p in params]) / np.array(BASE["inertia"])
    assert np.all(np.abs(inertia - 1) <= 0.2 + 1e-12) and inertia.std() > 0.05
    np.testing.assert_allclose(inertia[:, 0], inertia[:, 2])  # one factor for the tensor
    first = params[0]["mass"]
    env.reset(seed=2)
    assert env.core.params_of(0)["mass"] != first  # redrawn per reset


def test_domain_randomization_dict_scales_only_named_fields():
    env = QuadVectorEnv(16, domain_randomization={"mass": 0.3})
    env.reset(seed=3)
    masses = [env.core.params_of(i)["mass"] for i in range(16)]
    assert len(set(masses)) == 16
    assert all(env.core.params_of(i)["k2"] == BASE["k2"] for i in range(16))


def test_domain_randomization_of_motor_scale_draws_each_rotor_alone():
    env = QuadVectorEnv(64, domain_randomization={"motor_scale": 0.3})
    env.reset(seed=4)
    params = [env.core.params_of(i) for i in range(64)]
    scales = np.array([p["motor_scale"] for p in params])
    assert scales.shape == (64, 4)
    assert np.all(np.abs(scales - 1) <= 0.3) and np.all(scales.std(axis=0) > 0.1)
    # Independent per rotor: within an airframe the four differ.
    assert np.all(np.ptp(scales, axis=1) > 0)
    assert all(p["mass"] == BASE["mass"] and p["k2"] == BASE["k2"] for p in params)
    # The default uniform float leaves the rotors balanced.
    env = QuadVectorEnv(8, domain_randomization=0.2)
    env.reset(seed=4)
    assert all(env.core.params_of(i)["motor_scale"] == [1.0] * 4 for i in range(8))


def test_domain_randomization_of_motor_scale_is_checked_at_its_ends():
    with pytest.raises(ValueError, match=r"domain_randomization\.motor_scale: expected"):
        QuadVectorEnv(4, domain_randomization={"motor_scale": 1.0})
    with pytest.raises(ValueError, match="motor_scale range that keeps every rotor"):
        QuadVectorEnv(
            4,
            params={"motor_scale": [1.8, 1.0, 1.0, 1.0]},
            domain_randomization={"motor_scale": 0.2},
        )


def test_domain_randomization_changes_the_flight():
    def fall(dr):
        env = QuadEnv(domain_randomization=dr, **CALM)
        env.reset(seed=4)
        for _ in range(30):
            obs, *_ = env.step(np.full(4, 0.3, np.float32))
        return obs

    assert not np.allclose(fall(None), fall({"mass": 0.3}))


# -- motor lag ----------------------------------------------------------------------------


def test_motor_time_constant_lags_the_command():
    def first_motor_after_full_throttle(tau):
        env = QuadEnv(motor_time_constant=tau, **CALM)
        env.reset(seed=0)
        env.step(np.ones(4, np.float32))
        return env.core.get_state()["motor_speeds"][0, 0]

    wh = np.sqrt(BASE["mass"] * BASE["gravity"] / (4 * BASE["k2"]))
    w_max = BASE["max_motor_speed"]
    assert first_motor_after_full_throttle(None) == pytest.approx(w_max)
    lagged = first_motor_after_full_throttle(0.05)
    expected = w_max - (w_max - wh) * np.exp(-0.01 / 0.05)  # first order, 10 ms step
    assert wh < lagged < w_max
    assert lagged == pytest.approx(expected, rel=0.02)


LAGS = (0.0, 0.02, 0.06, 0.08)


def test_per_motor_time_constants_each_lag_their_own_motor():
    """One lag per motor, as an airframe key and as the env option: after a full-throttle
    step each motor's speed is its own first-order response (motor 1 without lag at once)."""
    wh = np.sqrt(BASE["mass"] * BASE["gravity"] / (4 * BASE["k2"]))
    w_max = BASE["max_motor_speed"]
    spins = np.sign(quad_gym.QuadParams("generic").hover_speeds())
    want = [w_max - (w_max - wh) * np.exp(-0.01 / t) if t > 0 else w_max for t in LAGS]
    for kwargs in (
        {"params": {"preset": "generic", "motor_time_constant": list(LAGS)}},
        {"motor_time_constant": np.array(LAGS)},
    ):
        env = gymnasium.make("Quad-v0", **kwargs, **CALM)
        env.reset(seed=0)
        env.step(np.ones(4, np.float32))
        w = env.unwrapped.core.get_state()["motor_speeds"][0] * spins
        np.testing.assert_allclose(w, want, rtol=1e-12)
        assert env.unwrapped.core.params_of(0)["motor_time_constant"] == list(LAGS)


def test_four_equal_time_constants_are_the_scalar_bitwise():
    def run(**kw):
        env = QuadVectorEnv(4, **kw)
        env.reset(seed=3)
        return [env.step(np.full((4, 4), 0.2, np.float32))[0] for _ in range(10)]

    scalar = run(motor_time_constant=0.03)
    for same in (
        run(motor_time_constant=[0.03] * 4),
        run(params={"preset": "generic", "motor_time_constant": (0.03,) * 4}),
    ):
        for a, b in zip(scalar, same, strict=True):
            np.testing.assert_array_equal(a, b)
    assert not np.array_equal(scalar[-1], run(motor_time_constant=[0.03, 0.03, 0.03, 0.06])[-1])
    # The scalar form is what reads back when all four agree.
    assert (
        QuadVectorEnv(1, motor_time_constant=[0.03] * 4).core.config["motor_time_constant"] == 0.03
    )
    p = quad_gym.QuadParams("generic", motor_time_constant=[0.03] * 4)
    assert p.motor_time_constant == 0.03 and p == quad_gym.QuadParams(
        "generic", motor_time_constant=0.03
    )


def test_per_motor_time_constants_round_trip():
    p = quad_gym.QuadParams("crazyflie", motor_time_constant=LAGS)
    assert p.motor_time_constant == LAGS
    assert p.to_dict()["motor_time_constant"] == list(LAGS)
    assert quad_gym.QuadParams.from_dict(p.to_dict()) == p
    assert "motor_time_constant=[0.0, 0.02, 0.06, 0.08]" in repr(p)
    sim = quad_gym.Sim(params=p.to_dict())
    assert sim.params.motor_time_constant == LAGS
    env = QuadVectorEnv(2, params=p)
    assert env.core.params_of(1)["motor_time_constant"] == list(LAGS)
    env = QuadVectorEnv(2, motor_time_constant=LAGS)
    assert env.core.config["motor_time_constant"] == list(LAGS)
    assert QuadVectorEnv(1).core.config["motor_time_constant"] is None


@pytest.mark.parametrize(
    ("value", "error", "message"),
    [
        (
            (0.0, 0.02, -0.06, 0.08),
            ValueError,
            r"motor_time_constant\[2\]: expected a finite value >= 0",
        ),
        ((-0.01,) * 4, ValueError, r"motor_time_constant: expected a finite value >= 0"),
        (-0.01, ValueError, r"motor_time_constant: expected a finite value >= 0"),
        ((0.0, 0.02, 0.06), ValueError, r"motor_time_constant: expected 4 numbers, one per motor"),
        ("fast", TypeError, r"motor_time_constant: expected a number"),
        ([0.0, "a", 0.0, 0.0], TypeError, r"motor_time_constant: expected"),
    ],
)
def test_per_motor_time_constants_bad_values_name_the_key(value, error, message):
    with pytest.raises(error, match=message):
        QuadVectorEnv(1, motor_time_constant=value)
    with pytest.raises(error, match=message):
        quad_gym.QuadParams("generic", motor_time_constant=value)
    with pytest.raises(error, match=message):
        gymnasium.make("Quad-v0", params={"preset": "generic", "motor_time_constant": value})


def test_a_nan_time_constant_in_the_airframe_names_its_entry():
    with pytest.raises(ValueError, match=r"motor_time_constant\[1\]: expected"):
        quad_gym.QuadParams("generic", motor_time_constant=[0.0, np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"motor_time_constant: expected finite"):
        QuadVectorEnv(1, motor_time_constant=[0.0, np.nan, 0.0, 0.0])


# -- wind and gusts -----------------------------------------------------------------------


def test_constant_wind_pushes_downwind():
    env = QuadVectorEnv(8, wind_speed=2.0, **CALM)
    env.reset(seed=5)
    wind = env.core.wind()
    np.testing.assert_allclose(np.linalg.norm(wind[:, :2], axis=1), 2.0)
    np.testing.assert_array_equal(wind[:, 2], 0.0)
    assert len({tuple(w) for w in wind.round(6)}) == 8  # direction per instance
    for _ in range(50):
        env.step(np.zeros((8, 4), np.float32))
    v = env.core.get_state()["velocity"]
    cos = np.sum(v[:, :2] * wind[:, :2], axis=1) / (np.linalg.norm(v[:, :2], axis=1) * 2.0)
    assert np.all(cos > 0.99)
    # F = c M g (v_wind - v): about 0.98 N on the 1 kg airframe, 0.5 s of it
    speed = np.linalg.norm(v[:, :2], axis=1)
    assert np.all((speed > 0.3) & (speed < 0.6))


def test_wind_speed_range_drawn_per_episode():
    env = QuadVectorEnv(64, wind_speed=(1.0, 3.0))
    env.reset(seed=6)
    speed = np.linalg.norm(env.core.wind(), axis=1)
    assert np.all((speed >= 1.0) & (speed <= 3.0)) and speed.std() > 0.3


def test_no_wind_by_default():
    env = QuadVectorEnv(4)
    env.reset(seed=0)
    env.step(np.zeros((4, 4)))
    np.testing.assert_array_equal(env.core.wind(), 0.0)


def test_gusts_have_the_configured_spread_and_correlation_time():
    n = 512
    env = QuadVectorEnv(
        n, gust_std=0.5, gust_tau=0.5, max_distance=100.0, ground=False, max_tilt_deg=180.0, **CALM
    )
    env.reset(seed=7)
    w0 = env.core.wind()
    assert w0.std() == pytest.approx(0.5, rel=0.1)  # stationary from the start
    env.step(np.zeros((n, 4), np.float32))
    w1 = env.core.wind()
    assert not np.array_equal(w0, w1)
    assert np.corrcoef(w0.ravel(), w1.ravel())[0, 1] > 0.95  # exp(-0.01 / 0.5) = 0.98
    for _ in range(99):
        env.step(np.zeros((n, 4), np.float32))
    w100 = env.core.wind()
    assert w100.std() == pytest.approx(0.5, rel=0.1)
    assert abs(np.corrcoef(w0.ravel(), w100.ravel())[0, 1] - np.exp(-2)) < 0.12


# -- observation noise --------------------------------------------------------------------


def test_observation_noise_float_applies_to_the_state_part_only():
    env = QuadVectorEnv(256, obs_noise=0.1)
    assert env.single_observation_space.high[6] == F32_MAX  # rotation noise: unbounded
    obs, _ = env.reset(seed=8)
    obs, *_ = env.step(np.full((256, 4), 0.25, np.float32))
    err = obs[:, :18] - clean_obs(env.core)
    assert err.std() == pytest.approx(0.1, rel=0.05)
    assert abs(err.mean()) < 0.01
    np.testing.assert_array_equal(obs[:, 18:22], 0.25)


def test_observation_noise_dict_applies_to_named_fields():
    env = QuadVectorEnv(256, obs_noise={"velocity": 0.2})
    assert env.single_observation_space.high[6] == 1.0  # rotation exact: stays bounded
    obs, _ = env.reset(seed=9)
    err = obs[:, :18] - clean_obs(env.core)
    assert err[:, 3:6].std() == pytest.approx(0.2, rel=0.05)
    np.testing.assert_allclose(err[:, :3], 0.0, atol=1e-6)
    np.testing.assert_allclose(err[:, 6:18], 0.0, atol=1e-5)


def test_no_noise_observation_is_the_state():
    env = QuadVectorEnv(8)
    obs, _ = env.reset(seed=10)
    np.testing.assert_allclose(obs[:, :18], clean_obs(env.core), atol=1e-5)


# -- per-motor scale ----------------------------------------------------------------------


def test_motor_scale_weak_rotor_first_step_matches_the_mixer():
    """Hovering in rad_s mode with motor 1 at 85%: the first env step's body-rate change is
    the torque the mixer gives for the lost 15% (to the gyroscopic term), and the nominal
    airframe's hover command is the one offered."""
    scale = (0.85, 1.0, 1.0, 1.0)
    env = QuadVectorEnv(
        2, motor_scale=scale, action_mode="rad_s", control_hz=1000.0, substeps=1, **CALM
    )
    env.reset(seed=0)
    p = quad_gym.QuadParams("generic", motor_scale=scale)
    nominal = quad_gym.QuadParams("generic")
    assert env.core.params_of(0)["motor_scale"] == list(scale)
    assert env.core.config["motor_scale"] == list(scale)
    np.testing.assert_array_equal(env.core.hover_action(), np.float32(nominal.hover_speeds()))
    hover = np.tile(env.core.hover_action(), (2, 1))
    env.step(hover)
    w = env.core.get_state()["body_rates"][0]
    s = np.abs(hover[0].astype(np.float64)) * hover[0]
    _, *tau = np.array(p.mixer()) @ s
    np.testing.assert_allclose(w[1:], np.array(tau[1:]) / np.array(p.inertia[1:]) * 1e-3, rtol=1e-6)
    assert tau[1] == pytest.approx(0.15 * p.arm_length * p.k2 * s[0], rel=1e-6)
    assert tau[2] == pytest.approx(0.15 * p.k1 * s[0], rel=1e-6)


def test_motor_scale_default_and_ones_are_the_nominal_airframe():
    def run(**kw):
        env = QuadVectorEnv(4, **kw)
        env.reset(seed=3)
        return [env.step(np.full((4, 4), 0.2, np.float32))[0] for _ in range(5)]

    for a, b in zip(run(), run(motor_scale=[1, 1, 1, 1]), strict=True):
        np.testing.assert_array_equal(a, b)
    assert QuadVectorEnv(1).core.config["motor_scale"] is None


@pytest.mark.parametrize(
    ("value", "error", "message"),
    [
        ((1.0, 1.0, 1.0), ValueError, r"motor_scale: expected 4 numbers, one per motor"),
        ((1.0, 0.0, 1.0, 1.0), ValueError, r"motor_scale\[1\]: expected .*\(0, 2\]"),
        ((1.0, 1.0, 2.5, 1.0), ValueError, r"motor_scale\[2\]: expected"),
        ((1.0, 1.0, 1.0, float("nan")), ValueError, r"motor_scale: expected finite"),
        ("abcd", TypeError, r"motor_scale: expected an array of real numbers"),
    ],
)
def test_motor_scale_bad_values_name_the_key(value, error, message):
    with pytest.raises(error, match=message):
        QuadVectorEnv(1, motor_scale=value)


def test_motor_scale_airframe_field_round_trips_and_is_validated():
    p = quad_gym.QuadParams("crazyflie", motor_scale=(1.0, 0.5, 1.0, 1.0))
    assert p.motor_scale == (1.0, 0.5, 1.0, 1.0)
    assert quad_gym.QuadParams.from_dict(p.to_dict()) == p
    nominal = np.array(quad_gym.QuadParams("crazyflie").mixer())
    np.testing.assert_array_equal(np.array(p.mixer()), nominal * [1.0, 0.5, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"motor_scale\[0\]: expected"):
        quad_gym.QuadParams("generic", motor_scale=(0.0, 1.0, 1.0, 1.0))
    with pytest.raises(ValueError, match="motor_scale: expected 4 numbers, one per motor, got 3"):
        quad_gym.QuadParams("generic", motor_scale=(1.0, 1.0, 1.0))


# -- action delay -------------------------------------------------------------------------


def test_action_delay_shifts_the_command():
    def first_motor(delay):
        env = QuadEnv(action_delay=delay, **CALM)
        env.reset(seed=0)
        speeds = []
        for t in range(5):
            env.step(np.full(4, 0.5 if t == 0 else 0.0, np.float32))
            speeds.append(env.core.get_state()["motor_speeds"][0, 0])
        return np.array(speeds)

    now, late = first_motor(0), first_motor(2)
    wh = now[1]
    assert now[0] > wh and np.allclose(now[1:], wh)
    assert np.allclose(late[[0, 1, 3, 4]], wh) and late[2] == pytest.approx(now[0])


@pytest.mark.parametrize("mode", ["normalized", "rad_s"])
def test_action_delay_observes_the_action_sent_not_the_one_in_effect(mode):
    """The previous-action columns hold the last action sent (docs/env-core.md), while the
    motors run the one sent action_delay steps before."""
    env = QuadVectorEnv(2, action_mode=mode, action_delay=2, **CALM)
    env.reset(seed=0)
    wm = env.core.params_of(0)["max_motor_speed"]
    step = 0.2 if mode == "normalized" else 100.0
    sent = [np.tile(env.core.hover_action() + step * (t + 1), (2, 1)) for t in range(4)]
    nominal = np.array(quad_gym.QuadParams("generic").hover_speeds())
    for t, a in enumerate(sent):
        obs, *_ = env.step(a)
        want = a if mode == "normalized" else np.float32(a.astype(np.float64) / wm)
        np.testing.assert_array_equal(obs[:, 18:22], want)
        if mode == "rad_s":
            applied = sent[t - 2].astype(np.float64) if t >= 2 else np.tile(nominal, (2, 1))
            np.testing.assert_array_equal(env.core.get_state()["motor_speeds"], applied)


def _delays(env, steps=6):
    """Each instance's action delay in its first episode, steps: when a one-step pulse of
    full throttle reaches its first motor."""
    env.reset(seed=11)
    n = env.num_envs
    wm = env.core.params_of(0)["max_motor_speed"]
    found = np.full(n, -1)
    for t in range(steps):
        a = np.ones((n, 4), np.float32) if t == 0 else np.zeros((n, 4), np.float32)
        env.step(a)
        found[env.core.get_state()["motor_speeds"][:, 0] == wm] = t
    return found


def test_an_action_delay_range_draws_each_episodes_delay_reproducibly():
    env = QuadVectorEnv(48, action_delay=(1, 3), **CALM)
    assert env.core.config["action_delay"] == (1, 3)
    d = _delays(env)
    assert set(d) == {1, 2, 3}
    np.testing.assert_array_equal(_delays(QuadVectorEnv(48, action_delay=[1, 3], **CALM)), d)
    # Per instance, whatever the batch: instance i draws from its own stream.
    np.testing.assert_array_equal(_delays(QuadVectorEnv(5, action_delay=(1, 3), **CALM)), d[:5])
    # A one-value range is that fixed delay.
    np.testing.assert_array_equal(_delays(QuadVectorEnv(6, action_delay=(2, 2), **CALM)), [2] * 6)
    np.testing.assert_array_equal(_delays(QuadVectorEnv(6, action_delay=2, **CALM)), [2] * 6)


@pytest.mark.parametrize(
    ("value", "error", "message"),
    [
        ((3, 1), ValueError, r"action_delay: expected a delay or a range \(lo, hi\)"),
        ((0, 1, 2), ValueError, "action_delay: expected a number of steps or a .* got 3 values"),
        ((0, 1.5), TypeError, "action_delay: expected an int"),
        ((-1, 2), ValueError, "action_delay: expected an int >= 0"),
        ("2", TypeError, "action_delay: expected an int"),
    ],
)
def test_action_delay_bad_ranges_name_the_key(value, error, message):
    with pytest.raises(error, match=message):
        QuadVectorEnv(2, action_delay=value)


def test_motor_lag_randomisation_draws_each_motor_alone():
    env = QuadVectorEnv(
        32, motor_time_constant=0.04, domain_randomization={"motor_time_constant": 0.5}
    )
    env.reset(seed=5)
    taus = np.array([env.core.params_of(i)["motor_time_constant"] for i in range(32)])
    assert taus.shape == (32, 4)
    assert np.all((taus >= 0.02) & (taus < 0.06)) and np.all(np.ptp(taus, axis=1) > 0)
    assert taus.min() < 0.025 and taus.max() > 0.055
    assert env.core.config["domain_randomization"]["motor_time_constant"] == 0.5
    with pytest.raises(ValueError, match=r"domain_randomization\.motor_time_constant"):
        QuadVectorEnv(2, domain_randomization={"motor_time_constant": 1.0})


def test_battery_charge_range_starts_each_episode_part_discharged():
    env = QuadVectorEnv(32, params="crazyflie_full", battery_charge=(0.3, 0.8), **CALM)
    env.reset(seed=2)
    q = env.core.battery_charge()
    assert q.shape == (32,) and q.dtype == np.float64
    assert np.all((q >= 0.3) & (q < 0.8)) and q.min() < 0.4 and q.max() > 0.7
    assert env.core.config["battery_charge"] == (0.3, 0.8)
    # A lower charge sags the voltage, so the same hover command spins the motors slower
    # once the cap bites: the emptiest instance climbs least on full throttle.
    for _ in range(20):
        env.step(np.ones((32, 4), np.float32))
    z = env.core.get_state()["position"][:, 2]
    assert z[np.argmin(q)] < z[np.argmax(q)]
    full = QuadVectorEnv(4, params="crazyflie_full", **CALM)
    full.reset(seed=2)
    np.testing.assert_array_equal(full.core.battery_charge(), 1.0)
    for bad in [1.5, (0.8, 0.3), (-0.1, 0.5), float("nan")]:
        with pytest.raises(ValueError, match="battery_charge: expected"):
            QuadVectorEnv(2, battery_charge=bad)


# -- reward -------------------------------------------------------------------------------


def test_default_reward_formula():
    env = QuadEnv()
    env.reset(seed=11)
    a = np.array([0.2, -0.1, 0.4, 0.0], np.float32)
    _, reward, terminated, _, _ = env.step(a)
    st = env.core.get_state()
    e = st["position"][0] - env.core.targets()[0]
    expected = (
        1.0
        - np.linalg.norm(e)
        - 0.05 * np.linalg.norm(st["velocity"][0])
        - 0.05 * np.linalg.norm(st["body_rates"][0])
        - 0.01 * np.sum(a.astype(float) ** 2)
    )
    assert not terminated
    assert reward == pytest.approx(expected, abs=1e-6)


def test_reward_weights_override():
    zero = {"pos": 0.0, "vel": 0.0, "rate": 0.0, "action": 0.0}
    env = QuadEnv(reward={"alive": 2.5, **zero})
    env.reset(seed=12)
    assert env.step(np.full(4, 0.3))[1] == 2.5


def test_crash_penalty():
    env = QuadEnv(
        max_distance=1e-3,
        reward={"alive": 0.0, "pos": 0.0, "vel": 0.0, "rate": 0.0, "action": 0.0, "crash": 7.0},
    )
    env.reset(seed=13)
    _, reward, terminated, _, info = env.step(np.zeros(4))
    assert terminated and info["crashed"] and reward == -7.0
