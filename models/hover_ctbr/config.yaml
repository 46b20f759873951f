timesteps: 3000000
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
  wind_speed:
  - 0.0
  - 3.0
  gust_std: 0.4
  reward:
    alive: 2.0
    rate: 0.25
  control_hz: 20
  substeps: 25
  max_episode_steps: 200
  action_mode: ctbr
  heading_gain: 1.0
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
  gamma: 0.95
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
  success_rate: 0.99
  radius: 0.05
  scenarios:
    nominal: {}
    wind2:
      wind_speed: 2.0
  confirm:
    episodes: 1000
    seed: 30000
    above: 0.98
name: hover_ctbr
run:
  args:
    task: hover_ctbr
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
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 2015232
  wall_seconds: 27.73
  env_steps_per_second: 72660.7
  rollout_seconds: 7.25
  update_seconds: 15.99
  history:
  - steps: 16384
    learning_rate: 0.000497323926538229
    ep_rew_mean: -21.379
    ep_len_mean: 35.59
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -23.3441
    ep_len_mean: 39.38
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -25.7261
    ep_len_mean: 41.15
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -26.3644
    ep_len_mean: 43.92
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -27.8286
    ep_len_mean: 47.64
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -31.8755
    ep_len_mean: 50.8
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -34.2475
    ep_len_mean: 50.92
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.00047859156620688736
    ep_rew_mean: -34.2691
    ep_len_mean: 52.76
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -31.5167
    ep_len_mean: 56.6
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.0004732394590973854
    ep_rew_mean: -31.3483
    ep_len_mean: 55.14
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.00047056342009454966
    ep_rew_mean: -33.9195
    ep_len_mean: 61.19
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -38.0852
    ep_len_mean: 67.4
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.0004652113129850477
    ep_rew_mean: -31.6613
    ep_len_mean: 70.86
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.0004625352448783815
    ep_rew_mean: -31.9317
    ep_len_mean: 76.36
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00045985920587554574
    ep_rew_mean: -20.3205
    ep_len_mean: 80.85
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00045718313776887953
    ep_rew_mean: -20.6455
    ep_len_mean: 87.81
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004545070987660438
    ep_rew_mean: -3.6417
    ep_len_mean: 102.88
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 20.2145
    ep_len_mean: 125.02
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.0004491549916565418
    ep_rew_mean: 46.7374
    ep_len_mean: 148.67
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004464789235498756
    ep_rew_mean: 71.1759
    ep_len_mean: 143.59
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 131.6436
    ep_len_mean: 167.85
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00044112681644037366
    ep_rew_mean: 163.1121
    ep_len_mean: 171.7
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004384507774375379
    ep_rew_mean: 201.247
    ep_len_mean: 184.81
    success_rate: 0.0235
  - steps: 393216
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 244.3692
    ep_len_mean: 197.11
    success_rate: 0.0357
  - steps: 409600
    learning_rate: 0.00043309867032803595
    ep_rew_mean: 276.4191
    ep_len_mean: 200.0
    success_rate: 0.1266
  - steps: 425984
    learning_rate: 0.00043042260222136974
    ep_rew_mean: 276.0501
    ep_len_mean: 197.92
    success_rate: 0.0824
  - steps: 442368
    learning_rate: 0.000427746563218534
    ep_rew_mean: 294.1937
    ep_len_mean: 200.0
    success_rate: 0.1744
  - steps: 458752
    learning_rate: 0.0004250704951118678
    ep_rew_mean: 305.014
    ep_len_mean: 200.0
    success_rate: 0.2133
  - steps: 475136
    learning_rate: 0.00042239445610903203
    ep_rew_mean: 314.085
    ep_len_mean: 200.0
    success_rate: 0.375
  - steps: 491520
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 316.8483
    ep_len_mean: 200.0
    success_rate: 0.4588
  - steps: 507904
    learning_rate: 0.0004170423489995301
    ep_rew_mean: 323.7139
    ep_len_mean: 200.0
    success_rate: 0.5616
  - steps: 524288
    learning_rate: 0.00041436628089286387
    ep_rew_mean: 326.3941
    ep_len_mean: 200.0
    success_rate: 0.5604
  - steps: 540672
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 328.2953
    ep_len_mean: 200.0
    success_rate: 0.5256
  - steps: 557056
    learning_rate: 0.0004090141737833619
    ep_rew_mean: 327.3246
    ep_len_mean: 200.0
    success_rate: 0.589
  - steps: 573440
    learning_rate: 0.00040633813478052616
    ep_rew_mean: 333.2686
    ep_len_mean: 200.0
    success_rate: 0.8172
  - steps: 589824
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 334.0053
    ep_len_mean: 200.0
    success_rate: 0.6905
  - steps: 606208
    learning_rate: 0.0004009860276710242
    ep_rew_mean: 335.4643
    ep_len_mean: 200.0
    success_rate: 0.7465
  - steps: 622592
    learning_rate: 0.000398309959564358
    ep_rew_mean: 337.6638
    ep_len_mean: 200.0
    success_rate: 0.8043
  - steps: 638976
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 339.8276
    ep_len_mean: 200.0
    success_rate: 0.8289
  - steps: 655360
    learning_rate: 0.00039295785245485604
    ep_rew_mean: 342.0435
    ep_len_mean: 200.0
    success_rate: 0.8734
  - steps: 671744
    learning_rate: 0.0003902818134520203
    ep_rew_mean: 342.0448
    ep_len_mean: 200.0
    success_rate: 0.8778
  - steps: 688128
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 342.239
    ep_len_mean: 200.0
    success_rate: 0.9583
  - steps: 704512
    learning_rate: 0.00038492970634251833
    ep_rew_mean: 343.1904
    ep_len_mean: 200.0
    success_rate: 0.9167
  - steps: 720896
    learning_rate: 0.0003822536673396826
    ep_rew_mean: 345.068
    ep_len_mean: 200.0
    success_rate: 0.9294
  - steps: 737280
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 346.9959
    ep_len_mean: 200.0
    success_rate: 0.9136
  - steps: 753664
    learning_rate: 0.0003769015602301806
    ep_rew_mean: 345.5272
    ep_len_mean: 200.0
    success_rate: 0.9259
  - steps: 770048
    learning_rate: 0.0003742254921235144
    ep_rew_mean: 344.6447
    ep_len_mean: 200.0
    success_rate: 0.9383
  - steps: 786432
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 346.4678
    ep_len_mean: 200.0
    success_rate: 0.9518
  - steps: 802816
    learning_rate: 0.00036887338501401246
    ep_rew_mean: 347.2943
    ep_len_mean: 200.0
    success_rate: 0.9759
  - steps: 819200
    learning_rate: 0.0003661973460111767
    ep_rew_mean: 347.704
    ep_len_mean: 200.0
    success_rate: 0.9873
  - steps: 835584
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 349.5294
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 851968
    learning_rate: 0.00036084523890167475
    ep_rew_mean: 350.197
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 868352
    learning_rate: 0.00035816917079500854
    ep_rew_mean: 349.3183
    ep_len_mean: 200.0
    success_rate: 0.9867
  - steps: 884736
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 350.4368
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 901120
    learning_rate: 0.0003528170636855066
    ep_rew_mean: 350.5916
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 917504
    learning_rate: 0.00035014102468267083
    ep_rew_mean: 352.1933
    ep_len_mean: 200.0
    success_rate: 0.9726
  - steps: 933888
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 350.6013
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 950272
    learning_rate: 0.0003447889175731689
    ep_rew_mean: 352.0111
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 966656
    learning_rate: 0.00034211284946650267
    ep_rew_mean: 352.5577
    ep_len_mean: 200.0
    success_rate: 0.9726
  - steps: 983040
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 354.124
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 999424
    learning_rate: 0.0003367607423570007
    ep_rew_mean: 352.5821
    ep_len_mean: 200.0
    success_rate: 0.9881
  - steps: 1015808
    learning_rate: 0.00033408470335416496
    ep_rew_mean: 354.8432
    ep_len_mean: 200.0
    success_rate: 0.9859
  - steps: 1032192
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 352.9285
    ep_len_mean: 200.0
    success_rate: 0.9891
  - steps: 1048576
    learning_rate: 0.000328732596244663
    ep_rew_mean: 347.7795
    ep_len_mean: 198.66
    success_rate: 0.9481
  - steps: 1064960
    learning_rate: 0.0003260565281379968
    ep_rew_mean: 354.7045
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1081344
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 355.0591
    ep_len_mean: 200.0
    success_rate: 0.9888
  - steps: 1097728
    learning_rate: 0.00032070442102849483
    ep_rew_mean: 352.5741
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1114112
    learning_rate: 0.0003180283820256591
    ep_rew_mean: 356.0279
    ep_len_mean: 200.0
    success_rate: 0.9765
  - steps: 1130496
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 354.4243
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1146880
    learning_rate: 0.0003126762749161571
    ep_rew_mean: 355.3161
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1163264
    learning_rate: 0.0003100002068094909
    ep_rew_mean: 353.3783
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1179648
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 354.0761
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1196032
    learning_rate: 0.00030464809969998896
    ep_rew_mean: 356.1618
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1212416
    learning_rate: 0.0003019720606971532
    ep_rew_mean: 356.7024
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1228800
    learning_rate: 0.000299295992590487
    ep_rew_mean: 354.6304
    ep_len_mean: 200.0
    success_rate: 0.9872
  - steps: 1245184
    learning_rate: 0.00029661995358765125
    ep_rew_mean: 357.9261
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1261568
    learning_rate: 0.00029394388548098505
    ep_rew_mean: 356.1318
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1277952
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 356.1295
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1294336
    learning_rate: 0.0002885917783714831
    ep_rew_mean: 356.3545
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1310720
    learning_rate: 0.00028591573936864734
    ep_rew_mean: 356.0875
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1327104
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 356.8028
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1343488
    learning_rate: 0.0002805636322591454
    ep_rew_mean: 358.9957
    ep_len_mean: 200.0
    success_rate: 0.9889
  - steps: 1359872
    learning_rate: 0.00027788756415247917
    ep_rew_mean: 359.0986
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1376256
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 359.3153
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1392640
    learning_rate: 0.0002725354570429772
    ep_rew_mean: 357.5566
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1409024
    learning_rate: 0.00026985941804014146
    ep_rew_mean: 358.5781
    ep_len_mean: 200.0
    success_rate: 0.9882
  - steps: 1425408
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 358.3316
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1441792
    learning_rate: 0.0002645073109306395
    ep_rew_mean: 358.2389
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1458176
    learning_rate: 0.0002618312428239733
    ep_rew_mean: 360.2402
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1474560
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 358.4466
    ep_len_mean: 200.0
    success_rate: 0.9873
  - steps: 1490944
    learning_rate: 0.00025647913571447134
    ep_rew_mean: 360.3533
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1507328
    learning_rate: 0.0002538030967116356
    ep_rew_mean: 358.7693
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1523712
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 358.6327
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1540096
    learning_rate: 0.00024845098960213363
    ep_rew_mean: 358.6475
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1556480
    learning_rate: 0.0002457749214954674
    ep_rew_mean: 359.9286
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1572864
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 359.7791
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1589248
    learning_rate: 0.0002404228289378807
    ep_rew_mean: 360.0951
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1605632
    learning_rate: 0.00023774677538312972
    ep_rew_mean: 359.4315
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1622016
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 360.1725
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1638400
    learning_rate: 0.00023239466827362776
    ep_rew_mean: 359.494
    ep_len_mean: 200.0
    success_rate: 0.9872
  - steps: 1654784
    learning_rate: 0.00022971861471887678
    ep_rew_mean: 360.2272
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1671168
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 360.5357
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1687552
    learning_rate: 0.00022436650760937482
    ep_rew_mean: 361.6238
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1703936
    learning_rate: 0.00022169045405462384
    ep_rew_mean: 361.1179
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1720320
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 361.0428
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1736704
    learning_rate: 0.00021633834694512188
    ep_rew_mean: 361.8065
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1753088
    learning_rate: 0.0002136622933903709
    ep_rew_mean: 360.2313
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1769472
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 360.6169
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1785856
    learning_rate: 0.00020831018628086895
    ep_rew_mean: 361.1467
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1802240
    learning_rate: 0.00020563413272611797
    ep_rew_mean: 360.6809
    ep_len_mean: 200.0
    success_rate: 0.9891
  - steps: 1818624
    learning_rate: 0.000202958079171367
    ep_rew_mean: 362.3494
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1835008
    learning_rate: 0.000200282025616616
    ep_rew_mean: 361.6699
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1851392
    learning_rate: 0.00019760597206186503
    ep_rew_mean: 361.8646
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1867776
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 361.7796
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1884160
    learning_rate: 0.00019225386495236307
    ep_rew_mean: 362.986
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1900544
    learning_rate: 0.0001895778113976121
    ep_rew_mean: 360.9146
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1916928
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 360.4856
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1933312
    learning_rate: 0.00018422570428811014
    ep_rew_mean: 361.1941
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1949696
    learning_rate: 0.00018154965073335916
    ep_rew_mean: 362.6871
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1966080
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 362.8226
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1982464
    learning_rate: 0.0001761975436238572
    ep_rew_mean: 362.0646
    ep_len_mean: 200.0
    success_rate: 0.9878
  - steps: 1998848
    learning_rate: 0.00017352149006910622
    ep_rew_mean: 362.8619
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2015232
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 361.2104
    ep_len_mean: 200.0
    success_rate: 1.0
  criterion_met_at_steps: 2015232
  criterion_eval_seconds: 4.35
  train_seconds_without_eval: 23.39
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 2.44
    timesteps: 212992
  - success:
      nominal: 0.140625
      wind2: 0.0390625
    passed: false
    train_seconds: 4.66
    timesteps: 409600
  - success:
      nominal: 0.62890625
      wind2: 0.4296875
    passed: false
    train_seconds: 6.86
    timesteps: 606208
  - success:
      nominal: 0.921875
      wind2: 0.75390625
    passed: false
    train_seconds: 9.14
    timesteps: 802816
  - success:
      nominal: 1.0
      wind2: 0.875
    passed: false
    train_seconds: 11.56
    timesteps: 1015808
  - success:
      nominal: 1.0
      wind2: 0.9375
    passed: false
    train_seconds: 14.09
    timesteps: 1212416
  - success:
      nominal: 1.0
      wind2: 0.9609375
    passed: false
    train_seconds: 16.68
    timesteps: 1409024
  - success:
      nominal: 0.99609375
      wind2: 0.95703125
    passed: false
    train_seconds: 18.87
    timesteps: 1605632
  - success:
      nominal: 1.0
      wind2: 0.98046875
    passed: false
    confirm:
      nominal: 1.0
      wind2: 0.978
    train_seconds: 21.03
    timesteps: 1802240
  - success:
      nominal: 1.0
      wind2: 0.99609375
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.993
    train_seconds: 23.37
    timesteps: 2015232
