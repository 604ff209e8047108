#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/task/plan.hpp"

/// What the viewer and the static renderer show: a scene, its robot and a plan JSON, on the
/// plan's clock.
namespace duet::view {

/// One action of a plan JSON with its timed trajectory.
struct ViewAction {
  ArmId arm = 0;
  ObjectId object = -1;
  bool remove = true;  ///< "remove" (else "grasp": a target, held to the end)
  std::vector<ObjectId> blocking_set;
  std::size_t step = 0;        ///< 0-based step index
  std::vector<double> t;       ///< s, increasing; empty for an untimed (abstract) plan
  std::vector<JointVector> q;  ///< one per t
  double grasp_t = 0.0;
  std::optional<double> release_t;
  double close_t = 0.0;  ///< the hand is closed over [close_t, open_t)
  std::optional<double> open_t;
  /// Relocation: world <- object where the removal sets it down; it stands there from release_t.
  std::optional<Pose> place_pose;
};

struct ViewStep {
  double start_t = 0.0, duration = 0.0;
  std::string label;                         ///< "<remove O7, remove O4>"; "-" for an idle arm
  std::array<int, kNumArms> action{-1, -1};  ///< index into ViewPlan::actions per arm
};

/// A plan JSON read against its scene.
struct ViewPlan {
  std::vector<ViewStep> steps;
  std::vector<ViewAction> actions;
  double makespan = 0.0;
  task::Plan graph;  ///< the task graph and the chosen actions (for the drawing)
};

/// Reads a plan JSON (docs/formats.md) for `scene` and `robot`.
/// @throws duet::Error (one line naming `path`) on unreadable or truncated JSON, a missing or
///         mistyped key, an object id the scene does not have or an `object_pose` more than 1 mm
///         from the scene's (a plan for another scene), or a
///         trajectory whose joint count differs from the arm's.
ViewPlan readViewPlan(const std::string& path, const scene::Scene& scene,
                      const robot::RobotModel& robot);
/// The same for JSON already parsed; `where` names it in messages.
ViewPlan viewPlan(const nlohmann::json& json, const scene::Scene& scene,
                  const robot::RobotModel& robot, const std::string& where);

/// The joint values of `arm` at time t (s): linear between the trajectory's points, the end of
/// its last action after it, home before its first.
JointVector jointsAt(const ViewPlan& plan, const robot::RobotModel& robot, ArmId arm, double t);

/// True when the hand of `arm` is closed at time t: from an action's close_t until its open_t
/// (to the end for a held target).
bool handClosed(const ViewPlan& plan, ArmId arm, double t);

/// Where a removable object is at time t: on the table until its grasp, carried by the hand
/// from grasp_t, from release_t on standing at its action's place_pose (relocated; until a later
/// action grasps it there) or gone (dropped); a target stays in the hand.
struct ObjectState {
  bool visible = true;
  Pose pose = Pose::Identity();
};
ObjectState objectAt(const ViewPlan& plan, const robot::RobotModel& robot,
                     const scene::Scene& scene, ObjectId object, double t);

/// Who handles each object: "target", "R1" / "R2" (removed by that arm) or "untouched".
std::vector<std::string> objectRoles(const ViewPlan* plan, const scene::Scene& scene);

}  // namespace duet::view
