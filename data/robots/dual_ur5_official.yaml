# dual_ur5 with the official UR5s: two arms from ur_description's urdf/ur5.urdf (collision
# meshes, as their convex hulls) with Duet's stand-in hand on each tool0, on dual_ur5's mount
# before its table (dual_ur5_cell.urdf). Each UR's DH base frame `base` sits where dual_ur5's
# R1_base_link / R2_base_link sits (base_link is rotated pi about z from `base`, so base_link
# is not rotated here), and tool0 is DH frame 6 = dual_ur5's flange: the same joint values put
# the TCP at the same pose as in dual_ur5. Homes and drops are dual_ur5's.
name: dual_ur5_official
urdf: dual_ur5_cell.urdf
table_link: table
parts:
  - urdf: package://ur_description/urdf/ur5.urdf
    prefix: R1_
    parent: mount
    pose: {xyz: [0, 0.3, 0]}
  - urdf: hands/standin_hand.urdf
    prefix: R1_
    parent: R1_tool0
  - urdf: package://ur_description/urdf/ur5.urdf
    prefix: R2_
    parent: mount
    pose: {xyz: [0, -0.3, 0]}
  - urdf: hands/standin_hand.urdf
    prefix: R2_
    parent: R2_tool0
self_collision_sampling: {samples: 1000, seed: 1}
arms:
  R1:
    base_link: R1_base_link
    tip_link: R1_tool0
    tcp_link: R1_tcp
    hand_preshapes: {open: R1_fingers_open, closed: R1_fingers_closed}
    max_acceleration: 3.0
    home: [0.5, -2.5, 2.3, -1.37, -1.5707963267948966, 0.0]
    drop: [1.3, -1.8, 2.0, -1.77, -1.5707963267948966, 0.0]
  R2:
    base_link: R2_base_link
    tip_link: R2_tool0
    tcp_link: R2_tcp
    hand_preshapes: {open: R2_fingers_open, closed: R2_fingers_closed}
    max_acceleration: 3.0
    home: [-1.5, -2.5, 2.3, -1.37, -1.5707963267948966, 0.0]
    drop: [-1.85, -1.8, 2.0, -1.77, -1.5707963267948966, 0.0]
