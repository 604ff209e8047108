name: overlap
robot: dual_ur5
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.10, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.58, 0.10, 0.075]}
targets: [O1, O2]
