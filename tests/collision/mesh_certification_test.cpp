// Meshes as collision geometry: the private bounds on a convex hull against brute force over its
// vertices, and continuous certification on the official UR5 cell (every link a mesh hull)
// against dense sampling, as the primitive cell is tested in collision_world_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "../../src/collision/geometry.hpp"
#include "collision/fixtures.hpp"
#include "duet/collision/collision_world.hpp"
#include "duet/io/mesh_io.hpp"
#include "duet/io/paths.hpp"
#include "duet/io/robot_io.hpp"

namespace duet::collision {
namespace {

using testing::cylinder;
using testing::translation;

Pose randomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  p.translation() = Eigen::Vector3d(g(rng), g(rng), g(rng));
  return p;
}

Shape forearm() {
  return Shape::convex(io::loadConvexHull(
      io::resolveDataPath("robots/ur_description/meshes/ur5/collision/forearm.stl")));
}

// support, the box and the bounding capsule of a hull hold every vertex wherever it is placed;
// support is attained (it is the largest n . v, not a bound above it).
TEST(HullGeometry, BoundsHoldEveryVertex) {
  const Shape hull = forearm();
  const detail::BoundingCapsule cap = detail::boundingCapsule(hull);
  EXPECT_FALSE(cap.exact);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Pose pose = randomPose(rng);
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const detail::Aabb box = detail::shapeAabb(hull, pose);
    double best = -1e300;
    for (const auto& v : hull.hull->vertices) {
      const Eigen::Vector3d w = pose * v;
      best = std::max(best, n.dot(w));
      EXPECT_TRUE((w.array() >= box.lo.array() - 1e-12).all() &&
                  (w.array() <= box.hi.array() + 1e-12).all());
    }
    EXPECT_NEAR(detail::support(hull, pose, n), best, 1e-12);
  }
  double extent = 0.0;
  for (const auto& v : hull.hull->vertices) {
    EXPECT_LE(std::sqrt(detail::segmentDistanceSquared(v, v, cap.a, cap.b)), cap.radius + 1e-12);
    extent = std::max(extent, v.norm());
  }
  EXPECT_NEAR(detail::shapeExtent(hull), extent, 1e-12);
  // No looser than the capsule around the hull's box along its longest side.
  Eigen::Vector3d half = hull.hull->box_half;
  std::sort(half.data(), half.data() + 3);
  EXPECT_LE(cap.radius, std::hypot(half[0], half[1]) + 1e-12);
  EXPECT_LE((cap.b - cap.a).norm(), 2.0 * half[2]);
}

// A hull against a cylinder: touch (with its separating-axis shortcut) agrees with FCL's own
// answer on every one of 2000 placements, with and without the broad phase.
TEST(HullGeometry, CollisionWorldMatchesTheNarrowPhase) {
  robot::RobotModel robot = io::loadRobot("dual_ur5_official");
  scene::Scene scene;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> x(0.25, 0.9), y(-0.6, 0.6), z(0.1, 0.6);
  for (int i = 0; i < 12; ++i)
    scene.objects.push_back(
        cylinder("O" + std::to_string(i + 1), x(rng), y(rng), z(rng), 0.03, 0.15));
  CollisionSettings narrow;
  narrow.broad_phase = false;
  CollisionWorld fast(robot, scene), slow(robot, scene, narrow);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const ArmId arm = i % 2;
    JointVector q = robot.arms[arm].home;
    for (int j = 0; j < 6; ++j) q[j] += 1.5 * u(rng);
    const auto a = fast.checkState({arm, q}), b = slow.checkState({arm, q});
    EXPECT_EQ(a.hits, b.hits) << "state " << i;
    EXPECT_EQ(a.fixed_collision, b.fixed_collision) << "state " << i;
    hits += static_cast<int>(a.hits.count());
  }
  EXPECT_GT(hits, 100);
}

