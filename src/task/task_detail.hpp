#pragma once

#include <array>
#include <string>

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

/// "unreachable by R1 and R2", or the arms' reasons joined ("R1: unreachable; R2: ...").
std::string describeNullArcs(const GraphNode& node);

/// The exact search behind TaskSettings::optimal.
Plan planOptimal(planning::MotionPlanner& planner, const TaskProblem& problem,
                 const TaskSettings& settings);

}  // namespace duet::task::detail
