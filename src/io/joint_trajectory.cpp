#include "duet/io/joint_trajectory.hpp"

#include <cmath>

#include "duet/core/error.hpp"

namespace duet::io {
namespace {

std::vector<double> toVector(const JointVector& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

JointTrajectory armTrajectory(const execution::TimedPlan& timed, const robot::RobotModel& robot,
                              ArmId arm) {
  const robot::ArmModel& model = robot.arms.at(static_cast<std::size_t>(arm));
  JointTrajectory out;
  out.joint_names = model.jointNames();
  const auto zero = std::vector<double>(static_cast<std::size_t>(model.dof()), 0.0);
  out.points.push_back({0.0, toVector(model.home), zero, zero});
  std::vector<bool> measured{true};  // velocity from the plan (true) or to be differenced
  for (const auto& step : timed.steps) {
    const auto& trajectory = step.trajectories.at(static_cast<std::size_t>(arm));
    if (!trajectory) continue;
    for (const auto& p : trajectory->points) {
      const JointTrajectoryPoint& last = out.points.back();
      DUET_THROW_UNLESS(p.t >= last.time_from_start,
                        armName(arm) + ": trajectory time goes back at t=" + std::to_string(p.t));
      if (p.t == last.time_from_start) {
        const std::vector<double> q = toVector(p.q);
        for (std::size_t k = 0; k < q.size(); ++k)
          DUET_THROW_UNLESS(std::abs(q[k] - last.positions[k]) <= 1e-9,
                            armName(arm) + ": trajectory jumps at t=" + std::to_string(p.t));
        continue;
      }
      out.points.push_back({p.t, toVector(p.q), p.qd.size() ? toVector(p.qd) : zero, zero});
      measured.push_back(p.qd.size() != 0);
    }
  }
  auto& pts = out.points;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (measured[i]) continue;
    const std::size_t a = i ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
    const double dt = pts[b].time_from_start - pts[a].time_from_start;
    for (std::size_t k = 0; k < zero.size() && dt > 0; ++k)
      pts[i].velocities[k] = (pts[b].positions[k] - pts[a].positions[k]) / dt;
  }
  for (std::size_t i = 0; i < n && n > 1; ++i) {
    const std::size_t a = i ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
    const double dt = pts[b].time_from_start - pts[a].time_from_start;
    for (std::size_t k = 0; k < zero.size(); ++k)
      pts[i].accelerations[k] = (pts[b].velocities[k] - pts[a].velocities[k]) / dt;
  }
  return out;
}

nlohmann::json jointTrajectoriesToJson(const execution::TimedPlan& timed,
                                       const robot::RobotModel& robot, int decimals) {
  const double scale = std::pow(10.0, decimals);
  auto round = [&](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(decimals < 0 ? x : std::round(x * scale) / scale + 0.0);
    return a;
  };
  nlohmann::json out = nlohmann::json::object();
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    const JointTrajectory trajectory = armTrajectory(timed, robot, arm);
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : trajectory.points) {
      const auto ns = static_cast<long long>(std::llround(p.time_from_start * 1e9));
      points.push_back(
          {{"positions", round(p.positions)},
           {"velocities", round(p.velocities)},
           {"accelerations", round(p.accelerations)},
           {"effort", nlohmann::json::array()},
           {"time_from_start", {{"sec", ns / 1'000'000'000}, {"nanosec", ns % 1'000'000'000}}}});
    }
    out[armName(arm)] = {{"header", {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", ""}}},
                         {"joint_names", trajectory.joint_names},
                         {"points", std::move(points)}};
  }
  return out;
}

}  // namespace duet::io
