# Two UR5 arms (standard DH, elbow +-pi, other joints +-2pi, 3.15 rad/s, 3.0 rad/s^2) with an
# Allegro stand-in hand (open, and closed in a wrap while it holds an object: hand_preshapes) on
# a mount behind the table (table top z = 0, x in [0.2, 1.1], |y| <= 0.8). Bases at (0, +-0.3, 0), yawed by pi so that q1 = 0 points across the table.
# Home: upper arm tilted back, hand pointing down above the mount beside the base, behind
# the table's edge. Drop: hand pointing down at (0, +-0.7, 0.25), beside the robot, outside
# the table and the mount. URDF written by generate_urdf.py.
name: dual_ur5
urdf: dual_ur5.urdf
table_link: table
arms:
  R1:
    base_link: R1_base_link
    tip_link: R1_flange
    tcp_link: R1_tcp
    hand_preshapes: {open: R1_fingers_open, closed: R1_fingers_closed}
    ur_kinematics: true
    max_acceleration: 3.0
    home: [0.5, -2.5, 2.3, -1.37, -1.5707963267948966, 0.0]
    drop: [1.3, -1.8, 2.0, -1.77, -1.5707963267948966, 0.0]
    self_collision_exclusions: [[R1_forearm_link, R1_wrist_1_link]]
  R2:
    base_link: R2_base_link
    tip_link: R2_flange
    tcp_link: R2_tcp
    hand_preshapes: {open: R2_fingers_open, closed: R2_fingers_closed}
    ur_kinematics: true
    max_acceleration: 3.0
    home: [-1.5, -2.5, 2.3, -1.37, -1.5707963267948966, 0.0]
    drop: [-1.85, -1.8, 2.0, -1.77, -1.5707963267948966, 0.0]
    self_collision_exclusions: [[R2_forearm_link, R2_wrist_1_link]]
