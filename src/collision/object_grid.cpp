#include "object_grid.hpp"

#include <algorithm>
#include <cmath>

namespace duet::collision::detail {

namespace {
constexpr int kMaxCellsPerAxis = 256;
}  // namespace

ObjectGrid::ObjectGrid(const std::vector<Aabb>& boxes) {
  static_assert(kMaxObjects <= 65536, "members_ holds object ids as 16 bits");
  if (boxes.size() < kMinObjects) return;
  Aabb all;
  double extent = 0.0;
  for (const Aabb& b : boxes) {
    all.extend(b);
    extent = std::max({extent, b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y()});
  }
  const double wx = all.hi.x() - all.lo.x(), wy = all.hi.y() - all.lo.y();
  // About one object per cell, and no object over more than 2 x 2 cells.
  double h = std::max(extent, std::sqrt(wx * wy / static_cast<double>(boxes.size())));
  h = std::max({h, wx / kMaxCellsPerAxis, wy / kMaxCellsPerAxis, 1e-6});
  x0_ = all.lo.x();
  y0_ = all.lo.y();
  inv_h_ = 1.0 / h;
  nx_ = std::clamp(static_cast<int>(wx * inv_h_) + 1, 1, kMaxCellsPerAxis);
  ny_ = std::clamp(static_cast<int>(wy * inv_h_) + 1, 1, kMaxCellsPerAxis);
  all_ = all;
  objects_ = boxes.size();
  const auto cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t> count(cells + 1, 0);
  const auto forCells = [&](const Aabb& b, auto&& f) {
    for (int y = cellY(b.lo.y()); y <= cellY(b.hi.y()); ++y)
      for (int x = cellX(b.lo.x()); x <= cellX(b.hi.x()); ++x)
        f(static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
          static_cast<std::size_t>(x));
  };
  for (const Aabb& b : boxes) forCells(b, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  start_ = count;
  members_.resize(count[cells]);
  for (std::size_t o = 0; o < boxes.size(); ++o)
    forCells(boxes[o],
             [&](std::size_t c) { members_[count[c]++] = static_cast<std::uint16_t>(o); });
}

namespace {
/// The cell of coordinate offset `v` (cells of 1 / inv_h), clamped to [0, n); NaN: 0.
int cellOf(double v, double inv_h, int n) {
  const double c = std::floor(v * inv_h);
  return c >= 0.0 ? (c < n ? static_cast<int>(c) : n - 1) : 0;
}
}  // namespace

int ObjectGrid::cellX(double x) const { return cellOf(x - x0_, inv_h_, nx_); }
int ObjectGrid::cellY(double y) const { return cellOf(y - y0_, inv_h_, ny_); }

void ObjectGrid::collect(const Aabb& box, double grow, ObjectSet& out) const {
  if (!(grow <= 1e100) || box.lo.hasNaN() || box.hi.hasNaN()) {
    for (std::size_t o = 0; o < objects_; ++o) out.set(o);
    return;
  }
  if (box.lo.x() - grow > all_.hi.x() || box.hi.x() + grow < all_.lo.x() ||
      box.lo.y() - grow > all_.hi.y() || box.hi.y() + grow < all_.lo.y() ||
      box.lo.z() - grow > all_.hi.z() || box.hi.z() + grow < all_.lo.z())
    return;
  const int x0 = cellX(box.lo.x() - grow), x1 = cellX(box.hi.x() + grow);
  const int y0 = cellY(box.lo.y() - grow), y1 = cellY(box.hi.y() + grow);
  for (int y = y0; y <= y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_);
    for (std::uint32_t i = start_[row + static_cast<std::size_t>(x0)],
                       end = start_[row + static_cast<std::size_t>(x1) + 1];
         i < end; ++i)
      out.set(members_[i]);
  }
}

}  // namespace duet::collision::detail
