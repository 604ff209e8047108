#include "duet/task/task_planner.hpp"

#include <chrono>
#include <deque>
#include <set>

#include "duet/core/error.hpp"
#include "task_detail.hpp"

namespace duet::task {
namespace detail {

void validateProblem(const TaskProblem& problem, const planning::MotionPlanner& planner) {
  const int n = planner.numObjects();
  DUET_THROW_UNLESS(n >= 0 && static_cast<std::size_t>(n) <= kMaxObjects,
                    "task problem: " + std::to_string(n) + " objects (at most " +
                        std::to_string(kMaxObjects) + ")");
  DUET_THROW_UNLESS(!problem.targets.empty(), "task problem: no targets");
  DUET_THROW_UNLESS(problem.targets.size() <= static_cast<std::size_t>(kNumArms),
                    "task problem: " + std::to_string(problem.targets.size()) +
                        " targets but only " + std::to_string(kNumArms) + " arms");
  ObjectSet seen;
  for (ObjectId t : problem.targets) {
    DUET_THROW_UNLESS(t >= 0 && t < n, "task problem: target id " + std::to_string(t) +
                                           " out of range [0, " + std::to_string(n) + ")");
    DUET_THROW_UNLESS(!seen.test(t),
                      "task problem: target " + planner.objectName(t) + " given twice");
    seen.set(t);
  }
  std::set<ArmId> arms;
  for (const auto& [t, arm] : problem.assign) {
    DUET_THROW_UNLESS(t >= 0 && t < n && seen.test(t),
                      "task problem: assigned object " + std::to_string(t) + " is not a target");
    DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms,
                      "task problem: arm " + std::to_string(arm) + " out of range");
    DUET_THROW_UNLESS(arms.insert(arm).second,
                      "task problem: two targets assigned to " + armName(arm));
  }
}

bool isTarget(const TaskProblem& problem, ObjectId object) {
  for (ObjectId t : problem.targets)
    if (t == object) return true;
  return false;
}

std::array<ArcAnswer, kNumArms> queryObject(planning::MotionPlanner& planner,
                                            const TaskProblem& problem, ObjectId object,
                                            std::array<ArmStats, kNumArms>& stats) {
  std::array<ArcAnswer, kNumArms> answers;
  const bool target = isTarget(problem, object);
  std::vector<planning::MotionQuery> queries;
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    auto it = problem.assign.find(object);
    if (it != problem.assign.end() && it->second != arm) {
      answers[arm].reason = "assigned to " + armName(it->second);
      continue;
    }
    planning::MotionQuery query;
    query.arm = arm;
    query.object = object;
    query.kind = target ? ActionKind::Grasp : ActionKind::Remove;
    for (ObjectId t : problem.targets)
      if (t != object) query.avoid.set(static_cast<std::size_t>(t));
    queries.push_back(query);
  }
  // Both arms' queries at once: a planner may answer them concurrently.
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<planning::MotionResult> results = planner.queryAll(queries);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ArmId arm = queries[i].arm;
    const planning::MotionResult& result = results.at(i);
    ArcAnswer& a = answers[arm];
    ArmStats& s = stats[arm];
    ++s.queries;
    s.paths_computed += result.stats.paths_computed;
    s.total_time_s += result.stats.time_s > 0.0 ? result.stats.time_s : wall;
    s.collision_checks += result.stats.collision_checks;
    if (result.status == planning::MotionStatus::Found) {
      a.reachable = true;
      a.blocking_set = result.blocking_set;
      a.blocking_set.reset(object);
      a.path = result.path;
    } else {
      a.reason = result.reason.empty() ? "unreachable" : "unreachable: " + result.reason;
    }
  }
  return answers;
}

std::string describeNullArcs(const GraphNode& node) {
  bool all_unreachable = true;
  for (int r = 0; r < kNumArms; ++r)
    if (node.state[r] != RobotState::Null || node.null_reason[r].rfind("unreachable", 0) != 0)
      all_unreachable = false;
  if (all_unreachable) return kNumArms == 2 ? "unreachable by R1 and R2" : "unreachable";
  std::string out;
  for (int r = 0; r < kNumArms; ++r) {
    if (!out.empty()) out += "; ";
    out += armName(r) + ": ";
    out += node.state[r] == RobotState::Null ? node.null_reason[r] : stateLetter(node.state[r]);
  }
  return out;
}

}  // namespace detail

namespace {

using detail::isTarget;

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
  if (graph.dead(target)) {
    bool simple = true;
    for (int r = 0; r < kNumArms; ++r)
      simple = simple && (node.null_reason[r].rfind("unreachable", 0) == 0 ||
                          node.null_reason[r].rfind("assigned", 0) == 0);
    if (simple) return name + ": " + detail::describeNullArcs(node);
  }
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
    if (graph.dead(x) && x != target) {
      // A root cause: dead by unreachability, not through loops or dead children.
      bool cause = true;
      for (ArmId r = 0; r < kNumArms; ++r)
        cause = cause && (n.null_reason[r].rfind("unreachable", 0) == 0 ||
                          n.null_reason[r].rfind("assigned", 0) == 0);
      if (cause) dead.push_back(planner.objectName(x) + " " + detail::describeNullArcs(n));
    }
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
  if (graph.dead(target)) return name + ": " + detail::describeNullArcs(node);
  return name + ": no sequence of removals clears it";
}

Action makeAction(const ManipulationTaskGraph& graph, ArmId arm, ObjectId object, ActionKind kind) {
  Action a;
  a.arm = arm;
  a.object = object;
  a.kind = kind;
  a.blocking_set = graph.answer(object, arm).blocking_set;
  a.path = graph.answer(object, arm).path;
  return a;
}

