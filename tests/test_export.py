"""Policy export (train/export.py): C99 and ONNX against torch on real episodes, the C
on-board pipeline against ``Policy.predict``, sizes against the Crazyflie's STM32F405."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")
pytest.importorskip("yaml")

from train import export as ex
from train.policy import Policy, load_policy

pytestmark = [
    pytest.mark.usefixtures("one_torch_thread"),
    pytest.mark.skipif(ex.compiler() is None, reason="no C compiler"),
]

ROOT = Path(__file__).resolve().parents[1]
#: Observations the C and ONNX functions are checked on (the issue's count).
COUNT = 10_000


@pytest.fixture(scope="module", params=["hover", "waypoint"])
def flown(request):
    """A shipped policy and 10,000 observations of its own episodes (wind, gusts and
    randomised airframes of its training env)."""
    policy = load_policy(ROOT / "models" / request.param)
    return policy, ex.episode_inputs(policy, COUNT, num_envs=50, seed=7)


def _inputs(episodes: ex.Episodes) -> np.ndarray:
    return episodes.inputs.reshape(-1, episodes.inputs.shape[-1])[:COUNT]


def test_c_compiles_cleanly_with_strict_flags(tmp_path):
    for name in ("hover", "waypoint", "hover_residual"):
        c_path, _, _ = ex.to_c(load_policy(ROOT / "models" / name), tmp_path)
        ex.compile_c(c_path, tmp_path / f"{name}.o", "-pedantic", "-c")
        text = c_path.read_text()
        assert "malloc" not in text and "#include <math.h>" in text
        # Only the C standard library: no other header than math.h and its own.
        assert set(re.findall(r"#include\s+(\S+)", text)) == {"<math.h>", '"policy.h"'}


def test_c_matches_torch_on_episode_observations(flown, tmp_path):
    policy, episodes = flown
    inputs = _inputs(episodes)
    assert inputs.shape[0] == COUNT
    c_path, _, _ = ex.to_c(policy, tmp_path)
    got = ex.CPolicy(c_path, tmp_path).eval(inputs)
    want = ex.reference_actions(policy, inputs)
    assert np.max(np.abs(got - want)) <= 1e-5
    # The episodes reach beyond the deterministic hover: the check covers saturation too.
    assert np.ptp(want) > 0.5


def test_onnx_matches_torch_on_episode_observations(flown, tmp_path):
    pytest.importorskip("onnxruntime")
    policy, episodes = flown
    inputs = _inputs(episodes)
    path = ex.to_onnx(policy, tmp_path / "policy.onnx")
    got = ex.onnx_actions(path, inputs)
    assert np.max(np.abs(got - ex.reference_actions(policy, inputs))) <= 1e-5


def test_c_pipeline_reproduces_policy_predict(flown, tmp_path):
    """policy_step (interface + network, float32, one state per vehicle) flies the
    recorded episodes with the commands Policy.predict gave, from the env observations."""
    policy, episodes = flown
    c_path, _, _ = ex.to_c(policy, tmp_path)
    built = ex.CPolicy(c_path, tmp_path)
    assert built.has_step
    # The network inputs agree to float32 rounding (m, m/s, m/s^2, m s) ...
    inputs = built.fly(episodes, observe=True)
    assert np.max(np.abs(inputs - episodes.inputs)) <= 1e-5
    # ... and so the commands, within 1e-5 of the full speed: the heading turn rounds as
    # the training interface's (docs/deployment.md: the heading-frame R21 input is rounding
    # noise with a tiny training variance, which normalisation amplifies).
    commands = built.fly(episodes)
    w_max = policy.interface.w_max
    assert np.max(np.abs(commands - episodes.commands)) <= 1e-5 * w_max
    assert np.median(np.abs(commands - episodes.commands)) <= 1e-7 * w_max


def test_c_pipeline_state_matters(flown, tmp_path):
    """A state the firmware forgets to carry (reset every step) changes the commands:
    the pipeline check above can fail."""
    policy, episodes = flown
    c_path, _, _ = ex.to_c(policy, tmp_path)
    always = ex.Episodes(
        episodes.env_obs, np.ones_like(episodes.starts), episodes.inputs, episodes.commands
    )
    commands = ex.CPolicy(c_path, tmp_path).fly(always)
    assert np.max(np.abs(commands - episodes.commands)) > 1e-2 * policy.interface.w_max


def test_residual_policy_exports_the_network_only(tmp_path):
    policy = load_policy(ROOT / "models" / "hover_residual")
    c_path, h_path, _ = ex.to_c(policy, tmp_path)
    assert "policy_step" not in h_path.read_text()
    built = ex.CPolicy(c_path, tmp_path)
    assert not built.has_step
    x = np.random.default_rng(0).normal(size=(500, 25)).astype(np.float32)
    assert np.max(np.abs(built.eval(x) - ex.reference_actions(policy, x))) <= 1e-5


@pytest.mark.parametrize("activation", ["relu", "elu", "leaky_relu", "tanh"])
def test_every_activation_and_no_normalization(activation, tmp_path):
    """A network with three hidden layers of uneven width, unnormalized inputs."""
    pytest.importorskip("onnxruntime")
    import torch
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    from train.policy import policy_kwargs

    torch.manual_seed(0)
    net = ActorCriticPolicy(
        spaces.Box(-np.inf, np.inf, (22,), np.float32),
        spaces.Box(-1.0, 1.0, (4,), np.float32),
        lambda _: 0.0,
        **policy_kwargs({"net_arch": [48, 16, 40], "activation_fn": activation}),
    )
    with torch.no_grad():
        # SB3 starts the head at gain 0.01: scaled and offset, some actions pass +-1.
        net.action_net.weight.mul_(50.0)
        net.action_net.bias[:2] = torch.tensor([1.0, -1.0])
    policy = Policy(net, None, None, config={})
    x = np.random.default_rng(1).normal(size=(2000, 22)).astype(np.float32) * 3.0
    want = ex.reference_actions(policy, x)
    c_path, _, _ = ex.to_c(policy, tmp_path)
    assert np.max(np.abs(ex.CPolicy(c_path, tmp_path).eval(x) - want)) <= 1e-5
    got = ex.onnx_actions(ex.to_onnx(policy, tmp_path / "p.onnx"), x)
    assert np.max(np.abs(got - want)) <= 1e-5
    assert np.mean(np.abs(want) == 1.0) > 0.005  # the clip to the bounds is exercised


def test_export_command_writes_checks_and_prints_sizes(tmp_path, capsys):
    pytest.importorskip("onnxruntime")
    from train.__main__ import main

    assert main(["export", str(ROOT / "models" / "hover"), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    print(out)
    assert {p.name for p in tmp_path.iterdir()} == {
        "policy.onnx",
        "policy.c",
        "policy.h",
        "export.json",
    }
    flash = int(re.search(r"flash ([\d,]+) bytes", out).group(1).replace(",", ""))
    ram = int(re.search(r"RAM ([\d,]+) bytes", out).group(1).replace(",", ""))
    # The shipped policies fit with room to spare: under a tenth of each.
    assert 0 < flash < ex.FLASH_BYTES / 10 and 0 < ram < ex.RAM_BYTES / 10
    assert "max |onnxruntime - torch|" in out and "policy_step vs Policy.predict" in out


def test_export_rejects_an_unknown_format(tmp_path):
    with pytest.raises(ValueError, match="format: expected one of"):
        ex.export(ROOT / "models" / "hover", tmp_path, "tflite")


def test_without_a_compiler_the_c_files_are_written_unchecked(tmp_path, monkeypatch):
    monkeypatch.setattr(ex, "compiler", lambda: None)
    report = ex.export(ROOT / "models" / "hover", tmp_path, "c", count=100)
    assert "unchecked" in report["c"] and (tmp_path / "policy.c").is_file()
    assert "not checked (no C compiler" in ex.summary(report)


def test_onnx_without_onnx_installed_names_the_fix(tmp_path, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda m, *a: None if m == "onnxruntime" else real(m, *a)
    )
    with pytest.raises(
        ImportError, match=r"onnx needs onnxruntime: pip install 'quad_gym\[export\]'"
    ):
        ex.export(ROOT / "models" / "hover", tmp_path, "onnx", count=100)


@pytest.mark.skipif(ex.arm_compiler() is None, reason=f"no {ex.ARM_CC} (gcc-arm-none-eabi)")
@pytest.mark.parametrize("name", ["hover", "waypoint", "hover_residual", "hover_ctbr"])
def test_c_cross_compiles_for_the_crazyflies_cortex_m4_and_fits(name, tmp_path):
    """The exported C builds warning-free for the STM32F405's Cortex-M4F (hard float), and
    the shipped policies fit it with room to spare: flash, static RAM and the deepest stack
    (policy_step calls policy_eval) each under a tenth of the chip's."""
    c_path, _, info = ex.to_c(load_policy(ROOT / "models" / name), tmp_path)
    arm = ex.c_sizes(c_path, tmp_path, "cortex-m4")
    host = ex.c_sizes(c_path, tmp_path)
    assert 0 < arm["flash"] < ex.FLASH_BYTES / 10
    # The weights are most of the flash on either target.
    assert arm["flash"] >= 4 * info["weights"] and host["flash"] >= 4 * info["weights"]
    assert arm["static_ram"] < ex.RAM_BYTES / 10
    stack = arm["stack"]
    assert stack["policy_eval"] >= 4 * info["stack_floats"] // 2
    deepest = stack["policy_eval"] + stack.get("policy_step", 0)
    assert 0 < deepest < ex.RAM_BYTES / 10


