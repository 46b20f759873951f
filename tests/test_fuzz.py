"""Property-based fuzz of the arguments of ``quad_gym.Sim``, ``gymnasium.make_vec("Quad-v0")``
and ``quad_gym.sb3.QuadVecEnv`` (docs/reliability.md): whatever arrives, a call either
succeeds or raises a ``QuadGymError`` that is also a ``ValueError``, ``TypeError`` or
``MemoryError`` and names its argument, never an internal error or another class; and a call
that raises leaves the object as it was, bit for bit.

Sizes are drawn small or beyond any address space, never in between: a batch of a few
gigabytes would be allocated and filled for real.
"""

from __future__ import annotations

import re

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import quad_gym

FUZZ = settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

#: An error message opens with what it is about: an argument, key or entry point.
NAMED = re.compile(r"^[A-Za-z_][\w.\[\]'-]*: ")


def weighted(*choices: tuple[int, st.SearchStrategy]) -> st.SearchStrategy:
    """Each strategy drawn from with probability proportional to its weight."""
    return st.sampled_from([s for w, s in choices for _ in range(w)]).flatmap(opaque)


def opaque(x):
    """Identity: a mapped strategy counts as one branch of an enclosing ``one_of``, which
    would otherwise weigh each of its alternatives like a branch of its own."""
    return x


big_ints = st.one_of(
    st.integers(-(2**70), 2**70),
    st.sampled_from([2**63, 2**64, 2**64 - 1, -(2**63) - 1, 2**100]),
)
floats = st.floats(allow_nan=True, allow_infinity=True, width=64)
arrays = hnp.arrays(
    dtype=st.sampled_from(
        [np.float64, np.float32, np.float16, np.int64, np.uint64, np.int8, np.bool_, np.complex64]
    ),
    shape=hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5),
)
junk = st.one_of(
    st.none(),
    st.booleans(),
    big_ints,
    floats,
    st.text(max_size=6),
    st.binary(max_size=3),
    st.lists(st.one_of(st.integers(-3, 6), floats, st.booleans()), max_size=5),
    st.tuples(floats, floats, floats),
    arrays,
    st.sampled_from(
        [
            object(),
            np.array([None, 1], dtype=object),
            1j,
            np.int64(3),
            np.float32(0.5),
            np.bool_(True),
            {"a": 1},
            [[1, 2], [3]],
            ...,
        ]
    ),
).map(opaque)
#: Sizes: small (mostly valid), or far beyond any address space (never a few gigabytes).
sizes = weighted(
    (6, st.integers(1, 8)), (1, st.integers(-3, 0)), (1, st.integers(2**45, 2**70)), (2, junk)
)


def check_clean(e: Exception) -> None:
    """``e`` is one of the package's documented errors and names what it is about."""
    assert isinstance(e, quad_gym.QuadGymError), f"{type(e).__mro__}: {e}"
    assert not isinstance(e, quad_gym.QuadGymInternalError), e
    assert isinstance(e, (ValueError, TypeError, MemoryError)), type(e).__mro__
    assert NAMED.match(str(e)), str(e)


def snapshot_sim(s: quad_gym.Sim) -> list:
    return [
        *s.get_state().values(),
        s.external_force(),
        s.external_torque(),
        s.time,
        s.num_threads,
        [s.params_of(i) for i in range(s.n)],
    ]


def same(a: list, b: list) -> bool:
    for x, y in zip(a, b, strict=True):
        if isinstance(x, np.ndarray):
            if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                return False
        elif x != y:
            return False
    return True


sim_values = {
    "params": st.sampled_from(["generic", "crazyflie", {"mass": 1.3}, {"preset": "crazyflie"}]),
    "n": st.integers(1, 8),
    "dt": st.floats(1e-4, 0.1),
    "model": st.sampled_from(["rigid", "seed"]),
    "integrator": st.sampled_from(["euler", "rk4"]),
    "num_threads": st.one_of(st.none(), st.integers(1, 3)),
}
sim_junk = {
    "params": st.one_of(
        junk,
        st.just("nope"),
        st.dictionaries(
            st.sampled_from(["mass", "inertia", "k2", "layout", "preset", "drag", "bad"]),
            st.one_of(junk, st.floats(0.01, 3)),
            max_size=3,
        ),
    ),
    "n": sizes,
    "dt": st.one_of(junk, st.floats(1e-4, 0.2)),
    "model": junk,
    "integrator": junk,
    "num_threads": junk,
}


