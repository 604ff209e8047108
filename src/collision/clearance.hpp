#pragma once

// The clearance oracle of the certifier: a lower bound on the distance of two placed bodies.

#include "kernels/fcl_pair.hpp"

namespace duet::collision::detail {

/// A lower bound on the distance of x and y, refined with cheap bounds until it reaches
/// `enough`; -1 when they are within `margin` of each other (then FCL's exact answer decides).
/// Bounds, cheapest first: the boxes' gap, the bounding capsules' distance, the shape-pair
/// kernels' exact distances (kernels/dispatch.hpp), face planes, the separating axis through
/// the capsules' nearest points, and FCL only near contact.
double clearance(const Body& x, const Body& y, double enough, double margin, fcl_pair::Queries& q);

}  // namespace duet::collision::detail
