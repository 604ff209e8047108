// writeScene: the exact text of a small scene, and round trips through parseScene.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "duet/core/error.hpp"
#include "duet/io/scene_io.hpp"
#include "scene_test_text.hpp"

namespace duet::io {
namespace {

using namespace test;

void expectSameScene(const scene::Scene& a, const scene::Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.assign, b.assign);
  auto same = [](const std::vector<scene::Object>& x, const std::vector<scene::Object>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].id, y[i].id);
      EXPECT_EQ(x[i].shape.type, y[i].shape.type);
      EXPECT_TRUE(x[i].shape.dims.isApprox(y[i].shape.dims, 1e-14));
      EXPECT_TRUE(x[i].pose.isApprox(y[i].pose, 1e-11)) << x[i].id;
      ASSERT_EQ(x[i].grasps.size(), y[i].grasps.size());
      for (std::size_t g = 0; g < x[i].grasps.size(); ++g)
        EXPECT_TRUE(x[i].grasps[g].isApprox(y[i].grasps[g], 1e-11));
    }
  };
  same(a.objects, b.objects);
  same(a.fixed, b.fixed);
}

TEST(WriteScene, ExactTextOfASmallScene) {
  const scene::Scene s = parseScene(kValid + "assign: {O2: R2}\nseed: 7\n", "t.yaml");
  EXPECT_EQ(writeScene(s),
            "name: t\n"
            "robot: dual_ur5\n"
            "seed: 7\n"
            "objects:\n"
            "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.1, 0.075]}\n"
            "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.1, 0.075]}\n"
            "  - {id: O3, shape: box, size: [0.05, 0.05, 0.1], xyz: [0.7, 0, 0.05], rpy: [0, 0, "
            "0.3]}\n"
            "targets: [O1, O2]\n"
            "assign: {O2: R2}\n");
}

TEST(WriteScene, RoundTripsThroughParse) {
  for (const char* file : {"design_example.yaml", "block_style.yaml"}) {
    const scene::Scene original = loadScene(kTestScenes + file);
    const std::string text = writeScene(original);
    const scene::Scene again = parseScene(text, "written.yaml");
    expectSameScene(original, again);
    EXPECT_EQ(writeScene(again), text) << file;
  }
}

TEST(WriteScene, TiltedPosesAndAwkwardStringsRoundTrip) {
  scene::Scene s;
  s.name = "my scene: \"quoted\" \\ #1\t";
  s.robot = "../robots/dual ur5.urdf";
  s.seed = 123456789012345ull;
  std::mt19937_64 rng(3);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 30; ++i) {
    scene::Object o;
    o.id = (i % 3 == 0 ? "true" : i % 3 == 1 ? "7" : "x-") + std::to_string(i);
    o.shape = i % 2 ? Shape::box(u(0.01, 0.1), u(0.01, 0.1), u(0.01, 0.1))
                    : Shape::cylinder(u(0.01, 0.05), u(0.05, 0.2));
    o.pose.translation() = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(0, 1));
    o.pose.linear() =
        Eigen::Quaterniond(u(-1, 1), u(-1, 1), u(-1, 1), u(-1, 1)).normalized().toRotationMatrix();
    if (i % 5 == 0) {
      Pose g = Pose::Identity();
      g.linear() = Eigen::AngleAxisd(u(-3, 3), Eigen::Vector3d(u(-1, 1), 1, u(-1, 1)).normalized())
                       .toRotationMatrix();
      g.translation() = Eigen::Vector3d(u(-0.1, 0.1), 0, 0);
      o.grasps = {g, Pose::Identity()};
    }
    (i < 25 ? s.objects : s.fixed).push_back(o);
  }
  // Gimbal lock (pitch = +-pi/2) still round-trips as a rotation.
  s.objects[1].pose.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  s.targets = {3, 0};
  s.assign = {{0, 1}};
  const std::string text = writeScene(s);
  const scene::Scene again = parseScene(text, "w.yaml");
  expectSameScene(s, again);
  EXPECT_EQ(writeScene(again), text);
}

TEST(WriteScene, RefusesShapesTheFormatLacks) {
  scene::Scene s;
  s.name = "x";
  s.robot = "dual_ur5";
  scene::Object o;
  o.id = "c";
  o.shape = Shape::capsule(0.1, 0.2);
  s.objects = {o};
  s.targets = {0};
  EXPECT_THROW(writeScene(s), Error);
}

}  // namespace
}  // namespace duet::io
