# Heading hold for the ctbr waypoint policy: waypoint_ctbr.yaml with the env's heading loop
# on (`heading_gain` 1 1/s at `heading_target` 0: the rate loop commands the yaw rate in
# place of the action's, docs/environment.md), fine-tuned from a waypoint_ctbr.yaml policy
# (`--init RUN --stop-on-criterion`) at a lower learning rate. The shipped
# models/waypoint_ctbr is waypoint_ctbr.yaml seed 0, then this from it, seed 0
# (docs/experiments.md).
base: waypoint_ctbr
timesteps: 1000000

env:
  heading_gain: 1.0
  heading_target: 0.0

ppo:
  learning_rate: 1.0e-4
