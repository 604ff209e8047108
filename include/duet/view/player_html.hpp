#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/view/view_plan.hpp"

namespace duet::view {

/// Everything the player draws, as the JSON it embeds: the table and cell bodies, fixed and
/// removable objects (with their roles), per arm the kinematic chain (base pose, joint origins
/// and axes, links, each collision body's link, shape and origin, and when it shows: "always",
/// or only while the hand is "open" / "closed" (robot::HandPreshape)),
/// home, drop and the TCP at the drop, and the plan's steps and trajectories (null without a
/// plan). Poses are [x, y, z, qx, qy, qz, qw] (m, unit quaternion), world z up.
nlohmann::json playerData(const robot::RobotModel& robot, const scene::Scene& scene,
                          const ViewPlan* plan);

/// One self-contained HTML page (no network): three.js (Debian's libjs-three, or the file named
/// by DUET_THREE_JS) and the player (<data dir>/viewer/) inlined, with playerData() and the
/// task graph drawing `graph_svg` (SVG text; "" for none).
/// @throws duet::Error when an asset cannot be read.
std::string playerHtml(const robot::RobotModel& robot, const scene::Scene& scene,
                       const ViewPlan* plan, const std::string& graph_svg);

/// The task graph drawing of io::taskGraphToDot as SVG text (Graphviz through io::renderSvg).
/// @throws duet::Error as io::renderSvg does.
std::string taskGraphSvg(const task::Plan& plan, const std::vector<std::string>& names);

}  // namespace duet::view
