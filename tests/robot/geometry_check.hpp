#pragma once
// Quick, conservative geometry for the robot tests (independent of the FCL collision world):
// every arm body is enclosed in a capsule (a box in the capsule along its longest side whose
// radius is the half diagonal of the other two), and cell boxes are tested exactly against
// sampled points of those capsules. "Free" here implies free for the real primitives.

#include <algorithm>
#include <cmath>
#include <vector>

#include "duet/robot/kinematics.hpp"

namespace duet::robot::testing {

struct WorldCapsule {
  Eigen::Vector3d a, b;
  double radius = 0.0;
};

/// A capsule enclosing `shape` at world pose `pose`.
inline WorldCapsule enclosingCapsule(const Shape& shape, const Pose& pose) {
  WorldCapsule c;
  Eigen::Vector3d half_axis = Eigen::Vector3d::Zero();
  switch (shape.type) {
    case ShapeType::Capsule:
    case ShapeType::Cylinder:  // a cylinder lies inside the capsule of the same segment
      half_axis = 0.5 * shape.dims.y() * Eigen::Vector3d::UnitZ();
      c.radius = shape.dims.x();
      break;
    case ShapeType::Sphere:
      c.radius = shape.dims.x();
      break;
    case ShapeType::Hull: {  // the sphere about the vertices' centroid
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& v : shape.hull->vertices) centre += v;
      centre /= static_cast<double>(shape.hull->vertices.size());
      for (const auto& v : shape.hull->vertices) c.radius = std::max(c.radius, (v - centre).norm());
      c.a = c.b = pose * centre;
      return c;
    }
    case ShapeType::Box: {
      int k = 0;
      shape.dims.maxCoeff(&k);
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      c.radius = 0.5 * std::hypot(shape.dims[i], shape.dims[j]);
      half_axis[k] = 0.5 * shape.dims[k];
      break;
    }
  }
  c.a = pose * (-half_axis);
  c.b = pose * half_axis;
  return c;
}

/// Distance between segments [p0, p1] and [q0, q1].
inline double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a < 1e-18 && e < 1e-18) return r.norm();
  if (a < 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e < 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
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
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

inline double capsuleDistance(const WorldCapsule& x, const WorldCapsule& y) {
  return segmentDistance(x.a, x.b, y.a, y.b) - x.radius - y.radius;
}

/// Lower bound of the distance between capsule `c` and box `box` (posed by `pose`).
inline double capsuleBoxDistance(const WorldCapsule& c, const Shape& box, const Pose& pose) {
  const Eigen::Vector3d half = 0.5 * box.dims;
  const int samples = 64;
  const double spacing = (c.b - c.a).norm() / samples;
  double best = 1e300;
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector3d p = pose.inverse() * (c.a + (c.b - c.a) * (double(i) / samples));
    const Eigen::Vector3d outside = (p.cwiseAbs() - half).cwiseMax(0.0);
    double d = outside.norm();
    if (d == 0.0) d = -(half - p.cwiseAbs()).minCoeff();
    best = std::min(best, d);
  }
  return best - 0.5 * spacing - c.radius;
}

/// World poses of every body of `arm` at `q`.
inline std::vector<Pose> bodyPoses(const ArmModel& arm, const JointVector& q) {
  std::vector<Pose> links(arm.links.size());
  forwardKinematics(arm, q.data(), links.data());
  std::vector<Pose> out;
  for (const auto& body : arm.bodies)
    out.push_back(links[static_cast<std::size_t>(body.link)] * body.origin);
  return out;
}

