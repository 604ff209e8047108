# Experiment 2 of the paper (Sec. V, Fig. 3). O6 for R2 hits O2: a loop.
# Expected: <remove O6, remove O4>, <grasp O2, grasp O1>.
name: experiment2
robots: [R1, R2]
targets: [O1, O2]
paths:
  O1: {R1: [O2, O6], R2: [O4]}
  O2: {R1: [O6], R2: null}
  O4: {R1: null, R2: []}
  O6: {R1: [], R2: [O2]}
