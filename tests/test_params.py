"""The model's conventions (motor spins, allocation, parameter keys, hover speed) are the
Rust core's: the Python names read them, for every preset and for random airframes."""

from __future__ import annotations

import dataclasses
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import quad_gym
from quad_gym import _native
from quad_gym.baselines import (
    MOTOR_SPINS,
    VehicleParams,
    allocation_matrix,
    as_params,
    motor_speeds_to_wrench,
)

pytestmark = pytest.mark.filterwarnings("error")

PRESETS = quad_gym.QuadParams.presets()
FIELDS = dataclasses.fields(VehicleParams)


@st.composite
def airframes(draw):
    """Parameter dicts the core accepts: positive constants, triangle-inequality inertia,
    a top speed above the hover speed."""
    unit = st.floats(0.0, 1.0)
    log = lambda lo, hi: lo * (hi / lo) ** draw(unit)  # noqa: E731
    a, b = log(1e-6, 1e-1), log(1e-6, 1e-1)
    c = abs(a - b) + (a + b - abs(a - b)) * draw(st.floats(0.01, 0.99))
    d = {
        "mass": log(0.01, 10.0),
        "inertia": (a, b, c),
        "arm_length": log(0.02, 1.0),
        "k1": log(1e-13, 1e-6),
        "k2": log(1e-10, 1e-4),
        "gravity": log(1.0, 30.0),
        "layout": draw(st.sampled_from(["plus", "x"])),
    }
    hover = np.sqrt(d["mass"] * d["gravity"] / (4.0 * d["k2"]))
    d["max_motor_speed"] = float(hover * draw(st.floats(1.01, 4.0)))
    return d


def assert_reads_the_core(params):
    """The baselines' derived values are the core's, bit for bit."""
    core = quad_gym.QuadParams.from_dict(as_params(params).to_dict())
    p = as_params(params)
    assert p.hover_speed() == core.hover_speed()
    np.testing.assert_array_equal(p.hover_motor_speeds(), core.hover_speeds())
    assert p.hover_thrust() == core.hover_thrust()
    assert p.max_rotor_thrust() == core.max_rotor_thrust()
    b = allocation_matrix(params)
    np.testing.assert_array_equal(b, core.allocation())
    # In rotor-thrust coordinates u_i = k2 sigma_i s_i the allocation is the simulator's
    # mixer, with sigma the spins.
    np.testing.assert_allclose(
        b * (core.k2 * MOTOR_SPINS), core.mixer(), rtol=1e-15, atol=1e-15 * core.k2
    )
    # The forward mixer gives the core's hover balance: weight carried, no torque. It keeps
    # k2 constant, so with a thrust curve it balances at the curve-free hover speed.
    speeds = np.array(core.hover_speeds())
    if core.thrust_curve != (0.0, 0.0):
        speeds = np.sqrt(core.hover_thrust() / (4.0 * core.k2)) * MOTOR_SPINS
    thrust, torque = motor_speeds_to_wrench(speeds, p)
    assert thrust == pytest.approx(core.hover_thrust(), rel=1e-12)
    np.testing.assert_allclose(torque, 0.0, atol=1e-12 * core.hover_thrust())


@pytest.mark.parametrize("preset", PRESETS)
def test_presets_read_the_core(preset):
    assert_reads_the_core(preset)
    assert_reads_the_core(quad_gym.QuadParams(preset))


@settings(max_examples=200, deadline=None)
@given(d=airframes())
def test_random_airframes_read_the_core(d):
    assert_reads_the_core(d)


