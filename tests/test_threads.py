"""Thread counts: resolved once, capped at the cores, rebuilt after fork; and a step makes
no file system calls at default settings (no ``num_threads``), with and without the
realism options.

The thread count is resolved when an object is built, not on each step: reading the cgroup
and affinity files on every step is slower than a whole step at small N. Two independent
checks: the kernel's per-process count of read system calls (``/proc/self/io``), and, where
strace is installed, the file system calls themselves.
"""

from __future__ import annotations

import multiprocessing
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import quad_gym
from quad_gym.sb3 import QuadVecEnv

REALISM = {
    "domain_randomization": {"mass": 0.1, "k2": 0.1},
    "motor_time_constant": 0.02,
    "wind_speed": [0.0, 2.0],
    "gust_std": 0.3,
    "obs_noise": 0.01,
    "action_delay": 2,
    "obs_delay": 2,
    "wind_schedule": [(0.0, (0.0, 0.0, 0.0)), (1.0, (2.0, 0.0, 0.0))],
    "gust_bursts": [(0.5, 1.0, 0.5)],
}
STEPS = 2000
IO = Path("/proc/self/io")


def _read_syscalls() -> int:
    for line in IO.read_text().splitlines():
        if line.startswith("syscr:"):
            return int(line.split()[1])
    raise AssertionError("/proc/self/io has no syscr line")


def _steppers(n: int, realism: bool):
    """(name, step function) for each entry point, built and reset at default threads."""
    extra = REALISM if realism else {}
    sim = quad_gym.Sim(n=n)
    hover = np.tile(sim.params.hover_speeds(), (n, 1))
    yield "Sim", lambda: sim.step(hover)

    venv = gym.make_vec("Quad-v0", num_envs=n, vectorization_mode="vector_entry_point", **extra)
    venv.reset(seed=0)
    actions = np.zeros((n, 4), np.float32)
    yield "VectorEnv", lambda: venv.step(actions)

    env = gym.make("Quad-v0", **extra)
    env.reset(seed=0)
    single = np.zeros(4, np.float32)

    def env_step():
        _, _, terminated, truncated, _ = env.step(single)
        if terminated or truncated:
            env.reset()

    yield "Env", env_step

    sb3 = QuadVecEnv(num_envs=n, **extra)
    sb3.seed(0)
    sb3.reset()

    def sb3_step():
        sb3.step_async(actions)
        sb3.step_wait()

    yield "QuadVecEnv", sb3_step


@pytest.mark.skipif(not IO.exists(), reason="needs Linux's /proc/self/io")
@pytest.mark.parametrize("realism", [False, True], ids=["plain", "realism"])
@pytest.mark.parametrize("n", [1, 64])
def test_a_step_reads_no_file(n, realism):
    for name, step in _steppers(n, realism):
        for _ in range(50):
            step()
        # What reading the counter itself costs, measured the same way.
        before = _read_syscalls()
        probe = _read_syscalls() - before
        before = _read_syscalls()
        for _ in range(STEPS):
            step()
        reads = _read_syscalls() - before - probe
        # Anything per step would show as at least STEPS reads; allow a little for the
        # interpreter's own rare work.
        assert reads < 20, f"{name}, N = {n}: {reads} read calls in {STEPS} steps"


SCRIPT = textwrap.dedent(
    """
    import os, sys
    import numpy as np
    import gymnasium as gym
    import quad_gym
    n = int(sys.argv[1])
    sim = quad_gym.Sim(n=n)
    hover = np.tile(sim.params.hover_speeds(), (n, 1))
    venv = gym.make_vec("Quad-v0", num_envs=n, vectorization_mode="vector_entry_point")
    venv.reset(seed=0)
    actions = np.zeros((n, 4), np.float32)
    for _ in range(50):
        sim.step(hover); venv.step(actions)
    os.getppid()  # start marker
    for _ in range({steps}):
        sim.step(hover); venv.step(actions)
    os.getppid()  # end marker
    """
).replace("{steps}", str(STEPS))

FILE_CALLS = ("openat", "open", "read", "statx", "stat", "newfstatat", "lseek", "close")


@pytest.mark.skipif(shutil.which("strace") is None, reason="strace is not installed")
@pytest.mark.parametrize("n", [1, 4096])
def test_no_file_system_call_between_markers_under_strace(tmp_path, n):
    log = tmp_path / "strace.log"
    calls = ",".join((*FILE_CALLS, "getppid", "sched_getaffinity"))
    command = ["strace", "-f", "-qq", "-e", f"trace={calls}", "-o", str(log)]
    proc = subprocess.run(
        [*command, sys.executable, "-c", SCRIPT, str(n)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "PYTHONHASHSEED": "0"},
    )
    if proc.returncode != 0 and "ptrace" in proc.stderr:
        pytest.skip(f"strace cannot trace here: {proc.stderr.strip()[:200]}")
    assert proc.returncode == 0, proc.stderr
    lines = log.read_text().splitlines()
    marks = [i for i, line in enumerate(lines) if "getppid(" in line]
    assert len(marks) >= 2, "markers not seen"
    between = [line for line in lines[marks[0] + 1 : marks[-1]] if "getppid(" not in line]
    assert not between, f"{len(between)} file system calls while stepping, e.g. {between[:5]}"


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()


def test_a_thread_count_beyond_the_cores_is_capped():
    cores = _cores()
    sim = quad_gym.Sim(n=4096, num_threads=100_000)
    assert 1 <= sim.num_threads <= cores
    sim.step(np.tile(sim.params.hover_speeds(), (4096, 1)))
    assert quad_gym.Sim(n=8).num_threads == sim.num_threads
    sim.num_threads = 1
    assert sim.num_threads == 1
    venv = gym.make_vec(
        "Quad-v0", num_envs=512, vectorization_mode="vector_entry_point", num_threads=10**5
    )
    venv.reset(seed=0)
    venv.step(np.zeros((512, 4), np.float32))
    assert venv.core.num_threads <= cores


def _rollout(venv, steps=20):
    venv.reset(seed=3)
    rng = np.random.default_rng(0)
    out = []
    for _ in range(steps):
        out.append(venv.step(rng.uniform(-1, 1, (venv.num_envs, 4)).astype(np.float32))[0])
    return np.stack(out)


_FORKED = None


def _child(queue):
    queue.put(_rollout(_FORKED))


@pytest.mark.skipif(
    "fork" not in multiprocessing.get_all_start_methods(), reason="needs the fork start method"
)
def test_a_pool_used_before_fork_works_in_the_child():
    global _FORKED
    _FORKED = gym.make_vec(
        "Quad-v0", num_envs=1024, vectorization_mode="vector_entry_point", num_threads=2
    )
    expected = _rollout(_FORKED)  # the parent's pool has started its workers
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(queue,))
    proc.start()
    got = queue.get(timeout=60)
    proc.join(timeout=60)
    assert proc.exitcode == 0
    np.testing.assert_array_equal(got, expected)
