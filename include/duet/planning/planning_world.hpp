#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/grasp/grasps.hpp"

namespace duet::planning {

/// What the geometric planners need from the world, per arm: joint limits, home and drop,
/// grasp candidates and collision answers. The production implementation adapts a
/// collision::CollisionWorld and grasp::graspCandidates (makePlanningWorld); tests may supply
/// their own worlds (e.g. a point robot among discs) with independently known answers.
class PlanningWorld {
 public:
  virtual ~PlanningWorld() = default;
  virtual int numObjects() const = 0;
  virtual std::string objectName(ObjectId object) const = 0;
  virtual int dof(ArmId arm) const = 0;
  virtual JointVector lowerLimits(ArmId arm) const = 0;
  virtual JointVector upperLimits(ArmId arm) const = 0;
  virtual JointVector home(ArmId arm) const = 0;
  virtual JointVector drop(ArmId arm) const = 0;
  /// Reachable grasps of `object` by `arm`, deterministic order.
  virtual std::vector<grasp::GraspCandidate> graspCandidates(ArmId arm, ObjectId object) = 0;
  virtual collision::CheckResult checkState(const collision::StateCheck& check) = 0;
  /// As collision::CollisionWorld::checkMotion.
  virtual collision::CheckResult checkMotion(const collision::MotionCheck& check,
                                             double resolution) = 0;
  /// As collision::CollisionWorld::checkCarriedMotion: what carrying `check.attached` adds to
  /// the motion's checkMotion answer without it. The default answers checkMotion with it (a
  /// superset, as good for a label).
  virtual collision::CheckResult checkCarriedMotion(const collision::MotionCheck& check,
                                                    double resolution) {
    return checkMotion(check, resolution);
  }
  /// As collision::CollisionWorld::certifyMotion: a check of the straight motion fine enough
  /// that a motion certified free is free everywhere in between. The default samples with
  /// checkMotion at resolution 0.0025 (for test worlds without a displacement bound). Objects
  /// in `check.ignore` are not reported.
  virtual collision::CheckResult certifyMotion(const collision::MotionCheck& check) {
    auto r = checkMotion(check, 0.0025);
    r.hits &= ~check.ignore;
    return r;
  }
  /// True when `object`'s geometry is symmetric about its frame's z axis (an upright cylinder):
  /// attachments that differ only by a rotation about that axis then collide alike, so the
  /// planners share their cached carry labels.
  virtual bool symmetricAboutZ(ObjectId /*object*/) const { return false; }
  /// Configurations checked so far (monotone): in all, and by calls for `arm`.
  virtual std::uint64_t collisionChecks() const = 0;
  virtual std::uint64_t collisionChecks(ArmId /*arm*/) const { return collisionChecks(); }
  /// True when calls for different arms may run concurrently (one thread per arm).
  virtual bool concurrentArms() const { return false; }
};

/// Grasp candidates already computed for (arm, object), e.g. by a reachability check before
/// planning, with the settings they were computed with: a planning world with the same
/// GraspSettings serves them instead of computing them again (grasp::graspCandidates is
/// deterministic, so the answers are the same); with other settings it ignores them.
struct KnownGrasps {
  grasp::GraspSettings settings;
  std::map<std::pair<ArmId, ObjectId>, std::vector<grasp::GraspCandidate>> candidates;
};

/// Adapts `world` (and graspCandidates with `grasp_settings`, or `known` where it has them);
/// `world` must outlive the result.
std::unique_ptr<PlanningWorld> makePlanningWorld(collision::CollisionWorld& world,
                                                 const grasp::GraspSettings& grasp_settings = {},
                                                 KnownGrasps known = {});

}  // namespace duet::planning
