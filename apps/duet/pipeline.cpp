#include "pipeline.hpp"

#include <filesystem>

#include "duet/execution/timing.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/task/task_planner.hpp"
#include "output.hpp"

namespace duet::cli {

std::vector<std::string> GeometricRun::objectNames() const {
  std::vector<std::string> names;
  for (const auto& object : scene.objects) names.push_back(object.id);
  return names;
}

std::string robotReference(const scene::Scene& scene) {
  const std::filesystem::path robot(scene.robot);
  const bool is_path = scene.robot.find('/') != std::string::npos || robot.has_extension();
  if (!is_path || robot.is_absolute() || scene.source.empty()) return scene.robot;
  return (std::filesystem::path(scene.source).parent_path() / robot).string();
}

std::unique_ptr<GeometricRun> loadGeometric(scene::Scene scene) {
  auto run = std::make_unique<GeometricRun>();
  run->scene = std::move(scene);
  run->robot = io::loadRobot(robotReference(run->scene));
  io::checkSceneGeometry(run->scene, run->robot);
  run->world = std::make_unique<collision::CollisionWorld>(run->robot, run->scene);
  run->known_grasps = checkTargetsReachable(*run->world, planning::PlannerSettings{}.grasp,
                                            &run->unreachable_targets);
  return run;
}

std::unique_ptr<GeometricRun> loadGeometric(const std::string& scene_path) {
  return loadGeometric(io::loadScene(scene_path));
}

void planGeometric(GeometricRun& run, const PipelineOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  planning::PlannerSettings planner_settings;
  planner_settings.kind = planning::parsePlannerKind(options.planner);
  planner_settings.seed = options.seed.value_or(run.scene.seed);
  if (run.robot.roadmap_size > 0) planner_settings.roadmap_size = run.robot.roadmap_size;
  if (run.robot.roadmap_budget > 0) planner_settings.roadmap_budget = run.robot.roadmap_budget;
  if (options.budget) planner_settings.roadmap_budget = *options.budget;
  auto planner = planning::makeMotionPlanner(planner_settings, *run.world, run.known_grasps);

  task::TaskSettings settings;
  settings.optimal = options.optimal;
  const task::TaskProblem problem{run.scene.targets, run.scene.assign};
  run.plan = task::planTasks(*planner, problem, settings);
  // A target that no allowed arm has a reachable grasp of proves "no solution" by itself,
  // whatever else the search relied on; the reason gives the grasps' failures.
  for (const auto& [target, why] : run.unreachable_targets) {
    if (run.plan.status != task::PlanStatus::NoSolution) break;
    run.plan.reason = why + " (proven)";
    run.plan.proven = true;
    break;
  }
  run.timed.reset();
  if (run.plan.status == task::PlanStatus::Solved)
    run.timed = execution::timePlan(*run.world, run.plan, execution::ExecutionSettings{});
  run.wall_time_s = secondsSince(t0);
}

}  // namespace duet::cli
