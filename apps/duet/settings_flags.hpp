#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

#include "duet/planning/planner_settings.hpp"

namespace duet::cli {

/// `duet plan`'s flags for planning::plannerSettingFields(), one per field, each with its range
/// and its default in `--help`. A flag given overrides the merged settings (defaults, then the
/// robot file's values).
class PlannerSettingFlags {
 public:
  void add(CLI::App& command);
  void apply(planning::PlannerSettings& settings) const;

 private:
  std::vector<std::function<void(planning::PlannerSettings&)>> appliers_;
};

}  // namespace duet::cli
