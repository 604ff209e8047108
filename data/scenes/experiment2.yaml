# Experiment 2 of the paper (section V, Fig. 3): targets O1, O2, removable O3-O7 (docs/experiments.md).
# Laid out again by scripts/design_scene.py (search experiment2 from the previous layout, --sigma 0.015,
# seed 11, 300 iterations) when the hand became open on its way to an object (the open fingers made
# O6 blocked by both targets). Against the paper's narrative (mcr, seed 1): score 2.0
# differs: O1/R1: want ['O2', 'O6'], got ['O6']
# differs: O6/R2: want ['O2'], got []
name: experiment2
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.787, 0.173, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.842, 0.263, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.385, 0.121, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.773, 0.069, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.768, -0.415, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.722, 0.277, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.452, 0.259, 0.065]}
targets: [O1, O2]
