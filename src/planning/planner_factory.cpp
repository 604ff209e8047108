#include "duet/planning/planner_factory.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "duet/core/error.hpp"
#include "duet/core/module_loader.hpp"
#include "duet/planning/connect.hpp"
#include "duet/planning/mcr_planner.hpp"

namespace duet::planning {

namespace {

/// The planners, by name: the one list the CLI, the benchmarks and messages read.
constexpr std::array<std::pair<const char*, PlannerKind>, 2> kPlanners{{
    {"mcr", PlannerKind::Mcr},
    {"rrtconnect", PlannerKind::RrtConnect},
}};

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, kind] : kPlanners) names.emplace_back(name);
  return names;
}

PlannerKind parsePlannerKind(const std::string& name) {
  std::string expected;
  for (const auto& [n, kind] : kPlanners) {
    if (name == n) return kind;
    expected += (expected.empty() ? "'" : " or '") + std::string(n) + "'";
  }
  throw Error("--planner: expected " + expected + ", got '" + name + "'");
}

std::string toString(PlannerKind kind) {
  for (const auto& [name, k] : kPlanners)
    if (k == kind) return name;
  return "unknown";
}

namespace {

using MakeRrtConnect = MotionPlanner* (*)(const PlannerSettings&, PlanningWorld*);

/// The rrtconnect module (libduet_rrtconnect.so, which links OMPL), loaded on first use.
MakeRrtConnect rrtConnectFactory() {
  static std::once_flag once;
  static MakeRrtConnect factory = nullptr;
  static std::string error;
  std::call_once(once, [] {
    const std::string name = "libduet_rrtconnect.so";
    std::string tried;
    factory =
        reinterpret_cast<MakeRrtConnect>(loadModuleSymbol(name, "duet_make_rrtconnect", tried));
    if (!factory)
      error = "--planner rrtconnect: cannot load " + name + " (tried " + tried +
              "; set DUET_PLUGIN_DIR to its directory)";
  });
  DUET_THROW_UNLESS(factory, error);
  return factory;
}

using Connect = bool (*)(PlanningWorld&, const PlannerSettings&, const ConnectQuery&,
                         std::vector<JointVector>&);

Connect connectFunction() {
  static std::once_flag once;
  static Connect function = nullptr;
  static std::string error;
  std::call_once(once, [] {
    const std::string name = "libduet_rrtconnect.so";
    std::string tried;
    function = reinterpret_cast<Connect>(loadModuleSymbol(name, "duet_rrtconnect_connect", tried));
    if (!function)
      error = "free motions (RRT-Connect): cannot load " + name + " (tried " + tried +
              "; set DUET_PLUGIN_DIR to its directory)";
  });
  DUET_THROW_UNLESS(function, error);
  return function;
}

}  // namespace

std::optional<std::vector<JointVector>> connect(PlanningWorld& world,
                                                const PlannerSettings& settings,
                                                const ConnectQuery& query) {
  std::vector<JointVector> out;
  if (!connectFunction()(world, settings, query, out)) return std::nullopt;
  return out;
}

std::unique_ptr<MotionPlanner> makeMotionPlanner(const PlannerSettings& settings,
                                                 std::unique_ptr<PlanningWorld> world) {
  DUET_THROW_UNLESS(world, "makeMotionPlanner: no world");
  DUET_THROW_UNLESS(settings.resolution > 0.0 && settings.roadmap_resolution > 0.0,
                    "planner settings: resolution and roadmap_resolution must be positive");
  DUET_THROW_UNLESS(settings.k_neighbors > 0 && settings.roadmap_size >= 0,
                    "planner settings: k_neighbors must be positive, roadmap_size non-negative");
  if (settings.kind == PlannerKind::RrtConnect)
    return std::unique_ptr<MotionPlanner>(rrtConnectFactory()(settings, world.release()));
  return std::make_unique<McrPlanner>(settings, std::move(world));
}

}  // namespace duet::planning
