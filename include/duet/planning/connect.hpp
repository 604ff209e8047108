#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "duet/planning/planner_settings.hpp"
#include "duet/planning/planning_world.hpp"

namespace duet::planning {

/// One free motion of one arm from `from` to `to`, carrying `attached` when set, clear of the
/// fixed geometry and of the removable objects in `avoid` (the others are not looked at).
struct ConnectQuery {
  ArmId arm = 0;
  JointVector from, to;
  std::optional<collision::Attachment> attached;
  ObjectSet avoid;
  std::uint64_t seed = 1;
  int iterations = 2000;  ///< RRT-Connect's budget
};

/// OMPL's RRT-Connect (in the rrtconnect module, loaded on first use) from `from` to `to` within
/// the query's iterations, with the sampling bounds and resolution of `settings`; the path
/// shortcut and every segment certified (PlanningWorld::certifyMotion). nullopt when none is
/// found. Deterministic for a seed. @throws duet::Error when the module cannot be loaded.
std::optional<std::vector<JointVector>> connect(PlanningWorld& world,
                                                const PlannerSettings& settings,
                                                const ConnectQuery& query);

}  // namespace duet::planning
