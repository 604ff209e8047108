# O1 is in the way of R2's path to O2: O2 can be grasped once R1 holds O1.
# Expected: <grasp O1, ->, <-, grasp O2>.
name: target_blocks_target
targets: [O1, O2]
paths:
  O1: {R1: [], R2: null}
  O2: {R1: null, R2: [O1]}
