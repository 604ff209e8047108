#include "duet/robot/robot_model.hpp"

namespace duet::robot {

std::vector<std::string> ArmModel::jointNames() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const auto& joint : joints) names.push_back(joint.name);
  return names;
}

std::vector<std::string> ArmModel::geometryGaps() const {
  std::vector<std::string> out;
  for (int j = 0; j < dof(); ++j) {
    bool moved = false;
    std::string links_of_joint;
    for (const auto& body : bodies) moved |= links[static_cast<std::size_t>(body.link)].joint == j;
    if (moved) continue;
    for (const auto& l : links)
      if (l.joint == j) links_of_joint += (links_of_joint.empty() ? "" : ", ") + l.name;
    out.push_back("joint '" + joints[static_cast<std::size_t>(j)].name +
                  "' moves no collision geometry (link " + links_of_joint + ")");
  }
  return out;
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
