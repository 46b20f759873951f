# hover_fast.yaml flown in the env's `ctbr` action mode: the policy commands collective
# thrust and body rates, and the env's rate loop (at the physics rate, knowing the airframe
# it flies) turns them into motor speeds. Thrust is relative to the weight and rates are
# rates, so the policy does not depend on the airframe's size, and one policy flies the
# `generic` and `crazyflie` presets and the airframes between them.
base: hover_fast
# 10 M env steps: with mass and k2 within +-40% (below), 6 M left strong wind and the 80 ms
# motor lag to chance in some seeds (docs/experiments.md).
timesteps: 10000000

env:
  action_mode: ctbr
  # The heading loop (docs/environment.md) commands the yaw rate 1 * (0 - psi) in place of
  # the action's: the heading-frame policy does not see its heading, so it cannot hold it.
  heading_gain: 1.0
  # Steady wind to 12 m/s: with the larger integral below the policy learns to hold it, and
  # holds a wind as well as the geometric controller does only when trained past it.
  wind_speed: [0.0, 12.0]
  # A proportional-integral rate loop, as a flight controller's: a steady torque (a weak
  # rotor) leaves no steady rate for the policy to lean against. k^2 / 16 per axis, well
  # damped, so that a motor lag the policy never saw does not make it ring.
  rate_integral_gain: [25.0, 25.0, 6.25]
  # Latency within the step, drawn per episode: 0-18 physics steps of 2 ms (0-36 ms), so
  # that the policy holds with a link or sensor latency it never saw in full.
  setpoint_delay: [0, 18]
  # Starts up to 2 m away, tilted up to 60 deg, at up to 2 m/s (with hover_fast's body rates
  # to 1 rad/s and any yaw): the policy learns to recover from what a throw or a bad
  # take-off leaves, which the 64-64 network could not learn beside the wind and latency
  # cases (docs/experiments.md).
  init_pos_range: 2.0
  init_tilt_deg: 60.0
  init_vel_range: 2.0
  # hover_observer's rate cost at a fifth: the policy may turn as fast as holding the
  # target needs, which gusts, large starts and latency reward.
  reward: {alive: 2.0, rate: 0.05}
  # Mass and k2 within +-40% (hover_fast's +-20%): a half-mass vehicle hovers at a thrust
  # command of -0.5, which a policy that never went below -0.2 does not give.
  domain_randomization: {mass: 0.4, k2: 0.4, inertia: 0.1, k1: 0.1, arm_length: 0.05}

# No nominal motor map: the env's rate loop turns thrust and rates into motor speeds. The
# measured acceleration is the observer input (`external` is docs/experiments.md's trial).
nominal_actions: false
acceleration: measured
# An integral that can grow to what strong wind needs, and fast enough to reach it within
# an episode: a smaller limit saturates in strong wind (docs/experiments.md).
error_integral: 2.0
error_clip: 0.3

# Two layers of 128 for both networks: room for the large starts beside the rest.
policy:
  net_arch: [128, 128]
