#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <bitset>
#include <cstddef>
#include <string>
#include <vector>

namespace duet {

/// Index of a removable object in Scene::objects (0-based). Names live in the scene.
using ObjectId = int;
/// Index of an arm: 0 is R1, 1 is R2.
using ArmId = int;
inline constexpr int kNumArms = 2;

/// Upper bound on the number of removable objects in one scene.
inline constexpr std::size_t kMaxObjects = 512;
/// A set of removable objects as a bitset over ObjectId: the paper's SO_ij is one.
using ObjectSet = std::bitset<kMaxObjects>;

/// Joint values of one arm, in the order of ArmModel::joint_names (radians).
using JointVector = Eigen::VectorXd;
using Pose = Eigen::Isometry3d;

/// The members of `set` in increasing order.
inline std::vector<ObjectId> members(const ObjectSet& set) {
  std::vector<ObjectId> out;
  for (std::size_t i = set._Find_first(); i < set.size(); i = set._Find_next(i))
    out.push_back(static_cast<ObjectId>(i));
  return out;
}

/// True when every member of `a` is in `b`.
inline bool isSubset(const ObjectSet& a, const ObjectSet& b) { return (a & ~b).none(); }

inline std::string armName(ArmId arm) {
  std::string name = "R";  // not "R" + std::string: GCC 12 -Wrestrict false positive (PR105651)
  return name.append(std::to_string(arm + 1));
}

}  // namespace duet
