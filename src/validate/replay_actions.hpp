#pragma once
// The validator's replay of a plan, per arm: its actions on the plan's clock, and rule K over
// their trajectories.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "duet/validate/validator.hpp"

namespace duet::validate::detail {

/// One action of one arm, on the plan's clock.
struct ArmAction {
  std::size_t step = 0;
  ObjectId object = -1;
  bool remove = true;
  const ReplayTrajectory* traj = nullptr;
  double t0 = 0.0, t1 = 0.0, grasp_t = 0.0, close_t = 0.0;
  std::optional<double> release_t, open_t;
  Pose tcp_T_object = Pose::Identity();
  Pose stood = Pose::Identity();   ///< world <- object where it stood at grasp_t
  std::optional<Pose> place_pose;  ///< where it is set down (rule P)
  std::optional<Pose> let_go;      ///< with a place_pose: the carried object's pose at release_t
};

using ArmActions = std::array<std::vector<ArmAction>, kNumArms>;

/// Rule K over every action's trajectory: positions, velocities and accelerations within the
/// limits, each trajectory starting where its arm is. Reports each violation to `candidate`
/// with its time.
void checkKinematics(const robot::RobotModel& robot, const ArmActions& actions,
                     const ValidationSettings& settings,
                     const std::function<void(double, std::string)>& candidate);

}  // namespace duet::validate::detail
