#include "place_rule.hpp"

#include <algorithm>
#include <cmath>

#include "replay_support.hpp"

namespace duet::validate::detail {

namespace {

/// Half extents along the world x, y, z of `shape` turned by `r`.
Eigen::Vector3d halfExtents(const Shape& shape, const Eigen::Matrix3d& r) {
  const auto& d = shape.dims;
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int w = 0; w < 3; ++w) {
    const double a = std::min(1.0, std::abs(r(w, 2)));  // the shape's axis along world w
    const double across = std::sqrt(std::max(0.0, 1.0 - a * a));
    switch (shape.type) {
      case ShapeType::Box:
        out[w] = 0.5 * r.row(w).cwiseAbs().dot(d);
        break;
      case ShapeType::Cylinder:
        out[w] = 0.5 * d.y() * a + d.x() * across;
        break;
      case ShapeType::Capsule:
        out[w] = 0.5 * d.y() * a + d.x();
        break;
      case ShapeType::Sphere:
        out[w] = d.x();
        break;
      case ShapeType::Hull:
        for (const auto& v : shape.hull->vertices) out[w] = std::max(out[w], std::abs((r * v)[w]));
        break;
    }
  }
  return out;
}

}  // namespace

double lowestPoint(const Shape& shape, const Pose& pose) {
  if (shape.type == ShapeType::Hull) {
    double low = 1e300;
    for (const auto& v : shape.hull->vertices) low = std::min(low, (pose * v).z());
    return low;
  }
  return pose.translation().z() - halfExtents(shape, pose.linear()).z();
}

std::array<double, 4> footprint(const Shape& shape, const Pose& pose) {
  const Eigen::Vector3d c = pose.translation();
  if (shape.type == ShapeType::Hull) {
    std::array<double, 4> out{1e300, -1e300, 1e300, -1e300};
    for (const auto& v : shape.hull->vertices) {
      const Eigen::Vector3d p = pose * v;
      out = {std::min(out[0], p.x()), std::max(out[1], p.x()), std::min(out[2], p.y()),
             std::max(out[3], p.y())};
    }
    return out;
  }
  const Eigen::Vector3d h = halfExtents(shape, pose.linear());
  return {c.x() - h.x(), c.x() + h.x(), c.y() - h.y(), c.y() + h.y()};
}

std::string placeProblem(const Shape& shape, const Pose& stood, const Pose& place,
                         const robot::Table& table, const std::vector<scene::PlaceRegion>& regions,
                         const ValidationSettings& settings) {
  // P2: the world's vertical seen from the object, where it stood and where it is set down.
  const Eigen::Vector3d up0 = stood.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up1 = place.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up0.dot(up1), -1.0, 1.0));
  if (tilt > settings.upright_tolerance)
    return "tilted " + fmt(tilt) + " rad from how it stood (P2: upright within " +
           fmt(settings.upright_tolerance) + " rad)";
  // P3: resting on the table top, or at the height it stood at next to it.
  const double low = lowestPoint(shape, place), low0 = lowestPoint(shape, stood);
  const double tol = settings.rest_tolerance;
  const bool on_top = std::abs(low) <= tol;
  const bool as_stood = std::abs(low0) <= settings.stood_near_table && std::abs(low - low0) <= tol;
  if (low < -settings.contact_tolerance || !(on_top || as_stood))
    return "with its lowest point at z=" + fmt(low * 1000, 1) + " mm (P3: on the table top" +
           (std::abs(low0) <= settings.stood_near_table
                ? " or at the " + fmt(low0 * 1000, 1) + " mm it stood at"
                : std::string()) +
           ", within " + fmt(tol * 1000, 1) + " mm)";
  // P4: the footprint inside the table and one of the regions.
  const auto f = footprint(shape, place);
  const double c = settings.contact_tolerance;
  const auto inside = [&](double x0, double x1, double y0, double y1) {
    return f[0] >= x0 - c && f[1] <= x1 + c && f[2] >= y0 - c && f[3] <= y1 + c;
  };
  const std::string at = "footprint x [" + fmt(f[0]) + ", " + fmt(f[1]) + "], y [" + fmt(f[2]) +
                         ", " + fmt(f[3]) + "]";
  if (!inside(table.x_min, table.x_max, table.y_min, table.y_max))
    return "off the table (P4: " + at + ", table x [" + fmt(table.x_min) + ", " + fmt(table.x_max) +
           "], y [" + fmt(table.y_min) + ", " + fmt(table.y_max) + "])";
  if (!regions.empty() && std::none_of(regions.begin(), regions.end(), [&](const auto& r) {
        return inside(r.x_min, r.x_max, r.y_min, r.y_max);
      }))
    return "outside every place region (P4: " + at + ")";
  return {};
}

}  // namespace duet::validate::detail
