// Numeric (damped least squares) IK on the planar dual arm: side grasps of boxes on the plane.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::robot {
namespace {

const RobotModel& planar() {
  static const RobotModel model = io::loadRobot("planar_dual");
  return model;
}

// FK by hand: links 0.35, 0.30, 0.10, TCP 0.06 beyond the flange; all joint axes world z.
TEST(PlanarKinematics, ForwardByHand) {
  const ArmModel& arm = planar().arms[0];  // base at (0, 0.35, 0.03)
  JointVector q(3);
  q << M_PI / 2, -M_PI / 2, 0.0;
  // link 1 along +y to (0, 0.70), links 2-3 and TCP along +x: x = 0.30 + 0.10 + 0.06.
  const Pose t = tcpPose(arm, q);
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0.46, 0.70, 0.03), 1e-12));
  EXPECT_TRUE(t.linear().col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

// Side grasps of a box standing on the plane (centre at the arm's height 0.03): TCP x
// horizontal along the approach, z vertical. The set holds the elbow-up and -down branches
// and each solution reproduces the pose.
TEST(PlanarKinematics, SideGraspsOfBoxes) {
  const RobotModel& model = planar();
  std::mt19937_64 rng(7);
  int with_both_branches = 0, trials = 0;
  for (int a = 0; a < kNumArms; ++a) {
    const ArmModel& arm = model.arms[static_cast<std::size_t>(a)];
    for (int trial = 0; trial < 200; ++trial) {
      JointVector q(3);
      for (int j = 0; j < 3; ++j) {
        const auto& lim = arm.joints[static_cast<std::size_t>(j)].limits;
        q[j] = std::uniform_real_distribution<double>(std::max(lim.lower, -M_PI),
                                                      std::min(lim.upper, M_PI))(rng);
      }
      if (std::abs(q[1]) < 0.05) continue;  // near the stretched-out boundary
      const Pose target = tcpPose(arm, q);
      EXPECT_NEAR(target.translation().z(), 0.03, 1e-12);
      const auto solutions = inverseKinematics(arm, target);
      ++trials;
      ASSERT_FALSE(solutions.empty()) << q.transpose();
      double closest = 1e9;
      for (const auto& s : solutions) {
        const PoseError e = poseError(tcpPose(arm, s), target);
        EXPECT_LE(e.position, 1e-9);
        EXPECT_LE(e.rotation, 1e-9);
        EXPECT_TRUE(withinLimits(arm, s));
        closest = std::min(closest, (s - q).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(closest, 1e-6) << q.transpose();
      with_both_branches += solutions.size() >= 2;
    }
  }
  EXPECT_GT(with_both_branches, trials * 8 / 10);
}

// A grasp of a box at (0.5, 0.2) approached along +x: reachable; one out of reach: none; one
// at the wrong height: none (the TCP moves in the plane z = 0.03 only).
TEST(PlanarKinematics, BoxGraspReachability) {
  const ArmModel& arm = planar().arms[0];
  Pose grasp = Pose::Identity();
  grasp.translation() = Eigen::Vector3d(0.5 - 0.04, 0.2, 0.03);
  EXPECT_FALSE(inverseKinematics(arm, grasp).empty());
  Pose far = grasp;
  far.translation().x() = 1.5;
  EXPECT_TRUE(inverseKinematics(arm, far).empty());
  Pose high = grasp;
  high.translation().z() = 0.05;
  EXPECT_TRUE(inverseKinematics(arm, high).empty());
}

}  // namespace
}  // namespace duet::robot
