timesteps: 6000000
num_envs: 256
checkpoint_every: 500000
env:
  task: hover
  domain_randomization:
    mass: 0.4
    k2: 0.4
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
  wind_speed:
  - 0.0
  - 12.0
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
  - 18
  init_pos_range: 2.0
  init_tilt_deg: 60.0
  init_vel_range: 2.0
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
name: hover_ctbr
run:
  args:
    task: hov_m40
    timesteps: null
    seed: 2
    num_envs: null
    out: /tmp/h/runs/hM2
    torch_threads: null
    env_threads: null
    checkpoint_every: null
    stop_on_criterion: false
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
  env_steps: 6012928
  wall_seconds: 318.59
  env_steps_per_second: 18873.5
  rollout_seconds: 27.98
  update_seconds: 194.34
  history:
  - steps: 16384
    learning_rate: 0.0004986619460396469
    ep_rew_mean: -23.4094
    ep_len_mean: 22.18
    success_rate: 0.0
  - steps: 32768
    learning_rate: 0.000497323926538229
    ep_rew_mean: -25.0804
    ep_len_mean: 25.62
    success_rate: 0.0
  - steps: 49152
    learning_rate: 0.0004959859070368111
    ep_rew_mean: -25.6112
    ep_len_mean: 25.47
    success_rate: 0.0
  - steps: 65536
    learning_rate: 0.0004946478875353932
    ep_rew_mean: -23.9949
    ep_len_mean: 25.03
    success_rate: 0.0
  - steps: 81920
    learning_rate: 0.0004933098680339754
    ep_rew_mean: -25.7085
    ep_len_mean: 25.21
    success_rate: 0.0
  - steps: 98304
    learning_rate: 0.0004919718485325575
    ep_rew_mean: -25.3806
    ep_len_mean: 25.29
    success_rate: 0.0
  - steps: 114688
    learning_rate: 0.0004906338290311396
    ep_rew_mean: -25.6287
    ep_len_mean: 25.72
    success_rate: 0.0
  - steps: 131072
    learning_rate: 0.0004892958095297217
    ep_rew_mean: -26.0622
    ep_len_mean: 25.97
    success_rate: 0.0
  - steps: 147456
    learning_rate: 0.0004879577609244734
    ep_rew_mean: -26.1602
    ep_len_mean: 26.06
    success_rate: 0.0
  - steps: 163840
    learning_rate: 0.00048661974142305553
    ep_rew_mean: -25.6505
    ep_len_mean: 26.84
    success_rate: 0.0
  - steps: 180224
    learning_rate: 0.0004852816928178072
    ep_rew_mean: -25.4499
    ep_len_mean: 25.48
    success_rate: 0.0
  - steps: 196608
    learning_rate: 0.0004839436733163893
    ep_rew_mean: -25.9696
    ep_len_mean: 26.48
    success_rate: 0.0
  - steps: 212992
    learning_rate: 0.00048260565381497145
    ep_rew_mean: -26.8058
    ep_len_mean: 27.52
    success_rate: 0.0
  - steps: 229376
    learning_rate: 0.00048126763431355357
    ep_rew_mean: -25.2784
    ep_len_mean: 26.6
    success_rate: 0.0
  - steps: 245760
    learning_rate: 0.00047992958570830524
    ep_rew_mean: -26.5704
    ep_len_mean: 28.05
    success_rate: 0.0
  - steps: 262144
    learning_rate: 0.00047859156620688736
    ep_rew_mean: -25.7431
    ep_len_mean: 27.43
    success_rate: 0.0
  - steps: 278528
    learning_rate: 0.0004772535467054695
    ep_rew_mean: -26.5306
    ep_len_mean: 28.42
    success_rate: 0.0
  - steps: 294912
    learning_rate: 0.0004759155272040516
    ep_rew_mean: -26.8208
    ep_len_mean: 29.27
    success_rate: 0.0
  - steps: 311296
    learning_rate: 0.00047457750770263374
    ep_rew_mean: -26.4738
    ep_len_mean: 30.3
    success_rate: 0.0
  - steps: 327680
    learning_rate: 0.0004732394590973854
    ep_rew_mean: -25.1443
    ep_len_mean: 29.49
    success_rate: 0.0
  - steps: 344064
    learning_rate: 0.00047190143959596753
    ep_rew_mean: -26.1552
    ep_len_mean: 31.95
    success_rate: 0.0
  - steps: 360448
    learning_rate: 0.00047056342009454966
    ep_rew_mean: -25.859
    ep_len_mean: 32.63
    success_rate: 0.0
  - steps: 376832
    learning_rate: 0.0004692254005931318
    ep_rew_mean: -27.3427
    ep_len_mean: 34.12
    success_rate: 0.0
  - steps: 393216
    learning_rate: 0.00046788735198788345
    ep_rew_mean: -26.3445
    ep_len_mean: 33.96
    success_rate: 0.0
  - steps: 409600
    learning_rate: 0.0004665493324864656
    ep_rew_mean: -25.2291
    ep_len_mean: 34.62
    success_rate: 0.0
  - steps: 425984
    learning_rate: 0.0004652113129850477
    ep_rew_mean: -24.4086
    ep_len_mean: 36.53
    success_rate: 0.0
  - steps: 442368
    learning_rate: 0.0004638732934836298
    ep_rew_mean: -21.6044
    ep_len_mean: 36.99
    success_rate: 0.0
  - steps: 458752
    learning_rate: 0.0004625352448783815
    ep_rew_mean: -23.7313
    ep_len_mean: 42.2
    success_rate: 0.0
  - steps: 475136
    learning_rate: 0.0004611972253769636
    ep_rew_mean: -20.0332
    ep_len_mean: 41.81
    success_rate: 0.0
  - steps: 491520
    learning_rate: 0.00045985920587554574
    ep_rew_mean: -16.6825
    ep_len_mean: 47.58
    success_rate: 0.0
  - steps: 507904
    learning_rate: 0.00045852118637412786
    ep_rew_mean: -9.5163
    ep_len_mean: 43.42
    success_rate: 0.0
  - steps: 524288
    learning_rate: 0.00045718313776887953
    ep_rew_mean: -3.1278
    ep_len_mean: 55.03
    success_rate: 0.0
  - steps: 540672
    learning_rate: 0.00045584511826746166
    ep_rew_mean: 6.8748
    ep_len_mean: 56.69
    success_rate: 0.0
  - steps: 557056
    learning_rate: 0.0004545070987660438
    ep_rew_mean: 16.3798
    ep_len_mean: 64.59
    success_rate: 0.0
  - steps: 573440
    learning_rate: 0.0004531690792646259
    ep_rew_mean: 33.0044
    ep_len_mean: 71.37
    success_rate: 0.0048
  - steps: 589824
    learning_rate: 0.0004518310306593776
    ep_rew_mean: 46.1997
    ep_len_mean: 83.3
    success_rate: 0.0
  - steps: 606208
    learning_rate: 0.0004504930111579597
    ep_rew_mean: 49.4158
    ep_len_mean: 83.27
    success_rate: 0.0055
  - steps: 622592
    learning_rate: 0.0004491549916565418
    ep_rew_mean: 73.1763
    ep_len_mean: 88.56
    success_rate: 0.0167
  - steps: 638976
    learning_rate: 0.00044781697215512395
    ep_rew_mean: 87.6439
    ep_len_mean: 95.66
    success_rate: 0.0424
  - steps: 655360
    learning_rate: 0.0004464789235498756
    ep_rew_mean: 84.9225
    ep_len_mean: 97.98
    success_rate: 0.0311
  - steps: 671744
    learning_rate: 0.00044514090404845774
    ep_rew_mean: 109.5131
    ep_len_mean: 105.82
    success_rate: 0.0323
  - steps: 688128
    learning_rate: 0.00044380288454703987
    ep_rew_mean: 107.5508
    ep_len_mean: 102.89
    success_rate: 0.0495
  - steps: 704512
    learning_rate: 0.000442464865045622
    ep_rew_mean: 83.5525
    ep_len_mean: 89.08
    success_rate: 0.0559
  - steps: 720896
    learning_rate: 0.00044112681644037366
    ep_rew_mean: 113.3208
    ep_len_mean: 107.12
    success_rate: 0.0952
  - steps: 737280
    learning_rate: 0.0004397887969389558
    ep_rew_mean: 144.8735
    ep_len_mean: 119.26
    success_rate: 0.129
  - steps: 753664
    learning_rate: 0.0004384507774375379
    ep_rew_mean: 169.1682
    ep_len_mean: 135.62
    success_rate: 0.1719
  - steps: 770048
    learning_rate: 0.00043711275793612003
    ep_rew_mean: 153.6968
    ep_len_mean: 124.29
    success_rate: 0.1955
  - steps: 786432
    learning_rate: 0.0004357747093308717
    ep_rew_mean: 156.0545
    ep_len_mean: 124.09
    success_rate: 0.2077
  - steps: 802816
    learning_rate: 0.0004344366898294538
    ep_rew_mean: 155.9983
    ep_len_mean: 119.6
    success_rate: 0.2239
  - steps: 819200
    learning_rate: 0.00043309867032803595
    ep_rew_mean: 183.1713
    ep_len_mean: 139.26
    success_rate: 0.2605
  - steps: 835584
    learning_rate: 0.0004317606508266181
    ep_rew_mean: 166.3658
    ep_len_mean: 126.46
    success_rate: 0.2605
  - steps: 851968
    learning_rate: 0.00043042260222136974
    ep_rew_mean: 191.0241
    ep_len_mean: 140.46
    success_rate: 0.3362
  - steps: 868352
    learning_rate: 0.00042908458271995187
    ep_rew_mean: 185.1489
    ep_len_mean: 134.43
    success_rate: 0.3083
  - steps: 884736
    learning_rate: 0.000427746563218534
    ep_rew_mean: 194.8172
    ep_len_mean: 140.09
    success_rate: 0.4074
  - steps: 901120
    learning_rate: 0.0004264085437171161
    ep_rew_mean: 203.9922
    ep_len_mean: 143.72
    success_rate: 0.3426
  - steps: 917504
    learning_rate: 0.0004250704951118678
    ep_rew_mean: 214.7497
    ep_len_mean: 150.78
    success_rate: 0.4
  - steps: 933888
    learning_rate: 0.0004237324756104499
    ep_rew_mean: 197.8335
    ep_len_mean: 138.39
    success_rate: 0.4454
  - steps: 950272
    learning_rate: 0.00042239445610903203
    ep_rew_mean: 218.2822
    ep_len_mean: 146.51
    success_rate: 0.4412
  - steps: 966656
    learning_rate: 0.00042105643660761416
    ep_rew_mean: 232.6871
    ep_len_mean: 157.21
    success_rate: 0.4272
  - steps: 983040
    learning_rate: 0.00041971838800236583
    ep_rew_mean: 233.1884
    ep_len_mean: 155.31
    success_rate: 0.5641
  - steps: 999424
    learning_rate: 0.00041838036850094795
    ep_rew_mean: 221.7585
    ep_len_mean: 149.53
    success_rate: 0.4757
  - steps: 1015808
    learning_rate: 0.0004170423489995301
    ep_rew_mean: 255.7626
    ep_len_mean: 164.42
    success_rate: 0.5368
  - steps: 1032192
    learning_rate: 0.0004157043294981122
    ep_rew_mean: 247.7521
    ep_len_mean: 162.33
    success_rate: 0.5472
  - steps: 1048576
    learning_rate: 0.00041436628089286387
    ep_rew_mean: 226.0879
    ep_len_mean: 148.26
    success_rate: 0.5042
  - steps: 1064960
    learning_rate: 0.000413028261391446
    ep_rew_mean: 231.1956
    ep_len_mean: 151.35
    success_rate: 0.5882
  - steps: 1081344
    learning_rate: 0.0004116902418900281
    ep_rew_mean: 232.0453
    ep_len_mean: 152.59
    success_rate: 0.5938
  - steps: 1097728
    learning_rate: 0.00041035222238861024
    ep_rew_mean: 241.2483
    ep_len_mean: 156.01
    success_rate: 0.5982
  - steps: 1114112
    learning_rate: 0.0004090141737833619
    ep_rew_mean: 265.1241
    ep_len_mean: 167.86
    success_rate: 0.6392
  - steps: 1130496
    learning_rate: 0.00040767615428194404
    ep_rew_mean: 284.179
    ep_len_mean: 178.26
    success_rate: 0.6742
  - steps: 1146880
    learning_rate: 0.00040633813478052616
    ep_rew_mean: 286.2666
    ep_len_mean: 176.58
    success_rate: 0.7143
  - steps: 1163264
    learning_rate: 0.0004050001152791083
    ep_rew_mean: 272.9265
    ep_len_mean: 170.82
    success_rate: 0.7327
  - steps: 1179648
    learning_rate: 0.00040366206667385995
    ep_rew_mean: 266.1919
    ep_len_mean: 166.79
    success_rate: 0.6907
  - steps: 1196032
    learning_rate: 0.0004023240471724421
    ep_rew_mean: 264.2196
    ep_len_mean: 166.33
    success_rate: 0.7312
  - steps: 1212416
    learning_rate: 0.0004009860276710242
    ep_rew_mean: 286.9776
    ep_len_mean: 178.66
    success_rate: 0.7273
  - steps: 1228800
    learning_rate: 0.00039964800816960633
    ep_rew_mean: 271.4148
    ep_len_mean: 168.68
    success_rate: 0.7579
  - steps: 1245184
    learning_rate: 0.000398309959564358
    ep_rew_mean: 284.1211
    ep_len_mean: 174.66
    success_rate: 0.7283
  - steps: 1261568
    learning_rate: 0.0003969719400629401
    ep_rew_mean: 262.0062
    ep_len_mean: 163.31
    success_rate: 0.6796
  - steps: 1277952
    learning_rate: 0.00039563392056152225
    ep_rew_mean: 292.0635
    ep_len_mean: 176.74
    success_rate: 0.7609
  - steps: 1294336
    learning_rate: 0.00039429590106010437
    ep_rew_mean: 285.834
    ep_len_mean: 174.27
    success_rate: 0.7684
  - steps: 1310720
    learning_rate: 0.00039295785245485604
    ep_rew_mean: 272.4717
    ep_len_mean: 168.5
    success_rate: 0.7282
  - steps: 1327104
    learning_rate: 0.00039161983295343816
    ep_rew_mean: 258.0878
    ep_len_mean: 160.61
    success_rate: 0.6778
  - steps: 1343488
    learning_rate: 0.0003902818134520203
    ep_rew_mean: 266.5294
    ep_len_mean: 163.06
    success_rate: 0.7426
  - steps: 1359872
    learning_rate: 0.0003889437939506024
    ep_rew_mean: 268.3066
    ep_len_mean: 165.45
    success_rate: 0.7282
  - steps: 1376256
    learning_rate: 0.00038760577444918454
    ep_rew_mean: 261.1957
    ep_len_mean: 162.28
    success_rate: 0.74
  - steps: 1392640
    learning_rate: 0.0003862677258439362
    ep_rew_mean: 275.23
    ep_len_mean: 166.81
    success_rate: 0.7917
  - steps: 1409024
    learning_rate: 0.00038492970634251833
    ep_rew_mean: 289.0514
    ep_len_mean: 173.75
    success_rate: 0.8105
  - steps: 1425408
    learning_rate: 0.00038359168684110045
    ep_rew_mean: 279.9266
    ep_len_mean: 169.17
    success_rate: 0.7573
  - steps: 1441792
    learning_rate: 0.0003822536673396826
    ep_rew_mean: 305.2363
    ep_len_mean: 183.87
    success_rate: 0.8023
  - steps: 1458176
    learning_rate: 0.00038091561873443425
    ep_rew_mean: 269.0754
    ep_len_mean: 163.32
    success_rate: 0.7576
  - steps: 1474560
    learning_rate: 0.00037957759923301637
    ep_rew_mean: 278.9104
    ep_len_mean: 170.43
    success_rate: 0.7692
  - steps: 1490944
    learning_rate: 0.0003782395797315985
    ep_rew_mean: 297.8726
    ep_len_mean: 177.56
    success_rate: 0.8276
  - steps: 1507328
    learning_rate: 0.0003769015602301806
    ep_rew_mean: 261.9571
    ep_len_mean: 161.31
    success_rate: 0.7234
  - steps: 1523712
    learning_rate: 0.0003755635116249323
    ep_rew_mean: 302.0691
    ep_len_mean: 180.82
    success_rate: 0.8235
  - steps: 1540096
    learning_rate: 0.0003742254921235144
    ep_rew_mean: 299.8614
    ep_len_mean: 177.69
    success_rate: 0.8539
  - steps: 1556480
    learning_rate: 0.00037288747262209654
    ep_rew_mean: 298.7779
    ep_len_mean: 176.21
    success_rate: 0.8148
  - steps: 1572864
    learning_rate: 0.00037154945312067866
    ep_rew_mean: 320.627
    ep_len_mean: 189.31
    success_rate: 0.9109
  - steps: 1589248
    learning_rate: 0.00037021140451543033
    ep_rew_mean: 293.7066
    ep_len_mean: 177.24
    success_rate: 0.8409
  - steps: 1605632
    learning_rate: 0.00036887338501401246
    ep_rew_mean: 289.9241
    ep_len_mean: 173.33
    success_rate: 0.8025
  - steps: 1622016
    learning_rate: 0.0003675353655125946
    ep_rew_mean: 311.4917
    ep_len_mean: 184.47
    success_rate: 0.835
  - steps: 1638400
    learning_rate: 0.0003661973460111767
    ep_rew_mean: 313.5369
    ep_len_mean: 183.43
    success_rate: 0.8851
  - steps: 1654784
    learning_rate: 0.0003648592974059284
    ep_rew_mean: 297.7043
    ep_len_mean: 177.06
    success_rate: 0.8395
  - steps: 1671168
    learning_rate: 0.0003635212779045105
    ep_rew_mean: 323.7527
    ep_len_mean: 189.11
    success_rate: 0.9192
  - steps: 1687552
    learning_rate: 0.0003621832584030926
    ep_rew_mean: 297.4326
    ep_len_mean: 176.05
    success_rate: 0.8247
  - steps: 1703936
    learning_rate: 0.00036084523890167475
    ep_rew_mean: 285.6782
    ep_len_mean: 170.82
    success_rate: 0.7945
  - steps: 1720320
    learning_rate: 0.0003595071902964264
    ep_rew_mean: 293.9483
    ep_len_mean: 172.79
    success_rate: 0.8087
  - steps: 1736704
    learning_rate: 0.00035816917079500854
    ep_rew_mean: 301.2441
    ep_len_mean: 178.1
    success_rate: 0.8804
  - steps: 1753088
    learning_rate: 0.00035683115129359066
    ep_rew_mean: 288.2901
    ep_len_mean: 173.49
    success_rate: 0.7875
  - steps: 1769472
    learning_rate: 0.0003554931317921728
    ep_rew_mean: 321.9203
    ep_len_mean: 187.55
    success_rate: 0.902
  - steps: 1785856
    learning_rate: 0.00035415508318692446
    ep_rew_mean: 317.7253
    ep_len_mean: 184.9
    success_rate: 0.8929
  - steps: 1802240
    learning_rate: 0.0003528170636855066
    ep_rew_mean: 294.4338
    ep_len_mean: 174.37
    success_rate: 0.8352
  - steps: 1818624
    learning_rate: 0.0003514790441840887
    ep_rew_mean: 314.743
    ep_len_mean: 182.19
    success_rate: 0.8556
  - steps: 1835008
    learning_rate: 0.00035014102468267083
    ep_rew_mean: 318.2472
    ep_len_mean: 186.19
    success_rate: 0.8901
  - steps: 1851392
    learning_rate: 0.0003488029760774225
    ep_rew_mean: 309.1487
    ep_len_mean: 181.12
    success_rate: 0.8721
  - steps: 1867776
    learning_rate: 0.0003474649565760046
    ep_rew_mean: 319.3423
    ep_len_mean: 186.09
    success_rate: 0.9121
  - steps: 1884160
    learning_rate: 0.00034612693707458675
    ep_rew_mean: 295.5745
    ep_len_mean: 173.54
    success_rate: 0.83
  - steps: 1900544
    learning_rate: 0.0003447889175731689
    ep_rew_mean: 294.4341
    ep_len_mean: 172.98
    success_rate: 0.8256
  - steps: 1916928
    learning_rate: 0.00034345086896792054
    ep_rew_mean: 306.8015
    ep_len_mean: 178.26
    success_rate: 0.8315
  - steps: 1933312
    learning_rate: 0.00034211284946650267
    ep_rew_mean: 307.0041
    ep_len_mean: 179.41
    success_rate: 0.8571
  - steps: 1949696
    learning_rate: 0.0003407748299650848
    ep_rew_mean: 325.5195
    ep_len_mean: 186.95
    success_rate: 0.9012
  - steps: 1966080
    learning_rate: 0.0003394368104636669
    ep_rew_mean: 308.3059
    ep_len_mean: 179.26
    success_rate: 0.8718
  - steps: 1982464
    learning_rate: 0.0003380987618584186
    ep_rew_mean: 317.9569
    ep_len_mean: 183.62
    success_rate: 0.8727
  - steps: 1998848
    learning_rate: 0.0003367607423570007
    ep_rew_mean: 308.9067
    ep_len_mean: 179.38
    success_rate: 0.8864
  - steps: 2015232
    learning_rate: 0.00033542272285558283
    ep_rew_mean: 316.4262
    ep_len_mean: 181.72
    success_rate: 0.8696
  - steps: 2031616
    learning_rate: 0.00033408470335416496
    ep_rew_mean: 305.9808
    ep_len_mean: 180.13
    success_rate: 0.8276
  - steps: 2048000
    learning_rate: 0.0003327466547489166
    ep_rew_mean: 300.9199
    ep_len_mean: 176.48
    success_rate: 0.8111
  - steps: 2064384
    learning_rate: 0.00033140863524749875
    ep_rew_mean: 307.2569
    ep_len_mean: 180.74
    success_rate: 0.863
  - steps: 2080768
    learning_rate: 0.0003300706157460809
    ep_rew_mean: 343.5589
    ep_len_mean: 196.29
    success_rate: 0.9697
  - steps: 2097152
    learning_rate: 0.000328732596244663
    ep_rew_mean: 303.0147
    ep_len_mean: 177.85
    success_rate: 0.8409
  - steps: 2113536
    learning_rate: 0.00032739454763941467
    ep_rew_mean: 311.285
    ep_len_mean: 180.37
    success_rate: 0.878
  - steps: 2129920
    learning_rate: 0.0003260565281379968
    ep_rew_mean: 311.2908
    ep_len_mean: 181.89
    success_rate: 0.8788
  - steps: 2146304
    learning_rate: 0.0003247185086365789
    ep_rew_mean: 304.6954
    ep_len_mean: 177.39
    success_rate: 0.8632
  - steps: 2162688
    learning_rate: 0.00032338048913516104
    ep_rew_mean: 310.3322
    ep_len_mean: 179.03
    success_rate: 0.8718
  - steps: 2179072
    learning_rate: 0.0003220424405299127
    ep_rew_mean: 325.1149
    ep_len_mean: 187.11
    success_rate: 0.9072
  - steps: 2195456
    learning_rate: 0.00032070442102849483
    ep_rew_mean: 309.9439
    ep_len_mean: 180.9
    success_rate: 0.8854
  - steps: 2211840
    learning_rate: 0.00031936640152707696
    ep_rew_mean: 308.7304
    ep_len_mean: 178.01
    success_rate: 0.8642
  - steps: 2228224
    learning_rate: 0.0003180283820256591
    ep_rew_mean: 324.0649
    ep_len_mean: 187.62
    success_rate: 0.8851
  - steps: 2244608
    learning_rate: 0.00031669033342041075
    ep_rew_mean: 325.6292
    ep_len_mean: 187.24
    success_rate: 0.9
  - steps: 2260992
    learning_rate: 0.0003153523139189929
    ep_rew_mean: 327.5241
    ep_len_mean: 189.15
    success_rate: 0.939
  - steps: 2277376
    learning_rate: 0.000314014294417575
    ep_rew_mean: 309.3665
    ep_len_mean: 179.6
    success_rate: 0.8846
  - steps: 2293760
    learning_rate: 0.0003126762749161571
    ep_rew_mean: 322.3818
    ep_len_mean: 185.21
    success_rate: 0.9167
  - steps: 2310144
    learning_rate: 0.0003113382263109088
    ep_rew_mean: 301.8234
    ep_len_mean: 176.19
    success_rate: 0.8452
  - steps: 2326528
    learning_rate: 0.0003100002068094909
    ep_rew_mean: 312.029
    ep_len_mean: 180.55
    success_rate: 0.8904
  - steps: 2342912
    learning_rate: 0.00030866218730807304
    ep_rew_mean: 323.0059
    ep_len_mean: 186.77
    success_rate: 0.9
  - steps: 2359296
    learning_rate: 0.00030732416780665517
    ep_rew_mean: 304.6526
    ep_len_mean: 176.43
    success_rate: 0.8554
  - steps: 2375680
    learning_rate: 0.00030598611920140684
    ep_rew_mean: 329.585
    ep_len_mean: 188.63
    success_rate: 0.9359
  - steps: 2392064
    learning_rate: 0.00030464809969998896
    ep_rew_mean: 321.5754
    ep_len_mean: 186.18
    success_rate: 0.8922
  - steps: 2408448
    learning_rate: 0.0003033100801985711
    ep_rew_mean: 302.7261
    ep_len_mean: 176.32
    success_rate: 0.8557
  - steps: 2424832
    learning_rate: 0.0003019720606971532
    ep_rew_mean: 322.3725
    ep_len_mean: 185.74
    success_rate: 0.9178
  - steps: 2441216
    learning_rate: 0.00030063404119573534
    ep_rew_mean: 317.1088
    ep_len_mean: 183.51
    success_rate: 0.8878
  - steps: 2457600
    learning_rate: 0.000299295992590487
    ep_rew_mean: 319.2422
    ep_len_mean: 183.53
    success_rate: 0.9072
  - steps: 2473984
    learning_rate: 0.00029795797308906913
    ep_rew_mean: 302.4141
    ep_len_mean: 173.48
    success_rate: 0.8554
  - steps: 2490368
    learning_rate: 0.00029661995358765125
    ep_rew_mean: 328.4802
    ep_len_mean: 187.57
    success_rate: 0.9326
  - steps: 2506752
    learning_rate: 0.0002952819340862334
    ep_rew_mean: 329.9086
    ep_len_mean: 188.73
    success_rate: 0.9043
  - steps: 2523136
    learning_rate: 0.00029394388548098505
    ep_rew_mean: 295.9759
    ep_len_mean: 171.53
    success_rate: 0.8352
  - steps: 2539520
    learning_rate: 0.00029260586597956717
    ep_rew_mean: 333.798
    ep_len_mean: 191.78
    success_rate: 0.9294
  - steps: 2555904
    learning_rate: 0.0002912678464781493
    ep_rew_mean: 330.2705
    ep_len_mean: 188.74
    success_rate: 0.914
  - steps: 2572288
    learning_rate: 0.0002899298269767314
    ep_rew_mean: 299.2755
    ep_len_mean: 173.41
    success_rate: 0.8025
  - steps: 2588672
    learning_rate: 0.0002885917783714831
    ep_rew_mean: 329.6533
    ep_len_mean: 188.83
    success_rate: 0.9368
  - steps: 2605056
    learning_rate: 0.0002872537588700652
    ep_rew_mean: 318.2723
    ep_len_mean: 184.03
    success_rate: 0.8778
  - steps: 2621440
    learning_rate: 0.00028591573936864734
    ep_rew_mean: 319.0068
    ep_len_mean: 183.76
    success_rate: 0.9
  - steps: 2637824
    learning_rate: 0.00028457771986722946
    ep_rew_mean: 317.0244
    ep_len_mean: 182.32
    success_rate: 0.8817
  - steps: 2654208
    learning_rate: 0.00028323967126198113
    ep_rew_mean: 320.9555
    ep_len_mean: 184.9
    success_rate: 0.9062
  - steps: 2670592
    learning_rate: 0.00028190165176056325
    ep_rew_mean: 320.8534
    ep_len_mean: 182.95
    success_rate: 0.8721
  - steps: 2686976
    learning_rate: 0.0002805636322591454
    ep_rew_mean: 308.9008
    ep_len_mean: 178.49
    success_rate: 0.8675
  - steps: 2703360
    learning_rate: 0.0002792256127577275
    ep_rew_mean: 337.6431
    ep_len_mean: 192.3
    success_rate: 0.9457
  - steps: 2719744
    learning_rate: 0.00027788756415247917
    ep_rew_mean: 324.1658
    ep_len_mean: 186.11
    success_rate: 0.9205
  - steps: 2736128
    learning_rate: 0.0002765495446510613
    ep_rew_mean: 326.0481
    ep_len_mean: 185.86
    success_rate: 0.9103
  - steps: 2752512
    learning_rate: 0.0002752115251496434
    ep_rew_mean: 335.7988
    ep_len_mean: 192.04
    success_rate: 0.9451
  - steps: 2768896
    learning_rate: 0.00027387350564822555
    ep_rew_mean: 305.2739
    ep_len_mean: 178.03
    success_rate: 0.8646
  - steps: 2785280
    learning_rate: 0.0002725354570429772
    ep_rew_mean: 320.184
    ep_len_mean: 182.99
    success_rate: 0.8941
  - steps: 2801664
    learning_rate: 0.00027119743754155934
    ep_rew_mean: 348.2185
    ep_len_mean: 197.86
    success_rate: 0.988
  - steps: 2818048
    learning_rate: 0.00026985941804014146
    ep_rew_mean: 342.7624
    ep_len_mean: 194.07
    success_rate: 0.9551
  - steps: 2834432
    learning_rate: 0.0002685213985387236
    ep_rew_mean: 311.0878
    ep_len_mean: 181.01
    success_rate: 0.8706
  - steps: 2850816
    learning_rate: 0.00026718334993347526
    ep_rew_mean: 307.9931
    ep_len_mean: 179.09
    success_rate: 0.8737
  - steps: 2867200
    learning_rate: 0.0002658453304320574
    ep_rew_mean: 330.8872
    ep_len_mean: 188.59
    success_rate: 0.9158
  - steps: 2883584
    learning_rate: 0.0002645073109306395
    ep_rew_mean: 325.8951
    ep_len_mean: 186.21
    success_rate: 0.8961
  - steps: 2899968
    learning_rate: 0.00026316929142922163
    ep_rew_mean: 334.8399
    ep_len_mean: 190.55
    success_rate: 0.9479
  - steps: 2916352
    learning_rate: 0.0002618312428239733
    ep_rew_mean: 330.8138
    ep_len_mean: 188.9
    success_rate: 0.939
  - steps: 2932736
    learning_rate: 0.0002604932233225554
    ep_rew_mean: 316.2338
    ep_len_mean: 181.91
    success_rate: 0.8875
  - steps: 2949120
    learning_rate: 0.00025915520382113755
    ep_rew_mean: 329.681
    ep_len_mean: 187.93
    success_rate: 0.9231
  - steps: 2965504
    learning_rate: 0.00025781718431971967
    ep_rew_mean: 336.1974
    ep_len_mean: 191.22
    success_rate: 0.939
  - steps: 2981888
    learning_rate: 0.00025647913571447134
    ep_rew_mean: 320.6159
    ep_len_mean: 184.42
    success_rate: 0.8861
  - steps: 2998272
    learning_rate: 0.00025514111621305346
    ep_rew_mean: 336.6407
    ep_len_mean: 190.48
    success_rate: 0.9381
  - steps: 3014656
    learning_rate: 0.0002538030967116356
    ep_rew_mean: 315.1915
    ep_len_mean: 181.61
    success_rate: 0.875
  - steps: 3031040
    learning_rate: 0.0002524650772102177
    ep_rew_mean: 336.0409
    ep_len_mean: 191.29
    success_rate: 0.9494
  - steps: 3047424
    learning_rate: 0.0002511270286049694
    ep_rew_mean: 318.4976
    ep_len_mean: 182.12
    success_rate: 0.9
  - steps: 3063808
    learning_rate: 0.0002497890091035515
    ep_rew_mean: 333.2387
    ep_len_mean: 190.08
    success_rate: 0.9231
  - steps: 3080192
    learning_rate: 0.00024845098960213363
    ep_rew_mean: 334.5253
    ep_len_mean: 189.81
    success_rate: 0.9302
  - steps: 3096576
    learning_rate: 0.00024711297010071576
    ep_rew_mean: 339.566
    ep_len_mean: 193.06
    success_rate: 0.9481
  - steps: 3112960
    learning_rate: 0.0002457749214954674
    ep_rew_mean: 322.6841
    ep_len_mean: 184.97
    success_rate: 0.9167
  - steps: 3129344
    learning_rate: 0.00024443690199404955
    ep_rew_mean: 331.2241
    ep_len_mean: 189.78
    success_rate: 0.9302
  - steps: 3145728
    learning_rate: 0.00024309888249263167
    ep_rew_mean: 335.4938
    ep_len_mean: 191.14
    success_rate: 0.9487
  - steps: 3162112
    learning_rate: 0.00024176084843929857
    ep_rew_mean: 331.4386
    ep_len_mean: 188.59
    success_rate: 0.9255
  - steps: 3178496
    learning_rate: 0.0002404228289378807
    ep_rew_mean: 329.1964
    ep_len_mean: 187.61
    success_rate: 0.931
  - steps: 3194880
    learning_rate: 0.0002390847948845476
    ep_rew_mean: 347.202
    ep_len_mean: 197.8
    success_rate: 0.9625
  - steps: 3211264
    learning_rate: 0.00023774677538312972
    ep_rew_mean: 329.4587
    ep_len_mean: 188.04
    success_rate: 0.9011
  - steps: 3227648
    learning_rate: 0.0002364087413297966
    ep_rew_mean: 334.7927
    ep_len_mean: 191.86
    success_rate: 0.9419
  - steps: 3244032
    learning_rate: 0.00023507072182837874
    ep_rew_mean: 336.9007
    ep_len_mean: 191.06
    success_rate: 0.9494
  - steps: 3260416
    learning_rate: 0.00023373268777504563
    ep_rew_mean: 318.666
    ep_len_mean: 183.24
    success_rate: 0.8958
  - steps: 3276800
    learning_rate: 0.00023239466827362776
    ep_rew_mean: 334.0959
    ep_len_mean: 189.76
    success_rate: 0.9318
  - steps: 3293184
    learning_rate: 0.00023105663422029465
    ep_rew_mean: 320.0939
    ep_len_mean: 183.68
    success_rate: 0.8974
  - steps: 3309568
    learning_rate: 0.00022971861471887678
    ep_rew_mean: 334.4339
    ep_len_mean: 190.19
    success_rate: 0.9362
  - steps: 3325952
    learning_rate: 0.00022838058066554368
    ep_rew_mean: 341.1788
    ep_len_mean: 193.49
    success_rate: 0.9647
  - steps: 3342336
    learning_rate: 0.0002270425611641258
    ep_rew_mean: 330.1894
    ep_len_mean: 188.84
    success_rate: 0.9375
  - steps: 3358720
    learning_rate: 0.0002257045271107927
    ep_rew_mean: 335.9953
    ep_len_mean: 190.25
    success_rate: 0.9348
  - steps: 3375104
    learning_rate: 0.00022436650760937482
    ep_rew_mean: 326.9397
    ep_len_mean: 185.8
    success_rate: 0.9239
  - steps: 3391488
    learning_rate: 0.00022302847355604172
    ep_rew_mean: 316.7877
    ep_len_mean: 180.44
    success_rate: 0.8941
  - steps: 3407872
    learning_rate: 0.00022169045405462384
    ep_rew_mean: 326.1183
    ep_len_mean: 185.66
    success_rate: 0.9091
  - steps: 3424256
    learning_rate: 0.00022035242000129074
    ep_rew_mean: 338.0572
    ep_len_mean: 192.04
    success_rate: 0.956
  - steps: 3440640
    learning_rate: 0.00021901440049987286
    ep_rew_mean: 337.3637
    ep_len_mean: 191.46
    success_rate: 0.9512
  - steps: 3457024
    learning_rate: 0.00021767636644653976
    ep_rew_mean: 327.7351
    ep_len_mean: 187.02
    success_rate: 0.9286
  - steps: 3473408
    learning_rate: 0.00021633834694512188
    ep_rew_mean: 334.4238
    ep_len_mean: 190.52
    success_rate: 0.9247
  - steps: 3489792
    learning_rate: 0.00021500031289178878
    ep_rew_mean: 318.5331
    ep_len_mean: 181.57
    success_rate: 0.9
  - steps: 3506176
    learning_rate: 0.0002136622933903709
    ep_rew_mean: 337.7215
    ep_len_mean: 190.87
    success_rate: 0.9359
  - steps: 3522560
    learning_rate: 0.00021232427388895303
    ep_rew_mean: 332.7514
    ep_len_mean: 189.18
    success_rate: 0.9388
  - steps: 3538944
    learning_rate: 0.00021098623983561993
    ep_rew_mean: 321.9244
    ep_len_mean: 184.8
    success_rate: 0.9157
  - steps: 3555328
    learning_rate: 0.00020964822033420205
    ep_rew_mean: 337.1903
    ep_len_mean: 191.01
    success_rate: 0.9367
  - steps: 3571712
    learning_rate: 0.00020831018628086895
    ep_rew_mean: 325.6497
    ep_len_mean: 185.85
    success_rate: 0.901
  - steps: 3588096
    learning_rate: 0.00020697216677945107
    ep_rew_mean: 343.1153
    ep_len_mean: 195.51
    success_rate: 0.9605
  - steps: 3604480
    learning_rate: 0.00020563413272611797
    ep_rew_mean: 333.3164
    ep_len_mean: 189.54
    success_rate: 0.9398
  - steps: 3620864
    learning_rate: 0.0002042961132247001
    ep_rew_mean: 330.9821
    ep_len_mean: 187.63
    success_rate: 0.9208
  - steps: 3637248
    learning_rate: 0.000202958079171367
    ep_rew_mean: 333.0051
    ep_len_mean: 189.06
    success_rate: 0.9383
  - steps: 3653632
    learning_rate: 0.00020162005966994911
    ep_rew_mean: 337.2184
    ep_len_mean: 190.62
    success_rate: 0.9342
  - steps: 3670016
    learning_rate: 0.000200282025616616
    ep_rew_mean: 341.0302
    ep_len_mean: 192.45
    success_rate: 0.9592
  - steps: 3686400
    learning_rate: 0.00019894400611519814
    ep_rew_mean: 333.0819
    ep_len_mean: 188.49
    success_rate: 0.9359
  - steps: 3702784
    learning_rate: 0.00019760597206186503
    ep_rew_mean: 310.2278
    ep_len_mean: 179.01
    success_rate: 0.8605
  - steps: 3719168
    learning_rate: 0.00019626795256044716
    ep_rew_mean: 349.4713
    ep_len_mean: 196.03
    success_rate: 0.9681
  - steps: 3735552
    learning_rate: 0.00019492991850711405
    ep_rew_mean: 327.8474
    ep_len_mean: 186.87
    success_rate: 0.9146
  - steps: 3751936
    learning_rate: 0.00019359189900569618
    ep_rew_mean: 335.9556
    ep_len_mean: 189.12
    success_rate: 0.9398
  - steps: 3768320
    learning_rate: 0.00019225386495236307
    ep_rew_mean: 326.8936
    ep_len_mean: 185.62
    success_rate: 0.9192
  - steps: 3784704
    learning_rate: 0.0001909158454509452
    ep_rew_mean: 320.2901
    ep_len_mean: 184.0
    success_rate: 0.9
  - steps: 3801088
    learning_rate: 0.0001895778113976121
    ep_rew_mean: 344.0333
    ep_len_mean: 193.43
    success_rate: 0.9375
  - steps: 3817472
    learning_rate: 0.00018823979189619422
    ep_rew_mean: 328.1822
    ep_len_mean: 187.48
    success_rate: 0.9294
  - steps: 3833856
    learning_rate: 0.00018690175784286112
    ep_rew_mean: 347.8538
    ep_len_mean: 196.04
    success_rate: 0.9783
  - steps: 3850240
    learning_rate: 0.00018556373834144324
    ep_rew_mean: 329.8624
    ep_len_mean: 186.55
    success_rate: 0.925
  - steps: 3866624
    learning_rate: 0.00018422570428811014
    ep_rew_mean: 302.6769
    ep_len_mean: 175.98
    success_rate: 0.8652
  - steps: 3883008
    learning_rate: 0.00018288768478669226
    ep_rew_mean: 329.4341
    ep_len_mean: 186.13
    success_rate: 0.9126
  - steps: 3899392
    learning_rate: 0.00018154965073335916
    ep_rew_mean: 325.3413
    ep_len_mean: 185.65
    success_rate: 0.9221
  - steps: 3915776
    learning_rate: 0.00018021163123194128
    ep_rew_mean: 334.3286
    ep_len_mean: 190.58
    success_rate: 0.9351
  - steps: 3932160
    learning_rate: 0.00017887359717860818
    ep_rew_mean: 325.0127
    ep_len_mean: 184.45
    success_rate: 0.9065
  - steps: 3948544
    learning_rate: 0.0001775355776771903
    ep_rew_mean: 332.2975
    ep_len_mean: 190.2
    success_rate: 0.9342
  - steps: 3964928
    learning_rate: 0.0001761975436238572
    ep_rew_mean: 327.8783
    ep_len_mean: 184.78
    success_rate: 0.9036
  - steps: 3981312
    learning_rate: 0.00017485952412243932
    ep_rew_mean: 340.1499
    ep_len_mean: 191.21
    success_rate: 0.95
  - steps: 3997696
    learning_rate: 0.00017352149006910622
    ep_rew_mean: 315.6321
    ep_len_mean: 178.93
    success_rate: 0.8605
  - steps: 4014080
    learning_rate: 0.00017218347056768835
    ep_rew_mean: 327.5187
    ep_len_mean: 186.62
    success_rate: 0.9125
  - steps: 4030464
    learning_rate: 0.00017084543651435524
    ep_rew_mean: 334.112
    ep_len_mean: 187.93
    success_rate: 0.9208
  - steps: 4046848
    learning_rate: 0.00016950741701293737
    ep_rew_mean: 329.7973
    ep_len_mean: 188.68
    success_rate: 0.925
  - steps: 4063232
    learning_rate: 0.00016816938295960426
    ep_rew_mean: 335.3365
    ep_len_mean: 190.87
    success_rate: 0.9494
  - steps: 4079616
    learning_rate: 0.0001668313634581864
    ep_rew_mean: 330.6861
    ep_len_mean: 186.97
    success_rate: 0.9286
  - steps: 4096000
    learning_rate: 0.00016549332940485328
    ep_rew_mean: 332.2518
    ep_len_mean: 187.0
    success_rate: 0.9277
  - steps: 4112384
    learning_rate: 0.0001641553099034354
    ep_rew_mean: 327.3153
    ep_len_mean: 186.6
    success_rate: 0.925
  - steps: 4128768
    learning_rate: 0.0001628172758501023
    ep_rew_mean: 336.271
    ep_len_mean: 190.51
    success_rate: 0.9474
  - steps: 4145152
    learning_rate: 0.00016147925634868443
    ep_rew_mean: 325.1371
    ep_len_mean: 184.19
    success_rate: 0.9011
  - steps: 4161536
    learning_rate: 0.00016014122229535133
    ep_rew_mean: 351.8013
    ep_len_mean: 197.72
    success_rate: 0.9868
  - steps: 4177920
    learning_rate: 0.00015880320279393345
    ep_rew_mean: 333.419
    ep_len_mean: 189.49
    success_rate: 0.9222
  - steps: 4194304
    learning_rate: 0.00015746516874060035
    ep_rew_mean: 335.8879
    ep_len_mean: 190.13
    success_rate: 0.9341
  - steps: 4210688
    learning_rate: 0.00015612714923918247
    ep_rew_mean: 317.9163
    ep_len_mean: 181.23
    success_rate: 0.8837
  - steps: 4227072
    learning_rate: 0.00015478911518584937
    ep_rew_mean: 329.34
    ep_len_mean: 185.85
    success_rate: 0.9213
  - steps: 4243456
    learning_rate: 0.0001534510956844315
    ep_rew_mean: 307.4941
    ep_len_mean: 177.46
    success_rate: 0.875
  - steps: 4259840
    learning_rate: 0.0001521130616310984
    ep_rew_mean: 348.2852
    ep_len_mean: 195.61
    success_rate: 0.9643
  - steps: 4276224
    learning_rate: 0.00015077504212968051
    ep_rew_mean: 302.5491
    ep_len_mean: 172.29
    success_rate: 0.8471
  - steps: 4292608
    learning_rate: 0.0001494370080763474
    ep_rew_mean: 345.0136
    ep_len_mean: 192.94
    success_rate: 0.96
  - steps: 4308992
    learning_rate: 0.00014809898857492954
    ep_rew_mean: 310.2943
    ep_len_mean: 177.01
    success_rate: 0.8471
  - steps: 4325376
    learning_rate: 0.00014676095452159643
    ep_rew_mean: 326.4841
    ep_len_mean: 186.06
    success_rate: 0.9091
  - steps: 4341760
    learning_rate: 0.00014542293502017856
    ep_rew_mean: 348.071
    ep_len_mean: 194.46
    success_rate: 0.97
  - steps: 4358144
    learning_rate: 0.00014408490096684545
    ep_rew_mean: 317.5397
    ep_len_mean: 181.21
    success_rate: 0.8846
  - steps: 4374528
    learning_rate: 0.00014274688146542758
    ep_rew_mean: 340.8067
    ep_len_mean: 193.59
    success_rate: 0.963
  - steps: 4390912
    learning_rate: 0.00014140884741209447
    ep_rew_mean: 346.4762
    ep_len_mean: 194.1
    success_rate: 0.9588
  - steps: 4407296
    learning_rate: 0.0001400708279106766
    ep_rew_mean: 336.9346
    ep_len_mean: 188.9
    success_rate: 0.9398
  - steps: 4423680
    learning_rate: 0.0001387327938573435
    ep_rew_mean: 334.7709
    ep_len_mean: 190.49
    success_rate: 0.9359
  - steps: 4440064
    learning_rate: 0.00013739477435592562
    ep_rew_mean: 323.8227
    ep_len_mean: 183.82
    success_rate: 0.9126
  - steps: 4456448
    learning_rate: 0.00013605674030259252
    ep_rew_mean: 327.5774
    ep_len_mean: 186.0
    success_rate: 0.9241
  - steps: 4472832
    learning_rate: 0.00013471872080117464
    ep_rew_mean: 339.9539
    ep_len_mean: 191.01
    success_rate: 0.9512
  - steps: 4489216
    learning_rate: 0.00013338068674784154
    ep_rew_mean: 338.171
    ep_len_mean: 190.19
    success_rate: 0.9462
  - steps: 4505600
    learning_rate: 0.00013204266724642366
    ep_rew_mean: 344.7394
    ep_len_mean: 193.39
    success_rate: 0.9634
  - steps: 4521984
    learning_rate: 0.00013070463319309056
    ep_rew_mean: 328.5556
    ep_len_mean: 185.89
    success_rate: 0.9195
  - steps: 4538368
    learning_rate: 0.00012936661369167268
    ep_rew_mean: 339.6328
    ep_len_mean: 191.59
    success_rate: 0.9425
  - steps: 4554752
    learning_rate: 0.00012802857963833958
    ep_rew_mean: 312.8639
    ep_len_mean: 179.52
    success_rate: 0.8763
  - steps: 4571136
    learning_rate: 0.0001266905601369217
    ep_rew_mean: 333.6266
    ep_len_mean: 189.32
    success_rate: 0.939
  - steps: 4587520
    learning_rate: 0.0001253525260835886
    ep_rew_mean: 314.6863
    ep_len_mean: 178.97
    success_rate: 0.8851
  - steps: 4603904
    learning_rate: 0.00012401450658217072
    ep_rew_mean: 330.0518
    ep_len_mean: 187.11
    success_rate: 0.9286
  - steps: 4620288
    learning_rate: 0.00012267648708075285
    ep_rew_mean: 334.8334
    ep_len_mean: 188.8
    success_rate: 0.9383
  - steps: 4636672
    learning_rate: 0.00012133845302741975
    ep_rew_mean: 332.5584
    ep_len_mean: 187.4
    success_rate: 0.9302
  - steps: 4653056
    learning_rate: 0.00012000042625004426
    ep_rew_mean: 344.9308
    ep_len_mean: 193.86
    success_rate: 0.9667
  - steps: 4669440
    learning_rate: 0.00011866239947266877
    ep_rew_mean: 310.3856
    ep_len_mean: 177.92
    success_rate: 0.8681
  - steps: 4685824
    learning_rate: 0.00011732437269529328
    ep_rew_mean: 325.2312
    ep_len_mean: 185.83
    success_rate: 0.92
  - steps: 4702208
    learning_rate: 0.00011598634591791779
    ep_rew_mean: 327.1825
    ep_len_mean: 184.33
    success_rate: 0.9143
  - steps: 4718592
    learning_rate: 0.0001146483191405423
    ep_rew_mean: 319.4381
    ep_len_mean: 181.67
    success_rate: 0.8837
  - steps: 4734976
    learning_rate: 0.00011331029236316681
    ep_rew_mean: 323.184
    ep_len_mean: 181.98
    success_rate: 0.9012
  - steps: 4751360
    learning_rate: 0.00011197226558579132
    ep_rew_mean: 338.7499
    ep_len_mean: 190.73
    success_rate: 0.9479
  - steps: 4767744
    learning_rate: 0.00011063423880841583
    ep_rew_mean: 344.3265
    ep_len_mean: 195.46
    success_rate: 0.9747
  - steps: 4784128
    learning_rate: 0.00010929621203104034
    ep_rew_mean: 341.125
    ep_len_mean: 191.33
    success_rate: 0.9518
  - steps: 4800512
    learning_rate: 0.00010795818525366485
    ep_rew_mean: 339.4328
    ep_len_mean: 190.35
    success_rate: 0.9479
  - steps: 4816896
    learning_rate: 0.00010662015847628936
    ep_rew_mean: 324.4572
    ep_len_mean: 183.08
    success_rate: 0.9059
  - steps: 4833280
    learning_rate: 0.00010528213169891387
    ep_rew_mean: 343.6606
    ep_len_mean: 193.4
    success_rate: 0.9634
  - steps: 4849664
    learning_rate: 0.00010394410492153838
    ep_rew_mean: 341.7861
    ep_len_mean: 192.03
    success_rate: 0.956
  - steps: 4866048
    learning_rate: 0.0001026060781441629
    ep_rew_mean: 327.0727
    ep_len_mean: 184.77
    success_rate: 0.9167
  - steps: 4882432
    learning_rate: 0.0001012680513667874
    ep_rew_mean: 335.1208
    ep_len_mean: 187.62
    success_rate: 0.931
  - steps: 4898816
    learning_rate: 9.993002458941191e-05
    ep_rew_mean: 334.4793
    ep_len_mean: 187.76
    success_rate: 0.9333
  - steps: 4915200
    learning_rate: 9.859199781203642e-05
    ep_rew_mean: 332.831
    ep_len_mean: 186.55
    success_rate: 0.9157
  - steps: 4931584
    learning_rate: 9.725397103466094e-05
    ep_rew_mean: 342.821
    ep_len_mean: 192.01
    success_rate: 0.9551
  - steps: 4947968
    learning_rate: 9.591594425728545e-05
    ep_rew_mean: 341.1123
    ep_len_mean: 191.11
    success_rate: 0.95
  - steps: 4964352
    learning_rate: 9.457791747990996e-05
    ep_rew_mean: 340.7991
    ep_len_mean: 192.17
    success_rate: 0.9457
  - steps: 4980736
    learning_rate: 9.323989070253447e-05
    ep_rew_mean: 342.7139
    ep_len_mean: 193.27
    success_rate: 0.9512
  - steps: 4997120
    learning_rate: 9.190186392515898e-05
    ep_rew_mean: 331.1899
    ep_len_mean: 186.15
    success_rate: 0.9136
  - steps: 5013504
    learning_rate: 9.056383714778349e-05
    ep_rew_mean: 337.2928
    ep_len_mean: 190.11
    success_rate: 0.9355
  - steps: 5029888
    learning_rate: 8.9225810370408e-05
    ep_rew_mean: 329.0523
    ep_len_mean: 186.98
    success_rate: 0.9186
  - steps: 5046272
    learning_rate: 8.788778359303251e-05
    ep_rew_mean: 356.0269
    ep_len_mean: 200.0
    success_rate: 1.0
  - steps: 5062656
    learning_rate: 8.654975681565702e-05
    ep_rew_mean: 333.3301
    ep_len_mean: 188.72
    success_rate: 0.9271
  - steps: 5079040
    learning_rate: 8.521173003828153e-05
    ep_rew_mean: 331.9933
    ep_len_mean: 185.71
    success_rate: 0.9195
  - steps: 5095424
    learning_rate: 8.387370326090604e-05
    ep_rew_mean: 316.3089
    ep_len_mean: 179.64
    success_rate: 0.8875
  - steps: 5111808
    learning_rate: 8.253567648353055e-05
    ep_rew_mean: 340.5821
    ep_len_mean: 191.03
    success_rate: 0.95
  - steps: 5128192
    learning_rate: 8.119764970615506e-05
    ep_rew_mean: 325.1636
    ep_len_mean: 185.76
    success_rate: 0.907
  - steps: 5144576
    learning_rate: 7.985963020473719e-05
    ep_rew_mean: 348.9924
    ep_len_mean: 197.46
    success_rate: 0.9865
  - steps: 5160960
    learning_rate: 7.85216034273617e-05
    ep_rew_mean: 327.0101
    ep_len_mean: 184.35
    success_rate: 0.9135
  - steps: 5177344
    learning_rate: 7.718357664998621e-05
    ep_rew_mean: 318.91
    ep_len_mean: 181.32
    success_rate: 0.8864
  - steps: 5193728
    learning_rate: 7.584554987261072e-05
    ep_rew_mean: 351.3782
    ep_len_mean: 195.26
    success_rate: 0.961
  - steps: 5210112
    learning_rate: 7.450752309523523e-05
    ep_rew_mean: 331.0796
    ep_len_mean: 186.57
    success_rate: 0.9271
  - steps: 5226496
    learning_rate: 7.316949631785974e-05
    ep_rew_mean: 328.6952
    ep_len_mean: 184.99
    success_rate: 0.9167
  - steps: 5242880
    learning_rate: 7.183146954048425e-05
    ep_rew_mean: 343.1069
    ep_len_mean: 191.62
    success_rate: 0.9545
  - steps: 5259264
    learning_rate: 7.049344276310876e-05
    ep_rew_mean: 320.9386
    ep_len_mean: 181.61
    success_rate: 0.8977
  - steps: 5275648
    learning_rate: 6.915541598573327e-05
    ep_rew_mean: 331.3667
    ep_len_mean: 185.45
    success_rate: 0.9195
  - steps: 5292032
    learning_rate: 6.781738920835778e-05
    ep_rew_mean: 324.6183
    ep_len_mean: 184.09
    success_rate: 0.9121
  - steps: 5308416
    learning_rate: 6.647936243098229e-05
    ep_rew_mean: 338.9104
    ep_len_mean: 191.01
    success_rate: 0.95
  - steps: 5324800
    learning_rate: 6.51413356536068e-05
    ep_rew_mean: 345.4297
    ep_len_mean: 193.73
    success_rate: 0.9663
  - steps: 5341184
    learning_rate: 6.380330887623131e-05
    ep_rew_mean: 329.3059
    ep_len_mean: 186.36
    success_rate: 0.9239
  - steps: 5357568
    learning_rate: 6.246528209885582e-05
    ep_rew_mean: 335.368
    ep_len_mean: 188.5
    success_rate: 0.9359
  - steps: 5373952
    learning_rate: 6.112725532148033e-05
    ep_rew_mean: 331.2046
    ep_len_mean: 186.11
    success_rate: 0.9255
  - steps: 5390336
    learning_rate: 5.978922490612604e-05
    ep_rew_mean: 333.238
    ep_len_mean: 186.47
    success_rate: 0.9255
  - steps: 5406720
    learning_rate: 5.8451201766729355e-05
    ep_rew_mean: 328.4143
    ep_len_mean: 184.96
    success_rate: 0.9178
  - steps: 5423104
    learning_rate: 5.7113174989353865e-05
    ep_rew_mean: 338.1909
    ep_len_mean: 190.36
    success_rate: 0.9468
  - steps: 5439488
    learning_rate: 5.5775148211978376e-05
    ep_rew_mean: 328.3262
    ep_len_mean: 185.3
    success_rate: 0.9062
  - steps: 5455872
    learning_rate: 5.4437121434602886e-05
    ep_rew_mean: 325.9333
    ep_len_mean: 185.44
    success_rate: 0.92
  - steps: 5472256
    learning_rate: 5.30990946572274e-05
    ep_rew_mean: 347.1203
    ep_len_mean: 194.01
    success_rate: 0.9667
  - steps: 5488640
    learning_rate: 5.176106787985191e-05
    ep_rew_mean: 341.516
    ep_len_mean: 191.93
    success_rate: 0.9545
  - steps: 5505024
    learning_rate: 5.042304110247642e-05
    ep_rew_mean: 333.007
    ep_len_mean: 186.6
    success_rate: 0.925
  - steps: 5521408
    learning_rate: 4.908501432510093e-05
    ep_rew_mean: 336.2183
    ep_len_mean: 188.46
    success_rate: 0.9341
  - steps: 5537792
    learning_rate: 4.774698754772544e-05
    ep_rew_mean: 324.7845
    ep_len_mean: 182.91
    success_rate: 0.9062
  - steps: 5554176
    learning_rate: 4.640896077034995e-05
    ep_rew_mean: 335.6135
    ep_len_mean: 187.11
    success_rate: 0.9315
  - steps: 5570560
    learning_rate: 4.507093399297446e-05
    ep_rew_mean: 340.9827
    ep_len_mean: 190.73
    success_rate: 0.9485
  - steps: 5586944
    learning_rate: 4.373290721559897e-05
    ep_rew_mean: 333.353
    ep_len_mean: 188.19
    success_rate: 0.9326
  - steps: 5603328
    learning_rate: 4.239488043822348e-05
    ep_rew_mean: 338.5506
    ep_len_mean: 190.6
    success_rate: 0.9481
  - steps: 5619712
    learning_rate: 4.105685366084799e-05
    ep_rew_mean: 341.8902
    ep_len_mean: 191.93
    success_rate: 0.956
  - steps: 5636096
    learning_rate: 3.97188268834725e-05
    ep_rew_mean: 330.3951
    ep_len_mean: 185.37
    success_rate: 0.9186
  - steps: 5652480
    learning_rate: 3.838080010609701e-05
    ep_rew_mean: 324.2814
    ep_len_mean: 182.62
    success_rate: 0.9053
  - steps: 5668864
    learning_rate: 3.704277332872152e-05
    ep_rew_mean: 342.2886
    ep_len_mean: 191.4
    success_rate: 0.9518
  - steps: 5685248
    learning_rate: 3.5704746551346034e-05
    ep_rew_mean: 328.5302
    ep_len_mean: 187.24
    success_rate: 0.9302
  - steps: 5701632
    learning_rate: 3.4366719773970544e-05
    ep_rew_mean: 341.9085
    ep_len_mean: 192.0
    success_rate: 0.9551
  - steps: 5718016
    learning_rate: 3.3028692996595055e-05
    ep_rew_mean: 339.4717
    ep_len_mean: 190.93
    success_rate: 0.9512
  - steps: 5734400
    learning_rate: 3.1690666219219565e-05
    ep_rew_mean: 340.6314
    ep_len_mean: 189.48
    success_rate: 0.9419
  - steps: 5750784
    learning_rate: 3.0352639441844076e-05
    ep_rew_mean: 333.1264
    ep_len_mean: 188.68
    success_rate: 0.9368
  - steps: 5767168
    learning_rate: 2.9014612664468586e-05
    ep_rew_mean: 321.6953
    ep_len_mean: 182.27
    success_rate: 0.9024
  - steps: 5783552
    learning_rate: 2.7676585887093097e-05
    ep_rew_mean: 328.8011
    ep_len_mean: 185.49
    success_rate: 0.9186
  - steps: 5799936
    learning_rate: 2.6338559109717607e-05
    ep_rew_mean: 349.4289
    ep_len_mean: 194.27
    success_rate: 0.9688
  - steps: 5816320
    learning_rate: 2.500053415133152e-05
    ep_rew_mean: 330.2869
    ep_len_mean: 185.53
    success_rate: 0.9067
  - steps: 5832704
    learning_rate: 2.3662507373956032e-05
    ep_rew_mean: 348.2727
    ep_len_mean: 195.72
    success_rate: 0.9765
  - steps: 5849088
    learning_rate: 2.2324480596580543e-05
    ep_rew_mean: 329.7711
    ep_len_mean: 185.31
    success_rate: 0.9091
  - steps: 5865472
    learning_rate: 2.0986453819205053e-05
    ep_rew_mean: 326.6898
    ep_len_mean: 183.67
    success_rate: 0.9103
  - steps: 5881856
    learning_rate: 1.9648427041829564e-05
    ep_rew_mean: 326.2795
    ep_len_mean: 183.63
    success_rate: 0.908
  - steps: 5898240
    learning_rate: 1.8310400264454074e-05
    ep_rew_mean: 342.123
    ep_len_mean: 192.04
    success_rate: 0.9457
  - steps: 5914624
    learning_rate: 1.6972373487078585e-05
    ep_rew_mean: 320.6858
    ep_len_mean: 181.26
    success_rate: 0.8851
  - steps: 5931008
    learning_rate: 1.5634346709703095e-05
    ep_rew_mean: 337.5819
    ep_len_mean: 191.27
    success_rate: 0.9524
  - steps: 5947392
    learning_rate: 1.4296319932327606e-05
    ep_rew_mean: 333.4649
    ep_len_mean: 188.44
    success_rate: 0.9355
  - steps: 5963776
    learning_rate: 1.2958293154952116e-05
    ep_rew_mean: 315.7289
    ep_len_mean: 179.16
    success_rate: 0.8851
  - steps: 5980160
    learning_rate: 1.1620266377576627e-05
    ep_rew_mean: 342.2586
    ep_len_mean: 194.08
    success_rate: 0.9655
  - steps: 5996544
    learning_rate: 1.0282239600201137e-05
    ep_rew_mean: 330.3268
    ep_len_mean: 186.59
    success_rate: 0.9231
  - steps: 6012928
    learning_rate: 9.999999747378752e-06
    ep_rew_mean: 331.7821
    ep_len_mean: 186.9
    success_rate: 0.9268
  criterion_met_at_steps: 2211840
  criterion_eval_seconds: 95.78
  train_seconds_without_eval: 222.82
  criterion_history:
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 6.94
    timesteps: 212992
  - success:
      nominal: 0.0
      wind2: 0.0
    passed: false
    train_seconds: 13.39
    timesteps: 409600
  - success:
      nominal: 0.02734375
      wind2: 0.0390625
    passed: false
    train_seconds: 19.86
    timesteps: 606208
  - success:
      nominal: 0.26953125
      wind2: 0.203125
    passed: false
    train_seconds: 27.65
    timesteps: 802816
  - success:
      nominal: 0.46484375
      wind2: 0.453125
    passed: false
    train_seconds: 35.56
    timesteps: 1015808
  - success:
      nominal: 0.76953125
      wind2: 0.703125
    passed: false
    train_seconds: 43.71
    timesteps: 1212416
  - success:
      nominal: 0.9140625
      wind2: 0.83203125
    passed: false
    train_seconds: 53.71
    timesteps: 1409024
  - success:
      nominal: 0.9765625
      wind2: 0.93359375
    passed: false
    train_seconds: 63.07
    timesteps: 1605632
  - success:
      nominal: 0.9921875
      wind2: 0.98046875
    passed: false
    confirm:
      nominal: 0.999
      wind2: 0.976
    train_seconds: 71.53
    timesteps: 1802240
  - success:
      nominal: 1.0
      wind2: 0.96875
    passed: false
    train_seconds: 78.98
    timesteps: 2015232
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 85.18
    timesteps: 2211840
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 91.47
    timesteps: 2408448
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 102.82
    timesteps: 2605056
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 109.73
    timesteps: 2801664
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 117.74
    timesteps: 3014656
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 124.31
    timesteps: 3211264
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 131.33
    timesteps: 3407872
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 137.98
    timesteps: 3604480
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 144.34
    timesteps: 3801088
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 151.89
    timesteps: 4014080
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 158.72
    timesteps: 4210688
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 165.83
    timesteps: 4407296
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 172.78
    timesteps: 4603904
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 180.21
    timesteps: 4800512
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 187.29
    timesteps: 5013504
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 193.96
    timesteps: 5210112
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 200.27
    timesteps: 5406720
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 208.18
    timesteps: 5603328
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 215.73
    timesteps: 5816320
  - success:
      nominal: 1.0
      wind2: 1.0
    passed: true
    confirm:
      nominal: 1.0
      wind2: 1.0
    train_seconds: 222.79
    timesteps: 6012928
