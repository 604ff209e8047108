#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::robot {
namespace {

const RobotModel& dualUr5() {
  static const RobotModel model = io::loadRobot("dual_ur5");
  return model;
}

double wrappedDistance(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (int j = 0; j < a.size(); ++j)
    worst = std::max(worst, std::abs(std::remainder(a[j] - b[j], 2 * M_PI)));
  return worst;
}

TEST(UrInverseKinematics, ParametersReadFromTheUrdf) {
  const auto& ur = dualUr5().arms[0].ur;
  EXPECT_TRUE(dualUr5().arms[0].has_ur_kinematics);
  EXPECT_DOUBLE_EQ(ur.d1, 0.089159);
  EXPECT_DOUBLE_EQ(ur.a2, -0.425);
  EXPECT_DOUBLE_EQ(ur.a3, -0.39225);
  EXPECT_DOUBLE_EQ(ur.d4, 0.10915);
  EXPECT_NEAR(ur.d5, 0.09465, 1e-15);
  EXPECT_DOUBLE_EQ(ur.d6, 0.0823);
}

// Random configurations -> TCP pose -> IK: every solution reproduces the pose to 1e-9 and one
// of them is the configuration the pose came from (modulo 2*pi).
TEST(UrInverseKinematics, RoundTripOnRandomPoses) {
  std::mt19937_64 rng(42);
  int total_solutions = 0;
  for (int arm_index = 0; arm_index < kNumArms; ++arm_index) {
    const ArmModel& arm = dualUr5().arms[static_cast<std::size_t>(arm_index)];
    for (int trial = 0; trial < 3000; ++trial) {
      JointVector q(6);
      for (int j = 0; j < 6; ++j) {
        const auto& lim = arm.joints[static_cast<std::size_t>(j)].limits;
        q[j] = std::uniform_real_distribution<double>(lim.lower, lim.upper)(rng);
      }
      const Pose target = tcpPose(arm, q);
      const auto solutions = inverseKinematics(arm, target);
      ASSERT_FALSE(solutions.empty()) << "trial " << trial;
      ASSERT_LE(solutions.size(), 8u);
      double closest = 1e9;
      for (const auto& s : solutions) {
        EXPECT_TRUE(withinLimits(arm, s));
        const PoseError e = poseError(tcpPose(arm, s), target);
        EXPECT_LE(e.position, 1e-9);
        EXPECT_LE(e.rotation, 1e-9);
        closest = std::min(closest, wrappedDistance(s, q));
      }
      EXPECT_LT(closest, 1e-6) << "trial " << trial << " q = " << q.transpose();
      total_solutions += static_cast<int>(solutions.size());
    }
  }
  // Generic poses have 8 solutions (elbow limited to +-pi keeps every branch).
  EXPECT_GT(total_solutions, 6 * 7 * 1000);
}

// Solutions are distinct and each joint is taken in (-pi, pi] (all limits allow it).
TEST(UrInverseKinematics, RepresentativesClosestToZero) {
  const ArmModel& arm = dualUr5().arms[0];
  JointVector q(6);
  q << 5.0, -4.0, 2.5, 6.0, -5.5, 3.5;
  const auto solutions = inverseKinematics(arm, tcpPose(arm, q));
  ASSERT_EQ(solutions.size(), 8u);
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    EXPECT_LE(solutions[i].cwiseAbs().maxCoeff(), M_PI + 1e-12);
    for (std::size_t k = i + 1; k < solutions.size(); ++k)
      EXPECT_GT((solutions[i] - solutions[k]).cwiseAbs().maxCoeff(), 1e-6);
  }
  // nearestEquivalent brings a representative back to the original +-2pi values.
  double best = 1e9;
  for (const auto& s : solutions) best = std::min(best, (nearestEquivalent(arm, s, q) - q).norm());
  EXPECT_LT(best, 1e-6);
}

// Wrist singularity (q5 = 0): the joint-6 axis is parallel to joints 2-4, so q2, q3, q4, q6 form
// a one-parameter family. IK fixes q6 = singular_q6; each solution keeps the pose, and with
// singular_q6 = q6 of the source configuration the set contains that configuration.
TEST(UrInverseKinematics, WristSingularity) {
  const ArmModel& arm = dualUr5().arms[1];
  JointVector q(6);
  q << 0.4, -1.2, 1.1, -0.6, 0.0, 0.9;
  const Pose target = tcpPose(arm, q);
  for (double q6 : {0.0, 1.3, 0.9}) {
    IkSettings settings;
    settings.singular_q6 = q6;
    const auto solutions = inverseKinematics(arm, target, settings);
    ASSERT_FALSE(solutions.empty());
    double closest = 1e9;
    for (const auto& s : solutions) {
      const PoseError e = poseError(tcpPose(arm, s), target);
      EXPECT_LE(e.position, 1e-9);
      EXPECT_LE(e.rotation, 1e-9);
      if (std::abs(std::sin(s[4])) < 1e-9) {
        EXPECT_NEAR(s[5], q6, 1e-12);
      }
      closest = std::min(closest, wrappedDistance(s, q));
    }
    if (q6 == 0.9) {
      EXPECT_LT(closest, 1e-9);
    }
  }
}

// Out of reach: no solution, no exception.
TEST(UrInverseKinematics, UnreachablePoseHasNoSolution) {
  const ArmModel& arm = dualUr5().arms[0];
  Pose far = arm.base_pose;
  far.translation() += Eigen::Vector3d(1.5, 0.0, 0.3);
  EXPECT_TRUE(inverseKinematics(arm, far).empty());
}

// Fully stretched arm (elbow at 0, on the boundary of the workspace): found, to tolerance.
TEST(UrInverseKinematics, StretchedElbow) {
  const ArmModel& arm = dualUr5().arms[0];
  JointVector q(6);
  q << 0.2, -0.5, 0.0, 0.3, 1.0, -0.4;
  const Pose target = tcpPose(arm, q);
  const auto solutions = inverseKinematics(arm, target);
  ASSERT_FALSE(solutions.empty());
  double closest = 1e9;
  for (const auto& s : solutions) closest = std::min(closest, wrappedDistance(s, q));
  EXPECT_LT(closest, 1e-6);
}

}  // namespace
}  // namespace duet::robot