def kwargs_of(valid: dict, bad: dict) -> st.SearchStrategy[dict]:
    """Up to three keyword arguments: all plausible, or each plausible or junk (junk only for
    the names in ``bad`` alone, such as misspelt ones)."""

    def mixed(keys):
        return st.fixed_dictionaries(
            {k: weighted((2, valid[k]), (1, bad[k])) if k in valid else bad[k] for k in keys}
        )

    def plausible(keys):
        return st.fixed_dictionaries({k: valid[k] for k in keys})

    return st.one_of(
        st.lists(st.sampled_from(sorted(valid)), unique=True, max_size=3).flatmap(plausible),
        st.lists(st.sampled_from(sorted({*valid, *bad})), unique=True, max_size=3).flatmap(mixed),
    )


sim_kwargs = kwargs_of(sim_values, sim_junk)


@FUZZ
@given(kwargs=sim_kwargs)
def test_sim_constructor_raises_only_clean_errors(kwargs):
    try:
        s = quad_gym.Sim(**kwargs)
    except Exception as e:
        check_clean(e)
        event("rejected")
    else:
        event("built")
        s.step(np.tile(s.params.hover_speeds(), (s.n, 1)))


state_keys = ["position", "velocity", "rotation", "body_rates", "motor_speeds"]
env_ids = st.one_of(
    junk,
    st.lists(st.integers(-2, 5), max_size=5),
    hnp.arrays(np.bool_, st.integers(0, 5)),
)
sim_calls = st.one_of(
    st.tuples(
        st.just("set_state"),
        st.dictionaries(
            st.sampled_from([*state_keys, "env_ids"]), st.one_of(junk, env_ids, arrays), max_size=3
        ),
    ),
    st.tuples(
        st.just("step"),
        st.fixed_dictionaries(
            {
                "motor_speeds": st.one_of(
                    junk, arrays, hnp.arrays(np.float64, (4, 4), elements=floats)
                )
            },
            optional={"substeps": st.one_of(junk, st.integers(-2, 50))},
        ),
    ),
    st.tuples(
        st.just("set_params"),
        st.fixed_dictionaries(
            {"params": st.one_of(junk, st.just({"mass": 1.2}), st.just("crazyflie"))},
            optional={"env_ids": env_ids},
        ),
    ),
    st.tuples(st.just("params_of"), st.fixed_dictionaries({"i": st.one_of(junk, big_ints)})),
    st.tuples(st.just("reset"), st.fixed_dictionaries({}, optional={"env_ids": env_ids})),
    st.tuples(
        st.just("set_external_force"), st.fixed_dictionaries({"force": st.one_of(junk, arrays)})
    ),
    st.tuples(
        st.just("set_external_torque"), st.fixed_dictionaries({"torque": st.one_of(junk, arrays)})
    ),
    st.tuples(st.just("num_threads"), st.fixed_dictionaries({"value": junk})),
)


@FUZZ
@given(calls=st.lists(sim_calls, min_size=1, max_size=4))
def test_sim_methods_raise_clean_errors_and_change_nothing(calls):
    s = quad_gym.Sim(n=4, num_threads=1)
    for method, kwargs in calls:
        before = snapshot_sim(s)
        try:
            if method == "num_threads":
                s.num_threads = kwargs["value"]
            else:
                getattr(s, method)(**kwargs)
        except Exception as e:
            check_clean(e)
            assert same(snapshot_sim(s), before), (method, kwargs)
            event(f"{method} raised")
        else:
            event(f"{method} ran")


