// A plan that collides when its two actions run concurrently is delayed by the coordination
// diagram, written as plan JSON, read back by the validator's own reader and replays valid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "duet/execution/timing.hpp"
#include "duet/io/plan_json.hpp"
#include "duet/validate/validator.hpp"
#include "validate/toy_cell.hpp"

namespace duet {
namespace {

using testing::toyRobot;
using testing::toyScene;

JointVector q2(double a, double b) {
  JointVector q(2);
  q << a, b;
  return q;
}

double pointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double u = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + u * d - p).norm();
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Distance between two planar segments: 0 when they cross, else the closest endpoint distance.
double segmentDistance(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                       const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const double d1 = cross(p1 - p0, q0 - p0), d2 = cross(p1 - p0, q1 - p0);
  const double d3 = cross(q1 - q0, p0 - q0), d4 = cross(q1 - q0, p1 - q0);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 0.0;
  return std::min({pointSegment(p0, q0, q1), pointSegment(p1, q0, q1), pointSegment(q0, p0, p1),
                   pointSegment(q1, p0, p1)});
}

/// A stand-in for CollisionWorld::armsCollide on the toy cell, in the plane, with a generous
/// radius: each arm is base -> elbow -> tip (0.79 m when carrying, covering the object).
bool toyArmsCollide(const JointVector& qa, const collision::Attachment* att_a,
                    const JointVector& qb, const collision::Attachment* att_b) {
  auto chain = [](double y, const JointVector& q, bool carrying) {
    const Eigen::Vector2d base(0, y);
    const Eigen::Vector2d elbow = base + 0.4 * Eigen::Vector2d(std::cos(q[0]), std::sin(q[0]));
    const double reach = carrying ? 0.39 : 0.33;
    const Eigen::Vector2d tip =
        elbow + reach * Eigen::Vector2d(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
    return std::array<Eigen::Vector2d, 3>{base, elbow, tip};
  };
  const auto a = chain(0.5, qa, att_a != nullptr), b = chain(-0.5, qb, att_b != nullptr);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if (segmentDistance(a[i], a[i + 1], b[j], b[j + 1]) < 0.15) return true;
  return false;
}

TEST(EndToEndToy, ConcurrentCollisionIsDelayedAndValidates) {
  const robot::RobotModel robot = toyRobot();
  const scene::Scene scene = toyScene();
  // R1 grasps T (at its q = 0) by way of -0.8 rad, reaching into the middle; R2 removes O (at
  // its q = 0) by way of +0.8 rad: started together, the tips meet near (0.49, 0).
  auto p1 = std::make_shared<planning::ActionPath>();
  p1->arm = 0;
  p1->object = 0;
  p1->kind = planning::ActionKind::Grasp;
  p1->waypoints = {robot.arms[0].home, q2(-0.8, 0), q2(0, 0)};
  p1->grasp_index = 2;
  p1->release_index = 3;
  auto p2 = std::make_shared<planning::ActionPath>();
  p2->arm = 1;
  p2->object = 1;
  p2->kind = planning::ActionKind::Remove;
  p2->waypoints = {robot.arms[1].home, q2(0.8, 0), q2(0, 0), robot.arms[1].home};
  p2->grasp_index = 2;
  p2->release_index = 3;
  task::Plan plan;
  plan.status = task::PlanStatus::Solved;
  task::Step step;
  step.actions[0] = task::Action{0, 0, planning::ActionKind::Grasp, {}, p1};
  step.actions[1] = task::Action{1, 1, planning::ActionKind::Remove, {}, p2};
  plan.steps.push_back(step);

  execution::ExecutionSettings settings;
  settings.velocity_scale = 1.0;  // at the toy's limits: the validator checks them
  settings.acceleration_scale = 1.0;
  const execution::TimedPlan timed = execution::timePlan(robot, plan, toyArmsCollide, settings);
  ASSERT_EQ(timed.steps.size(), 1u);
  EXPECT_EQ(timed.steps[0].coordination, execution::Coordination::Delayed) << timed.steps[0].note;

  const std::string text = io::planToJson(plan, &timed, {"T", "O"}, &robot).dump(2);
  const validate::ReplayPlan replay = validate::parsePlanJson(text, "toy.json");
  const validate::ValidationResult ok = validate::validatePlan(robot, scene, replay);
  EXPECT_TRUE(ok.valid) << ok.first_violation;
  EXPECT_NEAR(ok.duration, timed.makespan, 1e-6);

  // The same step run concurrently (no coordination) is caught by the validator.
  execution::ExecutionSettings naive = settings;
  const execution::ArmsCollide never = [](const JointVector&, const collision::Attachment*,
                                          const JointVector&,
                                          const collision::Attachment*) { return false; };
  const execution::TimedPlan concurrent = execution::timePlan(robot, plan, never, naive);
  EXPECT_EQ(concurrent.steps[0].coordination, execution::Coordination::Concurrent);
  const validate::ValidationResult bad = validate::validatePlan(
      robot, scene,
      validate::parsePlanJson(io::planToJson(plan, &concurrent, {"T", "O"}, &robot).dump()));
  EXPECT_FALSE(bad.valid);
  EXPECT_NE(bad.first_violation.find("hits R2 body"), std::string::npos) << bad.first_violation;
  EXPECT_LT(concurrent.makespan, timed.makespan);
}

}  // namespace
}  // namespace duet
