# Laid out by scripts/design_scene.py (search experiment1, seed 7); score 4.0 against the paper's narrative.
# differs: O1/R1: want ['O2', 'O6', 'O7'], got ['O2', 'O6']
# differs: O2/R2: want ['O1'], got ['O1', 'O4']
# differs: O3/R2: want ['O2'], got ['O7']
name: experiment1
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.738, -0.290, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.739, -0.204, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.743, -0.119, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.687, -0.382, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.818, -0.353, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.616, -0.249, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.645, -0.131, 0.065]}
targets: [O1, O2]
