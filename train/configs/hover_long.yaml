# PPO on task hover, the recipe of the shipped models/hover: hover.yaml with 10 s training
# episodes, 256 envs and minibatches of 2048 (docs/experiments.md). Slower to start than
# hover.yaml (the demo's quick recipe) but better in wind; results vary a lot by seed.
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
  # Training episodes of 10 s; the criterion and the evaluation fly 5 s. Longer episodes let
  # the slow error-integral dynamics pay off within an episode (wind case 0.55 -> 0.79).
  max_episode_steps: 1000

# Policy interface (train.ppo.Interface).
nominal_actions: thrust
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
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5

# Policy network (SB3 MlpPolicy policy_kwargs).
policy:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -1.0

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
