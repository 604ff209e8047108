# Backtracking after a dead end: O1's cheap branch (R1 via O3) ends at O4, which no arm
# reaches, so O3 and the R1 arc of O1 become Null; the R2 branch (O5 and O6) solves O1.
# Expected: <remove O6, remove O5>, <grasp O2, grasp O1>.
name: dead_end
targets: [O1, O2]
paths:
  O1: {R1: [O3], R2: [O5, O6]}
  O2: {R1: [], R2: null}
  O3: {R1: [O4], R2: null}
  O4: {}
  O5: {R1: [], R2: []}
  O6: {R1: [], R2: null}
