// A program built against the installed Duet (find_package(duet)): loads the shipped cell and
// checks forward kinematics at q = 0 against the hand-computed UR5 flange position.
#include <cmath>
#include <iostream>

#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: consumer DUET_DATA_DIR/robots/dual_ur5.yaml\n";
    return 2;
  }
  const duet::robot::RobotModel robot = duet::io::loadRobot(argv[1]);
  const auto& arm = robot.arms[0];
  const duet::JointVector q = duet::JointVector::Zero(arm.dof());
  // In the arm's base frame the flange is at (a2 + a3, -(d4 + d6), d1 - d5).
  const Eigen::Vector3d p = arm.base_pose.inverse() * duet::robot::flangePose(arm, q).translation();
  const Eigen::Vector3d expected(arm.ur.a2 + arm.ur.a3, -(arm.ur.d4 + arm.ur.d6),
                                 arm.ur.d1 - arm.ur.d5);
  std::cout << "flange " << p.transpose() << "\n";
  return (p - expected).norm() < 1e-9 ? 0 : 1;
}
