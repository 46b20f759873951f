# hover_fast.yaml trained over a wider world: wind to 6 m/s with 0.6 m/s gusts, mass and k2
# +-40%, inertia and k1 +-20%, starts up to 2 m / 60 deg / 2 m/s (the robustness suite's
# range, train/robust.py), with a 6 M-step schedule.
base: hover_fast
timesteps: 6000000

env:
  domain_randomization: {mass: 0.4, k2: 0.4, inertia: 0.2, k1: 0.2, arm_length: 0.05}
  wind_speed: [0.0, 6.0]
  gust_std: 0.6
  init_pos_range: 2.0
  init_vel_range: 2.0
  init_tilt_deg: 60.0
