#pragma once

// A collision body: its immutable geometry (in CollisionModel) and where it is (in the model
// for static bodies, in a CollisionContext for the arms' and the carried object).

#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <string>

#include "geometry.hpp"

namespace duet::collision::detail {

/// One collision primitive with its FCL geometry and bounding capsule; never changed once built.
struct BodyGeometry {
  std::string name;
  Shape shape;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  int link = -1;                   // arm bodies: the joint whose frame carries it; -1: static
  Pose origin = Pose::Identity();  // that joint's frame <- shape (world <- shape when static)
  BoundingCapsule bound;           // in the shape frame
  Eigen::Vector3d link_a = Eigen::Vector3d::Zero(), link_b = Eigen::Vector3d::Zero();  // in link
};

/// `shape` shrunk by `shrink` on every side (a negative shrink inflates; never below a
/// micrometre), named, on joint frame `link` at `origin`. @throws duet::Error on a
/// non-positive or non-finite size.
BodyGeometry makeBodyGeometry(std::string name, const Shape& shape, double shrink, int link,
                              const Pose& origin);

/// A body where it is: its geometry and its current world placement. Static bodies are placed
/// once (and then only read, from any thread); the arms' are placed per query in a context.
struct Body {
  const BodyGeometry* geo = nullptr;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // capsule, world
  Aabb box;

  Body() = default;
  explicit Body(const BodyGeometry& g) : geo(&g) { place(g.origin); }

  void place(const Pose& world_T_shape) noexcept {
    world_ = world_T_shape;
    stale_ = nullptr;
    a = world_ * geo->bound.a;
    b = world_ * geo->bound.b;
    box = shapeAabb(geo->shape, world_);
  }
  /// Placed on a link at `world_T_link` (which must stay valid until the next placement):
  /// capsules and spheres need only their segment and box, so their pose waits until asked.
  void placeOn(const Pose& world_T_link) noexcept {
    if (!geo->bound.exact) return place(world_T_link * geo->origin);
    stale_ = &world_T_link;
    a = world_T_link * geo->link_a;
    b = world_T_link * geo->link_b;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(geo->bound.radius);
    box = {a.cwiseMin(b) - r, a.cwiseMax(b) + r};
  }
  /// Where the body is: everything place/placeOn set.
  struct Placement {
    Eigen::Vector3d a, b;
    Aabb box;
    Pose world;
  };
  Placement placement() const noexcept { return {a, b, box, world()}; }
  void restore(const Placement& p) noexcept {
    a = p.a;
    b = p.b;
    box = p.box;
    world_ = p.world;
    stale_ = nullptr;
  }
  /// Writes only when a placeOn is pending, which a static body never has.
  const Pose& world() const noexcept {
    if (stale_) {
      world_ = *stale_ * geo->origin;
      stale_ = nullptr;
    }
    return world_;
  }
  const Shape& shape() const noexcept { return geo->shape; }
  const BoundingCapsule& bound() const noexcept { return geo->bound; }
  const std::string& name() const noexcept { return geo->name; }

 private:
  mutable Pose world_ = Pose::Identity();
  mutable const Pose* stale_ = nullptr;  // link pose to compute world_ from, when pending
};

}  // namespace duet::collision::detail
