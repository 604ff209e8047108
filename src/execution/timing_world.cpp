// Kept apart from timing.cpp so that users of the callback overload need no CollisionWorld.
#include "duet/execution/timing.hpp"

namespace duet::execution {

TimedPlan timePlan(collision::CollisionWorld& world, const task::Plan& plan,
                   const ExecutionSettings& settings) {
  return timePlan(
      world.robot(), plan,
      [&world](const JointVector& q1, const collision::Attachment* a1, const JointVector& q2,
               const collision::Attachment* a2) { return world.armsCollide(q1, a1, q2, a2); },
      settings);
}

}  // namespace duet::execution
