// Kept apart from timing.cpp so that users of the callback overload need no CollisionWorld.
#include <memory>
#include <vector>

#include "duet/execution/timing.hpp"

namespace duet::execution {

TimedPlan timePlan(collision::CollisionWorld& world, const task::Plan& plan,
                   const ExecutionSettings& settings) {
  // The diagram search tests each sample against many: pose each once (snapshots, taken when
  // first needed).
  const StepCells step_cells = [&world](const std::vector<JointVector>& q1,
                                        const std::vector<const collision::Attachment*>& held1,
                                        const std::vector<JointVector>& q2,
                                        const std::vector<const collision::Attachment*>& held2) {
    auto snaps1 = std::make_shared<std::vector<collision::ArmSnapshot>>(q1.size());
    auto snaps2 = std::make_shared<std::vector<collision::ArmSnapshot>>(q2.size());
    return [&world, &q1, &held1, &q2, &held2, snaps1, snaps2](std::size_t i, std::size_t j) {
      auto& s1 = (*snaps1)[i];
      if (s1.empty()) s1 = world.snapshot({0, q1[i], held1[i]});
      auto& s2 = (*snaps2)[j];
      if (s2.empty()) s2 = world.snapshot({1, q2[j], held2[j]});
      return world.armsCollide(s1, s2);
    };
  };
  return timePlan(
      world.robot(), plan,
      [&world](const JointVector& q1, const collision::Attachment* a1, const JointVector& q2,
               const collision::Attachment* a2) {
        return world.armsCollide({q1, a1, q2, a2});
      },
      settings, step_cells);
}

}  // namespace duet::execution
