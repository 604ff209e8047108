#pragma once

// A sphere or capsule against a cylinder whose axis is nearest to it at an inner point: there
// the cylinder's side is where its bounding capsule is, so the capsules' distance is exact.

#include "../body.hpp"

namespace duet::collision::detail::round_cylinder {

/// True when `at`, the point of cylinder `c`'s axis nearest the other body's segment, lies
/// strictly inside the axis (not at a cap).
inline bool nearestOnSide(const Body& c, const Eigen::Vector3d& at) noexcept {
  const Eigen::Vector3d axis = c.b - c.a;
  const double s = (at - c.a).dot(axis), len2 = axis.squaredNorm();
  return s > 1e-9 * len2 && s < (1.0 - 1e-9) * len2;
}

}  // namespace duet::collision::detail::round_cylinder
