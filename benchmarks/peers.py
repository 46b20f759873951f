"""Adapters that give peer simulators the benchmark interface of ``benchmarks.run``.

Every adapter is a :class:`Case`: built once for a batch size N, a thread count and a
number of physics substeps per 100 Hz control step, it runs ``steps`` control steps with
pre-generated random actions and returns the seconds spent in the timed calls. Building a
case raises :class:`Unsupported` (with the reason, which ``run.py`` prints and records)
when the peer cannot be configured to match, and :class:`NotInstalled` when the peer
package is missing or fails to import.

Peers (``pip install .[bench]``):

* ``l2f``, the Learning-to-Fly simulator (PyPI ``l2f``, C++ via pybind11, compiled on
  install with ``-Ofast -march=native -fopenmp``, float32, 100 Hz, one RK4 step per
  control step, compile-time batch sizes 1, 2, 4, ..., 8192). Its vectorized API is
  ``l2f.vector<N>`` (``step``, ``observe``, ``reward``, ``terminated``,
  ``sample_initial_state_if_truncated``); threads are OpenMP threads, set per call with
  ``omp_set_num_threads``. N = 65536 runs as eight ``vector8192`` batches stepped in turn.
* ``crazyflow`` (PyPI ``crazyflow``, JAX + MuJoCo MJX, float32, jit-compiled). Its
  vector env ``crazyflow.envs.ReachPosEnv`` runs a 500 Hz simulation under a 100 Hz
  control rate (5 substeps); for 1 substep its simulation rate is patched to 100 Hz (the
  env does not take it as an argument). XLA's CPU thread pool is sized at import, so
  crazyflow is measured only with all cores.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import importlib
import importlib.metadata
import sys
import time
import types
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

#: Control rate of every benchmark configuration, Hz.
CONTROL_HZ = 100

#: Control steps between untimed resets of raw physics cases (1 s at 100 Hz), so random
#: actions do not spin the vehicles up without bound.
RESET_EVERY = 100


class NotInstalled(Exception):
    """The peer package is missing or fails to import."""


class Unsupported(Exception):
    """The peer cannot be configured to match the requested case."""


@dataclass
class Case:
    """A configured simulator that runs timed blocks of control steps.

    Attributes:
        sim: Simulator and entry point, e.g. ``"l2f vector env"``.
        entry: ``"env"`` (observation, reward, termination and autoreset every step) or
            ``"physics"`` (dynamics only).
        n: Batch size.
        threads: Worker threads, or None where the peer's thread count is not ours to set.
        substeps: Physics steps per control step.
        run: ``run(steps)`` runs ``steps`` control steps and returns the timed seconds.
        note: How the case was configured, for the JSON.
        close: Releases resources.
        held_bytes: Bytes of pre-generated actions the case holds (memory probes subtract
            them, so they report the simulator alone).
    """

    sim: str
    entry: str
    n: int
    threads: int | None
    substeps: int
    run: Callable[[int], float]
    note: str = ""
    close: Callable[[], None] = lambda: None
    held_bytes: int = 0


def nbytes(arrays: Any) -> int:
    """Total bytes of a list of arrays (numpy or JAX), or of nested lists of them."""
    if isinstance(arrays, (list, tuple)):
        return sum(nbytes(a) for a in arrays)
    return int(arrays.nbytes)


#: Upper bound of the pre-generated action pool per case, bytes (memory probes lower it).
POOL_BYTES = 16 << 20


#: A case's name and a function that builds it (so a case can be built on its own).
Builder = tuple[str, Callable[[], Case]]


def version(package: str) -> str | None:
    """Installed version of a distribution, or None."""
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return None


def _import(name: str) -> types.ModuleType:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return importlib.import_module(name)
    except Exception as e:  # any import failure means: skip this peer
        raise NotInstalled(f"{name}: {type(e).__name__}: {e}") from None


def random_actions(rng: np.random.Generator, n: int, low: Any, high: Any, dtype: Any) -> np.ndarray:
    """A pool of pre-generated actions of shape (k, n, 4), uniform in [low, high].

    The pool holds at most ``POOL_BYTES`` (and at least 4 steps); runs cycle through it.
    """
    k = int(max(4, min(64, POOL_BYTES // (n * 4 * np.dtype(dtype).itemsize))))
    low = np.broadcast_to(np.asarray(low, dtype=np.float64), (4,))
    high = np.broadcast_to(np.asarray(high, dtype=np.float64), (4,))
    return (low + (high - low) * rng.random((k, n, 4))).astype(dtype)


# ---------------------------------------------------------------------------------------
# l2f
# ---------------------------------------------------------------------------------------


@functools.cache
def _gomp() -> Any:
    """libgomp, the OpenMP runtime l2f links against (None if it cannot be loaded)."""
    try:
        return ctypes.CDLL("libgomp.so.1")
    except OSError:
        return None


def _l2f_threads(threads: int | None) -> None:
    gomp = _gomp()
    # 0 or None: OpenMP's own default, what a user who sets nothing gets.
    if gomp is not None and threads:
        gomp.omp_set_num_threads(int(threads))


class _L2FBatch:
    """One ``l2f.vector<N>`` batch with its states, parameters and RNGs."""

    def __init__(self, l2f: Any, n: int, seed: int) -> None:
        self.v = l2f.vector_selector[n]
        self.device = l2f.Device()
        self.rng = self.v.VectorRng()
        self.env = self.v.VectorEnvironment()
        self.params = self.v.VectorParameters()
        self.state = self.v.VectorState()
        self.next_state = self.v.VectorState()
        self.v.initialize_rng(self.device, self.rng, seed)
        self.v.initialize_environment(self.device, self.env)
        self.reset()
        self.n = n
        self.obs_dim = int(self.env.OBSERVATION_DIM)
        self.limit = int(self.env.EPISODE_STEP_LIMIT)
        self.episode_step = np.zeros(n, dtype=np.int32)

    def reset(self) -> None:
        self.v.sample_initial_parameters(self.device, self.env, self.params, self.rng)
        self.v.sample_initial_state(self.device, self.env, self.params, self.state, self.rng)

    def physics(self, a: np.ndarray) -> None:
        self.v.step(self.device, self.env, self.params, self.state, a, self.next_state, self.rng)
        self.state.assign(self.next_state)

    def env_step(self, a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One env step as ``l2f.wrappers.sb3.L2F.step_wait`` does it, minus its per-env
        Python loop that builds SB3 info dicts: step, observe, reward, terminated,
        truncation, same-step reset of the ended ones, observe again."""
        v, d = self.v, self.device
        v.step(d, self.env, self.params, self.state, a, self.next_state, self.rng)
        obs = np.empty((self.n, self.obs_dim), dtype=np.float32)
        v.observe(d, self.env, self.params, self.next_state, obs, self.rng)
        reward = np.empty(self.n, dtype=np.float32)
        v.reward(d, self.env, self.params, self.state, a, self.next_state, reward, self.rng)
        done = np.empty(self.n, dtype=bool)
        v.terminated(d, self.env, self.params, self.next_state, done, self.rng)
        done |= self.episode_step >= self.limit
        self.episode_step += 1
        self.episode_step *= ~done
        if done.any():
            v.sample_initial_parameters_if_truncated(d, self.env, self.params, done, self.rng)
            v.sample_initial_state_if_truncated(
                d, self.env, self.params, self.next_state, done, self.rng
            )
            obs = np.empty((self.n, self.obs_dim), dtype=np.float32)
            v.observe(d, self.env, self.params, self.next_state, obs, self.rng)
        self.state.assign(self.next_state)
        return obs, reward, done


