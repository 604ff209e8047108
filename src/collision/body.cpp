#include "body.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <cmath>

#include "duet/core/error.hpp"

namespace duet::collision::detail {
namespace {

constexpr double kMin = 1e-6;

std::shared_ptr<fcl::CollisionGeometryd> convexGeometry(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(hull.vertices);
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto g = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
  g->computeLocalAABB();
  return g;
}

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const Shape& shape, double shrink) {
  const Eigen::Vector3d d = shape.dims;
  switch (shape.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(std::max(kMin, d.x() - 2 * shrink),
                                         std::max(kMin, d.y() - 2 * shrink),
                                         std::max(kMin, d.z() - 2 * shrink));
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(std::max(kMin, d.x() - shrink),
                                              std::max(kMin, d.y() - 2 * shrink));
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(std::max(kMin, d.x() - shrink), d.y());
    case ShapeType::Hull:
      return convexGeometry(*shape.hull);  // `shape` is already shrunk (see shrunk())
    case ShapeType::Sphere:
    default:
      return std::make_shared<fcl::Sphered>(std::max(kMin, d.x() - shrink));
  }
}

Shape shrunk(const Shape& shape, double s) {
  Shape out = shape;
  switch (shape.type) {
    case ShapeType::Box:
      out.dims = (shape.dims.array() - 2 * s).max(kMin);
      break;
    case ShapeType::Cylinder:
      out.dims.x() = std::max(kMin, shape.dims.x() - s);
      out.dims.y() = std::max(kMin, shape.dims.y() - 2 * s);
      break;
    case ShapeType::Capsule:
    case ShapeType::Sphere:
      out.dims.x() = std::max(kMin, shape.dims.x() - s);
      break;
    case ShapeType::Hull:
      out = Shape::convex(offsetHull(*shape.hull, -s));
      break;
  }
  return out;
}

void checkShape(const Shape& shape, const std::string& what) {
  if (shape.type == ShapeType::Hull) {
    DUET_THROW_UNLESS(
        shape.hull && shape.hull->vertices.size() >= 4 && shape.hull->triangles.size() >= 4,
        "collision world: " + what + ": a convex hull needs 4 vertices and faces");
    return;
  }
  const int n = shape.type == ShapeType::Box ? 3 : shape.type == ShapeType::Sphere ? 1 : 2;
  for (int i = 0; i < n; ++i)
    DUET_THROW_UNLESS(std::isfinite(shape.dims[i]) && shape.dims[i] > 0.0,
                      "collision world: " + what + ": shape sizes must be positive and finite");
}

}  // namespace

BodyGeometry makeBodyGeometry(std::string name, const Shape& shape, double shrink, int link,
                              const Pose& origin) {
  checkShape(shape, name);
  BodyGeometry g;
  g.name = std::move(name);
  g.shape = shrunk(shape, shrink);
  g.geometry = makeGeometry(shape.type == ShapeType::Hull ? g.shape : shape, shrink);
  g.link = link;
  g.origin = origin;
  g.bound = boundingCapsule(g.shape);
  g.link_a = origin * g.bound.a;
  g.link_b = origin * g.bound.b;
  return g;
}

}  // namespace duet::collision::detail