#: Plausible config values: mostly valid, a few just out of range.
config_values = {
    "task": st.sampled_from(["hover", "waypoint", "square", "takeoff-forward", "fly"]),
    "params": st.sampled_from(["generic", "crazyflie", {"mass": 1.2}, {"mass": 100.0}]),
    "control_hz": st.floats(20, 1000),
    "substeps": st.integers(0, 20),
    "max_episode_steps": st.one_of(st.none(), st.integers(0, 2**33)),
    "action_mode": st.sampled_from(["normalized", "rad_s", "rpm"]),
    "target": st.tuples(*[st.floats(-3, 3)] * 3),
    "waypoints": st.one_of(
        st.none(), hnp.arrays(np.float64, st.tuples(st.integers(0, 3), st.integers(2, 4)))
    ),
    "num_waypoints": st.integers(0, 10_001),
    "reward": st.dictionaries(
        st.sampled_from(["alive", "pos", "crash", "nope"]), st.floats(-5, 5), max_size=2
    ),
    "max_tilt_deg": st.floats(0, 180),
    "max_distance": st.floats(0, float("inf")),
    "ground": st.booleans(),
    "domain_randomization": st.one_of(
        st.floats(0, 1.1),
        st.dictionaries(st.sampled_from(["mass", "k2", "bad"]), st.floats(0, 1), max_size=2),
    ),
    "wind_speed": st.one_of(st.floats(0, 5), st.tuples(st.floats(0, 2), st.floats(0, 5))),
    "gust_std": st.floats(0, 2),
    "obs_noise": st.one_of(
        st.floats(0, 0.1),
        st.dictionaries(
            st.sampled_from(["position", "rotation", "bad"]), st.floats(0, 0.1), max_size=2
        ),
    ),
    "action_delay": st.integers(0, 10_001),
    "obs_delay": st.integers(0, 10_001),
    "wind_schedule": st.one_of(
        st.none(), hnp.arrays(np.float64, st.tuples(st.integers(0, 3), st.integers(3, 5)))
    ),
    "gust_bursts": st.one_of(
        st.none(), hnp.arrays(np.float64, st.tuples(st.integers(0, 3), st.integers(2, 4)))
    ),
    "num_threads": st.one_of(st.none(), st.integers(0, 3)),
    "render_mode": st.sampled_from([None, None, None, "human", 3]),
}
env_kwargs = kwargs_of(
    config_values,
    {**{k: junk for k in config_values}, "num_treads": st.integers(1, 2)},
)


def snapshot_core(core) -> list:
    return [
        *core.get_state().values(),
        *core.info().values(),
        core.targets(),
        core.wind(),
        core.final_obs(),
    ]


actions = st.one_of(
    junk,
    arrays,
    hnp.arrays(np.float32, (3, 4), elements=st.floats(width=32)),
    hnp.arrays(np.float64, (3, 4), elements=floats),
)


@FUZZ
@given(
    num_envs=sizes,
    kwargs=env_kwargs,
    seed=st.one_of(junk, big_ints),
    options=st.one_of(
        junk, st.dictionaries(st.sampled_from(["reset_mask", "x"]), junk, max_size=1)
    ),
    act=actions,
    force=st.one_of(junk, arrays, hnp.arrays(np.float64, (3, 3), elements=floats)),
)
def test_make_vec_raises_clean_errors_and_changes_nothing(
    num_envs, kwargs, seed, options, act, force
):
    try:
        env = gym.make_vec(
            "Quad-v0", num_envs=num_envs, vectorization_mode="vector_entry_point", **kwargs
        )
    except Exception as e:
        check_clean(e)
        event("rejected")
        return
    event("built")
    core = env.unwrapped.core
    with pytest.raises(quad_gym.QuadGymResetNeeded):
        env.step(np.zeros((env.num_envs, 4), np.float32))
    for call in (lambda: env.reset(seed=seed), lambda: env.reset(seed=seed, options=options)):
        before = snapshot_core(core)
        try:
            call()
        except Exception as e:
            check_clean(e)
            assert same(snapshot_core(core), before)
    env.reset(seed=0)
    before = snapshot_core(core)
    try:
        env.step(act)
    except Exception as e:
        check_clean(e)
        assert same(snapshot_core(core), before)
    before = [*snapshot_core(core), core.external_force()]
    try:
        env.unwrapped.set_external_force(force)
    except Exception as e:
        check_clean(e)
        assert same([*snapshot_core(core), core.external_force()], before)
    before = [*snapshot_core(core), core.external_torque()]
    try:
        env.unwrapped.set_external_torque(force)
    except Exception as e:
        check_clean(e)
        assert same([*snapshot_core(core), core.external_torque()], before)
    env.close()


@FUZZ
@given(num_envs=sizes, kwargs=env_kwargs, seed=st.one_of(junk, big_ints), act=actions, options=junk)
def test_sb3_vec_env_raises_clean_errors_and_changes_nothing(num_envs, kwargs, seed, act, options):
    from quad_gym.sb3 import QuadVecEnv

    try:
        venv = QuadVecEnv(num_envs=num_envs, **kwargs)
    except Exception as e:
        check_clean(e)
        event("rejected")
        return
    event("built")
    for call in (lambda: venv.seed(seed), lambda: venv.set_options(options)):
        try:
            call()
        except Exception as e:
            check_clean(e)
    venv.set_options(None)
    venv.seed(0)
    venv.reset()
    before = snapshot_core(venv.core)
    try:
        venv.step(act)
    except Exception as e:
        check_clean(e)
        assert same(snapshot_core(venv.core), before)
    venv.close()
