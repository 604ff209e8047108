# The paper's choice by root cost is not optimal here: R1's branch via O3 looks cheap (root
# cost 1) but hides a subtree of 5 removals; R2's arc needs 4.
# Expected greedy: 5 removals, 4 steps. Expected --optimal: 4 removals (O8..O11), 3 steps,
# R2 grasps O1.
name: greedy_not_optimal
targets: [O1]
paths:
  O1: {R1: [O3], R2: [O8, O9, O10, O11]}
  O3: {R1: [O4, O5], R2: [O4, O5]}
  O4: {R1: [O6], R2: [O6]}
  O5: {R1: [O7], R2: [O7]}
  O6: {R1: [], R2: []}
  O7: {R1: [], R2: []}
  O8: {R1: [], R2: []}
  O9: {R1: [], R2: []}
  O10: {R1: [], R2: []}
  O11: {R1: [], R2: []}
