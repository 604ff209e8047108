# Two 3-link planar arms (revolute about world z) moving at z = 0.03 over the plane z = 0,
# for the paper's Fig. 1 example in R^2 (square boxes 0.06 high standing on the plane,
# x in [0.1, 1.0], |y| <= 0.6). Bases at (0, +-0.35). The TCP plane is z = 0.03: side grasps
# of a box whose centre is at z = 0.03 are reachable (numeric IK). Home: folded beside the
# base, off the plane; drop: stretched sideways beyond the plane's edge.
name: planar_dual
urdf: planar_dual.urdf
table_link: table
# The TCP cannot leave its plane: a grasped box is carried at grasp height (no lift).
lift_height: 0
# Every object lies in the arms' plane, so C-space is crowded: mcr needs a denser roadmap than
# its default (with 300 vertices Fig. 1 came out with two removals instead of the paper's one).
roadmap_size: 800
arms:
  R1:
    base_link: R1_base_link
    tip_link: R1_flange
    tcp_link: R1_tcp
    max_acceleration: 3.0
    home: [1.5707963267948966, 1.5707963267948966, 0.0]
    drop: [1.5707963267948966, 0.0, 0.0]
  R2:
    base_link: R2_base_link
    tip_link: R2_flange
    tcp_link: R2_tcp
    max_acceleration: 3.0
    home: [-1.5707963267948966, -1.5707963267948966, 0.0]
    drop: [-1.5707963267948966, 0.0, 0.0]
