# The fastest recipe to the hover criterion from scratch: hover_observer.yaml with the policy
# acting at 20 Hz (the evaluation's 100 Hz scenarios hold each action for five steps: each
# env step covers five times the flight time), and the learning rate decayed to 1e-5 within
# a 3 M-step budget, since PPO's wind precision drifts while its step is still large
# (measurements in benchmarks/README.md, "The native learner"). The shipped models/hover is
# hover_observer.yaml at 50 Hz, which holds 5 cm more tightly in gusts.
base: hover_observer
timesteps: 3000000

env:
  # 20 Hz control with the physics step of the 100 Hz env (2 ms): 25 substeps; 10 s episodes.
  control_hz: 20
  substeps: 25
  max_episode_steps: 200

ppo:
  # A 1 s horizon at 20 Hz, as 0.99 at 100 Hz.
  gamma: 0.95
  lr_final: 1.0e-5
