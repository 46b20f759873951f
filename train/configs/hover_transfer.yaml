# hover_observer.yaml (rad_s motor commands at 50 Hz, so that a latency of 20 ms is one step
# of delay) trained for the real-flight effects of train.evaluate.TRANSFER, each drawn from
# a range per episode: motor lag per motor, latency, ground effect and rotor drag, with the
# thrust curve and sensor noise (docs/deployment.md, "Transfer, simulated"). The shipped
# models/hover_transfer is models/hover fine-tuned with it (docs/experiments.md).
base: hover_observer
timesteps: 1500000

env:
  params:
    preset: generic
    ground_effect: 1.0
    rotor_drag: [7.35e-5, 7.35e-5, 7.35e-5]
    thrust_curve: [0.8524, -0.3892]
  # Each motor's lag in [0.2, 40) ms.
  motor_time_constant: 0.02
  # 0 or 20 ms of latency.
  action_delay: [0, 1]
  obs_noise: {position: 0.005, velocity: 0.02, rotation: 0.005, body_rates: 0.02}
  domain_randomization:
    mass: 0.2
    k2: 0.2
    inertia: 0.1
    k1: 0.1
    arm_length: 0.05
    ground_effect: 0.5
    rotor_drag: 0.5
    motor_time_constant: 0.99

# A small constant step: fine-tuning at a larger one first gains the transfer case, then
# loses the ideal one (docs/experiments.md).
ppo:
  learning_rate: 3.0e-5
  lr_final: 3.0e-5

# The criterion flies the evaluation's 100 Hz env: action_delay 2 is 20 ms.
criterion:
  success_rate: 0.95
  confirm: {episodes: 1000, seed: 30000, above: 0.95}
  scenarios:
    nominal: {}
    wind2: {wind_speed: 2.0}
    transfer:
      wind_speed: 2.0
      motor_time_constant: 0.03
      action_delay: 2
      obs_noise: {position: 0.005, velocity: 0.02, rotation: 0.005, body_rates: 0.02}
      params:
        preset: generic
        ground_effect: 1.0
        rotor_drag: [7.35e-5, 7.35e-5, 7.35e-5]
        thrust_curve: [0.8524, -0.3892]
