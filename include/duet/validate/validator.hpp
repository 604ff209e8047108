#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duet/core/types.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::validate {

/// A timed joint trajectory as written in the plan JSON.
struct ReplayTrajectory {
  std::vector<std::string> joint_names;
  std::vector<double> t;       ///< seconds on the plan's clock
  std::vector<JointVector> q;  ///< one per time
};

/// One arm's action in a step, as written in the plan JSON (design.md).
struct ReplayAction {
  std::string object;                          ///< object name
  std::string action;                          ///< "remove" or "grasp"
  std::optional<ReplayTrajectory> trajectory;  ///< absent in abstract plans
  std::optional<double> grasp_t;
  std::optional<double> release_t;
};

struct ReplayStep {
  std::array<std::optional<ReplayAction>, kNumArms> arms;  ///< keys "R1", "R2"
};

/// The parts of a plan JSON the validator replays: plain data, read by the validator's own
/// reader (it shares no code with the planners or the plan writer).
struct ReplayPlan {
  std::string status;  ///< "solved" or "no_solution"
  std::string reason;
  std::vector<ReplayStep> steps;
  std::string source;  ///< file name (or "<text>") for messages
};

/// Reads a plan JSON from a file, or from the text itself when `path_or_text` starts (after
/// white space) with '{'. Keys beyond the contract are ignored.
/// @throws duet::Error on a missing file, bad JSON, missing contract keys or wrong types, naming
/// the file and the key path (e.g. "plan.json: key 'steps[1].R1.trajectory.points[3].t': ...").
ReplayPlan readPlanJson(const std::string& path_or_text);

/// Parses plan JSON text; `source` names it in messages. @throws duet::Error as readPlanJson.
ReplayPlan parsePlanJson(const std::string& text, const std::string& source = "<text>");

/// Tolerances of the re-simulation.
struct ValidationSettings {
  double sample_period =
      0.005;  ///< s; every trajectory point and grasp/release time is also a sample
  /// Joint velocity (finite differences between trajectory points) may exceed the URDF limit by
  /// this fraction (plus 1e-6 rad/s): rounding in the JSON.
  double velocity_tolerance = 1e-3;
  double position_tolerance = 1e-6;  ///< rad beyond the joint limits
  /// A carried object is checked shrunk by this much on every side (m): it may touch or
  /// penetrate the table by up to this at pick-up (the object stands on it when grasped), and
  /// anything else by as much. The planner's CollisionWorld uses the same 2 mm.
  double carried_tolerance = 0.002;
  /// A trajectory must start within this (rad, per joint) of where its arm is.
  double continuity_tolerance = 1e-3;
};

/// The verdict of validatePlan.
struct ValidationResult {
  bool valid = true;
  /// The earliest violation: "t=1.234 s: step 2: R1 body 'R1_wrist_1_link/0' hits object 'O3'".
  std::string first_violation;
  std::optional<double> violation_t;  ///< its time (none for end-state violations)
  std::uint64_t samples_checked = 0;  ///< time samples replayed
  std::uint64_t pair_checks = 0;      ///< narrow-phase shape pairs tested (after AABB rejection)
  double duration = 0.0;              ///< end of the last trajectory (s)
  std::string note;                   ///< e.g. "no_solution plan: nothing to replay"

  /// One line: samples, duration and checks (for the CLI).
  std::string summary() const;
};

/// Re-simulates `plan` on `scene` with `robot` in time (own forward kinematics on the model's
/// chains, FCL directly; no planning code): each arm follows its trajectories, interpolated
/// linearly between points (home before its first, holding its last point after), each removed
/// object disappears at its release_t, a grasped object moves with the hand from grasp_t (its
/// tcp_T_object taken from the object's pose and the TCP pose at grasp_t). Checks: joint names
/// match the model, points are time-ordered, joint position and velocity limits, continuity
/// between an arm's trajectories; at every sample no arm or carried object hits the table, the
/// cell, a fixed object, itself (the model's self pairs), the other arm or its carried object,
/// or a present object other than the one of its current action or the one it holds; every
/// object is acted on at most once, removals remove non-targets, each target is grasped (by its
/// assigned arm if any) and still held at the end, and no arm acts after grasping its target.
/// A no_solution plan is valid with a note. @throws duet::Error when the plan does not fit the
/// scene (unknown object names) or has no trajectories (an abstract plan).
ValidationResult validatePlan(const robot::RobotModel& robot, const scene::Scene& scene,
                              const ReplayPlan& plan, const ValidationSettings& settings = {});

}  // namespace duet::validate
