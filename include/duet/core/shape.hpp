#pragma once

#include <Eigen/Core>

namespace duet {

/// A collision primitive, centred on its own frame.
/// - Box: dims = full side lengths (x, y, z).
/// - Cylinder, Capsule: dims = (radius, length, 0), axis along local z; a capsule's length is
///   that of its segment (the caps add a radius at each end).
/// - Sphere: dims = (radius, 0, 0).
enum class ShapeType { Box, Cylinder, Capsule, Sphere };

struct Shape {
  ShapeType type = ShapeType::Box;
  Eigen::Vector3d dims = Eigen::Vector3d::Zero();

  static Shape box(double x, double y, double z) { return {ShapeType::Box, {x, y, z}}; }
  static Shape cylinder(double r, double l) { return {ShapeType::Cylinder, {r, l, 0.0}}; }
  static Shape capsule(double r, double l) { return {ShapeType::Capsule, {r, l, 0.0}}; }
  static Shape sphere(double r) { return {ShapeType::Sphere, {r, 0.0, 0.0}}; }
};

}  // namespace duet
