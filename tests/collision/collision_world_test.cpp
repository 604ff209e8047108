#include "duet/collision/collision_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/fixtures.hpp"
#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"

namespace duet::collision {
namespace {

using testing::cell;
using testing::cylinder;
using testing::oneJointArm;
using testing::oneJointCell;
using testing::q1;
using testing::rotZ;
using testing::translation;
using testing::twoJointArm;

JointVector q2(double a, double b) { return (JointVector(2) << a, b).finished(); }

class BothPhases : public ::testing::TestWithParam<bool> {
 protected:
  // The hand-computed cases are about the exact geometry: no padding, samples by resolution.
  CollisionSettings settings() const {
    CollisionSettings s = testing::exactSettings();
    s.broad_phase = GetParam();
    return s;
  }
};

// Capsule r 0.05 against a cylinder r 0.03: the surfaces touch when the cylinder's axis is
// 0.08 from the capsule's segment. 1e-4 closer is a hit, 1e-4 farther a miss; the same at the
// capsule's end cap (x = 0.5 + 0.08) and below it (cylinder top at z = 0.45).
TEST_P(BothPhases, CapsuleJustTouchingVsJustMissingCylinder) {
  const robot::RobotModel robot = oneJointCell();
  const struct {
    double x, y, z;
  } contacts[] = {{0.3, 0.08, 0.5}, {0.58, 0.0, 0.5}, {0.3, 0.0, 0.35}};
  const Eigen::Vector3d outward[] = {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
  for (int k = 0; k < 3; ++k) {
    for (const double delta : {-1e-4, 1e-4}) {
      const Eigen::Vector3d c =
          Eigen::Vector3d(contacts[k].x, contacts[k].y, contacts[k].z) + delta * outward[k];
      scene::Scene scene;
      scene.objects = {cylinder("O1", c.x(), c.y(), c.z(), 0.03, 0.2)};
      CollisionWorld world(robot, scene, settings());
      const CheckResult r = world.checkState({0, q1(0.0)});
      EXPECT_FALSE(r.fixed_collision);
      EXPECT_EQ(r.hits.test(0), delta < 0) << "case " << k << " delta " << delta;
      // Rotated by the joint: the same contact a quarter turn around.
      scene::Scene turned = scene;
      turned.objects[0].pose = rotZ(M_PI / 2) * scene.objects[0].pose;
      CollisionWorld world2(robot, turned, settings());
      EXPECT_EQ(world2.checkState({0, q1(M_PI / 2)}).hits.test(0), delta < 0);
      EXPECT_FALSE(world2.checkState({0, q1(0.0)}).hits.test(0));
    }
  }
}

// Eight cylinders (r 0.03, h 0.2) around the capsule; by hand only 2 and 5 overlap it at
// q = 0 (axis distances 0.07 and 0.075 < 0.08), only 6 at q = pi.
TEST_P(BothPhases, ReportsExactlyTheObjectsHit) {
  const robot::RobotModel robot = oneJointCell();
  scene::Scene scene;
  scene.objects = {
      cylinder("O0", 0.3, 0.085, 0.5, 0.03, 0.2), cylinder("O1", 0.6, 0, 0.5, 0.03, 0.2),
      cylinder("O2", 0.2, 0.07, 0.5, 0.03, 0.2),  cylinder("O3", 0.3, -0.09, 0.5, 0.03, 0.2),
      cylinder("O4", 0.3, 0, 0.75, 0.03, 0.2),    cylinder("O5", 0.45, -0.075, 0.5, 0.03, 0.2),
      cylinder("O6", -0.1, 0, 0.5, 0.03, 0.2),    cylinder("O7", 0.3, 0, 0.3, 0.03, 0.2)};
  CollisionWorld world(robot, scene, settings());
  const CheckResult r = world.checkState({0, q1(0.0)});
  EXPECT_FALSE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{2, 5}));
  const CheckResult back = world.checkState({0, q1(M_PI)});
  EXPECT_EQ(members(back.hits), (std::vector<ObjectId>{6}));
  EXPECT_TRUE(world.checkState({0, q1(M_PI / 2)}).hits.none());
}

TEST_P(BothPhases, FixedObstaclesTableAndSelf) {
  scene::Scene scene;
  scene.fixed = {cylinder("post", 0.3, 0.07, 0.5, 0.03, 0.2)};
  scene.objects = {cylinder("O1", 0.3, -0.07, 0.5, 0.03, 0.2)};
  {
    const robot::RobotModel robot = oneJointCell();
    CollisionWorld world(robot, scene, settings());
    const CheckResult r = world.checkState({0, q1(0.0)});
    EXPECT_TRUE(r.fixed_collision);
    EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{0}));  // removables still all reported
    EXPECT_EQ(world.describeFixedCollision({0, q1(0.0)}), "'R1_link1/0' vs fixed object 'post'");
    EXPECT_FALSE(world.checkState({0, q1(M_PI)}).fixed_collision);
  }
  // The capsule's lowest point is 0.05 below the base: the table top (z = 0) is hit when the
  // base is at z = 0.0499, not at 0.0501.
  for (const double z : {0.0499, 0.0501}) {
    const robot::RobotModel robot =
        cell(oneJointArm("R1", translation(0, 0, z)), oneJointArm("R2", translation(0, 2, 0.5)));
    CollisionWorld world(robot, scene::Scene{}, settings());
    EXPECT_EQ(world.checkState({0, q1(0)}).fixed_collision, z < 0.05);
    if (z < 0.05) {
      EXPECT_EQ(world.describeFixedCollision({0, q1(0)}), "'R1_link1/0' vs table");
    }
  }
  // Folded back (q2 = pi) the palm lies on the upper arm: a self collision (the forearm/upper
  // arm pair is adjacent, not checked); at q2 = pi/2 the palm is 0.32 m away.
  const robot::RobotModel two =
      cell(twoJointArm("R1", translation(0, 0, 0.3)), twoJointArm("R2", translation(0, 2, 0.3)));
  CollisionWorld world(two, scene::Scene{}, settings());
  EXPECT_TRUE(world.checkState({0, q2(0.0, M_PI)}).fixed_collision);
  EXPECT_EQ(world.describeFixedCollision({0, q2(0.0, M_PI)}), "self 'R1_upper/0' vs 'R1_palm/0'");
  EXPECT_FALSE(world.checkState({0, q2(0.0, M_PI / 2)}).fixed_collision);
}

