# hover_ctbr.yaml trained for the real-flight effects of train.evaluate.TRANSFER, each drawn
# per episode over hover_transfer.yaml's ranges, so that train.transfer.BEYOND is 1.5x the
# top of every one: the generic airframe with ground effect, rotor drag and the Crazyflie's
# thrust curve, ground effect and rotor drag within +-50%, each motor's lag in [0.2, 40) ms,
# 0-20 ms of latency and sensor noise (docs/experiments.md).
base: hover_ctbr
# The 6 M env steps this policy was trained for (hover_ctbr's are 10 M).
timesteps: 6000000

env:
  # 0-10 physics steps of 2 ms into the step: 0-20 ms, hover_transfer's latency range.
  setpoint_delay: [0, 10]
  # The wind of the hover_ctbr recipe it was trained from.
  wind_speed: [0.0, 8.0]
  params:
    preset: generic
    ground_effect: 1.0
    rotor_drag: [7.35e-5, 7.35e-5, 7.35e-5]
    thrust_curve: [0.8524, -0.3892]
  motor_time_constant: 0.02
  obs_noise: {position: 0.005, velocity: 0.02, rotation: 0.005, body_rates: 0.02}
  domain_randomization:
    # hover_fast's airframe range, as this policy was trained (hover_ctbr's is wider).
    mass: 0.2
    k2: 0.2
    ground_effect: 0.5
    rotor_drag: 0.5
    motor_time_constant: 0.99

# With sensor noise the finite-difference acceleration is mostly noise; the low-passed
# external estimate, which reads the commanded thrust, is the observer input instead.
acceleration: external
error_integral: 1.0
