#pragma once
// Small helpers of the validator's replay: its message formatting and a trajectory's joint
// values at a time (linear between its points, held before the first and after the last).

#include <algorithm>
#include <cstdio>
#include <string>

#include "duet/validate/validator.hpp"

namespace duet::validate::detail {

/// `v` with `digits` decimals.
inline std::string fmt(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

inline std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

inline JointVector interpolate(const ReplayTrajectory& traj, double t) {
  if (t <= traj.t.front()) return traj.q.front();
  if (t >= traj.t.back()) return traj.q.back();
  const auto it = std::upper_bound(traj.t.begin(), traj.t.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - traj.t.begin());
  const double u = (t - traj.t[k - 1]) / (traj.t[k] - traj.t[k - 1]);
  return traj.q[k - 1] + u * (traj.q[k] - traj.q[k - 1]);
}

}  // namespace duet::validate::detail
