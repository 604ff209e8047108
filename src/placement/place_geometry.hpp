#pragma once

#include <vector>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::placement {

/// A spot of the table top for an object's centre, and the turn about z that keeps the
/// grasp's bearing from the arm's base there.
struct Spot {
  double x = 0.0, y = 0.0;
  double bearing_turn = 0.0;
};

/// Height of `shape`'s origin above its lowest point with orientation `r` (world <- object).
double restOffset(const Shape& shape, const Eigen::Matrix3d& r);

/// The box in `shape`'s own frame that holds it.
Eigen::AlignedBox3d localBox(const Shape& shape);

/// Radius about the vertical axis through `shape`'s origin that holds the shape with
/// orientation `r` (any turn about z).
double footprint(const Shape& shape, const Eigen::Matrix3d& r);

/// The object `original` turned by `turn` about the world z axis through its centre and moved
/// to (x, y), resting `rest` above the table top (z = 0).
Pose placedPose(const Pose& original, double x, double y, double turn, double rest);

/// Grid spots, `step` apart, where `object` (with its orientation, any turn about z) lies
/// inside one of `regions` (the whole table when empty) and inside the table; nearest the
/// object's own position first (then x, then y). `tcp_at_grasp` and `arm_base` give each
/// spot's bearing turn.
std::vector<Spot> placeSpots(const robot::Table& table,
                             const std::vector<scene::PlaceRegion>& regions,
                             const scene::Object& object, const Pose& tcp_at_grasp,
                             const Eigen::Vector3d& arm_base, double step);

}  // namespace duet::placement
