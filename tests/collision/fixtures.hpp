#pragma once

// Hand-built robot cells and scenes for the collision and grasp tests: simple planar arms over
// the table whose geometry can be worked out on paper.

#include <Eigen/Geometry>
#include <string>

#include "duet/collision/collision_world.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::testing {

/// Exact geometry: no padding.
inline collision::CollisionSettings exactSettings() {
  collision::CollisionSettings s;
  s.padding = 0.0;
  return s;
}

inline Pose translation(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

inline Pose rotZ(double a) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

/// A capsule along the local x axis from x = x0 to x = x1 (the segment), in the link frame.
inline robot::CollisionBody capsuleAlongX(const std::string& name, int link, double x0, double x1,
                                          double radius) {
  robot::CollisionBody b;
  b.name = name;
  b.link = link;
  b.shape = Shape::capsule(radius, x1 - x0);
  b.origin = translation(0.5 * (x0 + x1), 0, 0);
  b.origin.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z -> x
  return b;
}

/// One revolute joint about world z at `base`, rotated by `yaw`: a single link whose capsule
/// (radius 0.05) spans x in [0.1, 0.5] of the link frame at the base's height; the flange at
/// x = 0.5, the TCP 0.05 further along x.
inline robot::ArmModel oneJointArm(const std::string& name, const Pose& base) {
  robot::ArmModel arm;
  arm.name = name;
  arm.base_link = name + "_base";
  arm.tip_link = name + "_flange";
  arm.base_pose = base;
  robot::ArmJoint j;
  j.name = name + "_joint1";
  arm.joints = {j};
  arm.links = {{name + "_link1", 0, Pose::Identity()},
               {name + "_flange", 0, translation(0.5, 0, 0)}};
  arm.tip = 1;
  arm.tip_to_tcp = translation(0.05, 0, 0);
  arm.bodies = {capsuleAlongX(name + "_link1/0", 0, 0.1, 0.5, 0.05)};
  arm.home = JointVector::Zero(1);
  arm.drop = JointVector::Zero(1);
  return arm;
}

/// Two revolute joints about z: upper arm 0.4 m (capsule r 0.04 over x in [0.05, 0.4]), forearm
/// 0.3 m (capsule r 0.04 over x in [0.05, 0.25]), and a hand: a palm box 0.04 x 0.1 x 0.08 at the
/// flange (x = 0.3 of the forearm), TCP 0.06 beyond the flange. Self pair: upper arm vs palm.
inline robot::ArmModel twoJointArm(const std::string& name, const Pose& base) {
  robot::ArmModel arm;
  arm.name = name;
  arm.base_link = name + "_base";
  arm.tip_link = name + "_flange";
  arm.base_pose = base;
  robot::ArmJoint j1, j2;
  j1.name = name + "_joint1";
  j2.name = name + "_joint2";
  j2.origin = translation(0.4, 0, 0);
  arm.joints = {j1, j2};
  arm.links = {{name + "_upper", 0, Pose::Identity()},
               {name + "_fore", 1, Pose::Identity()},
               {name + "_flange", 1, translation(0.3, 0, 0)}};
  arm.tip = 2;
  arm.tip_to_tcp = translation(0.06, 0, 0);
  robot::CollisionBody palm;
  palm.name = name + "_palm/0";
  palm.link = 2;
  palm.shape = Shape::box(0.04, 0.1, 0.08);
  palm.origin = translation(0.02, 0, 0);
  arm.bodies = {capsuleAlongX(name + "_upper/0", 0, 0.05, 0.4, 0.04),
                capsuleAlongX(name + "_fore/0", 1, 0.05, 0.25, 0.04), palm};
  arm.self_pairs = {{0, 2}};
  arm.home = JointVector::Zero(2);
  arm.drop = JointVector::Zero(2);
  return arm;
}

/// A cell of two arms far apart (arm 1 at y = 2) over the default table (x in [0, 1],
/// y in [-1, 1], top z = 0, 5 cm thick). No cell bodies besides the table.
inline robot::RobotModel cell(robot::ArmModel arm0, robot::ArmModel arm1) {
  robot::RobotModel m;
  m.name = "fixture";
  m.arms = {std::move(arm0), std::move(arm1)};
  return m;
}

inline scene::Object cylinder(const std::string& id, double x, double y, double z, double r,
                              double h) {
  scene::Object o;
  o.id = id;
  o.shape = Shape::cylinder(r, h);
  o.pose = translation(x, y, z);
  return o;
}

/// A one-joint arm's configuration.
inline JointVector q1(double a) { return JointVector::Constant(1, a); }

/// Arm 0: one joint at (0, 0, 0.5); its capsule (r 0.05) spans x in [0.1, 0.5] at y = 0,
/// z = 0.5 when q = 0. Arm 1 is parked at y = 2.
inline robot::RobotModel oneJointCell() {
  return cell(oneJointArm("R1", translation(0, 0, 0.5)), oneJointArm("R2", translation(0, 2, 0.5)));
}

}  // namespace duet::testing
