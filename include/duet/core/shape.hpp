#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace duet {

/// A convex polytope: the convex hull of a mesh, in the frame of the link that holds it. It
/// contains the mesh, so a pose clear of the hull is clear of the mesh (conservative).
struct ConvexHull {
  std::string source;                         ///< the mesh file it was computed from
  std::vector<Eigen::Vector3d> vertices;      ///< the hull's vertices (after the URDF's scale)
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  Eigen::Vector3d interior = Eigen::Vector3d::Zero();  ///< a point strictly inside (centroid)
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero(), box_half = Eigen::Vector3d::Zero();
  int mesh_vertices = 0;  ///< vertices of the mesh the hull was computed from
};

/// `hull` scaled about its interior point so that every face plane moves out by at least
/// `offset` (offset > 0: the result contains the hull's Minkowski sum with a ball of radius
/// `offset`), or in by at most -offset (offset < 0: it contains the hull eroded by -offset; it
/// never shrinks below half size). @throws duet::Error for a hull without an interior.
std::shared_ptr<const ConvexHull> offsetHull(const ConvexHull& hull, double offset);

/// A collision primitive, centred on its own frame.
/// - Box: dims = full side lengths (x, y, z).
/// - Cylinder, Capsule: dims = (radius, length, 0), axis along local z; a capsule's length is
///   that of its segment (the caps add a radius at each end).
/// - Sphere: dims = (radius, 0, 0).
/// - Hull: a convex hull (`hull`), not centred; dims = its bounding box's side lengths.
enum class ShapeType { Box, Cylinder, Capsule, Sphere, Hull };

struct Shape {
  ShapeType type = ShapeType::Box;
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();
  std::shared_ptr<const ConvexHull> hull;  ///< set for ShapeType::Hull only

  static Shape box(double x, double y, double z) { return {ShapeType::Box, {x, y, z}, {}}; }
  static Shape cylinder(double r, double l) { return {ShapeType::Cylinder, {r, l, 0.0}, {}}; }
  static Shape capsule(double r, double l) { return {ShapeType::Capsule, {r, l, 0.0}, {}}; }
  static Shape sphere(double r) { return {ShapeType::Sphere, {r, 0.0, 0.0}, {}}; }
  static Shape convex(std::shared_ptr<const ConvexHull> h) {
    const Eigen::Vector3d dims = 2.0 * h->box_half;
    return {ShapeType::Hull, dims, std::move(h)};
  }
};

}  // namespace duet
