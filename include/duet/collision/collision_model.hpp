#pragma once

#include <memory>
#include <string>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::collision {

/// How the collision model decides (extension of the contract; the defaults are what
/// CollisionWorld's two-argument constructor uses).
struct CollisionSettings {
  /// While lifting (Attachment::lifting) a carried object meets the exact table shrunk by this
  /// much (m) on every side, so the object standing on the table at the moment of grasp, and
  /// the lift from there, are not collisions. Against everything else, and against the table
  /// when not lifting, it is checked at its true size.
  double attached_tolerance = 0.002;
  /// Cheap bounding-volume rejection (AABBs, bounding capsules) before FCL's narrow phase and
  /// exact capsule/sphere tests without FCL. False: every pair goes to FCL (for benchmarks).
  bool broad_phase = true;
  /// A grid over the removable objects' boxes (in x and y, from 24 objects on) picks those near
  /// the arm for the checks, which otherwise look at every object's box; the answers are the
  /// same. False: no grid (for tests and benchmarks).
  bool object_grid = true;
  /// The other arm, parked at its home configuration, is a fixed obstacle for checkState and
  /// checkMotion: every path planned for one arm is then free of the other arm at rest, so two
  /// actions of a step can always run one after the other. armsCollide is unaffected.
  bool other_arm_at_home = true;
  /// Everything an arm can hit (table, cell, fixed and removable objects, the parked arm) is
  /// inflated by this much (m) for the arm and what it carries; a lifted object is checked
  /// against the exact table (it stood on it).
  double padding = 0.0025;
  /// certifyMotion reports a contact where the arm (or what it carries) is within this distance
  /// (m) of the padded geometry at one of its samples, so its steps never shrink below
  /// margin / sweep.
  double certify_margin = 0.0005;
};

/// The collision geometry of a robot in a scene, built once and never changed: every body
/// with its FCL geometry and bounding volumes (the static ones placed), the arms' rigid groups
/// and joint levers, one body set per hand preshape, and one allowed-collision table. Shared
/// read-only by any number of threads, each querying it through its own CollisionContext
/// (see CollisionWorld). The RobotModel and Scene must outlive it.
class CollisionModel {
 public:
  /// @throws duet::Error on a non-positive shape size, an object count above kMaxObjects, a
  /// joint axis that is not a unit vector, or settings out of range.
  CollisionModel(const robot::RobotModel& robot, const scene::Scene& scene,
                 const CollisionSettings& settings = {});
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  const robot::RobotModel& robot() const { return robot_; }
  const scene::Scene& scene() const { return scene_; }
  const CollisionSettings& settings() const;

  /// The allowed-collision table (in the spirit of MoveIt's AllowedCollisionMatrix): true when
  /// body `a` of arm `arm` is never checked against `b`, where `b` names another body of the
  /// arm, a cell body, or "carried" (the object the arm holds). `closed`: the hand's preshape
  /// (closed while carrying). @throws duet::Error when a name is not in the table.
  bool allowed(ArmId arm, bool closed, const std::string& a, const std::string& b) const;

  struct Data;  ///< the implementation's (src/collision/model_data.hpp)
  const Data& data() const { return *data_; }

 private:
  const robot::RobotModel& robot_;
  const scene::Scene& scene_;
  std::unique_ptr<const Data> data_;
};

}  // namespace duet::collision
