#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "duet/planning/motion_planner.hpp"
#include "duet/task/task_graph.hpp"
#include "duet/task/task_planner.hpp"

namespace duet::task::detail {

/// duet::Error unless the problem is well formed for `planner`.
void validateProblem(const TaskProblem& problem, const planning::MotionPlanner& planner);

bool isTarget(const TaskProblem& problem, ObjectId object);

/// Queries every arm for `object` (Grasp for a target, Remove otherwise, gone = {}); an arm
/// other than a target's assigned arm is not queried. Adds to `stats`.
std::array<ArcAnswer, kNumArms> queryObject(planning::MotionPlanner& planner,
                                            const TaskProblem& problem, ObjectId object,
                                            std::array<ArmStats, kNumArms>& stats);

/// Adds one answer's counts to its arm's statistics (`wall`: the batch's wall time, for
/// planners that do not time their queries).
void addQueryStats(ArmStats& stats, const planning::MotionResult& result, double wall);

/// Every arm of `node` is Null as unreachable or not the assigned arm (not by loops or dead
/// children).
bool unreachableByEveryArm(const GraphNode& node);

/// "unreachable by R1 and R2", or the arms' reasons joined ("R1: unreachable; R2: ...").
std::string describeNullArcs(const GraphNode& node);

/// Why the first answer in G that is not proven (MotionResult::proven) leaves a "no" unproven
/// ("R1 on O3 is unreachable only within the motion planner's budget (...)"), or "".
std::string unprovenAnswer(const ManipulationTaskGraph& graph,
                           const planning::MotionPlanner& planner);

/// G with the problem's targets as roots, naming objects as the planner does.
ManipulationTaskGraph makeGraph(const planning::MotionPlanner& planner, const TaskProblem& problem);

/// Algorithm 1 on `graph` (fresh from makeGraph), which it grows; Plan::search "algorithm1".
Plan planAlgorithm1(planning::MotionPlanner& planner, const TaskProblem& problem,
                    ManipulationTaskGraph& graph);

/// The paper's backtracking search (IV-C, Algorithm 1 l. 18-19) for targets with fixed grasp
/// arms, over every assignment of distinct arms (backtracking.cpp): the joint solution with the
/// fewest removals.
struct JointSolution {
  bool ok = false;
  std::map<ObjectId, ArmId> grasp_arm;
  ObjectSet removals;
};

/// The joint solution for `targets` with the fewest removals over the grasp-arm assignments
/// (ties: the first assignment in order, R1 before R2 for the first target); ok false when
/// none has a solution in G.
JointSolution solveJointly(const ManipulationTaskGraph& graph, const TaskProblem& problem,
                           const std::vector<ObjectId>& targets);

/// SA for a joint solution (Algorithm 1 l. 20): every removal with the arms whose arc is usable
/// and needs nothing beyond the solution's removals (and grasped targets), then the grasps.
std::vector<SequenceAction> actionSet(const ManipulationTaskGraph& graph,
                                      const TaskProblem& problem, const JointSolution& solution);

/// What the complete backtracking found: grasp arms and removals with their arms.
struct CompleteSearchResult {
  enum class Status { Found, NoPlan, Budget } status = Status::NoPlan;
  std::vector<SequenceAction> sa;  ///< when Found: one arm per action, taskDistribution orders it
  std::size_t nodes = 0;           ///< search nodes visited
};

/// The complete backtracking of TaskSettings::complete over `graph`, which it grows by querying
/// the objects it needs; adds those queries to `stats`.
CompleteSearchResult completeBacktracking(planning::MotionPlanner& planner,
                                          const TaskProblem& problem, ManipulationTaskGraph& graph,
                                          std::array<ArmStats, kNumArms>& stats,
                                          std::size_t max_nodes);

/// The removal closure: decides in polynomial time whether a plan exists, over every object in
/// the closure of the targets' blocking sets (queried if G has not explored them); the plan it
/// finds (one arm per action) is correct but not short.
CompleteSearchResult removalClosure(planning::MotionPlanner& planner, const TaskProblem& problem,
                                    ManipulationTaskGraph& graph,
                                    std::array<ArmStats, kNumArms>& stats);

/// What the re-query closure found: the plan's steps, in order.
struct RequeryResult {
  bool found = false;
  std::vector<Step> steps;
  std::size_t queries = 0;  ///< motion queries asked
};

/// The re-query closure (Plan::search "requery"): removalClosure's decision, but each removal
/// and grasp is decided by asking the planner with the objects gone before it
/// (MotionQuery::gone) instead of by G's blocking sets, which were found with nothing gone. A
/// smallest set with nothing gone that holds an object no arm can take first does not mean
/// every path needs that object: with others gone, another path may need nothing (a target
/// ringed by four objects: the two on the far side are in its smallest set, the two on the
/// near side are enough once gone). The plan it finds removes every object it can, each
/// action waiting for all removals before it; complete when the planner's answers are.
RequeryResult requeryClosure(planning::MotionPlanner& planner, const TaskProblem& problem,
                             std::array<ArmStats, kNumArms>& stats);

/// The exact search behind TaskSettings::optimal; the answers of objects explored in `known`
/// are taken from it rather than asked again. Plan::search "exact".
Plan planOptimal(planning::MotionPlanner& planner, const TaskProblem& problem,
                 const TaskSettings& settings, const ManipulationTaskGraph* known = nullptr);

}  // namespace duet::task::detail
