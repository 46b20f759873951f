"""Air effects of the airframe (ground effect, rotor drag) through the Python API: closed
forms, the crazyflie_aero preset, input errors, determinism."""

from __future__ import annotations

import numpy as np
import pytest

import quad_gym
from quad_gym.sb3 import QuadVecEnv


def test_the_effects_are_off_by_default():
    for name in ("generic", "crazyflie"):
        p = quad_gym.QuadParams(name)
        assert p.ground_effect == 0.0 and p.rotor_drag == (0.0, 0.0, 0.0)
        assert p.ground_effect_gain(0.0) == 1.0


def test_crazyflie_aero_preset_and_dict_round_trip():
    p = quad_gym.QuadParams("crazyflie_aero")
    assert "crazyflie_aero" in quad_gym.QuadParams.presets()
    assert p.ground_effect == 1.0 and p.rotor_drag == (9.1785e-7, 9.1785e-7, 10.311e-7)
    assert p.rotor_radius == pytest.approx(0.0231348)
    d = p.to_dict()
    assert quad_gym.QuadParams.from_dict(d) == p
    assert {"ground_effect", "rotor_radius", "rotor_drag"} <= set(d)
    # Same hover speed and thrust-to-weight as the plain Crazyflie.
    assert p.hover_speed() == quad_gym.QuadParams("crazyflie").hover_speed()
    # Cheeseman-Bennett: 16/15 at one rotor radius, clamped to 4/3 at and below R/2.
    r = p.rotor_radius
    assert p.ground_effect_gain(r) == pytest.approx(16 / 15, rel=1e-15)
    assert p.ground_effect_gain(0.0) == pytest.approx(4 / 3, rel=1e-15)


@pytest.mark.parametrize("integrator", ["euler", "rk4"])
def test_ground_effect_lifts_a_hover_by_one_fifteenth_at_one_radius(integrator):
    p = quad_gym.QuadParams("crazyflie", ground_effect=1.0)
    dt = 1e-6
    sim = quad_gym.Sim(p, n=2, dt=dt, integrator=integrator)
    sim.set_state(position=np.array([[0.0, 0.0, p.rotor_radius], [0.0, 0.0, 1e3]]))
    sim.step(np.tile(p.hover_speeds(), (2, 1)))
    acc = sim.velocity[:, 2] / dt
    assert acc[0] == pytest.approx(p.gravity / 15, rel=1e-6)
    assert abs(acc[1]) < 1e-6  # out of ground effect: hover


def test_rotor_drag_force_at_one_metre_per_second():
    p = quad_gym.QuadParams("crazyflie_aero")
    dt = 1e-6
    sim = quad_gym.Sim(p, n=1, dt=dt)
    sim.set_state(position=[[0.0, 0.0, 5.0]], velocity=[[1.0, 0.0, 0.0]])
    sim.step(np.array([p.hover_speeds()]))
    force = p.mass * sim.velocity[0, 0] - p.mass * 1.0
    want = -p.rotor_drag[0] * 4 * p.hover_speed() * 1.0 * dt
    assert force == pytest.approx(want, rel=1e-5)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"ground_effect": 3.0}, ValueError, "ground_effect: expected a value in"),
        ({"ground_effect": -1.0}, ValueError, "ground_effect"),
        ({"rotor_radius": 0.0}, ValueError, "rotor_radius: expected a finite value > 0"),
        ({"rotor_drag": (1e-7, 1e-7)}, ValueError, "rotor_drag: expected 3 numbers, got 2"),
        ({"rotor_drag": (0.0, -1e-7, 0.0)}, ValueError, r"rotor_drag\[1\]"),
        ({"rotor_drag": "abc"}, TypeError, "rotor_drag: expected 3 numbers"),
        ({"ground_effect": "big"}, TypeError, "ground_effect"),
    ],
)
def test_bad_effect_parameters_name_the_key(kwargs, error, match):
    with pytest.raises(error, match=match):
        quad_gym.QuadParams("crazyflie", **kwargs)
    with pytest.raises(error, match=match):
        quad_gym.Sim({"preset": "crazyflie", **kwargs})


def test_env_accepts_the_effects_and_is_deterministic_across_threads():
    params = {"preset": "crazyflie_aero", "motor_time_constant": 0.03}
    runs = []
    for threads in (1, 2):
        venv = QuadVecEnv(num_envs=300, params=params, target=(0, 0, 0.1), num_threads=threads)
        venv.seed(3)
        obs = venv.reset()
        rng = np.random.default_rng(0)
        for _ in range(20):
            venv.step_async(rng.uniform(-0.3, 0.3, (300, 4)).astype(np.float32))
            obs, *_ = venv.step_wait()
        runs.append(obs)
    np.testing.assert_array_equal(runs[0], runs[1])


