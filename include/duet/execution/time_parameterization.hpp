#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "duet/core/types.hpp"
#include "duet/planning/action_path.hpp"
#include "duet/robot/robot_model.hpp"

namespace duet::execution {

/// How paths are timed and two arms coordinated (issue 5). Limits per joint are the model's
/// `ArmJoint::limits` (UR5: 180 deg/s) times the scale factors, unless given explicitly.
struct ExecutionSettings {
  double velocity_scale = 0.5;      ///< fraction of each joint's max_velocity used
  double acceleration_scale = 0.5;  ///< fraction of each joint's max_acceleration used
  /// Per-joint overrides (rad/s, rad/s^2), applied before scaling; empty: from the model.
  std::vector<double> velocity_limits;
  std::vector<double> acceleration_limits;
  /// Output and collision-checking sample period (s): every segment is cut into equal pieces
  /// no longer than this; segment endpoints are always samples.
  double sample_period = 0.01;
  /// The coordination diagram treats a cell as blocked when any cell within this many samples
  /// (in both path parameters) collides: a safety margin for motion between samples.
  int coordination_margin_cells = 1;
  /// Give up on the coordination diagram of a step beyond this many cells tested (then the
  /// actions run one after the other).
  std::size_t max_coordination_checks = 2'000'000;
};

/// A synchronized rest-to-rest trapezoidal (or triangular) profile of the path parameter
/// s in [0, 1] along one straight joint-space segment.
struct SegmentProfile {
  double duration = 0.0;      ///< s
  double accel_time = 0.0;    ///< s: time spent accelerating (= decelerating)
  double peak_rate = 0.0;     ///< ds/dt at cruise (1/s)
  double acceleration = 0.0;  ///< d2s/dt2 while accelerating (1/s^2)

  /// s at time t in [0, duration] (clamped outside).
  double s(double t) const;
  /// ds/dt at time t.
  double rate(double t) const;
};

/// The fastest synchronized profile for the segment `from -> to` within the per-joint limits
/// `max_velocity` and `max_acceleration` (all > 0). Zero-length segments take zero time.
SegmentProfile trapezoidalProfile(const JointVector& from, const JointVector& to,
                                  const std::vector<double>& max_velocity,
                                  const std::vector<double>& max_acceleration);

/// The effective limits for `arm` under `settings` (rad/s and rad/s^2, one per joint).
/// @throws duet::Error when an override has the wrong size or a limit is not positive.
void effectiveLimits(const robot::ArmModel& arm, const ExecutionSettings& settings,
                     std::vector<double>& max_velocity, std::vector<double>& max_acceleration);

/// An action's path timed on its own clock (t = 0 at its first waypoint), sampled densely.
struct ActionTiming {
  std::vector<double> t;                     ///< strictly increasing sample times; t.front() = 0
  std::vector<JointVector> q;                ///< configuration at each sample
  std::vector<double> waypoint_t;            ///< time at which each waypoint is reached
  std::vector<std::size_t> waypoint_sample;  ///< sample index of each waypoint
  double grasp_t = 0.0;                      ///< time of waypoint grasp_index
  std::optional<double> release_t;  ///< time of waypoint release_index (if < waypoints.size())
  double duration = 0.0;

  /// True when the object is in the hand at sample i (grasp_t <= t <= release_t).
  bool carriedAt(std::size_t i) const {
    return t[i] >= grasp_t && (!release_t || t[i] <= *release_t);
  }
};

/// Times `path` for `arm`: per segment a synchronized trapezoidal profile starting and ending at
/// rest, following the polyline exactly. @throws duet::Error for an empty path or bad indices.
ActionTiming timeActionPath(const planning::ActionPath& path, const robot::ArmModel& arm,
                            const ExecutionSettings& settings = {});

}  // namespace duet::execution
