#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "duet/core/shape.hpp"
#include "duet/core/types.hpp"

namespace duet::scene {

/// An object on the table: removable (Scene::objects) or fixed (Scene::fixed).
struct Object {
  std::string id;                ///< e.g. "O1"
  Shape shape;                   ///< cylinder axis along the object's local z
  Pose pose = Pose::Identity();  ///< world <- object (the shape's centre)
  /// Grasp frames (TCP poses) in the object frame, listed in the scene; empty: generated.
  std::vector<Pose> grasps;
  int line = 0;  ///< 1-based line in the scene file, for messages
};

/// What a removal does with its object (docs/formats.md, key `dispose`): carry it off the table
/// to the arm's drop configuration, where it leaves the scene (the paper's); set it down on the
/// table (relocation); or set it down where a place exists and drop it where none does.
enum class Dispose { Drop, Relocate, RelocateOrDrop };

/// "drop", "relocate" or "relocate,drop"; parseDispose throws duet::Error for anything else.
const char* disposeName(Dispose dispose);
Dispose parseDispose(const std::string& text);

/// A rectangle of the table top where removed objects may be set down (key `place_regions`).
struct PlaceRegion {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  int line = 0;  ///< 1-based line in the scene file, for messages
};

/// A geometric scene (docs/formats.md), plain data. Parsing and checking:
/// duet/io/scene_io.hpp.
struct Scene {
  std::string name;
  std::string robot;  ///< robot name ("dual_ur5") or a path to a robot description
  std::uint64_t seed = 1;
  std::vector<Object> objects;  ///< removable; ObjectId indexes this vector
  std::vector<Object> fixed;
  std::vector<ObjectId> targets;     ///< the paper's SG, in the file's order
  std::map<ObjectId, ArmId> assign;  ///< target -> arm that must grasp it
  std::string source;                ///< the file it came from
  Dispose dispose = Dispose::Drop;
  std::vector<PlaceRegion> place_regions;  ///< where relocated objects may stand; empty: the table

  /// Index of the removable object named `id`, or -1.
  ObjectId objectIndex(const std::string& id) const;
  bool isTarget(ObjectId object) const;
};

}  // namespace duet::scene
