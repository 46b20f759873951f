# PPO on task hover with a disturbance observer: hover_long.yaml (10 s training episodes, 256
# envs, minibatches of 2048) plus the observation input `acceleration: external`, the
# low-passed difference between the measured acceleration and the one the nominal model
# predicts for the commanded thrust (docs/experiments.md). With it the policy flying alone holds
# 5 cm in 2 m/s wind far more often (criterion 0.93 against 0.79 for hover_long, seed 4).
# The policy acts at 50 Hz (the evaluation's 100 Hz scenarios hold each action for two
# steps): per env step it sees twice the flight time, and reaches the criterion in half the
# env steps (seeds 5 and 6 at 8.0 M and 7.4 M steps, against 15.4 M and 15.6 M at 100 Hz).
# The shipped models/hover is this config, seed 6, stopped by --stop-on-criterion.
# Keys are described in docs/training.md.
timesteps: 8000000
num_envs: 256
checkpoint_every: 500000

# Keyword arguments of quad_gym.sb3.QuadVecEnv (docs/env-core.md).
env:
  task: hover
  domain_randomization: {mass: 0.2, k2: 0.2, inertia: 0.1, k1: 0.1, arm_length: 0.05}
  wind_speed: [0.0, 3.0]
  gust_std: 0.4
  reward: {alive: 2.0, rate: 0.25}
  # 50 Hz control with the physics step of the 100 Hz env (2 ms): 10 substeps.
  control_hz: 50
  substeps: 10
  # Training episodes of 10 s; the criterion and the evaluation fly 5 s. Longer episodes let
  # the slow error-integral dynamics pay off within an episode (wind case 0.55 -> 0.79).
  max_episode_steps: 500

# Policy interface (train.ppo.Interface).
nominal_actions: thrust
acceleration: external
heading_frame: true
error_integral: 0.3
error_clip: 0.1

# VecNormalize keyword arguments.
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0

# stable_baselines3.PPO keyword arguments (lr_final: linear decay of learning_rate to it).
ppo:
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  learning_rate: 5.0e-4
  lr_final: 1.0e-4
  # A 1 s horizon at 50 Hz, as 0.99 at 100 Hz (0.99 at 50 Hz: seed 5 not met by 8 M).
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5

# Policy network (SB3 MlpPolicy policy_kwargs).
policy:
  net_arch: [64, 64]
  activation_fn: tanh
  # Initial action std 0.14 (hover_long.yaml: 0.37). Seeds 4-7 within 16 M steps met the
  # criterion: with -1.0 none of two, with -1.5 one of four, with -2.0 three of four, at
  # 14.2-15.6 M steps (docs/experiments.md).
  log_std_init: -2.0

# The hover success criterion, checked during training with --stop-on-criterion:
# deterministic policy, success = no crash and final distance below `radius`.
criterion:
  always: true
  every: 200000
  episodes: 256
  success_rate: 0.99
  radius: 0.05
  scenarios:
    nominal: {}
    wind2: {wind_speed: 2.0}
  # A screen of 256 episodes >= 0.98 triggers the criterion at its full size, 1000 episodes
  # (another seed than the evaluation's 20000); that decides --stop-on-criterion.
  confirm: {episodes: 1000, seed: 30000, above: 0.98}
