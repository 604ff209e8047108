#pragma once

#include "duet/core/types.hpp"

namespace duet::collision {

/// A removable object held in an arm's hand: it moves with the TCP. While an arm carries
/// something its hand is closed (the robot's Closed preshape bodies), else open.
struct Attachment {
  ObjectId object = -1;
  Pose tcp_T_object = Pose::Identity();  ///< TCP frame <- object frame (the grasp, inverted)
  /// The motion lifts the object from where it stood: it may touch the table it stands on, so
  /// the table is checked against it shrunk by CollisionSettings::attached_tolerance (for the
  /// lift from the grasp only; carried elsewhere it meets the padded table at its true size).
  bool lifting = false;
};

/// Answer for one configuration or motion of one arm.
struct CheckResult {
  bool fixed_collision = false;  ///< hits the table, the cell, a fixed object or itself
  ObjectSet hits;                ///< removable objects hit (never the attached one)
};

/// Arm `arm` at `q` (radians, the arm's joint order), carrying `attached` when given. The
/// request refers to the caller's vector, which must outlive the call.
struct StateCheck {
  ArmId arm = 0;
  const JointVector& q;
  const Attachment* attached = nullptr;
};

/// The straight joint-space motion of arm `arm` from `from` to `to` (carrying `attached` when
/// given). `stop_on_fixed`: stop at the first fixed collision (the hits found so far are
/// reported). Objects in `ignore` are neither looked at nor reported. The request refers to the
/// caller's vectors, which must outlive the call.
struct MotionCheck {
  ArmId arm = 0;
  const JointVector& from;
  const JointVector& to;
  const Attachment* attached = nullptr;
  bool stop_on_fixed = true;
  ObjectSet ignore{};
};

/// R1 at `q1` and R2 at `q2`, each carrying its attachment when given.
struct ArmsCheck {
  const JointVector& q1;
  const Attachment* attached1 = nullptr;
  const JointVector& q2;
  const Attachment* attached2 = nullptr;
};

}  // namespace duet::collision
