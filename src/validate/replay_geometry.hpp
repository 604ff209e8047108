#pragma once
// The validator's own geometry: FCL shapes placed in the world, forward kinematics over the
// model's chains and the displacement bound that sets its sampling. Shares nothing with the
// planners' collision world.

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <string>
#include <vector>

#include "duet/robot/robot_model.hpp"

namespace duet::validate::detail {

/// `s` grown by `grow` on every side (shrunk where negative; sizes kept above 0.1 mm). A box
/// or cylinder grown this way contains the shape's Minkowski sum with a ball of that radius.
std::shared_ptr<fcl::CollisionGeometryd> makeShape(const Shape& s, double grow);

/// Radius of a sphere around the shape's centre that contains it.
double boundingRadius(const Shape& s);

/// One collision shape placed in the world.
struct Geom {
  std::string name;
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  std::unique_ptr<fcl::CollisionObjectd> object;

  Geom(std::string n, const Shape& s, double grow, const Pose& pose = Pose::Identity());
  void place(const Pose& pose);
};

/// True when the two placed shapes touch; counts narrow-phase tests in `pair_checks`.
bool touch(const Geom& a, const Geom& b, std::uint64_t& pair_checks);

/// Forward kinematics (ArmModel's documented chain semantics): joint frame j = frame j-1 *
/// origin_j * Rot(axis_j, q_j), frame -1 = base_pose; link = frame of its joint * offset.
void linkPoses(const robot::ArmModel& arm, const JointVector& q, std::vector<Pose>& links);

/// The TCP pose from the link poses.
Pose tcpOf(const robot::ArmModel& arm, const std::vector<Pose>& links);

/// Per joint j, a bound on the distance from joint j's axis of any point of the arm's bodies
/// that j moves, and of an object held `carried_reach` (m) beyond the TCP: the lengths along
/// the chain from joint j's origin, summed (triangle inequality), plus each body's offset and
/// bounding radius.
std::vector<double> leverBounds(const robot::ArmModel& arm, double carried_reach);

/// The pairs of body indices of `arm` that rule C2 checks: links neither rigidly joined nor
/// parent and child, nor excluded by the description; never an open and a closed body.
std::vector<std::pair<int, int>> selfPairs(const robot::ArmModel& arm);

}  // namespace duet::validate::detail
