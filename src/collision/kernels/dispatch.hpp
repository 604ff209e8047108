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
    Eigen::Vector3d cx, cy;
    const double axes2 = segmentClosestPoints(x.a, x.b, y.a, y.b, cx, cy);
    if (axes2 > rr * rr) return false;
    // A hull's capsule can be loose: the axis through the capsules' nearest points may still
    // separate the shapes themselves (their support functions), which is cheaper than GJK.
    if ((kindOf(x) == Kind::Hull || kindOf(y) == Kind::Hull) && axes2 > 1e-24) {
      const Eigen::Vector3d n = (cx - cy) / std::sqrt(axes2);
      if (-support(x.shape(), x.world(), -n) - support(y.shape(), y.world(), n) > 0.0) return false;
    }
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
