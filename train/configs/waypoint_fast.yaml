# The fastest recipe to the square criterion from scratch: waypoint_observer.yaml with the
# policy acting at 25 Hz (the evaluation's 100 Hz scenarios hold each action for four steps)
# and the learning rate decayed to 1e-5 within the budget, as hover_fast.yaml does for hover.
base: waypoint_observer
timesteps: 6000000

env:
  # 25 Hz control with the physics step of the 100 Hz env (2 ms): 20 substeps; 15 s episodes.
  control_hz: 25
  substeps: 20
  max_episode_steps: 375

ppo:
  # A 1 s horizon at 25 Hz, as 0.99 at 100 Hz.
  gamma: 0.96
  lr_final: 1.0e-5
