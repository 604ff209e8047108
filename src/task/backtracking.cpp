// The backtracking searches over the manipulation task graph G: the paper's (IV-C; Algorithm 1
// l. 18-20: a solution from the explored node up to the target, and the action set SA it
// gives), and the complete backtracking over arm choices behind TaskSettings::complete
// (Plan::search "backtracking"), which decides when Algorithm 1 finds nothing; past its budget
// the removal closure decides (removal_closure.cpp).
#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

/// The backtracking search over G for a set of targets with fixed grasp arms: which arcs have a
/// solution, and the removals each node's cheapest solution needs.
class Backtracking {
 public:
  Backtracking(const ManipulationTaskGraph& graph, const TaskProblem& problem,
               const std::map<ObjectId, ArmId>& grasp_arm)
      : graph_(graph), problem_(problem), grasp_arm_(grasp_arm) {
    usable_.fill({-1, -1});
    have_set_.reset();
  }

  /// The arc of robot r from `x` has a solution: Free, or Blocked with every child solved.
  bool arcUsable(ObjectId x, ArmId r) {
    signed char& memo = usable_[x][r];
    if (memo >= 0) return memo == 1;
    memo = 0;  // the live arcs form a DAG; this only guards against misuse
    const GraphNode& n = graph_.node(x);
    bool ok = false;
    if (n.state[r] == RobotState::Free) {
      ok = true;
    } else if (n.state[r] == RobotState::Blocked) {
      ok = true;
      for (ObjectId c : members(n.blocking_set[r])) {
        if (isTarget(problem_, c)) {
          auto it = grasp_arm_.find(c);
          if (it == grasp_arm_.end() || it->second == r || !arcUsable(c, it->second)) ok = false;
        } else if (!solvable(c)) {
          ok = false;
        }
        if (!ok) break;
      }
    }
    memo = ok ? 1 : 0;
    return ok;
  }

  bool solvable(ObjectId x) {
    for (ArmId r = 0; r < kNumArms; ++r)
      if (arcUsable(x, r)) return true;
    return false;
  }

  /// Removals needed by the arc of robot r from `x` (its non-target children and theirs).
  ObjectSet arcRemovals(ObjectId x, ArmId r) {
    ObjectSet out;
    for (ObjectId c : members(graph_.node(x).blocking_set[r]))
      if (!isTarget(problem_, c)) out |= removalSet(c);
    return out;
  }

  /// `x` and the removals of its cheapest usable arc (ties: lowest arm). x must be solvable.
  const ObjectSet& removalSet(ObjectId x) {
    if (have_set_.test(x)) return set_[x];
    std::optional<ObjectSet> best;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (!arcUsable(x, r)) continue;
      ObjectSet s = arcRemovals(x, r);
      if (!best || s.count() < best->count()) best = s;
    }
    ObjectSet out = best.value_or(ObjectSet{});
    out.set(x);
    set_[x] = out;
    have_set_.set(x);
    return set_[x];
  }

 private:
  const ManipulationTaskGraph& graph_;
  const TaskProblem& problem_;
  const std::map<ObjectId, ArmId>& grasp_arm_;
  std::array<std::array<signed char, kNumArms>, kMaxObjects> usable_;
  std::array<ObjectSet, kMaxObjects> set_;
  ObjectSet have_set_;
};

void enumerateAssignments(const TaskProblem& problem, const std::vector<ObjectId>& targets,
                          std::size_t i, std::map<ObjectId, ArmId>& current,
                          std::vector<std::map<ObjectId, ArmId>>& out) {
  if (i == targets.size()) {
    out.push_back(current);
    return;
  }
  const ObjectId t = targets[i];
  for (ArmId r = 0; r < kNumArms; ++r) {
    auto it = problem.assign.find(t);
    if (it != problem.assign.end() && it->second != r) continue;
    bool used = false;
    for (const auto& [other, arm] : current) used = used || arm == r;
    if (used) continue;
    current[t] = r;
    enumerateAssignments(problem, targets, i + 1, current, out);
    current.erase(t);
  }
}

}  // namespace

JointSolution solveJointly(const ManipulationTaskGraph& graph, const TaskProblem& problem,
                           const std::vector<ObjectId>& targets) {
  std::vector<std::map<ObjectId, ArmId>> assignments;
  std::map<ObjectId, ArmId> current;
  enumerateAssignments(problem, targets, 0, current, assignments);
  JointSolution best;
  for (const auto& g : assignments) {
    bool explored = true;
    for (ObjectId t : targets) explored = explored && graph.explored(t);
    if (!explored) continue;
    Backtracking search(graph, problem, g);
    bool ok = true;
    ObjectSet removals;
    for (ObjectId t : targets) {
      if (!search.arcUsable(t, g.at(t))) {
        ok = false;
        break;
      }
      removals |= search.arcRemovals(t, g.at(t));
    }
    if (ok && (!best.ok || removals.count() < best.removals.count())) {
      best.ok = true;
      best.grasp_arm = g;
      best.removals = removals;
    }
  }
  return best;
}

std::vector<SequenceAction> actionSet(const ManipulationTaskGraph& graph,
                                      const TaskProblem& problem, const JointSolution& solution) {
  Backtracking search(graph, problem, solution.grasp_arm);
  ObjectSet target_set;
  for (ObjectId t : problem.targets) target_set.set(t);
  std::vector<SequenceAction> sa;
  for (ObjectId x : members(solution.removals)) {
    SequenceAction a{x, ActionKind::Remove, {}};
    for (ArmId r = 0; r < kNumArms; ++r)
      a.arms[r] = search.arcUsable(x, r) &&
                  isSubset(graph.node(x).blocking_set[r] & ~target_set, solution.removals);
    sa.push_back(a);
  }
  for (ObjectId t : problem.targets) {
    SequenceAction a{t, ActionKind::Grasp, {}};
    a.arms[solution.grasp_arm.at(t)] = true;
    sa.push_back(a);
  }
  return sa;
}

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

}  // namespace

CompleteSearchResult completeBacktracking(planning::MotionPlanner& planner,
                                          const TaskProblem& problem, ManipulationTaskGraph& graph,
                                          std::array<ArmStats, kNumArms>& stats,
                                          std::size_t max_nodes) {
  return CompleteBacktracking(planner, problem, graph, stats, max_nodes).run();
}

}  // namespace duet::task::detail