def test_c_sizes_names_its_target_and_the_missing_cross_compiler(tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="target: expected 'host' or 'cortex-m4'"):
        ex.c_sizes(tmp_path / "policy.c", tmp_path, "avr")
    from train import export_c

    monkeypatch.setattr(export_c, "arm_compiler", lambda: None)
    with pytest.raises(RuntimeError, match="apt install gcc-arm-none-eabi"):
        ex.c_sizes(tmp_path / "policy.c", tmp_path, "cortex-m4")


def _untrained_net(config: dict, dim: int):
    """A seeded, untrained SB3 policy network of ``config`` for ``dim`` inputs."""
    import torch
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    from train.policy import policy_kwargs

    torch.manual_seed(0)
    return ActorCriticPolicy(
        spaces.Box(-np.inf, np.inf, (dim,), np.float32),
        spaces.Box(-1.0, 1.0, (4,), np.float32),
        lambda _: 0.0,
        **policy_kwargs(config.get("policy", {})),
    )


def _lively_policy(config: dict, dim: int) -> Policy:
    """:func:`_untrained_net` with its action head scaled up, so that its commands vary
    and its episodes move, unnormalized, in eval mode."""
    import torch

    net = _untrained_net(config, dim)
    with torch.no_grad():
        net.action_net.weight.mul_(20.0)
    net.set_training_mode(False)
    return Policy(net, np.zeros(dim), np.ones(dim), config=config)


