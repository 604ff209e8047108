#include "duet/scene/scene.hpp"

#include <algorithm>

#include "duet/core/error.hpp"

namespace duet::scene {

ObjectId Scene::objectIndex(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return static_cast<ObjectId>(i);
  return -1;
}

bool Scene::isTarget(ObjectId object) const {
  return std::find(targets.begin(), targets.end(), object) != targets.end();
}

const char* disposeName(Dispose dispose) {
  switch (dispose) {
    case Dispose::Relocate:
      return "relocate";
    case Dispose::RelocateOrDrop:
      return "relocate,drop";
    case Dispose::Drop:
      break;
  }
  return "drop";
}

Dispose parseDispose(const std::string& text) {
  for (Dispose d : {Dispose::Drop, Dispose::Relocate, Dispose::RelocateOrDrop})
    if (text == disposeName(d)) return d;
  throw Error("dispose: expected drop, relocate or relocate,drop, got '" + text + "'");
}

}  // namespace duet::scene
