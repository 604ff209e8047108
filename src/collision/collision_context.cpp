#include "duet/collision/collision_context.hpp"

#include "context_data.hpp"
#include "duet/core/error.hpp"

namespace duet::collision {

CollisionContext::Data::Data(const CollisionModel::Data& m) {
  for (int a = 0; a < kNumArms; ++a) {
    for (int h = 0; h < 2; ++h) {
      detail::ArmState& d = preshapes[a][h];
      const detail::ArmBodies& k = m.arms[a][h];
      d.model = &k;
      d.joint_frames.assign(static_cast<std::size_t>(k.dof), Pose::Identity());
      d.bodies.reserve(k.bodies.size());
      for (const auto& g : k.bodies) d.bodies.emplace_back(g);
      d.group_box.assign(k.groups.size(), detail::Aabb{});
      d.sample = JointVector::Zero(k.dof);
      d.reach.assign(k.bodies.size() + 2, {});
      d.reach_at.assign(k.bodies.size() + 2, 0);
      d.carried_rel.assign(k.bodies.size(), 0.0);
      d.self_sweep.assign(k.self_pairs.size(), 0.0);
    }
    arms[a] = &preshapes[a][0];
  }
}

CollisionContext::CollisionContext(const CollisionModel& model)
    : model_(model), data_(std::make_unique<Data>(model.data())) {}

CollisionContext::~CollisionContext() = default;

std::uint64_t CollisionContext::checks(ArmId arm) const {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  return data_->checks[static_cast<std::size_t>(arm)].n.load(std::memory_order_relaxed);
}

std::uint64_t CollisionContext::armsChecks() const {
  return data_->checks[kNumArms].n.load(std::memory_order_relaxed);
}

}  // namespace duet::collision