@pytest.fixture(scope="module")
def held():
    """An untrained hover_fast policy with heading hold (heading frame on, target 1.2 rad),
    its first layer scaled on the heading columns so that they move the commands, and
    2,000 observations of its own episodes."""
    import torch

    from train.config import load_config

    config = load_config("hover_fast", {"heading_hold": 0.5, "heading_target": 1.2})
    assert config["heading_frame"]
    dim = 22 + 8
    net = _untrained_net(config, dim)
    with torch.no_grad():
        net.mlp_extractor.policy_net[0].weight[:, -2:] *= 20.0
        net.action_net.weight.mul_(50.0)
    net.set_training_mode(False)
    policy = Policy(net, np.zeros(dim), np.full(dim, 0.25), config=config)
    assert policy.interface.extra_dims() == 8
    return policy, ex.episode_inputs(policy, 2000, num_envs=20, seed=7)


def test_a_heading_hold_policy_exports_and_its_pipeline_matches(held, tmp_path):
    """The C network and ONNX match torch on the policy's episodes; policy_observe gives
    the interface's inputs, heading columns included, and policy_step its commands."""
    policy, episodes = held
    c_path, h_path, info = ex.to_c(policy, tmp_path)
    assert info["obs_dim"] == 30 and info["env_obs_dim"] == 22
    assert "float heading_target;" in h_path.read_text()
    ex.compile_c(c_path, tmp_path / "policy.o", "-pedantic", "-c")
    built = ex.CPolicy(c_path, tmp_path)
    inputs = _inputs(episodes)
    want = ex.reference_actions(policy, inputs)
    assert np.max(np.abs(built.eval(inputs) - want)) <= 1e-5
    assert np.ptp(want) > 0.5
    observed = built.fly(episodes, observe=True)
    assert np.max(np.abs(observed - episodes.inputs)) <= 1e-5
    heading = episodes.inputs[..., -2:]
    assert np.ptp(heading[..., 0]) > 1.0 and np.ptp(heading[..., 1]) > 1.0
    commands = built.fly(episodes)
    w_max = policy.interface.w_max
    assert np.max(np.abs(commands - episodes.commands)) <= 1e-4 * w_max
    pytest.importorskip("onnxruntime")
    got = ex.onnx_actions(ex.to_onnx(policy, tmp_path / "policy.onnx"), inputs)
    assert np.max(np.abs(got - want)) <= 1e-5


