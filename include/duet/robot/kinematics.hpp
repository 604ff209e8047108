#pragma once

#include <vector>

#include "duet/robot/robot_model.hpp"

namespace duet::robot {

/// World poses of every link of `arm` (size arm.links.size()) at joint values `q`
/// (arm.dof() values). Allocation-free.
void forwardKinematics(const ArmModel& arm, const double* q, Pose* link_poses) noexcept;

/// World pose of the flange (tip link).
Pose flangePose(const ArmModel& arm, const JointVector& q);
/// World pose of the grasp frame (TCP).
Pose tcpPose(const ArmModel& arm, const JointVector& q);

/// Settings of inverseKinematics.
struct IkSettings {
  double tolerance = 1e-9;     ///< position (m) and orientation (rad) residual accepted
  int numeric_restarts = 20;   ///< damped least squares restarts for non-UR chains
  int numeric_iterations = 200;
  std::uint64_t seed = 1;
};

/// Every joint solution that puts the TCP at `world_T_tcp`, inside the joint limits
/// (closed form, up to 8, for UR chains; damped least squares with restarts otherwise).
/// Solutions are shifted by 2*pi into the limits; duplicates are removed.
std::vector<JointVector> inverseKinematics(const ArmModel& arm, const Pose& world_T_tcp,
                                           const IkSettings& settings = {});

/// True when q is inside the arm's joint limits.
bool withinLimits(const ArmModel& arm, const JointVector& q);

}  // namespace duet::robot
