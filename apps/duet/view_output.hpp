#pragma once

#include <string>

#include "duet/io/world.hpp"
#include "output.hpp"

namespace duet::cli {

/// `duet plan --html OUT`: the player page (duet view) of a run just planned.
void writePlayerHtml(const World& world, const PlanReport& report, const std::string& out);

}  // namespace duet::cli
