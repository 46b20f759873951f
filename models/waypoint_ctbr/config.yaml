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
  - 6.0
  gust_std: 0.4
  reward:
    alive: 3.0
    pos: 1.0
    rate: 0.25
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
nominal_actions: false
acceleration: measured
heading_frame: true
error_integral: 1.0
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
  - 64
  - 64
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
    out: null
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: true
    progress_bar: false
    tensorboard: false
    verbose: 1
    overrides: {}
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 507904
  wall_seconds: 14.2
  env_steps_per_second: 35769.7
  rollout_seconds: 2.51
  update_seconds: 10.5
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -23.1468
    ep_len_mean: 41.8
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -22.3456
    ep_len_mean: 44.15
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -22.5783
    ep_len_mean: 46.08
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -29.3741
    ep_len_mean: 49.02
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -25.2201
    ep_len_mean: 53.85
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -28.9284
    ep_len_mean: 56.69
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -33.1962
    ep_len_mean: 60.79
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -24.707
    ep_len_mean: 63.93
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -33.327
    ep_len_mean: 65.4
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -25.3422
    ep_len_mean: 68.78
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -10.9969
    ep_len_mean: 66.45
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -19.1061
    ep_len_mean: 75.48
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -20.7425
    ep_len_mean: 83.6
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -2.7804
    ep_len_mean: 86.85
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -9.5397
    ep_len_mean: 107.87
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: 3.9588
    ep_len_mean: 126.0
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: 53.5485
    ep_len_mean: 157.7
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: 89.1881
    ep_len_mean: 285.27
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: 329.9102
    ep_len_mean: 353.62
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: 459.8512
    ep_len_mean: 341.29
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: 551.7953
    ep_len_mean: 355.92
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: 686.1758
    ep_len_mean: 368.98
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: 737.0099
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: 794.2474
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: 897.0416
    ep_len_mean: 375.0
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 907.6159
    ep_len_mean: 375.0
    success_rate: 0.0408
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 976.4396
    ep_len_mean: 375.0
    success_rate: 0.0227
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 977.8084
    ep_len_mean: 375.0
    success_rate: 0.087
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 1050.9581
    ep_len_mean: 375.0
    success_rate: 0.2821
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 1074.9267
    ep_len_mean: 375.0
    success_rate: 0.4
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 1099.6586
    ep_len_mean: 375.0
    success_rate: 0.561
  criterion_met_at_steps: 507904
  criterion_eval_seconds: 1.16
  train_seconds_without_eval: 13.04
  criterion_history:
  - success:
      nominal: 1.0
      wind2_mass20: 1.0
    passed: true
    train_seconds: 13.01
    timesteps: 507904
