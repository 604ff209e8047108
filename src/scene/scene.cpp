#include "duet/scene/scene.hpp"

#include <algorithm>

namespace duet::scene {

ObjectId Scene::objectIndex(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return static_cast<ObjectId>(i);
  return -1;
}

bool Scene::isTarget(ObjectId object) const {
  return std::find(targets.begin(), targets.end(), object) != targets.end();
}

}  // namespace duet::scene
