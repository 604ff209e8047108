#pragma once

#include <string>
#include <vector>

#include "duet/collision/collision_world.hpp"

namespace duet::grasp {

/// How grasps are generated for objects that list none (paper section V: 35 side grasps that
/// wrap the axis, no top grasps).
struct GraspSettings {
  int approach_angles = 7;       ///< around a cylinder's axis
  int heights = 5;               ///< along a cylinder's axis
  double pregrasp_distance = 0.08;  ///< backed off along the approach (TCP -x), m
  double lift_height = 0.08;     ///< straight up after grasping, m
};

/// A grasp of one object by one arm, mapped to arm configurations by IK.
struct GraspCandidate {
  int grasp_index = -1;          ///< index into graspFrames(object)
  Pose object_T_tcp = Pose::Identity();
  JointVector pregrasp, grasp, lift;  ///< same IK branch
};

/// Why a grasp frame (or one of its IK solutions) was rejected.
struct GraspReport {
  int grasp_index = -1;
  bool reachable = false;
  std::string reason;            ///< "no IK", "joint limits", "hand hits the table", ...
};

/// The object's grasp frames (TCP poses in the object frame): listed in the scene, else
/// generated from its shape.
std::vector<Pose> graspFrames(const scene::Object& object, const GraspSettings& settings = {});

/// Every reachable grasp of `object` by `arm` (all IK branches), in a deterministic order; the
/// rejected ones are reported in `reports` when given.
std::vector<GraspCandidate> graspCandidates(collision::CollisionWorld& world, ArmId arm,
                                            ObjectId object, const GraspSettings& settings = {},
                                            std::vector<GraspReport>* reports = nullptr);

}  // namespace duet::grasp
