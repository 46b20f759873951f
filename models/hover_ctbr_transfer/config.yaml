timesteps: 6000000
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
  - 8.0
  gust_std: 0.4
  reward:
    alive: 2.0
    rate: 0.05
  control_hz: 20
  substeps: 25
  max_episode_steps: 200
  action_mode: ctbr
  heading_gain: 1.0
  rate_integral_gain:
  - 25.0
  - 25.0
  - 6.25
  setpoint_delay:
  - 0
  - 10
  init_pos_range: 2.0
  init_tilt_deg: 60.0
  init_vel_range: 2.0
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
  obs_noise:
    position: 0.005
    velocity: 0.02
    rotation: 0.005
    body_rates: 0.02
nominal_actions: false
acceleration: external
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
  lr_final: 1.0e-05
  gamma: 0.95
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  max_grad_norm: 0.5
policy:
  net_arch:
  - 128
  - 128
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
name: hover_ctbr_transfer
run:
  args:
    task: hover_ctbr_transfer
    timesteps: null
    seed: 0
    num_envs: null
    out: /tmp/exp/ship_ct
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: false
    progress_bar: false
    tensorboard: true
    verbose: 1
    overrides: {}
    init: null
    trust_pickle: false
    resume: null
    trainer: fast
  trainer: fast
  learner: native
  env_steps: 6012928
  wall_seconds: 210.9
  env_steps_per_second: 28510.7
  rollout_seconds: 32.84
  update_seconds: 142.58
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -23.5277
    ep_len_mean: 25.75
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -26.9804
    ep_len_mean: 30.97
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -28.8129
    ep_len_mean: 30.82
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -28.0614
    ep_len_mean: 31.14
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -28.5382
    ep_len_mean: 31.3
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -28.6296
    ep_len_mean: 31.67
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -28.1819
    ep_len_mean: 32.0
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -28.8755
    ep_len_mean: 32.06
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -28.7776
    ep_len_mean: 31.5
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -26.7684
    ep_len_mean: 31.22
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -29.0641
    ep_len_mean: 32.66
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -27.6112
    ep_len_mean: 33.15
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -26.3245
    ep_len_mean: 32.72
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -27.8156
    ep_len_mean: 32.62
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -24.7819
    ep_len_mean: 32.39
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: -24.6835
    ep_len_mean: 32.72
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: -24.9928
    ep_len_mean: 35.22
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -25.1311
    ep_len_mean: 35.33
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: -23.7613
    ep_len_mean: 35.69
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: -24.0328
    ep_len_mean: 37.6
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: -24.3971
    ep_len_mean: 40.54
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: -19.228
    ep_len_mean: 42.65
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: -22.5791
    ep_len_mean: 49.67
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -15.1053
    ep_len_mean: 48.88
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: -8.8286
    ep_len_mean: 58.93
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: 3.1413
    ep_len_mean: 71.8
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: 26.0142
    ep_len_mean: 86.98
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: 39.1916
    ep_len_mean: 88.94
    success_rate: 0.0057
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: 47.838
    ep_len_mean: 99.33
    success_rate: 0.0
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: 94.0081
    ep_len_mean: 123.52
    success_rate: 0.007
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: 121.8892
    ep_len_mean: 132.34
    success_rate: 0.04
  - steps: 524288
    learning_rate: 0.00045718313776887953
    ep_rew_mean: 151.884
    ep_len_mean: 142.47
    success_rate: 0.0259
  - steps: 540672
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 178.426
    ep_len_mean: 151.96
    success_rate: 0.0504
  - steps: 557056
    learning_rate: 0.0004545070987660438
    ep_rew_mean: 170.5805
    ep_len_mean: 143.42
    success_rate: 0.0297
  - steps: 573440
    learning_rate: 0.0004531690792646259
    ep_rew_mean: 193.6889
    ep_len_mean: 151.73
    success_rate: 0.0865
  - steps: 589824
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 236.7604
    ep_len_mean: 175.33
    success_rate: 0.0909
  - steps: 606208
    learning_rate: 0.0004504930111579597
    ep_rew_mean: 243.9704
    ep_len_mean: 174.54
    success_rate: 0.0957
  - steps: 622592
    learning_rate: 0.0004491549916565418
    ep_rew_mean: 235.6312
    ep_len_mean: 169.92
    success_rate: 0.1071
  - steps: 638976
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 244.6278
    ep_len_mean: 171.75
    success_rate: 0.156
  - steps: 655360
    learning_rate: 0.0004464789235498756
    ep_rew_mean: 253.4338
    ep_len_mean: 174.32
    success_rate: 0.2043
  - steps: 671744
    learning_rate: 0.00044514090404845774
    ep_rew_mean: 232.119
    ep_len_mean: 162.9
    success_rate: 0.1778
  - steps: 688128
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 249.5208
    ep_len_mean: 174.38
    success_rate: 0.1961
  - steps: 704512
    learning_rate: 0.000442464865045622
    ep_rew_mean: 257.9239
    ep_len_mean: 172.33
    success_rate: 0.2255
  - steps: 720896
    learning_rate: 0.00044112681644037366
    ep_rew_mean: 242.3459
    ep_len_mean: 164.07
    success_rate: 0.369
  - steps: 737280
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 259.762
    ep_len_mean: 171.24
    success_rate: 0.3061
  - steps: 753664
    learning_rate: 0.0004384507774375379
    ep_rew_mean: 269.5496
    ep_len_mean: 180.07
    success_rate: 0.3269
  - steps: 770048
    learning_rate: 0.00043711275793612003
    ep_rew_mean: 289.7418
    ep_len_mean: 186.98
    success_rate: 0.4462
  - steps: 786432
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 299.3067
    ep_len_mean: 189.73
    success_rate: 0.4082
  - steps: 802816
    learning_rate: 0.0004344366898294538
    ep_rew_mean: 300.9083
    ep_len_mean: 188.93
    success_rate: 0.5204
  - steps: 819200
    learning_rate: 0.00043309867032803595
    ep_rew_mean: 283.2728
    ep_len_mean: 181.97
    success_rate: 0.4706
  - steps: 835584
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 310.4906
    ep_len_mean: 189.36
    success_rate: 0.5102
  - steps: 851968
    learning_rate: 0.00043042260222136974
    ep_rew_mean: 295.0781
    ep_len_mean: 185.72
    success_rate: 0.5568
  - steps: 868352
    learning_rate: 0.00042908458271995187
    ep_rew_mean: 287.4166
    ep_len_mean: 178.09
    success_rate: 0.5
  - steps: 884736
    learning_rate: 0.000427746563218534
    ep_rew_mean: 299.4942
    ep_len_mean: 186.44
    success_rate: 0.5446
  - steps: 901120
    learning_rate: 0.0004264085437171161
    ep_rew_mean: 288.9306
    ep_len_mean: 178.77
    success_rate: 0.5556
  - steps: 917504
    learning_rate: 0.0004250704951118678
    ep_rew_mean: 297.9936
    ep_len_mean: 183.48
    success_rate: 0.6118
  - steps: 933888
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 317.2067
    ep_len_mean: 192.09
    success_rate: 0.686
  - steps: 950272
    learning_rate: 0.00042239445610903203
    ep_rew_mean: 310.8998
    ep_len_mean: 191.36
    success_rate: 0.6947
  - steps: 966656
    learning_rate: 0.00042105643660761416
    ep_rew_mean: 304.2249
    ep_len_mean: 185.92
    success_rate: 0.6136
  - steps: 983040
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 328.8806
    ep_len_mean: 197.49
    success_rate: 0.75
  - steps: 999424
    learning_rate: 0.00041838036850094795
    ep_rew_mean: 311.1884
    ep_len_mean: 188.44
    success_rate: 0.6882
  - steps: 1015808
    learning_rate: 0.0004170423489995301
    ep_rew_mean: 311.989
    ep_len_mean: 188.23
    success_rate: 0.6778
  - steps: 1032192
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 303.5141
    ep_len_mean: 184.28
    success_rate: 0.7105
  - steps: 1048576
    learning_rate: 0.00041436628089286387
    ep_rew_mean: 300.614
    ep_len_mean: 184.79
    success_rate: 0.6634
  - steps: 1064960
    learning_rate: 0.000413028261391446
    ep_rew_mean: 330.9211
    ep_len_mean: 197.83
    success_rate: 0.8293
  - steps: 1081344
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 317.7622
    ep_len_mean: 194.85
    success_rate: 0.7671
  - steps: 1097728
    learning_rate: 0.00041035222238861024
    ep_rew_mean: 314.8518
    ep_len_mean: 191.16
    success_rate: 0.8061
  - steps: 1114112
    learning_rate: 0.0004090141737833619
    ep_rew_mean: 329.3242
    ep_len_mean: 194.33
    success_rate: 0.8681
  - steps: 1130496
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 337.5376
    ep_len_mean: 200.0
    success_rate: 0.7612
  - steps: 1146880
    learning_rate: 0.00040633813478052616
    ep_rew_mean: 306.5702
    ep_len_mean: 184.17
    success_rate: 0.8111
  - steps: 1163264
    learning_rate: 0.0004050001152791083
    ep_rew_mean: 339.9478
    ep_len_mean: 198.17
    success_rate: 0.8632
  - steps: 1179648
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 332.5748
    ep_len_mean: 197.55
    success_rate: 0.803
  - steps: 1196032
    learning_rate: 0.0004023240471724421
    ep_rew_mean: 327.1235
    ep_len_mean: 192.32
    success_rate: 0.8936
  - steps: 1212416
    learning_rate: 0.0004009860276710242
    ep_rew_mean: 336.4526
    ep_len_mean: 196.13
    success_rate: 0.8936
  - steps: 1228800
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 331.1984
    ep_len_mean: 194.41
    success_rate: 0.8824
  - steps: 1245184
    learning_rate: 0.000398309959564358
    ep_rew_mean: 336.4907
    ep_len_mean: 198.02
    success_rate: 0.8966
  - steps: 1261568
    learning_rate: 0.0003969719400629401
    ep_rew_mean: 336.328
    ep_len_mean: 196.22
    success_rate: 0.8977
  - steps: 1277952
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 327.2461
    ep_len_mean: 191.26
    success_rate: 0.8831
  - steps: 1294336
    learning_rate: 0.00039429590106010437
    ep_rew_mean: 337.5539
    ep_len_mean: 197.58
    success_rate: 0.8889
  - steps: 1310720
    learning_rate: 0.00039295785245485604
    ep_rew_mean: 342.0273
    ep_len_mean: 197.9
    success_rate: 0.8427
  - steps: 1327104
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 342.916
    ep_len_mean: 200.0
    success_rate: 0.9639
  - steps: 1343488
    learning_rate: 0.0003902818134520203
    ep_rew_mean: 333.6769
    ep_len_mean: 194.89
    success_rate: 0.9296
  - steps: 1359872
    learning_rate: 0.0003889437939506024
    ep_rew_mean: 318.622
    ep_len_mean: 189.47
    success_rate: 0.8558
  - steps: 1376256
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 345.4097
    ep_len_mean: 200.0
    success_rate: 0.9186
  - steps: 1392640
    learning_rate: 0.0003862677258439362
    ep_rew_mean: 346.9596
    ep_len_mean: 200.0
    success_rate: 0.95
  - steps: 1409024
    learning_rate: 0.00038492970634251833
    ep_rew_mean: 341.17
    ep_len_mean: 200.0
    success_rate: 0.9381
  - steps: 1425408
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 338.7947
    ep_len_mean: 198.02
    success_rate: 0.908
  - steps: 1441792
    learning_rate: 0.0003822536673396826
    ep_rew_mean: 332.7158
    ep_len_mean: 194.3
    success_rate: 0.9219
  - steps: 1458176
    learning_rate: 0.00038091561873443425
    ep_rew_mean: 343.8146
    ep_len_mean: 198.02
    success_rate: 0.9592
  - steps: 1474560
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 337.9143
    ep_len_mean: 196.05
    success_rate: 0.908
  - steps: 1490944
    learning_rate: 0.0003782395797315985
    ep_rew_mean: 350.5684
    ep_len_mean: 200.0
    success_rate: 0.971
  - steps: 1507328
    learning_rate: 0.0003769015602301806
    ep_rew_mean: 348.8063
    ep_len_mean: 200.0
    success_rate: 0.9462
  - steps: 1523712
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 342.716
    ep_len_mean: 196.03
    success_rate: 0.9231
  - steps: 1540096
    learning_rate: 0.0003742254921235144
    ep_rew_mean: 340.5429
    ep_len_mean: 197.61
    success_rate: 0.9565
  - steps: 1556480
    learning_rate: 0.00037288747262209654
    ep_rew_mean: 341.9852
    ep_len_mean: 195.66
    success_rate: 0.9529
  - steps: 1572864
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 345.974
    ep_len_mean: 200.0
    success_rate: 0.9451
  - steps: 1589248
    learning_rate: 0.00037021140451543033
    ep_rew_mean: 347.1481
    ep_len_mean: 200.0
    success_rate: 0.971
  - steps: 1605632
    learning_rate: 0.00036887338501401246
    ep_rew_mean: 349.0983
    ep_len_mean: 200.0
    success_rate: 0.9545
  - steps: 1622016
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 342.4434
    ep_len_mean: 197.89
    success_rate: 0.9667
  - steps: 1638400
    learning_rate: 0.0003661973460111767
    ep_rew_mean: 345.2729
    ep_len_mean: 197.43
    success_rate: 0.9722
  - steps: 1654784
    learning_rate: 0.0003648592974059284
    ep_rew_mean: 342.8681
    ep_len_mean: 197.89
    success_rate: 0.9524
  - steps: 1671168
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 350.9748
    ep_len_mean: 200.0
    success_rate: 0.9651
  - steps: 1687552
    learning_rate: 0.0003621832584030926
    ep_rew_mean: 338.8755
    ep_len_mean: 193.03
    success_rate: 0.9494
  - steps: 1703936
    learning_rate: 0.00036084523890167475
    ep_rew_mean: 351.3453
    ep_len_mean: 200.0
    success_rate: 0.9747
  - steps: 1720320
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 340.2256
    ep_len_mean: 194.09
    success_rate: 0.956
  - steps: 1736704
    learning_rate: 0.00035816917079500854
    ep_rew_mean: 340.3219
    ep_len_mean: 195.98
    success_rate: 0.9651
  - steps: 1753088
    learning_rate: 0.00035683115129359066
    ep_rew_mean: 344.7307
    ep_len_mean: 197.54
    success_rate: 0.9714
  - steps: 1769472
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 346.9346
    ep_len_mean: 198.2
    success_rate: 0.9579
  - steps: 1785856
    learning_rate: 0.00035415508318692446
    ep_rew_mean: 348.2696
    ep_len_mean: 200.0
    success_rate: 0.9889
  - steps: 1802240
    learning_rate: 0.0003528170636855066
    ep_rew_mean: 349.4756
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1818624
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 347.188
    ep_len_mean: 198.12
    success_rate: 0.9688
  - steps: 1835008
    learning_rate: 0.00035014102468267083
    ep_rew_mean: 349.8012
    ep_len_mean: 197.97
    success_rate: 0.9886
  - steps: 1851392
    learning_rate: 0.0003488029760774225
    ep_rew_mean: 339.0706
    ep_len_mean: 194.73
    success_rate: 0.9697
  - steps: 1867776
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 346.3526
    ep_len_mean: 198.15
    success_rate: 0.9579
  - steps: 1884160
    learning_rate: 0.00034612693707458675
    ep_rew_mean: 353.1738
    ep_len_mean: 200.0
    success_rate: 0.9881
  - steps: 1900544
    learning_rate: 0.0003447889175731689
    ep_rew_mean: 337.5349
    ep_len_mean: 192.78
    success_rate: 0.9595
  - steps: 1916928
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 347.0085
    ep_len_mean: 198.12
    success_rate: 0.9457
  - steps: 1933312
    learning_rate: 0.00034211284946650267
    ep_rew_mean: 346.8514
    ep_len_mean: 198.08
    success_rate: 0.9889
  - steps: 1949696
    learning_rate: 0.0003407748299650848
    ep_rew_mean: 349.6623
    ep_len_mean: 197.28
    success_rate: 0.9565
  - steps: 1966080
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 354.4892
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1982464
    learning_rate: 0.0003380987618584186
    ep_rew_mean: 353.5904
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 1998848
    learning_rate: 0.0003367607423570007
    ep_rew_mean: 354.7778
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2015232
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 347.2452
    ep_len_mean: 197.87
    success_rate: 0.9889
  - steps: 2031616
    learning_rate: 0.00033408470335416496
    ep_rew_mean: 352.0503
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2048000
    learning_rate: 0.0003327466547489166
    ep_rew_mean: 354.0677
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2064384
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 352.4841
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2080768
    learning_rate: 0.0003300706157460809
    ep_rew_mean: 353.5429
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2097152
    learning_rate: 0.000328732596244663
    ep_rew_mean: 354.9052
    ep_len_mean: 200.0
    success_rate: 0.9868
  - steps: 2113536
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 355.6896
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2129920
    learning_rate: 0.0003260565281379968
    ep_rew_mean: 354.6695
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2146304
    learning_rate: 0.0003247185086365789
    ep_rew_mean: 350.8755
    ep_len_mean: 198.07
    success_rate: 0.9647
  - steps: 2162688
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 355.5405
    ep_len_mean: 200.0
    success_rate: 0.9861
  - steps: 2179072
    learning_rate: 0.0003220424405299127
    ep_rew_mean: 350.7268
    ep_len_mean: 198.13
    success_rate: 0.9892
  - steps: 2195456
    learning_rate: 0.00032070442102849483
    ep_rew_mean: 342.5408
    ep_len_mean: 194.13
    success_rate: 0.967
  - steps: 2211840
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 355.389
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2228224
    learning_rate: 0.0003180283820256591
    ep_rew_mean: 355.1069
    ep_len_mean: 200.0
    success_rate: 0.9891
  - steps: 2244608
    learning_rate: 0.00031669033342041075
    ep_rew_mean: 355.4104
    ep_len_mean: 200.0
    success_rate: 0.9885
  - steps: 2260992
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 353.8804
    ep_len_mean: 200.0
    success_rate: 0.9851
  - steps: 2277376
    learning_rate: 0.000314014294417575
    ep_rew_mean: 349.006
    ep_len_mean: 198.07
    success_rate: 0.9894
  - steps: 2293760
    learning_rate: 0.0003126762749161571
    ep_rew_mean: 350.1769
    ep_len_mean: 197.98
    success_rate: 0.9884
  - steps: 2310144
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 350.6129
    ep_len_mean: 197.61
    success_rate: 0.9859
  - steps: 2326528
    learning_rate: 0.0003100002068094909
    ep_rew_mean: 356.4441
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2342912
    learning_rate: 0.00030866218730807304
    ep_rew_mean: 348.1526
    ep_len_mean: 197.9
    success_rate: 0.978
  - steps: 2359296
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 355.1416
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2375680
    learning_rate: 0.00030598611920140684
    ep_rew_mean: 349.8331
    ep_len_mean: 197.93
    success_rate: 0.988
  - steps: 2392064
    learning_rate: 0.00030464809969998896
    ep_rew_mean: 350.0126
    ep_len_mean: 198.11
    success_rate: 0.9894
  - steps: 2408448
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 350.8817
    ep_len_mean: 200.0
    success_rate: 0.942
  - steps: 2424832
    learning_rate: 0.0003019720606971532
    ep_rew_mean: 353.6799
    ep_len_mean: 200.0
    success_rate: 0.9773
  - steps: 2441216
    learning_rate: 0.00030063404119573534
    ep_rew_mean: 348.242
    ep_len_mean: 198.11
    success_rate: 0.9888
  - steps: 2457600
    learning_rate: 0.000299295992590487
    ep_rew_mean: 357.2984
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2473984
    learning_rate: 0.00029795797308906913
    ep_rew_mean: 352.0065
    ep_len_mean: 200.0
    success_rate: 0.9634
  - steps: 2490368
    learning_rate: 0.00029661995358765125
    ep_rew_mean: 348.2078
    ep_len_mean: 197.99
    success_rate: 0.9885
  - steps: 2506752
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 342.6124
    ep_len_mean: 195.71
    success_rate: 0.9747
  - steps: 2523136
    learning_rate: 0.00029394388548098505
    ep_rew_mean: 344.3455
    ep_len_mean: 197.85
    success_rate: 0.9747
  - steps: 2539520
    learning_rate: 0.00029260586597956717
    ep_rew_mean: 349.8274
    ep_len_mean: 197.95
    success_rate: 0.9886
  - steps: 2555904
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 355.1828
    ep_len_mean: 200.0
    success_rate: 0.9765
  - steps: 2572288
    learning_rate: 0.0002899298269767314
    ep_rew_mean: 354.472
    ep_len_mean: 200.0
    success_rate: 0.9861
  - steps: 2588672
    learning_rate: 0.0002885917783714831
    ep_rew_mean: 356.8282
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2605056
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 355.764
    ep_len_mean: 200.0
    success_rate: 0.9886
  - steps: 2621440
    learning_rate: 0.00028591573936864734
    ep_rew_mean: 353.8684
    ep_len_mean: 200.0
    success_rate: 0.9851
  - steps: 2637824
    learning_rate: 0.00028457771986722946
    ep_rew_mean: 355.5153
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2654208
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 354.3776
    ep_len_mean: 200.0
    success_rate: 0.9889
  - steps: 2670592
    learning_rate: 0.00028190165176056325
    ep_rew_mean: 355.8468
    ep_len_mean: 200.0
    success_rate: 0.9706
  - steps: 2686976
    learning_rate: 0.0002805636322591454
    ep_rew_mean: 357.3492
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2703360
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 356.5748
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2719744
    learning_rate: 0.00027788756415247917
    ep_rew_mean: 356.6953
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2736128
    learning_rate: 0.0002765495446510613
    ep_rew_mean: 356.2459
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2752512
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 353.1995
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2768896
    learning_rate: 0.00027387350564822555
    ep_rew_mean: 351.9588
    ep_len_mean: 197.36
    success_rate: 0.9861
  - steps: 2785280
    learning_rate: 0.0002725354570429772
    ep_rew_mean: 355.2715
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2801664
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 354.4077
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2818048
    learning_rate: 0.00026985941804014146
    ep_rew_mean: 349.3223
    ep_len_mean: 197.53
    success_rate: 0.9861
  - steps: 2834432
    learning_rate: 0.0002685213985387236
    ep_rew_mean: 355.0667
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2850816
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 349.6585
    ep_len_mean: 198.06
    success_rate: 0.9886
  - steps: 2867200
    learning_rate: 0.0002658453304320574
    ep_rew_mean: 348.6299
    ep_len_mean: 194.99
    success_rate: 0.973
  - steps: 2883584
    learning_rate: 0.0002645073109306395
    ep_rew_mean: 356.238
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2899968
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 351.2696
    ep_len_mean: 197.99
    success_rate: 0.9884
  - steps: 2916352
    learning_rate: 0.0002618312428239733
    ep_rew_mean: 353.6244
    ep_len_mean: 197.77
    success_rate: 0.9872
  - steps: 2932736
    learning_rate: 0.0002604932233225554
    ep_rew_mean: 353.367
    ep_len_mean: 197.9
    success_rate: 0.9877
  - steps: 2949120
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 353.49
    ep_len_mean: 197.93
    success_rate: 0.9884
  - steps: 2965504
    learning_rate: 0.00025781718431971967
    ep_rew_mean: 357.6028
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2981888
    learning_rate: 0.00025647913571447134
    ep_rew_mean: 351.8512
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 2998272
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 357.542
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3014656
    learning_rate: 0.0002538030967116356
    ep_rew_mean: 355.6344
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3031040
    learning_rate: 0.0002524650772102177
    ep_rew_mean: 354.7346
    ep_len_mean: 200.0
    success_rate: 0.9853
  - steps: 3047424
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 349.1534
    ep_len_mean: 195.68
    success_rate: 0.9773
  - steps: 3063808
    learning_rate: 0.0002497890091035515
    ep_rew_mean: 357.6802
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3080192
    learning_rate: 0.00024845098960213363
    ep_rew_mean: 359.0467
    ep_len_mean: 200.0
    success_rate: 0.9853
  - steps: 3096576
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 358.3804
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3112960
    learning_rate: 0.0002457749214954674
    ep_rew_mean: 356.3848
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3129344
    learning_rate: 0.00024443690199404955
    ep_rew_mean: 352.9874
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3145728
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 354.4855
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3162112
    learning_rate: 0.00024176084843929857
    ep_rew_mean: 354.0939
    ep_len_mean: 197.85
    success_rate: 0.978
  - steps: 3178496
    learning_rate: 0.0002404228289378807
    ep_rew_mean: 355.6237
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3194880
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 358.588
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3211264
    learning_rate: 0.00023774677538312972
    ep_rew_mean: 358.8998
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3227648
    learning_rate: 0.0002364087413297966
    ep_rew_mean: 352.0591
    ep_len_mean: 197.76
    success_rate: 0.9867
  - steps: 3244032
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 356.6044
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3260416
    learning_rate: 0.00023373268777504563
    ep_rew_mean: 357.2932
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3276800
    learning_rate: 0.00023239466827362776
    ep_rew_mean: 357.8733
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3293184
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 357.404
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3309568
    learning_rate: 0.00022971861471887678
    ep_rew_mean: 352.345
    ep_len_mean: 197.95
    success_rate: 0.9882
  - steps: 3325952
    learning_rate: 0.00022838058066554368
    ep_rew_mean: 354.4304
    ep_len_mean: 200.0
    success_rate: 0.9744
  - steps: 3342336
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 358.9568
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3358720
    learning_rate: 0.0002257045271107927
    ep_rew_mean: 359.0186
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3375104
    learning_rate: 0.00022436650760937482
    ep_rew_mean: 356.2947
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3391488
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 361.2262
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3407872
    learning_rate: 0.00022169045405462384
    ep_rew_mean: 350.9108
    ep_len_mean: 198.0
    success_rate: 0.9889
  - steps: 3424256
    learning_rate: 0.00022035242000129074
    ep_rew_mean: 355.1809
    ep_len_mean: 198.1
    success_rate: 0.989
  - steps: 3440640
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 351.2146
    ep_len_mean: 197.12
    success_rate: 0.9855
  - steps: 3457024
    learning_rate: 0.00021767636644653976
    ep_rew_mean: 356.1946
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3473408
    learning_rate: 0.00021633834694512188
    ep_rew_mean: 355.893
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3489792
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 358.804
    ep_len_mean: 200.0
    success_rate: 0.9853
  - steps: 3506176
    learning_rate: 0.0002136622933903709
    ep_rew_mean: 359.7433
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3522560
    learning_rate: 0.00021232427388895303
    ep_rew_mean: 356.6362
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3538944
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 358.0447
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3555328
    learning_rate: 0.00020964822033420205
    ep_rew_mean: 357.7178
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3571712
    learning_rate: 0.00020831018628086895
    ep_rew_mean: 357.7906
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3588096
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 360.5634
    ep_len_mean: 200.0
    success_rate: 0.9863
  - steps: 3604480
    learning_rate: 0.00020563413272611797
    ep_rew_mean: 355.8125
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3620864
    learning_rate: 0.0002042961132247001
    ep_rew_mean: 351.3698
    ep_len_mean: 198.15
    success_rate: 0.9891
  - steps: 3637248
    learning_rate: 0.000202958079171367
    ep_rew_mean: 351.6599
    ep_len_mean: 197.75
    success_rate: 0.9868
  - steps: 3653632
    learning_rate: 0.00020162005966994911
    ep_rew_mean: 353.8988
    ep_len_mean: 197.92
    success_rate: 0.9881
  - steps: 3670016
    learning_rate: 0.000200282025616616
    ep_rew_mean: 354.9618
    ep_len_mean: 197.97
    success_rate: 0.9886
  - steps: 3686400
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 360.0762
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3702784
    learning_rate: 0.00019760597206186503
    ep_rew_mean: 354.1942
    ep_len_mean: 197.82
    success_rate: 0.988
  - steps: 3719168
    learning_rate: 0.00019626795256044716
    ep_rew_mean: 358.4458
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3735552
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 361.3798
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3751936
    learning_rate: 0.00019359189900569618
    ep_rew_mean: 355.436
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3768320
    learning_rate: 0.00019225386495236307
    ep_rew_mean: 348.8701
    ep_len_mean: 195.53
    success_rate: 0.9767
  - steps: 3784704
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 361.0795
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3801088
    learning_rate: 0.0001895778113976121
    ep_rew_mean: 359.0481
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3817472
    learning_rate: 0.00018823979189619422
    ep_rew_mean: 354.2803
    ep_len_mean: 197.91
    success_rate: 0.9888
  - steps: 3833856
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 353.8672
    ep_len_mean: 198.09
    success_rate: 0.9891
  - steps: 3850240
    learning_rate: 0.00018556373834144324
    ep_rew_mean: 359.4212
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3866624
    learning_rate: 0.00018422570428811014
    ep_rew_mean: 357.7996
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3883008
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 362.1142
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3899392
    learning_rate: 0.00018154965073335916
    ep_rew_mean: 357.4355
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3915776
    learning_rate: 0.00018021163123194128
    ep_rew_mean: 354.5738
    ep_len_mean: 197.86
    success_rate: 0.9881
  - steps: 3932160
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 355.5363
    ep_len_mean: 198.05
    success_rate: 0.9895
  - steps: 3948544
    learning_rate: 0.0001775355776771903
    ep_rew_mean: 359.15
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3964928
    learning_rate: 0.0001761975436238572
    ep_rew_mean: 357.6223
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3981312
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 360.5741
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 3997696
    learning_rate: 0.00017352149006910622
    ep_rew_mean: 357.933
    ep_len_mean: 200.0
    success_rate: 0.9859
  - steps: 4014080
    learning_rate: 0.00017218347056768835
    ep_rew_mean: 360.1274
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4030464
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 353.7807
    ep_len_mean: 198.14
    success_rate: 0.9892
  - steps: 4046848
    learning_rate: 0.00016950741701293737
    ep_rew_mean: 356.9998
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4063232
    learning_rate: 0.00016816938295960426
    ep_rew_mean: 360.6518
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4079616
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 354.2663
    ep_len_mean: 197.81
    success_rate: 0.978
  - steps: 4096000
    learning_rate: 0.00016549332940485328
    ep_rew_mean: 354.5395
    ep_len_mean: 197.53
    success_rate: 0.9867
  - steps: 4112384
    learning_rate: 0.0001641553099034354
    ep_rew_mean: 357.3341
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4128768
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 353.9787
    ep_len_mean: 198.0
    success_rate: 0.9885
  - steps: 4145152
    learning_rate: 0.00016147925634868443
    ep_rew_mean: 357.525
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4161536
    learning_rate: 0.00016014122229535133
    ep_rew_mean: 361.1339
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4177920
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 354.7674
    ep_len_mean: 197.94
    success_rate: 0.9885
  - steps: 4194304
    learning_rate: 0.00015746516874060035
    ep_rew_mean: 360.2347
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4210688
    learning_rate: 0.00015612714923918247
    ep_rew_mean: 357.1424
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4227072
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 356.1934
    ep_len_mean: 197.74
    success_rate: 0.9886
  - steps: 4243456
    learning_rate: 0.0001534510956844315
    ep_rew_mean: 358.2013
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4259840
    learning_rate: 0.0001521130616310984
    ep_rew_mean: 357.5129
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4276224
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 358.6803
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4292608
    learning_rate: 0.0001494370080763474
    ep_rew_mean: 358.9316
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4308992
    learning_rate: 0.00014809898857492954
    ep_rew_mean: 360.8342
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4325376
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 353.7788
    ep_len_mean: 197.9
    success_rate: 0.9878
  - steps: 4341760
    learning_rate: 0.00014542293502017856
    ep_rew_mean: 360.3638
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4358144
    learning_rate: 0.00014408490096684545
    ep_rew_mean: 356.0449
    ep_len_mean: 197.69
    success_rate: 0.9859
  - steps: 4374528
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 350.3012
    ep_len_mean: 195.72
    success_rate: 0.9765
  - steps: 4390912
    learning_rate: 0.00014140884741209447
    ep_rew_mean: 358.3287
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4407296
    learning_rate: 0.0001400708279106766
    ep_rew_mean: 357.3392
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4423680
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 351.7802
    ep_len_mean: 197.58
    success_rate: 0.9868
  - steps: 4440064
    learning_rate: 0.00013739477435592562
    ep_rew_mean: 350.7313
    ep_len_mean: 194.61
    success_rate: 0.9694
  - steps: 4456448
    learning_rate: 0.00013605674030259252
    ep_rew_mean: 356.6467
    ep_len_mean: 197.53
    success_rate: 0.9867
  - steps: 4472832
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 359.3768
    ep_len_mean: 200.0
    success_rate: 0.9873
  - steps: 4489216
    learning_rate: 0.00013338068674784154
    ep_rew_mean: 356.7927
    ep_len_mean: 198.03
    success_rate: 0.9894
  - steps: 4505600
    learning_rate: 0.00013204266724642366
    ep_rew_mean: 358.1732
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4521984
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 349.6619
    ep_len_mean: 195.64
    success_rate: 0.975
  - steps: 4538368
    learning_rate: 0.00012936661369167268
    ep_rew_mean: 353.371
    ep_len_mean: 195.95
    success_rate: 0.9773
  - steps: 4554752
    learning_rate: 0.00012802857963833958
    ep_rew_mean: 361.5816
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4571136
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 359.2
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4587520
    learning_rate: 0.0001253525260835886
    ep_rew_mean: 361.0652
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4603904
    learning_rate: 0.00012401450658217072
    ep_rew_mean: 358.4254
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4620288
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 350.8633
    ep_len_mean: 195.05
    success_rate: 0.9733
  - steps: 4636672
    learning_rate: 0.00012133845302741975
    ep_rew_mean: 360.3745
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4653056
    learning_rate: 0.00012000042625004426
    ep_rew_mean: 360.7835
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4669440
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 354.1008
    ep_len_mean: 197.23
    success_rate: 0.9859
  - steps: 4685824
    learning_rate: 0.00011732437269529328
    ep_rew_mean: 357.7105
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4702208
    learning_rate: 0.00011598634591791779
    ep_rew_mean: 360.7423
    ep_len_mean: 200.0
    success_rate: 0.9895
  - steps: 4718592
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 358.0755
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4734976
    learning_rate: 0.00011331029236316681
    ep_rew_mean: 355.3318
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4751360
    learning_rate: 0.00011197226558579132
    ep_rew_mean: 356.7564
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4767744
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 359.4975
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4784128
    learning_rate: 0.00010929621203104034
    ep_rew_mean: 349.8628
    ep_len_mean: 195.84
    success_rate: 0.9756
  - steps: 4800512
    learning_rate: 0.00010795818525366485
    ep_rew_mean: 359.739
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4816896
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 358.5266
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4833280
    learning_rate: 0.00010528213169891387
    ep_rew_mean: 361.5538
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4849664
    learning_rate: 0.00010394410492153838
    ep_rew_mean: 350.654
    ep_len_mean: 196.51
    success_rate: 0.9802
  - steps: 4866048
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 350.7221
    ep_len_mean: 197.38
    success_rate: 0.9861
  - steps: 4882432
    learning_rate: 0.0001012680513667874
    ep_rew_mean: 353.086
    ep_len_mean: 197.82
    success_rate: 0.9875
  - steps: 4898816
    learning_rate: 9.993002458941191e-05
    ep_rew_mean: 354.8939
    ep_len_mean: 198.23
    success_rate: 0.9897
  - steps: 4915200
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 361.9501
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4931584
    learning_rate: 9.725397103466094e-05
    ep_rew_mean: 355.3834
    ep_len_mean: 197.65
    success_rate: 0.987
  - steps: 4947968
    learning_rate: 9.591594425728545e-05
    ep_rew_mean: 361.5415
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 4964352
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 353.7931
    ep_len_mean: 197.91
    success_rate: 0.9878
  - steps: 4980736
    learning_rate: 9.323989070253447e-05
    ep_rew_mean: 353.7768
    ep_len_mean: 197.75
    success_rate: 0.987
  - steps: 4997120
    learning_rate: 9.190186392515898e-05
    ep_rew_mean: 360.8748
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5013504
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 353.8199
    ep_len_mean: 198.01
    success_rate: 0.9884
  - steps: 5029888
    learning_rate: 8.9225810370408e-05
    ep_rew_mean: 356.7777
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5046272
    learning_rate: 8.788778359303251e-05
    ep_rew_mean: 355.6242
    ep_len_mean: 197.94
    success_rate: 0.9773
  - steps: 5062656
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 351.5226
    ep_len_mean: 196.14
    success_rate: 0.9783
  - steps: 5079040
    learning_rate: 8.521173003828153e-05
    ep_rew_mean: 358.8159
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5095424
    learning_rate: 8.387370326090604e-05
    ep_rew_mean: 361.1047
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5111808
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 355.8468
    ep_len_mean: 198.07
    success_rate: 0.9896
  - steps: 5128192
    learning_rate: 8.119764970615506e-05
    ep_rew_mean: 356.1959
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5144576
    learning_rate: 7.985963020473719e-05
    ep_rew_mean: 360.9605
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5160960
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 354.7978
    ep_len_mean: 198.28
    success_rate: 0.9898
  - steps: 5177344
    learning_rate: 7.718357664998621e-05
    ep_rew_mean: 360.7532
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5193728
    learning_rate: 7.584554987261072e-05
    ep_rew_mean: 360.7829
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5210112
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 359.946
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5226496
    learning_rate: 7.316949631785974e-05
    ep_rew_mean: 354.298
    ep_len_mean: 197.41
    success_rate: 0.9859
  - steps: 5242880
    learning_rate: 7.183146954048425e-05
    ep_rew_mean: 353.1312
    ep_len_mean: 197.62
    success_rate: 0.9865
  - steps: 5259264
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 361.5036
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5275648
    learning_rate: 6.915541598573327e-05
    ep_rew_mean: 361.9328
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5292032
    learning_rate: 6.781738920835778e-05
    ep_rew_mean: 361.1094
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5308416
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 353.903
    ep_len_mean: 196.68
    success_rate: 0.9697
  - steps: 5324800
    learning_rate: 6.51413356536068e-05
    ep_rew_mean: 360.546
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5341184
    learning_rate: 6.380330887623131e-05
    ep_rew_mean: 354.7654
    ep_len_mean: 198.17
    success_rate: 0.987
  - steps: 5357568
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 357.9459
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5373952
    learning_rate: 6.112725532148033e-05
    ep_rew_mean: 351.8826
    ep_len_mean: 195.65
    success_rate: 0.9756
  - steps: 5390336
    learning_rate: 5.978922490612604e-05
    ep_rew_mean: 361.4691
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5406720
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 360.4959
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5423104
    learning_rate: 5.7113174989353865e-05
    ep_rew_mean: 358.8301
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5439488
    learning_rate: 5.5775148211978376e-05
    ep_rew_mean: 345.3331
    ep_len_mean: 193.19
    success_rate: 0.9615
  - steps: 5455872
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 350.7917
    ep_len_mean: 196.07
    success_rate: 0.9773
  - steps: 5472256
    learning_rate: 5.30990946572274e-05
    ep_rew_mean: 355.318
    ep_len_mean: 198.04
    success_rate: 0.9888
  - steps: 5488640
    learning_rate: 5.176106787985191e-05
    ep_rew_mean: 351.7928
    ep_len_mean: 195.03
    success_rate: 0.9733
  - steps: 5505024
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 353.8211
    ep_len_mean: 197.98
    success_rate: 0.988
  - steps: 5521408
    learning_rate: 4.908501432510093e-05
    ep_rew_mean: 360.8908
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5537792
    learning_rate: 4.774698754772544e-05
    ep_rew_mean: 351.1089
    ep_len_mean: 197.55
    success_rate: 0.9855
  - steps: 5554176
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 357.448
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5570560
    learning_rate: 4.507093399297446e-05
    ep_rew_mean: 355.4827
    ep_len_mean: 198.21
    success_rate: 0.9899
  - steps: 5586944
    learning_rate: 4.373290721559897e-05
    ep_rew_mean: 360.2662
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5603328
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 358.448
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5619712
    learning_rate: 4.105685366084799e-05
    ep_rew_mean: 360.8855
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5636096
    learning_rate: 3.97188268834725e-05
    ep_rew_mean: 359.7535
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5652480
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 354.8405
    ep_len_mean: 197.53
    success_rate: 0.9867
  - steps: 5668864
    learning_rate: 3.704277332872152e-05
    ep_rew_mean: 360.1954
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5685248
    learning_rate: 3.5704746551346034e-05
    ep_rew_mean: 358.5513
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5701632
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 358.8729
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5718016
    learning_rate: 3.3028692996595055e-05
    ep_rew_mean: 358.1872
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5734400
    learning_rate: 3.1690666219219565e-05
    ep_rew_mean: 345.8687
    ep_len_mean: 195.0
    success_rate: 0.9726
  - steps: 5750784
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 362.6361
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5767168
    learning_rate: 2.9014612664468586e-05
    ep_rew_mean: 356.3823
    ep_len_mean: 197.97
    success_rate: 0.9889
  - steps: 5783552
    learning_rate: 2.7676585887093097e-05
    ep_rew_mean: 361.9699
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5799936
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 359.7112
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5816320
    learning_rate: 2.500053415133152e-05
    ep_rew_mean: 351.609
    ep_len_mean: 195.84
    success_rate: 0.9773
  - steps: 5832704
    learning_rate: 2.3662507373956032e-05
    ep_rew_mean: 359.8376
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5849088
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 351.7722
    ep_len_mean: 195.45
    success_rate: 0.9737
  - steps: 5865472
    learning_rate: 2.0986453819205053e-05
    ep_rew_mean: 352.7891
    ep_len_mean: 197.89
    success_rate: 0.9886
  - steps: 5881856
    learning_rate: 1.9648427041829564e-05
    ep_rew_mean: 356.4321
    ep_len_mean: 198.01
    success_rate: 0.9889
  - steps: 5898240
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 359.1482
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5914624
    learning_rate: 1.6972373487078585e-05
    ep_rew_mean: 360.0908
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5931008
    learning_rate: 1.5634346709703095e-05
    ep_rew_mean: 358.9663
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5947392
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 346.2891
    ep_len_mean: 192.83
    success_rate: 0.9571
  - steps: 5963776
    learning_rate: 1.2958293154952116e-05
    ep_rew_mean: 357.3443
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5980160
    learning_rate: 1.1620266377576627e-05
    ep_rew_mean: 361.7395
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5996544
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 359.6598
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 6012928
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 359.7435
    ep_len_mean: 200.0
    success_rate: 1.0
  criterion_met_at_steps: 1605632
  criterion_eval_seconds: 35.04
  train_seconds_without_eval: 175.86
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 6.07
    timesteps: 212992
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 11.07
    timesteps: 409600
  - success:
      nominal: 0.0859375
      wind2: 0.0703125
    passed: false
    train_seconds: 16.79
    timesteps: 606208
  - success:
      nominal: 0.1875
      wind2: 0.296875
    passed: false
    train_seconds: 22.7
    timesteps: 802816
  - success:
      nominal: 0.91796875
      wind2: 0.81640625
    passed: false
    train_seconds: 29.02
    timesteps: 1015808
  - success:
      nominal: 1.0
      wind2: 0.87109375
    passed: false
    train_seconds: 37.64
    timesteps: 1212416
  - success:
      nominal: 1.0
      wind2: 0.9375
    passed: false
    train_seconds: 44.2
    timesteps: 1409024
  - success:
      nominal: 1.0
      wind2: 0.99609375
    passed: true
    confirm:
      nominal: 1.0
      wind2: 0.999
    train_seconds: 50.23
    timesteps: 1605632
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 55.78
    timesteps: 1802240
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 62.22
    timesteps: 2015232
  - success:
      nominal: 1.0
      wind2: 0.9765625
    passed: false
    train_seconds: 67.9
    timesteps: 2211840
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 73.28
    timesteps: 2408448
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 78.83
    timesteps: 2605056
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 84.33
    timesteps: 2801664
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 90.64
    timesteps: 3014656
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 96.64
    timesteps: 3211264
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 101.95
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 107.71
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 112.91
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 118.91
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 124.49
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 130.17
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 135.62
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 140.95
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 146.93
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 152.91
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 158.8
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 164.6
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 170.59
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 175.86
    timesteps: 6012928
