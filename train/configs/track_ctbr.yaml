# Trajectory tracking (task `track`: the figure-8 by default, one lap in 8 s) in ctbr mode,
# from hover_ctbr.yaml: 25 Hz control, 15 s episodes, starts spread around the reference.
# The heading frame is off: it turns hover's and waypoint's columns only, not the
# reference's lookahead columns.
base: hover_ctbr
timesteps: 4000000

env:
  task: track
  control_hz: 25
  substeps: 20
  max_episode_steps: 375
  init_pos_range: 0.3
  init_vel_range: 0.3
  reward: {alive: 2.0, pos: 1.0, vel: 0.2, rate: 0.25}
  # The shipped models/track_ctbr was trained before hover_ctbr.yaml's heading loop, wind
  # range, rate-loop integral, setpoint latency and error integral (below): hover_fast's.
  heading_gain: 0.0
  wind_speed: [0.0, 3.0]
  rate_integral_gain: 0.0
  setpoint_delay: 0
  # hover_fast's airframe range, as this policy was trained (hover_ctbr's is wider).
  domain_randomization: {mass: 0.2, k2: 0.2}

heading_frame: false
error_integral: 0.3
error_clip: 0.1

ppo:
  # A 1 s horizon at 25 Hz, as 0.99 at 100 Hz.
  gamma: 0.96

# check_criterion scores hover and the square; tracking is scored by its RMS error.
criterion: null
