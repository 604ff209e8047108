#include "duet/execution/timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "duet/core/error.hpp"

namespace duet::execution {
namespace {

/// Two one-joint arms: enough to test timing and coordination with a stand-in predicate.
robot::RobotModel oneJointArms() {
  robot::RobotModel robot;
  robot.name = "toy";
  for (int a = 0; a < kNumArms; ++a) {
    robot::ArmModel& arm = robot.arms[a];
    arm.name = armName(a);
    robot::ArmJoint j;
    j.name = arm.name + "_joint";
    j.limits.max_velocity = 1.0;
    j.limits.max_acceleration = 2.0;
    arm.joints.push_back(j);
    arm.home = JointVector::Zero(1);
  }
  return robot;
}

ExecutionSettings unscaled() {
  ExecutionSettings s;
  s.velocity_scale = 1.0;
  s.acceleration_scale = 1.0;
  s.sample_period = 0.01;
  return s;
}

JointVector q1(double x) { return JointVector::Constant(1, x); }

task::Action action(ArmId arm, ObjectId object, planning::ActionKind kind,
                    std::vector<double> waypoints, std::size_t grasp, std::size_t release) {
  auto path = std::make_shared<planning::ActionPath>();
  path->arm = arm;
  path->object = object;
  path->kind = kind;
  for (double w : waypoints) path->waypoints.push_back(q1(w));
  path->grasp_index = grasp;
  path->release_index = release;
  task::Action a;
  a.arm = arm;
  a.object = object;
  a.kind = kind;
  a.path = path;
  return a;
}

task::Action removal(ArmId arm, ObjectId object) {
  return action(arm, object, planning::ActionKind::Remove, {0.0, 1.0, 0.0}, 1, 2);
}

/// The position of `traj` at plan time t (linear between points; holds before and after).
double at(const TimedTrajectory& traj, double t) {
  const auto& p = traj.points;
  if (t <= p.front().t) return p.front().q[0];
  for (std::size_t k = 1; k < p.size(); ++k)
    if (t <= p[k].t) {
      const double u = (t - p[k - 1].t) / (p[k].t - p[k - 1].t);
      return p[k - 1].q[0] + u * (p[k].q[0] - p[k - 1].q[0]);
    }
  return p.back().q[0];
}

void expectWithinVelocity(const TimedTrajectory& traj, double vmax) {
  for (std::size_t k = 1; k < traj.points.size(); ++k) {
    const double dt = traj.points[k].t - traj.points[k - 1].t;
    ASSERT_GT(dt, 0.0);
    EXPECT_LE(std::abs(traj.points[k].q[0] - traj.points[k - 1].q[0]) / dt, vmax * (1 + 1e-9));
  }
}

/// Velocity and acceleration by finite differences between consecutive output points, against
/// what the known profile allows. A rest-to-rest trapezoid with |q''| <= amax sampled at any
/// times has secant velocities v_k with |v_k| <= vmax and |v_{k+1} - v_k| <= amax (dt_k +
/// dt_{k+1}) / 2 (mean-value theorem); a pause (two equal points) must be entered and left at
/// rest: the secant velocity of the interval before (after) it is at most amax dt / 2, the
/// most a profile that stops (starts) at the pause's ends can have. An instant stop
/// mid-segment at cruise speed fails that. Every pause is at a waypoint of `waypoints`.
void expectWithinLimits(const TimedTrajectory& traj, double vmax, double amax,
                        const std::vector<double>& waypoints, int* pauses = nullptr) {
  const auto& p = traj.points;
  const double tol = 1e-6 * amax;
  std::vector<double> v, dt;
  for (std::size_t k = 1; k < p.size(); ++k) {
    dt.push_back(p[k].t - p[k - 1].t);
    ASSERT_GT(dt.back(), 0.0);
    v.push_back((p[k].q[0] - p[k - 1].q[0]) / dt.back());
    ASSERT_LE(std::abs(v.back()), vmax * (1 + 1e-9)) << "t=" << p[k].t;
  }
  ASSERT_TRUE(v.empty() || std::abs(v.front()) <= amax * dt.front() / 2 + tol) << "start";
  ASSERT_TRUE(v.empty() || std::abs(v.back()) <= amax * dt.back() / 2 + tol) << "end";
  for (std::size_t k = 0; k + 1 < v.size(); ++k)
    ASSERT_LE(std::abs(v[k + 1] - v[k]), amax * (dt[k] + dt[k + 1]) / 2 + tol)
        << "t=" << p[k + 1].t;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (p[k + 1].q[0] != p[k].q[0]) continue;
    if (pauses) ++*pauses;
    bool at_waypoint = false;
    for (double w : waypoints) at_waypoint = at_waypoint || std::abs(w - p[k].q[0]) < 1e-12;
    EXPECT_TRUE(at_waypoint) << "pause at q=" << p[k].q[0] << ", t=" << p[k].t;
    if (k > 0) {
      EXPECT_LE(std::abs(v[k - 1]), amax * dt[k - 1] / 2 + tol) << "t=" << p[k].t;
    }
    if (k + 1 < v.size()) {
      EXPECT_LE(std::abs(v[k + 1]), amax * dt[k + 1] / 2 + tol) << "t=" << p[k + 1].t;
    }
  }
}

// Both arms inside [0.4, 0.6] at once collide (a shared region of the workspace).
const ArmsCollide kSharedRegion = [](const JointVector& a, const collision::Attachment*,
                                     const JointVector& b, const collision::Attachment*) {
  return a[0] > 0.4 && a[0] < 0.6 && b[0] > 0.4 && b[0] < 0.6;
};

TEST(TimePlan, SingleAndConcurrentSteps) {
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  plan.status = task::PlanStatus::Solved;
  task::Step s1;
  s1.actions[0] = removal(0, 0);
  plan.steps.push_back(s1);
  task::Step s2;
  s2.actions[0] = removal(0, 1);
  s2.actions[1] = action(1, 2, planning::ActionKind::Grasp, {0.0, -0.5}, 1, 2);
  plan.steps.push_back(s2);
  const ArmsCollide never = [](const JointVector&, const collision::Attachment*, const JointVector&,
                               const collision::Attachment*) { return false; };
  const TimedPlan tp = timePlan(robot, plan, never, unscaled());
  ASSERT_EQ(tp.steps.size(), 2u);
  EXPECT_EQ(tp.steps[0].coordination, Coordination::Single);
  EXPECT_NEAR(tp.steps[0].duration, 3.0, 1e-12);  // 1.5 s out, 1.5 s back
  EXPECT_FALSE(tp.steps[0].trajectories[1]);
  const TimedTrajectory& r1 = *tp.steps[0].trajectories[0];
  EXPECT_EQ(r1.joint_names, std::vector<std::string>{"R1_joint"});
  EXPECT_NEAR(r1.grasp_t, 1.5, 1e-12);
  EXPECT_NEAR(*r1.release_t, 3.0, 1e-12);
  EXPECT_EQ(tp.steps[1].coordination, Coordination::Concurrent);
  EXPECT_NEAR(tp.steps[1].start_t, 3.0, 1e-12);
  EXPECT_NEAR(tp.steps[1].duration, 3.0, 1e-12);
  const TimedTrajectory& r2 = *tp.steps[1].trajectories[1];
  EXPECT_NEAR(r2.points.front().t, 3.0, 1e-12);
  // 0.5 rad at v = 1, a = 2: triangle, 2 * sqrt(0.5 / 2) = 1 s.
  EXPECT_NEAR(r2.points.back().t, 4.0, 1e-12);
  EXPECT_NEAR(r2.grasp_t, 4.0, 1e-12);
  EXPECT_FALSE(r2.release_t);
  EXPECT_NEAR(tp.makespan, 6.0, 1e-12);
}

TEST(TimePlan, CollidingStepIsDelayedAndReplaysCollisionFree) {
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  s.actions[0] = removal(0, 0);
  s.actions[1] = removal(1, 1);
  plan.steps.push_back(s);
  const TimedPlan tp = timePlan(robot, plan, kSharedRegion, unscaled());
  ASSERT_EQ(tp.steps.size(), 1u);
  const TimedStep& st = tp.steps[0];
  EXPECT_EQ(st.coordination, Coordination::Delayed);
  EXPECT_FALSE(st.note.empty());
  // Longer than running them together (3 s), shorter than one after the other (6 s).
  EXPECT_GT(st.duration, 3.0);
  EXPECT_LT(st.duration, 6.0);
  EXPECT_NEAR(tp.makespan, st.duration, 1e-12);
  const TimedTrajectory& a = *st.trajectories[0];
  const TimedTrajectory& b = *st.trajectories[1];
  expectWithinVelocity(a, 1.0);
  expectWithinVelocity(b, 1.0);
  int pauses = 0;
  expectWithinLimits(a, 1.0, 2.0, {0.0, 1.0}, &pauses);
  expectWithinLimits(b, 1.0, 2.0, {0.0, 1.0}, &pauses);
  EXPECT_GT(pauses, 0);  // someone waited (at a waypoint)
  // Independent replay at 1 ms: never both in the region.
  for (double t = 0; t <= st.duration; t += 0.001)
    ASSERT_FALSE(kSharedRegion(q1(at(a, t)), nullptr, q1(at(b, t)), nullptr)) << "t=" << t;
  // The grasp still happens at the far waypoint of each path.
  EXPECT_NEAR(at(a, a.grasp_t), 1.0, 1e-12);
  EXPECT_NEAR(at(b, b.grasp_t), 1.0, 1e-12);
  EXPECT_NEAR(at(a, *a.release_t), 0.0, 1e-12);
}

TEST(TimePlan, ForcedWaitIsAtAWaypointAndLimitsHold) {
  // Both go out together (they meet in the shared region), R1 stops at 0.35 on its way
  // back (a waypoint just past the region). Unrestricted, an arm could stop anywhere, e.g.
  // mid-segment at cruise speed just before the region; now each arm waits only at a
  // waypoint: R1 at home, 1.0 or 0.35, R2 at home or 1.0.
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  s.actions[0] = action(0, 0, planning::ActionKind::Remove, {0.0, 1.0, 0.35, 0.0}, 1, 3);
  s.actions[1] = action(1, 1, planning::ActionKind::Remove, {0.0, 1.0, 0.0}, 1, 2);
  plan.steps.push_back(s);
  const TimedPlan tp = timePlan(robot, plan, kSharedRegion, unscaled());
  const TimedStep& st = tp.steps[0];
  ASSERT_EQ(st.coordination, Coordination::Delayed) << st.note;
  const TimedTrajectory& a = *st.trajectories[0];
  const TimedTrajectory& b = *st.trajectories[1];
  int pauses = 0;
  expectWithinLimits(a, 1.0, 2.0, {0.0, 0.35, 1.0}, &pauses);
  expectWithinLimits(b, 1.0, 2.0, {0.0, 1.0}, &pauses);
  EXPECT_GT(pauses, 0);
  for (double t = 0; t <= st.duration; t += 0.001)
    ASSERT_FALSE(kSharedRegion(q1(at(a, t)), nullptr, q1(at(b, t)), nullptr)) << "t=" << t;
  // Exactly on the own profiles: every moving interval of R1 lasts one sample period.
  for (std::size_t k = 1; k < a.points.size(); ++k)
    if (a.points[k].q[0] != a.points[k - 1].q[0]) {
      EXPECT_NEAR(a.points[k].t - a.points[k - 1].t, 0.01, 1e-9);
    }
  std::cout << "forced wait: " << st.duration << " s (" << st.note << ")\n";
}

TEST(TimePlan, CarriedObjectCountsOnlyWhileHeld) {
  // Collide only when R1 carries its object and both are past 0.5: R2 must wait until R1 has
  // released (R1's object exists between grasp_t and release_t).
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  s.actions[0] = action(0, 0, planning::ActionKind::Remove, {0.0, 0.2, 1.0, 0.0}, 1, 2);
  s.actions[1] = removal(1, 1);
  plan.steps.push_back(s);
  const ArmsCollide carried = [](const JointVector& a, const collision::Attachment* att,
                                 const JointVector& b, const collision::Attachment*) {
    return att != nullptr && att->object == 0 && a[0] > 0.5 && b[0] > 0.5;
  };
  const TimedPlan tp = timePlan(robot, plan, carried, unscaled());
  const TimedStep& st = tp.steps[0];
  ASSERT_EQ(st.coordination, Coordination::Delayed);
  const TimedTrajectory& a = *st.trajectories[0];
  const TimedTrajectory& b = *st.trajectories[1];
  expectWithinLimits(a, 1.0, 2.0, {0.0, 0.2, 1.0});
  expectWithinLimits(b, 1.0, 2.0, {0.0, 1.0});
  for (double t = 0; t <= st.duration; t += 0.001) {
    const bool held = t >= a.grasp_t && t <= *a.release_t;
    ASSERT_FALSE(held && at(a, t) > 0.5 && at(b, t) > 0.5) << "t=" << t;
  }
}

TEST(TimePlan, NoCoordinationRunsSequentiallyAndSaysItCollides) {
  // Both arms grasp a target and stay in the shared region: no order avoids the collision.
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  s.actions[0] = action(0, 0, planning::ActionKind::Grasp, {0.0, 0.5}, 1, 2);
  s.actions[1] = action(1, 1, planning::ActionKind::Grasp, {0.0, 0.5}, 1, 2);
  plan.steps.push_back(s);
  const TimedPlan tp = timePlan(robot, plan, kSharedRegion, unscaled());
  const TimedStep& st = tp.steps[0];
  EXPECT_EQ(st.coordination, Coordination::Sequential);
  EXPECT_NE(st.note.find("no collision-free coordination"), std::string::npos) << st.note;
  EXPECT_NE(st.note.find("collide"), std::string::npos) << st.note;
  // One after the other: R1's 0.5 rad (1 s), then R2's.
  EXPECT_NEAR(st.duration, 2.0, 1e-9);
  EXPECT_NEAR(st.trajectories[1]->points.back().t, 2.0, 1e-9);
  EXPECT_NEAR(st.trajectories[0]->points.back().t, 1.0, 1e-9);
}

TEST(TimePlan, IdleArmHoldingItsTargetIsAnObstacle) {
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s1;
  s1.actions[0] = action(0, 0, planning::ActionKind::Grasp, {0.0, 0.5}, 1, 2);
  plan.steps.push_back(s1);
  task::Step s2;
  s2.actions[1] = removal(1, 1);
  plan.steps.push_back(s2);
  int held_checks = 0;
  const ArmsCollide region = [&](const JointVector& a, const collision::Attachment* att1,
                                 const JointVector& b, const collision::Attachment* att2) {
    if (att1 && att1->object == 0 && !att2) ++held_checks;
    return kSharedRegion(a, att1, b, att2);
  };
  const TimedPlan tp = timePlan(robot, plan, region, unscaled());
  EXPECT_EQ(tp.steps[1].coordination, Coordination::Single);
  EXPECT_GT(held_checks, 0);  // R1 held its target while R2 moved
  EXPECT_NE(tp.steps[1].note.find("R2 collides with idle R1"), std::string::npos)
      << tp.steps[1].note;
}

TEST(TimePlan, AbstractPlanCannotBeTimed) {
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  task::Action a;
  a.object = 3;
  s.actions[0] = a;
  plan.steps.push_back(s);
  EXPECT_THROW(timePlan(robot, plan, kSharedRegion), Error);
}

TEST(TimePlan, Deterministic) {
  const robot::RobotModel robot = oneJointArms();
  task::Plan plan;
  task::Step s;
  s.actions[0] = removal(0, 0);
  s.actions[1] = removal(1, 1);
  plan.steps.push_back(s);
  const TimedPlan a = timePlan(robot, plan, kSharedRegion, unscaled());
  const TimedPlan b = timePlan(robot, plan, kSharedRegion, unscaled());
  ASSERT_EQ(a.steps[0].trajectories[1]->points.size(), b.steps[0].trajectories[1]->points.size());
  for (std::size_t k = 0; k < a.steps[0].trajectories[1]->points.size(); ++k)
    EXPECT_EQ(a.steps[0].trajectories[1]->points[k].t, b.steps[0].trajectories[1]->points[k].t);
}

}  // namespace
}  // namespace duet::execution
