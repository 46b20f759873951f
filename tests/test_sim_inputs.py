"""Input handling of ``quad_gym.Sim`` and ``quad_gym.QuadParams`` (docs/sim-api.md).

Bad input must raise ``ValueError`` (``quad_gym.QuadGymInputError``) or ``TypeError`` with
a message that names the argument, and must leave the whole batch unchanged. Good input
in any layout or float dtype must give the same result as float64 C arrays without
touching the caller's array.
"""

from __future__ import annotations

import contextlib
import math
import re

import numpy as np
import pytest
import reference_model as ref
from hypothesis import given, settings
from hypothesis import strategies as st

import quad_gym

N = 4
KEYS = ("position", "velocity", "rotation", "body_rates", "motor_speeds")
ROW_SHAPES = {
    "position": (3,),
    "velocity": (3,),
    "rotation": (3, 3),
    "body_rates": (3,),
    "motor_speeds": (4,),
}
SIGN = ref.THRUST_SIGN


def random_state(n, seed):
    """A flyable, non-trivial state for ``n`` envs (rotations are exactly orthonormal)."""
    rng = np.random.default_rng(seed)
    wh = quad_gym.QuadParams.preset("generic").hover_speed()
    return {
        "position": rng.normal(size=(n, 3)),
        "velocity": rng.normal(size=(n, 3)),
        "rotation": np.stack([ref.exp_so3(v) for v in rng.normal(size=(n, 3))]),
        "body_rates": rng.normal(size=(n, 3)),
        "motor_speeds": wh * SIGN * rng.uniform(0.9, 1.1, (n, 4)),
    }


def make_sim(n=N, seed=0):
    """A generic sim with a random state, a wind and some elapsed time."""
    sim = quad_gym.Sim("generic", n=n, num_threads=1)
    sim.set_state(**random_state(n, seed))
    sim.set_external_force(np.random.default_rng(seed + 1).normal(size=(n, 3)) * 0.1)
    sim.step(hover_cmds(sim), substeps=3)
    return sim


def hover_cmds(sim, scale=1.0):
    return np.tile(scale * sim.params.hover_speed() * SIGN, (sim.n, 1))


@pytest.fixture
def sim():
    return make_sim()


def assert_same_state(a, b):
    for key in KEYS:
        assert np.array_equal(a[key], b[key]), key


@contextlib.contextmanager
def rejected(sim, match, exc=ValueError):
    """Expect ``exc`` matching ``match`` and no change of ``sim``'s state or wind.

    The wind is not readable, so after the failed call the sim, which must come fresh
    from :func:`make_sim`, is stepped beside an untouched twin and both must stay equal.
    """
    before, t0 = sim.get_state(), sim.time
    with pytest.raises(exc, match=match) as info:
        yield info
    assert_same_state(sim.get_state(), before)
    assert sim.time == t0
    twin = make_sim(sim.n)
    assert_same_state(twin.get_state(), before)
    for s in (sim, twin):
        s.step(hover_cmds(s, 1.02), substeps=5)
    assert_same_state(sim.get_state(), twin.get_state())


def shape_msg(name, expected, got):
    """Regex for 'NAME: ... EXPECTED ... got GOT' with shapes as Python prints them."""
    return rf"{name}.*{re.escape(str(expected))}.*{re.escape(str(got))}"


# --- error classes ------------------------------------------------------------------


def test_error_classes():
    assert issubclass(quad_gym.QuadGymInputError, ValueError)
    assert issubclass(quad_gym.QuadGymInputError, quad_gym.QuadGymError)
    assert issubclass(quad_gym.QuadGymError, Exception)


def test_shape_error_is_quad_gym_input_error(sim):
    with rejected(sim, "motor_speeds") as info:
        sim.step(np.zeros((N, 3)))
    assert isinstance(info.value, quad_gym.QuadGymInputError)