def test_the_exported_heading_target_is_the_interfaces(held, tmp_path):
    """A target set on the deployed policy's interface is the one the C file holds: the
    inputs of episodes flown with it match, and differ from the config's target."""
    policy, old = held
    policy.interface.heading_target = -0.4
    try:
        episodes = ex.episode_inputs(policy, 400, num_envs=20, seed=7)
        c_path, _, _ = ex.to_c(policy, tmp_path)
    finally:
        policy.interface.heading_target = 1.2
    observed = ex.CPolicy(c_path, tmp_path).fly(episodes, observe=True)
    assert np.max(np.abs(observed - episodes.inputs)) <= 1e-5
    steps = episodes.inputs.shape[0]
    assert np.max(np.abs(observed[..., -2:] - old.inputs[:steps, :, -2:])) > 0.5


def test_a_ctbr_policys_export_names_its_heading_loop(tmp_path):
    """export.json carries the action options firmware must reproduce: for models/hover_ctbr
    the mode, its rate limits and the heading loop it was trained with."""
    import json

    report = ex.export(ROOT / "models" / "hover_ctbr", tmp_path, "c", count=200)
    written = json.loads((tmp_path / "export.json").read_text())
    assert written["action_config"] == report["action_config"]
    cfg = report["action_config"]
    assert cfg["action_mode"] == "ctbr" and cfg["heading_gain"] == 1.0
    assert cfg["heading_target"] == 0.0 and len(cfg["max_body_rate"]) == 3


def test_a_ctbr_policy_with_the_external_acceleration_exports_its_observer(tmp_path):
    """In ctbr mode the external-acceleration input predicts from the commanded collective
    thrust: the C policy_observe reproduces the interface's inputs on the policy's own
    episodes, acceleration columns included."""
    from train.config import load_config

    dim = 22 + 6
    policy = _lively_policy(load_config("hover_ctbr", {"acceleration": "external"}), dim)
    assert policy.interface.thrust_command and policy.interface.external
    episodes = ex.episode_inputs(policy, 1000, num_envs=20, seed=7)
    accel = episodes.inputs[..., 22:25]
    assert np.ptp(accel) > 0.5, "the thrust commands vary, and so does the estimate"
    c_path, _, info = ex.to_c(policy, tmp_path)
    assert info["obs_dim"] == dim
    observed = ex.CPolicy(c_path, tmp_path).fly(episodes, observe=True)
    assert np.max(np.abs(observed - episodes.inputs)) <= 1e-4


def test_a_target_clip_policys_pipeline_clips_as_the_interface(tmp_path):
    """With `target_clip` (waypoint_ctbr.yaml's 1 m) the C policy_observe shortens the
    position error as the interface does, on the policy's own episodes from starts up to
    2 m away."""
    from train.config import load_config

    policy = _lively_policy(load_config("waypoint_ctbr"), 22 + 6)
    assert policy.interface.target_clip == 1.0
    episodes = ex.episode_inputs(policy, 300, num_envs=20, seed=3)
    seen = np.linalg.norm(episodes.inputs[..., :3], axis=-1)
    assert seen.max() <= 1.0 + 1e-6 and np.mean(seen > 1.0 - 1e-6) > 0.05
    c_path, _, _ = ex.to_c(policy, tmp_path)
    observed = ex.CPolicy(c_path, tmp_path).fly(episodes, observe=True)
    assert np.max(np.abs(observed - episodes.inputs)) <= 1e-4
