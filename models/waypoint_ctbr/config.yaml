timesteps: 6000000
num_envs: 256
checkpoint_every: 1000000
env:
  task: waypoint
  waypoint_range: 1.5
  max_distance: 6.0
  domain_randomization:
    mass: 0.2
    k2: 0.2
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
  wind_speed:
  - 0.0
  - 12.0
  gust_std: 0.4
  reward:
    alive: 3.0
    pos: 1.0
    rate: 0.05
    waypoint_bonus: 100.0
  control_hz: 25
  substeps: 20
  max_episode_steps: 375
  action_mode: ctbr
  heading_gain: 1.0
  rate_integral_gain:
  - 25.0
  - 25.0
  - 6.25
  setpoint_delay:
  - 0
  - 18
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 2.0
error_clip: 0.3
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
ppo:
  n_steps: 64
  batch_size: 2048
  n_epochs: 10
  learning_rate: 0.0005
  gamma: 0.96
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
  lr_final: 1.0e-05
policy:
  net_arch:
  - 128
  - 128
  activation_fn: tanh
  log_std_init: -1.0
criterion:
  always: true
  task: square
  every: 500000
  episodes: 32
  success_rate: 0.95
  scenarios:
    nominal: {}
    wind2_mass20:
    - wind_speed: 2.0
      params_scale:
        mass: 0.8
    - wind_speed: 2.0
      params_scale:
        mass: 1.2
name: waypoint_ctbr
run:
  args:
    task: waypoint_ctbr
    timesteps: null
    seed: 0
    num_envs: null
    out: /tmp/h/runs/wpA0
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: true
    progress_bar: true
    tensorboard: true
    verbose: 1
    overrides: {}
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 507904
  wall_seconds: 31.19
  env_steps_per_second: 16282.6
  rollout_seconds: 3.92
  update_seconds: 26.16
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -6.9205
    ep_len_mean: 39.52
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -7.937
    ep_len_mean: 41.88
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -6.5002
    ep_len_mean: 45.29
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -9.811
    ep_len_mean: 49.29
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -4.9548
    ep_len_mean: 49.34
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -8.9684
    ep_len_mean: 51.73
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -6.3507
    ep_len_mean: 52.86
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -7.292
    ep_len_mean: 58.94
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -1.6645
    ep_len_mean: 63.8
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -1.7854
    ep_len_mean: 70.7
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: 8.369
    ep_len_mean: 74.87
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: 8.405
    ep_len_mean: 95.22
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: 55.815
    ep_len_mean: 107.0
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: 19.6649
    ep_len_mean: 139.22
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: 220.0622
    ep_len_mean: 272.79
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: 408.4143
    ep_len_mean: 330.59
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: 574.8256
    ep_len_mean: 357.32
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: 638.8835
    ep_len_mean: 348.75
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: 713.6777
    ep_len_mean: 348.26
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: 860.2175
    ep_len_mean: 359.67
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: 936.8634
    ep_len_mean: 365.57
    success_rate: 0.0811
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: 976.4749
    ep_len_mean: 363.15
    success_rate: 0.0256
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: 1068.5071
    ep_len_mean: 372.81
    success_rate: 0.1176
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: 1087.335
    ep_len_mean: 368.24
    success_rate: 0.2353
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: 1130.9175
    ep_len_mean: 370.62
    success_rate: 0.381
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 1120.6023
    ep_len_mean: 361.12
    success_rate: 0.4118
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 1177.6644
    ep_len_mean: 361.87
    success_rate: 0.7
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 1244.5699
    ep_len_mean: 372.07
    success_rate: 0.8261
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 1228.1435
    ep_len_mean: 366.01
    success_rate: 0.7857
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 1249.5494
    ep_len_mean: 368.0
    success_rate: 0.7907
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 1276.7845
    ep_len_mean: 371.31
    success_rate: 0.9048
  criterion_met_at_steps: 507904
  criterion_eval_seconds: 1.01
  train_seconds_without_eval: 30.18
  criterion_history:
  - success:
      nominal: 1.0
      wind2_mass20: 1.0
    passed: true
    train_seconds: 30.11
    timesteps: 507904
