// The private bounds certifyMotion relies on (src/collision/geometry.hpp), against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../src/collision/geometry.hpp"

namespace duet::collision::detail {
namespace {

/// Points on the surface of `shape` at `pose`, dense enough to approach every support value.
std::vector<Eigen::Vector3d> surfacePoints(const Shape& shape, const Pose& pose) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d& d = shape.dims;
  if (shape.type == ShapeType::Box) {  // the corners carry every support value of a box
    for (int k = 0; k < 8; ++k)
      out.push_back(pose * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * d.x(),
                                           (k & 2 ? 0.5 : -0.5) * d.y(),
                                           (k & 4 ? 0.5 : -0.5) * d.z()));
    return out;
  }
  const int n = 40;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      const double a = 2 * M_PI * u;
      switch (shape.type) {
        case ShapeType::Cylinder:
          out.push_back(
              Eigen::Vector3d(d.x() * std::cos(a), d.x() * std::sin(a), (v - 0.5) * d.y()));
          break;
        case ShapeType::Capsule: {
          const double polar = M_PI * v;
          const Eigen::Vector3d s(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                                  std::cos(polar));
          out.push_back(d.x() * s + Eigen::Vector3d(0, 0, (s.z() > 0 ? 0.5 : -0.5) * d.y()));
          break;
        }
        case ShapeType::Sphere:
        default: {
          const double polar = M_PI * v;
          out.push_back(d.x() * Eigen::Vector3d(std::sin(polar) * std::cos(a),
                                                std::sin(polar) * std::sin(a), std::cos(polar)));
        }
      }
    }
  for (auto& p : out) p = pose * p;
  return out;
}

TEST(Geometry, SupportMatchesTheShapesPoints) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<Shape> shapes = {Shape::box(0.1, 0.04, 0.3), Shape::cylinder(0.03, 0.15),
                                     Shape::capsule(0.05, 0.4), Shape::sphere(0.07)};
  for (const Shape& shape : shapes)
    for (int trial = 0; trial < 50; ++trial) {
      Pose pose = Pose::Identity();
      pose.linear() =
          Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
              .toRotationMatrix();
      pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      double best = -1e300;
      for (const auto& p : surfacePoints(shape, pose)) best = std::max(best, n.dot(p));
      const double s = support(shape, pose, n);
      EXPECT_GE(s, best - 1e-12);          // an upper bound of every point
      EXPECT_LE(s, best + 2e-3) << trial;  // and reached (up to the sampling)
    }
}

// The separating-axis gap along any direction never exceeds the true distance (here two
// spheres, whose distance is known exactly).
TEST(Geometry, SeparatingAxisGapIsALowerBound) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Shape a = Shape::sphere(0.1), b = Shape::sphere(0.05);
  for (int trial = 0; trial < 200; ++trial) {
    Pose pa = Pose::Identity(), pb = Pose::Identity();
    pa.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    pb.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double distance = (pa.translation() - pb.translation()).norm() - 0.15;
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double gap = -support(b, pb, -n) - support(a, pa, n);
    EXPECT_LE(gap, distance + 1e-12);
  }
}

}  // namespace
}  // namespace duet::collision::detail
