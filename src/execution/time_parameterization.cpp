#include "duet/execution/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "duet/core/error.hpp"

namespace duet::execution {

double SegmentProfile::s(double t) const {
  if (duration <= 0.0) return 1.0;
  if (t <= 0.0) return 0.0;
  if (t >= duration) return 1.0;
  if (t < accel_time) return 0.5 * acceleration * t * t;
  const double cruise_end = duration - accel_time;
  const double s_acc = 0.5 * acceleration * accel_time * accel_time;
  if (t <= cruise_end) return s_acc + peak_rate * (t - accel_time);
  const double r = duration - t;
  return 1.0 - 0.5 * acceleration * r * r;
}

double SegmentProfile::rate(double t) const {
  if (duration <= 0.0 || t <= 0.0 || t >= duration) return 0.0;
  if (t < accel_time) return acceleration * t;
  if (t <= duration - accel_time) return peak_rate;
  return acceleration * (duration - t);
}

SegmentProfile trapezoidalProfile(const JointVector& from, const JointVector& to,
                                  const std::vector<double>& max_velocity,
                                  const std::vector<double>& max_acceleration) {
  DUET_THROW_UNLESS(from.size() == to.size() &&
                        static_cast<std::size_t>(from.size()) == max_velocity.size() &&
                        max_velocity.size() == max_acceleration.size(),
                    "trapezoidalProfile: size mismatch between configurations and limits");
  double v = std::numeric_limits<double>::infinity();
  double a = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < from.size(); ++k) {
    const double d = std::abs(to[k] - from[k]);
    if (d <= 0.0) continue;
    v = std::min(v, max_velocity[k] / d);
    a = std::min(a, max_acceleration[k] / d);
  }
  SegmentProfile p;
  if (!std::isfinite(v)) return p;  // zero-length segment
  p.acceleration = a;
  if (v * v / a <= 1.0) {  // trapezoid: reaches the velocity limit
    p.peak_rate = v;
    p.accel_time = v / a;
    p.duration = 1.0 / v + v / a;
  } else {  // triangle: accelerate to the midpoint, decelerate to rest
    p.accel_time = std::sqrt(1.0 / a);
    p.peak_rate = a * p.accel_time;
    p.duration = 2.0 * p.accel_time;
  }
  return p;
}

SegmentProfile stretchProfile(const SegmentProfile& p, double duration) {
  DUET_THROW_UNLESS(p.duration > 0.0 && duration >= p.duration * (1 - 1e-12),
                    "stretchProfile: target duration shorter than the profile");
  const double k = duration / p.duration;
  SegmentProfile out;
  out.duration = duration;
  out.accel_time = p.accel_time * k;
  out.peak_rate = p.peak_rate / k;
  out.acceleration = p.acceleration / (k * k);
  return out;
}

void effectiveLimits(const robot::ArmModel& arm, const ExecutionSettings& settings,
                     std::vector<double>& max_velocity, std::vector<double>& max_acceleration) {
  const std::size_t n = arm.joints.size();
  DUET_THROW_UNLESS(settings.velocity_limits.empty() || settings.velocity_limits.size() == n,
                    "execution settings: velocity_limits has " +
                        std::to_string(settings.velocity_limits.size()) + " values, arm " +
                        arm.name + " has " + std::to_string(n) + " joints");
  DUET_THROW_UNLESS(
      settings.acceleration_limits.empty() || settings.acceleration_limits.size() == n,
      "execution settings: acceleration_limits has " +
          std::to_string(settings.acceleration_limits.size()) + " values, arm " + arm.name +
          " has " + std::to_string(n) + " joints");
  DUET_THROW_UNLESS(settings.velocity_scale > 0.0 && settings.acceleration_scale > 0.0,
                    "execution settings: velocity_scale and acceleration_scale must be > 0");
  max_velocity.resize(n);
  max_acceleration.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double v = settings.velocity_limits.empty() ? arm.joints[k].limits.max_velocity
                                                      : settings.velocity_limits[k];
    const double a = settings.acceleration_limits.empty() ? arm.joints[k].limits.max_acceleration
                                                          : settings.acceleration_limits[k];
    max_velocity[k] = v * settings.velocity_scale;
    max_acceleration[k] = a * settings.acceleration_scale;
    DUET_THROW_UNLESS(max_velocity[k] > 0.0 && std::isfinite(max_velocity[k]) &&
                          max_acceleration[k] > 0.0 && std::isfinite(max_acceleration[k]),
                      "execution settings: joint " + arm.joints[k].name +
                          " has a non-positive velocity or acceleration limit");
  }
}

ActionTiming timeActionPath(const planning::ActionPath& path, const robot::ArmModel& arm,
                            const ExecutionSettings& settings) {
  const auto& w = path.waypoints;
  DUET_THROW_UNLESS(!w.empty(), "timeActionPath: arm " + arm.name + " has an empty path");
  DUET_THROW_UNLESS(path.grasp_index < w.size(),
                    "timeActionPath: grasp_index " + std::to_string(path.grasp_index) +
                        " out of range (" + std::to_string(w.size()) + " waypoints)");
  DUET_THROW_UNLESS(
      path.release_index <= w.size() && path.release_index >= path.grasp_index,
      "timeActionPath: release_index " + std::to_string(path.release_index) + " out of range");
  DUET_THROW_UNLESS(settings.sample_period > 0.0, "execution settings: sample_period must be > 0");
  for (const auto& q : w)
    DUET_THROW_UNLESS(q.size() == arm.dof(), "timeActionPath: waypoint of size " +
                                                 std::to_string(q.size()) + " for arm " + arm.name +
                                                 " with " + std::to_string(arm.dof()) + " joints");
  std::vector<double> vmax, amax;
  effectiveLimits(arm, settings, vmax, amax);

  ActionTiming out;
  out.t.push_back(0.0);
  out.q.push_back(w[0]);
  out.qd.push_back(JointVector::Zero(w[0].size()));
  out.waypoint_t.push_back(0.0);
  out.waypoint_sample.push_back(0);
  // Every sample lies on the uniform grid t = m * h of the action's own clock: each segment's
  // duration is rounded up to a whole number of periods and its profile stretched in time to
  // fit (slower, so still within both limits). Then both arms of a step share one grid and
  // every move of the coordination diagram runs each moving arm exactly on its own profile.
  const double h = settings.sample_period;
  std::size_t m_total = 0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const SegmentProfile p = trapezoidalProfile(w[k], w[k + 1], vmax, amax);
    if (p.duration > 0.0) {
      const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(p.duration / h - 1e-9)));
      const SegmentProfile ps = stretchProfile(p, static_cast<double>(n) * h);
      for (std::size_t m = 1; m <= n; ++m) {
        out.t.push_back(static_cast<double>(m_total + m) * h);
        if (m == n) {
          out.q.push_back(w[k + 1]);
          out.qd.push_back(JointVector::Zero(w[k].size()));
        } else {
          const double t = static_cast<double>(m) * h;
          out.q.push_back(w[k] + ps.s(t) * (w[k + 1] - w[k]));
          out.qd.push_back(ps.rate(t) * (w[k + 1] - w[k]));
        }
      }
      m_total += n;
    }
    out.waypoint_t.push_back(static_cast<double>(m_total) * h);
    out.waypoint_sample.push_back(out.t.size() - 1);
  }
  const double t0 = static_cast<double>(m_total) * h;
  out.duration = t0;
  out.grasp_t = out.waypoint_t[path.grasp_index];
  if (path.release_index < w.size()) out.release_t = out.waypoint_t[path.release_index];
  return out;
}

}  // namespace duet::execution
