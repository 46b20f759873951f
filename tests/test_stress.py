"""Stress: N = 1024 instances, 10,000 steps of random actions through ``QuadVectorEnv``
(many crashes and autoresets) stay finite, with flat Python and process memory."""

from __future__ import annotations

import resource
import tracemalloc

import numpy as np

from quad_gym.vector_env import QuadVectorEnv

N, STEPS, WARMUP = 1024, 10_000, 1_000


def test_long_random_run_stays_finite_with_flat_memory():
    env = QuadVectorEnv(N, max_episode_steps=200)
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=0)
    ended = 0
    tracemalloc.start()
    try:
        for t in range(STEPS):
            if t == WARMUP:
                traced_warm, _ = tracemalloc.get_traced_memory()
                rss_warm = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
            obs, rew, term, trunc, _info = env.step(rng.uniform(-1, 1, (N, 4)).astype(np.float32))
            if t % 100 == 0:
                assert np.isfinite(obs).all() and np.isfinite(rew).all()
            ended += int(term.sum() + trunc.sum())
        traced_end, _ = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    rss_end = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux
    assert np.isfinite(obs).all() and np.isfinite(rew).all()
    assert ended > N  # random actions crash: plenty of autoresets happened
    assert traced_end - traced_warm < 256 * 1024, (traced_warm, traced_end)
    assert rss_end - rss_warm < 32 * 1024, (rss_warm, rss_end)
