// Rule K of the validator (docs/validation.md): joint limits over every trajectory point.
#include <cmath>

#include "replay_actions.hpp"
#include "replay_support.hpp"

namespace duet::validate::detail {

void checkKinematics(const robot::RobotModel& robot, const ArmActions& actions,
                     const ValidationSettings& settings,
                     const std::function<void(double, std::string)>& candidate) {
  const double slack = 1 + settings.limit_tolerance;
  for (int a = 0; a < kNumArms; ++a) {
    const auto& arm = robot.arms[a];
    JointVector previous = arm.home;
    for (const ArmAction& act : actions[a]) {
      const ReplayTrajectory& tr = *act.traj;
      const std::string where = "step " + std::to_string(act.step + 1) + ": " + armName(a);
      if (previous.size() == tr.q.front().size()) {
        const double jump = (tr.q.front() - previous).cwiseAbs().maxCoeff();
        if (jump > settings.continuity_tolerance)
          candidate(act.t0, where + " trajectory starts " + fmt(jump, 4) +
                                " rad away from where the arm is");
      }
      const std::size_t n = tr.t.size();
      for (int j = 0; j < arm.dof(); ++j) {
        const auto& lim = arm.joints[static_cast<std::size_t>(j)].limits;
        const std::string joint = " joint " + inQuotes(arm.joints[j].name);
        const auto speed = [&](std::size_t k) {  // over [t_k, t_k+1]; at rest outside
          return k + 1 < n ? (tr.q[k + 1][j] - tr.q[k][j]) / (tr.t[k + 1] - tr.t[k]) : 0.0;
        };
        for (std::size_t k = 0; k < n; ++k) {
          const double v = tr.q[k][j];
          if (v < lim.lower - settings.position_tolerance ||
              v > lim.upper + settings.position_tolerance) {
            candidate(tr.t[k], where + joint + " at " + fmt(v, 4) + " rad is outside its limits [" +
                                   fmt(lim.lower, 4) + ", " + fmt(lim.upper, 4) + "]");
            break;
          }
          if (k + 1 < n && std::abs(speed(k)) > lim.max_velocity * slack + 1e-6) {
            candidate(tr.t[k], where + joint + " moves at " + fmt(std::abs(speed(k)), 4) +
                                   " rad/s, limit " + fmt(lim.max_velocity, 4) + " rad/s");
            break;
          }
          // Velocity change at point k over half the intervals beside it.
          const double before = k > 0 ? tr.t[k] - tr.t[k - 1] : 0.0;
          const double after = k + 1 < n ? tr.t[k + 1] - tr.t[k] : 0.0;
          const double span = 0.5 * (before + after);
          if (span <= 0.0) continue;
          const double accel = std::abs(speed(k) - (k > 0 ? speed(k - 1) : 0.0)) / span;
          if (accel > lim.max_acceleration * slack + 1e-6) {
            candidate(tr.t[k], where + joint + " accelerates at " + fmt(accel, 4) +
                                   " rad/s^2, limit " + fmt(lim.max_acceleration, 4) + " rad/s^2");
            break;
          }
        }
      }
      previous = tr.q.back();
    }
  }
}

}  // namespace duet::validate::detail
