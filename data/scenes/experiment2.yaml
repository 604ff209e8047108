# Experiment 2 of the paper (section V, Fig. 3): targets O1, O2 (green), removable O3-O7, laid out
# by scripts/design_scene.py so that Duet's task graph resembles the paper's (docs/experiments.md).
# differs: O1/R1: want ['O2', 'O6'], got ['O2']
# differs: O1/R2: want ['O4'], got ['O4', 'O6']
# differs: O4/R1: want cannot-reach, got Blocked ['O6']
# differs: O2/R1: want ['O6'], got []
# differs: O6/R2: want ['O2'], got []
name: experiment2
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.843, 0.186, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.817, 0.340, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.375, 0.015, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.777, 0.099, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.458, -0.388, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.727, 0.181, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.454, 0.256, 0.065]}
targets: [O1, O2]
