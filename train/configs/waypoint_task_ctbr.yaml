# The earlier waypoint recipe, trained on the waypoint task itself (models/waypoint_ctbr is
# now waypoint_ctbr.yaml, a hover policy flying to one waypoint at a time; docs/experiments.md).
#
# waypoint_fast.yaml flown in the env's `ctbr` action mode, as hover_ctbr.yaml is for hover:
# collective thrust relative to the weight and body rates, which the env's rate loop turns
# into motor speeds for the airframe it flies.
base: waypoint_fast

env:
  action_mode: ctbr
  # The heading loop (docs/environment.md) commands the yaw rate 1 * (0 - psi) in place of
  # the action's: the heading-frame policy does not see its heading, so it cannot hold it.
  heading_gain: 1.0
  # Steady wind to 12 m/s with the larger integral below, as hover_ctbr.yaml: a policy holds
  # a wind as well as the geometric controller does only when trained past it.
  wind_speed: [0.0, 12.0]
  # hover_ctbr.yaml's proportional-integral rate loop.
  rate_integral_gain: [25.0, 25.0, 6.25]
  # hover_ctbr.yaml's latency within the step: 0-18 physics steps of 2 ms (0-36 ms).
  setpoint_delay: [0, 18]
  # waypoint_observer's weights with hover_ctbr.yaml's rate cost: turning as fast as a
  # corner or a gust needs is not priced above the error it saves.
  reward: {alive: 3.0, pos: 1.0, rate: 0.05, waypoint_bonus: 100.0}

# The nominal thrust map and the external-acceleration input need rad/s commands; the
# measured acceleration is the observer input here.
nominal_actions: false
acceleration: measured
# An integral that can grow to what strong wind needs, as hover_ctbr.yaml's.
error_integral: 2.0
error_clip: 0.3

# hover_ctbr.yaml's two layers of 128 for both networks.
policy:
  net_arch: [128, 128]