def test_near_the_ground_the_effects_change_the_flight():
    """The same commands climb faster in ground effect: the option reaches the env."""
    heights = []
    for params in ("crazyflie", "crazyflie_aero"):
        venv = QuadVecEnv(
            num_envs=1,
            params=params,
            target=(0.0, 0.0, 0.03),
            init_pos_range=0.0,
            init_vel_range=0.0,
            init_tilt_deg=0.0,
            init_rate_range=0.0,
        )
        venv.seed(0)
        venv.reset()
        for _ in range(10):
            venv.step_async(np.zeros((1, 4), np.float32))
            venv.step_wait()
        heights.append(venv.core.get_state()["position"][0, 2])
    # At 3 cm (1.3 rotor radii) the gain is about 1.04: the hover action climbs.
    assert heights[0] == pytest.approx(0.03, abs=1e-9)
    assert heights[1] > 0.03 + 1e-3


def test_the_transfer_scenario_puts_every_effect_into_the_env():
    pytest.importorskip("stable_baselines3")
    from train import evaluate as ev

    group = ev.TRANSFER_SCENARIOS["hover"]["transfer"][0]
    config = ev._scenario_config("hover", group, "generic", 10)
    p = config["params"]
    assert p["ground_effect"] == 1.0 and p["rotor_drag"][0] == ev.GENERIC_ROTOR_DRAG
    assert p["mass"] == quad_gym.QuadParams("generic").mass  # the nominal airframe otherwise
    assert config["action_delay"] == 2 and config["motor_time_constant"] == 0.03
    assert config["wind_speed"] == 2.0 and config["obs_noise"]["position"] == 0.005
    # The drag relative to the weight at hover is the Crazyflie's.
    generic = quad_gym.QuadParams("generic")
    ratio = ev.GENERIC_ROTOR_DRAG * 4 * generic.hover_speed() / generic.hover_thrust()
    assert ratio == pytest.approx(0.021, rel=0.01)
    # Flown, it differs from the same starts without the effects.
    ctrl = ev.Geometric("hover")
    plain = ev.fly(
        ctrl, "hover", ev.TRANSFER_SCENARIOS["hover"]["offsets + wind 2"], 8, 5, steps=50
    )
    real = ev.fly(ctrl, "hover", [group], 8, 5, steps=50)
    np.testing.assert_array_equal(plain.position[0], real.position[0])
    assert np.max(np.abs(plain.position[-1] - real.position[-1])) > 1e-3


def test_domain_randomization_scales_the_effects():
    from quad_gym import _native

    dr = {"ground_effect": 0.5, "rotor_drag": 0.4}
    core = _native.VecCore(64, {"params": "crazyflie_aero", "domain_randomization": dr})
    core.reset(seed=0)
    base = quad_gym.QuadParams("crazyflie_aero")
    ks = np.array([core.params_of(i)["ground_effect"] for i in range(64)])
    drags = np.array([core.params_of(i)["rotor_drag"] for i in range(64)])
    assert np.all(np.abs(ks / base.ground_effect - 1) <= 0.5) and np.ptp(ks) > 0.3
    factor = drags / np.array(base.rotor_drag)
    # One factor for the three coefficients, within the range.
    np.testing.assert_allclose(factor, factor[:, :1].repeat(3, axis=1), rtol=1e-12)
    assert np.all(np.abs(factor - 1) <= 0.4) and np.ptp(factor) > 0.2
    assert core.params_of(0)["mass"] == base.mass  # nothing else drawn


def test_a_uniform_domain_randomization_leaves_the_effects_fixed():
    from quad_gym import _native

    a = _native.VecCore(8, {"params": "crazyflie_aero", "domain_randomization": 0.2})
    b = _native.VecCore(8, {"params": "crazyflie", "domain_randomization": 0.2})
    a.reset(seed=1)
    b.reset(seed=1)
    for i in range(8):
        pa, pb = a.params_of(i), b.params_of(i)
        assert pa["ground_effect"] == 1.0 and pa["rotor_drag"] == [9.1785e-7, 9.1785e-7, 10.311e-7]
        # The same draws of the five other fields as without the effects.
        assert (pa["mass"], pa["k2"]) == (pb["mass"], pb["k2"])


def test_a_ground_effect_range_beyond_two_is_rejected():
    from quad_gym import _native

    with pytest.raises(ValueError, match="domain_randomization: expected a ground_effect range"):
        _native.VecCore(
            1,
            {
                "params": {"preset": "crazyflie", "ground_effect": 1.5},
                "domain_randomization": {"ground_effect": 0.5},
            },
        )
