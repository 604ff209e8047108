#include "duet/core/shape.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "duet/core/error.hpp"

namespace duet {

std::shared_ptr<const ConvexHull> offsetHull(const ConvexHull& hull, double offset) {
  if (offset == 0.0) return std::make_shared<ConvexHull>(hull);
  double h_min = 1e300, h_max = 0.0;  // distances of the face planes from the interior point
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (hull.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(hull.vertices[static_cast<std::size_t>(t[2])] - a);
    if (!(n.norm() > 0)) continue;
    const double h = n.normalized().dot(a - hull.interior);
    h_min = std::min(h_min, h);
    h_max = std::max(h_max, h);
  }
  DUET_THROW_UNLESS(h_min > 0 && h_min < 1e300,
                    hull.source + ": convex hull without an interior point");
  const double s = offset > 0 ? 1.0 + offset / h_min : std::max(0.5, 1.0 + offset / h_max);
  auto out = std::make_shared<ConvexHull>(hull);
  for (auto& v : out->vertices) v = hull.interior + s * (v - hull.interior);
  out->box_center = hull.interior + s * (hull.box_center - hull.interior);
  out->box_half = s * hull.box_half;
  return out;
}

}  // namespace duet