@pytest.mark.parametrize("preset", PRESETS)
def test_motor_spins_are_the_cores_signs(preset):
    core = quad_gym.QuadParams(preset)
    np.testing.assert_array_equal(MOTOR_SPINS, _native.MOTOR_SPINS)
    # The sign of each motor's hover speed and of its thrust per unit |w| w.
    np.testing.assert_array_equal(np.sign(core.hover_speeds()), MOTOR_SPINS)
    np.testing.assert_array_equal(np.sign(core.mixer()[0]), MOTOR_SPINS)
    with pytest.raises(ValueError, match="read-only"):
        MOTOR_SPINS[0] = -1.0


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("mode", [True, "thrust"])
def test_training_interface_hovers_at_the_cores_hover_speeds(preset, mode):
    from train.interface import Interface

    core = quad_gym.QuadParams(preset)
    interface = Interface(preset, nominal_actions=mode)
    assert interface.w_hover == core.hover_speed()
    np.testing.assert_array_equal(
        interface.act(np.zeros((2, 4))), np.tile(np.float32(core.hover_speeds()), (2, 1))
    )


def test_key_lists_partition_the_cores_fields():
    keys = _native.PARAM_KEYS
    assert set(_native.REQUIRED_PARAM_KEYS).isdisjoint(_native.OPTIONAL_PARAM_KEYS)
    assert sorted(_native.REQUIRED_PARAM_KEYS + _native.OPTIONAL_PARAM_KEYS) == sorted(keys)
    for preset in PRESETS:
        assert tuple(quad_gym.QuadParams(preset).to_dict()) == keys
    # VehicleParams holds every key, and needs exactly the required ones.
    assert {f.name for f in FIELDS} == set(keys)
    no_default = {
        f.name
        for f in FIELDS
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    }
    assert no_default == set(_native.REQUIRED_PARAM_KEYS)


@pytest.mark.parametrize("preset", PRESETS)
def test_every_key_round_trips(preset):
    core = quad_gym.QuadParams(preset)
    d = core.to_dict()
    assert quad_gym.QuadParams.from_dict(d) == core
    assert quad_gym.QuadParams(**d) == core
    p = pickle.loads(pickle.dumps(as_params(d)))
    assert quad_gym.QuadParams.from_dict(p.to_dict()) == core
    assert p.hover_speed() == core.hover_speed()


def test_only_the_optional_keys_may_be_left_out():
    full = quad_gym.QuadParams("crazyflie").to_dict()
    required = {k: full[k] for k in _native.REQUIRED_PARAM_KEYS}
    assert as_params(required).mass == full["mass"]
    for key in _native.REQUIRED_PARAM_KEYS:
        partial = {k: v for k, v in required.items() if k != key}
        with pytest.raises(ValueError, match=rf"params: missing keys \['{key}'\]"):
            as_params(partial)

        class Attrs:
            pass

        attrs = Attrs()
        for k, v in partial.items():
            setattr(attrs, k, v)
        with pytest.raises(TypeError, match=rf"without \['{key}'\]"):
            as_params(attrs)


@pytest.mark.parametrize(
    "call",
    [
        lambda: quad_gym.QuadParams(massa=1.0),
        lambda: quad_gym.QuadParams.from_dict({"massa": 1.0}),
        lambda: quad_gym.Sim(params={"massa": 1.0}),
        lambda: as_params({"preset": "generic", "massa": 1.0}),
        lambda: as_params({"massa": 1.0}),
    ],
)
def test_an_unknown_key_is_rejected_by_name(call):
    with pytest.raises(ValueError, match=r"params: unknown keys? \[?['\"]massa['\"]") as info:
        call()
    assert "mass, inertia, arm_length" in str(info.value), "the message lists the keys"


@pytest.mark.parametrize(
    ("change", "error", "message"),
    [
        ({"mass": None}, TypeError, "mass: expected a number, got None"),
        ({"k2": "big"}, ValueError, "k2: expected a number, got 'big'"),
        ({"rotor_drag": 1.0}, TypeError, "rotor_drag: expected 3 numbers, got 1.0"),
    ],
)
def test_bad_values_are_rejected_by_name(change, error, message):
    with pytest.raises(error, match=f"^{message}$"):
        as_params({"preset": "generic", **change})