// Two-joint arm at z = 0.05, stretched out (q = 0): the TCP is at (0.76, 0, 0.05); object 0
// (r 0.03, h 0.1) stands on the table there, so the palm (x in [0.70, 0.74]) overlaps it.
TEST_P(BothPhases, AttachedObject) {
  const robot::RobotModel robot =
      cell(twoJointArm("R1", translation(0, 0, 0.05)), twoJointArm("R2", translation(0, 2, 0.3)));
  scene::Scene scene;
  scene.objects = {cylinder("O0", 0.76, 0, 0.05, 0.03, 0.1),
                   cylinder("O1", 0.81, 0, 0.05, 0.03, 0.1)};  // 0.05 from O0's axis
  scene.fixed = {cylinder("post", 0.4, -0.48, 0.1, 0.03, 0.2)};
  CollisionWorld world(robot, scene, settings());
  const JointVector straight = q2(0, 0);
  EXPECT_EQ(members(world.checkState({0, straight}).hits), (std::vector<ObjectId>{0}));

  Attachment att{0, Pose::Identity(), true};
  scene::Scene alone;
  alone.objects = {scene.objects[0]};
  CollisionWorld lone(robot, alone, settings());
  // Lifted from where it stands: touching the table is tolerated, so is 1 mm into it; 3 mm is not.
  CheckResult r = lone.checkState({0, straight, &att});
  EXPECT_FALSE(r.fixed_collision);
  EXPECT_TRUE(r.hits.none());  // never the attached object itself
  att.tcp_T_object = translation(0, 0, -0.001);
  EXPECT_FALSE(lone.checkState({0, straight, &att}).fixed_collision);
  att.tcp_T_object = translation(0, 0, -0.003);
  EXPECT_TRUE(lone.checkState({0, straight, &att}).fixed_collision);
  EXPECT_EQ(lone.describeFixedCollision({0, straight, &att}), "carried object vs table");
  // Carried elsewhere, it meets the padded table at its true size: standing on it is contact,
  // 3 mm above it (beyond the 2.5 mm padding) is not.
  att.lifting = false;
  att.tcp_T_object = Pose::Identity();
  EXPECT_TRUE(lone.checkState({0, straight, &att}).fixed_collision);
  att.tcp_T_object = translation(0, 0, 0.003);
  EXPECT_FALSE(lone.checkState({0, straight, &att}).fixed_collision);

  // The carried object overlaps O1 (axes 0.05 apart); the arm alone does not reach it.
  att.tcp_T_object = Pose::Identity();
  att.lifting = true;
  r = world.checkState({0, straight, &att});
  EXPECT_FALSE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{1}));

  // q2 = pi/2: the TCP's x axis is world +y, its y axis world -x; TCP at (0.4, 0.36, 0.05).
  // 0.36 back along the approach the object sits on the elbow, against the upper arm; 0.15
  // back only against the forearm, which the last joint moves with the hand: not checked.
  const JointVector bent = q2(0, M_PI / 2);
  att.tcp_T_object = translation(-0.36, 0, 0);
  EXPECT_TRUE(lone.checkState({0, bent, &att}).fixed_collision);
  EXPECT_EQ(lone.describeFixedCollision({0, bent, &att}), "carried object vs 'R1_upper/0'");
  att.tcp_T_object = translation(-0.15, 0, 0);
  EXPECT_FALSE(lone.checkState({0, bent, &att}).fixed_collision);
  // Carried onto the fixed post at (0.4, -0.48): q2 = -pi/2 puts the TCP at (0.4, -0.36), the
  // object 0.1 beyond it, 0.02 from the post's axis.
  att.tcp_T_object = translation(0.1, 0, 0);
  EXPECT_FALSE(world.checkState({0, q2(0, -M_PI / 2)}).fixed_collision);
  EXPECT_TRUE(world.checkState({0, q2(0, -M_PI / 2), &att}).fixed_collision);
  EXPECT_EQ(world.describeFixedCollision({0, q2(0, -M_PI / 2), &att}),
            "carried object vs fixed object 'post'");
  att.object = 5;
  EXPECT_THROW(lone.checkState({0, straight, &att}), Error);
}

