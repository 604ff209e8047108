#pragma once

// What a CollisionContext holds: everything a query changes.

#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_result.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <utility>
#include <vector>

#include "duet/collision/collision_context.hpp"
#include "model_data.hpp"

namespace duet::collision::detail {

/// One arm in one hand preshape, posed, with the sweeps of the motion being certified.
struct ArmState {
  const ArmBodies* model = nullptr;
  std::vector<Pose> joint_frames;  // per joint, after its rotation (robot::jointFrames)
  std::vector<Body> bodies;        // model->bodies, placed
  std::vector<Aabb> group_box;     // per group
  Aabb box;                        // of every body (and the carried object)
  JointVector sample;              // scratch for the motion's configurations
  Body carried_slot, lifted_slot;
  Body* carried = nullptr;  // the attached object at its true size while posed, else null
  /// While lifting (Attachment::lifting): the carried object shrunk by attached_tolerance, the
  /// body checked against the exact table it stood on; else null.
  Body* lifted = nullptr;
  ObjectId carried_id = -1;
  // certifyMotion's sweeps (motion_bounds.cpp)
  std::vector<double> group_sweep;  // per group: how far any of its points can move over the step
  double max_sweep = 0.0;           // the largest sweep, the carried object's included
  double carried_sweep = 0.0;
  std::vector<double> self_sweep;   // per self pair: bound on the bodies' relative displacement
  std::vector<double> carried_rel;  // per body: the carried object's, relative to the body
  std::vector<double> travel;       // per joint: |b - a|
  bool carrying = false;
  std::vector<double> carried_lever, carried_growth;                  // per joint
  std::vector<double> growth;                                         // per group, per joint
  std::vector<double> suffix;                                         // per group, per joint + 1
  std::vector<double> carried_suffix;                                 // per joint + 1
  std::array<Eigen::Vector3d, robot::kMaxArmDof> axis_org, axis_dir;  // posed joint axes
  /// Per body (and the carried object, then the lifted one): for its capsule's two segment
  /// ends, per joint, travel * (distance from the axis + growth over the step), valid while
  /// reach_at == steps.
  std::vector<std::array<double, 2 * robot::kMaxArmDof>> reach;
  std::vector<std::uint64_t> reach_at;
  std::uint64_t steps = 0;
  /// The pair that limited the step being taken and the one before (certifier).
  std::pair<const Body*, const Body*> limiter{nullptr, nullptr}, last_limiter{nullptr, nullptr};
};

}  // namespace duet::collision::detail

namespace duet::collision {

struct CollisionContext::Data {
  explicit Data(const CollisionModel::Data& m);
  std::array<std::array<detail::ArmState, 2>, kNumArms> preshapes;
  std::array<detail::ArmState*, kNumArms> arms{};  // the preshape posed last, per arm
  fcl::CollisionResultd result;
  fcl::DistanceResultd distance;
  /// Per arm, then arm against arm; on their own cache lines, read from any thread.
  struct alignas(64) Counter {
    std::atomic<std::uint64_t> n{0};
  };
  std::array<Counter, kNumArms + 1> checks{};
  void count(int slot) noexcept {
    checks[static_cast<std::size_t>(slot)].n.fetch_add(1, std::memory_order_relaxed);
  }
};

}  // namespace duet::collision
