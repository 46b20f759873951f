"""The options that act during an episode (docs/environment.md): sensor latency
(``obs_delay``), wind over episode time (``wind_schedule``, ``gust_bursts``) and the
external-force hook (``set_external_force``) on every entry point, against their closed
forms; bad inputs raise naming the argument; results do not depend on N or threads."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import quad_gym
from quad_gym import _native
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.vector_env import QuadVectorEnv

register_envs()

CALM = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0, "init_rate_range": 0.0}
#: Long episodes that end only by a crash.
OPEN = {"max_episode_steps": 0, "max_distance": 1e6}


def rollout(n, steps, seed=3, **kwargs):
    """Observations (steps + 1, n, obs_dim), rewards and positions of seeded random flights."""
    env = QuadVectorEnv(n, **kwargs)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(0)
    out, rewards, pos = [obs], [], []
    for _ in range(steps):
        obs, r, *_ = env.step(rng.uniform(-0.3, 0.3, (n, 4)).astype(np.float32))
        out.append(obs)
        rewards.append(r)
        pos.append(env.core.get_state()["position"])
    return np.array(out), np.array(rewards), np.array(pos)


# -- sensor latency -----------------------------------------------------------------------


@pytest.mark.parametrize("task", ["hover", "waypoint"])
@pytest.mark.parametrize("k", [1, 3])
def test_obs_delay_is_the_undelayed_stream_shifted_by_k(task, k):
    kw = {"task": task, "obs_noise": 0.02, **OPEN}
    now, r_now, p_now = rollout(4, 40, **kw)
    late, r_late, p_late = rollout(4, 40, obs_delay=k, **kw)
    # The flight, rewards and noise draws are the undelayed run's.
    np.testing.assert_array_equal(r_late, r_now)
    np.testing.assert_array_equal(p_late, p_now)
    measured = [c for c in range(late.shape[2]) if not 18 <= c < 22]  # not the previous action
    for t in range(len(late)):
        # Before k steps have passed: the episode's first observation.
        seen = now[max(t - k, 0)]
        np.testing.assert_array_equal(late[t][:, measured], seen[:, measured])
        np.testing.assert_array_equal(late[t][:, 18:22], now[t][:, 18:22])


def test_obs_delay_shows_the_start_again_after_an_autoreset():
    env = QuadVectorEnv(1, obs_delay=2, max_episode_steps=4)
    obs, _ = env.reset(seed=0)
    first = obs.copy()
    seen = []
    for _ in range(8):
        obs, *_, info = env.step(np.zeros((1, 4), np.float32))
        if info["reset"][0]:
            first = obs.copy()
        seen.append(np.array_equal(obs[:, :18], first[:, :18]))
    # Steps 1-2 show the start, 3-4 the flight, step 5 resets, 6-7 show its start, 8 moves.
    assert seen == [True, True, False, False, True, True, True, False]


def test_obs_delay_feeds_the_controllers_the_delayed_measurement():
    from train.controllers import measured_state

    core = _native.VecCore(2, {"obs_delay": 2, **CALM})
    obs = core.reset(seed=0)
    for _ in range(3):
        obs = core.step(np.full((2, 4), 0.3, np.float32))[0]
    m = measured_state(obs, core)
    np.testing.assert_allclose(m["velocity"], obs[:, 3:6].astype(np.float64))
    assert not np.allclose(m["velocity"], core.get_state()["velocity"])


# -- wind over episode time ---------------------------------------------------------------


def wind_and_velocity(steps, **kwargs):
    """core.wind() (the wind of each step) and the x velocity after it, from a hover."""
    env = QuadEnv(**CALM, **OPEN, **kwargs)
    env.reset(seed=0)
    winds, vx = [], []
    for _ in range(steps):
        env.step(np.zeros(4, np.float32))
        winds.append(env.core.wind()[0])
        vx.append(env.core.get_state()["velocity"][0, 0])
    return np.array(winds), np.array(vx)


def test_a_wind_step_pushes_from_its_time_on():
    schedule = [(2.0, (0.0, 0.0, 0.0)), (2.0, (4.0, 0.0, 0.0))]
    wind, vx = wind_and_velocity(300, wind_schedule=schedule)
    t = np.arange(300) / 100.0  # each step's start, s
    np.testing.assert_array_equal(wind[:, 0], np.where(t < 2.0, 0.0, 4.0))
    assert np.all(np.abs(vx[:200]) < 1e-12) and np.all(vx[200:] > 1e-3)
    # The first pushed step, from rest: a = F / M = c g w for T = 0.01 s.
    assert vx[200] == pytest.approx(0.05 * 9.81 * 4.0 * 0.01, rel=1e-3)


def test_a_wind_ramp_is_linear_in_time():
    wind, _ = wind_and_velocity(400, wind_schedule=[(1.0, (0, 0, 0)), (3.0, (4, -2, 0))])
    t = np.arange(400) / 100.0
    ramp = np.clip(2.0 * (t - 1.0), 0.0, 4.0)
    np.testing.assert_allclose(wind[:, 0], ramp, atol=1e-12)
    np.testing.assert_allclose(wind[:, 1], -ramp / 2, atol=1e-12)
    # A (k, 4) array of (time, vx, vy, vz) rows is the same schedule.
    same, _ = wind_and_velocity(400, wind_schedule=np.array([[1.0, 0, 0, 0], [3.0, 4, -2, 0]]))
    np.testing.assert_array_equal(same, wind)


def test_the_schedule_adds_to_the_constant_wind_and_gusts():
    kw = {"wind_speed": 2.0, "gust_std": 0.3, **CALM}
    plain = QuadVectorEnv(3, **kw)
    sched = QuadVectorEnv(3, wind_schedule=[(0.0, (1.0, 0.0, -0.5))], **kw)
    plain.reset(seed=4)
    sched.reset(seed=4)
    for _ in range(20):
        a = np.zeros((3, 4), np.float32)
        plain.step(a)
        sched.step(a)
    np.testing.assert_allclose(sched.core.wind() - plain.core.wind(), [[1.0, 0.0, -0.5]] * 3)


def test_gust_bursts_shake_only_while_they_last():
    wind, _ = wind_and_velocity(500, gust_bursts=[(1.0, 1.0, 1.5)])
    t = np.arange(500) / 100.0
    assert np.all(wind[t < 1.0] == 0.0)
    during = np.abs(wind[(t >= 1.2) & (t < 2.0)]).max()
    assert during > 0.5
    assert np.abs(wind[t >= 4.0]).max() < 0.05 * during  # decays after the burst


@pytest.mark.parametrize(
    "key, value, error, match",
    [
        ("wind_schedule", [(1.0, (0, 0, 0)), (0.5, (1, 0, 0))], ValueError, "non-decreasing"),
        ("wind_schedule", [(0.0, (0, 0))], ValueError, r"wind_schedule\[0\]"),
        ("wind_schedule", [(0.0, (np.nan, 0, 0))], ValueError, "wind_schedule"),
        ("wind_schedule", "gusty", TypeError, "wind_schedule"),
        ("wind_schedule", [(0.0, "east")], TypeError, r"wind_schedule\[0\]\[1\]"),
        ("gust_bursts", [(1.0, 0.0, 0.5)], ValueError, "duration > 0"),
        ("gust_bursts", [(1.0, 0.5)], ValueError, r"gust_bursts: expected \(start s"),
        ("obs_delay", -1, ValueError, "obs_delay"),
        ("obs_delay", 10_001, ValueError, "obs_delay"),
        ("obs_delay", 1.0, TypeError, "obs_delay"),
    ],
)
def test_bad_values_name_the_key(key, value, error, match):
    with pytest.raises(error, match=match):
        QuadVectorEnv(1, **{key: value})


def test_config_round_trips_and_defaults_are_off():
    core = _native.VecCore(1, {})
    assert core.config["obs_delay"] == 0
    assert core.config["wind_schedule"] == [] and core.config["gust_bursts"] == []
    cfg = {"wind_schedule": [(0.5, (1, 2, 3))], "gust_bursts": [(1, 2, 0.5)], "obs_delay": 2}
    again = _native.VecCore(1, _native.VecCore(1, cfg).config).config
    assert again["wind_schedule"] == [(0.5, [1.0, 2.0, 3.0])]
    assert again["gust_bursts"] == [(1.0, 2.0, 0.5)] and again["obs_delay"] == 2


# -- external force -----------------------------------------------------------------------


def first_step_velocity(env, hover):
    env.reset(seed=0)
    env.unwrapped.set_external_force(np.array([0.4, -0.2, 0.3]))
    env.step(hover)
    return env.unwrapped.core.get_state()["velocity"]


def test_a_constant_force_accelerates_a_hover_by_f_over_m():
    env = gym.make("Quad-v0", **CALM)
    m = env.unwrapped.core.params_of(0)["mass"]
    v = first_step_velocity(env, np.zeros(4, np.float32))[0]
    # Thrust balances weight at hover: one 0.01 s step gives v = F T / m.
    np.testing.assert_allclose(v, np.array([0.4, -0.2, 0.3]) * 0.01 / m, rtol=1e-9, atol=1e-15)
    np.testing.assert_array_equal(env.unwrapped.core.external_force(), [[0.4, -0.2, 0.3]])


def test_the_force_is_held_through_resets_until_set_again():
    env = QuadEnv(**CALM)
    env.reset(seed=0)
    env.set_external_force([0.0, 0.0, 1.0])
    env.reset(seed=0)
    env.step(np.zeros(4))
    z1 = env.core.get_state()["velocity"][0, 2]
    assert z1 > 1e-4
    env.set_external_force(np.zeros(3, np.float32))
    env.reset(seed=0)
    env.step(np.zeros(4))
    assert abs(env.core.get_state()["velocity"][0, 2]) < 1e-9


def test_vector_entry_points_take_one_force_per_instance():
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from quad_gym.sb3 import QuadVecEnv

    forces = np.array([[0.5, 0, 0], [0, -0.5, 0], [0, 0, 0]], np.float32)
    vec = gym.make_vec("Quad-v0", num_envs=3, vectorization_mode="vector_entry_point", **CALM)
    vec.reset(seed=1)
    vec.unwrapped.set_external_force(forces)
    vec.step(np.zeros((3, 4), np.float32))
    sb3 = VecNormalize(VecMonitor(QuadVecEnv(num_envs=3, **CALM)))
    sb3.seed(1)
    sb3.reset()
    sb3.set_external_force(forces)
    sb3.step(np.zeros((3, 4), np.float32))
    for core in (vec.unwrapped.core, sb3.unwrapped.core):
        v = core.get_state()["velocity"]
        assert v[0, 0] > 0 and v[1, 1] < 0 and abs(v[2]).max() < 1e-9
        np.testing.assert_array_equal(core.external_force(), forces.astype(np.float64))
    # One row for every instance.
    vec.unwrapped.set_external_force([0.0, 0.0, 2.0])
    np.testing.assert_array_equal(vec.unwrapped.core.external_force()[:, 2], [2.0] * 3)


@pytest.mark.parametrize(
    "forces, error, match",
    [
        (np.zeros((2, 3)), ValueError, r"forces: expected shape \(num_envs, 3\) = \(3, 3\)"),
        (np.zeros(4), ValueError, r"forces: expected shape"),
        ([[0, 0, np.inf]] * 3, ValueError, "forces: expected finite values"),
        (np.full(3, np.nan), ValueError, "forces: expected finite values"),
        ("up", TypeError, "forces: expected an array of real numbers"),
        (None, TypeError, "forces"),
        (np.ones((3, 3), bool), TypeError, "forces: expected an array of real numbers"),
        (np.ones((3, 3), complex), TypeError, "forces"),
    ],
)
def test_bad_forces_raise_and_change_nothing(forces, error, match):
    env = QuadVectorEnv(3)
    env.reset(seed=0)
    env.set_external_force(np.ones((3, 3)))
    with pytest.raises(error, match=match):
        env.set_external_force(forces)
    np.testing.assert_array_equal(env.core.external_force(), np.ones((3, 3)))


def test_set_external_force_after_close_raises():
    env = QuadEnv()
    env.close()
    with pytest.raises(gym.error.ClosedEnvironmentError, match="set_external_force"):
        env.set_external_force([0.0, 0.0, 1.0])


# -- external torque ----------------------------------------------------------------------


@pytest.mark.parametrize("integrator", ["euler", "rk4"])
@pytest.mark.parametrize("model", ["rigid", "seed"])
def test_a_constant_torque_spins_a_hover_up_at_tau_t_over_i(integrator, model):
    env = QuadEnv(integrator=integrator, model=model, **CALM)
    inertia = np.array(env.core.params_of(0)["inertia"])
    for axis in (2, 0):
        env.reset(seed=0)
        torque = np.zeros(3)
        torque[axis] = 0.003
        env.set_external_torque(torque)
        for _ in range(5):
            env.step(np.zeros(4, np.float32))
        w = env.core.get_state()["body_rates"][0]
        # About one principal axis at hover: no gyroscopic term, no rotor torque.
        assert w[axis] == pytest.approx(0.003 * 0.05 / inertia[axis], rel=1e-9)
        assert np.count_nonzero(w) == 1
        np.testing.assert_array_equal(env.core.external_torque(), [torque])
    env.set_external_torque(np.zeros(3))
    env.reset(seed=0)
    env.step(np.zeros(4, np.float32))
    np.testing.assert_array_equal(env.core.get_state()["body_rates"], 0.0)


def test_a_zero_torque_changes_nothing_bitwise():
    def run(torque):
        env = QuadVectorEnv(5, **EVERYTHING)
        env.reset(seed=4)
        if torque is not None:
            env.set_external_torque(torque)
        rng = np.random.default_rng(2)
        return np.array([env.step(rng.uniform(-0.4, 0.4, (5, 4)))[0] for _ in range(30)])

    plain = run(None)
    np.testing.assert_array_equal(run(np.zeros((5, 3))), plain)
    np.testing.assert_array_equal(run([0.0, -0.0, 0.0]), plain)
    assert not np.array_equal(run([0.0, 0.0, 1e-3]), plain)


def test_vector_entry_points_take_one_torque_per_instance():
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from quad_gym.sb3 import QuadVecEnv

    torques = np.array([[0.002, 0, 0], [0, -0.002, 0], [0, 0, 0]], np.float32)
    vec = gym.make_vec("Quad-v0", num_envs=3, vectorization_mode="vector_entry_point", **CALM)
    vec.reset(seed=1)
    vec.unwrapped.set_external_torque(torques)
    vec.step(np.zeros((3, 4), np.float32))
    sb3 = VecNormalize(VecMonitor(QuadVecEnv(num_envs=3, **CALM)))
    sb3.seed(1)
    sb3.reset()
    sb3.set_external_torque(torques)
    sb3.step(np.zeros((3, 4), np.float32))
    env = gym.make("Quad-v0", **CALM)
    env.reset(seed=1)
    env.unwrapped.set_external_torque(torques[0])
    env.step(np.zeros(4, np.float32))
    for core in (vec.unwrapped.core, sb3.unwrapped.core, env.unwrapped.core):
        w = core.get_state()["body_rates"]
        assert w[0, 0] > 0 and abs(w[0, 1:]).max() == 0
        if core.num_envs == 3:
            assert w[1, 1] < 0 and abs(w[2]).max() == 0
            np.testing.assert_array_equal(core.external_torque(), torques.astype(np.float64))
    # One row for every instance; held through resets.
    vec.unwrapped.set_external_torque([0.0, 0.0, 2e-3])
    vec.reset(seed=2)
    np.testing.assert_array_equal(vec.unwrapped.core.external_torque()[:, 2], [2e-3] * 3)


@pytest.mark.parametrize(
    "torques, error, match",
    [
        (np.zeros((2, 3)), ValueError, r"torques: expected shape \(num_envs, 3\) = \(3, 3\)"),
        (np.zeros(4), ValueError, r"torques: expected shape"),
        ([[0, 0, np.inf]] * 3, ValueError, "torques: expected finite values"),
        (np.full(3, np.nan), ValueError, "torques: expected finite values"),
        ("spin", TypeError, "torques: expected an array of real numbers"),
        (None, TypeError, "torques"),
        (np.ones((3, 3), bool), TypeError, "torques: expected an array of real numbers"),
        (np.ones((3, 3), complex), TypeError, "torques"),
    ],
)
def test_bad_torques_raise_and_change_nothing(torques, error, match):
    env = QuadVectorEnv(3)
    env.reset(seed=0)
    env.set_external_torque(np.ones((3, 3)))
    with pytest.raises(error, match=match):
        env.set_external_torque(torques)
    np.testing.assert_array_equal(env.core.external_torque(), np.ones((3, 3)))


def test_set_external_torque_after_close_raises():
    env = QuadEnv()
    env.close()
    with pytest.raises(gym.error.ClosedEnvironmentError, match="set_external_torque"):
        env.set_external_torque([0.0, 0.0, 1.0])


def test_sim_takes_a_body_torque_too():
    sim = quad_gym.Sim(n=2, params="generic")
    sim.set_external_torque([[0.0, 0.0, 0.004], [0.0, 0.0, 0.0]])
    sim.step(np.tile(sim.params.hover_speeds(), (2, 1)), substeps=10)
    w = sim.get_state()["body_rates"]
    i33 = sim.params.inertia[2]
    assert w[0, 2] == pytest.approx(0.004 * 10 * sim.dt / i33, rel=1e-9)
    np.testing.assert_array_equal(w[1], 0.0)
    np.testing.assert_array_equal(sim.external_torque(), [[0.0, 0.0, 0.004], [0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="torque: expected"):
        sim.set_external_torque([0.0, np.nan, 0.0])
    with pytest.raises(TypeError, match="torque"):
        sim.set_external_torque("twist")
    np.testing.assert_array_equal(sim.external_torque()[0], [0.0, 0.0, 0.004])
    sim.reset()
    np.testing.assert_array_equal(sim.external_torque(), 0.0)


# -- determinism --------------------------------------------------------------------------

EVERYTHING = {
    "obs_delay": 2,
    "wind_schedule": [(0.1, (0, 0, 0)), (0.3, (3, -1, 0))],
    "gust_bursts": [(0.05, 0.2, 0.6)],
    "wind_speed": (0.5, 2.0),
    "gust_std": 0.2,
    "obs_noise": 0.01,
    "max_episode_steps": 25,
}


def forces_for(n):
    i = np.arange(n)
    return np.stack([0.1 * (i % 5), -0.05 * (i % 3), np.full(n, 0.2)], axis=1)


def test_same_seed_same_flights_at_any_batch_size_and_thread_count():
    """600 instances span three groups of 256, split between threads."""
    steps = 30
    rng = np.random.default_rng(9)
    actions = rng.uniform(-0.4, 0.4, (steps, 600, 4)).astype(np.float32)

    def run(n, threads, config):
        env = QuadVectorEnv(n, num_threads=threads, **config)
        env.reset(seed=11)
        env.set_external_force(forces_for(n))
        env.set_external_torque(1e-3 * forces_for(n)[:, ::-1])
        return np.array([env.step(a[:n])[0] for a in actions])

    for config in (EVERYTHING, {}):
        big = run(600, 2, config)
        np.testing.assert_array_equal(run(600, 1, config), big)
        np.testing.assert_array_equal(run(7, 1, config), big[:, :7])


def test_a_delay_line_too_large_for_memory_is_refused_by_num_envs():
    """Every row of a sensor delay line is written at reset, so its size is bounded before
    allocation: 1000 instances x 10,000 rows (over 2^23) is refused, naming the fix."""
    with pytest.raises(ValueError, match=r"num_envs: expected num_envs \* obs_delay <= 8388608"):
        _native.VecCore(1000, {"obs_delay": 10_000})
