"""Motor thrust curve, voltage cap and battery through the binding: the keys, closed forms,
the crazyflie_full preset, input errors, determinism."""

from __future__ import annotations

import numpy as np
import pytest

import quad_gym
from quad_gym import _native

pytestmark = pytest.mark.filterwarnings("error")

MOTOR_KEYS = (
    "thrust_curve",
    "motor_kv",
    "battery_capacity",
    "battery_resistance",
    "battery_ocv",
    "power_draw",
)


def test_keys_come_from_the_core_and_are_optional():
    assert set(MOTOR_KEYS) <= set(_native.OPTIONAL_PARAM_KEYS)
    assert set(MOTOR_KEYS) <= set(_native.PARAM_KEYS)
    for name in ("generic", "crazyflie", "crazyflie_aero"):
        p = quad_gym.QuadParams(name)
        assert p.thrust_curve == (0.0, 0.0) and p.motor_kv == 0.0 and p.battery_capacity == 0.0
    full = quad_gym.QuadParams("crazyflie_full")
    assert full.battery_capacity == 900.0 and full.battery_ocv[-1] == 4.2
    assert quad_gym.QuadParams.from_dict(full.to_dict()) == full


def test_thrust_at_a_known_speed_with_the_curve():
    # From rest at speed w on all four rotors: a = (4 F(w) - M g) / M, F = k2 f(x) w^2.
    p = quad_gym.QuadParams("crazyflie", thrust_curve=(0.8524, -0.3892))
    c1, c2 = p.thrust_curve
    w = 0.8 * p.max_motor_speed
    f = (1 + c1 * 0.8 + c2 * 0.64) / (1 + c1 + c2)
    assert p.rotor_thrust(w) == pytest.approx(p.k2 * f * w * w, rel=1e-15)
    sim = quad_gym.Sim(p, n=1, dt=1e-6)
    speeds = np.array(_native.MOTOR_SPINS) * w
    sim.set_state(motor_speeds=speeds)
    sim.step(speeds[None])
    a = sim.velocity[0, 2] / 1e-6
    assert a == pytest.approx(4 * p.k2 * f * w * w / p.mass - p.gravity, rel=1e-6)
    # The hover speed carries the weight under the curve.
    assert 4 * p.rotor_thrust(p.hover_speed()) == pytest.approx(p.hover_thrust(), rel=1e-12)


def test_speed_cap_at_a_known_voltage():
    # No sag: at charge 0.5 the voltage is V_oc(0.5) = 3.92 V and a full command reaches
    # motor_kv * 3.92 V.
    p = quad_gym.QuadParams("crazyflie_full", battery_resistance=0.0)
    sim = quad_gym.Sim(p, n=2, dt=1e-6)
    sim.set_battery_charge(0.5)
    assert sim.battery_voltage == pytest.approx([3.92, 3.92], abs=1e-12)
    full = np.tile(np.array(_native.MOTOR_SPINS) * p.max_motor_speed, (2, 1))
    sim.step(full)
    cap = p.motor_kv * 3.92
    assert p.reachable_speed(3.92) == pytest.approx(cap, rel=1e-15)
    np.testing.assert_allclose(np.abs(sim.motor_speeds), cap, rtol=1e-12)


def test_sag_at_a_known_current():
    p = quad_gym.QuadParams("crazyflie_full")
    v, i = p.battery_voltage(0.3, p.hover_speeds())
    v_oc = 3.87
    assert v == pytest.approx(v_oc - i * p.battery_resistance, abs=1e-14)
    assert v * i == pytest.approx(p.power_draw[0] + p.power_draw[1] * p.hover_thrust(), rel=1e-12)
    sim = quad_gym.Sim(p, n=1)
    sim.set_battery_charge(0.3)
    assert sim.battery_voltage[0] == pytest.approx(v, rel=1e-15)


def test_charge_after_a_known_constant_current_for_a_known_time():
    # Flat open-circuit voltage, no resistance, no cap: I = P / V is constant at hover.
    p = quad_gym.QuadParams(
        "crazyflie_full",
        battery_ocv=[3.7] * 11,
        battery_resistance=0.0,
        motor_kv=0.0,
        thrust_curve=(0.0, 0.0),
    )
    current = (p.power_draw[0] + p.power_draw[1] * p.hover_thrust()) / 3.7
    sim = quad_gym.Sim(p, n=4, dt=0.002)
    hover = np.tile(p.hover_speeds(), (4, 1))
    for _ in range(100):
        sim.step(hover, substeps=100)
    want = 1.0 - current * 20.0 / p.battery_capacity
    np.testing.assert_allclose(sim.battery_charge, want, rtol=0, atol=1e-12)
    sim.reset(env_ids=[2])
    assert sim.battery_charge[2] == 1.0


@pytest.mark.parametrize(
    ("override", "error", "match"),
    [
        ({"thrust_curve": (-1.0, 0.0)}, ValueError, r"thrust_curve: expected \(c1, c2\) whose"),
        ({"thrust_curve": (1.0, 2.0, 3.0)}, ValueError, r"thrust_curve: expected 2 numbers.*got 3"),
        ({"thrust_curve": "ab"}, TypeError, "thrust_curve: expected 2 numbers"),
        ({"motor_kv": -1.0}, ValueError, r"motor_kv: expected a finite value >= 0"),
        ({"motor_kv": 100.0}, ValueError, "motor_kv: expected a speed per volt that reaches"),
        ({"battery_capacity": float("nan")}, ValueError, "battery_capacity: expected"),
        ({"battery_resistance": -0.1}, ValueError, "battery_resistance: expected"),
        ({"battery_ocv": [4.0] * 10}, ValueError, r"battery_ocv: expected 11 numbers.*got 10"),
        ({"battery_ocv": [4.0 - 0.1 * k for k in range(11)]}, ValueError, r"battery_ocv\[1\]"),
        ({"power_draw": (1.0, -2.0)}, ValueError, r"power_draw\[1\]: expected"),
    ],
)
def test_bad_values_name_the_argument(override, error, match):
    with pytest.raises(error, match=match):
        quad_gym.QuadParams("crazyflie_full", **override)
    with pytest.raises(error, match=match):
        quad_gym.Sim({"preset": "crazyflie_full", **override})


def test_set_battery_charge_checks_its_input():
    sim = quad_gym.Sim("crazyflie_full", n=3)
    with pytest.raises(ValueError, match=r"charge: expected a state of charge in \[0, 1\]"):
        sim.set_battery_charge(1.5)
    with pytest.raises(ValueError, match=r"charge: expected shape \(2,\)"):
        sim.set_battery_charge([0.5, 0.5, 0.5], env_ids=[0, 1])
    with pytest.raises(TypeError):
        sim.set_battery_charge(True)
    sim.set_battery_charge([0.2, 0.4], env_ids=[2, 0])
    np.testing.assert_array_equal(sim.battery_charge, [0.4, 1.0, 0.2])


def test_same_trajectory_and_charge_at_any_thread_count():
    def run(threads):
        sim = quad_gym.Sim("crazyflie_full", n=300, num_threads=threads, integrator="rk4")
        rng = np.random.default_rng(0)
        base = np.array(sim.params.hover_speeds())
        for _ in range(20):
            sim.step(base * rng.uniform(0.7, 1.3, (300, 4)), substeps=5)
        return sim.get_state(), sim.battery_charge

    (s1, q1), (s2, q2) = run(1), run(2)
    for key in s1:
        np.testing.assert_array_equal(s1[key], s2[key])
    np.testing.assert_array_equal(q1, q2)
    assert (q1 < 1.0).all()
