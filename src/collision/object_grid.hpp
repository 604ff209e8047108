#pragma once

// Broad phase over the removable objects: a uniform grid in x and y over their boxes, built
// once with the model. A query returns every object whose box may lie within a distance of a
// box, as a set (its members in increasing order, as the checks visit them without it).

#include <cstdint>
#include <vector>

#include "geometry.hpp"

namespace duet::collision::detail {

class ObjectGrid {
 public:
  /// Below this many objects the checks look at every object: the grid would cost more.
  static constexpr std::size_t kMinObjects = 24;

  ObjectGrid() = default;
  /// Over `boxes` (object i's box at index i); empty (used() false) below kMinObjects.
  explicit ObjectGrid(const std::vector<Aabb>& boxes);

  bool used() const { return nx_ > 0; }
  /// Adds to `out` every object whose box comes within `grow` of `box` (gap at most `grow` on
  /// every axis), and possibly others near it.
  void collect(const Aabb& box, double grow, ObjectSet& out) const;

 private:
  int cellX(double x) const;
  int cellY(double y) const;

  double x0_ = 0, y0_ = 0, inv_h_ = 0;
  int nx_ = 0, ny_ = 0;
  Aabb all_;  // of every box
  std::size_t objects_ = 0;
  std::vector<std::uint32_t> start_;    // per cell (row-major, x fastest), then the end
  std::vector<std::uint16_t> members_;  // objects overlapping each cell
};

}  // namespace duet::collision::detail
