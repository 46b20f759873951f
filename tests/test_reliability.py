"""Hostile and careless input (docs/reliability.md): nothing aborts the interpreter or hangs,
no valid setting yields a non-finite reward or a silently zeroed observation, and every
error has the package's class and names its argument.

The allocation cases run in a subprocess under an address-space limit, where Rust's default
allocator would abort the process.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import threading
import time
import warnings

import gymnasium as gym
import numpy as np
import pytest

import quad_gym
from quad_gym import _native
from quad_gym.sb3 import QuadVecEnv

GiB = 1 << 30


def run_limited(code: str, limit: int = 4 * GiB) -> list[str]:
    """Run ``code`` in a fresh interpreter that can cap its address space with ``cap()`` (at
    ``limit`` bytes) or ``cap(extra)`` (at what it uses then plus ``extra`` bytes), and report
    each call with ``show(label, f)``. Returns its output lines; the process must exit
    cleanly (an abort is SIGABRT)."""
    prelude = textwrap.dedent(
        """
        import resource, sys
        import numpy as np, gymnasium as gym
        import quad_gym
        from quad_gym import _native

        def cap(extra=None):
            if extra is None:
                resource.setrlimit(resource.RLIMIT_AS, (CAP_BYTES, CAP_BYTES))
                return
            with open("/proc/self/status") as f:
                vm = next(int(l.split()[1]) * 1024 for l in f if l.startswith("VmSize"))
            resource.setrlimit(resource.RLIMIT_AS, (vm + extra, vm + extra))

        def show(label, f):
            try:
                f()
                print(label, "ok", flush=True)
            except Exception as e:
                print(label, type(e).__name__, "|", e, flush=True)
        """
    ).replace("CAP_BYTES", str(limit))
    out = subprocess.run(
        [sys.executable, "-c", prelude + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "RUST_BACKTRACE": "0"},
    )
    assert out.returncode == 0, f"exit {out.returncode}: {out.stderr[-2000:]}"
    return out.stdout.splitlines()


def outcome(lines: list[str], label: str) -> tuple[str, str]:
    line = next(x for x in lines if x.startswith(label + " "))
    cls, _, msg = line[len(label) + 1 :].partition(" | ")
    return cls.strip(), msg


def test_sizes_that_cannot_be_allocated_raise_memory_error_not_abort():
    lines = run_limited(
        """
        cap()
        show("sim_huge", lambda: quad_gym.Sim(n=10**12))
        show("sim_limit", lambda: quad_gym.Sim(n=10**8))
        show("sim_overflow", lambda: quad_gym.Sim(n=2**62))
        show("make_vec", lambda: gym.make_vec(
            "Quad-v0", num_envs=10**7, vectorization_mode="vector_entry_point"))
        show("delay", lambda: _native.VecCore(10**5, {"action_delay": 10000}))
        show("waypoints", lambda: _native.VecCore(
            10**5, {"task": "waypoint", "num_waypoints": 10000}))
        s = quad_gym.Sim(n=4)
        s.step(np.tile(s.params.hover_speeds(), (4, 1)))
        show("after", lambda: s.get_state())
        """
    )
    for label, arg in [("sim_huge", "n"), ("sim_limit", "n"), ("make_vec", "num_envs")]:
        cls, msg = outcome(lines, label)
        assert cls == "QuadGymMemoryError", (label, cls, msg)
        assert msg.startswith(f"{arg}: expected a size that fits in memory"), msg
        assert "bytes" in msg and msg.endswith(f"use a smaller {arg}"), msg
    cls, msg = outcome(lines, "sim_overflow")
    assert cls == "QuadGymInputError" and msg.startswith("n: expected a batch whose"), msg
    for label, key in [("delay", "action_delay"), ("waypoints", "num_waypoints")]:
        cls, msg = outcome(lines, label)
        assert cls == "QuadGymInputError", (label, cls, msg)
        assert msg.startswith(f"num_envs: expected num_envs * {key} <= 134217728"), msg
    assert outcome(lines, "after")[0] == "ok"
    assert issubclass(quad_gym.QuadGymMemoryError, MemoryError)


def test_outputs_and_per_instance_airframes_are_allocated_fallibly():
    # A batch that fits, then a cap that leaves room for one quantity but not the state dict
    # (n * 22 values) nor per-instance parameters (n * 832 bytes).
    lines = run_limited(
        """
        n = 2_000_000
        s = quad_gym.Sim(n=n, num_threads=1)
        c = _native.VecCore(1000, {}, "next_step", 1)
        cap(200 * 2**20)
        show("position", lambda: s.position)
        show("get_state", lambda: s.get_state())
        before = s.params_of(n - 1)
        show("set_params", lambda: s.set_params({"mass": 1.1}, env_ids=[0]))
        print("unchanged", s.params_of(0) == before, flush=True)
        show("step", lambda: s.step(np.zeros((n, 4))))
        show("core", lambda: c.step(np.zeros((1000, 4), np.float32)))
        """,
    )
    assert outcome(lines, "position")[0] == "ok"
    cls, msg = outcome(lines, "get_state")
    assert cls == "QuadGymMemoryError" and msg.startswith("Sim.get_state: could not allocate")
    cls, msg = outcome(lines, "set_params")
    assert cls == "QuadGymMemoryError", (cls, msg)
    assert msg.startswith("n: expected a size that fits in memory, got 2000000 quadcopters")
    assert "unchanged True" in lines
    assert outcome(lines, "step")[0] == "ok"
    assert outcome(lines, "core")[0] == "ok"


def sim_calls(s: quad_gym.Sim) -> dict[str, object]:
    w = np.tile(s.params.hover_speeds(), (s.n, 1))
    return {
        "Sim.n": lambda: s.n,
        "Sim.dt": lambda: s.dt,
        "Sim.time": lambda: s.time,
        "Sim.model": lambda: s.model,
        "Sim.integrator": lambda: s.integrator,
        "Sim.params": lambda: s.params,
        "Sim.num_threads": lambda: s.num_threads,
        "Sim.params_of": lambda: s.params_of(0),
        "Sim.set_params": lambda: s.set_params("generic"),
        "Sim.get_state": s.get_state,
        "Sim.position": lambda: s.position,
        "Sim.velocity": lambda: s.velocity,
        "Sim.rotation": lambda: s.rotation,
        "Sim.body_rates": lambda: s.body_rates,
        "Sim.motor_speeds": lambda: s.motor_speeds,
        "Sim.finite": s.finite,
        "Sim.set_state": lambda: s.set_state(position=[0, 0, 1]),
        "Sim.reset": s.reset,
        "Sim.step": lambda: s.step(w),
        "Sim.set_external_force": lambda: s.set_external_force([0, 0, 0]),
        "Sim.external_force": s.external_force,
        "Sim.set_external_torque": lambda: s.set_external_torque([0, 0, 0]),
        "Sim.external_torque": s.external_torque,
        "Sim.__repr__": lambda: repr(s),
    }


def core_calls(c) -> dict[str, object]:
    a = np.zeros((c.num_envs, 4), np.float32)
    return {
        "VecCore.num_envs": lambda: c.num_envs,
        "VecCore.obs_dim": lambda: c.obs_dim,
        "VecCore.num_threads": lambda: c.num_threads,
        "VecCore.config": lambda: c.config,
        "VecCore.autoreset": lambda: c.autoreset,
        "VecCore.reset": lambda: c.reset(seed=0),
        "VecCore.step": lambda: c.step(a),
        "VecCore.step_with_info": lambda: c.step_with_info(a),
        "VecCore.final_obs": c.final_obs,
        "VecCore.info": c.info,
        "VecCore.get_state": c.get_state,
        "VecCore.targets": c.targets,
        "VecCore.wind": c.wind,
        "VecCore.params_of": lambda: c.params_of(0),
        "VecCore.hover_action": c.hover_action,
        "VecCore.__repr__": lambda: repr(c),
    }


def test_a_panic_in_any_method_is_an_internal_error_not_a_base_exception():
    s = quad_gym.Sim(n=3)
    c = _native.VecCore(3)
    calls = {**sim_calls(s), **core_calls(c)}
    try:
        for name, call in calls.items():
            _native._panic_in(name)
            with pytest.raises(quad_gym.QuadGymInternalError, match=f"{name}: panic requested"):
                call()
            _native._panic_in(None)
            call()  # the object still works
    finally:
        _native._panic_in(None)


def busy_while_stepping(step, calls: dict[str, object]) -> set[str]:
    """The names of ``calls`` that raised ``QuadGymBusyError`` while ``step`` ran in another
    thread (each tried until one step overlaps it)."""
    busy = set()
    for name, call in calls.items():
        for _ in range(20):
            t = threading.Thread(target=step)
            t.start()
            time.sleep(0.02)
            try:
                call()
                overlapped = False
            except quad_gym.QuadGymBusyError as e:
                assert "another thread" in str(e) and str(e).startswith(name), e
                overlapped = True
            t.join()
            if overlapped:
                busy.add(name)
                break
    return busy


def test_using_an_object_from_two_threads_raises_a_documented_busy_error():
    s = quad_gym.Sim(n=64, num_threads=1)
    w = np.tile(s.params.hover_speeds(), (64, 1))
    calls = sim_calls(s)
    assert busy_while_stepping(lambda: s.step(w, 100_000), calls) == set(calls)
    c = _native.VecCore(256, {"control_hz": 1.0, "substeps": 10_000}, "next_step", 1)
    c.reset(seed=0)
    a = np.zeros((256, 4), np.float32)
    calls = core_calls(c)
    assert busy_while_stepping(lambda: c.step(a), calls) == set(calls)
    assert issubclass(quad_gym.QuadGymBusyError, RuntimeError)
    env = gym.make_vec(
        "Quad-v0",
        num_envs=256,
        vectorization_mode="vector_entry_point",
        control_hz=1.0,
        substeps=10_000,
        num_threads=1,
    )
    env.reset(seed=0)
    t = threading.Thread(target=lambda: env.step(a))
    t.start()
    time.sleep(0.02)
    with pytest.raises(quad_gym.QuadGymBusyError, match="this env is being stepped"):
        env.step(a)
    t.join()
    env.step(a)


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs fork")
def test_an_object_forked_while_another_thread_steps_it_stays_busy_in_the_child():
    s = quad_gym.Sim(n=64, num_threads=1)
    w = np.tile(s.params.hover_speeds(), (64, 1))
    fresh = quad_gym.Sim(n=1, num_threads=1)
    t = threading.Thread(target=lambda: s.step(w, 100_000))
    t.start()
    time.sleep(0.02)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # fork with threads (3.12+)
        pid = os.fork()
    if pid == 0:
        code = 1
        try:
            _ = s.position
        except quad_gym.QuadGymBusyError:
            fresh.step(np.zeros((1, 4)))
            code = 0 if quad_gym.Sim(n=2).finite().all() else 2
        finally:
            os._exit(code)
    t.join()
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    _ = s.position  # the parent's copy was released when its step ended


def diverging_kwargs(**extra):
    return dict(
        control_hz=10.0,
        substeps=1,
        max_distance=float("inf"),
        max_tilt_deg=180.0,
        ground=False,
        max_episode_steps=0,
        num_threads=1,
        **extra,
    )


def test_a_state_beyond_float32_ends_the_episode_with_a_finite_reward():
    e = gym.make_vec(
        "Quad-v0", num_envs=16, vectorization_mode="vector_entry_point", **diverging_kwargs()
    )
    e.reset(seed=0)
    a = np.tile(np.array([1, -1, 1, -1], np.float32), (16, 1))
    ended = 0
    for _ in range(600):
        o, r, te, tr, info = e.step(a)
        assert np.isfinite(r).all(), r
        assert not tr.any()
        assert (info["crashed"] == te).all()
        rates = e.unwrapped.core.get_state()["body_rates"]
        live = ~te
        # An instance that goes on reports its state as it is: nothing reads as "at rest".
        assert np.isfinite(o[live]).all()
        assert np.array_equal(o[live, 15:18], rates[live].astype(np.float32))
        ended += int(te.sum())
    assert ended > 0
    for task in ["hover", "waypoint"]:
        env = quad_gym.QuadEnv(task=task, **diverging_kwargs())
        env.reset(seed=3)
        for _ in range(600):
            _, r, terminated, _, info = env.step(np.array([1, -1, 1, -1], np.float32))
            assert np.isfinite(r)
            if terminated:
                assert info["crashed"]
                break
        assert terminated, task
    v = QuadVecEnv(num_envs=4, **diverging_kwargs())
    v.reset()
    for _ in range(600):
        _, r, dones, infos = v.step(np.tile([1, -1, 1, -1], (4, 1)))
        assert np.isfinite(r).all()
        if dones.any():
            assert all(infos[i]["crashed"] for i in np.flatnonzero(dones))
            break
    assert dones.any()


def test_sim_finite_reports_a_diverged_batch():
    s = quad_gym.Sim(n=3, dt=0.1)
    assert s.finite().tolist() == [True] * 3
    rng = np.random.default_rng(0)
    w = s.params.max_motor_speed
    hover = np.array(s.params.hover_speeds())
    for _ in range(1000):
        cmd = np.tile(hover, (3, 1))
        cmd[0] = rng.choice([-w, w], size=4)
        s.step(cmd)
    ok = s.finite()
    assert ok.dtype == np.bool_ and ok.tolist() == [False, True, True]
    assert not np.isfinite(s.get_state()["body_rates"][0]).all()


def test_a_seed_whose_last_instance_would_wrap_is_rejected():
    e = gym.make_vec("Quad-v0", num_envs=2, vectorization_mode="vector_entry_point")
    with pytest.raises(
        quad_gym.QuadGymInputError, match=r"^seed: expected an int in 0\.\.=18446744073709551614"
    ):
        e.reset(seed=2**64 - 1)
    e.reset(seed=2**64 - 2)
    quad_gym.QuadEnv().reset(seed=2**64 - 1)
    with pytest.raises(quad_gym.QuadGymInputError, match=r"^seed:"):
        _native.VecCore(2).reset(seed=2**64 - 1)
    v = QuadVecEnv(num_envs=2)
    with pytest.raises(quad_gym.QuadGymInputError, match=r"^seed:"):
        v.seed(2**64 - 1)
    assert v.seed(2**64 - 2) == [2**64 - 2, 2**64 - 1]
    v.reset()


@pytest.mark.parametrize(
    ("call", "arg"),
    [
        (lambda s, c: s.set_state(position=[0, 0, 0], env_ids=[2**63]), "env_ids"),
        (
            lambda s, c: s.set_state(position=[0, 0, 0], env_ids=np.array([2**63], np.uint64)),
            "env_ids",
        ),
        (lambda s, c: s.set_state(position=[0, 0, 0], env_ids=[2**70]), "env_ids"),
        (lambda s, c: s.reset(env_ids=[-1]), "env_ids"),
        (lambda s, c: s.set_params("generic", env_ids=[2**64]), "env_ids"),
        (lambda s, c: s.params_of(-1), "i"),
        (lambda s, c: s.params_of(2**70), "i"),
        (lambda s, c: c.params_of(-1), "i"),
        (lambda s, c: c.params_of(2**64), "i"),
        (lambda s, c: quad_gym.Sim(n=2**70), "n"),
        (lambda s, c: quad_gym.Sim(n=-(2**70)), "n"),
        (lambda s, c: quad_gym.Sim(num_threads=2**70), "num_threads"),
        (lambda s, c: quad_gym.Sim(dt=2**1100), "dt"),
        (lambda s, c: s.step(np.zeros((2, 4)), substeps=2**64), "substeps"),
        (lambda s, c: s.step(np.zeros((2, 4)), substeps=-1), "substeps"),
        (lambda s, c: _native.VecCore(2**64), "num_envs"),
        (lambda s, c: _native.VecCore(1, num_threads=2**64), "num_threads"),
        (lambda s, c: _native.VecCore(1, {"substeps": 2**64}), "substeps"),
        (lambda s, c: _native.VecCore(1, {"control_hz": 2**1100}), "control_hz"),
        (lambda s, c: c.reset(seed=2**64), "seed"),
        (lambda s, c: c.reset(seed=-(2**64)), "seed"),
        (lambda s, c: quad_gym.QuadParams(mass=2**1100), "mass"),
        (lambda s, c: s.set_params("generic", env_ids=[0, 0]), "env_ids"),
    ],
)
def test_out_of_range_ints_are_value_errors_naming_the_argument(call, arg):
    s, c = quad_gym.Sim(n=2), _native.VecCore(2)
    before = s.get_state()
    with pytest.raises(quad_gym.QuadGymInputError, match=f"^{arg}: expected"):
        call(s, c)
    for k, v in s.get_state().items():
        assert np.array_equal(v, before[k]), k


@pytest.mark.parametrize(
    ("call", "arg"),
    [
        (lambda s: quad_gym.Sim(n=True), "n"),
        (lambda s: quad_gym.Sim(dt=True), "dt"),
        (lambda s: quad_gym.Sim(num_threads=True), "num_threads"),
        (lambda s: quad_gym.Sim(model=1), "model"),
        (lambda s: quad_gym.Sim(integrator=None), "integrator"),
        (lambda s: quad_gym.Sim(n=2.0), "n"),
        (lambda s: s.step(np.zeros((2, 4)), substeps=True), "substeps"),
        (lambda s: s.step(np.zeros((2, 4)), substeps=1.0), "substeps"),
        (lambda s: s.params_of(True), "i"),
        (lambda s: s.set_state(position=[0, 0, 0], env_ids=[True, 0]), "env_ids"),
        (lambda s: s.set_state(position=[0, 0, 0], env_ids=[0.0]), "env_ids"),
        (lambda s: setattr(s, "num_threads", "2"), "num_threads"),
        (lambda s: setattr(s, "num_threads", True), "num_threads"),
        (lambda s: quad_gym.QuadParams(5), "preset"),
        (lambda s: quad_gym.QuadParams.preset(None), "name"),
        (lambda s: quad_gym.QuadParams.from_dict(5), "d"),
        (lambda s: quad_gym.QuadParams(mass=True), "mass"),
        (lambda s: _native.VecCore(True), "num_envs"),
        (lambda s: _native.VecCore(1, autoreset=3), "autoreset"),
        (lambda s: _native.VecCore(1).reset(seed=True), "seed"),
        (lambda s: quad_gym.QuadEnv().reset(seed=True), "seed"),
        (lambda s: gym.make("Quad-v0").reset(seed=True), "seed"),
        (
            lambda s: gym.make_vec(
                "Quad-v0", num_envs=2, vectorization_mode="vector_entry_point"
            ).reset(seed=True),
            "seed",
        ),
        (lambda s: QuadVecEnv(num_envs=2).seed(True), "seed"),
        (lambda s: QuadVecEnv(num_envs=2).seed("1"), "seed"),
        (lambda s: quad_gym.QuadEnv().reset(options=5), "options"),
        (
            lambda s: gym.make_vec(
                "Quad-v0", num_envs=2, vectorization_mode="vector_entry_point"
            ).reset(options=5),
            "options",
        ),
        (lambda s: QuadVecEnv(num_envs=2).set_options(5), "options"),
    ],
)
def test_wrong_types_are_type_errors_naming_the_argument(call, arg):
    s = quad_gym.Sim(n=2)
    with pytest.raises(quad_gym.QuadGymTypeError, match=f"^{arg}: "):
        call(s)
    assert s.num_threads >= 1


def test_an_airframe_that_cannot_hover_is_rejected_with_one_message():
    msg = r"^params: expected an airframe that can hover.*thrust-to-weight 0\.029"
    with pytest.raises(quad_gym.QuadGymInputError, match=msg):
        quad_gym.QuadParams(mass=100.0)
    with pytest.raises(quad_gym.QuadGymInputError, match=msg):
        quad_gym.Sim(params={"mass": 100.0})
    for extra in [{}, {"domain_randomization": 0.01}]:
        with pytest.raises(quad_gym.QuadGymInputError, match=msg):
            quad_gym.QuadEnv(params={"mass": 100.0}, **extra)
    with pytest.raises(quad_gym.QuadGymInputError, match=r"^domain_randomization: .*nominal"):
        quad_gym.QuadEnv(domain_randomization=0.6)


def test_set_params_rejects_repeated_ids_and_changes_nothing():
    s = quad_gym.Sim(n=3)
    with pytest.raises(quad_gym.QuadGymInputError, match=r"^env_ids: .*got 0 twice"):
        s.set_params({"mass": 1.1}, env_ids=[0, 2, 0])
    assert s.params_of(0)["mass"] == 1.0 and s.params_of(2)["mass"] == 1.0
    s.set_params({"mass": 1.1}, env_ids=[2, 0])
    assert [s.params_of(i)["mass"] for i in range(3)] == [1.1, 1.0, 1.1]


def test_step_wait_without_step_async_is_a_type_error():
    v = QuadVecEnv(num_envs=2)
    v.reset()
    with pytest.raises(quad_gym.QuadGymTypeError, match=r"^step_wait: no actions given"):
        v.step_wait()


def make_envs():
    return {
        "QuadEnv": (quad_gym.QuadEnv(), lambda e: e.step(np.zeros(4, np.float32))),
        "QuadVectorEnv": (
            gym.make_vec("Quad-v0", num_envs=2, vectorization_mode="vector_entry_point"),
            lambda e: e.step(np.zeros((2, 4), np.float32)),
        ),
        "QuadVecEnv": (QuadVecEnv(num_envs=2), lambda e: e.step(np.zeros((2, 4), np.float32))),
    }


def test_stepping_before_reset_raises_reset_needed_like_gymnasium():
    for env, step in make_envs().values():
        with pytest.raises(quad_gym.QuadGymResetNeeded, match=r"called before reset\(\)"):
            step(env)
        with pytest.raises(gym.error.ResetNeeded):
            step(env)
        env.reset()
        step(env)
        env.close()
    with pytest.raises(gym.error.ResetNeeded):
        gym.make("Quad-v0").step(np.zeros(4, np.float32))


def test_using_an_env_after_close_raises_a_closed_error():
    for name, (env, step) in make_envs().items():
        env.reset()
        env.close()
        env.close()  # still safe twice
        with pytest.raises(quad_gym.QuadGymClosedError, match=f"this {name} is closed"):
            step(env)
        with pytest.raises(gym.error.ClosedEnvironmentError):
            env.reset()


@pytest.mark.parametrize("mode", [np.array([]), np.array(["rgb_array"]), 3, ["human"]])
def test_a_render_mode_that_is_not_a_string_is_a_clean_error(mode):
    import gymnasium as gym

    from quad_gym.env import QuadEnv
    from quad_gym.sb3 import QuadVecEnv

    makers = [
        lambda: QuadEnv(render_mode=mode),
        lambda: QuadVecEnv(2, render_mode=mode),
        lambda: gym.make_vec(
            "Quad-v0", num_envs=2, vectorization_mode="vector_entry_point", render_mode=mode
        ),
    ]
    for make in makers:
        with pytest.raises(quad_gym.QuadGymInputError, match="render_mode"):
            make()
