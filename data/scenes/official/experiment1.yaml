# experiment1.yaml on dual_ur5_official (the official UR5 meshes); everything else as in ../experiment1.yaml.
# Experiment 1 of the paper (section V, Fig. 2): targets O1, O2, removable O3-O7 (docs/experiments.md).
# Laid out by scripts/design_scene.py (search experiment1, seed 11); score 3.0 against the paper's narrative.
# differs: O2/R2: want ['O1'], got ['O3', 'O7'] (as small as ['O1', 'O6'], without the other target)
# differs: O3/R2: want ['O2'], got ['O7']
name: experiment1
robot: dual_ur5_official
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.713, -0.320, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.719, -0.229, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.795, -0.154, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.645, -0.442, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.774, -0.415, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.619, -0.246, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.680, -0.080, 0.065]}
targets: [O1, O2]
