# Experiment 1 of the paper (Sec. V, Fig. 2). O2 for R2 hits O1 and O3 for R2 hits O2: loops.
# Expected: <remove O7, remove O4>, <remove O3, remove O5>, <grasp O2, grasp O1>.
# O6 is never explored by the paper; it is given as free here.
name: experiment1
robots: [R1, R2]
targets: [O1, O2]
paths:
  O1: {R1: [O2, O6, O7], R2: [O4, O5]}
  O2: {R1: [O3, O7], R2: [O1]}
  O3: {R1: [O7], R2: [O2]}
  O4: {R1: null, R2: []}
  O5: {R1: null, R2: []}
  O6: {R1: [], R2: []}
  O7: {R1: [], R2: []}
