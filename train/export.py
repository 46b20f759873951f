"""Export a trained policy to code a flight controller runs: ONNX and dependency-free C99.

``python -m train export RUN --format onnx|c|all [--out DIR]`` writes, for a policy
directory ``RUN`` (:func:`train.policy.load_policy`):

* ``policy.onnx``: observation normalisation and the MLP, input ``obs`` float32 (n, D) (the
  network input: the env observation after the :class:`train.interface.Interface`), output
  ``action`` float32 (n, 4), the deterministic action clipped to the action space;
* ``policy.c`` and ``policy.h``: the same function in C99, float32, weights as ``const``
  arrays, no allocation, ``policy_eval(const float *obs, float *action)``; and, for a
  policy that flies alone (no ``residual``), the whole on-board pipeline
  ``policy_step(policy_state *state, const float *env_obs, float *command)``: the
  interface (nominal-thrust action map, heading frame, disturbance observer, error
  integral, heading hold) around ``policy_eval``, from the env's observation layout to signed motor
  speeds in rad/s (docs/deployment.md);
* ``export.json``: dimensions, control rate, action mode, the checks' differences, the
  sizes.

The network and its reference are in :mod:`train.export_net`, the C code in
:mod:`train.export_c`.

Each export is checked against torch on observations from the policy's own episodes
(:func:`episode_inputs`) before the command returns: ONNX through onnxruntime, C compiled
with the system compiler and called through ctypes.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from train.export_c import (
    ARM_CC,
    C_FLAGS,
    FLASH_BYTES,
    RAM_BYTES,
    CPolicy,
    arm_compiler,
    c_sizes,
    c_source,
    compile_c,
    compiler,
    to_c,
)
from train.export_net import (
    LEAKY_SLOPE,
    Episodes,
    Layer,
    Normalization,
    action_bounds,
    episode_inputs,
    network_layers,
    normalization,
    reference_actions,
)
from train.policy import plain

__all__ = [
    "ARM_CC",
    "C_FLAGS",
    "FLASH_BYTES",
    "FORMATS",
    "RAM_BYTES",
    "CPolicy",
    "Episodes",
    "Layer",
    "Normalization",
    "action_bounds",
    "arm_compiler",
    "c_sizes",
    "c_source",
    "compile_c",
    "compiler",
    "episode_inputs",
    "export",
    "network_layers",
    "normalization",
    "onnx_actions",
    "reference_actions",
    "summary",
    "to_c",
    "to_onnx",
]

FORMATS = ("onnx", "c", "all")


# ---------------------------------------------------------------------------------- ONNX


def to_onnx(policy: Any, path: Path) -> Path:
    """Write ``policy.onnx``: input ``obs`` float32 (n, D), output ``action`` (n, 4)."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    layers = network_layers(policy)
    dim = layers[0].weight.shape[1]
    norm = normalization(policy, dim)
    low, high = action_bounds(policy)
    inits = [
        numpy_helper.from_array(norm.mean, "obs_mean"),
        numpy_helper.from_array(norm.inv_std, "obs_inv_std"),
        numpy_helper.from_array(np.float32(-norm.clip), "clip_low"),
        numpy_helper.from_array(np.float32(norm.clip), "clip_high"),
        numpy_helper.from_array(low, "action_low"),
        numpy_helper.from_array(high, "action_high"),
    ]
    nodes = [
        helper.make_node("Sub", ["obs", "obs_mean"], ["centred"]),
        helper.make_node("Mul", ["centred", "obs_inv_std"], ["scaled"]),
        helper.make_node("Clip", ["scaled", "clip_low", "clip_high"], ["x0"]),
    ]
    x = "x0"
    for i, layer in enumerate(layers):
        inits += [
            numpy_helper.from_array(layer.weight, f"w{i}"),
            numpy_helper.from_array(layer.bias, f"b{i}"),
        ]
        nodes.append(helper.make_node("Gemm", [x, f"w{i}", f"b{i}"], [f"z{i}"], transB=1))
        x = f"z{i}"
        if layer.activation != "none":
            op = {"tanh": "Tanh", "relu": "Relu", "elu": "Elu", "leaky_relu": "LeakyRelu"}
            attrs = {"alpha": LEAKY_SLOPE} if layer.activation == "leaky_relu" else {}
            nodes.append(helper.make_node(op[layer.activation], [x], [f"h{i}"], **attrs))
            x = f"h{i}"
    nodes += [
        helper.make_node("Max", [x, "action_low"], ["above"]),
        helper.make_node("Min", ["above", "action_high"], ["action"]),
    ]
    graph = helper.make_graph(
        nodes,
        "quad_gym_policy",
        [helper.make_tensor_value_info("obs", TensorProto.FLOAT, ["n", dim])],
        [helper.make_tensor_value_info("action", TensorProto.FLOAT, ["n", 4])],
        inits,
    )
    model = helper.make_model(
        graph, opset_imports=[helper.make_opsetid("", 17)], producer_name="quad_gym"
    )
    model.ir_version = 8
    onnx.checker.check_model(model)
    path.write_bytes(model.SerializeToString())
    return path


def onnx_actions(path: Path, inputs: np.ndarray) -> np.ndarray:
    """Run ``policy.onnx`` with onnxruntime on network inputs (n, D)."""
    import onnxruntime

    session = onnxruntime.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    return session.run(["action"], {"obs": np.ascontiguousarray(inputs, np.float32)})[0]


# ---------------------------------------------------------------------------------- main