# --- step -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "shape", [(N, 3), (N - 1, 4), (N + 1, 4), (N, 4, 1), (1, N, 4), (4 * N,), ()]
)
def test_step_rejects_wrong_shape(sim, shape):
    with rejected(sim, shape_msg("motor_speeds", (N, 4), shape)):
        sim.step(np.ones(shape))


JUNK_VALUES = {
    "none": None,
    "str": "fast",
    "str_array": np.full((N, 4), "1.0"),
    "object_none": np.full((N, 4), None, dtype=object),
    "object_mixed": np.array([[1.0, "a", None, {}]] * N, dtype=object),
    "nested_str": [["a", "b", "c", "d"]] * N,
    "dict": {"w": 1.0},
}


@pytest.mark.parametrize("junk", sorted(JUNK_VALUES))
def test_step_rejects_non_numeric(sim, junk):
    with rejected(sim, "motor_speeds", (TypeError, ValueError)):
        sim.step(JUNK_VALUES[junk])


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("where", [(0, 0), (N - 1, 3)])
def test_step_rejects_non_finite(sim, bad, where):
    cmd = hover_cmds(sim)
    cmd[where] = bad
    with rejected(sim, "motor_speeds"):
        sim.step(cmd)


@pytest.mark.parametrize("substeps", [0, -1, 1.5, "2", None])
def test_step_rejects_bad_substeps(sim, substeps):
    with rejected(sim, "substeps", (TypeError, ValueError)):
        sim.step(hover_cmds(sim), substeps=substeps)


def test_step_clips_commands_without_touching_the_callers_array(sim):
    w_max = sim.params.max_motor_speed
    cmd = np.tile([2 * w_max, -3 * w_max, 0.5 * w_max, -0.5 * w_max], (N, 1))
    keep = cmd.copy()
    twin = make_sim()
    sim.step(cmd, substeps=4)
    twin.step(np.clip(cmd, -w_max, w_max), substeps=4)
    assert np.array_equal(cmd, keep)
    assert_same_state(sim.get_state(), twin.get_state())


# --- set_state ------------------------------------------------------------------------


def bad_shapes(key):
    row = ROW_SHAPES[key]
    return [
        (N, *row[:-1], row[-1] + 1),
        (N - 1, *row),
        (N + 1, *row),
        (*row[:-1], row[-1] - 1),
        (N, *row, 1),
        (),
    ]


@pytest.mark.parametrize(("key", "shape"), [(k, s) for k in KEYS for s in bad_shapes(k)], ids=str)
def test_set_state_rejects_wrong_shape(sim, key, shape):
    value = np.ones(shape)
    if key == "rotation" and shape[-2:] == (3, 3):
        value = np.broadcast_to(np.eye(3), shape).copy()
    with rejected(sim, rf"{key}.*{re.escape(str(shape))}"):
        sim.set_state(**{key: value})


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("junk", sorted(set(JUNK_VALUES) - {"none"}))
def test_set_state_rejects_non_numeric(sim, key, junk):
    with rejected(sim, key, (TypeError, ValueError)):
        sim.set_state(**{key: JUNK_VALUES[junk]})