// Objects (r 0.02) at 0.3 m from the joint axis, at 30, 60, 90 and 120 degrees. The capsule
// (r 0.05) passes within 0.07 of one when it is within asin(0.07/0.3) = 13.5 degrees of it.
TEST_P(BothPhases, MotionUnionAndResolution) {
  const robot::RobotModel robot = oneJointCell();
  scene::Scene scene;
  for (const double deg : {30.0, 60.0, 90.0, 120.0}) {
    const double a = deg * M_PI / 180;
    scene.objects.push_back(cylinder(std::string("O") + std::to_string(static_cast<int>(deg)),
                                     0.3 * std::cos(a), 0.3 * std::sin(a), 0.5, 0.02, 0.2));
  }
  CollisionWorld world(robot, scene, settings());
  CheckResult r = world.checkMotion({0, q1(0), q1(M_PI / 2)}, 0.01);
  EXPECT_FALSE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{0, 1, 2}));
  EXPECT_EQ(world.collisionChecks(), 159u);  // ceil((pi/2)/0.01) = 158 segments, both ends
  // One segment: only the ends are tested (90 degrees hits object 2, 0 degrees nothing).
  r = world.checkMotion({0, q1(0), q1(M_PI / 2)}, M_PI / 2);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{2}));
  EXPECT_EQ(world.collisionChecks(), 161u);
  // Two segments: 45 degrees is 15 degrees from objects 0 and 1: missed.
  r = world.checkMotion({0, q1(0), q1(M_PI / 2)}, M_PI / 4);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{2}));
  EXPECT_EQ(world.collisionChecks(), 164u);
  // Zero-length motion: one check.
  r = world.checkMotion({0, q1(M_PI / 2), q1(M_PI / 2)}, 0.01);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{2}));
  EXPECT_EQ(world.collisionChecks(), 165u);
  EXPECT_THROW(world.checkMotion({0, q1(0), q1(1)}, 0.0), Error);

  // A fixed post at 45 degrees: first hit at about 31.5 degrees. Stopping there, only object 0
  // (hit from 16.5 degrees) has been met; not stopping, the whole union.
  scene.fixed = {
      cylinder("post", 0.3 * std::cos(M_PI / 4), 0.3 * std::sin(M_PI / 4), 0.5, 0.02, 0.2)};
  CollisionWorld posted(robot, scene, settings());
  r = posted.checkMotion({0, q1(0), q1(M_PI / 2), nullptr, true}, 0.01);
  EXPECT_TRUE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{0}));
  const std::uint64_t stopped = posted.collisionChecks();
  EXPECT_GT(stopped, 50u);
  EXPECT_LT(stopped, 70u);  // 31.5 / (90 / 158) = 55.3: the 56th sample
  r = posted.checkMotion({0, q1(0), q1(M_PI / 2), nullptr, false}, 0.01);
  EXPECT_TRUE(r.fixed_collision);
  EXPECT_EQ(members(r.hits), (std::vector<ObjectId>{0, 1, 2}));
  EXPECT_EQ(posted.collisionChecks() - stopped, 159u);
}

