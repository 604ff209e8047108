#pragma once

#include <cstdint>
#include <string>

#include "duet/scene/scene.hpp"

namespace duet::io {

/// How generateScene lays the objects out (see generateScene).
enum class Layout {
  Dense,   ///< everything in the reachable region, many objects near the targets (default)
  Sparse,  ///< targets apart, a few blockers each, the rest scattered over the table
};

/// "dense" or "sparse".
std::string layoutName(Layout layout);
/// The layout named "dense" or "sparse".
/// @throws duet::Error `layout: expected dense or sparse, got <name>` for any other name.
Layout parseLayout(const std::string& name);

/// Settings of generateScene. Lengths in metres, angles in radians; world frame of docs/formats.md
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

  Layout layout = Layout::Dense;
  // Sparse layout only (ignored by Dense):
  /// Region the scattered objects lie in: the table top (dual_ur5: x in [0.2, 1.1],
  /// |y| <= 0.8) less a margin; partly out of both arms' reach, clear of the mount.
  double table_x_min = 0.25, table_x_max = 1.05, table_y_max = 0.75;  ///< |y| <= table_y_max
  int max_blockers_per_target = 3;  ///< objects placed near each target, at most
  /// Footprint gap from a blocker to its target: blocker_gap plus up to near_target_distance
  /// (>= min_gap; wide enough that the hand grasping the blocker misses the target).
  double blocker_gap = 0.07;
  /// Angle (rad) around a target between neighbouring blockers: they stand in a fence facing
  /// the robot, the first straight between the target and the origin (+- a quarter of this).
  double blocker_spacing = 0.9;
  double target_separation = 0.3;  ///< between the two targets' centres, at least
  /// Between a target's footprint and that of any object but its own blockers, at least
  /// (>= min_gap), so that scattered objects and the other target's blockers stay off it.
  double target_clearance = 0.2;
  /// Between a blocker's footprint and a scattered object's, at least (>= min_gap).
  double blocker_clearance = 0.1;
};

/// A random clutter scene: num_objects upright cylinders (and about box_fraction boxes, yawed
/// about z) standing on the table (z centre = height / 2), ids O1..On, targets O1 and O2, no
/// fixed objects, no assignment, Scene::seed = settings.seed. Footprints (a box's is its
/// circumscribed circle) lie in the region and keep min_gap from each other. Targets are
/// placed first, then the others, some near a target. Values are rounded to 0.1 mm and 1e-4
/// rad. Deterministic for a seed on every platform (std::mt19937_64, own uniform mapping).
/// When a sampled size cannot be placed, smaller sizes down to radius_min are tried.
///
/// Layout::Dense (default; output unchanged since it was added) puts every object in the
/// region and each non-target near a target with probability near_target_fraction.
/// Layout::Sparse (realistic clutter that stays mostly solvable with many objects):
/// - the targets lie in the region, one at y >= 0 and one at y <= 0 (which one is drawn), their
///   centres target_separation apart, their footprints blocker_gap + twice the largest radius
///   drawn (a blocker's depth) further from the robot than x_min;
/// - each non-target becomes, with probability near_target_fraction, a blocker of a random
///   target that has fewer than max_blockers_per_target, placed inside the region in the next
///   slot of a fence in front of the target (towards the origin, blocker_spacing apart),
///   blocker_gap + up to near_target_distance from it; if no spot there is free, anywhere in
///   the region (still keeping target_clearance from the other target);
/// - all others are scattered over the table region (table_x_min..table_x_max,
///   |y| <= table_y_max), keeping target_clearance from both targets and blocker_clearance
///   from every blocker.
/// The largest radius is chosen from the table region's area instead of the region's; a table
/// that cannot hold num_objects objects of radius_min (more than 122 on dual_ur5's) gets
/// smaller objects, all of one radius (at least 5 mm), so that 500 fit.
/// @throws duet::Error on invalid settings or when an object cannot be placed after
///         attempts_per_object tries (the region is too crowded).
scene::Scene generateScene(const GeneratorSettings& settings);

}  // namespace duet::io