// As CertifyMotionBracketedByDenseSampling, on the official UR5s: certifyMotion reports
// everything sampling every 0.002 rad finds, and nothing the same sampling does not find with
// the obstacles inflated by the margin plus the displacement between samples.
TEST(MeshCertification, BracketedByDenseSampling) {
  const robot::RobotModel robot = io::loadRobot("dual_ur5_official");
  scene::Scene scene;
  int id = 1;
  for (double x : {0.3, 0.45, 0.6, 0.75})
    for (double y : {-0.45, -0.15, 0.15, 0.45})
      scene.objects.push_back(cylinder("O" + std::to_string(id++), x, y, 0.2, 0.03, 0.4));
  // The references test every pair in FCL's narrow phase: none of the planner's own bounds.
  CollisionSettings narrow, inflated;
  narrow.broad_phase = inflated.broad_phase = false;
  inflated.padding += inflated.certify_margin + 0.004;
  CollisionWorld world(robot, scene), dense(robot, scene, narrow), loose(robot, scene, inflated);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Attachment held{0, translation(0.0, 0.0, 0.08)};
  int hits = 0, fixed = 0;
  for (int i = 0; i < 80; ++i) {
    const ArmId arm = i % 2;
    JointVector a = robot.arms[arm].home, b = a;
    for (int j = 0; j < 6; ++j) {
      a[j] += 1.2 * u(rng);
      b[j] = a[j] + 0.5 * u(rng);
    }
    const Attachment* att = i % 3 == 0 ? &held : nullptr;
    const auto c = world.certifyMotion({arm, a, b, att, false});
    const auto d = dense.checkMotion({arm, a, b, att, false}, 0.002);
    const auto l = loose.checkMotion({arm, a, b, att, false}, 0.002);
    SCOPED_TRACE("motion " + std::to_string(i));
    EXPECT_TRUE(isSubset(d.hits, c.hits));
    EXPECT_TRUE(isSubset(c.hits, l.hits));
    EXPECT_TRUE(!d.fixed_collision || c.fixed_collision);
    EXPECT_TRUE(!c.fixed_collision || l.fixed_collision);
    hits += static_cast<int>(c.hits.count());
    fixed += c.fixed_collision;
  }
  EXPECT_GT(hits, 20);  // the sample exercises both answers
  EXPECT_GT(fixed, 5);
  EXPECT_LT(fixed, 70);
}

// Thin posts (2 mm) between which a motion can pass between samples: certifyMotion must find
// every post that sampling every 0.0005 rad finds the mesh arm sweeping through.
TEST(MeshCertification, MissesNoThinPost) {
  const robot::RobotModel robot = io::loadRobot("dual_ur5_official");
  scene::Scene scene;
  int id = 1;
  for (double x = 0.2; x < 0.95; x += 0.15)
    for (double y = -0.6; y < 0.65; y += 0.15)
      scene.objects.push_back(cylinder("P" + std::to_string(id++), x, y, 0.45, 0.002, 0.9));
  CollisionSettings settings = testing::exactSettings(), narrow = settings;
  narrow.broad_phase = false;  // the reference shares none of the planner's bounds
  CollisionWorld world(robot, scene, settings), dense(robot, scene, narrow);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0;
  for (int i = 0; i < 60; ++i) {
    const ArmId arm = i % 2;
    JointVector a = robot.arms[arm].home, b = a;
    for (int j = 0; j < 6; ++j) {
      a[j] += 1.0 * u(rng);
      b[j] = a[j] + 0.6 * u(rng);
    }
    const auto c = world.certifyMotion({arm, a, b, nullptr, false});
    const auto d = dense.checkMotion({arm, a, b, nullptr, false}, 0.0005);
    SCOPED_TRACE("motion " + std::to_string(i));
    EXPECT_TRUE(isSubset(d.hits, c.hits));
    EXPECT_TRUE(!d.fixed_collision || c.fixed_collision);
    found += static_cast<int>(d.hits.count());
  }
  EXPECT_GT(found, 40);
}

}  // namespace
}  // namespace duet::collision
