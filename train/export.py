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
  integral) around ``policy_eval``, from the env's observation layout to signed motor
  speeds in rad/s (docs/deployment.md);
* ``export.json``: dimensions, rates, the interface constants, the sizes.

Each export is checked against torch on observations from the policy's own episodes
(:func:`episode_inputs`) before the command returns: ONNX through onnxruntime, C compiled
with the system compiler and called through ctypes.
"""

from __future__ import annotations

import ctypes
import json
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from train.interface import NEXT_WAYPOINT

FORMATS = ("onnx", "c", "all")
#: Flags every exported C file must compile cleanly with.
C_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror")
#: The Crazyflie 2.x flight controller (STM32F405RG).
FLASH_BYTES = 1024 * 1024
RAM_BYTES = 192 * 1024
#: Negative slope of SB3's ``leaky_relu`` (torch's default).
_LEAKY_SLOPE = 0.01


@dataclass
class Layer:
    """One affine layer ``y = act(W x + b)`` of the exported network.

    Attributes:
        weight: float32 (out, in).
        bias: float32 (out,).
        activation: ``"tanh"``, ``"relu"``, ``"elu"``, ``"leaky_relu"`` or ``"none"``.
    """

    weight: np.ndarray
    bias: np.ndarray
    activation: str


def network_layers(policy: Any) -> list[Layer]:
    """The actor of ``policy.model`` (SB3 ``ActorCriticPolicy``): its hidden layers and the
    action head (the deterministic action is the head's mean).

    Raises:
        ValueError: The network is not a plain MLP of Linear layers and the supported
            activations, or its actions are squashed (gSDE).
    """
    import torch

    model = policy.model
    if getattr(model, "squash_output", False) or getattr(model, "use_sde", False):
        raise ValueError("policy: export supports Gaussian MLP policies, not gSDE/squashed ones")
    names = {
        torch.nn.Tanh: "tanh",
        torch.nn.ReLU: "relu",
        torch.nn.ELU: "elu",
        torch.nn.LeakyReLU: "leaky_relu",
    }
    layers: list[Layer] = []
    for module in model.mlp_extractor.policy_net:
        if isinstance(module, torch.nn.Linear):
            layers.append(_layer(module, "none"))
        elif type(module) in names and layers and layers[-1].activation == "none":
            if isinstance(module, torch.nn.ELU) and module.alpha != 1.0:
                raise ValueError("policy: export supports ELU with alpha 1 only")
            if isinstance(module, torch.nn.LeakyReLU) and module.negative_slope != _LEAKY_SLOPE:
                raise ValueError(f"policy: export supports LeakyReLU slope {_LEAKY_SLOPE} only")
            layers[-1].activation = names[type(module)]
        else:
            raise ValueError(f"policy: cannot export the layer {module!r} of the actor network")
    layers.append(_layer(model.action_net, "none"))
    return layers


def _layer(linear: Any, activation: str) -> Layer:
    w = linear.weight.detach().cpu().numpy().astype(np.float32)
    b = linear.bias.detach().cpu().numpy().astype(np.float32)
    return Layer(w, b, activation)


@dataclass
class Normalization:
    """``clip((x - mean) * inv_std, -clip, clip)`` in float32 (identity without statistics).

    Attributes:
        mean: float32 (D,).
        inv_std: float32 (D,), ``1 / sqrt(var + epsilon)``.
        clip: The VecNormalize ``clip_obs``.
    """

    mean: np.ndarray
    inv_std: np.ndarray
    clip: float


def normalization(policy: Any, dim: int) -> Normalization:
    """The observation normalisation of ``policy`` for ``dim`` network inputs."""
    if policy.obs_mean is None:
        big = float(np.finfo(np.float32).max)
        return Normalization(np.zeros(dim, np.float32), np.ones(dim, np.float32), big)
    inv_std = 1.0 / np.sqrt(policy.obs_var + policy.epsilon)
    return Normalization(
        policy.obs_mean.astype(np.float32), inv_std.astype(np.float32), float(policy.clip_obs)
    )


def action_bounds(policy: Any) -> tuple[np.ndarray, np.ndarray]:
    """Low and high of the network's action space, float32 (4,) each."""
    space = policy.model.action_space
    return space.low.astype(np.float32), space.high.astype(np.float32)


def reference_actions(policy: Any, inputs: np.ndarray) -> np.ndarray:
    """What ``Policy.predict`` computes after the interface: normalisation, the torch
    network, deterministic, clipped to the action space; float32 (n, 4) for network
    inputs (n, D)."""
    actions, _ = policy.model.predict(policy.normalize(inputs), deterministic=True)
    return np.asarray(actions, dtype=np.float32)


# ------------------------------------------------------------------------------ episodes


@dataclass
class Episodes:
    """A recorded rollout of a policy in its own training env.

    Attributes:
        env_obs: Env observations, float32 (steps, n, env_dim).
        starts: Bool (steps, n): the observation starts an episode.
        inputs: Network inputs (the interface's output), float32 (steps, n, D).
        commands: ``Policy.predict``'s actions, float32 (steps, n, 4).
    """

    env_obs: np.ndarray
    starts: np.ndarray
    inputs: np.ndarray
    commands: np.ndarray


def episode_inputs(policy: Any, count: int = 10_000, num_envs: int = 50, seed: int = 0) -> Episodes:
    """Fly ``policy`` deterministically in its training env (randomisation, wind and gusts
    included) until ``count`` observations are recorded; episodes reset as in training."""
    from quad_gym.sb3 import QuadVecEnv

    steps = -(-count // num_envs)
    venv = QuadVecEnv(num_envs=num_envs, **policy.env_kwargs)
    venv.seed(seed)
    obs = venv.reset()
    starts = np.ones(num_envs, dtype=bool)
    state = None
    rows: dict[str, list[np.ndarray]] = {"env_obs": [], "starts": [], "inputs": [], "cmd": []}
    for _ in range(steps):
        inputs, _ = policy.interface.observe(obs, state, starts)
        actions, state = policy.predict(obs, state, starts, deterministic=True)
        rows["env_obs"].append(obs.copy())
        rows["starts"].append(starts.copy())
        rows["inputs"].append(inputs)
        rows["cmd"].append(np.asarray(actions, np.float32))
        venv.step_async(actions)
        obs, _, starts, _ = venv.step_wait()
    venv.close()
    return Episodes(
        np.stack(rows["env_obs"]),
        np.stack(rows["starts"]),
        np.stack(rows["inputs"]),
        np.stack(rows["cmd"]),
    )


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
            attrs = {"alpha": _LEAKY_SLOPE} if layer.activation == "leaky_relu" else {}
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


# ------------------------------------------------------------------------------------- C


def _floats(values: np.ndarray) -> str:
    """C initialiser of float32 values, exactly representable (9 significant digits)."""
    flat = np.asarray(values, np.float32).ravel()
    items = [f"{float(v):.9e}f" for v in flat]
    return ",\n    ".join(", ".join(items[i : i + 4]) for i in range(0, len(items), 4))


_ACTIVATION_C = {
    "tanh": "tanhf({x})",
    "relu": "({x} > 0.0f ? {x} : 0.0f)",
    "elu": "({x} > 0.0f ? {x} : expm1f({x}))",
    "leaky_relu": f"({{x}} > 0.0f ? {{x}} : {_LEAKY_SLOPE:.9e}f * {{x}})",
    "none": "{x}",
}


def c_source(policy: Any) -> tuple[str, str, dict[str, Any]]:
    """The text of ``policy.c`` and ``policy.h`` and a description of what they hold."""
    layers = network_layers(policy)
    dim = layers[0].weight.shape[1]
    width = max(layer.weight.shape[0] for layer in layers)
    norm = normalization(policy, dim)
    low, high = action_bounds(policy)
    face = policy.interface
    pipeline = face.residual is None
    h = [
        "/* Generated by `python -m train export`: a quad_gym policy (docs/deployment.md). */",
        "#ifndef QUAD_GYM_POLICY_H",
        "#define QUAD_GYM_POLICY_H",
        "",
        f"#define POLICY_OBS_DIM {dim}",
        "#define POLICY_ACTION_DIM 4",
        "",
        "/* obs: POLICY_OBS_DIM network inputs (the interface's output); action: 4 values,",
        "   the deterministic action in the network's action space. */",
        "void policy_eval(const float *obs, float *action);",
    ]
    c = [
        "/* Generated by `python -m train export`: observation normalisation and the actor",
        "   MLP of a quad_gym policy, float32, no allocation (docs/deployment.md). */",
        "#include <math.h>",
        '#include "policy.h"',
        "",
        f"#define POLICY_WIDTH {width}",
        f"static const float obs_mean[{dim}] = {{\n    {_floats(norm.mean)}}};",
        f"static const float obs_inv_std[{dim}] = {{\n    {_floats(norm.inv_std)}}};",
        f"static const float obs_clip = {norm.clip:.9e}f;",
        f"static const float action_low[4] = {{{_floats(low)}}};",
        f"static const float action_high[4] = {{{_floats(high)}}};",
    ]
    for i, layer in enumerate(layers):
        out, inp = layer.weight.shape
        c.append(f"static const float w{i}[{out} * {inp}] = {{\n    {_floats(layer.weight)}}};")
        c.append(f"static const float b{i}[{out}] = {{\n    {_floats(layer.bias)}}};")
    c += [
        "",
        "void policy_eval(const float *obs, float *action)",
        "{",
        "    float a[POLICY_WIDTH > POLICY_OBS_DIM ? POLICY_WIDTH : POLICY_OBS_DIM];",
        "    float b[POLICY_WIDTH];",
        "    int i, j;",
        "    for (i = 0; i < POLICY_OBS_DIM; ++i) {",
        "        float x = (obs[i] - obs_mean[i]) * obs_inv_std[i];",
        "        a[i] = x < -obs_clip ? -obs_clip : (x > obs_clip ? obs_clip : x);",
        "    }",
    ]
    src, dst = "a", "b"
    for i, layer in enumerate(layers):
        out, inp = layer.weight.shape
        last = i == len(layers) - 1
        target = "action" if last else dst
        c += [
            f"    for (i = 0; i < {out}; ++i) {{",
            f"        float s = b{i}[i];",
            f"        for (j = 0; j < {inp}; ++j) s += w{i}[i * {inp} + j] * {src}[j];",
            f"        {target}[i] = {_ACTIVATION_C[layer.activation].format(x='s')};",
            "    }",
        ]
        src, dst = dst, src
    c += [
        "    for (i = 0; i < 4; ++i) {",
        "        if (action[i] < action_low[i]) action[i] = action_low[i];",
        "        if (action[i] > action_high[i]) action[i] = action_high[i];",
        "    }",
        "}",
    ]
    info: dict[str, Any] = {"obs_dim": dim, "layers": [list(x.weight.shape) for x in layers]}
    if pipeline:
        c += _pipeline_c(policy, dim)
        h += _PIPELINE_H
        info["env_obs_dim"] = dim - face.extra_dims()
    h += ["", "#endif"]
    info["weights"] = int(sum(x.weight.size + x.bias.size for x in layers))
    info["stack_floats"] = int(max(width, dim) + width)
    return "\n".join(c) + "\n", "\n".join(h) + "\n", info


_PIPELINE_H = [
    "",
    "/* The interface state of one vehicle; policy_reset() before each flight. */",
    "typedef struct {",
    "    float velocity[3];     /* previous velocity, world, m/s */",
    "    float b3[3];           /* previous thrust axis, world */",
    "    float acceleration[3]; /* acceleration input, world, m/s^2 */",
    "    float integral[3];     /* integrated position error, world, m s */",
    "    int started;           /* 0 until the first policy_step of a flight */",
    "} policy_state;",
    "",
    "void policy_reset(policy_state *state);",
    "/* env_obs: POLICY_ENV_OBS_DIM floats in the env's observation layout (position error,",
    "   velocity, rotation row-major, body rates, previous command / max speed [, next",
    "   waypoint offset]); command: 4 outputs, signed motor speeds in rad/s with nominal",
    "   actions, else the env's normalized actions. Call once per control period. */",
    "void policy_step(policy_state *state, const float *env_obs, float *command);",
    "/* The first half of policy_step: env_obs to the POLICY_OBS_DIM network inputs x. */",
    "void policy_observe(policy_state *state, const float *env_obs, float *x);",
]


def _pipeline_c(policy: Any, dim: int) -> list[str]:
    """C of :class:`train.interface.Interface` (not residual) around ``policy_eval``."""
    from train.interface import _DISTURBANCE_GAIN

    f = policy.interface
    env_dim = dim - f.extra_dims()
    waypoint = env_dim >= NEXT_WAYPOINT.stop

    def num(x: float) -> str:
        return f"{float(np.float32(x)):.9e}f"

    c = [
        "",
        f"#define POLICY_ENV_OBS_DIM {env_dim}",
        f"#define W_MAX {num(f.w_max)}",
        f"#define W_HOVER {num(f.w_hover)}",
        f"#define U_HOVER {num(f.u_hover)}",
        f"#define U_MAX {num(f.u_max)}",
        f"#define K2_OVER_MASS {num(f.k2_over_mass)}",
        f"#define GRAVITY {num(f.gravity)}",
        f"#define CONTROL_DT {num(f.control_dt)}",
        f"#define ERROR_CLIP {num(f.error_clip)}",
        f"#define ERROR_LIMIT {num(f.error_integral)}",
        f"#define INTEGRAL_RADIUS {num(f.integral_radius)}",
        f"#define OBSERVER_GAIN {num(_DISTURBANCE_GAIN)}",
        "static const float spins[4] = {1.0f, -1.0f, 1.0f, -1.0f};",
        "",
        "static float clampf(float x, float lo, float hi)",
        "{",
        "    return x < lo ? lo : (x > hi ? hi : x);",
        "}",
        "",
        "/* x -> Rz(psi)^T x for the 3-vector at x. */",
        "static void turn(float *x, float c, float s)",
        "{",
        "    float x0 = c * x[0] + s * x[1], x1 = c * x[1] - s * x[0];",
        "    x[0] = x0;",
        "    x[1] = x1;",
        "}",
        "",
        "void policy_reset(policy_state *state)",
        "{",
        "    int i;",
        "    for (i = 0; i < 3; ++i) {",
        "        state->velocity[i] = state->b3[i] = 0.0f;",
        "        state->acceleration[i] = state->integral[i] = 0.0f;",
        "    }",
        "    state->started = 0;",
        "}",
        "",
        "void policy_observe(policy_state *state, const float *env_obs, float *x)",
        "{",
        "    float thrust_acc = 0.0f, c, s, r[9];",
        "    int i, fresh = !state->started;",
        "    (void)fresh;",
        "    (void)thrust_acc;",
        "    (void)spins;",
        "    (void)clampf;",
        "    for (i = 0; i < POLICY_ENV_OBS_DIM; ++i) x[i] = env_obs[i];",
    ]
    if f.nominal_actions:
        c += [
            "    for (i = 0; i < 4; ++i) {",
            "        float w = spins[i] * env_obs[18 + i] * W_MAX, a;",
            "        thrust_acc += w * fabsf(w);",
        ]
        if f.thrust_actions:
            c.append("        a = (w * fabsf(w) - U_HOVER) / (U_MAX - U_HOVER);")
        else:
            c.append(
                "        a = w >= W_HOVER ? (w - W_HOVER) / (W_MAX - W_HOVER) : w / W_HOVER - 1.0f;"
            )
        c += ["        x[18 + i] = clampf(a, -1.0f, 1.0f);", "    }"]
        c.append("    thrust_acc *= K2_OVER_MASS;")
    if f.stateful:
        c += [
            "    {",
            "        const float *v = env_obs + 3, *e = env_obs;",
            "        float b3[3], accel[3], near = 1.0f;",
            "        b3[0] = env_obs[8];",
            "        b3[1] = env_obs[11];",
            "        b3[2] = env_obs[14];",
            "        if (fresh) {",
            "            for (i = 0; i < 3; ++i) {",
            "                state->velocity[i] = v[i];",
            "                state->b3[i] = b3[i];",
            "                state->acceleration[i] = state->integral[i] = 0.0f;",
            "            }",
            "        }",
            "        for (i = 0; i < 3; ++i) accel[i] = (v[i] - state->velocity[i]) / CONTROL_DT;",
        ]
        if f.external:
            c += [
                "        for (i = 0; i < 3; ++i) {",
                "            float predicted = thrust_acc * 0.5f * (b3[i] + state->b3[i]);",
                "            float estimate = accel[i] - predicted + (i == 2 ? GRAVITY : 0.0f);",
                "            if (fresh) estimate = 0.0f;",
                "            state->acceleration[i] += OBSERVER_GAIN *",
                "                (estimate - state->acceleration[i]);",
                "            if (fresh) state->acceleration[i] = 0.0f;",
                "        }",
            ]
        else:
            c.append("        for (i = 0; i < 3; ++i) state->acceleration[i] = accel[i];")
        c += [
            "        if (INTEGRAL_RADIUS > 0.0f &&",
            "            sqrtf(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) >= INTEGRAL_RADIUS)",
            "            near = 0.0f;",
            "        for (i = 0; i < 3; ++i) {",
            "            float step = clampf(e[i], -ERROR_CLIP, ERROR_CLIP) * CONTROL_DT * near;",
            "            state->integral[i] = clampf(state->integral[i] + step, -ERROR_LIMIT,",
            "                                        ERROR_LIMIT);",
            "            state->velocity[i] = v[i];",
            "            state->b3[i] = b3[i];",
            "        }",
            "    }",
        ]
    k = env_dim
    extras = []
    if f.acceleration:
        c.append(f"    for (i = 0; i < 3; ++i) x[{k} + i] = state->acceleration[i];")
        extras.append(k)
        k += 3
    if f.error_integral > 0.0:
        c.append(f"    for (i = 0; i < 3; ++i) x[{k} + i] = state->integral[i];")
        extras.append(k)
        k += 3
    c.append("    state->started = 1;")
    if f.heading_frame:
        vectors = [0, 3] + ([NEXT_WAYPOINT.start] if waypoint else []) + extras
        c += [
            "    {",
            "        float psi = atan2f(x[9], x[6]);",
            "        c = cosf(psi);",
            "        s = sinf(psi);",
            "    }",
        ]
        c += [f"    turn(x + {v}, c, s);" for v in vectors]
        c += [
            "    for (i = 0; i < 9; ++i) r[i] = x[6 + i];",
            "    for (i = 0; i < 3; ++i) {",
            "        x[6 + i] = c * r[i] + s * r[3 + i];",
            "        x[9 + i] = c * r[3 + i] - s * r[i];",
            "    }",
        ]
    else:
        c += [
            "    c = s = 0.0f;",
            "    (void)c;",
            "    (void)s;",
            "    (void)r;",
            "    (void)turn;",
        ]
    c += [
        "}",
        "",
        "void policy_step(policy_state *state, const float *env_obs, float *command)",
        "{",
        "    float x[POLICY_OBS_DIM], action[4];",
        "    int i;",
        "    policy_observe(state, env_obs, x);",
        "    policy_eval(x, action);",
    ]
    if not f.nominal_actions:
        c.append("    for (i = 0; i < 4; ++i) command[i] = action[i];")
    elif f.thrust_actions:
        c += [
            "    for (i = 0; i < 4; ++i) {",
            "        float a = clampf(action[i], -1.0f, 1.0f);",
            "        float u = clampf(U_HOVER + a * (U_MAX - U_HOVER), 0.0f, U_MAX);",
            "        command[i] = spins[i] * sqrtf(u);",
            "    }",
        ]
    else:
        c += [
            "    for (i = 0; i < 4; ++i) {",
            "        float a = clampf(action[i], -1.0f, 1.0f);",
            "        float w = a >= 0.0f ? W_HOVER + a * (W_MAX - W_HOVER) : W_HOVER * (1.0f + a);",
            "        command[i] = spins[i] * w;",
            "    }",
        ]
    c.append("}")
    return c


def to_c(policy: Any, out: Path) -> tuple[Path, Path, dict[str, Any]]:
    """Write ``policy.c`` and ``policy.h`` into ``out``; return their paths and info."""
    source, header, info = c_source(policy)
    c_path, h_path = out / "policy.c", out / "policy.h"
    c_path.write_text(source)
    h_path.write_text(header)
    return c_path, h_path, info


def compiler() -> str | None:
    """The system C compiler (``$CC`` is not consulted), or None."""
    return shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")


def compile_c(c_path: Path, out: Path, *flags: str) -> Path:
    """Compile ``c_path`` with :data:`C_FLAGS` plus ``flags`` into ``out``.

    Raises:
        RuntimeError: No compiler, or it reported an error or warning (the message).
    """
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler (cc, gcc or clang) on PATH")
    cmd = [cc, *C_FLAGS, *flags, str(c_path), "-o", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        head = "\n".join(done.stderr.splitlines()[:20])
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{head}")
    return out


class CPolicy:
    """``policy.c`` compiled into a shared library and called through ctypes."""

    def __init__(self, c_path: Path, workdir: Path) -> None:
        """Compile ``c_path`` (-O2, position independent) in ``workdir``."""
        lib = compile_c(c_path, workdir / "libpolicy.so", "-O2", "-shared", "-fPIC", "-lm")
        self.lib = ctypes.CDLL(str(lib))
        floats = ctypes.POINTER(ctypes.c_float)
        self.lib.policy_eval.argtypes = [floats, floats]
        self.has_step = hasattr(self.lib, "policy_step")
        if self.has_step:
            self.lib.policy_step.argtypes = [ctypes.c_void_p, floats, floats]
            self.lib.policy_reset.argtypes = [ctypes.c_void_p]
            self.lib.policy_observe.argtypes = [ctypes.c_void_p, floats, floats]

    @staticmethod
    def _ptr(a: np.ndarray) -> Any:
        return a.ctypes.data_as(ctypes.POINTER(ctypes.c_float))

    def eval(self, inputs: np.ndarray) -> np.ndarray:
        """``policy_eval`` row by row: network inputs (n, D) to actions (n, 4)."""
        inputs = np.ascontiguousarray(inputs, np.float32)
        out = np.empty((inputs.shape[0], 4), np.float32)
        for i in range(inputs.shape[0]):
            self.lib.policy_eval(self._ptr(inputs[i]), self._ptr(out[i]))
        return out

    def fly(self, episodes: Episodes, observe: bool = False) -> np.ndarray:
        """``policy_step`` over recorded env observations, one state per instance,
        reset where an episode starts: commands float32 (steps, n, 4); with ``observe``,
        ``policy_observe``'s network inputs (steps, n, D) instead."""
        steps, n, _ = episodes.env_obs.shape
        states = [ctypes.create_string_buffer(256) for _ in range(n)]
        width = episodes.inputs.shape[-1] if observe else 4
        call = self.lib.policy_observe if observe else self.lib.policy_step
        out = np.empty((steps, n, width), np.float32)
        obs = np.ascontiguousarray(episodes.env_obs, np.float32)
        for t in range(steps):
            for i in range(n):
                if episodes.starts[t, i]:
                    self.lib.policy_reset(states[i])
                call(states[i], self._ptr(obs[t, i]), self._ptr(out[t, i]))
        return out


def c_sizes(c_path: Path, workdir: Path) -> dict[str, int]:
    """Sizes of ``policy.c`` compiled for size (``-Os``) on this machine, bytes: ``flash``
    (code and constants: text + data), ``static_ram`` (data + bss) and the whole
    object's ``text``/``data``/``bss`` as ``size`` reports them."""
    obj = compile_c(c_path, workdir / "policy.o", "-Os", "-c")
    done = subprocess.run(["size", str(obj)], capture_output=True, text=True, check=True)
    text, data, bss = (int(v) for v in done.stdout.splitlines()[1].split()[:3])
    return {"text": text, "data": data, "bss": bss, "flash": text + data, "static_ram": data + bss}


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
            sizes = c_sizes(c_path, Path(tmp))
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
                f", policy_step vs Policy.predict: {c['pipeline_max_abs_diff_rad_s']:.2e} rad/s"
                if "pipeline_max_abs_diff_rad_s" in c
                else " (residual policy: policy_eval only, the base controller is not exported)"
            )
        )
        lines.append(
            f"  flash {s['flash']:,} bytes ({100 * s['flash'] / FLASH_BYTES:.1f}% of the "
            f"STM32F405's 1 MB; {4 * c['weights']:,} of it weights), RAM {ram:,} bytes "
            f"({100 * ram / RAM_BYTES:.2f}% of 192 KB: {c['stack_bytes']} stack, "
            f"{s['static_ram']} static), compiled -Os for this host"
        )
    return "\n".join(lines)
