"""The observation history (``history`` in a training config, :class:`train.interface
.Interface`): the earlier steps' velocity, body rates and previous action appended newest
first, restarted with each episode; refused by name when bad; trained on the Python
rollout, flown by ``Policy.predict`` and left out of the C pipeline."""

from __future__ import annotations

import numpy as np
import pytest
from small_runs import small_run_args

from train.interface import HISTORY_COLUMNS, MAX_HISTORY, Interface

torch = pytest.importorskip("torch")

pytestmark = pytest.mark.usefixtures("one_torch_thread")

#: A ctbr interface as the hover_ctbr recipe's, with the heading frame.
SETTINGS = {
    "heading_frame": True,
    "acceleration": "measured",
    "error_integral": 2.0,
    "control_dt": 0.04,
    "error_clip": 0.3,
    "thrust_command": True,
}


def _episodes(steps: int, n: int, seed: int) -> list[np.ndarray]:
    """Env observations (n, 22) with proper rotations, different each step."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(steps):
        obs = rng.normal(size=(n, 22)).astype(np.float32)
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        obs[:, 6:15] = (q * np.sign(np.linalg.det(q))).ravel()
        out.append(obs)
    return out


def test_the_history_is_the_earlier_steps_newest_first_restarted_per_episode():
    k, n = 3, 4
    plain = Interface("generic", **SETTINGS)
    face = Interface("generic", **SETTINGS, history=k)
    width = len(HISTORY_COLUMNS)
    assert face.extra_dims() == plain.extra_dims() + width * k
    starts = [None, [0, 0, 1, 0], [0, 0, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]]
    seen: list[list[np.ndarray]] = [[] for _ in range(n)]
    mem_plain = mem = None
    for obs, start in zip(_episodes(len(starts), n, 0), starts, strict=True):
        fresh = None if start is None else np.array(start, bool)
        ref, mem_plain = plain.observe(obs, mem_plain, fresh)
        got, mem = face.observe(obs, mem, fresh)
        # The columns before the history are the plain interface's.
        np.testing.assert_array_equal(got[:, : ref.shape[1]], ref)
        for i in range(n):
            if fresh is None or fresh[i]:
                seen[i] = []
            now = ref[i, HISTORY_COLUMNS]
            # Newest first; an episode's first observation stands in for steps before it.
            past = (seen[i][::-1] + [seen[i][0] if seen[i] else now] * k)[:k]
            want = np.concatenate(past)
            np.testing.assert_array_equal(got[i, ref.shape[1] :], want, err_msg=f"row {i}")
            seen[i].append(now)


def test_a_single_row_and_the_batch_agree_with_a_history():
    face = Interface("generic", **SETTINGS, history=2)
    obs = _episodes(3, 2, 1)
    batch, mem = face.observe(obs[0])
    row, mem_row = face.observe(obs[0][1])
    np.testing.assert_array_equal(row, batch[1])
    batch, mem = face.observe(obs[1], mem)
    row, _ = face.observe(obs[1][1], mem_row)
    np.testing.assert_array_equal(row, batch[1])


@pytest.mark.parametrize(
    ("history", "error", "match"),
    [
        (-1, ValueError, rf"^history: expected 0 to {MAX_HISTORY} steps, got -1"),
        (MAX_HISTORY + 1, ValueError, "^history: expected 0 to"),
        (1.5, TypeError, "^history: expected a whole number of steps"),
        (True, TypeError, "^history: expected a whole number of steps"),
        ("3", TypeError, "^history: expected a whole number"),
    ],
)
def test_bad_history_is_refused_by_name(history, error, match):
    with pytest.raises(error, match=match):
        Interface("generic", history=history)


def _run(out, **overrides):
    from train.fast import train_fast

    fast = {"num_envs": 16, "ppo": {"n_steps": 16, "batch_size": 256, "n_epochs": 1}}
    fast.update(overrides.pop("fast", {}))
    args = small_run_args(
        out, "hover_ctbr", timesteps=512, fast=fast, overrides={"history": 2, **overrides}
    )
    return train_fast(args)


def test_a_history_policy_trains_on_the_python_rollout_and_flies(tmp_path):
    from train.export_c import c_source
    from train.policy import load_policy

    with pytest.raises(ValueError, match=r"^ppo\.rollout: 'native' needs .* without residual or h"):
        _run(tmp_path / "native", fast={"ppo": {"rollout": "native"}})
    policy = load_policy(_run(tmp_path / "run"))
    assert policy.interface.history == 2
    layers = [m for m in policy.model.mlp_extractor.policy_net if hasattr(m, "weight")]
    assert layers[0].weight.shape[1] == 22 + 6 + 2 * len(HISTORY_COLUMNS)
    # Policy.predict carries the history in its state: a different past, another action.
    obs = _episodes(2, 1, 2)
    _, state = policy.predict(obs[0])
    a1, _ = policy.predict(obs[1], state)
    b1, _ = policy.predict(obs[1], None)
    assert a1.shape == (1, 4) and not np.array_equal(a1, b1)
    # The on-board pipeline would need the history in C: only policy_eval is written.
    _, h_text, _ = c_source(policy)
    assert "policy_eval" in h_text and "policy_step" not in h_text
