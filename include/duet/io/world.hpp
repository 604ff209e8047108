#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/time_parameterization.hpp"
#include "duet/execution/timed_plan.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/placement/relocation.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/planning/planning_world.hpp"
#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/task/plan.hpp"
#include "duet/task/task_planner.hpp"

namespace duet {

/// What a plan is chosen for. Removals: the paper's (fewest removals, then fewest steps), timed
/// step by step, both arms of a step starting together. Makespan: the shortest schedule found
/// (execution::planMakespan): the removals plan, timed in lockstep or scheduled without the
/// steps' lockstep (execution::schedulePlan: each arm runs its own actions, waiting only for the
/// objects it needs gone and for the other arm), or a plan of execution::MakespanSearch (which
/// arm removes and grasps what, in which order, each action asked with the objects before it
/// gone), whichever schedule ends first; never later than the removals plan.
enum class Objective { Removals, Makespan };

/// "removals" or "makespan"; parseObjective throws duet::Error for anything else.
const char* objectiveName(Objective objective);
Objective parseObjective(const std::string& name);

/// What a caller chooses for one planning run; everything else comes from the defaults and the
/// robot file (see Settings).
struct PlanOptions {
  planning::PlannerKind planner = planning::PlannerKind::Mcr;
  std::optional<std::uint64_t> seed;  ///< overrides the scene's
  bool optimal = false;
  std::optional<int> budget;  ///< mcr's roadmap budget (vertices per arm); overrides the robot's
  Objective objective = Objective::Removals;
  std::optional<scene::Dispose> dispose;  ///< overrides the scene's `dispose`
};

/// Every setting of one run, merged once: the defaults, then the robot file's values
/// (`roadmap_size`, `roadmap_budget`), then the scene's `dispose`, then PlanOptions.
struct Settings {
  planning::PlannerSettings planner;
  task::TaskSettings task;
  execution::ExecutionSettings execution;
  Objective objective = Objective::Removals;
  scene::Dispose dispose = scene::Dispose::Drop;  ///< the scene's, or PlanOptions'
  placement::PlacementSettings placement;
};

/// A geometric scene ready to plan: the scene, its robot, their checked geometry, the targets'
/// reachable grasps, and the collision world over them. Built by loadWorld; not copyable (the
/// collision world refers to the scene and robot). Planning uses the collision world's scratch:
/// one run at a time per World (different Worlds may plan on different threads).
struct World {
  scene::Scene scene;
  robot::RobotModel robot;
  std::unique_ptr<collision::CollisionWorld> collision;
  /// The grasp settings the reachability check used; the planners' must equal them for
  /// `known_grasps` to be reused.
  grasp::GraspSettings grasp;
  planning::KnownGrasps known_grasps;  ///< the targets' candidates, from the reachability check
  /// Targets no arm allowed to grasp them has a reachable grasp of, with the grasps' failures.
  std::map<ObjectId, std::string> unreachable_targets;

  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  std::vector<std::string> objectNames() const;
  /// The merged settings of a run with `options` (see Settings).
  Settings settings(const PlanOptions& options = {}) const;
};

/// The robot a scene names, for io::loadRobot: a shipped name as is; a relative path to a
/// description is taken relative to the scene file.
std::string robotReference(const scene::Scene& scene);

/// Loads the scene file (or takes the scene), loads its robot, checks the geometry and the
/// targets' reachability; `xacro_args` go to io::loadRobot (a robot whose URDF is a xacro).
/// @throws duet::Error on bad input (one line naming file and key).
std::unique_ptr<World> loadWorld(const std::string& scene_path,
                                 const io::XacroArgs& xacro_args = {});
std::unique_ptr<World> loadWorld(scene::Scene scene, const io::XacroArgs& xacro_args = {});

/// The targets' grasp candidates for every arm that may grasp them, for the planner to reuse. A
/// target that no such arm has a reachable grasp of is an answer, not bad input: `unreachable`
/// (when given) gets, per such target, "O1: unreachable: no arm has a reachable grasp (R1: ...)"
/// with how many grasps failed for which reason.
planning::KnownGrasps checkTargetsReachable(collision::CollisionWorld& world,
                                            const grasp::GraspSettings& settings = {},
                                            std::map<ObjectId, std::string>* unreachable = nullptr);

/// One planning run's results.
struct PlanRun {
  task::Plan plan;
  std::optional<execution::TimedPlan> timed;  ///< when solved
  double wall_time_s = 0.0;                   ///< planning and timing
};

/// Duet's whole job on a loaded world: plan motions and tasks, distribute, time and coordinate.
PlanRun planWorld(World& world, const Settings& settings);
inline PlanRun planWorld(World& world, const PlanOptions& options = {}) {
  return planWorld(world, world.settings(options));
}

}  // namespace duet
