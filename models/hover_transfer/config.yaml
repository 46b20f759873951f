timesteps: 1500000
num_envs: 256
checkpoint_every: 500000
env:
  task: hover
  domain_randomization:
    mass: 0.2
    k2: 0.2
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
    ground_effect: 0.5
    rotor_drag: 0.5
    motor_time_constant: 0.99
  wind_speed:
  - 0.0
  - 3.0
  gust_std: 0.4
  reward:
    alive: 2.0
    rate: 0.25
  control_hz: 50
  substeps: 10
  max_episode_steps: 500
  params:
    preset: generic
    ground_effect: 1.0
    rotor_drag:
    - 7.35e-05
    - 7.35e-05
    - 7.35e-05
    thrust_curve:
    - 0.8524
    - -0.3892
  motor_time_constant: 0.02
  action_delay:
  - 0
  - 1
  obs_noise:
    position: 0.005
    velocity: 0.02
    rotation: 0.005
    body_rates: 0.02
nominal_actions: thrust
acceleration: external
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
  learning_rate: 3.0e-05
  lr_final: 3.0e-05
  gamma: 0.98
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
  always: true
  every: 200000
  episodes: 256
  success_rate: 0.95
  radius: 0.05
  scenarios:
    nominal: {}
    wind2:
      wind_speed: 2.0
    transfer:
      wind_speed: 2.0
      motor_time_constant: 0.03
      action_delay: 2
      obs_noise:
        position: 0.005
        velocity: 0.02
        rotation: 0.005
        body_rates: 0.02
      params:
        preset: generic
        ground_effect: 1.0
        rotor_drag:
        - 7.35e-05
        - 7.35e-05
        - 7.35e-05
        thrust_curve:
        - 0.8524
        - -0.3892
  confirm:
    episodes: 1000
    seed: 30000
    above: 0.95
name: hover_transfer
run:
  args:
    task: hover_transfer
    timesteps: null
    seed: 4
    num_envs: null
    out: runs/exp/hx_s4
    torch_threads: 1
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: true
    progress_bar: false
    tensorboard: true
    verbose: 1
    overrides: {}
    init: models/hover
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 409600
  wall_seconds: 83.4
  env_steps_per_second: 4911.3
  rollout_seconds: 2.94
  update_seconds: 37.87
  history:
  - steps: 16384
    learning_rate: 2.9999999242136255e-05
  - steps: 32768
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: -12.9795
    ep_len_mean: 93.0
    success_rate: 0.0
  - steps: 49152
    learning_rate: 2.9999999242136255e-05
  - steps: 65536
    learning_rate: 2.9999999242136255e-05
  - steps: 81920
    learning_rate: 2.9999999242136255e-05
  - steps: 98304
    learning_rate: 2.9999999242136255e-05
  - steps: 114688
    learning_rate: 2.9999999242136255e-05
  - steps: 131072
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 845.6451
    ep_len_mean: 500.0
    success_rate: 0.9098
  - steps: 147456
    learning_rate: 2.9999999242136255e-05
  - steps: 163840
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 853.1536
    ep_len_mean: 500.0
    success_rate: 0.0
  - steps: 180224
    learning_rate: 2.9999999242136255e-05
  - steps: 196608
    learning_rate: 2.9999999242136255e-05
  - steps: 212992
    learning_rate: 2.9999999242136255e-05
  - steps: 229376
    learning_rate: 2.9999999242136255e-05
  - steps: 245760
    learning_rate: 2.9999999242136255e-05
  - steps: 262144
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 867.8284
    ep_len_mean: 500.0
    success_rate: 0.9686
  - steps: 278528
    learning_rate: 2.9999999242136255e-05
  - steps: 294912
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 805.1709
    ep_len_mean: 500.0
    success_rate: 1.0
  - steps: 311296
    learning_rate: 2.9999999242136255e-05
  - steps: 327680
    learning_rate: 2.9999999242136255e-05
  - steps: 344064
    learning_rate: 2.9999999242136255e-05
  - steps: 360448
    learning_rate: 2.9999999242136255e-05
  - steps: 376832
    learning_rate: 2.9999999242136255e-05
  - steps: 393216
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 879.4709
    ep_len_mean: 500.0
    success_rate: 0.9882
  - steps: 409600
    learning_rate: 2.9999999242136255e-05
    ep_rew_mean: 280.6883
    ep_len_mean: 218.33
    success_rate: 0.3333
  criterion_met_at_steps: 409600
  criterion_eval_seconds: 42.17
  train_seconds_without_eval: 41.23
  criterion_history:
  - success:
      nominal: 1.0
      wind2: 0.8828125
      transfer: 0.53515625
    passed: false
    train_seconds: 21.66
    timesteps: 212992
  - success:
      nominal: 1.0
      wind2: 0.98828125
      transfer: 0.984375
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.994
      transfer: 0.983
    train_seconds: 41.21
    timesteps: 409600
