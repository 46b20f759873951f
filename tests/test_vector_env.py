"""``QuadVectorEnv`` (gymnasium VectorEnv over the native core): shapes, next-step
autoreset, partial resets, seeding, actions and Gymnasium's vector wrappers."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode
from gymnasium.wrappers import vector as vw

from quad_gym import _native
from quad_gym.env import QuadEnv
from quad_gym.registration import register_envs
from quad_gym.vector_env import QuadVectorEnv

register_envs()

INFO_KEYS = ["crashed", "distance", "episode_step", "reset", "success", "waypoint_index"]
CALM = {"init_pos_range": 0.0, "init_vel_range": 0.0, "init_tilt_deg": 0.0, "init_rate_range": 0.0}


def make(n, **kwargs):
    return gym.make_vec("Quad-v0", num_envs=n, vectorization_mode="vector_entry_point", **kwargs)


def random_actions(n, steps, seed=0):
    return np.random.default_rng(seed).uniform(-1, 1, (steps, n, 4)).astype(np.float32)


def test_make_vec_returns_native_vector_env():
    env = make(4)
    assert type(env) is QuadVectorEnv
    assert gym.make_vec("Quad-v0", num_envs=2).__class__ is QuadVectorEnv  # default mode
    assert env.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
    assert env.core.autoreset == "next_step" and env.core.num_envs == 4
    assert env.spec.id == "Quad-v0"


def test_make_vec_passes_max_episode_steps_to_the_core():
    env = make(2, max_episode_steps=9)
    assert env.core.config["max_episode_steps"] == 9


@pytest.mark.parametrize("task", ["hover", "waypoint"])
def test_batched_spaces_equal_gymnasiums_and_store_bounds_once(task):
    from gymnasium.vector.utils import batch_space

    env = make(7, task=task)
    for single, batched in [
        (env.single_observation_space, env.observation_space),
        (env.single_action_space, env.action_space),
    ]:
        reference = batch_space(single, 7)
        assert batched == reference
        assert batched.shape == reference.shape and batched.dtype == reference.dtype
        for name in ("low", "high", "bounded_below", "bounded_above"):
            view, full = getattr(batched, name), getattr(reference, name)
            np.testing.assert_array_equal(view, full)
            assert view.strides[0] == 0 and not view.flags.writeable, name
        assert batched.is_bounded() == reference.is_bounded()
        sample = batched.sample()
        assert sample.shape == reference.shape and sample in batched and sample in reference
        assert np.full(reference.shape, 2.0, reference.dtype) not in batched
        assert repr(batched) == repr(reference)


@pytest.mark.parametrize("n", [1, 7, 64])
@pytest.mark.parametrize("task", ["hover", "waypoint"])
def test_shapes_dtypes_bounds(n, task):
    env = make(n, task=task)
    dim = 22 if task == "hover" else 25
    assert env.single_observation_space.shape == (dim,)
    assert env.observation_space.shape == (n, dim)
    assert env.single_action_space == gym.spaces.Box(-1, 1, (4,), np.float32)
    assert env.action_space.shape == (n, 4)
    obs, info = env.reset(seed=0)
    assert obs.shape == (n, dim) and obs.dtype == np.float32 and obs in env.observation_space
    assert sorted(k for k in info if not k.startswith("_")) == INFO_KEYS
    env.action_space.seed(0)
    for _ in range(10):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        assert obs.shape == (n, dim) and obs.dtype == np.float32
        assert obs in env.observation_space
        assert rew.shape == (n,) and rew.dtype == np.float64
        assert term.shape == trunc.shape == (n,) and term.dtype == trunc.dtype == np.bool_
        for key in INFO_KEYS:
            assert info[key].shape == (n,)
            assert info[f"_{key}"].dtype == np.bool_ and info[f"_{key}"].all()
        assert info["distance"].dtype == np.float32
        assert info["episode_step"].dtype == info["waypoint_index"].dtype == np.int32


def test_fresh_arrays_every_call():
    env = make(3)
    calls = [env.reset(seed=1)]
    for a in random_actions(3, 3):
        obs, rew, term, trunc, info = env.step(a)
        calls.append((obs, info))
        calls.append((rew, {"t": term, "u": trunc}))
    calls.append(env.reset(seed=1))
    arrays = []
    for obs, info in calls:
        arrays.append(obs)
        arrays.extend(info.values())
    for i, a in enumerate(arrays):
        for b in arrays[i + 1 :]:
            assert not np.shares_memory(a, b)


def test_arrays_the_caller_holds_are_never_rewritten():
    # The core rewrites only arrays that nothing references any more; held ones, views of
    # them and read-only or reshaped ones keep their values.
    env = make(5)
    env.reset(seed=2)
    held = []
    for t, a in enumerate(random_actions(5, 12)):
        out = env.step(a)
        obs, info = out[0], out[4]
        if t % 3 == 0:
            held.append((obs, obs.copy(), info["distance"], info["distance"].copy()))
        elif t % 3 == 1:
            view = obs[1:]
            held.append((view, view.copy(), info["_success"], info["_success"].copy()))
        else:
            obs.flags.writeable = False
            obs.shape = (-1,)
            held.append((obs, obs.copy(), out[1], out[1].copy()))
            del obs
        del out, info
    for a, a0, b, b0 in held:
        np.testing.assert_array_equal(a, a0)
        np.testing.assert_array_equal(b, b0)


def test_released_arrays_are_recycled():
    # The speed-up of the output rings: in the usual loop, step t rewrites step t - 2's
    # arrays (the caller still holds t - 1's) instead of allocating.
    env = make(4)
    env.reset(seed=0)
    a = np.zeros((4, 4), np.float32)
    addresses = []
    for _ in range(6):
        obs, *_, info = env.step(a)
        addresses.append([x.ctypes.data for x in (obs, info["distance"], info["_reset"])])
    assert addresses[2] == addresses[4] == addresses[0]
    assert addresses[3] == addresses[5] == addresses[1]
    assert addresses[0] != addresses[1]
    # A loop that drops what step returns gets the same arrays back, still in cache.
    del obs, info, _
    dropped = []
    for _ in range(4):
        out = env.step(a)
        dropped.append([x.ctypes.data for x in (out[0], out[4]["distance"], out[4]["_reset"])])
        del out
    assert dropped[1] == dropped[2] == dropped[3]
    # A released array the caller made read-only or reshaped is replaced, not reused.
    obs = env.step(a)[0]
    obs.flags.writeable = False
    obs.shape = (-1,)
    del obs
    for _ in range(3):
        obs = env.step(a)[0]
        assert obs.shape == (4, env.single_observation_space.shape[0])
        assert obs.flags.writeable and obs.flags.c_contiguous


def test_step_info_equals_core_info_with_true_masks():
    env = make(300, max_episode_steps=7)
    env.reset(seed=4)
    for a in random_actions(300, 20):
        *_, info = env.step(a)
        core = env.unwrapped.core.info()
        assert sorted(info) == sorted(INFO_KEYS + ["_" + k for k in INFO_KEYS])
        for k in INFO_KEYS:
            np.testing.assert_array_equal(info[k], core[k])
            assert info[k].dtype == core[k].dtype
            assert info["_" + k].all() and info["_" + k].flags.writeable


# -- autoreset ----------------------------------------------------------------------------


def test_next_step_autoreset_after_truncation():
    n, steps = 3, 5
    env = make(n, max_episode_steps=steps)
    actions = random_actions(n, steps + 3, seed=2) * 0.1
    env.reset(seed=10)
    for t in range(steps):
        obs, rew, term, trunc, info = env.step(actions[t])
    assert trunc.all() and not term.any()
    assert (info["episode_step"] == steps).all()
    final = obs
    obs, rew, term, trunc, info = env.step(actions[steps])
    assert (rew == 0).all() and not term.any() and not trunc.any()
    assert info["reset"].all() and (info["episode_step"] == 0).all()
    # Each instance matches a single env with seed 10 + i: final obs after `steps`
    # steps, then the unseeded reset that follows.
    for i in range(n):
        single = QuadEnv(max_episode_steps=steps)
        single.reset(seed=10 + i)
        for t in range(steps):
            s_obs, *_, s_trunc, _ = single.step(actions[t, i])
        assert s_trunc
        np.testing.assert_array_equal(final[i], s_obs)
        np.testing.assert_array_equal(obs[i], single.reset()[0])
    _obs2, _, _, _, info = env.step(actions[steps + 1])
    assert not info["reset"].any() and (info["episode_step"] == 1).all()


def test_autoreset_step_ignores_the_action():
    def after(action):
        env = make(2, max_episode_steps=2)
        env.reset(seed=3)
        env.step(np.zeros((2, 4)))
        env.step(np.zeros((2, 4)))
        return env.step(action)[0]

    np.testing.assert_array_equal(after(np.ones((2, 4))), after(-np.ones((2, 4))))


def test_next_step_autoreset_after_termination():
    env = make(4, max_distance=1e-3)  # every start is further than 1 mm: crash on step 1
    env.reset(seed=0)
    _, rew, term, trunc, info = env.step(np.zeros((4, 4)))
    assert term.all() and not trunc.any() and info["crashed"].all()
    assert (rew < 0).all()
    _obs, rew, term, trunc, info = env.step(np.zeros((4, 4)))
    assert info["reset"].all() and not term.any() and (rew == 0).all()


def test_instances_end_independently():
    env = make(2, max_episode_steps=0, **CALM)  # never truncate
    env.reset(seed=0)
    down = np.array([[-1.0] * 4, [0.0] * 4])  # instance 0 falls, instance 1 hovers
    for _ in range(300):
        _, rew, term, trunc, info = env.step(down)
        if term[0]:
            break
    assert term[0] and not term[1] and not trunc.any()
    _obs, rew, term, trunc, info = env.step(down)
    assert info["reset"].tolist() == [True, False]
    assert rew[0] == 0.0 and rew[1] != 0.0


# -- partial reset ------------------------------------------------------------------------


def test_reset_mask_resets_only_masked_instances():
    env = make(4)
    obs0, _ = env.reset(seed=5)
    actions = random_actions(4, 4, seed=1)
    for a in actions:
        moved, *_ = env.step(a)
    mask = np.array([True, False, True, False])
    opts = {"reset_mask": mask}
    obs, info = env.reset(seed=5, options=opts)
    assert opts == {"reset_mask": mask}  # the caller's dict is not modified
    np.testing.assert_array_equal(obs[mask], obs0[mask])  # reseeded with 5 + i
    np.testing.assert_array_equal(obs[~mask], moved[~mask])
    assert info["_distance"].tolist() == mask.tolist()


def test_reset_mask_cancels_pending_autoreset():
    env = make(2, max_episode_steps=1)
    env.reset(seed=0)
    env.step(np.zeros((2, 4)))  # both truncate
    env.reset(options={"reset_mask": np.array([True, False])})
    _obs, rew, _term, _trunc, info = env.step(np.zeros((2, 4)))
    assert info["reset"].tolist() == [False, True]
    assert rew[1] == 0 and rew[0] != 0 and info["episode_step"].tolist() == [1, 0]


@pytest.mark.parametrize(
    "mask, error, match",
    [
        ([True, False], TypeError, "reset_mask"),
        (np.array([1, 0]), TypeError, "reset_mask"),
        (np.array([True, False, True]), ValueError, r"shape \(num_envs,\) = \(2,\)"),
        (np.array([False, False]), ValueError, "at least one True"),
    ],
)
def test_bad_reset_mask(mask, error, match):
    env = make(2)
    env.reset(seed=0)
    with pytest.raises(error, match=match):
        env.reset(options={"reset_mask": mask})


BAD_MASKS = {
    "not an array": (
        [True, False],
        "QuadGymTypeError",
        "expected a numpy bool array of shape (num_envs,) = (2,), got list",
    ),
    "numpy scalar": (
        np.bool_(True),
        "QuadGymTypeError",
        "expected a numpy bool array of shape (num_envs,) = (2,), got bool",
    ),
    "wrong dtype": (
        np.array([1, 0]),
        "QuadGymTypeError",
        "expected a numpy bool array of shape (num_envs,) = (2,), got int64",
    ),
    "wrong shape": (
        np.array([True, False, True]),
        "QuadGymInputError",
        "expected shape (num_envs,) = (2,), got (3,)",
    ),
    "two dimensions": (
        np.array([[True, False]]),
        "QuadGymInputError",
        "expected shape (num_envs,) = (2,), got (1, 2)",
    ),
    "all False": (
        np.array([False, False]),
        "QuadGymInputError",
        "expected at least one True value, got all False",
    ),
}


@pytest.mark.parametrize("case", list(BAD_MASKS))
def test_reset_mask_checked_once_in_the_core(case):
    """The VectorEnv, ``_native.check_mask`` and ``VecCore.reset`` raise one message."""
    mask, kind, text = BAD_MASKS[case]
    env = make(2)
    env.reset(seed=0)
    with pytest.raises(Exception) as from_env:
        env.reset(options={"reset_mask": mask})
    with pytest.raises(Exception) as from_check:
        _native.check_mask(mask, 2, "options['reset_mask']")
    with pytest.raises(Exception) as from_core:
        env.unwrapped.core.reset(mask=mask)
    assert type(from_env.value) is type(from_check.value) is type(from_core.value)
    assert type(from_env.value).__name__ == kind
    assert str(from_env.value) == str(from_check.value) == f"options['reset_mask']: {text}"
    assert str(from_core.value) == f"mask: {text}"


def test_check_mask_returns_the_mask():
    mask = np.array([True, False])
    assert _native.check_mask(mask, 2) is mask
    with pytest.raises(ValueError, match=r"^mask: expected at least one True"):
        _native.check_mask(np.zeros(2, bool), 2)
    with pytest.raises(ValueError, match="num_envs"):
        _native.check_mask(mask, 0)


def test_unknown_reset_option():
    env = make(2)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"reset_masks": np.ones(2, bool)})


# -- exact start states -------------------------------------------------------------------


def _tilted(n):
    """n rotations about different axes (Rodrigues), and matching positions, velocities
    and body rates."""
    rng = np.random.default_rng(5)
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    angle = rng.uniform(0.1, 1.0, n)
    k = np.zeros((n, 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    k -= k.transpose(0, 2, 1)
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    rot = np.eye(3) + s * k + (1 - c) * k @ k
    return {
        "position": rng.uniform(-1, 1, (n, 3)) + np.array([0.0, 0.0, 2.0]),
        "velocity": rng.uniform(-1, 1, (n, 3)),
        "rotation": rot,
        "body_rates": rng.uniform(-2, 2, (n, 3)),
    }


def test_reset_to_a_given_state_observes_it():
    env = QuadVectorEnv(6, action_mode="rad_s")
    env.reset(seed=0)
    before = env.core.get_state()
    mask = np.array([True, False, True, True, False, True])
    state = _tilted(4)
    obs, info = env.reset(seed=1, options={"reset_mask": mask, "state": state})
    after = env.core.get_state()
    target = env.core.targets()[mask]
    for key, rows in state.items():
        np.testing.assert_array_equal(after[key][mask], rows)
        np.testing.assert_array_equal(after[key][~mask], before[key][~mask])
    o = obs[mask]
    np.testing.assert_array_equal(o[:, 0:3], np.float32(state["position"] - target))
    np.testing.assert_array_equal(o[:, 3:6], np.float32(state["velocity"]))
    np.testing.assert_array_equal(o[:, 6:15], np.float32(state["rotation"].reshape(4, 9)))
    np.testing.assert_array_equal(o[:, 15:18], np.float32(state["body_rates"]))
    assert info["_distance"].tolist() == mask.tolist()


def test_stepping_from_a_given_state_equals_a_sim_from_it():
    import quad_gym

    env = QuadVectorEnv(3, action_mode="rad_s", motor_time_constant=0.02, substeps=4)
    state = {**_tilted(3), "motor_speeds": [650.0, -700.0, 720.0, -690.0]}
    env.reset(seed=2, options={"state": state})
    cfg = env.core.config
    sim = quad_gym.Sim(env.core.params_of(0), n=3, dt=1.0 / (cfg["control_hz"] * 4))
    sim.set_state(**env.core.get_state())
    actions = np.float32([[600.0, -710.0, 730.0, -650.0], [700, -700, 700, -700], [0, 0, 0, 0]])
    for _ in range(3):
        env.step(actions)
        sim.step(actions.astype(np.float64), substeps=4)
        for key, value in sim.get_state().items():
            np.testing.assert_array_equal(env.core.get_state()[key], value, err_msg=key)


def test_single_env_reset_to_a_given_state():
    env = QuadEnv(**CALM)
    state = {k: v[0] for k, v in _tilted(1).items()}
    obs, _ = env.reset(seed=0, options={"state": state})
    np.testing.assert_array_equal(obs[6:15], np.float32(state["rotation"].ravel()))
    np.testing.assert_array_equal(env.core.get_state()["position"][0], state["position"])
    with pytest.raises(ValueError, match=r"QuadEnv\.reset takes only 'state'"):
        env.reset(options={"reset_mask": np.ones(1, bool)})


def test_a_given_state_keeps_every_other_draw():
    kw = {"domain_randomization": 0.2, "wind_speed": (1.0, 2.0)}
    plain, given = QuadVectorEnv(4, **kw), QuadVectorEnv(4, **kw)
    a, _ = plain.reset(seed=7)
    b, _ = given.reset(seed=7, options={"state": {"body_rates": [0.0, 0.0, 0.0]}})
    np.testing.assert_array_equal(a[:, :15], b[:, :15])
    assert (b[:, 15:18] == 0).all() and (a[:, 15:18] != 0).any()
    np.testing.assert_array_equal(plain.core.wind(), given.core.wind())
    assert [plain.core.params_of(i) for i in range(4)] == [
        given.core.params_of(i) for i in range(4)
    ]


@pytest.mark.parametrize(
    ("state", "error", "match"),
    [
        ({"positon": [0.0, 0.0, 1.0]}, ValueError, r"state: unknown key 'positon'"),
        (
            {"position": np.zeros((3, 3))},
            ValueError,
            r"state\['position'\]: expected shape \(2, 3\)",
        ),
        ({"velocity": [0.0, np.nan, 0.0]}, ValueError, r"state\['velocity'\]: expected finite"),
        ({"rotation": np.eye(3) * 2}, ValueError, r"state\['rotation'\]: expected a rotation"),
        ({"body_rates": "fast"}, TypeError, r"state\['body_rates'\]: expected an array"),
        ([1, 2, 3], TypeError, r"state: expected a dict"),
    ],
)
def test_bad_given_state_raises_and_changes_nothing(state, error, match):
    env = QuadVectorEnv(2)
    env.reset(seed=0)
    before = env.core.get_state()
    with pytest.raises(error, match=match):
        env.reset(seed=1, options={"state": state})
    for key, value in env.core.get_state().items():
        np.testing.assert_array_equal(value, before[key])


# -- seeding ------------------------------------------------------------------------------


def test_vector_matches_single_envs_seeded_s_plus_i():
    n, steps = 5, 15
    actions = random_actions(n, steps, seed=4)
    env = make(n)
    obs, _ = env.reset(seed=100)
    vec = [obs]
    for a in actions:
        vec.append(env.step(a)[0])
    vec = np.array(vec)
    for i in range(n):
        single = QuadEnv()
        ref = [single.reset(seed=100 + i)[0]]
        for a in actions[:, i]:
            ref.append(single.step(a)[0])
        np.testing.assert_array_equal(vec[:, i], np.array(ref))


def test_results_independent_of_n_and_threads():
    actions = random_actions(8, 10, seed=5)

    def run(n, threads):
        env = make(n, num_threads=threads)
        env.reset(seed=1)
        return np.array([env.step(a[:n])[0] for a in actions])

    big = run(8, 2)
    np.testing.assert_array_equal(run(8, 1), big)
    np.testing.assert_array_equal(run(3, 2), big[:, :3])


@pytest.mark.parametrize(
    "seed, error", [([1, 2], TypeError), (1.5, TypeError), ("1", TypeError), (-1, ValueError)]
)
def test_bad_seed(seed, error):
    with pytest.raises(error, match="seed"):
        make(2).reset(seed=seed)


def test_numpy_integer_seed():
    np.testing.assert_array_equal(make(2).reset(seed=np.int64(4))[0], make(2).reset(seed=4)[0])


def test_same_seed_equal_different_seed_differs():
    a, b, c = make(3), make(3), make(3)
    oa, ob, oc = a.reset(seed=1)[0], b.reset(seed=1)[0], c.reset(seed=2)[0]
    np.testing.assert_array_equal(oa, ob)
    assert not np.array_equal(oa, oc)
    np.testing.assert_array_equal(oa[1:], oc[:-1])  # instance i of seed 1 = i - 1 of seed 2


# -- actions ------------------------------------------------------------------------------


def _forms(a):
    wide = np.zeros((a.shape[0], 8))
    wide[:, ::2] = a
    ro = a.copy()
    ro.flags.writeable = False
    yield "float64", a.astype(np.float64)
    yield "fortran", np.asfortranarray(a)
    yield "strided", wide[:, ::2]
    yield "read-only", ro
    yield "list", a.tolist()


def test_action_forms_give_same_result():
    a = random_actions(6, 1, seed=6)[0]
    ref = make(6)
    ref.reset(seed=0)
    expected = ref.step(a)[0]
    for name, form in _forms(a):
        env = make(6)
        env.reset(seed=0)
        kept = np.array(form, copy=True)
        np.testing.assert_array_equal(env.step(form)[0], expected, err_msg=name)
        np.testing.assert_array_equal(np.asarray(form), kept, err_msg=name)


def test_out_of_range_actions_clipped():
    a, b = make(2), make(2)
    a.reset(seed=0)
    b.reset(seed=0)
    np.testing.assert_array_equal(a.step(np.full((2, 4), 3.0))[0], b.step(np.ones((2, 4)))[0])


@pytest.mark.parametrize(
    "bad, error, match",
    [
        (
            np.zeros((3, 3), np.float32),
            ValueError,
            r"actions: expected shape \(num_envs, 4\) = \(3, 4\), got \(3, 3\)",
        ),
        (np.zeros((2, 4), np.float32), ValueError, r"\(3, 4\), got \(2, 4\)"),
        (np.zeros(12, np.float32), ValueError, "actions"),
        (np.where(np.eye(3, 4) > 0, np.nan, 0.0).astype(np.float32), ValueError, "actions"),
        (np.full((3, 4), np.inf), ValueError, "actions"),
        (np.full((3, 4), "a"), TypeError, "actions"),
        (None, TypeError, "actions"),
        (np.zeros((3, 4), dtype=object), TypeError, "actions"),
    ],
)
def test_bad_actions_raise_and_step_nothing(bad, error, match):
    env = make(3)
    env.reset(seed=0)
    before = env.core.get_state()
    with pytest.raises(error, match=match):
        env.step(bad)
    after = env.core.get_state()
    for key in before:
        np.testing.assert_array_equal(after[key], before[key])
    assert (env.core.info()["episode_step"] == 0).all()


# -- Gymnasium vector wrappers ------------------------------------------------------------


def test_record_episode_statistics():
    env = vw.RecordEpisodeStatistics(make(3, max_episode_steps=4))
    env.reset(seed=0)
    returns = np.zeros(3)
    for t in range(5):
        _obs, rew, _term, _trunc, _info = env.step(np.zeros((3, 4)))
        if t < 4:
            returns += rew
    # episodes end on step 4 (truncation); step 5 is the autoreset step
    assert len(env.return_queue) == 3
    np.testing.assert_allclose(sorted(env.return_queue), sorted(returns), rtol=1e-6)
    assert list(env.length_queue) == [4, 4, 4]


def test_normalize_observation():
    env = vw.NormalizeObservation(make(16))
    obs, _ = env.reset(seed=0)
    for a in random_actions(16, 30, seed=1) * 0.2:
        obs, *_ = env.step(a)
    assert obs.dtype == np.float32 and np.isfinite(obs).all()
    assert env.obs_rms.count > 16 * 30


def test_normalize_reward():
    env = vw.NormalizeReward(make(8))
    env.reset(seed=0)
    for a in random_actions(8, 20, seed=2) * 0.2:
        _, rew, *_ = env.step(a)
    assert rew.shape == (8,) and np.isfinite(rew).all()


def test_clip_action():
    env = vw.ClipAction(make(2))
    ref = make(2)
    env.reset(seed=0)
    ref.reset(seed=0)
    np.testing.assert_array_equal(env.step(np.full((2, 4), 4.0))[0], ref.step(np.ones((2, 4)))[0])


def test_rescale_action():
    env = vw.RescaleAction(make(2), min_action=np.float32(0), max_action=np.float32(1))
    ref = make(2)
    env.reset(seed=0)
    ref.reset(seed=0)
    assert env.single_action_space == gym.spaces.Box(0.0, 1.0, (4,), np.float32)
    np.testing.assert_allclose(
        env.step(np.full((2, 4), 0.5, np.float32))[0], ref.step(np.zeros((2, 4)))[0], atol=1e-6
    )


def test_wrapper_stack():
    env = make(4, max_episode_steps=10)
    env = stats = vw.RecordEpisodeStatistics(env)
    env = vw.ClipAction(env)
    env = vw.NormalizeObservation(env)
    env = vw.NormalizeReward(env)
    env.reset(seed=0)
    for a in random_actions(4, 25, seed=3):
        obs, rew, _term, _trunc, _info = env.step(a * 2)
    assert np.isfinite(obs).all() and np.isfinite(rew).all()
    # every episode lasts at most 10 steps plus the autoreset step
    assert len(stats.return_queue) >= 8
