# Laid out by scripts/design_scene.py (search experiment2, seed 7); score 6.0 against the paper's narrative.
# differs: O1/R2: want ['O4'], got ['O4', 'O6']
# differs: O4/R1: want cannot-reach, got Null ['O1', 'O6']
# differs: O2/R1: want ['O6'], got []
# differs: O6/R2: want ['O2'], got []
name: experiment2
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.802, 0.184, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.820, 0.296, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.358, 0.074, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.810, 0.093, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.700, -0.333, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.712, 0.154, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.356, 0.338, 0.065]}
targets: [O1, O2]
