"""The fast trainer's rollouts: the env seen through the policy interface and the
normalisation, one step at a time in numpy (:class:`Stepper`, any interface), or a whole
rollout in Rust (:class:`NativeRollout`, ``quad_gym._native.Collector``: the same steps
with the native learner's policy, without the interpreter between them).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from train.interface import Interface
from train.policy import find_normalize


class Stepper:
    """The env seen through the interface and the normalisation, as arrays.

    ``step`` returns what SB3's ``collect_rollouts`` would store: normalised observations,
    normalised rewards with truncated episodes bootstrapped later from ``final``.
    """

    def __init__(self, venv: Any, config: dict[str, Any], gamma: float) -> None:
        self.venv = venv
        self.qvec = venv.unwrapped
        self.core = self.qvec.core
        self.interface = Interface.from_config(config)
        self.norm = find_normalize(venv)
        self.gamma = gamma
        space = self.qvec.action_space
        self.nominal = self.interface.nominal_actions
        self.low = -1.0 if self.nominal else space.low
        self.high = 1.0 if self.nominal else space.high
        self.memory = None
        n = self.core.num_envs
        self.episode_return = np.zeros(n)
        self.episode_length = np.zeros(n, dtype=np.int64)
        self.finished: list[tuple[float, int, bool]] = []

    def _normalize_obs(self, obs: np.ndarray) -> np.ndarray:
        norm = self.norm
        if norm is None or not norm.norm_obs:
            return obs.astype(np.float32)
        # VecNormalize.normalize_obs's arithmetic, without its defensive deep copy.
        rms = norm.obs_rms
        scaled = (obs - rms.mean) / np.sqrt(rms.var + norm.epsilon)
        return np.clip(scaled, -norm.clip_obs, norm.clip_obs).astype(np.float32)

    def reset(self) -> np.ndarray:
        raw = self.qvec.reset()
        obs, self.memory = self.interface.observe(raw)
        if self.norm is not None:
            self.norm.returns = np.zeros(self.core.num_envs)
            if self.norm.norm_obs:
                self.norm.obs_rms.update(obs)
        return self._normalize_obs(obs)

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, ...]:
        """Policy actions (n, 4) -> (obs, rewards, dones, truncated_ids, final_obs), all
        normalised: ``final_obs`` (k, d) are the last observations of the ``k``
        truncated (not terminated) episodes ``truncated_ids``."""
        clipped = np.clip(actions, self.low, self.high)
        if self.nominal or self.interface.residual:
            env_actions = self.interface.act(clipped, self.memory)
        else:
            env_actions = clipped.astype(np.float32)
        raw, rewards, terminated, truncated = self.core.step(
            np.ascontiguousarray(env_actions, dtype=np.float32)
        )
        dones = terminated | truncated
        done = np.flatnonzero(dones)
        last = raw
        if done.size:
            last = raw.copy()
            last[done] = self.core.final_obs()[done]
        rewards = self.interface.shape_rewards(rewards, last).astype(np.float32)
        n = raw.shape[0]
        if done.size:
            # One pass over the last observations and, appended, the new episodes' first
            # ones: the interface's cost is mostly per call.
            rows = np.concatenate([last, raw[done]])
            starts = np.arange(rows.shape[0]) >= n
            memory = None if self.memory is None else self.memory.with_rows(done)
            both, memory = self.interface.observe(rows, memory, starts)
            out, fresh = both[:n], both[n:]
        else:
            out, memory = self.interface.observe(last, self.memory)
        cut = np.flatnonzero(truncated & ~terminated)
        final = out[cut].copy()
        if done.size:
            out[done] = fresh
            if memory is not None:
                memory, start = memory.head(n), memory.tail(n)
                memory.set_rows(done, start)
        self.memory = memory
        self._record(rewards, dones, done)
        norm = self.norm
        if norm is not None:
            if norm.norm_obs:
                norm.obs_rms.update(out)
            if norm.norm_reward:
                norm.returns = norm.returns * norm.gamma + rewards
                norm.ret_rms.update(norm.returns)
            scaled = norm.normalize_reward(rewards).astype(np.float32)
            norm.returns[dones] = 0.0
            rewards = scaled
        return self._normalize_obs(out), rewards, dones, cut, self._normalize_obs(final)

    def _record(self, rewards: np.ndarray, dones: np.ndarray, done: np.ndarray) -> None:
        self.episode_return += rewards
        self.episode_length += 1
        if done.size:
            success = self.core.info()["success"]
            for i in done.tolist():
                self.finished.append(
                    (float(self.episode_return[i]), int(self.episode_length[i]), bool(success[i]))
                )
            self.episode_return[dones] = 0.0
            self.episode_length[dones] = 0


def gae(
    rewards: Any, values: Any, starts: Any, last_starts: Any, last_values: Any, gamma, lam
) -> Any:
    """Generalised advantage estimates (n_steps, n_envs), as SB3's rollout buffer: a step's
    successor is cut off where the next step starts an episode."""
    import torch

    advantages = torch.zeros_like(rewards)
    gae = torch.zeros_like(last_values)
    for t in reversed(range(rewards.shape[0])):
        if t == rewards.shape[0] - 1:
            live, next_values = 1.0 - last_starts, last_values
        else:
            live, next_values = 1.0 - starts[t + 1], values[t + 1]
        delta = rewards[t] + gamma * next_values * live - values[t]
        gae = delta + gamma * lam * live * gae
        advantages[t] = gae
    return advantages


class NativeRollout:
    """Rollouts of ``n_steps`` steps collected by ``quad_gym._native.Collector``.

    Each :meth:`collect` runs the native learner's (``learner``, a
    :class:`train.native.NativeLearner`) stochastic policy, the interface, the
    env and the normalisation in Rust with the GIL released, fills the buffers (step-major,
    float32 arrays of :attr:`buffers`) and computes the advantages; then the statistics are
    copied to the run's ``VecNormalize``, so that checks and saves see them as SB3 would.
    The action noise comes from the collector's own generator seeded by ``seed``.
    """

    #: Buffer names, in the order of ``Collector.collect``'s arguments.
    NAMES = ("obs", "actions", "logp", "values", "rewards", "starts", "advantages", "returns")

    def __init__(
        self,
        venv: Any,
        config: dict[str, Any],
        learner: Any,
        n_steps: int,
        gamma: float,
        lam: float,
        seed: int,
    ) -> None:
        from quad_gym._native import Collector

        self.learner = learner
        self.qvec = venv.unwrapped
        self.core = self.qvec.core
        self.interface = Interface.from_config(config)
        self.norm = find_normalize(venv)
        n, env_dim = self.core.num_envs, int(self.qvec.observation_space.shape[0])
        space = self.qvec.action_space
        settings = self.interface.settings(space.low, space.high)
        self.collector = Collector(n, env_dim, settings, _norm(self.norm), gamma, lam, seed)
        if self.norm is not None:
            self.collector.set_stats(_stats(self.norm))
        d = self.collector.dim
        shapes = {"obs": (n_steps, n, d), "actions": (n_steps, n, 4)}
        self.buffers = {
            k: np.zeros(shapes.get(k, (n_steps, n)), dtype=np.float32) for k in self.NAMES
        }
        self.n_steps = n_steps
        self.finished: list[tuple[float, int, bool]] = []

    @staticmethod
    def supports(interface: Interface) -> bool:
        """Whether the collector computes this interface (not the residual one, nor a
        history)."""
        return interface.residual is None and not interface.history

    def reset(self) -> None:
        """Reset every env and start its episode."""
        self.collector.start(np.ascontiguousarray(self.qvec.reset(), dtype=np.float32))
        self._sync()

    def collect(self) -> tuple[Any, ...]:
        """One rollout into :attr:`buffers`: ``(obs, actions, logp, advantages, returns)``
        as CPU tensors that share the buffers' memory."""
        import torch

        b = self.buffers
        self.collector.collect(
            self.core,
            self.learner.learner,
            self.learner.params,
            self.n_steps,
            *(b[k] for k in self.NAMES),
        )
        returns, lengths, success = self.collector.finished()
        self.finished.extend(zip(returns.tolist(), lengths.tolist(), success.tolist(), strict=True))
        self._sync()
        keys = ("obs", "actions", "logp", "advantages", "returns")
        return tuple(torch.from_numpy(b[k]) for k in keys)

    def _sync(self) -> None:
        norm = self.norm
        if norm is None:
            return
        stats = self.collector.stats()
        if norm.norm_obs:
            norm.obs_rms.mean, norm.obs_rms.var = stats["obs_mean"], stats["obs_var"]
            norm.obs_rms.count = stats["obs_count"]
        if norm.norm_reward:
            norm.ret_rms.mean = np.array(stats["ret_mean"][0])
            norm.ret_rms.var = np.array(stats["ret_var"][0])
            norm.ret_rms.count = stats["ret_count"]
        norm.returns = stats["returns"]


