#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "duet/grasp/grasps.hpp"

namespace duet::grasp {
namespace {

Pose at(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return p;
}

void expectRightHanded(const Pose& p) {
  const Eigen::Matrix3d r = p.linear();
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

// An upright cylinder (r 0.03, h 0.12) standing on the table at (0.5, 0.1), turned by 0.3 about
// its axis: 7 x 5 grasps, the TCP on the axis at 0.03, 0.045, 0.06, 0.075, 0.09 above the table,
// z up, x horizontal and pointing at the axis, the 7 directions 2 pi / 7 apart.
TEST(GraspFrames, CylinderSideGraspsWrapTheAxis) {
  scene::Object cyl;
  cyl.shape = Shape::cylinder(0.03, 0.12);
  cyl.pose = at(0.5, 0.1, 0.06, 0, 0, 0.3);
  const std::vector<Pose> frames = graspFrames(cyl);
  ASSERT_EQ(frames.size(), 35u);
  std::set<long> heights_mm10, angles;
  for (const Pose& f : frames) {
    const Pose w = cyl.pose * f;
    expectRightHanded(w);
    EXPECT_NEAR(w.translation().x(), 0.5, 1e-12);
    EXPECT_NEAR(w.translation().y(), 0.1, 1e-12);
    heights_mm10.insert(std::lround(w.translation().z() * 1e4));
    const Eigen::Vector3d x = w.linear().col(0), z = w.linear().col(2);
    EXPECT_NEAR((z - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(x.z(), 0.0, 1e-12);  // horizontal approach
    // Pointing at the axis: a point 0.1 behind the TCP along -x is 0.1 from the axis.
    const Eigen::Vector3d behind = w.translation() - 0.1 * x;
    EXPECT_NEAR(std::hypot(behind.x() - 0.5, behind.y() - 0.1), 0.1, 1e-12);
    const double a = std::atan2(x.y(), x.x());
    angles.insert(std::lround(std::fmod(a - 0.3 + 4 * M_PI, 2 * M_PI) / (2 * M_PI / 7)) % 7);
  }
  EXPECT_EQ(heights_mm10, (std::set<long>{300, 450, 600, 750, 900}));
  EXPECT_EQ(angles.size(), 7u);  // each multiple of 2 pi / 7 once (5 heights each)
}

// A box (0.04 x 0.06 x 0.10) lying on its side (rolled by pi/2: its y axis points down):
// its up axis is then its local y; grasps approach the 4 faces around it, TCP z up.
TEST(GraspFrames, BoxSideGraspsOnTheFourVerticalFaces) {
  scene::Object box;
  box.shape = Shape::box(0.04, 0.06, 0.10);
  box.pose = at(0.6, -0.2, 0.03, -M_PI / 2, 0, 0);  // local y -> world up
  GraspSettings settings;
  settings.heights = 3;
  const std::vector<Pose> frames = graspFrames(box, settings);
  ASSERT_EQ(frames.size(), 12u);
  std::set<long> heights_mm;
  int along_x = 0, along_y = 0;
  for (const Pose& f : frames) {
    const Pose w = box.pose * f;
    expectRightHanded(w);
    EXPECT_NEAR((w.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(w.translation().x(), 0.6, 1e-12);
    EXPECT_NEAR(w.translation().y(), -0.2, 1e-12);
    heights_mm.insert(std::lround(w.translation().z() * 1e3));
    const Eigen::Vector3d x = w.linear().col(0);
    // World face normals of this box: its x (world x) and its z (world -y... or +y).
    if (std::abs(std::abs(x.x()) - 1.0) < 1e-12) ++along_x;
    if (std::abs(std::abs(x.y()) - 1.0) < 1e-12) ++along_y;
  }
  EXPECT_EQ(along_x, 6);
  EXPECT_EQ(along_y, 6);
  // The box spans z in [0, 0.06]: 0.25, 0.5, 0.75 of it.
  EXPECT_EQ(heights_mm, (std::set<long>{15, 30, 45}));
}

TEST(GraspFrames, ListedGraspsAreUsedAsGiven) {
  scene::Object o;
  o.shape = Shape::box(0.05, 0.05, 0.1);
  o.grasps = {at(-0.09, 0, 0, 0, 0, 0), at(0, -0.09, 0.01, 0, 0, M_PI / 2)};
  const std::vector<Pose> frames = graspFrames(o);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[1].isApprox(o.grasps[1]));
}

}  // namespace
}  // namespace duet::grasp
