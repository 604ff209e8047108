// The paper's Algorithm 1 (IV-C), "Main": G grown greedily by root cost, the backtracking search
// over G (backtracking.cpp) after every expansion, the action set SA of the cheapest joint
// solution, taskDistribution (task_distribution.cpp). Comments "Alg. 1 l. N" cite the lines of
// the paper's listing that the code below them implements.
#include <deque>
#include <set>

#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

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
  // Alg. 1 l. 1: SA, TS <- {} (l. 2, G with the targets SG as roots, is makeGraph's).
  Plan plan;
  plan.search = "algorithm1";
  // Alg. 1 l. 3: select a target from SG (in the given order). A target whose search is
  // exhausted is deferred once behind the others (it may wait on a later target): Duet's.
  std::deque<ObjectId> queue(problem.targets.begin(), problem.targets.end());
  std::vector<ObjectId> taken;
  std::set<ObjectId> deferred;
  // Alg. 1 l. 4: while target != {}.
  while (!queue.empty()) {
    const ObjectId target = queue.front();
    queue.pop_front();
    std::vector<ObjectId> active = taken;
    active.push_back(target);
    bool solved = false;
    while (true) {
      // Alg. 1 l. 17-19: find a solution from O_aux to the target (the backtracking search),
      // here after every expansion: a node whose children were solved for an earlier target
      // needs no new Free node.
      if (solveJointly(graph, problem, active).ok) {
        solved = true;
        break;
      }
      if (graph.dead(target)) break;
      // Alg. 1 l. 5: select an unexplored node O_aux with root = target (least root cost).
      const std::optional<ObjectId> next = graph.nextUnexplored(target);
      // Alg. 1 l. 6, 24-26: none left: no solution for the target.
      if (!next) break;
      // Alg. 1 l. 7-8: the motion plan P_ij of every robot R_j for O_aux; l. 9-16: its
      // blocking sets' objects become children of O_aux or, already in G, are updated unless
      // they make a loop; l. 22-23: a node Null for every robot updates its parents
      // (ManipulationTaskGraph::expand).
      graph.expand(*next, queryObject(planner, problem, *next, plan.stats));
    }
    if (solved) {
      // Alg. 1 l. 20-21: the solution joins SA (the targets taken so far are solved jointly);
      // select a new target.
      taken.push_back(target);
      continue;
    }
    if (!queue.empty() && !deferred.count(target) && !graph.dead(target)) {
      deferred.insert(target);
      queue.push_back(target);
      continue;
    }
    // Alg. 1 l. 25-26: error: no solution for the target; break.
    plan.status = PlanStatus::NoSolution;
    plan.reason = failureReason(graph, problem, taken, target, planner);
    plan.graph = graph.nodes();
    return plan;
  }
  // Alg. 1 l. 27-28: a solution for each target in SG: TS <- taskDistribution(G, SA).
  const JointSolution solution = solveJointly(graph, problem, taken);
  const std::vector<SequenceAction> sa = actionSet(graph, problem, solution);
  DistributionResult distribution = taskDistribution(graph, sa);
  plan.graph = graph.nodes();
  if (!distribution.ok) {
    plan.status = PlanStatus::NoSolution;
    plan.reason = "taskDistribution: " + distribution.reason;
    return plan;
  }
  // Alg. 1 l. 29: return TS.
  plan.status = PlanStatus::Solved;
  plan.steps = std::move(distribution.steps);
  return plan;
}

}  // namespace duet::task::detail