def _norm(norm: Any) -> dict[str, Any] | None:
    if norm is None:
        return None
    return {
        "norm_obs": bool(norm.norm_obs),
        "norm_reward": bool(norm.norm_reward),
        "gamma": float(norm.gamma),
        "clip_obs": float(norm.clip_obs),
        "clip_reward": float(norm.clip_reward),
        "epsilon": float(norm.epsilon),
    }


def _stats(norm: Any) -> dict[str, Any]:
    """A ``VecNormalize``'s statistics in ``Collector.set_stats``'s keys."""
    stats: dict[str, Any] = {"returns": np.zeros(norm.num_envs)}
    if norm.norm_obs:
        rms = norm.obs_rms
        stats.update(obs_mean=rms.mean, obs_var=rms.var, obs_count=float(rms.count))
    if norm.norm_reward:
        rms = norm.ret_rms
        stats.update(
            ret_mean=np.ravel(rms.mean), ret_var=np.ravel(rms.var), ret_count=float(rms.count)
        )
    return stats


class PythonRollout:
    """Rollouts of ``n_steps`` steps through :class:`Stepper`, the policy acting by torch
    or by the native learner (``learner``, None: torch); any interface, any device.

    With a ``critic`` (:func:`train.privileged.make_critic`) the values are the critic's,
    of the observation and the privileged inputs (:class:`train.privileged.Privileged`),
    which :meth:`collect` returns as a sixth tensor.
    """

    def __init__(
        self,
        venv: Any,
        config: dict[str, Any],
        policy: Any,
        learner: Any,
        n_steps: int,
        gamma: float,
        lam: float,
        seed: int,
        critic: Any = None,
    ) -> None:
        import torch

        self.stepper = Stepper(venv, config, gamma)
        self.policy, self.learner = policy, learner
        self.values_of = policy.predict_values if learner is None else learner.values
        self.critic = critic
        self.privileged = None
        if critic is not None:
            from train.privileged import DIM, Privileged

            core = self.stepper.core
            self.privileged = Privileged(core, core.config["params"])
        self.noise = np.random.default_rng(np.random.SeedSequence([seed, 1]))
        self.gamma, self.lam, self.n_steps = gamma, lam, n_steps
        device = self.device = policy.device
        n = self.stepper.core.num_envs
        obs_dim = int(np.prod(venv.observation_space.shape))
        shape = (n_steps, n)
        self.buffers = {
            "obs": torch.zeros((*shape, obs_dim), device=device),
            "actions": torch.zeros((*shape, 4), device=device),
            **{k: torch.zeros(shape, device=device) for k in ("logp", "values", "rewards")},
            "starts": torch.zeros(shape, device=device),
        }
        if critic is not None:
            self.buffers["privileged"] = torch.zeros((*shape, DIM), device=device)
        self.obs = self.starts = None

    @property
    def finished(self) -> list[tuple[float, int, bool]]:
        """Episodes ended since the list was last cleared: (return, length, success)."""
        return self.stepper.finished

    def reset(self) -> None:
        """Reset every env and start its episode."""
        import torch

        self.obs = torch.as_tensor(self.stepper.reset(), device=self.device)
        self.starts = torch.ones(self.stepper.core.num_envs, device=self.device)
        if self.privileged is not None:
            self.privileged.refresh(np.arange(self.stepper.core.num_envs))

    def _privileged(self) -> Any:
        import torch

        return torch.as_tensor(self.privileged.features(), device=self.device)

    def _values(self, obs: Any, privileged: Any) -> Any:
        if self.critic is None:
            return self.values_of(obs)
        import torch

        return self.critic(torch.cat([obs, privileged], dim=1))

    def collect(self) -> tuple[Any, ...]:
        """One rollout: ``(obs, actions, logp, advantages, returns)`` tensors, and the
        privileged inputs with a critic."""
        import torch

        b, device, obs, starts = self.buffers, self.device, self.obs, self.starts
        priv = self._privileged() if self.critic is not None else None
        with torch.no_grad():
            for t in range(self.n_steps):
                if self.learner is not None:
                    actions, values, logp = self.learner.act(obs, self.noise)
                else:
                    actions, values, logp = self.policy(obs)
                if priv is not None:
                    values = self._values(obs, priv)
                    b["privileged"][t] = priv
                b["obs"][t] = obs
                b["actions"][t] = actions
                b["values"][t] = values.flatten()
                b["logp"][t] = logp
                b["starts"][t] = starts
                nxt, rewards, dones, cut, final = self.stepper.step(actions.cpu().numpy())
                rewards_t = torch.as_tensor(rewards, device=device)
                if cut.size:
                    # Time limits are not failures: bootstrap from the final observation
                    # (the critic's inputs: the ended episode's, as of its last step).
                    cut_t = torch.as_tensor(cut, device=device)
                    tail_priv = None if priv is None else priv[cut_t]
                    tail = self._values(torch.as_tensor(final, device=device), tail_priv)
                    rewards_t[cut_t] += self.gamma * tail.flatten()
                b["rewards"][t] = rewards_t
                obs = torch.as_tensor(nxt, device=device)
                starts = torch.as_tensor(dones, dtype=torch.float32, device=device)
                if priv is not None:
                    self.privileged.refresh(np.flatnonzero(dones))
                    priv = self._privileged()
            last_values = self._values(obs, priv).flatten()
            advantages = gae(
                b["rewards"], b["values"], b["starts"], starts, last_values, self.gamma, self.lam
            )
            returns = advantages + b["values"]
        self.obs, self.starts = obs, starts
        out = (b["obs"], b["actions"], b["logp"], advantages, returns)
        return out if priv is None else (*out, b["privileged"])
