// The removal closure (Plan::search "closure" and the decision behind "exact"): decides in
// polynomial time whether a plan exists when the complete backtracking's budget runs out.
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

/// Objects gone after removing, with the arms in `arms`, every object that can go, until none
/// can; each removal is appended to `sequence` (with the arm of the smaller blocking set).
ObjectSet removeAll(const ManipulationTaskGraph& graph, const std::vector<ObjectId>& objects,
                    const ObjectSet& targets, ObjectSet gone, const std::vector<ArmId>& arms,
                    std::vector<std::pair<ObjectId, ArmId>>& sequence) {
  for (bool changed = true; changed;) {
    changed = false;
    for (ObjectId x : objects) {
      if (gone.test(x) || targets.test(x)) continue;
      std::optional<ArmId> best;
      for (ArmId r : arms) {
        const ArcAnswer& a = graph.answer(x, r);
        if (!a.reachable || !isSubset(a.blocking_set, gone)) continue;
        if (!best || a.blocking_set.count() < graph.answer(x, *best).blocking_set.count()) best = r;
      }
      if (!best) continue;
      gone.set(x);
      sequence.emplace_back(x, *best);
      changed = true;
    }
  }
  return gone;
}

}  // namespace

CompleteSearchResult removalClosure(planning::MotionPlanner& planner, const TaskProblem& problem,
                                    ManipulationTaskGraph& graph,
                                    std::array<ArmStats, kNumArms>& stats) {
  ObjectSet targets, queued;
  std::vector<ObjectId> objects(problem.targets.begin(), problem.targets.end());
  for (ObjectId t : problem.targets) targets.set(t);
  queued = targets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectId x = objects[i];
    if (!graph.contains(x)) graph.addNode(x);
    if (!graph.explored(x)) graph.expand(x, queryObject(planner, problem, x, stats));
    for (ArmId r = 0; r < kNumArms; ++r)
      for (ObjectId c : members(graph.answer(x, r).blocking_set & ~queued)) {
        queued.set(c);
        objects.push_back(c);
      }
  }
  std::sort(objects.begin(), objects.end());
  auto graspable = [&](ObjectId t, ArmId r, const ObjectSet& gone) {
    return graph.answer(t, r).reachable && isSubset(graph.answer(t, r).blocking_set, gone);
  };
  // Removals only ever help and only a grasp ends an arm, so a plan exists iff one of this
  // form does: every removal both arms can make, one target's grasp, every removal the other
  // arm can then make, the other target's grasp by it.
  std::vector<std::pair<ObjectId, ArmId>> sequence;  // a target's entry is its grasp
  const ObjectSet both = removeAll(graph, objects, targets, {}, {0, 1}, sequence);
  bool found = false;
  for (std::size_t first = 0; first < problem.targets.size() && !found; ++first) {
    const ObjectId t = problem.targets[first];
    for (ArmId r = 0; r < kNumArms && !found; ++r) {
      if (!graspable(t, r, both)) continue;
      std::vector<std::pair<ObjectId, ArmId>> rest{{t, r}};
      if (problem.targets.size() == 1) {
        found = true;
      } else {
        const ObjectId other = problem.targets[1 - first];
        ObjectSet gone = both;
        gone.set(t);
        gone = removeAll(graph, objects, targets, gone, {1 - r}, rest);
        if (graspable(other, 1 - r, gone)) {
          rest.emplace_back(other, 1 - r);
          found = true;
        }
      }
      if (found) sequence.insert(sequence.end(), rest.begin(), rest.end());
    }
  }
  CompleteSearchResult result;
  if (!found) return result;
  result.status = CompleteSearchResult::Status::Found;
  ObjectSet needed = targets;  // only what a target needs, directly or not
  for (auto it = sequence.rbegin(); it != sequence.rend(); ++it)
    if (needed.test(it->first)) needed |= graph.answer(it->first, it->second).blocking_set;
  for (const auto& [x, r] : sequence) {
    if (!needed.test(x)) continue;
    SequenceAction a{x, targets.test(x) ? ActionKind::Grasp : ActionKind::Remove, {}};
    a.arms[r] = true;
    result.sa.push_back(a);
  }
  return result;
}

}  // namespace duet::task::detail
