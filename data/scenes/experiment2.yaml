# Experiment 2 of the paper (section V, Fig. 3): targets O1, O2, removable O3-O7 (docs/experiments.md).
# Laid out by scripts/design_scene.py (search experiment2, seed 11); then O2 moved 1 cm in +y by
# hand once certification became continuous (it found R2's path to O1 grazing O2, which made a
# third step). Against the paper's narrative (both planners, seed 1):
# differs: O1/R1: want ['O2', 'O6'], got ['O4', 'O6']
# differs: O1/R2: want ['O4'], got ['O4', 'O6']
# differs: O4/R1: want cannot-reach, got Null (loop via O1)
# differs: O6/R2: want ['O2'], got []
name: experiment2
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.789, 0.189, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.796, 0.296, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.384, 0.152, 0.065]}
  - {id: O4, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.768, 0.095, 0.065]}
  - {id: O5, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.842, -0.384, 0.065]}
  - {id: O6, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.724, 0.265, 0.065]}
  - {id: O7, shape: cylinder, radius: 0.03, height: 0.13, xyz: [0.416, 0.306, 0.065]}
targets: [O1, O2]
