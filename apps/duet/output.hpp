#pragma once

#include <chrono>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/timed_plan.hpp"
#include "duet/planning/planning_world.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/task/plan.hpp"

namespace duet::cli {

/// What `duet plan` shows and writes about one planning run.
struct PlanReport {
  const task::Plan& plan;
  const execution::TimedPlan* timed;  ///< null for abstract problems
  std::vector<std::string> object_names;
  double wall_time_s;
};

/// True when the YAML file has a top-level `paths` key (design.md: an abstract problem).
bool isAbstractProblemFile(const std::string& path);

double secondsSince(std::chrono::steady_clock::time_point start);

/// The plan as a table (step, R1's action, R2's action, duration) and Table I's statistics.
void printPlan(std::ostream& out, const PlanReport& report);

/// Where `duet plan` writes its files ("" = not at all; "-" = the JSON to stdout).
struct OutputOptions {
  std::string json_out, dot_out, svg_out;
  /// Wall-clock statistics in the JSON; off, the JSON is the same byte for byte for the same
  /// input and seed.
  bool wall_times = false;
};

void writeOutputs(const PlanReport& report, const robot::RobotModel* robot,
                  const OutputOptions& options);

/// Exit code for a plan; prints the reason of a failure on stderr.
int finish(const task::Plan& plan);

/// The targets' grasp candidates for every arm that may grasp them, for the planner to reuse. A
/// target that no such arm has a reachable grasp of is an answer, not bad input: `unreachable`
/// (when given) gets, per such target, "O1: unreachable: no arm has a reachable grasp (R1: ...)"
/// with how many grasps failed for which reason.
planning::KnownGrasps checkTargetsReachable(collision::CollisionWorld& world,
                                            const grasp::GraspSettings& settings = {},
                                            std::map<ObjectId, std::string>* unreachable = nullptr);

/// Writes `text` to `path` ("-" = stdout); duet::Error if it cannot.
void writeText(const std::string& path, const std::string& text);

}  // namespace duet::cli
