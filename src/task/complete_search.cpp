// The complete searches behind TaskSettings::complete: the backtracking over arm choices, and
// the removal closure that decides in polynomial time when the backtracking's budget runs out.
#include <algorithm>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

/// An arm for every target and for every object that must go, chosen depth first (the object
/// with the fewest arms left first; arms adding the fewest new objects first), a choice kept
/// while "must happen before" stays acyclic: each object of a chosen arc's blocking set before
/// the action, each removal by an arm before that arm's grasp. Acyclic means a plan: any
/// topological order runs (a grasped target is gone, so it may come before removals it blocks).
class CompleteBacktracking {
 public:
  CompleteBacktracking(planning::MotionPlanner& planner, const TaskProblem& problem,
                       ManipulationTaskGraph& graph, std::array<ArmStats, kNumArms>& stats,
                       std::size_t max_nodes)
      : planner_(planner), problem_(problem), graph_(graph), stats_(stats), max_nodes_(max_nodes) {
    arm_.fill(-1);
    for (ObjectId t : problem.targets) targets_.set(t);
  }

  CompleteSearchResult run() {
    CompleteSearchResult result;
    for (ObjectId t : problem_.targets) need(t);
    const bool found = search();
    result.nodes = nodes_;
    if (!found) {
      result.status =
          cut_ ? CompleteSearchResult::Status::Budget : CompleteSearchResult::Status::NoPlan;
      return result;
    }
    result.status = CompleteSearchResult::Status::Found;
    for (ObjectId x : members(assigned_ & ~targets_)) {
      SequenceAction a{x, ActionKind::Remove, {}};
      a.arms[arm_[x]] = true;
      result.sa.push_back(a);
    }
    for (ObjectId t : problem_.targets) {
      SequenceAction a{t, ActionKind::Grasp, {}};
      a.arms[arm_[t]] = true;
      result.sa.push_back(a);
    }
    return result;
  }

 private:
  struct Undo {
    std::vector<std::pair<ObjectId, ObjectId>> edges;
    ObjectSet needed;
  };

  /// `x` must be acted on; G gets its answers if it has none yet.
  void need(ObjectId x) {
    needed_.set(x);
    if (!graph_.contains(x)) graph_.addNode(x);
    if (!graph_.explored(x)) graph_.expand(x, queryObject(planner_, problem_, x, stats_));
  }

  bool viable(ObjectId x, ArmId r) const {
    if (!graph_.answer(x, r).reachable) return false;
    if (!targets_.test(x)) return true;
    for (ObjectId t : problem_.targets)
      if (t != x && arm_[t] == r) return false;  // an arm holds one target
    return true;
  }

  /// The next object to choose an arm for: the targets first (their arms say which removals
  /// precede which grasp), then the needed object with the fewest viable arms (ties: lowest id).
  std::optional<ObjectId> pick() const {
    for (ObjectId t : problem_.targets)
      if (arm_[t] < 0) return t;
    std::optional<ObjectId> best;
    int fewest = kNumArms + 1;
    for (ObjectId x : members(needed_ & ~assigned_)) {
      int n = 0;
      for (ArmId r = 0; r < kNumArms; ++r) n += viable(x, r);
      if (n < fewest) {
        fewest = n;
        best = x;
      }
    }
    return best;
  }

  bool reaches(ObjectId from, ObjectId to) const {
    ObjectSet seen;
    std::vector<ObjectId> stack{from};
    seen.set(from);
    while (!stack.empty()) {
      const ObjectId u = stack.back();
      stack.pop_back();
      if (u == to) return true;
      for (ObjectId v : members(before_[u] & ~seen)) {
        seen.set(v);
        stack.push_back(v);
      }
    }
    return false;
  }

  /// u before v; false (nothing added) when v already precedes u.
  bool addOrder(ObjectId u, ObjectId v, Undo& undo) {
    if (before_[u].test(v)) return true;
    if (reaches(v, u)) return false;
    before_[u].set(v);
    undo.edges.emplace_back(u, v);
    return true;
  }

  bool assign(ObjectId x, ArmId r, Undo& undo) {
    arm_[x] = r;
    assigned_.set(x);
    const ObjectSet& blocking = graph_.answer(x, r).blocking_set;
    for (ObjectId y : members(blocking))
      if (!addOrder(y, x, undo)) return false;
    if (!targets_.test(x))  // the targets' arms are chosen first
      for (ObjectId t : problem_.targets)
        if (arm_[t] == r && !addOrder(x, t, undo)) return false;
    for (ObjectId y : members(blocking & ~needed_)) {
      undo.needed.set(y);
      need(y);
    }
    return true;
  }

  void unassign(ObjectId x, const Undo& undo) {
    arm_[x] = -1;
    assigned_.reset(x);
    for (const auto& [u, v] : undo.edges) before_[u].reset(v);
    needed_ &= ~undo.needed;
  }

  bool search() {
    if (++nodes_ > max_nodes_) {
      cut_ = true;
      return false;
    }
    const std::optional<ObjectId> x = pick();
    if (!x) return true;
    std::vector<std::tuple<std::size_t, std::size_t, ArmId>> order;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (!viable(*x, r)) continue;
      const ObjectSet& blocking = graph_.answer(*x, r).blocking_set;
      order.emplace_back((blocking & ~needed_).count(), blocking.count(), r);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [fresh, size, r] : order) {
      Undo undo;
      if (assign(*x, r, undo) && search()) return true;
      unassign(*x, undo);
      if (cut_) return false;
    }
    return false;
  }

  planning::MotionPlanner& planner_;
  const TaskProblem& problem_;
  ManipulationTaskGraph& graph_;
  std::array<ArmStats, kNumArms>& stats_;
  std::size_t max_nodes_;
  std::size_t nodes_ = 0;
  bool cut_ = false;
  ObjectSet targets_, needed_, assigned_;
  std::array<ArmId, kMaxObjects> arm_;
  std::array<ObjectSet, kMaxObjects> before_{};  ///< before_[u]: what u must precede directly
};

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

CompleteSearchResult completeBacktracking(planning::MotionPlanner& planner,
                                          const TaskProblem& problem, ManipulationTaskGraph& graph,
                                          std::array<ArmStats, kNumArms>& stats,
                                          std::size_t max_nodes) {
  return CompleteBacktracking(planner, problem, graph, stats, max_nodes).run();
}

}  // namespace duet::task::detail
