#pragma once

#include <string>

#include "duet/collision/collision_world.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/scene/scene.hpp"
#include "duet/task/plan.hpp"

namespace duet::placement {

/// How place poses are searched (scene key `dispose: relocate`, `duet plan --dispose`).
struct PlacementSettings {
  double grid_step = 0.03;  ///< spacing of the candidate spots over the place regions, m
  /// Hand turns about the world z axis tried at each spot, in this order: 0, +step, -step,
  /// +2 step, ... from the turn that keeps the grasp's bearing from the arm's base.
  int yaw_tries = 5;
  double yaw_step = 0.35;  ///< rad
  /// Spots with an IK solution taken at once into the checks against the rest of the plan; at
  /// most this many batches per removal before its "no place".
  int batch = 48;
  int max_batches = 4;
  double raise = 0.15;  ///< height of the raised carry and return waypoints above a pose, m
  /// Joint-space resolution (rad) of the first, sampled pass of the rest of the plan against a
  /// batch; the spot kept is then certified against it (CollisionWorld::certifyMotion).
  double prefilter_resolution = 0.1;
  /// Horizontal gap (m) below which a spot is not considered next to a standing object (a
  /// quick test before the exact one, which keeps CollisionSettings::padding).
  double spacing = 0.004;
  /// Spots whose horizontal gap to every standing object is at least this (m), room for the
  /// hand, are tried before the others.
  double hand_room = 0.07;
  /// A carry or way home that no straight or raised route gives is planned by RRT-Connect
  /// (planning::connect) at most this many times per removal, each within this many iterations.
  int max_connects = 6;
  /// Routes are tried quickest first: joint-space length (rad, the largest joint's) plus this
  /// much per segment for the stop at its end.
  double waypoint_cost = 0.5;
  int connect_iterations = 1500;
};

/// What relocation did to a plan.
struct RelocationOutcome {
  bool solved = true;
  std::string reason;  ///< when not solved: the object without a place and why
  int relocated = 0;   ///< removals set down on the table
  int dropped = 0;     ///< removals left at the drop (dispose relocate,drop)
};

/// Rewrites the removals of a solved `plan`, taken in plan order (steps in order, R1's action
/// before R2's), so that each one sets its object down on the table instead of carrying it to
/// the drop (`planner`: its grasp settings, seed, resolution and sampling bounds for the free
/// motions): after the lift the arm carries it to a place pose (upright as it stood, turned
/// about z, resting on the table top, inside `world.scene().place_regions`, or anywhere on the
/// table when there are none), descends, opens (the path's release), retreats along the
/// grasp's approach with the hand open, and returns home. A place pose is kept only when
///  - the object standing there touches nothing that stands at that moment (every object not
///    removed in an earlier step, the places of earlier removals), with the collision padding;
///  - the carry (straight, raised, along the drop path's carry, else RRT-Connect), the
///    descent, the retreat (back along the approach, else up) and the way home are certified
///    (CollisionWorld::certifyMotion) against everything standing, the other arm's object of the
///    same step both where it stood and where it was set down;
///  - no path of the other arm (any step) and no later path of this arm, as the plan holds them
///    when the object is set down (removals still to relocate with their drop paths), touches
///    the object standing there (certified): the rest of the plan stays valid with it there.
/// The object of an action is therefore never in a later action's way, and never moved twice.
/// With `dispose` RelocateOrDrop a removal without such a place keeps its drop path; with
/// Relocate the outcome is not solved, naming it. Deterministic; Drop leaves `plan` as it is.
RelocationOutcome relocatePlan(const collision::CollisionWorld& world, task::Plan& plan,
                               scene::Dispose dispose, const planning::PlannerSettings& planner,
                               const PlacementSettings& settings = {});

}  // namespace duet::placement
