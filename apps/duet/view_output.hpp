#pragma once

#include <string>

#include "output.hpp"
#include "pipeline.hpp"

namespace duet::cli {

/// `duet plan --html OUT`: the player page (duet view) of a run just planned.
void writePlayerHtml(const GeometricRun& run, const PlanReport& report, const std::string& out);

}  // namespace duet::cli
