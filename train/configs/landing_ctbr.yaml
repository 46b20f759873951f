# PPO on task takeoff_landing (climb from rest on the floor to 1 m, hold, land back softly)
# in ctbr mode, with track_ctbr.yaml's interface and rates: 25 Hz control, a 1 s horizon,
# the measured acceleration and the error integral as inputs. The airframe is generic with
# ground effect drawn per episode from nearly none to nearly twice Cheeseman-Bennett's, so
# that one policy lands with and without the cushion; the rest of the randomisation is
# hover's.
# Written out in full rather than on a base: hover's criterion section would merge in.
# Keys are described in docs/training.md.
timesteps: 4000000
num_envs: 256
checkpoint_every: 1000000

# Keyword arguments of quad_gym.sb3.QuadVecEnv (docs/env-core.md).
env:
  task: takeoff_landing
  action_mode: ctbr
  params: {preset: generic, ground_effect: 1.0}
  domain_randomization:
    {mass: 0.2, k2: 0.2, inertia: 0.1, k1: 0.1, arm_length: 0.05, ground_effect: 0.95}
  wind_speed: [0.0, 3.0]
  gust_std: 0.4
  reward: {alive: 2.0, pos: 1.0, vel: 0.2, rate: 0.25}
  # 25 Hz control with the physics step of the 100 Hz env (2 ms): 20 substeps; the task's
  # 12 s episodes (10 s of reference, 2 s on the floor after it).
  control_hz: 25
  substeps: 20
  max_episode_steps: 300
  init_pos_range: 0.05

# Policy interface (train.interface.Interface). The reference is vertical, so the heading
# frame turns its columns consistently.
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 0.3
error_clip: 0.1

# VecNormalize keyword arguments.
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0

# PPO keyword arguments (lr_final: linear decay of learning_rate to it).
ppo:
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  learning_rate: 5.0e-4
  lr_final: 1.0e-5
  # A 1 s horizon at 25 Hz, as 0.99 at 100 Hz.
  gamma: 0.96
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5

# Policy network (SB3 MlpPolicy policy_kwargs).
policy:
  net_arch: [64, 64]
  activation_fn: tanh
  log_std_init: -2.0

# The task's own success (info["success"] on each episode's last step, flown at 100 Hz by
# train.landing), without and with ground effect.
criterion:
  task: takeoff_landing
  always: true
  every: 500000
  episodes: 128
  success_rate: 0.95
  scenarios:
    nominal: {}
    ground_effect: {params: {preset: generic, ground_effect: 1.0}}
