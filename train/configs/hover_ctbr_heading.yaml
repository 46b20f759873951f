# Heading hold for the ctbr hover policy: hover_ctbr.yaml with the env's heading loop on
# (`heading_gain` 1 1/s at `heading_target` 0: the rate loop commands the yaw rate
# `1 * (psi_t - psi)` in place of the action's, docs/environment.md), fine-tuned from a
# hover_ctbr.yaml policy (`--init RUN`) at a fifth of its learning rate. The shipped
# models/hover_ctbr is hover_ctbr.yaml seed 0, then this from it, seed 0, its `best/`
# checkpoint (docs/experiments.md).
base: hover_ctbr
timesteps: 1000000

env:
  heading_gain: 1.0
  heading_target: 0.0

ppo:
  learning_rate: 1.0e-4
