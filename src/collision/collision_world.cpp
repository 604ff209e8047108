#include "duet/collision/collision_world.hpp"

#include "duet/core/error.hpp"

namespace duet::collision {

CollisionWorld::CollisionWorld(const robot::RobotModel& robot, const scene::Scene& scene,
                               const CollisionSettings& settings)
    : CollisionWorld(std::make_shared<const CollisionModel>(robot, scene, settings)) {}

CollisionWorld::CollisionWorld(std::shared_ptr<const CollisionModel> model)
    : model_(std::move(model)) {
  DUET_THROW_UNLESS(model_ != nullptr, "collision world: no collision model");
  for (auto& c : contexts_) c = std::make_unique<CollisionContext>(*model_);
}

CollisionWorld::~CollisionWorld() = default;

CollisionContext& CollisionWorld::context(int arm) {
  DUET_THROW_UNLESS(arm >= 0 && arm <= kNumArms, "collision world: no arm " + std::to_string(arm));
  return *contexts_[static_cast<std::size_t>(arm)];
}

std::uint64_t CollisionWorld::collisionChecks() const {
  std::uint64_t sum = 0;
  for (const auto& c : contexts_) {
    for (ArmId a = 0; a < kNumArms; ++a) sum += c->checks(a);
    sum += c->armsChecks();
  }
  return sum;
}

std::uint64_t CollisionWorld::collisionChecks(ArmId arm) const {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  std::uint64_t sum = 0;
  for (const auto& c : contexts_) sum += c->checks(arm);
  return sum;
}

}  // namespace duet::collision
