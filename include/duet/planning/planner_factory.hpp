#pragma once

#include <memory>
#include <string>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/planning/motion_planner.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/planning/planning_world.hpp"

namespace duet::planning {

/// The planners' names, in the order `--help` lists them ("mcr" first: the default).
std::vector<std::string> plannerNames();
/// "mcr" / "rrtconnect" -> PlannerKind. @throws duet::Error naming the value otherwise.
PlannerKind parsePlannerKind(const std::string& name);
std::string toString(PlannerKind kind);

/// The geometric planner `settings.kind` over `world` (which must outlive it), with grasps from
/// grasp::graspCandidates(world, ..., settings.grasp). rrtconnect lives in the shared module
/// libduet_rrtconnect.so (it alone links OMPL), loaded on first use from $DUET_PLUGIN_DIR, the
/// build tree or the install tree (@throws duet::Error naming the places tried). The first
/// rrtconnect planner of a process seeds OMPL's global RNG with settings.seed (it cannot be
/// reseeded later; the planner does not depend on it: it samples with its own generator seeded
/// from settings.seed and the query).
/// `known`: candidates already computed with settings.grasp (see KnownGrasps).
std::unique_ptr<MotionPlanner> makeMotionPlanner(const PlannerSettings& settings,
                                                 collision::CollisionWorld& world,
                                                 KnownGrasps known = {});

/// The same over any PlanningWorld (owned by the planner), e.g. a test world.
std::unique_ptr<MotionPlanner> makeMotionPlanner(const PlannerSettings& settings,
                                                 std::unique_ptr<PlanningWorld> world);

}  // namespace duet::planning
