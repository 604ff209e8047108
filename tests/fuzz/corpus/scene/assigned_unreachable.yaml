# A well-formed scene whose `assign` names an arm that cannot reach its target: O3 lies far on
# R1's side, beyond R2's reach (R1 grasps it when it is not assigned). Expected: exit 1, status
# no_solution, reason "O3: unreachable: no arm has a reachable grasp (R2: ...) (proven)".
name: assigned_unreachable
robot: dual_ur5
seed: 1
objects:
  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.10, 0.075]}
  - {id: O3, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.65, 0.075]}
targets: [O1, O3]
assign: {O3: R2}
