"""quad_gym's own entry points as benchmark cases (see :mod:`benchmarks.peers` for the
interface): the raw ``quad_gym.Sim``, the native Gymnasium vector env
(``gymnasium.make_vec("Quad-v0", vectorization_mode="vector_entry_point")``) and the SB3
``quad_gym.sb3.QuadVecEnv``.

Every case runs at 100 Hz control with ``substeps`` physics steps per control step
(physics dt = 1 / (100 substeps)) and random actions drawn before timing: uniform in
[-1, 1]^4 for the envs ("normalized" action mode), and the same numbers mapped to signed
motor speeds in rad/s (the envs' mapping) for ``Sim``.
"""

from __future__ import annotations

import time
import warnings
from typing import Any

import numpy as np

from benchmarks.peers import (
    CONTROL_HZ,
    RESET_EVERY,
    Builder,
    Case,
    Unsupported,
    nbytes,
    random_actions,
)

#: Spin directions of motors 1-4 (docs/env-core.md, ``action_mode``).
SPIN = np.array([1.0, -1.0, 1.0, -1.0])


def _quad_gym() -> Any:
    import quad_gym

    return quad_gym


def normalized_to_rad_s(a: np.ndarray, hover: float, w_max: float) -> np.ndarray:
    """The envs' "normalized" action mapping: 0 = hover, -1 = stopped, +1 = full speed."""
    mag = np.where(a >= 0, hover + a * (w_max - hover), hover * (1.0 + a))
    return np.ascontiguousarray(mag * SPIN, dtype=np.float64)


def _sim_case(n: int, threads: int | None, substeps: int, seed: int) -> Case:
    qg = _quad_gym()
    threads_kw = {"num_threads": threads} if threads else {}
    sim = qg.Sim(n=n, dt=1.0 / (CONTROL_HZ * substeps), **threads_kw)
    p = sim.params
    pool = random_actions(np.random.default_rng(seed), n, -1.0, 1.0, np.float32)
    acts = [normalized_to_rad_s(a, p.hover_speed(), p.max_motor_speed) for a in pool]
    counter = [0]

    def run(steps: int) -> float:
        total, done = 0.0, 0
        while done < steps:
            c = counter[0]
            k = min(steps - done, RESET_EVERY - c % RESET_EVERY)
            t0 = time.perf_counter()
            for s in range(c, c + k):
                sim.step(acts[s % len(acts)], substeps)
            total += time.perf_counter() - t0
            done += k
            counter[0] = c + k
            if counter[0] % RESET_EVERY == 0:
                sim.reset()
        return total

    return Case(
        "quad_gym Sim",
        "physics",
        n,
        threads,
        substeps,
        run,
        f"quad_gym.Sim(n={n}, dt=1/{CONTROL_HZ * substeps}, euler, rigid).step(w, {substeps}), "
        f"float64 rad/s commands, untimed reset every {RESET_EVERY} steps",
        held_bytes=nbytes(acts),
    )


def env_kwargs(substeps: int, threads: int | None) -> dict[str, Any]:
    """Keyword arguments of both env entry points for a benchmark configuration; threads
    0 or None passes no ``num_threads``, as a user who leaves it out."""
    kwargs: dict[str, Any] = {"control_hz": float(CONTROL_HZ), "substeps": substeps}
    if threads:
        kwargs["num_threads"] = threads
    return kwargs


def make_vector_env(n: int, threads: int | None, substeps: int) -> Any:
    """``gymnasium.make_vec("Quad-v0", ...)`` through the native vector entry point."""
    import gymnasium as gym

    _quad_gym()  # the package registers its envs on import, where it does
    if "Quad-v0" not in gym.registry:
        from quad_gym.registration import register_envs

        register_envs()
    return gym.make_vec(
        "Quad-v0",
        num_envs=n,
        vectorization_mode="vector_entry_point",
        **env_kwargs(substeps, threads),
    )


def make_sb3_env(n: int, threads: int | None, substeps: int) -> Any:
    """``quad_gym.sb3.QuadVecEnv`` for a benchmark configuration."""
    from quad_gym import sb3

    return sb3.QuadVecEnv(num_envs=n, **env_kwargs(substeps, threads))


def _env_case(kind: str, n: int, threads: int | None, substeps: int, seed: int) -> Case:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = (make_vector_env if kind == "vector" else make_sb3_env)(n, threads, substeps)
    if kind == "vector":
        env.reset(seed=seed)
    else:
        env.seed(seed)
        env.reset()
    acts = random_actions(np.random.default_rng(seed), n, -1.0, 1.0, np.float32)
    counter = [0]
    step = env.step

    def run(steps: int) -> float:
        c = counter[0]
        t0 = time.perf_counter()
        for s in range(c, c + steps):
            step(acts[s % len(acts)])
        dt = time.perf_counter() - t0
        counter[0] = c + steps
        return dt

    if kind == "vector":
        name = "quad_gym VectorEnv"
        note = (
            'gymnasium.make_vec("Quad-v0", vectorization_mode="vector_entry_point", '
            f"control_hz=100, substeps={substeps}), hover task, next-step autoreset"
        )
    else:
        name = "quad_gym SB3 VecEnv"
        note = (
            f"quad_gym.sb3.QuadVecEnv(control_hz=100, substeps={substeps}).step "
            "(step_async + step_wait, SB3 info dicts), same-step autoreset"
        )
    return Case(name, "env", n, threads, substeps, run, note, env.close, nbytes(acts))


def our_cases(n: int, threads: int | None, substeps: int, seed: int = 0) -> list[Builder]:
    """Builders of quad_gym's three entry points for one configuration."""
    if n < 1:
        raise Unsupported(f"N must be >= 1, got {n}")
    return [
        ("quad_gym Sim", lambda: _sim_case(n, threads, substeps, seed)),
        ("quad_gym VectorEnv", lambda: _env_case("vector", n, threads, substeps, seed)),
        ("quad_gym SB3 VecEnv", lambda: _env_case("sb3", n, threads, substeps, seed)),
    ]
