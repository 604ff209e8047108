#include "duet/execution/time_parameterization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duet/core/error.hpp"

namespace duet::execution {
namespace {

robot::ArmModel makeArm(int dof, double v, double a) {
  robot::ArmModel arm;
  arm.name = "R1";
  for (int k = 0; k < dof; ++k) {
    robot::ArmJoint j;
    j.name = "R1_j" + std::to_string(k);
    j.limits.max_velocity = v;
    j.limits.max_acceleration = a;
    arm.joints.push_back(j);
  }
  arm.home = JointVector::Zero(dof);
  return arm;
}

ExecutionSettings unscaled() {
  ExecutionSettings s;
  s.velocity_scale = 1.0;
  s.acceleration_scale = 1.0;
  return s;
}

JointVector vec(std::initializer_list<double> v) {
  JointVector q(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(TrapezoidalProfile, HandComputedTrapezoid) {
  // 1 rad at v = 1, a = 2: accelerate 0.5 s (0.25 rad), cruise 0.5 s, decelerate 0.5 s.
  const SegmentProfile p = trapezoidalProfile(vec({0.0}), vec({1.0}), {1.0}, {2.0});
  EXPECT_NEAR(p.duration, 1.5, 1e-12);
  EXPECT_NEAR(p.accel_time, 0.5, 1e-12);
  EXPECT_NEAR(p.s(0.5), 0.25, 1e-12);
  EXPECT_NEAR(p.s(0.75), 0.5, 1e-12);
  EXPECT_NEAR(p.s(1.0), 0.75, 1e-12);
  EXPECT_NEAR(p.rate(0.75), 1.0, 1e-12);
}

TEST(TrapezoidalProfile, HandComputedTriangle) {
  // 1 rad at v = 10, a = 1: never reaches v; 1 s up to 0.5 rad, 1 s down.
  const SegmentProfile p = trapezoidalProfile(vec({0.0}), vec({-1.0}), {10.0}, {1.0});
  EXPECT_NEAR(p.duration, 2.0, 1e-12);
  EXPECT_NEAR(p.s(1.0), 0.5, 1e-12);
  EXPECT_NEAR(p.rate(1.0), 1.0, 1e-12);
}

TEST(TrapezoidalProfile, SynchronizedOnTheSlowestJoint) {
  // Joint 2 moves 2 rad at 1 rad/s peak, 10 rad/s^2: 2/1 + 1/10 = 2.1 s; joint 1 follows.
  const SegmentProfile p =
      trapezoidalProfile(vec({0.0, 0.0}), vec({1.0, 2.0}), {1.0, 1.0}, {10.0, 10.0});
  EXPECT_NEAR(p.duration, 2.1, 1e-12);
  EXPECT_NEAR(p.peak_rate * 2.0, 1.0, 1e-12);
}

TEST(TrapezoidalProfile, StretchedProfileIsSlowerAndStillRestToRest) {
  // 1 rad at v = 1, a = 2 (1.5 s) stretched to 3 s: k = 2, half the rate, a quarter of the
  // acceleration; s(2 t) of the stretched = s(t) of the original.
  const SegmentProfile p = trapezoidalProfile(vec({0.0}), vec({1.0}), {1.0}, {2.0});
  const SegmentProfile q = stretchProfile(p, 3.0);
  EXPECT_NEAR(q.duration, 3.0, 1e-12);
  EXPECT_NEAR(q.accel_time, 1.0, 1e-12);
  EXPECT_NEAR(q.peak_rate, 0.5, 1e-12);
  EXPECT_NEAR(q.acceleration, 0.5, 1e-12);
  for (double t : {0.1, 0.4, 0.75, 1.2, 1.49}) EXPECT_NEAR(q.s(2 * t), p.s(t), 1e-12);
  EXPECT_EQ(q.rate(0.0), 0.0);
  EXPECT_EQ(q.rate(3.0), 0.0);
  EXPECT_THROW(stretchProfile(p, 1.0), Error);
}

TEST(TrapezoidalProfile, ZeroLengthSegmentTakesNoTime) {
  const SegmentProfile p = trapezoidalProfile(vec({0.3}), vec({0.3}), {1.0}, {1.0});
  EXPECT_EQ(p.duration, 0.0);
}

TEST(TimeActionPath, WaypointTimesGraspAndRelease) {
  const robot::ArmModel arm = makeArm(1, 1.0, 2.0);
  planning::ActionPath path;
  path.waypoints = {vec({0.0}), vec({1.0}), vec({1.0}), vec({0.0})};
  path.grasp_index = 1;
  path.release_index = 3;
  ExecutionSettings s = unscaled();
  s.sample_period = 0.02;
  const ActionTiming t = timeActionPath(path, arm, s);
  ASSERT_EQ(t.waypoint_t.size(), 4u);
  EXPECT_NEAR(t.waypoint_t[1], 1.5, 1e-12);
  EXPECT_NEAR(t.waypoint_t[2], 1.5, 1e-12);  // repeated waypoint: no time
  EXPECT_NEAR(t.waypoint_t[3], 3.0, 1e-12);
  EXPECT_NEAR(t.grasp_t, 1.5, 1e-12);
  ASSERT_TRUE(t.release_t);
  EXPECT_NEAR(*t.release_t, 3.0, 1e-12);
  EXPECT_NEAR(t.duration, 3.0, 1e-12);
  EXPECT_EQ(t.t.size(), 1u + 75u + 75u);
  for (std::size_t i = 1; i < t.t.size(); ++i) EXPECT_GT(t.t[i], t.t[i - 1]);
  EXPECT_TRUE(t.carriedAt(t.waypoint_sample[1]));
  EXPECT_FALSE(t.carriedAt(t.waypoint_sample[1] - 1));

  path.release_index = path.waypoints.size();  // a target: never released
  EXPECT_FALSE(timeActionPath(path, arm, s).release_t);
}

TEST(TimeActionPath, ScaledModelLimits) {
  robot::ArmModel arm = makeArm(1, M_PI, 2 * M_PI);  // UR5: 180 deg/s
  planning::ActionPath path;
  path.waypoints = {vec({0.0}), vec({M_PI})};
  ExecutionSettings s;  // 0.5 x: pi/2 rad/s, pi rad/s^2 -> 2 + 0.5 s
  EXPECT_NEAR(timeActionPath(path, arm, s).duration, 2.5, 1e-12);
  s.velocity_limits = {1.0, 2.0};
  EXPECT_THROW(timeActionPath(path, arm, s), Error);
}

TEST(TimeActionPath, LimitsHoldAndPathIsFollowedOnRandomPaths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), lim(0.3, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int dof = 1 + trial % 6;
    robot::ArmModel arm = makeArm(dof, 1.0, 1.0);
    for (auto& j : arm.joints) {
      j.limits.max_velocity = lim(rng);
      j.limits.max_acceleration = lim(rng);
    }
    planning::ActionPath path;
    const int n = 2 + trial % 5;
    for (int k = 0; k < n; ++k) {
      JointVector q(dof);
      for (int d = 0; d < dof; ++d) q[d] = u(rng);
      if (k > 0 && trial % 7 == 0) q = path.waypoints.back();  // repeated waypoints
      path.waypoints.push_back(q);
    }
    ExecutionSettings s;
    s.sample_period = 0.015;
    const ActionTiming t = timeActionPath(path, arm, s);
    std::vector<double> vmax, amax;
    effectiveLimits(arm, s, vmax, amax);
    // Velocity: finite differences between consecutive samples never exceed the limit.
    for (std::size_t i = 1; i < t.t.size(); ++i) {
      const double dt = t.t[i] - t.t[i - 1];
      ASSERT_EQ(t.t[i], static_cast<double>(i) * s.sample_period);  // one uniform grid
      ASSERT_GT(dt, 0.0);
      ASSERT_LE(dt, s.sample_period + 1e-12);
      for (int d = 0; d < dof; ++d)
        ASSERT_LE(std::abs(t.q[i][d] - t.q[i - 1][d]) / dt, vmax[d] * (1 + 1e-9));
    }
    // Per segment: the profile respects both limits (fine second differences), starts and ends
    // at rest, and every sample lies on the straight segment.
    for (int k = 0; k + 1 < n; ++k) {
      const JointVector& a = path.waypoints[k];
      const JointVector& b = path.waypoints[k + 1];
      const SegmentProfile p = trapezoidalProfile(a, b, vmax, amax);
      // The segment lasts the time-optimal duration rounded up to whole sample periods.
      const double seg = t.waypoint_t[k + 1] - t.waypoint_t[k];
      EXPECT_GE(seg, p.duration - 1e-9);
      EXPECT_LT(seg, p.duration + s.sample_period + 1e-9);
      EXPECT_NEAR(seg / s.sample_period, std::round(seg / s.sample_period), 1e-9);
      if (p.duration == 0.0) continue;
      // Its samples follow the stretched profile, which still respects both limits.
      const SegmentProfile ps = stretchProfile(p, seg);
      for (std::size_t i = t.waypoint_sample[k]; i <= t.waypoint_sample[k + 1]; ++i) {
        const JointVector expect = a + ps.s(t.t[i] - t.waypoint_t[k]) * (b - a);
        ASSERT_LT((t.q[i] - expect).cwiseAbs().maxCoeff(), 1e-9);
      }
      for (int m = 1; m < 100; ++m) {
        const double hh = ps.duration / 100, tau = m * hh;
        const double acc = (ps.s(tau + hh) - 2 * ps.s(tau) + ps.s(tau - hh)) / (hh * hh);
        for (int d = 0; d < dof; ++d) {
          ASSERT_LE(std::abs(acc * (b[d] - a[d])), amax[d] * (1 + 1e-6) + 1e-9);
          ASSERT_LE(std::abs(ps.rate(tau) * (b[d] - a[d])), vmax[d] * (1 + 1e-9));
        }
      }
      const double h = p.duration / 1000;
      for (int m = 1; m < 1000; ++m) {
        const double tau = m * h;
        const double acc = (p.s(tau + h) - 2 * p.s(tau) + p.s(tau - h)) / (h * h);
        for (int d = 0; d < dof; ++d) {
          ASSERT_LE(std::abs(acc * (b[d] - a[d])), amax[d] * (1 + 1e-6) + 1e-9);
          ASSERT_LE(std::abs(p.rate(tau) * (b[d] - a[d])), vmax[d] * (1 + 1e-9));
        }
      }
      EXPECT_EQ(p.rate(0.0), 0.0);
      EXPECT_EQ(p.rate(p.duration), 0.0);
      for (std::size_t i = t.waypoint_sample[k]; i <= t.waypoint_sample[k + 1]; ++i) {
        const JointVector d = b - a;
        const Eigen::Index lead = [&] {
          Eigen::Index idx;
          d.cwiseAbs().maxCoeff(&idx);
          return idx;
        }();
        const double sk = (t.q[i][lead] - a[lead]) / d[lead];
        ASSERT_GE(sk, -1e-12);
        ASSERT_LE(sk, 1 + 1e-12);
        ASSERT_LT((t.q[i] - (a + sk * d)).cwiseAbs().maxCoeff(), 1e-9);
      }
      // Time-optimal: some joint reaches its velocity limit, or the profile is a triangle
      // at the acceleration limit of some joint.
      double vr = 0, ar = 0;
      for (int d = 0; d < dof; ++d) {
        vr = std::max(vr, p.peak_rate * std::abs(b[d] - a[d]) / vmax[d]);
        ar = std::max(ar, p.acceleration * std::abs(b[d] - a[d]) / amax[d]);
      }
      EXPECT_NEAR(ar, 1.0, 1e-9);
      if (p.duration > 2 * p.accel_time + 1e-9) {
        EXPECT_NEAR(vr, 1.0, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace duet::execution
