#pragma once

// Spheres and capsules against each other: exact from their segments, no FCL.

#include "../body.hpp"

namespace duet::collision::detail::round_round {

/// True when the two round bodies touch.
inline bool touch(const Body& x, const Body& y) noexcept {
  const double rr = x.bound().radius + y.bound().radius;
  return segmentDistanceSquared(x.a, x.b, y.a, y.b) <= rr * rr;
}

/// Their distance, from the distance `axes` of their segments (negative: overlap).
inline double distance(const Body& x, const Body& y, double axes) noexcept {
  return axes - (x.bound().radius + y.bound().radius);
}

}  // namespace duet::collision::detail::round_round
