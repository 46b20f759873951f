timesteps: 1000000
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
  - 3.0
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
  heading_target: 0.0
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
  learning_rate: 0.0001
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
name: waypoint_ctbr_heading
run:
  args:
    task: waypoint_ctbr_heading
    timesteps: null
    seed: 0
    num_envs: null
    out: null
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: true
    progress_bar: true
    tensorboard: true
    verbose: 1
    overrides: {}
    init: models/waypoint_ctbr
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 507904
  wall_seconds: 11.02
  env_steps_per_second: 46083.8
  rollout_seconds: 1.71
  update_seconds: 8.42
  history:
  - steps: 16384
    learning_rate: 9.852543735178187e-05
    ep_rew_mean: 140.366
    ep_len_mean: 50.0
    success_rate: 0.0
  - steps: 32768
    learning_rate: 9.705087722977623e-05
    ep_rew_mean: 141.8333
    ep_len_mean: 102.0
    success_rate: 0.0
  - steps: 49152
    learning_rate: 9.557631710777059e-05
    ep_rew_mean: 316.8394
    ep_len_mean: 140.0
    success_rate: 0.0
  - steps: 65536
    learning_rate: 9.410175698576495e-05
    ep_rew_mean: 642.1156
    ep_len_mean: 218.25
    success_rate: 0.0
  - steps: 81920
    learning_rate: 9.262719686375931e-05
    ep_rew_mean: 697.3291
    ep_len_mean: 294.0
    success_rate: 0.0
  - steps: 98304
    learning_rate: 9.115263674175367e-05
    ep_rew_mean: 1195.2959
    ep_len_mean: 375.0
    success_rate: 0.9234
  - steps: 114688
    learning_rate: 8.967807661974803e-05
    ep_rew_mean: 1150.4278
    ep_len_mean: 375.0
    success_rate: 1.0
  - steps: 131072
    learning_rate: 8.820351649774238e-05
    ep_rew_mean: 577.1653
    ep_len_mean: 186.75
    success_rate: 0.25
  - steps: 147456
    learning_rate: 8.672895637573674e-05
    ep_rew_mean: 867.5876
    ep_len_mean: 263.25
    success_rate: 0.5
  - steps: 163840
    learning_rate: 8.525440352968872e-05
    ep_rew_mean: 947.7433
    ep_len_mean: 293.67
    success_rate: 0.5
  - steps: 180224
    learning_rate: 8.377984340768307e-05
    ep_rew_mean: 928.6007
    ep_len_mean: 315.0
    success_rate: 0.3333
  - steps: 196608
    learning_rate: 8.230528328567743e-05
    ep_rew_mean: 1216.369
    ep_len_mean: 375.0
    success_rate: 0.9958
  - steps: 212992
    learning_rate: 8.083072316367179e-05
    ep_rew_mean: 498.6599
    ep_len_mean: 170.33
    success_rate: 0.3333
  - steps: 229376
    learning_rate: 7.935616304166615e-05
    ep_rew_mean: 1060.9127
    ep_len_mean: 337.29
    success_rate: 0.8571
  - steps: 245760
    learning_rate: 7.788160291966051e-05
    ep_rew_mean: 825.3908
    ep_len_mean: 263.0
    success_rate: 0.5
  - steps: 262144
    learning_rate: 7.640704279765487e-05
    ep_rew_mean: 897.1947
    ep_len_mean: 290.5
    success_rate: 0.5833
  - steps: 278528
    learning_rate: 7.493248267564923e-05
    ep_rew_mean: 1224.2091
    ep_len_mean: 375.0
    success_rate: 1.0
  - steps: 294912
    learning_rate: 7.345792255364358e-05
    ep_rew_mean: 1216.7338
    ep_len_mean: 375.0
    success_rate: 1.0
  - steps: 311296
    learning_rate: 7.198336243163794e-05
    ep_rew_mean: 568.8492
    ep_len_mean: 183.38
    success_rate: 0.375
  - steps: 327680
    learning_rate: 7.05088023096323e-05
    ep_rew_mean: 707.6149
    ep_len_mean: 229.06
    success_rate: 0.4444
  - steps: 344064
    learning_rate: 6.903424218762666e-05
    ep_rew_mean: 884.5135
    ep_len_mean: 285.0
    success_rate: 0.5455
  - steps: 360448
    learning_rate: 6.755968206562102e-05
    ep_rew_mean: 1217.3233
    ep_len_mean: 375.0
    success_rate: 1.0
  - steps: 376832
    learning_rate: 6.608512194361538e-05
    ep_rew_mean: 1068.5218
    ep_len_mean: 356.67
    success_rate: 0.6667
  - steps: 393216
    learning_rate: 6.461056182160974e-05
    ep_rew_mean: 1222.9132
    ep_len_mean: 374.11
    success_rate: 0.9953
  - steps: 409600
    learning_rate: 6.31360016996041e-05
    ep_rew_mean: 748.6188
    ep_len_mean: 235.95
    success_rate: 0.5263
  - steps: 425984
    learning_rate: 6.166144157759845e-05
    ep_rew_mean: 994.0006
    ep_len_mean: 304.77
    success_rate: 0.7727
  - steps: 442368
    learning_rate: 6.018688145559281e-05
    ep_rew_mean: 1040.1368
    ep_len_mean: 321.85
    success_rate: 0.7692
  - steps: 458752
    learning_rate: 5.871232133358717e-05
    ep_rew_mean: 723.3826
    ep_len_mean: 250.55
    success_rate: 0.4545
  - steps: 475136
    learning_rate: 5.723776121158153e-05
    ep_rew_mean: 1059.2362
    ep_len_mean: 320.75
    success_rate: 0.75
  - steps: 491520
    learning_rate: 5.576320108957589e-05
    ep_rew_mean: 1200.703
    ep_len_mean: 370.43
    success_rate: 0.9851
  - steps: 507904
    learning_rate: 5.4288640967570245e-05
    ep_rew_mean: 1008.4825
    ep_len_mean: 312.17
    success_rate: 0.7826
  criterion_met_at_steps: 507904
  criterion_eval_seconds: 0.85
  train_seconds_without_eval: 10.17
  criterion_history:
  - success:
      nominal: 1.0
      wind2_mass20: 1.0
    passed: true
    train_seconds: 10.15
    timesteps: 507904
