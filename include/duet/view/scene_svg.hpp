#pragma once

#include <string>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"
#include "duet/view/view_plan.hpp"

namespace duet::view {

/// The projections of `duet render`: Top looks down the world z axis (the picture's right is
/// world -y, its up world +x: R1, on +y, is on the left); Front looks from +x back at the
/// robot (right = world +y, up = world +z).
enum class Projection { Top, Front };

/// "top" or "front". @throws duet::Error otherwise.
Projection parseProjection(const std::string& name);

struct SvgSettings {
  Projection projection = Projection::Top;
  double t = 0.0;               ///< s on the plan's clock (ignored without a plan)
  double pixels_per_m = 500.0;  ///< the drawing's width and height attributes
};

/// A static picture of the cell at time `settings.t`: every shape (cell bodies, fixed and
/// removable objects coloured by role as in the player, the arms' collision bodies posed at
/// their joint values) drawn as its exact orthographic outline (the convex hull of a box's
/// corners; a circle for a sphere, or a cylinder or capsule seen along its axis; the hull of
/// end circles otherwise), far ones first; drop zones as rings at the TCP's drop position.
/// User units are metres: a world point p is drawn at (u, -v) with (u, v) = (-p.y, p.x) for
/// Top and (p.y, p.z) for Front, so coordinates in the file are world coordinates (4 decimals).
/// Removable objects are polygons or circles with id "object-<id>".
std::string renderSceneSvg(const robot::RobotModel& robot, const scene::Scene& scene,
                           const ViewPlan* plan, const SvgSettings& settings);

}  // namespace duet::view