// Arm 0 points along +x from the origin, arm 1 along -x from (1.1 + e, 0): their caps (at
// x = 0.55 and 0.55 + e) touch at e = 0.
TEST_P(BothPhases, ArmsCollide) {
  for (const double e : {-1e-4, 1e-4}) {
    const robot::RobotModel robot =
        cell(oneJointArm("R1", translation(0, 0, 0.5)),
             oneJointArm("R2", translation(1.1 + e, 0, 0.5) * rotZ(M_PI)));
    CollisionWorld world(robot, scene::Scene{}, settings());
    EXPECT_EQ(world.armsCollide({q1(0), nullptr, q1(0), nullptr}), e < 0);
    EXPECT_FALSE(world.armsCollide({q1(M_PI / 2), nullptr, q1(0), nullptr}));
    EXPECT_EQ(world.collisionChecks(), 2u);
  }
  // Arm 1 from x = 1.3: caps 0.2 apart. Each carries a sphere (r 0.05) 0.1 beyond its TCP:
  // centres at x = 0.65 and 0.65: only both together touch.
  const robot::RobotModel robot = cell(oneJointArm("R1", translation(0, 0, 0.5)),
                                       oneJointArm("R2", translation(1.3, 0, 0.5) * rotZ(M_PI)));
  scene::Scene scene;
  scene::Object ball;
  ball.id = "B0";
  ball.shape = Shape::sphere(0.05);
  ball.pose = translation(0.3, 0.8, 0.05);
  scene.objects = {ball, ball};
  scene.objects[1].id = "B1";
  scene.objects[1].pose = translation(0.6, 0.8, 0.05);
  CollisionWorld world(robot, scene, settings());
  const Attachment a0{0, translation(0.1, 0, 0)}, a1{1, translation(0.1, 0, 0)};
  EXPECT_FALSE(world.armsCollide({q1(0), nullptr, q1(0), nullptr}));
  EXPECT_FALSE(world.armsCollide({q1(0), &a0, q1(0), nullptr}));
  EXPECT_FALSE(world.armsCollide({q1(0), nullptr, q1(0), &a1}));
  EXPECT_TRUE(world.armsCollide({q1(0), &a0, q1(0), &a1}));
}

INSTANTIATE_TEST_SUITE_P(CollisionWorld, BothPhases, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "BroadPhase" : "FclOnly"; });

TEST(CollisionWorld, CountsChecksPerInstance) {
  const robot::RobotModel robot = oneJointCell();
  scene::Scene scene;
  CollisionWorld a(robot, scene, testing::exactSettings()),
      b(robot, scene, testing::exactSettings());
  for (int i = 0; i < 3; ++i) a.checkState({0, q1(0.1 * i)});
  b.checkMotion({1, q1(0), q1(1.0)}, 0.1);  // 10 segments, 11 configurations
  EXPECT_EQ(a.collisionChecks(), 3u);
  EXPECT_EQ(b.collisionChecks(), 11u);
  a.describeFixedCollision({0, q1(0)});  // diagnostics are not checks
  a.armsCollide({q1(0), nullptr, q1(0), nullptr});
  EXPECT_EQ(a.collisionChecks(), 4u);
  EXPECT_EQ(b.collisionChecks(), 11u);
  EXPECT_THROW(a.checkState({0, JointVector::Zero(2)}), Error);
  EXPECT_THROW(a.checkState({2, q1(0)}), Error);
}

// The bounding-volume shortcuts must not change any answer: random configurations of the
// two-joint arm among random cylinders, a fixed post and a carried box, both ways.
TEST(CollisionWorld, BroadPhaseAgreesWithFclEverywhere) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const robot::RobotModel robot = cell(twoJointArm("R1", translation(0, 0, 0.06)),
                                       twoJointArm("R2", translation(0.9, 0.1, 0.08) * rotZ(2.5)));
  scene::Scene scene;
  for (int i = 0; i < 20; ++i) {
    const double x = 0.5 + 0.4 * u(rng), y = 0.5 * u(rng), r = 0.02 + 0.02 * std::abs(u(rng));
    scene.objects.push_back(cylinder(std::string("O") + std::to_string(i), x, y, 0.06, r, 0.12));
  }
  scene::Object box;
  box.id = "B";
  box.shape = Shape::box(0.05, 0.03, 0.12);
  box.pose = translation(0.3, 0.9, 0.06);
  scene.objects.push_back(box);
  scene.fixed = {cylinder("post", 0.5, 0.2, 0.2, 0.02, 0.4)};
  CollisionWorld fast(robot, scene), slow(robot, scene, CollisionSettings{0.002, false});
  const Attachment att{20, translation(0.02, 0, 0.01) * rotZ(0.3)};
  int hits = 0, fixed = 0, touching = 0;
  for (int i = 0; i < 3000; ++i) {
    JointVector qa(2), qb(2);
    for (double* v : {&qa[0], &qa[1], &qb[0], &qb[1]}) *v = M_PI * u(rng);
    const Attachment* carried = i % 2 ? &att : nullptr;
    const int arm = i % 3 == 0 ? 1 : 0;
    const CheckResult f = fast.checkState({arm, qa, carried}),
                      s = slow.checkState({arm, qa, carried});
    ASSERT_EQ(f.fixed_collision, s.fixed_collision) << i;
    ASSERT_EQ(f.hits, s.hits) << i;
    const bool c = fast.armsCollide({qa, carried, qb, nullptr});
    ASSERT_EQ(c, slow.armsCollide({qa, carried, qb, nullptr})) << i;
    hits += static_cast<int>(f.hits.count());
    fixed += f.fixed_collision;
    touching += c;
  }
  EXPECT_GT(hits, 300);  // the sample exercises both answers
  EXPECT_GT(fixed, 300);
  EXPECT_LT(fixed, 2700);
  EXPECT_GT(touching, 30);
}

