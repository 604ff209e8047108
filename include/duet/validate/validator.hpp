#pragma once

#include <array>
#include <cstddef>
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

/// One arm's action in a step, as written in the plan JSON (docs/formats.md).
struct ReplayAction {
  std::string object;                          ///< object name
  std::string action;                          ///< "remove" or "grasp"
  std::optional<ReplayTrajectory> trajectory;  ///< absent in abstract plans
  std::optional<double> grasp_t;
  std::optional<double> release_t;
  std::optional<double> close_t;  ///< when the hand closes (grasp_t when absent)
  std::optional<double> open_t;   ///< when it opens again (release_t when absent)
  /// world <- object where a removal sets its object down on the table (relocation); it stands
  /// there from release_t on.
  std::optional<Pose> place_pose;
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

/// Plan files (and texts) larger than this are refused before parsing.
inline constexpr std::size_t kMaxPlanBytes = std::size_t{64} << 20;

/// Reads a plan JSON from a file, or from the text itself when `path_or_text` starts (after
/// white space) with '{'. Keys beyond the contract are ignored.
/// @throws duet::Error on a missing file, bad JSON, missing contract keys or wrong types, naming
/// the file and the key path (e.g. "plan.json: key 'steps[1].R1.trajectory.points[3].t': ...").
ReplayPlan readPlanJson(const std::string& path_or_text);

/// Parses plan JSON text; `source` names it in messages. @throws duet::Error as readPlanJson.
ReplayPlan parsePlanJson(const std::string& text, const std::string& source = "<text>");

/// Tolerances of the re-simulation (docs/validation.md states the rules they belong to).
struct ValidationSettings {
  /// No point of any body (nor of a carried object) moves more than this (m) between two
  /// consecutive samples; every moving body is checked grown by half of it, so a contact
  /// anywhere between samples is a contact of the grown bodies at a sample (rule C).
  double sweep_tolerance = 0.002;
  /// Joint velocity and acceleration (finite differences of the trajectory points) may exceed
  /// the limits by this fraction (plus 1e-6): rounding in the JSON.
  double limit_tolerance = 1e-3;
  double position_tolerance = 1e-6;  ///< rad beyond the joint limits
  /// Within this distance (m) of where it stood, a carried object is being lifted off the
  /// table: there it is checked against the table shrunk by carried_tolerance (rule C4).
  double stand_tolerance = 0.005;
  double carried_tolerance = 0.002;
  /// At grasp_t the TCP lies within this (m) of the object's axis (or listed grasp) (rule G).
  double grasp_tolerance = 0.005;
  /// ... and, for a listed grasp, within this angle (rad) of its orientation.
  double grasp_angle_tolerance = 0.1;
  /// Rule P: at release_t the carried object is within place_tolerance (m) and
  /// place_angle_tolerance (rad) of its place_pose, which is upright within upright_tolerance
  /// (rad) of how the object stood ...
  double place_tolerance = 0.001;
  double place_angle_tolerance = 0.01;
  double upright_tolerance = 0.01;
  /// ... with its lowest point within rest_tolerance (m) of the table top, or of the height it
  /// stood at when that was within stood_near_table (m) of the table top, and never more than
  /// contact_tolerance below the table top; its footprint inside the table and a place region
  /// (contact_tolerance).
  double rest_tolerance = 0.002;
  double stood_near_table = 0.01;
  double contact_tolerance = 1e-4;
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

/// Re-simulates `plan` on `scene` with `robot` in time, with its own forward kinematics over the
/// model's chains and FCL directly (no planning, collision-world, grasp or execution code), and
/// checks these rules literally (docs/validation.md has them with their reasons):
///
/// Replay. Each arm is at home before its first trajectory, follows its trajectories linearly
/// interpolated between points and holds its last point after it. Its hand is open but from an
/// action's close_t (grasp_t) to its open_t (release_t; a held target keeps it closed): only
/// the bodies of the current preshape exist. An object is carried from grasp_t (its pose in
/// the hand from the TCP pose then) to release_t, after which a removed object is gone, or,
/// with a place_pose, stands there.
///
/// S (structure): joint names match the model; point times increase; grasp_t, release_t,
///   close_t, open_t lie in their trajectory and in order; a target's action has no open_t
///   before the plan's end (its last trajectory point: the hand holds the target to the end);
///   removals remove non-targets, grasps grasp targets; every object is acted on at most once,
///   or again (grasped where it stands) after a removal set it down, not before that release_t;
///   no arm acts after grasping its target; each target is held at the end by its assigned arm
///   if any.
/// K (kinematics): positions within the limits; velocities (differences of consecutive points)
///   and accelerations (differences of those velocities, the arm at rest before and after each
///   trajectory) within the URDF's and the description's limits; each trajectory starts where
///   its arm is.
/// G (grasp): at grasp_t the TCP is on a grasp of the object: within grasp_tolerance (and the
///   angle) of a grasp the scene lists for it, else within grasp_tolerance of its axis (a
///   cylinder's or capsule's, a box's most vertical one, a sphere's centre) inside its extent.
/// C (collision), at every sample, all bodies at their true size (moving ones grown by
///   sweep_tolerance / 2), no exemption beyond those listed:
///   C1 an arm's bodies vs the cell (but the cell bodies its description excludes: its base on
///      the mount), the table, fixed objects and every present removable object, its own
///      action's object included until grasp_t;
///   C2 an arm's bodies vs each other, every pair whose links are neither rigidly joined (moved
///      by the same joints) nor URDF parent and child (both derived here), nor skipped by the
///      description for a reason it states (ArmModel::skipped_self_pairs: listed in
///      self_collision_exclusions, an SRDF's disable_collisions, in collision in every sampled
///      configuration), and that can exist together (not an open- and a closed-hand body);
///   C3 the arms, and what they carry, vs each other;
///   C4 a carried object vs the cell, fixed and present objects, its arm's bodies that are not
///      rigid with the hand, and the table; within stand_tolerance of where it stood at grasp_t,
///      or of where it is let go at release_t (with a place_pose), it is checked against the table
///      shrunk by carried_tolerance (it is lifted off it, or set down on it).
/// P (placed removals, with place_pose), at release_t, in this order: P1 only a removal has a
///   place_pose; P2 upright (the world's vertical in the object's frame as where it stood, within
///   upright_tolerance); P3 its lowest point at the table top or at the height it stood at
///   (rest_tolerance, stood_near_table), not below the table top; P4 its footprint inside the
///   table and one of the scene's place_regions; P5 at place_pose it touches no standing object
///   (not yet grasped, or set down earlier), fixed object or cell body but the table; P6 the
///   carried object's pose then is place_pose (place_tolerance, place_angle_tolerance). From
///   release_t on it is a present object at place_pose for rules C1, C3 and C4.
/// Sampling: every trajectory point and event time is a sample, and each interval between
/// points is split so that no body point moves more than sweep_tolerance (bound: per joint,
/// its travel times the farthest distance of a body point beyond it along the chain).
/// The fingers' closing sweep at close_t is not replayed (the plan has no closing duration):
/// it lies within 2.3 mm of the two preshapes' union, under the planners' 2.5 mm padding.
/// A no_solution plan is valid with a note. @throws duet::Error when the plan does not fit the
/// scene (unknown object names) or has no trajectories (an abstract plan).
ValidationResult validatePlan(const robot::RobotModel& robot, const scene::Scene& scene,
                              const ReplayPlan& plan, const ValidationSettings& settings = {});

/// The pairs rule C2 does not check, one line each, with why: "C2 skips R1 'a/0' and 'b/0':
/// URDF parent and child" (what `duet validate -v` prints).
std::vector<std::string> selfCollisionSkips(const robot::RobotModel& robot);

}  // namespace duet::validate
