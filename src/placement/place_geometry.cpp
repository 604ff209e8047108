#include "place_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace duet::placement {

double restOffset(const Shape& shape, const Eigen::Matrix3d& r) {
  const Eigen::Vector3d axis = r.col(2);
  const double az = std::min(1.0, std::abs(axis.z()));
  const double across = std::sqrt(std::max(0.0, 1.0 - az * az));
  switch (shape.type) {
    case ShapeType::Box:
      return 0.5 * (r.row(2).cwiseAbs().dot(shape.dims));
    case ShapeType::Cylinder:
      return 0.5 * shape.dims[1] * az + shape.dims[0] * across;
    case ShapeType::Capsule:
      return 0.5 * shape.dims[1] * az + shape.dims[0];
    case ShapeType::Sphere:
      return shape.dims[0];
    case ShapeType::Hull: {
      double low = 0.0;
      for (const Eigen::Vector3d& v : shape.hull->vertices) low = std::min(low, (r * v).z());
      return -low;
    }
  }
  return 0.0;
}

Eigen::AlignedBox3d localBox(const Shape& shape) {
  const double r = shape.dims[0], l = shape.dims[1];
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (shape.type) {
    case ShapeType::Box:
      half = 0.5 * shape.dims;
      break;
    case ShapeType::Cylinder:
      half = {r, r, 0.5 * l};
      break;
    case ShapeType::Capsule:
      half = {r, r, 0.5 * l + r};
      break;
    case ShapeType::Sphere:
      half = {r, r, r};
      break;
    case ShapeType::Hull:
      return {shape.hull->box_center - shape.hull->box_half,
              shape.hull->box_center + shape.hull->box_half};
  }
  return {-half, half};
}

double footprint(const Shape& shape, const Eigen::Matrix3d& r) {
  const double az = std::min(1.0, std::abs(r.col(2).z()));
  const double across = std::sqrt(std::max(0.0, 1.0 - az * az));
  switch (shape.type) {
    case ShapeType::Box: {
      double far = 0.0;
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1}) {
            const Eigen::Vector3d c =
                r * (0.5 * Eigen::Vector3d(sx * shape.dims.x(), sy * shape.dims.y(),
                                           sz * shape.dims.z()));
            far = std::max(far, c.head<2>().norm());
          }
      return far;
    }
    case ShapeType::Cylinder:
    case ShapeType::Capsule:
      return shape.dims[0] + 0.5 * shape.dims[1] * across;
    case ShapeType::Sphere:
      return shape.dims[0];
    case ShapeType::Hull: {
      double far = 0.0;
      for (const Eigen::Vector3d& v : shape.hull->vertices)
        far = std::max(far, (r * v).head<2>().norm());
      return far;
    }
  }
  return 0.0;
}

Pose placedPose(const Pose& original, double x, double y, double turn, double rest) {
  Pose p = Pose::Identity();
  p.linear() =
      Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * original.linear();
  p.translation() = Eigen::Vector3d(x, y, rest);
  return p;
}

std::vector<Spot> placeSpots(const robot::Table& table,
                             const std::vector<scene::PlaceRegion>& regions,
                             const scene::Object& object, const Pose& tcp_at_grasp,
                             const Eigen::Vector3d& arm_base, double step) {
  const double r = footprint(object.shape, object.pose.linear());
  std::vector<scene::PlaceRegion> areas = regions;
  if (areas.empty()) areas.push_back({table.x_min, table.x_max, table.y_min, table.y_max, 0});
  const Eigen::Vector2d at = object.pose.translation().head<2>();
  const Eigen::Vector2d base = arm_base.head<2>();
  const Eigen::Vector2d from = tcp_at_grasp.translation().head<2>() - base;
  const double bearing = std::atan2(from.y(), from.x());
  // The grid goes through the object's own position (an arm moving in a plane reaches the
  // spots in line with it).
  const double x1 = table.x_max - r, y1 = table.y_max - r;
  const double x0 = at.x() - std::floor((at.x() - table.x_min - r) / step) * step;
  const double y0 = at.y() - std::floor((at.y() - table.y_min - r) / step) * step;
  std::vector<std::tuple<double, long, long>> keyed;
  for (long i = 0; x0 + i * step <= x1 + 1e-12; ++i)
    for (long j = 0; y0 + j * step <= y1 + 1e-12; ++j) {
      const double x = x0 + i * step, y = y0 + j * step;
      const bool inside = std::any_of(areas.begin(), areas.end(), [&](const auto& a) {
        return x - r >= a.x_min - 1e-12 && x + r <= a.x_max + 1e-12 && y - r >= a.y_min - 1e-12 &&
               y + r <= a.y_max + 1e-12;
      });
      if (inside) keyed.emplace_back((Eigen::Vector2d(x, y) - at).norm(), i, j);
    }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Spot> out;
  out.reserve(keyed.size());
  for (const auto& [d, i, j] : keyed) {
    Spot s{x0 + i * step, y0 + j * step, 0.0};
    // The grasp's TCP moves with the object: keep its bearing from the base.
    const Eigen::Vector2d tcp_offset = tcp_at_grasp.translation().head<2>() - at;
    const Eigen::Vector2d to = Eigen::Vector2d(s.x, s.y) + tcp_offset - base;
    s.bearing_turn = std::remainder(std::atan2(to.y(), to.x()) - bearing, 2.0 * M_PI);
    out.push_back(s);
  }
  return out;
}

}  // namespace duet::placement
