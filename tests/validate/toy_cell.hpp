#pragma once
// A hand-built planar dual arm over a table, for validator tests that must not depend on the
// shipped robot: each arm has two revolute joints about z at height 0.3 m, capsule links of
// 0.4 and 0.3 m and a box hand, the TCP 0.06 m beyond the flange; R1's base is at y = +0.5,
// R2's at y = -0.5. Objects stand 4 mm above the table (the toy grasps and carries them
// without lifting).

#include <cmath>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::testing {

inline Pose translation(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() << x, y, z;
  return p;
}

/// A capsule along the link's x axis from x0 to x1 (caps included).
inline robot::CollisionBody capsuleAlongX(std::string name, int link, double x0, double x1,
                                          double r) {
  robot::CollisionBody b;
  b.name = std::move(name);
  b.link = link;
  b.shape = Shape::capsule(r, x1 - x0 - 2 * r);
  b.origin =
      translation(0.5 * (x0 + x1), 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  return b;
}

inline robot::RobotModel toyRobot() {
  robot::RobotModel robot;
  robot.name = "toy_planar";
  for (int a = 0; a < kNumArms; ++a) {
    robot::ArmModel& arm = robot.arms[a];
    const std::string n = armName(a);
    arm.name = n;
    arm.base_link = n + "_base";
    arm.tip_link = n + "_flange";
    arm.base_pose = translation(0, a == 0 ? 0.5 : -0.5, 0.3);
    for (int j = 0; j < 2; ++j) {
      robot::ArmJoint joint;
      joint.name = n + "_joint" + std::to_string(j);
      joint.origin = j == 0 ? Pose::Identity() : translation(0.4, 0, 0);
      joint.limits = {-M_PI, M_PI, 1.0, 100.0};  // light: its test plans start at speed
      arm.joints.push_back(joint);
    }
    arm.links = {{n + "_upper", 0, Pose::Identity(), -1},
                 {n + "_fore", 1, Pose::Identity(), 0},
                 {n + "_flange", 1, translation(0.3, 0, 0), 1}};
    arm.tip = 2;
    arm.tip_to_tcp = translation(0.06, 0, 0);  // on the axis of an object 0.76 m out
    arm.bodies.push_back(capsuleAlongX(n + "_upper/0", 0, 0.0, 0.4, 0.03));
    arm.bodies.push_back(capsuleAlongX(n + "_fore/0", 1, 0.0, 0.3, 0.03));
    robot::CollisionBody hand;
    hand.name = n + "_hand/0";
    hand.link = 2;
    hand.shape = Shape::box(0.04, 0.08, 0.08);
    arm.bodies.push_back(hand);
    arm.self_pairs = {{0, 2}};
    arm.home = JointVector(2);
    arm.home << (a == 0 ? M_PI / 2 : -M_PI / 2), 0.0;
    arm.drop = arm.home;
  }
  robot.table = {0.2, 1.2, -1.0, 1.0, 0.05};
  robot::CollisionBody table;
  table.name = "table";
  table.shape = Shape::box(1.0, 2.0, 0.05);
  table.origin = translation(0.7, 0.0, -0.025);
  robot::CollisionBody mount;
  mount.name = "mount";
  mount.shape = Shape::box(0.1, 0.2, 0.3);
  mount.origin = translation(-0.1, 0.0, 0.15);
  robot.cell_bodies = {table, mount};
  return robot;
}

inline scene::Object cylinder(std::string id, double x, double y, double r = 0.03, double h = 0.4) {
  scene::Object o;
  o.id = std::move(id);
  o.shape = Shape::cylinder(r, h);
  o.pose = translation(x, y, h / 2 + 0.004);  // carried at this height: clear of the table
  return o;
}

/// T (target, reached by R1 at q = 0) and O (reached by R2 at q = 0).
inline scene::Scene toyScene() {
  scene::Scene s;
  s.name = "toy";
  s.robot = "toy_planar";
  s.objects = {cylinder("T", 0.76, 0.5), cylinder("O", 0.76, -0.5)};
  s.targets = {0};
  return s;
}

}  // namespace duet::testing
