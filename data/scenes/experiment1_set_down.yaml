# Experiment 1 (data/scenes/experiment1.yaml) with its obstacles set down on the table instead of
# dropped beside the robot: two strips along the table's sides where the cell keeps its buffer.
# duet plan data/scenes/experiment1_set_down.yaml --html set_down.html shows where each one goes.
name: experiment1_set_down
robot: dual_ur5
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
dispose: relocate
place_regions:
  - {x: [0.35, 0.75], y: [0.25, 0.55]}
  - {x: [0.35, 0.75], y: [-0.75, -0.55]}
