# Fig. 1 of the paper (the R^2 example): O4 blocks both targets.
# Expected (greedy and --optimal): 2 steps; one arm removes O4, then R1 grasps O1, R2 grasps O2.
# O5, O6 and O7 are never explored by the paper; they are given as free here.
name: fig1
robots: [R1, R2]
targets: [O1, O2]
paths:
  O1: {R1: [O4], R2: [O5, O7]}
  O2: {R1: [O6], R2: [O4]}
  O4: {R1: [], R2: []}
  O5: {R1: [], R2: []}
  O6: {R1: [], R2: []}
  O7: {R1: [], R2: []}
