"""Random streams across runs: each run seed owns its own block of env instance seeds.

With ``seed + i`` for instance i of run seed s, seeds s and s + 1 shared all but one of
their env streams; :func:`train.config.env_seed` gives run seed s the seeds from
``s * 2**32``, and both trainers build their env through :func:`train.ppo.make_vec_env`.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from train.config import ENV_SEED_BLOCK, env_seed, load_config
from train.ppo import make_vec_env


def _first_observations(seed: int, num_envs: int) -> np.ndarray:
    """The raw first observations (num_envs, obs_dim) of a training env of run ``seed``."""
    config = load_config("hover", {"normalize": None})
    venv = make_vec_env(config, num_envs, seed, num_threads=1)
    try:
        return venv.unwrapped.reset()
    finally:
        venv.close()


def test_neighbouring_run_seeds_share_no_env_stream():
    """No start of seed 5's envs is any start of seed 4's (under ``seed + i``, env i of
    seed 5 was env i + 1 of seed 4: 7 of 8 starts equal)."""
    a, b = _first_observations(4, 8), _first_observations(5, 8)
    same = (a[:, None, :] == b[None, :, :]).all(axis=2)
    assert not same.any(), np.argwhere(same)
    # Within one env, the instances still differ from each other.
    assert len({row.tobytes() for row in a}) == 8


def test_a_run_seed_gives_the_same_streams_for_any_env_count():
    """Instance i of a run depends only on the run seed and i, so a run's first envs are
    the same at 4 and at 8 envs (Gymnasium's ``seed + i`` inside one VectorEnv)."""
    np.testing.assert_array_equal(_first_observations(3, 4), _first_observations(3, 8)[:4])


def test_env_seed_blocks_are_disjoint_and_checked():
    assert env_seed(0, 256) == 0
    assert env_seed(5, 256) == 5 * 2**32
    assert env_seed(4, ENV_SEED_BLOCK) + ENV_SEED_BLOCK <= env_seed(5, 1)
    assert env_seed(2**32 - 1, 2**32) + 2**32 - 1 == 2**64 - 1
    with pytest.raises(ValueError, match=r"seed: expected a run seed in \[0, 2\*\*32\)"):
        env_seed(-1, 8)
    with pytest.raises(ValueError, match="seed: expected a run seed"):
        env_seed(2**32, 8)
    with pytest.raises(ValueError, match="num_envs: expected 1 to 2\\*\\*32"):
        env_seed(0, 0)
    with pytest.raises(TypeError, match="seed: expected an int, got float"):
        env_seed(1.0, 8)
    with pytest.raises(TypeError, match="num_envs: expected an int, got bool"):
        env_seed(1, True)
