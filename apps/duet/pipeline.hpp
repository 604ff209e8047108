#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/timed_plan.hpp"
#include "duet/planning/planning_world.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/task/plan.hpp"

namespace duet::cli {

struct PipelineOptions {
  std::string planner = "mcr";
  std::optional<std::uint64_t> seed;  ///< overrides the scene's
  bool optimal = false;
  std::optional<int> budget;  ///< mcr's roadmap budget (vertices per arm); overrides the robot's
};

/// One run of Duet's whole job on a geometric scene: load and check, plan motions and tasks,
/// distribute, time and coordinate.
struct GeometricRun {
  scene::Scene scene;
  robot::RobotModel robot;
  std::unique_ptr<collision::CollisionWorld> world;
  planning::KnownGrasps known_grasps;  ///< the targets' candidates, from the reachability check
  /// Targets no arm allowed to grasp them has a reachable grasp of, with the grasps' failures.
  std::map<ObjectId, std::string> unreachable_targets;
  task::Plan plan;
  std::optional<execution::TimedPlan> timed;
  double wall_time_s = 0.0;
  std::vector<std::string> objectNames() const;
};

/// The robot a scene names, for io::loadRobot: a shipped name as is; a relative path to a
/// description is taken relative to the scene file.
std::string robotReference(const scene::Scene& scene);

/// Loads `scene` and its robot and checks them (duet::Error on bad input). The run is heap
/// allocated because its world refers to its scene and robot.
std::unique_ptr<GeometricRun> loadGeometric(const std::string& scene_path);
/// The same for a scene already in memory (e.g. generated).
std::unique_ptr<GeometricRun> loadGeometric(scene::Scene scene);
/// Plans a loaded scene (fills plan, timed, wall_time_s).
void planGeometric(GeometricRun& run, const PipelineOptions& options);

}  // namespace duet::cli
