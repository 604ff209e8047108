#include <gtest/gtest.h>

#include <random>

#include "duet/collision/collision_world.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::collision {
namespace {

const robot::RobotModel& dualUr5() {
  static const robot::RobotModel robot = io::loadRobot("dual_ur5");
  return robot;
}

scene::Object cylinderAt(const std::string& id, const Eigen::Vector3d& centre, double r, double h) {
  scene::Object o;
  o.id = id;
  o.shape = Shape::cylinder(r, h);
  o.pose = Pose::Identity();
  o.pose.translation() = centre;
  return o;
}

/// World centre of the body named `name` of `arm` at `q` (from FK and the model only).
Eigen::Vector3d bodyCentre(const robot::ArmModel& arm, const JointVector& q,
                           const std::string& name) {
  std::vector<Pose> poses(arm.links.size());
  robot::forwardKinematics(arm, q.data(), poses.data());
  for (const auto& b : arm.bodies)
    if (b.name == name) return (poses[b.link] * b.origin).translation();
  ADD_FAILURE() << "no body " << name;
  return Eigen::Vector3d::Zero();
}

TEST(DualUr5Collision, HomesAreFreeAndApart) {
  const robot::RobotModel& robot = dualUr5();
  CollisionWorld world(robot, scene::Scene{});
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    EXPECT_EQ(world.describeFixedCollision({arm, robot.arms[arm].home}), "");
    EXPECT_EQ(world.describeFixedCollision({arm, robot.arms[arm].drop}), "");
  }
  EXPECT_FALSE(world.armsCollide({robot.arms[0].home, nullptr, robot.arms[1].home, nullptr}));
}

// R1 at home: objects 2 and 5 (small cylinders) centred on its upper-arm and wrist-2 bodies'
// centres are hit; six cylinders standing on the table at x >= 0.4 are far from the folded arm.
TEST(DualUr5Collision, ReportsExactlyTheObjectsOnTheArm) {
  const robot::RobotModel& robot = dualUr5();
  const robot::ArmModel& r1 = robot.arms[0];
  scene::Scene scene;
  for (int i = 0; i < 8; ++i)
    scene.objects.push_back(cylinderAt(std::string("O") + std::to_string(i),
                                       {0.4 + 0.06 * i, 0.3 - 0.05 * i, 0.06}, 0.03, 0.12));
  scene.objects[2] = cylinderAt("O2", bodyCentre(r1, r1.home, "R1_upper_arm_capsule"), 0.02, 0.04);
  scene.objects[5] = cylinderAt("O5", bodyCentre(r1, r1.home, "R1_wrist_2_capsule"), 0.02, 0.04);
  CollisionWorld world(robot, scene);
  const CheckResult r = world.checkState({0, r1.home});
  EXPECT_FALSE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{2, 5}));
  EXPECT_TRUE(world.checkState({1, robot.arms[1].home}).hits.none());
}

// The shortcuts of the broad phase never change an answer on the real cell: random
// configurations of both arms among 20 cylinders, carrying or not, and arm against arm.
TEST(DualUr5Collision, BroadPhaseAgreesWithFcl) {
  const robot::RobotModel& robot = dualUr5();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.3, 0.9), uy(-0.5, 0.5), ur(0.02, 0.04);
  scene::Scene scene;
  for (int i = 0; i < 20; ++i) {
    const double x = ux(rng), y = uy(rng), r = ur(rng);
    scene.objects.push_back(
        cylinderAt(std::string("O") + std::to_string(i), {x, y, 0.06}, r, 0.12));
  }
  scene.fixed = {cylinderAt("post", {0.6, 0.0, 0.2}, 0.02, 0.4)};
  CollisionWorld fast(robot, scene), slow(robot, scene, CollisionSettings{0.002, false});
  std::uniform_real_distribution<double> uq(-M_PI, M_PI);
  const Attachment att{4, Pose(Eigen::Translation3d(0.0, 0.0, 0.01))};
  int fixed = 0, hits = 0, touching = 0;
  for (int i = 0; i < 600; ++i) {
    JointVector qa(6), qb(6);
    for (int j = 0; j < 6; ++j) qa[j] = uq(rng);
    for (int j = 0; j < 6; ++j) qb[j] = uq(rng);
    // Half of the samples near home, where the arm is among the objects less often.
    if (i % 2) qa = robot.arms[0].home + 0.4 * qa;
    const Attachment* carried = i % 3 == 0 ? &att : nullptr;
    const ArmId arm = i % 4 == 0 ? 1 : 0;
    const CheckResult f = fast.checkState({arm, qa, carried}),
                      s = slow.checkState({arm, qa, carried});
    ASSERT_EQ(f.fixed_collision, s.fixed_collision) << i;
    ASSERT_EQ(f.hits, s.hits) << i;
    const bool c = fast.armsCollide({qa, carried, qb, nullptr});
    ASSERT_EQ(c, slow.armsCollide({qa, carried, qb, nullptr})) << i;
    fixed += f.fixed_collision;
    hits += static_cast<int>(f.hits.count());
    touching += c;
  }
  EXPECT_GT(fixed, 50);
  EXPECT_LT(fixed, 550);
  EXPECT_GT(hits, 20);
  EXPECT_GT(touching, 5);
}

}  // namespace
}  // namespace duet::collision
