# The waypoint tasks flown by a hover policy: hover_ctbr.yaml's recipe, trained on task
# hover, that sees its target at most 1 m away and reads the hover task's inputs on every
# task. On waypoint, square and takeoff-forward it flies to one waypoint at a time, each
# like a hover start 1 m away, and holds strong wind and the latencies as the hover policy
# does; the policies trained on the waypoint task itself learned to race and sat 10-15 cm
# off a waypoint in 10 m/s of wind (docs/experiments.md).
base: hover_ctbr

# The position error seen is at most 1 m (a pure-pursuit carrot), within the training
# starts of up to 2 m, so a waypoint 5 m away is flown to as the starts are.
target_clip: 1.0
# The next-waypoint offset is not an input: the hover task has none.
hover_inputs: true
