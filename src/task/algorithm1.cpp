// The paper's Algorithm 1 (IV-C): G grown greedily by root cost, the backtracking search over G
// after every expansion, the action set SA of the cheapest joint solution.
#include <deque>
#include <set>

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

struct JointSolution {
  bool ok = false;
  std::map<ObjectId, ArmId> grasp_arm;
  ObjectSet removals;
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

/// The joint solution for `targets` with the fewest removals over the grasp-arm assignments
/// (ties: the first assignment in order, R1 before R2 for the first target).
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

/// SA for a joint solution: every removal with the arms whose arc is usable and needs nothing
/// beyond the solution's removals (and grasped targets), then the grasps.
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

std::string joinNames(const std::vector<ObjectId>& objects, const planning::MotionPlanner& p) {
  std::string out;
  for (ObjectId o : objects) out += (out.empty() ? "" : ", ") + p.objectName(o);
  return out;
}

std::string failureReason(const ManipulationTaskGraph& graph, const TaskProblem& problem,
                          const std::vector<ObjectId>& taken, ObjectId target,
                          const planning::MotionPlanner& planner) {
  const std::string name = planner.objectName(target);
  const GraphNode& node = graph.node(target);
  if (graph.dead(target) && unreachableByEveryArm(node))
    return name + ": " + describeNullArcs(node);
  if (!taken.empty() && solveJointly(graph, problem, {target}).ok) {
    std::vector<std::string> arms;
    std::string only;
    for (ArmId r = 0; r < kNumArms; ++r) {
      TaskProblem single = problem;
      single.assign[target] = r;
      if (solveJointly(graph, single, {target}).ok)
        only += (only.empty() ? "" : " or ") + armName(r);
    }
    return name + ": no grasp arm is left for it once " + joinNames(taken, planner) +
           " is planned (only " + only + " can grasp it)";
  }
  // Everything below the target through the answers (Null arcs included).
  std::vector<std::string> loops, dead;
  ObjectSet seen;
  std::vector<ObjectId> stack{target};
  seen.set(target);
  while (!stack.empty()) {
    const ObjectId x = stack.back();
    stack.pop_back();
    const GraphNode& n = graph.node(x);
    // A root cause: dead by unreachability, not through loops or dead children.
    if (graph.dead(x) && x != target && unreachableByEveryArm(n))
      dead.push_back(planner.objectName(x) + " " + describeNullArcs(n));
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (n.null_reason[r].rfind("loop", 0) == 0)
        loops.push_back(planner.objectName(x) + "/" + armName(r) + " " + n.null_reason[r]);
      if (!graph.explored(x) || !graph.answer(x, r).reachable) continue;
      for (ObjectId c : members(graph.answer(x, r).blocking_set))
        if (graph.contains(c) && !seen.test(c)) {
          seen.set(c);
          stack.push_back(c);
        }
    }
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : "; ") + s;
    return out;
  };
  if (!loops.empty() && dead.empty()) return name + ": only loops remain (" + join(loops) + ")";
  if (!dead.empty()) {
    std::string out = name + ": its blocking objects cannot all be removed (" + join(dead);
    if (!loops.empty()) out += "; " + join(loops);
    return out + ")";
  }
  if (graph.dead(target)) return name + ": " + describeNullArcs(node);
  return name + ": no sequence of removals clears it";
}

}  // namespace

Plan planAlgorithm1(planning::MotionPlanner& planner, const TaskProblem& problem,
                    ManipulationTaskGraph& graph) {
  Plan plan;
  plan.search = "algorithm1";
  std::deque<ObjectId> queue(problem.targets.begin(), problem.targets.end());
  std::vector<ObjectId> taken;
  std::set<ObjectId> deferred;
  while (!queue.empty()) {
    const ObjectId target = queue.front();
    queue.pop_front();
    std::vector<ObjectId> active = taken;
    active.push_back(target);
    bool solved = false;
    while (true) {
      if (solveJointly(graph, problem, active).ok) {
        solved = true;
        break;
      }
      if (graph.dead(target)) break;
      const std::optional<ObjectId> next = graph.nextUnexplored(target);
      if (!next) break;
      graph.expand(*next, queryObject(planner, problem, *next, plan.stats));
    }
    if (solved) {
      taken.push_back(target);
      continue;
    }
    if (!queue.empty() && !deferred.count(target) && !graph.dead(target)) {
      deferred.insert(target);
      queue.push_back(target);
      continue;
    }
    plan.status = PlanStatus::NoSolution;
    plan.reason = failureReason(graph, problem, taken, target, planner);
    plan.graph = graph.nodes();
    return plan;
  }
  const JointSolution solution = solveJointly(graph, problem, taken);
  const std::vector<SequenceAction> sa = actionSet(graph, problem, solution);
  DistributionResult distribution = taskDistribution(graph, sa);
  plan.graph = graph.nodes();
  if (!distribution.ok) {
    plan.status = PlanStatus::NoSolution;
    plan.reason = "taskDistribution: " + distribution.reason;
    return plan;
  }
  plan.status = PlanStatus::Solved;
  plan.steps = std::move(distribution.steps);
  return plan;
}

}  // namespace duet::task::detail
