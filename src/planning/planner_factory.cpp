#include "duet/planning/planner_factory.hpp"

#include <mutex>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "duet/core/error.hpp"
#include "duet/planning/mcr_planner.hpp"
#include "duet/planning/rrtconnect_planner.hpp"

namespace duet::planning {

PlannerKind parsePlannerKind(const std::string& name) {
  if (name == "mcr") return PlannerKind::Mcr;
  if (name == "rrtconnect") return PlannerKind::RrtConnect;
  throw Error("--planner: expected 'mcr' or 'rrtconnect', got '" + name + "'");
}

std::string toString(PlannerKind kind) { return kind == PlannerKind::Mcr ? "mcr" : "rrtconnect"; }

namespace {

/// OMPL's global RNG can be seeded only before the first RNG exists: once per process.
void seedOmplOnce(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // strict-mode failures are expected
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));
  });
}

}  // namespace

std::unique_ptr<MotionPlanner> makeMotionPlanner(const PlannerSettings& settings,
                                                 std::unique_ptr<PlanningWorld> world) {
  DUET_THROW_UNLESS(world, "makeMotionPlanner: no world");
  DUET_THROW_UNLESS(settings.resolution > 0.0 && settings.roadmap_resolution > 0.0,
                    "planner settings: resolution and roadmap_resolution must be positive");
  DUET_THROW_UNLESS(settings.k_neighbors > 0 && settings.roadmap_size >= 0,
                    "planner settings: k_neighbors must be positive, roadmap_size non-negative");
  seedOmplOnce(settings.seed);
  if (settings.kind == PlannerKind::RrtConnect)
    return std::make_unique<RrtConnectPlanner>(settings, std::move(world));
  return std::make_unique<McrPlanner>(settings, std::move(world));
}

}  // namespace duet::planning
