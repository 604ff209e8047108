#pragma once

// Self-collision pairs found by sampling, as MoveIt's setup assistant finds them: the arm is
// put in many random configurations and every checked pair of its bodies is tested in each.

#include <cstdint>
#include <utility>
#include <vector>

#include "duet/robot/robot_model.hpp"

namespace duet::collision {

/// Settings of the sampled check (the robot description's `self_collision_sampling`).
struct SelfCollisionSamplingSettings {
  int samples = 1000;          ///< random configurations per arm
  std::uint64_t seed = 1;      ///< of the configurations (std::mt19937_64, fully specified)
  double always_fraction = 1;  ///< a pair in collision in at least this fraction is "always"
  bool skip_never = false;     ///< skip the "never" pairs too (not a proof: opt in)
};

/// What the sampled check found for one arm, per entry of its self_pairs.
struct SelfCollisionSampling {
  int samples = 0;
  std::vector<int> hits;  ///< per arm.self_pairs entry: the samples in which the pair collides
  /// Entries of arm.self_pairs in collision in at least always_fraction of the samples
  /// (skipped: such pairs are the geometry's overlap at their joint, not a state to avoid).
  std::vector<std::pair<int, int>> always;
  /// Entries of arm.self_pairs in collision in no sample (recorded; checked unless skip_never).
  std::vector<std::pair<int, int>> never;
};

/// Tests every pair of arm.self_pairs in `settings.samples` configurations drawn uniformly
/// within the joint limits (seeded, so deterministic), with the bodies' exact geometry (FCL,
/// no padding), each hand body in the preshape it belongs to.
/// @throws duet::Error on samples < 1 or always_fraction outside (0, 1].
SelfCollisionSampling sampleSelfCollisions(const robot::ArmModel& arm,
                                           const SelfCollisionSamplingSettings& settings);

/// Splits `hits` (per arm.self_pairs entry) into `always` and `never` as `settings` say.
void classifySampledPairs(const robot::ArmModel& arm, const SelfCollisionSamplingSettings& settings,
                          SelfCollisionSampling& result);

/// arm.self_pairs without the pairs `result` says to skip (always; never when skip_never).
std::vector<std::pair<int, int>> pairsToCheck(const robot::ArmModel& arm,
                                              const SelfCollisionSamplingSettings& settings,
                                              const SelfCollisionSampling& result);

}  // namespace duet::collision
