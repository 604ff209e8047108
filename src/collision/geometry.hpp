#pragma once

// Private helpers of CollisionWorld: axis-aligned boxes, bounding capsules and the exact
// segment-segment distance they need. Not installed, not part of the API.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "duet/core/shape.hpp"
#include "duet/core/types.hpp"

namespace duet::collision::detail {

/// An axis-aligned box in the world frame.
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);

  bool overlaps(const Aabb& o) const noexcept {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y() &&
           lo.z() <= o.hi.z() && o.lo.z() <= hi.z();
  }
  void extend(const Aabb& o) noexcept {
    lo = lo.cwiseMin(o.lo);
    hi = hi.cwiseMax(o.hi);
  }
};

/// The tight world AABB of `shape` placed at `pose` (the shape centred on its frame).
inline Aabb shapeAabb(const Shape& shape, const Pose& pose) noexcept {
  const Eigen::Matrix3d& r = pose.linear();
  const Eigen::Vector3d c = pose.translation();
  Eigen::Vector3d half;
  switch (shape.type) {
    case ShapeType::Box:
      half = r.cwiseAbs() * (0.5 * shape.dims);
      break;
    case ShapeType::Cylinder: {
      const Eigen::Vector3d axis = r.col(2);
      const double rad = shape.dims.x(), hl = 0.5 * shape.dims.y();
      for (int i = 0; i < 3; ++i)
        half[i] = std::abs(axis[i]) * hl + rad * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
      break;
    }
    case ShapeType::Capsule:
      half =
          r.col(2).cwiseAbs() * (0.5 * shape.dims.y()) + Eigen::Vector3d::Constant(shape.dims.x());
      break;
    case ShapeType::Hull: {
      const Eigen::Vector3d m = pose * shape.hull->box_center;
      half = r.cwiseAbs() * shape.hull->box_half;
      return {m - half, m + half};
    }
    case ShapeType::Sphere:
    default:
      half = Eigen::Vector3d::Constant(shape.dims.x());
      break;
  }
  return {c - half, c + half};
}

/// A capsule (segment a-b in the shape frame, radius) that contains the shape; `exact` when
/// it is the shape itself (capsules, spheres).
struct BoundingCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0.0;
  bool exact = false;
};

/// A capsule containing every vertex of `hull` (so the hull): its axis along the longest side
/// of the hull's box, through the middle of the box's cross-section, the radius the farthest
/// vertex's distance from that line, the segment as short as that radius allows.
inline BoundingCapsule hullCapsule(const ConvexHull& hull) noexcept {
  int k = 0;
  hull.box_half.maxCoeff(&k);
  Eigen::Vector3d centre = hull.box_center;
  double r2 = 0.0;
  for (const auto& v : hull.vertices) {
    Eigen::Vector3d d = v - centre;
    d[k] = 0.0;
    r2 = std::max(r2, d.squaredNorm());
  }
  double lo = 1e300, hi = -1e300;  // lo: the segment's lowest start, hi: its highest end
  for (const auto& v : hull.vertices) {
    Eigen::Vector3d d = v - centre;
    const double t = d[k];
    d[k] = 0.0;
    const double s = std::sqrt(std::max(0.0, r2 - d.squaredNorm()));
    lo = std::min(lo, t + s);
    hi = std::max(hi, t - s);
  }
  if (lo > hi) lo = hi = 0.5 * (lo + hi);
  BoundingCapsule out;
  out.a = centre;
  out.b = centre;
  out.a[k] += lo;
  out.b[k] += hi;
  out.radius = std::sqrt(r2) * (1.0 + 1e-12) + 1e-12;
  return out;
}

inline BoundingCapsule boundingCapsule(const Shape& shape) noexcept {
  BoundingCapsule out;
  switch (shape.type) {
    case ShapeType::Hull:
      return hullCapsule(*shape.hull);
    case ShapeType::Box: {
      int k = 0;
      shape.dims.maxCoeff(&k);
      const Eigen::Vector3d half = 0.5 * shape.dims;
      out.a[k] = -half[k];
      out.b[k] = half[k];
      double r2 = 0.0;
      for (int i = 0; i < 3; ++i)
        if (i != k) r2 += half[i] * half[i];
      out.radius = std::sqrt(r2);
      break;
    }
    case ShapeType::Cylinder:
    case ShapeType::Capsule:
      out.a.z() = -0.5 * shape.dims.y();
      out.b.z() = 0.5 * shape.dims.y();
      out.radius = shape.dims.x();
      out.exact = shape.type == ShapeType::Capsule;
      break;
    case ShapeType::Sphere:
    default:
      out.radius = shape.dims.x();
      out.exact = true;
      break;
  }
  return out;
}