Plan planGreedy(planning::MotionPlanner& planner, const TaskProblem& problem) {
  Plan plan;
  ManipulationTaskGraph graph(problem.targets,
                              [&planner](ObjectId o) { return planner.objectName(o); });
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
      graph.expand(*next, detail::queryObject(planner, problem, *next, plan.stats));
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

}  // namespace

DistributionResult taskDistribution(const ManipulationTaskGraph& graph,
                                    const std::vector<SequenceAction>& sa) {
  DistributionResult result;
  std::vector<SequenceAction> remaining = sa;
  std::array<bool, kNumArms> finished{};
  ObjectSet gone;
  auto ready = [&](const SequenceAction& a, ArmId r) {
    return a.arms[r] && isSubset(graph.answer(a.object, r).blocking_set, gone);
  };
  while (!remaining.empty()) {
    // Candidate actions per arm (indices into remaining; -1 = idle).
    std::array<std::vector<int>, kNumArms> options;
    for (ArmId r = 0; r < kNumArms; ++r) {
      options[r].push_back(-1);
      if (finished[r]) continue;
      for (std::size_t i = 0; i < remaining.size(); ++i)
        if (ready(remaining[i], r)) options[r].push_back(static_cast<int>(i));
    }
    static_assert(kNumArms == 2, "taskDistribution pairs actions for two arms");
    struct Score {
      int actions = -1, removals = 0, unlocked = 0;
      std::array<int, kNumArms> ids{};
    };
    auto better = [](const Score& a, const Score& b) {
      if (a.actions != b.actions) return a.actions > b.actions;
      if (a.removals != b.removals) return a.removals > b.removals;
      if (a.unlocked != b.unlocked) return a.unlocked > b.unlocked;
      return a.ids < b.ids;
    };
    auto unlocks = [&](ObjectId x) {
      int n = 0;
      for (const SequenceAction& y : remaining) {
        if (y.object == x) continue;
        for (ArmId r = 0; r < kNumArms; ++r)
          if (y.arms[r] && graph.answer(y.object, r).blocking_set.test(x)) {
            ++n;
            break;
          }
      }
      return n;
    };
    Score best;
    std::array<int, kNumArms> best_pair{-1, -1};
    for (int i : options[0]) {
      for (int j : options[1]) {
        if (i < 0 && j < 0) continue;
        if (i >= 0 && j >= 0 && remaining[i].object == remaining[j].object) continue;
        const std::array<int, kNumArms> pair{i, j};
        // A grasp ends its arm, which then holds its target where it lifted it, in the other
        // arm's way: a target is grasped in the last step (nothing left after it, so both
        // grasps run together, coordinated), or earlier only when a remaining action waits for
        // it. Every other remaining removal must stay possible for the other arm.
        bool valid = true;
        for (ArmId r = 0; r < kNumArms && valid; ++r) {
          if (pair[r] < 0 || remaining[pair[r]].kind != ActionKind::Grasp) continue;
          const ObjectId target = remaining[pair[r]].object;
          const ArmId h = 1 - r;
          const bool h_finishes =
              finished[h] || (pair[h] >= 0 && remaining[pair[h]].kind == ActionKind::Grasp);
          bool actions_left = false, awaited = false;
          for (std::size_t k = 0; k < remaining.size() && valid; ++k) {
            if (static_cast<int>(k) == pair[0] || static_cast<int>(k) == pair[1]) continue;
            const SequenceAction& other = remaining[k];
            actions_left = true;
            for (ArmId o = 0; o < kNumArms; ++o)
              if (other.arms[o] && graph.answer(other.object, o).blocking_set.test(target))
                awaited = true;
            if (other.kind != ActionKind::Remove) continue;
            if (h_finishes || !other.arms[h]) valid = false;
          }
          if (actions_left && !awaited) valid = false;
        }
        if (!valid) continue;
        Score s;
        s.actions = 0;
        for (ArmId r = 0; r < kNumArms; ++r) {
          if (pair[r] < 0) {
            s.ids[r] = static_cast<int>(kMaxObjects);
            continue;
          }
          const SequenceAction& a = remaining[pair[r]];
          ++s.actions;
          if (a.kind == ActionKind::Remove) {
            ++s.removals;
            s.unlocked += unlocks(a.object);
          }
          s.ids[r] = a.object;
        }
        if (better(s, best)) {
          best = s;
          best_pair = pair;
        }
      }
    }
    if (best.actions <= 0) {
      std::string left;
      for (const SequenceAction& a : remaining)
        left += (left.empty() ? "" : ", ") +
                std::string(a.kind == ActionKind::Grasp ? "grasp " : "remove ") +
                std::to_string(a.object);
      result.reason = "no action can run next (left: " + left + ")";
      return result;
    }
    Step step;
    ObjectSet done;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (best_pair[r] < 0) continue;
      const SequenceAction& a = remaining[best_pair[r]];
      step.actions[r] = makeAction(graph, r, a.object, a.kind);
      done.set(a.object);
      if (a.kind == ActionKind::Grasp) finished[r] = true;
    }
    std::vector<SequenceAction> rest;
    for (SequenceAction a : remaining) {
      if (done.test(a.object)) continue;
      for (ArmId r = 0; r < kNumArms; ++r)
        if (finished[r]) a.arms[r] = false;
      rest.push_back(a);
    }
    remaining = std::move(rest);
    gone |= done;
    result.steps.push_back(std::move(step));
  }
  result.ok = true;
  return result;
}

Plan planTasks(planning::MotionPlanner& planner, const TaskProblem& problem,
               const TaskSettings& settings) {
  detail::validateProblem(problem, planner);
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan = settings.optimal ? detail::planOptimal(planner, problem, settings)
                               : planGreedy(planner, problem);
  plan.planning_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace duet::task