@pytest.mark.parametrize("key", KEYS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_set_state_rejects_non_finite(sim, key, bad):
    value = sim.get_state()[key]
    value[N - 1].flat[-1] = bad
    with rejected(sim, key):
        sim.set_state(**{key: value})


NOT_ROTATIONS = {
    "scaled": 1.01 * np.eye(3),
    "sheared": np.array([[1.0, 1e-3, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
    "perturbed_1e-5": ref.exp_so3([0.3, 0.2, 0.1]) + 1e-5,
    "reflection": np.diag([1.0, 1.0, -1.0]),
    "minus_identity": -np.eye(3),
    "zeros": np.zeros((3, 3)),
    "swapped_columns": ref.exp_so3([0.3, 0.2, 0.1])[:, [1, 0, 2]],
}


@pytest.mark.parametrize("name", sorted(NOT_ROTATIONS))
def test_set_state_rejects_non_rotation(sim, name):
    rot = np.tile(np.eye(3), (N, 1, 1))
    rot[1] = NOT_ROTATIONS[name]
    with rejected(sim, "rotation"):
        sim.set_state(rotation=rot)


def test_set_state_accepts_rotation_within_tolerance(sim):
    rot = ref.exp_so3([0.3, 0.2, 0.1]) + 1e-8
    assert ref.orthonormality_error(rot) < 1e-6
    sim.set_state(rotation=rot)
    np.testing.assert_allclose(sim.rotation, np.broadcast_to(rot, (N, 3, 3)), atol=1e-7)


def test_set_state_is_atomic(sim):
    with rejected(sim, "rotation"):
        sim.set_state(position=np.zeros((N, 3)), rotation=np.zeros((N, 3, 3)))
    other = make_sim()
    with rejected(other, "motor_speeds"):
        other.set_state(velocity=np.zeros(3), motor_speeds=np.full(4, math.nan))


# --- env ids --------------------------------------------------------------------------

BAD_ENV_IDS = {
    "too_big": [N],
    "way_too_big": [0, N + 100],
    "negative": [-1],
    "float": [0.5],
    "str": "0",
    "two_dim": [[0, 1]],
    "object": np.array([None], dtype=object),
}


@pytest.mark.parametrize("name", sorted(BAD_ENV_IDS))
def test_set_state_rejects_bad_env_ids(sim, name):
    ids = BAD_ENV_IDS[name]
    k = np.asarray(ids, dtype=object).size or 1
    with rejected(sim, "env_ids", (TypeError, ValueError)):
        sim.set_state(position=np.zeros((k, 3)), env_ids=ids)


@pytest.mark.parametrize("name", sorted(BAD_ENV_IDS))
def test_reset_rejects_bad_env_ids(sim, name):
    with rejected(sim, "env_ids", (TypeError, ValueError)):
        sim.reset(env_ids=BAD_ENV_IDS[name])


def test_set_state_rejects_rows_not_matching_env_ids(sim):
    with rejected(sim, shape_msg("position", (2, 3), (3, 3))):
        sim.set_state(position=np.zeros((3, 3)), env_ids=[0, 2])


def test_set_state_and_reset_touch_only_the_selected_envs(sim):
    before = sim.get_state()
    sim.set_state(position=[1.0, 2.0, 3.0], motor_speeds=np.zeros(4), env_ids=[1, 3])
    after = sim.get_state()
    np.testing.assert_array_equal(after["position"][[1, 3]], [[1.0, 2.0, 3.0]] * 2)
    np.testing.assert_array_equal(after["motor_speeds"][[1, 3]], 0.0)
    for key in KEYS:
        np.testing.assert_array_equal(after[key][[0, 2]], before[key][[0, 2]])
    sim.reset(env_ids=[2])
    reset = sim.get_state()
    np.testing.assert_array_equal(reset["position"][2], 0.0)
    np.testing.assert_array_equal(reset["rotation"][2], np.eye(3))
    wh = sim.params.hover_speed()
    np.testing.assert_allclose(reset["motor_speeds"][2], wh * SIGN, rtol=1e-15)
    for key in KEYS:
        np.testing.assert_array_equal(reset[key][[0, 1, 3]], after[key][[0, 1, 3]])


# --- external force -------------------------------------------------------------------


@pytest.mark.parametrize(
    "value",
    [
        np.zeros((N, 2)),
        np.zeros((N + 1, 3)),
        np.zeros(4),
        np.full(3, math.nan),
        np.full((N, 3), math.inf),
    ],
    ids=["n2", "n+1", "four", "nan", "inf"],
)
def test_set_external_force_rejects_bad_values(sim, value):
    with rejected(sim, "force"):
        sim.set_external_force(value)


@pytest.mark.parametrize("junk", sorted(JUNK_VALUES))
def test_set_external_force_rejects_non_numeric(sim, junk):
    with rejected(sim, "force", (TypeError, ValueError)):
        sim.set_external_force(JUNK_VALUES[junk])


# --- constructor ----------------------------------------------------------------------

BAD_CONSTRUCTOR_ARGS = [
    ({"params": "no-such-preset"}, r"params|preset", ValueError),
    ({"params": 3.5}, "params", (TypeError, ValueError)),
    ({"params": ["generic"]}, "params", (TypeError, ValueError)),
    ({"model": "bogus"}, "model", ValueError),
    ({"model": None}, "model", (TypeError, ValueError)),
    ({"integrator": "rk45"}, "integrator", ValueError),
    ({"integrator": 4}, "integrator", (TypeError, ValueError)),
    ({"n": 0}, r"\bn\b", ValueError),
    ({"n": -3}, r"\bn\b", (TypeError, ValueError)),
    ({"n": 2.5}, r"\bn\b", (TypeError, ValueError)),
    ({"n": "4"}, r"\bn\b", (TypeError, ValueError)),
    ({"dt": 0.0}, "dt", ValueError),
    ({"dt": -0.001}, "dt", ValueError),
    ({"dt": math.nan}, "dt", ValueError),
    ({"dt": math.inf}, "dt", ValueError),
    ({"dt": "0.01"}, "dt", (TypeError, ValueError)),
    ({"num_threads": 0}, "num_threads", ValueError),
    ({"num_threads": -2}, "num_threads", (TypeError, ValueError)),
    ({"num_threads": "2"}, "num_threads", (TypeError, ValueError)),
]


@pytest.mark.parametrize(
    ("kwargs", "match", "exc"),
    BAD_CONSTRUCTOR_ARGS,
    ids=[",".join(f"{k}={v!r}" for k, v in c[0].items()) for c in BAD_CONSTRUCTOR_ARGS],
)
def test_constructor_rejects_bad_arguments(kwargs, match, exc):
    with pytest.raises(exc, match=match):
        quad_gym.Sim(**kwargs)


@pytest.mark.parametrize("key", ["colour", "masss", "Mass"])
def test_unknown_params_keys_are_rejected(key):
    with pytest.raises(ValueError, match=key):
        quad_gym.Sim(params={"preset": "generic", key: 1.0})
    with pytest.raises(ValueError, match=key):
        quad_gym.QuadParams.from_dict({**quad_gym.QuadParams.preset("generic").to_dict(), key: 1.0})


def test_unknown_preset_in_dict_is_rejected():
    with pytest.raises(ValueError, match="no-such-preset"):
        quad_gym.Sim(params={"preset": "no-such-preset"})
    with pytest.raises(ValueError, match="no-such-preset"):
        quad_gym.QuadParams.preset("no-such-preset")


POSITIVE_SCALARS = ("mass", "arm_length", "k1", "k2", "gravity", "max_motor_speed")
NON_POSITIVE = (0.0, -1.0, math.nan, math.inf, -math.inf)


def bad_param_values():
    """(field, value) pairs that the docs make invalid: one field wrong at a time."""
    cases = [(f, v) for f in POSITIVE_SCALARS for v in NON_POSITIVE]
    cases += [("motor_time_constant", v) for v in (-0.01, math.nan, math.inf)]
    for i in range(3):
        for v in NON_POSITIVE:
            inertia = [0.01, 0.02, 0.03]
            inertia[i] = v
            cases.append(("inertia", tuple(inertia)))
        for v in (-0.1, math.nan, math.inf):
            drag = [0.1, 0.1, 0.1]
            drag[i] = v
            cases.append(("drag", tuple(drag)))
    cases += [("inertia", (0.01, 0.02)), ("inertia", (0.01, 0.02, 0.03, 0.04))]
    cases += [("drag", (0.1, 0.1)), ("layout", "diamond"), ("layout", "")]
    return cases


@pytest.mark.parametrize(("field", "value"), bad_param_values(), ids=str)
def test_bad_params_dict_is_rejected(field, value):
    with pytest.raises((TypeError, ValueError), match=field):
        quad_gym.Sim(params={"preset": "generic", field: value})


@pytest.mark.parametrize(("field", "value"), bad_param_values(), ids=str)
def test_bad_quad_params_is_rejected(field, value):
    kwargs = {**quad_gym.QuadParams.preset("generic").to_dict(), field: value}
    with pytest.raises((TypeError, ValueError), match=field):
        p = quad_gym.QuadParams(**kwargs)
        p.validate()
        quad_gym.Sim(params=p)


def test_good_params_are_accepted_and_round_trip():
    d = quad_gym.QuadParams.preset("generic").to_dict()
    d.update(motor_time_constant=0.0, drag=(0.0, 0.0, 0.0), layout="x", mass=1.5)
    p = quad_gym.QuadParams(**d)
    p.validate()
    assert quad_gym.QuadParams.from_dict(p.to_dict()).to_dict() == p.to_dict()
    sim = quad_gym.Sim(params=p)
    assert sim.params.mass == 1.5
    assert sim.params.layout == "x"
    assert quad_gym.Sim(params=d).params.to_dict() == p.to_dict()


@pytest.mark.parametrize("attr", ["n", "dt", "model", "integrator", "params", "time"])
def test_sim_attributes_are_read_only(sim, attr):
    value = getattr(sim, attr)
    with pytest.raises(AttributeError):
        setattr(sim, attr, value)


# --- accepted layouts and dtypes --------------------------------------------------------


def variants(a):
    """The same values as float32, Fortran order, strided view, read-only and list."""
    strided = np.zeros((*a.shape, 2))
    strided[..., 1] = a
    readonly = a.copy()
    readonly.setflags(write=False)
    return {
        "float32": a.astype(np.float32),
        "fortran": np.asfortranarray(a),
        "strided": strided[..., 1],
        "reversed": a[::-1].copy()[::-1],
        "readonly": readonly,
        "list": a.tolist(),
    }


def as_float64(x):
    """What the sim must see: the values of ``x`` as float64."""
    return np.asarray(x, dtype=np.float64)


VARIANT_NAMES = sorted(variants(np.zeros((2, 3))))


@pytest.mark.parametrize("variant", VARIANT_NAMES)
def test_step_accepts_any_layout_and_float_dtype(variant):
    cmd = hover_cmds(make_sim()) * np.random.default_rng(5).uniform(0.95, 1.05, (N, 4))
    x = variants(cmd)[variant]
    keep = np.array(x, copy=True)
    a, b = make_sim(), make_sim()
    a.step(x, substeps=5)
    b.step(np.ascontiguousarray(as_float64(x)), substeps=5)
    assert_same_state(a.get_state(), b.get_state())
    np.testing.assert_array_equal(np.asarray(x), keep)


@pytest.mark.parametrize("variant", VARIANT_NAMES)
@pytest.mark.parametrize("key", KEYS)
def test_set_state_accepts_any_layout_and_float_dtype(key, variant):
    value = random_state(N, 9)[key]
    x = variants(value)[variant]
    keep = np.array(x, copy=True)
    a, b = make_sim(), make_sim()
    a.set_state(**{key: x})
    b.set_state(**{key: np.ascontiguousarray(as_float64(x))})
    assert_same_state(a.get_state(), b.get_state())
    np.testing.assert_array_equal(a.get_state()[key], as_float64(x))
    np.testing.assert_array_equal(np.asarray(x), keep)


@pytest.mark.parametrize("variant", VARIANT_NAMES)
def test_set_external_force_accepts_any_layout_and_float_dtype(variant):
    force = np.random.default_rng(6).normal(size=(N, 3))
    x = variants(force)[variant]
    keep = np.array(x, copy=True)
    a, b = make_sim(), make_sim()
    a.set_external_force(x)
    b.set_external_force(np.ascontiguousarray(as_float64(x)))
    for s in (a, b):
        s.step(hover_cmds(s), substeps=5)
    assert_same_state(a.get_state(), b.get_state())
    np.testing.assert_array_equal(np.asarray(x), keep)


def test_env_ids_accept_any_integer_array(sim):
    expected = make_sim()
    expected.set_state(position=np.ones(3), env_ids=[1, 3])
    for ids in (
        [1, 3],
        np.array([1, 3], dtype=np.int32),
        np.array([1, 3], dtype=np.uint64),
        (1, 3),
    ):
        sim.set_state(position=np.ones(3), env_ids=ids)
        assert_same_state(sim.get_state(), expected.get_state())


def test_get_state_returns_fresh_float64_copies(sim):
    st1 = sim.get_state()
    for key in KEYS:
        arr = st1[key]
        assert arr.dtype == np.float64
        assert arr.shape == (N,) + ROW_SHAPES[key]
        arr[...] = 123.0
        via_attr = getattr(sim, key)
        via_attr[...] = 456.0
    assert_same_state(sim.get_state(), make_sim().get_state())


def test_set_state_broadcasts_a_single_row(sim):
    rot = ref.exp_so3([0.1, 0.2, 0.3])
    sim.set_state(position=[1.0, 2.0, 3.0], rotation=rot, motor_speeds=np.arange(4.0))
    st1 = sim.get_state()
    np.testing.assert_array_equal(st1["position"], [[1.0, 2.0, 3.0]] * N)
    np.testing.assert_array_equal(st1["rotation"], [rot] * N)
    np.testing.assert_array_equal(st1["motor_speeds"], [np.arange(4.0)] * N)


# --- set_state / get_state round trip (hypothesis) ------------------------------------

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@st.composite
def unit_quaternions(draw):
    q = np.array([draw(st.floats(-1.0, 1.0)) for _ in range(4)])
    if np.linalg.norm(q) < 1e-3:
        q = np.array([1.0, 0.0, 0.0, 0.0])
    return q / np.linalg.norm(q)


def quat_to_rot(q):
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@st.composite
def state_updates(draw):
    ids = draw(
        st.one_of(
            st.none(),
            st.lists(st.integers(0, N - 1), min_size=1, max_size=N, unique=True),
        )
    )
    k = N if ids is None else len(ids)
    w_max = quad_gym.QuadParams.preset("generic").max_motor_speed
    update = {}
    for key in sorted(draw(st.sets(st.sampled_from(KEYS), min_size=1))):
        broadcast = draw(st.booleans())
        m = 1 if broadcast else k
        if key == "rotation":
            value = np.stack([quat_to_rot(draw(unit_quaternions())) for _ in range(m)])
        elif key == "motor_speeds":
            value = np.array(
                draw(st.lists(st.floats(-w_max, w_max), min_size=4 * m, max_size=4 * m))
            )
        else:
            value = np.array(draw(st.lists(finite, min_size=3 * m, max_size=3 * m)))
        value = value.reshape((m,) + ROW_SHAPES[key])
        update[key] = value[0] if broadcast else value
    return ids, update


@settings(max_examples=60, deadline=None)
@given(steps=st.lists(state_updates(), min_size=1, max_size=4))
def test_set_state_get_state_round_trip(steps):
    sim = quad_gym.Sim("generic", n=N, num_threads=1)
    mirror = sim.get_state()
    for ids, update in steps:
        sim.set_state(env_ids=ids, **update)
        sel = slice(None) if ids is None else np.asarray(ids)
        for key, value in update.items():
            mirror[key][sel] = value
        assert_same_state(sim.get_state(), mirror)
    assert sim.time == 0.0
