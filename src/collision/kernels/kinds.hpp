#pragma once

// Shape kinds, as the pair kernels are chosen by them (dispatch.hpp).

#include "../body.hpp"

namespace duet::collision::detail {

/// Round: the shape is its bounding capsule (spheres, capsules). Hull: a convex hull (FCL's
/// GJK through fcl_pair; no exact kernel).
enum class Kind { Round, Cylinder, Box, Hull };

inline Kind kindOf(const Body& x) noexcept {
  switch (x.shape().type) {
    case ShapeType::Box:
      return Kind::Box;
    case ShapeType::Cylinder:
      return Kind::Cylinder;
    case ShapeType::Hull:
      return Kind::Hull;
    default:
      return Kind::Round;
  }
}

}  // namespace duet::collision::detail
