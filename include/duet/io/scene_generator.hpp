#pragma once

#include <cstdint>
#include <string>

#include "duet/scene/scene.hpp"

namespace duet::io {

/// Settings of generateScene. Lengths in metres, angles in radians; world frame of design.md
/// (table top z = 0, x away from the robot).
struct GeneratorSettings {
  int num_objects = 10;    ///< removable objects, the 2 targets included (2..kMaxObjects)
  std::uint64_t seed = 1;  ///< same seed, same scene (byte for byte through writeScene)
  std::string robot = "dual_ur5";
  std::string name;           ///< scene name; empty: "generated_n<N>_s<seed>"
  double box_fraction = 0.2;  ///< share of non-target objects that are (yawed) boxes
  /// Region every object's footprint lies in: the cell's guaranteed-reachable region.
  double x_min = 0.35, x_max = 0.85, y_max = 0.45;  ///< |y| <= y_max
  double radius_min = 0.025, radius_max = 0.04;     ///< cylinder radius; box half-diagonal
  double height_min = 0.10, height_max = 0.16;
  double min_gap = 0.015;  ///< between the footprints of any two objects
  /// Share of non-target objects placed near a target (mostly on the robot's side of it), so
  /// that targets are often blocked.
  double near_target_fraction = 0.5;
  double near_target_distance = 0.06;  ///< extra distance beyond contact + min_gap, at most
  int attempts_per_object = 2000;      ///< placement tries before giving up (never hangs)
};

/// A random clutter scene: num_objects upright cylinders (and about box_fraction boxes, yawed
/// about z) standing on the table (z centre = height / 2), ids O1..On, targets O1 and O2, no
/// fixed objects, no assignment, Scene::seed = settings.seed. Footprints (a box's is its
/// circumscribed circle) lie in the region and keep min_gap from each other. Targets are
/// placed first, then the others, some near a target. Values are rounded to 0.1 mm and 1e-4
/// rad. Deterministic for a seed on every platform (std::mt19937_64, own uniform mapping).
/// When a sampled size cannot be placed, smaller sizes down to radius_min are tried.
/// @throws duet::Error on invalid settings or when an object cannot be placed after
///         attempts_per_object tries (the region is too crowded).
scene::Scene generateScene(const GeneratorSettings& settings);

}  // namespace duet::io