/// Squared distance between segments p1-q1 and p2-q2, with closest points c1 and c2 (clamped
/// parameters, as in Ericson, Real-Time Collision Detection, 5.1.9).
inline double segmentClosestPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                   const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                                   Eigen::Vector3d& c1, Eigen::Vector3d& c2) noexcept {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) {
    c1 = p1;
    c2 = p2;
    return r.squaredNorm();
  }
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
  return (c1 - c2).squaredNorm();
}

/// Squared distance between segments [p1, q1] and [p2, q2].
inline double segmentDistanceSquared(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                     const Eigen::Vector3d& p2,
                                     const Eigen::Vector3d& q2) noexcept {
  Eigen::Vector3d c1, c2;
  return segmentClosestPoints(p1, q1, p2, q2, c1, c2);
}

/// Distance from the shape frame's origin to the farthest point of `shape`.
inline double shapeExtent(const Shape& shape) noexcept {
  switch (shape.type) {
    case ShapeType::Box:
      return 0.5 * shape.dims.norm();
    case ShapeType::Cylinder:
      return std::hypot(shape.dims.x(), 0.5 * shape.dims.y());
    case ShapeType::Capsule:
      return 0.5 * shape.dims.y() + shape.dims.x();
    case ShapeType::Hull: {
      double r2 = 0.0;
      for (const auto& v : shape.hull->vertices) r2 = std::max(r2, v.squaredNorm());
      return std::sqrt(r2);
    }
    case ShapeType::Sphere:
    default:
      return shape.dims.x();
  }
}

/// Gap between two boxes: a lower bound on the distance between anything inside them.
inline double aabbGapSquared(const Aabb& x, const Aabb& y) noexcept {
  return (x.lo - y.hi).cwiseMax(y.lo - x.hi).cwiseMax(0.0).squaredNorm();
}
inline double aabbGap(const Aabb& x, const Aabb& y) noexcept {
  return std::sqrt(aabbGapSquared(x, y));
}

/// Lower bound on the distance from a shape with flat faces (a box's six, a cylinder's two
/// caps), placed at `pose`, to the capsule a-b of radius r: the largest separation of the
/// capsule from one of the face planes. -infinity for shapes without faces.
/// With `normal` given, it receives the outward normal of that face plane.
inline double faceSeparation(const Shape& shape, const Pose& pose, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double r,
                             Eigen::Vector3d* normal = nullptr) noexcept {
  double best = -1e300;
  const auto axis = [&](int k, double half) {
    const Eigen::Vector3d n = pose.linear().col(k);
    const double c = n.dot(pose.translation());
    const double pa = n.dot(a) - c, pb = n.dot(b) - c;
    const double above = std::min(pa, pb) - half - r, below = -std::max(pa, pb) - half - r;
    if (above > best) {
      best = above;
      if (normal) *normal = n;
    }
    if (below > best) {
      best = below;
      if (normal) *normal = -n;
    }
  };
  if (shape.type == ShapeType::Box) {
    for (int k = 0; k < 3; ++k) axis(k, 0.5 * shape.dims[k]);
  } else if (shape.type == ShapeType::Cylinder) {
    axis(2, 0.5 * shape.dims.y());
  }
  return best;
}

/// Support function: the largest n . p over the points p of `shape` placed at `pose` (n a unit
/// vector). min over Y of n . y minus max over X of n . x bounds the distance of X and Y from
/// below for every unit n (a separating axis).
inline double support(const Shape& shape, const Pose& pose, const Eigen::Vector3d& n) noexcept {
  const double c = n.dot(pose.translation());
  const Eigen::Vector3d l = pose.linear().transpose() * n;
  const Eigen::Vector3d& d = shape.dims;
  switch (shape.type) {
    case ShapeType::Box:
      return c +
             0.5 * (std::abs(l.x()) * d.x() + std::abs(l.y()) * d.y() + std::abs(l.z()) * d.z());
    case ShapeType::Cylinder:
      return c + 0.5 * d.y() * std::abs(l.z()) +
             d.x() * std::sqrt(std::max(0.0, 1.0 - l.z() * l.z()));
    case ShapeType::Capsule:
      return c + 0.5 * d.y() * std::abs(l.z()) + d.x();
    case ShapeType::Hull: {
      double best = -1e300;
      for (const auto& v : shape.hull->vertices) best = std::max(best, l.dot(v));
      return c + best;
    }
    case ShapeType::Sphere:
    default:
      return c + d.x();
  }
}

}  // namespace duet::collision::detail
