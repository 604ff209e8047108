#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duet/planning/motion_planner.hpp"
#include "duet/task/task_graph.hpp"

namespace duet::task {

using planning::ActionKind;

/// One action of a plan: `arm` removes or grasps `object`. It may run once every object in
/// `blocking_set` is gone.
struct Action {
  ArmId arm = 0;
  ObjectId object = -1;
  ActionKind kind = ActionKind::Remove;
  ObjectSet blocking_set;
  std::shared_ptr<const planning::ActionPath> path;  ///< null for abstract problems
};

/// A step of TS: at most one action per arm, run at the same time.
struct Step {
  std::array<std::optional<Action>, kNumArms> actions;
};

/// Per-arm statistics, the columns of the paper's Table I.
struct ArmStats {
  std::uint64_t queries = 0;
  std::uint64_t paths_computed = 0;
  double total_time_s = 0.0;
  std::uint64_t collision_checks = 0;
  double averageTime() const { return paths_computed ? total_time_s / paths_computed : 0.0; }
};

enum class PlanStatus { Solved, NoSolution };

/// The result of the task-level planner (Algorithm 1 + taskDistribution).
struct Plan {
  PlanStatus status = PlanStatus::NoSolution;
  std::string reason;            ///< why not solved; ends "(proven)" or "(not proven: ...)"
  std::vector<Step> steps;       ///< TS; empty when NoSolution
  std::vector<GraphNode> graph;  ///< the final manipulation task graph
  std::array<ArmStats, kNumArms> stats{};
  double planning_time_s = 0.0;
  /// NoSolution only: true when no plan exists over the planner's answers (the search was
  /// complete and every answer it used is exact, MotionResult::proven), false when a budget
  /// limited the search or an answer.
  bool proven = true;
  /// The search that produced the answer: "algorithm1" (the paper's, alone), "backtracking"
  /// (the complete backtracking after Algorithm 1 found nothing), "exact" (--optimal's search,
  /// asked for or after the backtracking's budget ran out), "closure" (the removal closure,
  /// when the exact search's budget ran out too), "requery" (the re-query closure), "makespan"
  /// (under the makespan objective, a plan of execution::MakespanSearch). See planTasks.
  std::string search{};
  /// How often the motion planner's budget was drawn on (MotionPlanner::expand) before this
  /// answer: 0 when the first search answered.
  int expansions = 0;

  int removals() const;
};

}  // namespace duet::task
