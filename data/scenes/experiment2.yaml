# Laid out by scripts/design_scene.py (search experiment2, seed 4); score 7.0 against the paper's narrative.
# differs: O1/R1: want ['O2', 'O6'], got ['O2']
# differs: O1/R2: want ['O4'], got ['O4', 'O6']
# differs: O4/R1: want cannot-reach, got Blocked ['O6']
# differs: O2/R1: want ['O6'], got []
# differs: O6/R2: want ['O2'], got []
name: experiment2
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.834, 0.176, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.833, 0.320, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.376, 0.119, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.802, 0.080, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.662, -0.329, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.720, 0.138, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.467, 0.339, 0.065]}
targets: [O1, O2]
