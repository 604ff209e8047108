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
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ArmId arm = queries[i].arm;
    const planning::MotionResult& result = results.at(i);
    ArcAnswer& a = answers[arm];
    addQueryStats(stats[arm], result, wall);
    a.proven = result.proven;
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

void addQueryStats(ArmStats& stats, const planning::MotionResult& result, double wall) {
  ++stats.queries;
  stats.paths_computed += result.stats.paths_computed;
  stats.total_time_s += result.stats.time_s > 0.0 ? result.stats.time_s : wall;
  stats.collision_checks += result.stats.collision_checks;
}

bool unreachableByEveryArm(const GraphNode& node) {
  for (int r = 0; r < kNumArms; ++r)
    if (node.state[r] != RobotState::Null || (node.null_reason[r].rfind("unreachable", 0) != 0 &&
                                              node.null_reason[r].rfind("assigned", 0) != 0))
      return false;
  return true;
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

// Alg. 1 l. 2: create G with the target objects SG as roots.
ManipulationTaskGraph makeGraph(const planning::MotionPlanner& planner,
                                const TaskProblem& problem) {
  return ManipulationTaskGraph(problem.targets,
                               [&planner](ObjectId o) { return planner.objectName(o); });
}

std::string unprovenAnswer(const ManipulationTaskGraph& graph,
                           const planning::MotionPlanner& planner) {
  for (ObjectId x : graph.objects()) {
    if (!graph.explored(x)) continue;
    for (ArmId r = 0; r < kNumArms; ++r) {
      const ArcAnswer& a = graph.answer(x, r);
      if (a.proven) continue;
      const std::string what = armName(r) + " on " + planner.objectName(x);
      const std::string note = planner.budgetNote();
      const std::string budget =
          "the motion planner's budget" + (note.empty() ? "" : " (" + note + ")");
      return a.reachable ? what + ": its blocking set is only the smallest found within " + budget
                         : what + " is unreachable only within " + budget + " (" + a.reason + ")";
    }
  }
  return "";
}

}  // namespace detail

namespace {

void addStats(std::array<ArmStats, kNumArms>& to, const std::array<ArmStats, kNumArms>& from) {
  for (ArmId r = 0; r < kNumArms; ++r) {
    to[r].queries += from[r].queries;
    to[r].paths_computed += from[r].paths_computed;
    to[r].total_time_s += from[r].total_time_s;
    to[r].collision_checks += from[r].collision_checks;
  }
}

/// Algorithm 1, then (settings.complete) the complete backtracking, then the exact search.
Plan planDefault(planning::MotionPlanner& planner, const TaskProblem& problem,
                 const TaskSettings& settings) {
  ManipulationTaskGraph graph = detail::makeGraph(planner, problem);
  Plan plan = detail::planAlgorithm1(planner, problem, graph);
  if (plan.status == PlanStatus::Solved) return plan;
  if (!settings.complete) {
    plan.proven = false;
    plan.reason += " (not proven: Algorithm 1 alone is not complete)";
    return plan;
  }
  using Status = detail::CompleteSearchResult::Status;
  detail::CompleteSearchResult found = detail::completeBacktracking(
      planner, problem, graph, plan.stats, settings.max_backtracking_nodes);
  plan.search = "backtracking";
  if (found.status == Status::Budget) {
    // The removal closure decides; the exact search, within its budget, finds a shorter plan.
    found = detail::removalClosure(planner, problem, graph, plan.stats);
    plan.search = "closure";
    if (found.status == Status::Found) {
      Plan exact = detail::planOptimal(planner, problem, settings, &graph);
      if (exact.status == PlanStatus::Solved) {
        addStats(exact.stats, plan.stats);
        return exact;
      }
    }
  }
  plan.graph = graph.nodes();
  if (found.status == Status::Found) {
    DistributionResult distribution = taskDistribution(graph, found.sa);
    DUET_THROW_UNLESS(distribution.ok,
                      "task planner: taskDistribution could not order a complete search's "
                      "actions: " +
                          distribution.reason);
    plan.status = PlanStatus::Solved;
    plan.reason.clear();
    plan.steps = std::move(distribution.steps);
    return plan;
  }
  // A target that no allowed arm can reach, by exact answers (no reachable grasp), proves the
  // "no" by itself, whatever else the search relied on.
  for (ObjectId t : problem.targets) {
    if (!graph.explored(t)) continue;
    bool proven_unreachable = true;
    for (ArmId r = 0; r < kNumArms; ++r) {
      const ArcAnswer& a = graph.answer(t, r);
      if (a.reachable || !a.proven) proven_unreachable = false;
    }
    if (!proven_unreachable) continue;
    const std::string name = planner.objectName(t) + ": ";
    if (plan.reason.rfind(name, 0) != 0)
      plan.reason = name + detail::describeNullArcs(graph.node(t));
    return plan;
  }
  const std::string note = detail::unprovenAnswer(graph, planner);
  if (!note.empty()) {
    plan.proven = false;
    plan.reason += " (not proven: " + note + ")";
  }
  return plan;
}

/// A "no" that is not proven is decided again by the re-query closure; true when it found a plan.
bool solveByRequery(planning::MotionPlanner& planner, const TaskProblem& problem, Plan& plan) {
  detail::RequeryResult found = detail::requeryClosure(planner, problem, plan.stats);
  if (!found.found) return false;
  plan.status = PlanStatus::Solved;
  plan.reason.clear();
  plan.proven = true;
  plan.search = "requery";
  plan.steps = std::move(found.steps);
  return true;
}

}  // namespace

Plan planTasks(planning::MotionPlanner& planner, const TaskProblem& problem,
               const TaskSettings& settings) {
  detail::validateProblem(problem, planner);
  const auto t0 = std::chrono::steady_clock::now();
  const auto plan_once = [&] {
    Plan p = settings.optimal ? detail::planOptimal(planner, problem, settings)
                              : planDefault(planner, problem, settings);
    if (p.status == PlanStatus::NoSolution && !p.proven && settings.complete && planner.geometric())
      solveByRequery(planner, problem, p);
    return p;
  };
  Plan plan = plan_once();
  // "No" only once the motion planner's budget is spent: each expansion can only shrink the
  // blocking sets (MotionPlanner::expand), so the task search is run again on the new answers.
  int expansions = 0;
  while (plan.status == PlanStatus::NoSolution && !plan.proven && settings.complete &&
         planner.expand()) {
    ++expansions;
    Plan again = plan_once();
    addStats(again.stats, plan.stats);
    plan = std::move(again);
  }
  plan.expansions = expansions;
  if (plan.status == PlanStatus::NoSolution && plan.proven) plan.reason += " (proven)";
  plan.planning_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace duet::task