def export(run: Path, out: Path | None = None, fmt: str = "all", count: int = 10_000) -> dict:
    """Export the policy in ``run`` and check it against torch (see the module docs).

    Args:
        run: A policy directory.
        out: Where to write (default ``run/export``).
        fmt: ``"onnx"``, ``"c"`` or ``"all"``.
        count: Episode observations to check the exports on.

    Returns:
        The contents of ``export.json``.
    """
    from train.policy import load_policy

    if fmt not in FORMATS:
        raise ValueError(f"format: expected one of {FORMATS}, got {fmt!r}")
    policy = load_policy(run)
    out = Path(run) / "export" if out is None else Path(out)
    out.mkdir(parents=True, exist_ok=True)
    episodes = episode_inputs(policy, count)
    inputs = episodes.inputs.reshape(-1, episodes.inputs.shape[-1])[:count]
    torch_actions = reference_actions(policy, inputs)
    report: dict[str, Any] = {
        "run": str(run),
        "control_hz": float(policy.env_kwargs.get("control_hz", 100.0)),
        "action_mode": policy.action_mode,
        # The setpoint modes' options (rate limits, heading loop) that firmware must match.
        "action_config": _action_options(episodes.config),
        "checked_observations": int(inputs.shape[0]),
    }
    if fmt in ("onnx", "all"):
        _need_onnx()
        path = to_onnx(policy, out / "policy.onnx")
        diff = float(np.max(np.abs(onnx_actions(path, inputs) - torch_actions)))
        report["onnx"] = {"file": path.name, "bytes": path.stat().st_size, "max_abs_diff": diff}
    if fmt in ("c", "all"):
        c_path, h_path, info = to_c(policy, out)
        info["files"] = [c_path.name, h_path.name]
        info["stack_bytes"] = 4 * info.pop("stack_floats")
        if compiler() is None:
            report["c"] = {**info, "unchecked": "no C compiler (cc, gcc or clang) on PATH"}
            (out / "export.json").write_text(json.dumps(report, indent=1) + "\n")
            return report
        with tempfile.TemporaryDirectory() as tmp:
            built = CPolicy(c_path, Path(tmp))
            diff = float(np.max(np.abs(built.eval(inputs) - torch_actions)))
            info["max_abs_diff"] = diff
            if built.has_step:
                cmd = built.fly(episodes)
                info["pipeline_max_abs_diff_rad_s"] = float(np.max(np.abs(cmd - episodes.commands)))
                # Commands are motor speeds only with the nominal map, else the env's actions.
                info["pipeline_unit"] = "rad/s" if policy.interface.nominal_actions else "action"
            sizes = c_sizes(c_path, Path(tmp))
            if arm_compiler() is not None:
                info["sizes_cortex_m4"] = c_sizes(c_path, Path(tmp), "cortex-m4")
        info["sizes"] = sizes
        report["c"] = info
    (out / "export.json").write_text(json.dumps(report, indent=1) + "\n")
    return report


def _need_onnx() -> None:
    """Raises ImportError with the fix when onnx or onnxruntime is missing."""
    import importlib.util

    missing = [m for m in ("onnx", "onnxruntime") if importlib.util.find_spec(m) is None]
    if missing:
        raise ImportError(
            f"format: onnx needs {' and '.join(missing)}: pip install 'quad_gym[export]' "
            "(or the pins of requirements.lock), or export with --format c"
        )


def summary(report: dict[str, Any]) -> str:
    """The lines ``python -m train export`` prints."""
    n = report["checked_observations"]
    lines = [f"checked on {n:,} observations from the policy's own episodes"]
    if "onnx" in report:
        o = report["onnx"]
        lines.append(
            f"policy.onnx: {o['bytes']:,} bytes; "
            f"max |onnxruntime - torch| = {o['max_abs_diff']:.2e}"
        )
    if "c" in report and "unchecked" in report["c"]:
        lines.append(f"policy.c, policy.h: written, not checked ({report['c']['unchecked']})")
    elif "c" in report:
        c = report["c"]
        s = c["sizes"]
        ram = s["static_ram"] + c["stack_bytes"]
        lines.append(
            f"policy.c: max |C - torch| = {c['max_abs_diff']:.2e}"
            + (
                f", policy_step vs Policy.predict: {c['pipeline_max_abs_diff_rad_s']:.2e} "
                f"{c.get('pipeline_unit', 'rad/s')}"
                if "pipeline_max_abs_diff_rad_s" in c
                else " (policy_eval only: a residual policy's base controller or an observation "
                "history is not exported)"
            )
        )
        lines.append(
            f"  flash {s['flash']:,} bytes ({100 * s['flash'] / FLASH_BYTES:.1f}% of the "
            f"STM32F405's 1 MB; {4 * c['weights']:,} of it weights), RAM {ram:,} bytes "
            f"({100 * ram / RAM_BYTES:.2f}% of 192 KB: {c['stack_bytes']} stack, "
            f"{s['static_ram']} static), compiled -Os for this host"
        )
        if "sizes_cortex_m4" in c:
            m = c["sizes_cortex_m4"]
            frames = ", ".join(f"{k} {v}" for k, v in sorted(m["stack"].items()))
            lines.append(
                f"  Cortex-M4 ({ARM_CC} -Os, hard float): flash {m['flash']:,} bytes "
                f"({100 * m['flash'] / FLASH_BYTES:.1f}% of 1 MB), static RAM "
                f"{m['static_ram']:,} bytes, stack frames (bytes): {frames}"
            )
    return "\n".join(lines)


def _action_options(config: dict[str, Any]) -> dict[str, Any]:
    """The action mode and every option of it (``quad_gym._native.ACTION_KEYS``) from an
    env's resolved ``config``."""
    from quad_gym import _native

    return plain({key: config[key] for key in _native.ACTION_KEYS})
