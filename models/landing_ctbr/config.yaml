timesteps: 4000000
num_envs: 256
checkpoint_every: 1000000
env:
  task: takeoff_landing
  action_mode: ctbr
  params:
    preset: generic
    ground_effect: 1.0
  domain_randomization:
    mass: 0.2
    k2: 0.2
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
    ground_effect: 0.95
  wind_speed:
  - 0.0
  - 3.0
  gust_std: 0.4
  reward:
    alive: 2.0
    pos: 1.0
    vel: 0.2
    rate: 0.25
  control_hz: 25
  substeps: 20
  max_episode_steps: 300
  init_pos_range: 0.05
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 0.3
error_clip: 0.1
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
ppo:
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  learning_rate: 0.0005
  lr_final: 1.0e-05
  gamma: 0.96
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
policy:
  net_arch:
  - 64
  - 64
  activation_fn: tanh
  log_std_init: -2.0
criterion:
  task: takeoff_landing
  always: true
  every: 500000
  episodes: 128
  success_rate: 0.95
  scenarios:
    nominal: {}
    ground_effect:
      params:
        preset: generic
        ground_effect: 1.0
name: landing_ctbr
trained:
  trainer: fast
  seed: 2
  env_steps: 4014080
  wall_seconds: 103.92