// Snapshots answer armsCollide as posing both arms does, in any order of reuse, carrying or not;
// and repeated configurations (armsCollide keeps an arm posed) change nothing either.
TEST(CollisionWorld, SnapshotsAndReposeGiveTheSameArmsCollide) {
  const robot::RobotModel robot = io::loadRobot("dual_ur5");
  scene::Scene scene;
  scene.objects.push_back(cylinder("O1", 0.6, 0.0, 0.07, 0.03, 0.14));
  CollisionWorld world(robot, scene), fresh(robot, scene);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Attachment held{0, translation(0.0, 0.0, 0.1)};
  std::vector<JointVector> q1, q2;
  for (int i = 0; i < 40; ++i) {
    JointVector a = robot.arms[0].home, b = robot.arms[1].home;
    for (int j = 0; j < 6; ++j) {
      a[j] += 1.5 * u(rng);
      b[j] += 1.5 * u(rng);
    }
    q1.push_back(a);
    q2.push_back(b);
  }
  std::vector<ArmSnapshot> s1, s2;
  for (std::size_t i = 0; i < q1.size(); ++i) {
    s1.push_back(world.snapshot({0, q1[i], i % 2 ? &held : nullptr}));
    s2.push_back(world.snapshot({1, q2[i], i % 3 ? nullptr : &held}));
  }
  int touching = 0;
  for (std::size_t i = 0; i < q1.size(); ++i)
    for (std::size_t j = 0; j < q2.size(); ++j) {
      const bool expected =
          fresh.armsCollide({q1[i], i % 2 ? &held : nullptr, q2[j], j % 3 ? nullptr : &held});
      ASSERT_EQ(world.armsCollide(s1[i], s2[j]), expected) << i << " " << j;
      ASSERT_EQ(world.armsCollide({q1[i], i % 2 ? &held : nullptr, q2[j], j % 3 ? nullptr : &held}),
                expected)
          << i << " " << j;
      world.checkState({0, q1[j % q1.size()]});  // other poses in between must not leak
      touching += expected;
    }
  EXPECT_GT(touching, 20);
  EXPECT_LT(touching, 1500);
  EXPECT_THROW(world.armsCollide(s2[0], s1[0]), Error);
}

// Padding: an obstacle 2 mm from the capsule's surface is a hit with the default 2.5 mm padding
// and a miss without; a carried object resting on the table is checked against the exact table.
TEST(CollisionWorld, PaddingInflatesObstaclesButNotTheTableForCarriedObjects) {
  const robot::RobotModel robot = oneJointCell();
  scene::Scene scene;
  // Arm 0's capsule (r 0.05) lies along x from the base at z = 0.5 when q = 0.
  scene.objects.push_back(cylinder("O1", 0.5, 0.082, 0.5, 0.03, 0.1));
  CollisionWorld padded(robot, scene), exact(robot, scene, testing::exactSettings());
  EXPECT_EQ(members(padded.checkState({0, q1(0)}).hits), (std::vector<ObjectId>{0}));
  EXPECT_TRUE(exact.checkState({0, q1(0)}).hits.none());
}

// certifyMotion's step bounds take distances from unit joint axes: a hand-built arm with a
// longer axis is refused with one line naming the joint.
TEST(CollisionWorld, RefusesNonUnitJointAxes) {
  robot::RobotModel robot = oneJointCell();
  robot.arms[0].joints[0].axis = Eigen::Vector3d(0, 0, 2);
  try {
    CollisionWorld world(robot, scene::Scene{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("R1_joint1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unit vector"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duet::collision
