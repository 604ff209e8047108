#include "replay_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace duet::validate::detail {

std::shared_ptr<fcl::CollisionGeometryd> makeShape(const Shape& s, double grow) {
  constexpr double kMin = 1e-4;
  const auto& d = s.dims;
  switch (s.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(std::max(kMin, d.x() + 2 * grow),
                                         std::max(kMin, d.y() + 2 * grow),
                                         std::max(kMin, d.z() + 2 * grow));
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(std::max(kMin, d.x() + grow),
                                              std::max(kMin, d.y() + 2 * grow));
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(std::max(kMin, d.x() + grow), d.y());
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(std::max(kMin, d.x() + grow));
  }
  return nullptr;
}

double boundingRadius(const Shape& s) {
  const auto& d = s.dims;
  switch (s.type) {
    case ShapeType::Box:
      return 0.5 * d.norm();
    case ShapeType::Cylinder:
      return std::hypot(d.x(), 0.5 * d.y());
    case ShapeType::Capsule:
      return d.x() + 0.5 * d.y();
    case ShapeType::Sphere:
      return d.x();
  }
  return 0.0;
}

Geom::Geom(std::string n, const Shape& s, double grow, const Pose& pose)
    : name(std::move(n)),
      shape(makeShape(s, grow)),
      object(std::make_unique<fcl::CollisionObjectd>(shape)) {
  place(pose);
}

void Geom::place(const Pose& pose) {
  object->setTransform(pose.rotation(), pose.translation());
  object->computeAABB();
}

bool touch(const Geom& a, const Geom& b, std::uint64_t& pair_checks) {
  if (!a.object->getAABB().overlap(b.object->getAABB())) return false;
  ++pair_checks;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.object.get(), b.object.get(), request, result);
  return result.isCollision();
}

void linkPoses(const robot::ArmModel& arm, const JointVector& q, std::vector<Pose>& links) {
  std::vector<Pose> frames(arm.joints.size());
  Pose current = arm.base_pose;
  for (std::size_t j = 0; j < arm.joints.size(); ++j) {
    current = current * arm.joints[j].origin;
    current.rotate(
        Eigen::AngleAxisd(q[static_cast<Eigen::Index>(j)], arm.joints[j].axis.normalized()));
    frames[j] = current;
  }
  links.resize(arm.links.size());
  for (std::size_t l = 0; l < arm.links.size(); ++l) {
    const auto& link = arm.links[l];
    links[l] = (link.joint < 0 ? arm.base_pose : frames[static_cast<std::size_t>(link.joint)]) *
               link.offset;
  }
}

Pose tcpOf(const robot::ArmModel& arm, const std::vector<Pose>& links) {
  return links[static_cast<std::size_t>(arm.tip)] * arm.tip_to_tcp;
}

std::vector<double> leverBounds(const robot::ArmModel& arm, double carried_reach) {
  const int dof = arm.dof();
  // chain[j][k]: summed joint offsets from joint j's origin to joint k's (k >= j).
  const auto chain = [&](int j, int k) {
    double len = 0.0;
    for (int i = j + 1; i <= k; ++i)
      len += arm.joints[static_cast<std::size_t>(i)].origin.translation().norm();
    return len;
  };
  std::vector<double> lever(static_cast<std::size_t>(dof), 0.0);
  for (const auto& body : arm.bodies) {
    const auto& link = arm.links[static_cast<std::size_t>(body.link)];
    const double beyond = (link.offset * body.origin).translation().norm() +
                          boundingRadius(body.shape);
    for (int j = 0; j <= link.joint; ++j)
      lever[static_cast<std::size_t>(j)] =
          std::max(lever[static_cast<std::size_t>(j)], chain(j, link.joint) + beyond);
  }
  if (carried_reach > 0.0 && arm.tip >= 0) {
    const auto& tip = arm.links[static_cast<std::size_t>(arm.tip)];
    const double beyond = tip.offset.translation().norm() + arm.tip_to_tcp.translation().norm() +
                          carried_reach;
    for (int j = 0; j <= tip.joint; ++j)
      lever[static_cast<std::size_t>(j)] =
          std::max(lever[static_cast<std::size_t>(j)], chain(j, tip.joint) + beyond);
  }
  return lever;
}

std::vector<std::pair<int, int>> selfPairs(const robot::ArmModel& arm) {
  std::set<std::pair<std::string, std::string>> excluded;
  for (const auto& [a, b] : arm.self_collision_exclusions) {
    excluded.insert({a, b});
    excluded.insert({b, a});
  }
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(arm.bodies.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto& bi = arm.bodies[static_cast<std::size_t>(i)];
      const auto& bj = arm.bodies[static_cast<std::size_t>(j)];
      const auto& li = arm.links[static_cast<std::size_t>(bi.link)];
      const auto& lj = arm.links[static_cast<std::size_t>(bj.link)];
      if (li.joint == lj.joint || li.parent == bj.link || lj.parent == bi.link) continue;
      if (excluded.count({li.name, lj.name})) continue;
      const bool apart = bi.preshape != robot::HandPreshape::Any &&
                         bj.preshape != robot::HandPreshape::Any && bi.preshape != bj.preshape;
      if (!apart) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace duet::validate::detail