def l2f_cases(n: int, threads: int | None, substeps: int, seed: int = 0) -> list[Builder]:
    """The l2f cases for batch size ``n``: vector env, SB3 VecEnv and raw physics."""
    l2f = _import("l2f")
    if substeps != 1:
        raise Unsupported("l2f is compiled for 100 Hz with one physics step per control step")
    if _gomp() is None:
        raise Unsupported("libgomp.so.1 not found, so l2f's thread count cannot be set")
    sizes = sorted(l2f.vector_selector)
    if n in sizes:
        parts = [n]
    elif n > sizes[-1] and n % sizes[-1] == 0:
        parts = [sizes[-1]] * (n // sizes[-1])
    else:
        raise Unsupported(f"l2f has compile-time batch sizes {sizes} only; got N = {n}")
    note_parts = f"{len(parts)} x vector{parts[0]}" if len(parts) > 1 else f"vector{n}"
    rng = np.random.default_rng(seed)
    cases = []

    def make_env() -> Case:
        batches = [_L2FBatch(l2f, k, seed + 1000 * i) for i, k in enumerate(parts)]
        acts = [random_actions(rng, k, -1.0, 1.0, np.float32) for k in parts]
        counter = [0]

        def run(steps: int) -> float:
            _l2f_threads(threads)
            c = counter[0]
            t0 = time.perf_counter()
            for s in range(c, c + steps):
                for b, a in zip(batches, acts, strict=True):
                    b.env_step(a[s % len(a)])
            dt = time.perf_counter() - t0
            counter[0] = c + steps
            return dt

        return Case(
            "l2f vector env",
            "env",
            n,
            threads,
            1,
            run,
            f"l2f.{note_parts}: step+observe+reward+terminated+same-step reset, "
            "fresh output arrays each step (l2f.wrappers.sb3 minus its per-env info loop)",
            held_bytes=nbytes(acts),
        )

    def make_physics() -> Case:
        batches = [_L2FBatch(l2f, k, seed + 1000 * i) for i, k in enumerate(parts)]
        acts = [random_actions(rng, k, -1.0, 1.0, np.float32) for k in parts]
        counter = [0]

        def run(steps: int) -> float:
            _l2f_threads(threads)
            total, done = 0.0, 0
            while done < steps:
                c = counter[0]
                k = min(steps - done, RESET_EVERY - c % RESET_EVERY)
                t0 = time.perf_counter()
                for s in range(c, c + k):
                    for b, a in zip(batches, acts, strict=True):
                        b.physics(a[s % len(a)])
                total += time.perf_counter() - t0
                done += k
                counter[0] = c + k
                if counter[0] % RESET_EVERY == 0:
                    for b in batches:
                        b.reset()
            return total

        return Case(
            "l2f physics",
            "physics",
            n,
            threads,
            1,
            run,
            f"l2f.{note_parts}.step + state.assign, untimed reset every {RESET_EVERY} steps",
            held_bytes=nbytes(acts),
        )

    cases.append(("l2f vector env", make_env))
    cases.append(("l2f physics", make_physics))
    cases.append(("l2f SB3 VecEnv", functools.partial(_l2f_sb3_case, n, threads, seed)))
    return cases


def _l2f_sb3_case(n: int, threads: int | None, seed: int) -> Case:
    """l2f's own SB3 VecEnv (``l2f.wrappers.sb3.L2F``).

    The wrapper imports ``l2f.ui_server`` (a separate package, only used for rendering);
    where it is missing an empty stand-in module is registered for the import.
    """
    l2f = _import("l2f")
    if n not in l2f.vector_selector:
        raise Unsupported(f"l2f.wrappers.sb3.L2F takes the compile-time sizes only; got N = {n}")
    _import("stable_baselines3")
    if "l2f.ui_server" not in sys.modules:
        try:
            importlib.import_module("l2f.ui_server")
        except ImportError:
            sys.modules["l2f.ui_server"] = types.ModuleType("l2f.ui_server")
    wrapper = _import("l2f.wrappers.sb3")
    env = wrapper.L2F(n, seed=seed, start_ui_server=False)
    env.reset()
    acts = random_actions(np.random.default_rng(seed), n, -1.0, 1.0, np.float32)
    counter = [0]

    def run(steps: int) -> float:
        _l2f_threads(threads)
        c = counter[0]
        t0 = time.perf_counter()
        for s in range(c, c + steps):
            env.step(acts[s % len(acts)])
        dt = time.perf_counter() - t0
        counter[0] = c + steps
        return dt

    return Case(
        "l2f SB3 VecEnv",
        "env",
        n,
        threads,
        1,
        run,
        "l2f.wrappers.sb3.L2F.step (step_async + step_wait, SB3 info dicts)",
        held_bytes=nbytes(acts),
    )


# ---------------------------------------------------------------------------------------
# crazyflow
# ---------------------------------------------------------------------------------------


def _crazyflow_modules() -> tuple[Any, Any, Any]:
    jax = _import("jax")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with contextlib.redirect_stdout(sys.stderr):
            envs = _import("crazyflow.envs")
            sim_mod = _import("crazyflow.sim.sim")
    return jax, envs, sim_mod


def crazyflow_cases(n: int, threads: int | None, substeps: int, seed: int = 0) -> list[Builder]:
    """The crazyflow cases for batch size ``n``: ``ReachPosEnv`` and raw ``Sim`` physics."""
    _crazyflow_modules()
    if threads and threads != _cores():
        raise Unsupported(
            "XLA's CPU thread pool is sized at import; crazyflow runs only with all "
            f"{_cores()} cores"
        )
    if substeps not in (1, 5):
        raise Unsupported("crazyflow is measured with 1 (100 Hz sim) or 5 (500 Hz) substeps")
    return [
        ("crazyflow vector env", functools.partial(_crazyflow_env, n, threads, substeps, seed)),
        ("crazyflow physics", functools.partial(_crazyflow_physics, n, threads, substeps, seed)),
    ]


def _crazyflow_sim_kwargs(substeps: int) -> dict[str, int]:
    freq = CONTROL_HZ * substeps
    return {
        "freq": freq,
        "state_freq": CONTROL_HZ,
        "attitude_freq": freq,
        "body_rate_freq": freq,
        "force_torque_freq": freq,
    }


def _crazyflow_env(n: int, threads: int | None, substeps: int, seed: int) -> Case:
    jax, envs, _ = _crazyflow_modules()
    sim_kwargs = _crazyflow_sim_kwargs(substeps)
    freq = sim_kwargs["freq"]
    drone_env = importlib.import_module("crazyflow.envs.drone_env")
    rng = np.random.default_rng(seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # ReachPosEnv builds its Sim at the default 500 Hz; the sim rate is not an argument.
        orig = drone_env.Sim
        drone_env.Sim = functools.partial(orig, **sim_kwargs)
        try:
            env = envs.ReachPosEnv(num_envs=n, freq=CONTROL_HZ)
        finally:
            drone_env.Sim = orig
        env.reset(seed=seed)
        space = env.single_action_space
        acts = [
            jax.device_put(a) for a in random_actions(rng, n, space.low, space.high, np.float32)
        ]
        jax.block_until_ready(env.step(acts[0]))
    assert env.n_substeps == substeps, (env.n_substeps, substeps)
    counter = [0]

    def run_env(steps: int) -> float:
        c = counter[0]
        t0 = time.perf_counter()
        out = None
        for s in range(c, c + steps):
            out = env.step(acts[s % len(acts)])
        jax.block_until_ready(out)
        dt = time.perf_counter() - t0
        counter[0] = c + steps
        return dt

    return Case(
        "crazyflow vector env",
        "env",
        n,
        threads,
        substeps,
        run_env,
        f"crazyflow.envs.ReachPosEnv(num_envs={n}, freq=100), sim at {freq} Hz "
        f"({env.sim.dynamics} dynamics, {env.sim.control} control, "
        f"{env.sim.integrator} integrator), actions as JAX arrays, "
        "block_until_ready on the outputs",
        env.close,
        nbytes(acts),
    )


def _crazyflow_physics(n: int, threads: int | None, substeps: int, seed: int) -> Case:
    jax, _, sim_mod = _crazyflow_modules()
    sim_kwargs = _crazyflow_sim_kwargs(substeps)
    freq = sim_kwargs["freq"]
    rng = np.random.default_rng(seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sim = sim_mod.Sim(
            n_worlds=n, n_drones=1, dynamics="first_principles", control="rotor_vel", **sim_kwargs
        )
        lo, hi = sim_mod.rotor_vel_limits(sim.dynamics, sim.drone)
        cmds = [
            jax.device_put(a.reshape(n, 1, 4)) for a in random_actions(rng, n, lo, hi, np.float32)
        ]
        sim.rotor_vel_control(cmds[0])
        sim.step(substeps)
        jax.block_until_ready(sim.data)
    pcounter = [0]

    def run_physics(steps: int) -> float:
        total, done = 0.0, 0
        while done < steps:
            c = pcounter[0]
            k = min(steps - done, RESET_EVERY - c % RESET_EVERY)
            t0 = time.perf_counter()
            for s in range(c, c + k):
                sim.rotor_vel_control(cmds[s % len(cmds)])
                sim.step(substeps)
            jax.block_until_ready(sim.data)
            total += time.perf_counter() - t0
            done += k
            pcounter[0] = c + k
            if pcounter[0] % RESET_EVERY == 0:
                sim.reset()
                jax.block_until_ready(sim.data)
        return total

    return Case(
        "crazyflow physics",
        "physics",
        n,
        threads,
        substeps,
        run_physics,
        f"crazyflow.sim.Sim(n_worlds={n}, freq={freq}, first_principles, rotor_vel): "
        f"rotor_vel_control + step({substeps}), untimed reset every {RESET_EVERY} steps",
        sim.close,
        nbytes(cmds),
    )


def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0))


#: Peer name -> (distributions whose versions are recorded, case factory).
PEERS: dict[str, tuple[tuple[str, ...], Callable[..., list[Builder]]]] = {
    "l2f": (("l2f",), l2f_cases),
    "crazyflow": (("crazyflow", "jax", "jaxlib", "mujoco", "mujoco-mjx"), crazyflow_cases),
}


def peer_status(name: str) -> tuple[bool, str]:
    """Whether peer ``name`` imports, and a note (its version, or why it is skipped)."""
    dists, _ = PEERS[name]
    try:
        if name == "crazyflow":
            _crazyflow_modules()
        else:
            _import(name)
    except NotInstalled as e:
        hint = "not installed" if version(dists[0]) is None else "fails to import"
        return False, f"{name} {hint} ({e}); install with `pip install .[bench]`"
    return True, f"{name} {version(dists[0])}"
