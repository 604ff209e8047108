# Fig. 1 of the paper (the R^2 example) on the planar dual arm: square boxes on the plane.
# Laid out by hand (O4 between each arm and the other arm's target; O5, O7 on R2's way to O1;
# O6 on R1's way to O2). Not yet plannable: see docs/experiments.md (grasp lift on a planar arm).
name: fig1_planar
robot: planar_dual
seed: 1
objects:
  - {id: O1, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.620, -0.180, 0.03]}
  - {id: O2, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.620, 0.180, 0.03]}
  - {id: O4, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.420, 0.000, 0.03]}
  - {id: O5, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.300, -0.260, 0.03]}
  - {id: O6, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.300, 0.260, 0.03]}
  - {id: O7, shape: box, size: [0.05, 0.05, 0.06], xyz: [0.460, -0.220, 0.03]}
targets: [O1, O2]
