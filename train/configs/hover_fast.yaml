# The fastest recipe to the hover criterion from scratch (issue 4's training-time target):
# hover_observer.yaml with the policy acting at 25 Hz (the evaluation's 100 Hz scenarios
# hold each action for four steps). Each env step covers 40 ms of flight, so PPO sees four
# times the flight time per sample of the 100 Hz recipe: six of eight seeds met the criterion
# within 6 M env steps, at 3.2-4.4 M (seeds 0-2 alone: median 118 s; docs/training.md).
# The shipped models/hover is hover_observer.yaml at 50 Hz, which holds 5 cm more tightly
# in gusts.
base: hover_observer
timesteps: 6000000

env:
  # 25 Hz control with the physics step of the 100 Hz env (2 ms): 20 substeps; 10 s episodes.
  control_hz: 25
  substeps: 20
  max_episode_steps: 250

ppo:
  # A 1 s horizon at 25 Hz, as 0.99 at 100 Hz.
  gamma: 0.96