/// Lowest world z of a body.
inline double lowestZ(const Shape& shape, const Pose& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const double cz = pose.translation().z();
  switch (shape.type) {
    case ShapeType::Box:
      return cz - 0.5 * (std::abs(r(2, 0)) * shape.dims.x() + std::abs(r(2, 1)) * shape.dims.y() +
                         std::abs(r(2, 2)) * shape.dims.z());
    case ShapeType::Capsule:
      return cz - 0.5 * shape.dims.y() * std::abs(r(2, 2)) - shape.dims.x();
    case ShapeType::Cylinder:
      return cz - 0.5 * shape.dims.y() * std::abs(r(2, 2)) -
             shape.dims.x() * std::sqrt(std::max(0.0, 1.0 - r(2, 2) * r(2, 2)));
    case ShapeType::Sphere:
      return cz - shape.dims.x();
    case ShapeType::Hull: {
      double z = 1e300;
      for (const auto& v : shape.hull->vertices) z = std::min(z, (pose * v).z());
      return z;
    }
  }
  return cz;
}

/// True for bodies of the hand and TCP (links rigid with the tip beyond the flange).
inline bool isHandBody(const ArmModel& arm, const CollisionBody& body) {
  const std::string& name = arm.links[static_cast<std::size_t>(body.link)].name;
  return name.find("hand") != std::string::npos || name.find("tcp") != std::string::npos;
}

/// Smallest lowest-z over the hand's bodies.
inline double handLowestZ(const ArmModel& arm, const JointVector& q) {
  const auto poses = bodyPoses(arm, q);
  double low = 1e300;
  for (std::size_t i = 0; i < arm.bodies.size(); ++i)
    if (isHandBody(arm, arm.bodies[i])) low = std::min(low, lowestZ(arm.bodies[i].shape, poses[i]));
  return low;
}

/// Smallest clearance over the arm's self pairs (conservative).
inline double selfClearance(const ArmModel& arm, const JointVector& q) {
  const auto poses = bodyPoses(arm, q);
  double best = 1e300;
  for (const auto& [a, b] : arm.self_pairs) {
    const auto ca = enclosingCapsule(arm.bodies[static_cast<std::size_t>(a)].shape,
                                     poses[static_cast<std::size_t>(a)]);
    const auto cb = enclosingCapsule(arm.bodies[static_cast<std::size_t>(b)].shape,
                                     poses[static_cast<std::size_t>(b)]);
    best = std::min(best, capsuleDistance(ca, cb));
  }
  return best;
}

/// Smallest clearance between the arm's bodies and the cell's boxes (exclusions skipped).
inline double cellClearance(const RobotModel& model, const ArmModel& arm, const JointVector& q) {
  const auto poses = bodyPoses(arm, q);
  double best = 1e300;
  for (std::size_t b = 0; b < arm.bodies.size(); ++b) {
    const auto cap = enclosingCapsule(arm.bodies[b].shape, poses[b]);
    for (std::size_t c = 0; c < model.cell_bodies.size(); ++c) {
      const auto& cell = model.cell_bodies[c];
      if (std::find(arm.cell_exclusions.begin(), arm.cell_exclusions.end(),
                    std::pair<int, int>(static_cast<int>(b), static_cast<int>(c))) !=
          arm.cell_exclusions.end())
        continue;
      if (cell.shape.type != ShapeType::Box) {
        best = std::min(best, capsuleDistance(cap, enclosingCapsule(cell.shape, cell.origin)));
        continue;
      }
      best = std::min(best, capsuleBoxDistance(cap, cell.shape, cell.origin));
    }
  }
  return best;
}

/// Clearance between the two arms (conservative).
inline double armArmClearance(const ArmModel& a, const JointVector& qa, const ArmModel& b,
                              const JointVector& qb) {
  const auto pa = bodyPoses(a, qa), pb = bodyPoses(b, qb);
  double best = 1e300;
  for (std::size_t i = 0; i < a.bodies.size(); ++i)
    for (std::size_t j = 0; j < b.bodies.size(); ++j)
      best = std::min(best, capsuleDistance(enclosingCapsule(a.bodies[i].shape, pa[i]),
                                            enclosingCapsule(b.bodies[j].shape, pb[j])));
  return best;
}

}  // namespace duet::robot::testing
