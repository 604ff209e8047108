#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "duet/execution/timed_plan.hpp"
#include "duet/robot/robot_model.hpp"

/// One arm's whole timed trajectory over a plan, in the shape of ROS's
/// trajectory_msgs/JointTrajectory (docs/formats.md, "Joint trajectories").
namespace duet::io {

struct JointTrajectoryPoint {
  double time_from_start = 0.0;                              ///< s on the plan's clock
  std::vector<double> positions, velocities, accelerations;  ///< rad, rad/s, rad/s^2
};

struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<JointTrajectoryPoint> points;  ///< strictly increasing time_from_start
};

/// Arm `arm`'s trajectory over the whole plan: at home at t = 0, then every action's points in
/// order. The arm rests between actions (its last point holds until the next action's first,
/// at the same configuration), so a point whose time equals the previous one's (an action
/// starting when the previous ended) is dropped. Velocities are the planner's (the timing
/// profile's exact rates; finite differences of the positions where the plan has none);
/// accelerations are finite differences of the velocities (central inside, one-sided at the
/// ends). An arm that never acts gets the single home point. @throws duet::Error when an action
/// does not start where the arm is (1e-9 rad) or its times go backwards.
JointTrajectory armTrajectory(const execution::TimedPlan& timed, const robot::RobotModel& robot,
                              ArmId arm);

/// {"R1": JointTrajectory, "R2": ...} as ROS 2 JSON (rosbridge's shape): {"header": {"stamp":
/// {"sec", "nanosec"}, "frame_id": ""}, "joint_names", "points": [{"positions", "velocities",
/// "accelerations", "effort": [], "time_from_start": {"sec", "nanosec"}}]}. Values are rounded to
/// `decimals` places (negative: full precision); time_from_start to whole nanoseconds.
nlohmann::json jointTrajectoriesToJson(const execution::TimedPlan& timed,
                                       const robot::RobotModel& robot, int decimals = 6);

}  // namespace duet::io
