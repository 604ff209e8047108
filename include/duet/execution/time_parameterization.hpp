#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "duet/core/types.hpp"
#include "duet/planning/action_path.hpp"
#include "duet/robot/robot_model.hpp"

namespace duet::execution {

/// How paths are timed and two arms coordinated. Limits per joint are the model's
/// `ArmJoint::limits` (UR5: 180 deg/s) times the scale factors, unless given explicitly.
struct ExecutionSettings {
  double velocity_scale = 0.5;      ///< fraction of each joint's max_velocity used
  double acceleration_scale = 0.5;  ///< fraction of each joint's max_acceleration used
  /// Per-joint overrides (rad/s, rad/s^2), applied before scaling; empty: from the model.
  std::vector<double> velocity_limits;
  std::vector<double> acceleration_limits;
  /// Output and collision-checking sample period h (s). Every sample of an action lies on the
  /// grid t = m h of its own clock: each segment's time-optimal duration is rounded up to a
  /// whole number of periods (its profile stretched in time, i.e. slowed: it adds < h per
  /// segment) and segment endpoints (waypoints, where the arm is at rest) are samples.
  /// Both arms of a step therefore share one grid, which makes coordination exact (see
  /// coordination.hpp). Safety between samples: arms_clearance.
  double sample_period = 0.01;
  /// The coordination diagram treats a cell as blocked when any cell within this many samples
  /// (in both path parameters) collides: a margin in time around every near miss. Safety
  /// between samples does not rest on it: timePlan over a CollisionWorld certifies each cell
  /// with arms_clearance and the arms' reach over the sample intervals (see arms_clearance).
  int coordination_margin_cells = 1;
  /// The distance (m) the two arms (hands and carried objects included) keep from each other at
  /// every instant of a step, and that an idle arm keeps from the other's motion: timePlan over
  /// a CollisionWorld counts a cell of the coordination diagram free only when the arms there
  /// are farther apart than arms_clearance plus, per arm, how far any of its points can move
  /// over the sample intervals on either side (CollisionWorld::sweepBound). Each move of a
  /// diagram path starts at a free cell and moves each arm over at most one interval, so the
  /// arms keep arms_clearance between samples too, at any sample period. (The callback
  /// overloads test whatever predicate they are given, at the samples only.)
  double arms_clearance = 0.0025;
  /// Give up on the coordination diagram of a step beyond this many cells tested (then the
  /// actions run one after the other).
  std::size_t max_coordination_checks = 2'000'000;
  /// The same for the whole-plan schedule without lockstep (schedulePlan), whose diagram spans
  /// every action of both arms: beyond this many cells tested the lockstep timing stands.
  std::size_t max_schedule_checks = 2'000'000;
  /// The makespan objective's search over task plans (MakespanSearch) stops after this many
  /// sequences searched; the best plan found by then stands.
  std::size_t max_makespan_nodes = 2'000;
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

/// `p` slowed down uniformly in time to last `duration` (>= p.duration): s'(t) = s(t p.duration
/// / duration), so rate scales by 1/k and acceleration by 1/k^2 (k = duration / p.duration):
/// still rest-to-rest and within the limits `p` respected. @throws duet::Error when shorter.
SegmentProfile stretchProfile(const SegmentProfile& p, double duration);

/// The effective limits for `arm` under `settings` (rad/s and rad/s^2, one per joint).
/// @throws duet::Error when an override has the wrong size or a limit is not positive.
void effectiveLimits(const robot::ArmModel& arm, const ExecutionSettings& settings,
                     std::vector<double>& max_velocity, std::vector<double>& max_acceleration);

/// An action's path timed on its own clock (t = 0 at its first waypoint), sampled densely.
struct ActionTiming {
  std::vector<double> t;           ///< sample times t[i] = i * sample_period (so t.front() = 0)
  std::vector<JointVector> q;      ///< configuration at each sample
  std::vector<JointVector> qd;     ///< joint velocities at each sample (rad/s; 0 at waypoints)
  std::vector<double> waypoint_t;  ///< time at which each waypoint is reached
  std::vector<std::size_t> waypoint_sample;  ///< sample index of each waypoint
  double grasp_t = 0.0;                      ///< time of waypoint grasp_index
  std::optional<double> release_t;  ///< time of waypoint release_index (if < waypoints.size())
  double duration = 0.0;

  /// Per sample: is the arm at rest there (a waypoint: its rest-to-rest segment profiles stop
  /// and start there)? The only samples where it may wait without breaking its limits.
  std::vector<bool> restSamples() const {
    std::vector<bool> rest(t.size(), false);
    for (std::size_t i : waypoint_sample) rest[i] = true;
    return rest;
  }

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
