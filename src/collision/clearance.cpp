#include "clearance.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/dispatch.hpp"

namespace duet::collision::detail {

double clearance(const Body& x, const Body& y, double enough, double margin, fcl_pair::Queries& q) {
  enough = std::max(enough, margin);
  const double gap2 = aabbGapSquared(x.box, y.box);
  if (gap2 > enough * enough) return std::sqrt(gap2);
  double lb = std::sqrt(gap2);
  const double rr = x.bound().radius + y.bound().radius;
  Eigen::Vector3d cx, cy;
  const double axes = std::sqrt(segmentClosestPoints(x.a, x.b, y.a, y.b, cx, cy));
  const double capsules = axes - rr;
  lb = std::max(lb, capsules);
  if (lb > enough) return lb;
  double exact = 0.0;
  if (exactDistance(x, y, cx, cy, axes, exact)) return exact > margin ? exact : -1.0;
  lb = std::max({lb, faceSeparation(x.shape(), x.world(), y.a, y.b, y.bound().radius),
                 faceSeparation(y.shape(), y.world(), x.a, x.b, x.bound().radius)});
  if (lb > margin) return lb;
  if (axes > 1e-12) {
    const Eigen::Vector3d n = (cx - cy) / axes;
    lb = std::max(lb, -support(x.shape(), x.world(), -n) - support(y.shape(), y.world(), n));
    if (lb > margin) return lb;
  }
  // FCL only to decide a contact, not for a longer step.
  if (fcl_pair::touch(x, y, q)) return -1.0;
  const double sep = fcl_pair::separation(x, y, q);
  return sep > margin ? std::max(lb, sep) : -1.0;
}

}  // namespace duet::collision::detail
