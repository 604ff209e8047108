// The dual_ur5 cell's layout: home and drop configurations free of self and cell collisions
// (conservative capsule geometry, independent of the collision module), home clear of the
// table, drop outside it; model structure (links, bodies, pairs, exclusions, table).

#include <gtest/gtest.h>

#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"
#include "robot/geometry_check.hpp"

namespace duet::robot {
namespace {

const RobotModel& dualUr5() {
  static const RobotModel model = io::loadRobot("dual_ur5");
  return model;
}

TEST(Cell, Structure) {
  const RobotModel& model = dualUr5();
  EXPECT_EQ(model.name, "dual_ur5");
  EXPECT_EQ(model.armIndex("R1"), 0);
  EXPECT_EQ(model.armIndex("R2"), 1);
  EXPECT_DOUBLE_EQ(model.table.x_min, 0.2);
  EXPECT_DOUBLE_EQ(model.table.x_max, 1.1);
  EXPECT_DOUBLE_EQ(model.table.y_min, -0.8);
  EXPECT_DOUBLE_EQ(model.table.y_max, 0.8);
  EXPECT_EQ(model.cell_bodies.size(), 2u);  // mount and table
  for (const auto& arm : model.arms) {
    EXPECT_EQ(arm.dof(), 6);
    EXPECT_EQ(arm.jointNames()[0], arm.name + "_shoulder_pan_joint");
    EXPECT_EQ(arm.jointNames()[5], arm.name + "_wrist_3_joint");
    EXPECT_EQ(arm.bodies.size(),
              20u);  // base, 6 link capsules, palm, 3 fingers x 2, open and closed
    EXPECT_NEAR(arm.joints[2].limits.upper, M_PI, 1e-12);
    EXPECT_NEAR(arm.joints[0].limits.lower, -2 * M_PI, 1e-12);
    EXPECT_DOUBLE_EQ(arm.joints[0].limits.max_velocity, 3.15);
    EXPECT_DOUBLE_EQ(arm.joints[0].limits.max_acceleration, 3.0);
    int capsules = 0, open = 0, closed = 0;
    for (const auto& body : arm.bodies) {
      capsules += body.shape.type == ShapeType::Capsule;
      open += body.preshape == robot::HandPreshape::Open;
      closed += body.preshape == robot::HandPreshape::Closed;
    }
    EXPECT_EQ(capsules, 18);
    EXPECT_EQ(open, 6);
    EXPECT_EQ(closed, 6);
    // Self pairs: never rigidly joined (same joint) or URDF parent and child, never an open and
    // a closed finger; wrist 2 and the palm (not parent and child: the flange lies between its
    // child wrist 3 and the hand) are a pair, wrist 2 and wrist 3 are not.
    const auto body = [&](const std::string& name) {
      for (std::size_t i = 0; i < arm.bodies.size(); ++i)
        if (arm.bodies[i].name == name) return static_cast<int>(i);
      return -1;
    };
    const auto paired = [&](int a, int b) {
      for (auto [i, j] : arm.self_pairs)
        if ((i == a && j == b) || (i == b && j == a)) return true;
      return false;
    };
    for (const auto& [a, b] : arm.self_pairs) {
      const auto& ba = arm.bodies[static_cast<std::size_t>(a)];
      const auto& bb = arm.bodies[static_cast<std::size_t>(b)];
      const auto& la = arm.links[static_cast<std::size_t>(ba.link)];
      const auto& lb = arm.links[static_cast<std::size_t>(bb.link)];
      EXPECT_NE(la.joint, lb.joint);
      EXPECT_NE(la.parent, bb.link);
      EXPECT_NE(lb.parent, ba.link);
      EXPECT_FALSE(ba.preshape != bb.preshape && ba.preshape != robot::HandPreshape::Any &&
                   bb.preshape != robot::HandPreshape::Any);
    }
    const std::string n = arm.name;
    EXPECT_TRUE(paired(body(n + "_wrist_2_capsule"), body(n + "_palm")));
    EXPECT_FALSE(paired(body(n + "_wrist_2_capsule"), body(n + "_wrist_3_capsule")));
    EXPECT_FALSE(paired(body(n + "_forearm_capsule"), body(n + "_wrist_1_capsule")));  // excluded
    EXPECT_FALSE(arm.self_pairs.empty());
    // The base is excluded against the mount only.
    ASSERT_EQ(arm.cell_exclusions.size(), 1u);
    EXPECT_EQ(arm.bodies[static_cast<std::size_t>(arm.cell_exclusions[0].first)].name,
              arm.name + "_base");
    EXPECT_EQ(model.cell_bodies[static_cast<std::size_t>(arm.cell_exclusions[0].second)].name,
              "mount");
  }
  // R1 on the robot's left (+y), R2 on its right.
  EXPECT_GT(model.arms[0].base_pose.translation().y(), 0.0);
  EXPECT_LT(model.arms[1].base_pose.translation().y(), 0.0);
}

TEST(Cell, HomeAndDropAreFree) {
  const RobotModel& model = dualUr5();
  for (const auto& arm : model.arms) {
    for (const JointVector* q : {&arm.home, &arm.drop}) {
      EXPECT_TRUE(withinLimits(arm, *q));
      EXPECT_GT(testing::selfClearance(arm, *q), 0.0) << arm.name;
      EXPECT_GT(testing::cellClearance(model, arm, *q), 0.0) << arm.name;
      EXPECT_GT(testing::handLowestZ(arm, *q), 0.1) << arm.name;
    }
    // Home: the hand behind the table's edge, high above it.
    const Pose home = tcpPose(arm, arm.home);
    EXPECT_LT(home.translation().x(), model.table.x_min);
    // Drop: the hand beside the robot, outside the table and beyond the mount.
    const Pose drop = tcpPose(arm, arm.drop);
    EXPECT_LT(drop.translation().x(), model.table.x_min);
    EXPECT_GT(std::abs(drop.translation().y()), 0.6);
    EXPECT_EQ(drop.translation().y() > 0, arm.name == "R1");
  }
  // The two arms clear each other in every home/drop combination.
  const auto& r1 = model.arms[0];
  const auto& r2 = model.arms[1];
  for (const JointVector* q1 : {&r1.home, &r1.drop})
    for (const JointVector* q2 : {&r2.home, &r2.drop})
      EXPECT_GT(testing::armArmClearance(r1, *q1, r2, *q2), 0.05);
}

// The conservative checks do detect contact: the arm folded into its own base, and the hand
// pushed into the table.
TEST(Cell, ChecksDetectCollisions) {
  const RobotModel& model = dualUr5();
  const auto& arm = model.arms[0];
  JointVector folded(6);
  folded << 0.0, -0.3, 3.0, 0.0, 0.0, 0.0;  // forearm folded back onto the upper arm / base
  EXPECT_LT(testing::selfClearance(arm, folded), 0.0);
  const auto into_table = inverseKinematics(
      arm,
      Pose(Eigen::Translation3d(0.5, 0.3, 0.0) * Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitZ())));
  ASSERT_FALSE(into_table.empty());
  for (const auto& q : into_table) EXPECT_LT(testing::cellClearance(model, arm, q), 0.0);
}

}  // namespace
}  // namespace duet::robot
