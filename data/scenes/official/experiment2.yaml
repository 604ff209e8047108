# experiment2.yaml on dual_ur5_official (the official UR5 meshes); everything else as in ../experiment2.yaml.
# Experiment 2 of the paper (section V, Fig. 3): targets O1, O2, removable O3-O7 (docs/experiments.md).
# Laid out again by scripts/design_scene.py (search experiment2 from the previous layout, seed 11) when
# the hand became open on its way to an object (the open fingers made O6 blocked by both targets).
# Against the paper's narrative (both planners, seed 1): score 3.0
# differs: O4/R1: want cannot-reach, got Free []
name: experiment2
robot: dual_ur5_official
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.795, 0.169, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.816, 0.263, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.388, 0.105, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.711, 0.020, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.742, -0.411, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.744, 0.290, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.445, 0.230, 0.065]}
targets: [O1, O2]
