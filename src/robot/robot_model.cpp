#include "duet/robot/robot_model.hpp"

namespace duet::robot {

std::vector<std::string> ArmModel::jointNames() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const auto& joint : joints) names.push_back(joint.name);
  return names;
}

int ArmModel::linkIndex(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::armIndex(const std::string& arm_name) const {
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (arms[i].name == arm_name) return static_cast<int>(i);
  return -1;
}

}  // namespace duet::robot
