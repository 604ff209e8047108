# One target. Expected: <-, remove O2>, <grasp O1, ->.
name: single_target
targets: [O1]
paths:
  O1: {R1: [O2], R2: [O3, O4]}
  O2: {R1: null, R2: []}
  O3: {R1: [], R2: []}
  O4: {R1: [], R2: []}
