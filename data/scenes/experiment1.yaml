# Experiment 1 of the paper (section V, Fig. 2): targets O1, O2 (green), removable O3-O7, laid out
# by scripts/design_scene.py so that Duet's task graph resembles the paper's (docs/experiments.md).
# differs: O2/R2: want ['O1'], got ['O1', 'O6']
# differs: O3/R2: want ['O2'], got ['O7']
name: experiment1
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.715, -0.296, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.712, -0.219, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.681, -0.108, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.661, -0.436, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.765, -0.436, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.623, -0.268, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.606, -0.144, 0.065]}
targets: [O1, O2]
