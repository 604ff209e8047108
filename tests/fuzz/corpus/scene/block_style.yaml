# The same contract in block style, with comments and a tilted box.
name: block style
robot: dual_ur5
seed: 42
objects:
  - id: A
    shape: cylinder
    radius: 0.035
    height: 0.12
    xyz: [0.5, 0.2, 0.06]
  - id: B
    shape: box
    size: [0.04, 0.06, 0.1]
    xyz: [0.7, -0.2, 0.05]
    rpy: [0, 0, -0.7]
    grasps:
      - xyz: [-0.08, 0, 0]
        rpy: [0, 0, 0]
      - xyz: [0, -0.09, 0]
        rpy: [0, 0, 1.5707963267948966]
targets:
  - B
  - A
assign:
  A: R2
  B: R1
