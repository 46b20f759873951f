# waypoint_fast.yaml flown in the env's `ctbr` action mode, as hover_ctbr.yaml is for hover:
# collective thrust relative to the weight and body rates, which the env's rate loop turns
# into motor speeds for the airframe it flies.
base: waypoint_fast

env:
  action_mode: ctbr
  # The heading loop (docs/environment.md) commands the yaw rate 1 * (0 - psi) in place of
  # the action's: the heading-frame policy does not see its heading, so it cannot hold it.
  heading_gain: 1.0
  # Steady wind to 6 m/s, with the larger integral below (as hover_ctbr.yaml).
  wind_speed: [0.0, 6.0]
  # hover_ctbr.yaml's proportional-integral rate loop.
  rate_integral_gain: [25.0, 25.0, 6.25]

# The nominal thrust map and the external-acceleration input need rad/s commands; the
# measured acceleration is the observer input here.
nominal_actions: false
acceleration: measured
# An integral that can grow to what strong wind needs (hover_ctbr.yaml).
error_integral: 1.0
error_clip: 0.3
