#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "duet/core/types.hpp"

namespace duet::planning {

/// What an arm does with an object (docs/formats.md): remove it to the drop zone, or grasp a target
/// and hold it.
enum class ActionKind { Remove, Grasp };

/// The joint-space path of a whole action, as straight segments between waypoints:
/// home -> ... -> pre-grasp -> grasp (hand closes) -> lift -> ... -> drop (hand opens) -> ... ->
/// home for a removal; home -> ... -> grasp -> lift -> ... -> pre-place -> place (hand opens) ->
/// retreat -> ... -> home for a relocated removal; home -> ... -> grasp -> lift -> ... -> home
/// (carried back, held) for a target.
struct ActionPath {
  ArmId arm = 0;
  ObjectId object = -1;
  ActionKind kind = ActionKind::Remove;
  std::vector<JointVector> waypoints;
  std::size_t grasp_index = 0;    ///< waypoint at which the hand closes on the object
  std::size_t release_index = 0;  ///< waypoint at which it lets go (waypoints.size() if never)
  Pose tcp_T_object = Pose::Identity();  ///< the carried object relative to the TCP
  /// Relocation: world <- object where the removal sets it down on the table (the object
  /// stands there from the release on); none when it is dropped off the table.
  std::optional<Pose> place_pose;

  /// True when the object is in the hand while moving from waypoint i to i + 1.
  bool carriedOn(std::size_t segment) const {
    return segment >= grasp_index && segment < release_index;
  }
  /// True for the segments where the carried object leaves the surface it stood on (the lift
  /// from the grasp) or comes down onto the table (the descent to a place pose).
  bool touchesSupport(std::size_t segment) const {
    return segment == grasp_index || (place_pose && segment + 1 == release_index);
  }
};

}  // namespace duet::planning
