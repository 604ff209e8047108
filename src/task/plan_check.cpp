#include <string>

#include "duet/task/task_planner.hpp"
#include "task_detail.hpp"

namespace duet::task {

std::optional<std::string> checkPlanSemantics(const Plan& plan, const TaskProblem& problem) {
  if (plan.status != PlanStatus::Solved) return "plan is not solved";
  if (plan.steps.empty()) return "plan has no steps";
  ObjectSet target_set;
  for (ObjectId t : problem.targets) target_set.set(t);
  ObjectSet gone;
  std::array<bool, kNumArms> finished{};
  std::map<ObjectId, int> grasps;
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const std::string where = "step " + std::to_string(s + 1) + ": ";
    const Step& step = plan.steps[s];
    ObjectSet now;
    bool any = false;
    for (ArmId r = 0; r < kNumArms; ++r) {
      const auto& action = step.actions[r];
      if (!action) continue;
      any = true;
      const std::string who = where + armName(r) + " on object " + std::to_string(action->object);
      if (action->arm != r) return who + ": action is in the wrong arm's slot";
      if (action->object < 0 || static_cast<std::size_t>(action->object) >= kMaxObjects)
        return who + ": object id out of range";
      if (finished[r]) return who + ": the arm already grasped its target";
      const bool target = target_set.test(action->object);
      if (action->kind == ActionKind::Grasp && !target) return who + ": grasps a non-target";
      if (action->kind == ActionKind::Remove && target) return who + ": removes a target";
      if (gone.test(action->object) || now.test(action->object))
        return who + ": the object is already gone or taken";
      if (action->blocking_set.test(action->object))
        return who + ": blocking set holds the object itself";
      if (!isSubset(action->blocking_set, gone)) {
        std::string missing;
        for (ObjectId o : members(action->blocking_set & ~gone))
          missing += (missing.empty() ? "" : ", ") + std::to_string(o);
        return who + ": blocking objects not gone in an earlier step (" + missing + ")";
      }
      if (action->kind == ActionKind::Grasp) {
        auto it = problem.assign.find(action->object);
        if (it != problem.assign.end() && it->second != r)
          return who + ": target assigned to " + armName(it->second);
        ++grasps[action->object];
        finished[r] = true;
      }
      now.set(action->object);
    }
    if (!any) return where + "no action";
    gone |= now;
  }
  for (ObjectId t : problem.targets)
    if (grasps[t] != 1)
      return "target " + std::to_string(t) + " grasped " + std::to_string(grasps[t]) + " times";
  return std::nullopt;
}

}  // namespace duet::task
