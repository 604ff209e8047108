#pragma once

// The shape-pair kernels, chosen by the pair's shape kinds. A new kernel (a shape kind, or a
// faster test for a pair) is one header and one case here.

#include "fcl_pair.hpp"
#include "kinds.hpp"
#include "round_cylinder.hpp"
#include "round_round.hpp"

namespace duet::collision::detail {

/// Contact of x and y. With `broad_phase`, boxes and bounding capsules reject first and round
/// pairs are decided exactly; everything else goes to FCL.
inline bool touch(const Body& x, const Body& y, bool broad_phase, fcl_pair::Queries& q) {
  if (broad_phase) {
    if (!x.box.overlaps(y.box)) return false;
    if (kindOf(x) == Kind::Round && kindOf(y) == Kind::Round) return round_round::touch(x, y);
    const double rr = x.bound().radius + y.bound().radius;
    if (segmentDistanceSquared(x.a, x.b, y.a, y.b) > rr * rr) return false;
  }
  return fcl_pair::touch(x, y, q);
}

/// Where a kernel knows the distance of x and y exactly from their capsules' segments (closest
/// points cx, cy at distance `axes`): sets `out` and returns true.
inline bool exactDistance(const Body& x, const Body& y, const Eigen::Vector3d& cx,
                          const Eigen::Vector3d& cy, double axes, double& out) noexcept {
  const Kind kx = kindOf(x), ky = kindOf(y);
  const bool exact =
      (kx == Kind::Round && ky == Kind::Round) ||
      (kx == Kind::Round && ky == Kind::Cylinder && round_cylinder::nearestOnSide(y, cy)) ||
      (kx == Kind::Cylinder && ky == Kind::Round && round_cylinder::nearestOnSide(x, cx));
  if (exact) out = round_round::distance(x, y, axes);
  return exact;
}

}  // namespace duet::collision::detail
