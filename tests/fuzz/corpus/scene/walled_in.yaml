# A well-formed scene whose target O2 no arm can reach: four fixed panels 1.5 cm from its side
# leave no room for a side grasp. Expected: exit 1, status no_solution, reason "O2: unreachable:
# no arm has a reachable grasp (...) (proven)", the plan JSON written.
name: walled_in
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.20, 0.075]}
  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.20, 0.075]}
fixed:
  - {id: front, shape: box, size: [0.01, 0.11, 0.25], xyz: [0.50, -0.20, 0.125]}
  - {id: back, shape: box, size: [0.01, 0.11, 0.25], xyz: [0.60, -0.20, 0.125]}
  - {id: left, shape: box, size: [0.11, 0.01, 0.25], xyz: [0.55, -0.15, 0.125]}
  - {id: right, shape: box, size: [0.11, 0.01, 0.25], xyz: [0.55, -0.25, 0.125]}
targets: [O1, O2]
