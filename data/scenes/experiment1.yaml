# Laid out by scripts/design_scene.py (search experiment1, seed 4); score 7.0 against the paper's narrative.
# differs: O2/R2: want ['O1'], got ['O1', 'O4']
# differs: O3/R1: want ['O7'], got []
# differs: O3/R2: want ['O2'], got []
# differs: steps [('remove O3', 'remove O4'), ('remove O7', 'remove O5'), ('grasp O2', 'grasp O1')]
name: experiment1
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.737, -0.288, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.734, -0.211, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.745, -0.105, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.690, -0.388, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.804, -0.368, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.577, -0.264, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.630, -0.175, 0.065]}
targets: [O1, O2]
