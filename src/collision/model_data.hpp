#pragma once

// What CollisionModel holds (immutable once built; collision_model.cpp builds it).

#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/distance_request.h>

#include <array>
#include <deque>
#include <utility>
#include <vector>

#include "body.hpp"
#include "duet/collision/collision_model.hpp"
#include "object_grid.hpp"

namespace duet::collision::detail {

/// Which pairs are never checked, for one arm in one hand preshape: its bodies against each
/// other, against the cell bodies and against the object it carries (MoveIt's
/// AllowedCollisionMatrix, restricted to the pairs Duet can skip). The check lists of ArmBodies
/// are derived from it.
class AllowedCollisions {
 public:
  AllowedCollisions() = default;
  AllowedCollisions(int bodies, int cells);
  int bodies() const { return n_; }
  int cells() const { return cells_; }
  /// Column of a cell body, and of the carried object.
  int cellEntry(int c) const { return n_ + c; }
  int carriedEntry() const { return n_ + cells_; }
  bool allowed(int body, int entry) const {
    return table_[static_cast<std::size_t>(body) * width() + static_cast<std::size_t>(entry)] != 0;
  }
  void set(int body, int entry, bool allowed);

 private:
  std::size_t width() const { return static_cast<std::size_t>(n_ + cells_ + 1); }
  int n_ = 0, cells_ = 0;
  std::vector<char> table_;
};

/// One arm in one hand preshape: its bodies (in the joint frames carrying them), rigid groups
/// and levers, and the pairs to check, derived from its AllowedCollisions.
struct ArmBodies {
  int dof = 0;
  Pose base_pose = Pose::Identity();
  int tip_joint = -1;
  Pose joint_T_tcp = Pose::Identity();  // the tip joint's frame <- TCP
  std::vector<BodyGeometry> bodies;
  AllowedCollisions allowed;
  std::vector<char> holds;          // rigid with the hand: never checked vs the carried object
  std::vector<char> closed_only;    // a body of the closed preshape (what carrying adds, too)
  std::vector<char> cell_excluded;  // bodies x cells
  std::vector<std::pair<int, int>> self_pairs;  // in the robot's order
  std::vector<std::vector<double>> lever;       // per body, per joint (bodyLever)
  std::vector<double> tcp_lever;                // per joint (tcpLever)
  std::vector<int> body_joint;                  // per body: the last joint moving it (-1: none)
  /// Bodies moved by the same joints (rigid together, e.g. the hand): one box test rejects the
  /// whole group.
  struct Group {
    std::vector<int> members;
    int joint = -1;  // the joint frame carrying it (-1: the arm's base)
    /// A sphere holding its bodies' capsules, in that frame, and its per-joint levers (the
    /// largest of its bodies').
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;
    std::vector<double> lever;
  };
  std::vector<Group> groups;
  std::vector<int> group_of;  // per body
  struct SelfGroup {
    int i, group;
    std::vector<int> js;  // the bodies of `group` body i is checked against
  };
  std::vector<SelfGroup> self_groups;  // self_pairs grouped by (i, group of j)
  /// Per body: its bounding capsule lies on the axis of the joint after its own, so that
  /// joint turns it into itself (relative to bodies it carries, distances do not change).
  std::vector<char> on_next_axis;
  const std::vector<Body>* parked = nullptr;  // the other arm at its home (other_arm_at_home)
  Aabb parked_box;
};

}  // namespace duet::collision::detail

namespace duet::collision {

struct CollisionModel::Data {
  const robot::RobotModel* robot = nullptr;
  CollisionSettings settings;
  /// Per arm, per hand preshape (0 open, 1 closed: while it carries something).
  std::array<std::array<detail::ArmBodies, 2>, kNumArms> arms;
  std::array<std::vector<detail::Body>, kNumArms> parked;  // the other arm's bodies at home
  std::deque<detail::BodyGeometry> statics;                // geometry of the placed bodies below
  std::vector<detail::Body> cells;      // the robot's cell bodies (+ the table when it has none)
  int table = -1;                       // index into cells
  detail::Body exact_table;             // unpadded, for lifted objects
  std::vector<detail::Body> fixed;      // the scene's fixed objects
  std::vector<detail::Body> removable;  // the scene's removable objects
  detail::ObjectGrid object_grid;       // over their boxes (used() false: look at every one)
  /// Per removable object, as carried: at its true size, and shrunk by attached_tolerance
  /// (while lifting, against the exact table it stood on).
  std::vector<detail::BodyGeometry> carried, lifted;
  fcl::CollisionRequestd request;
  fcl::DistanceRequestd distance_request;
};

}  // namespace duet::collision
