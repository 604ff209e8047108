// On the shipped dual_ur5 cell with the real CollisionWorld and planner: plans are timed and
// coordinated, written as plan JSON, and the independent validator accepts them.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/timing.hpp"
#include "duet/io/plan_json.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/task/task_planner.hpp"
#include "duet/validate/validator.hpp"

namespace duet {
namespace {

scene::Object cylinder(const std::string& id, double x, double y) {
  scene::Object o;
  o.id = id;
  o.shape = Shape::cylinder(0.03, 0.15);
  o.pose = Pose::Identity();
  o.pose.translation() << x, y, 0.075;
  return o;
}

struct Outcome {
  task::Plan plan;
  execution::TimedPlan timed;
  validate::ValidationResult validation;
};

Outcome planAndValidate(const robot::RobotModel& robot, const scene::Scene& scene) {
  collision::CollisionWorld world(robot, scene);
  planning::PlannerSettings ps;
  ps.seed = 1;
  auto planner = planning::makeMotionPlanner(ps, world);
  Outcome out;
  out.plan = task::planTasks(*planner, task::TaskProblem{scene.targets, scene.assign});
  if (out.plan.status != task::PlanStatus::Solved) return out;
  out.timed = execution::timePlan(world, out.plan);
  std::vector<std::string> names;
  for (const auto& o : scene.objects) names.push_back(o.id);
  const std::string text = io::planToJson(out.plan, &out.timed, names, &robot).dump();
  out.validation = validate::validatePlan(robot, scene, validate::parsePlanJson(text, "plan"));
  return out;
}

TEST(DualUr5, DesignExampleIsTimedAndValidates) {
  const scene::Scene scene =
      io::loadScene(std::string(DUET_DATA_DIR) + "/scenes/test/design_example.yaml");
  const robot::RobotModel robot = io::loadRobot(scene.robot);
  const Outcome r = planAndValidate(robot, scene);
  ASSERT_EQ(r.plan.status, task::PlanStatus::Solved) << r.plan.reason;
  for (std::size_t s = 0; s < r.timed.steps.size(); ++s)
    std::cout << "step " << s + 1 << ": "
              << execution::coordinationName(r.timed.steps[s].coordination) << " "
              << r.timed.steps[s].duration << " s " << r.timed.steps[s].note << "\n";
  std::cout << "makespan " << r.timed.makespan << " s; " << r.validation.summary() << "\n";
  EXPECT_TRUE(r.validation.valid) << r.validation.first_violation;
}

/// Crossed targets side by side in the middle: R1 takes the right one, R2 the left one.
scene::Scene crossedMiddle() {
  scene::Scene scene;
  scene.name = "middle";
  scene.robot = "dual_ur5";
  scene.objects = {cylinder("A", 0.50, 0.05), cylinder("B", 0.50, -0.05)};
  scene.targets = {0, 1};
  scene.assign = {{0, 1}, {1, 0}};
  return scene;
}

TEST(DualUr5, CrossedHoldsCannotBeCoordinatedAndTheValidatorAgrees) {
  // Held at their lift poses, the crossed arms touch: no order avoids it. timePlan runs them
  // one after the other and says they collide; the validator finds the same contact.
  const scene::Scene scene = crossedMiddle();
  const robot::RobotModel robot = io::loadRobot("dual_ur5");
  const Outcome r = planAndValidate(robot, scene);
  ASSERT_EQ(r.plan.status, task::PlanStatus::Solved) << r.plan.reason;
  ASSERT_EQ(r.timed.steps.size(), 1u);
  const execution::TimedStep& st = r.timed.steps[0];
  EXPECT_EQ(st.coordination, execution::Coordination::Sequential);
  EXPECT_NE(st.note.find("even so the arms collide"), std::string::npos) << st.note;
  EXPECT_FALSE(r.validation.valid);
  EXPECT_NE(r.validation.first_violation.find("hits R2 body"), std::string::npos)
      << r.validation.first_violation;
}

TEST(DualUr5, CollidingStepIsDelayedAndValidates) {
  // The crossed grasps turned into removals: each arm picks its object, lifts it, lets it go
  // there (it disappears) and goes back home the way it came. Run together the arms meet in
  // the middle; coordinated, one waits.
  scene::Scene scene = crossedMiddle();
  const robot::RobotModel robot = io::loadRobot("dual_ur5");
  collision::CollisionWorld world(robot, scene);
  planning::PlannerSettings ps;
  ps.seed = 1;
  auto planner = planning::makeMotionPlanner(ps, world);
  task::Plan plan = task::planTasks(*planner, task::TaskProblem{scene.targets, scene.assign});
  ASSERT_EQ(plan.status, task::PlanStatus::Solved) << plan.reason;
  ASSERT_EQ(plan.steps.size(), 1u);
  for (auto& action : plan.steps[0].actions) {
    ASSERT_TRUE(action && action->path);
    auto path = std::make_shared<planning::ActionPath>(*action->path);
    const std::size_t lift = path->waypoints.size() - 1;
    for (std::size_t k = lift; k-- > 0;) path->waypoints.push_back(path->waypoints[k]);
    path->release_index = lift;
    path->kind = planning::ActionKind::Remove;
    action->kind = planning::ActionKind::Remove;
    action->path = path;
  }
  scene.targets.clear();
  scene.assign.clear();

  const execution::TimedPlan timed = execution::timePlan(world, plan);
  const execution::TimedStep& st = timed.steps[0];
  EXPECT_EQ(st.coordination, execution::Coordination::Delayed) << st.note;
  const double alone = std::max(timed.steps[0].trajectories[0]->points.back().t,
                                timed.steps[0].trajectories[1]->points.back().t);
  std::cout << "delayed step: " << st.duration << " s (" << st.note << "), longest arm ends at "
            << alone << " s\n";
  const std::vector<std::string> names{"A", "B"};
  const auto replay = [&](const execution::TimedPlan& tp) {
    return validate::validatePlan(
        robot, scene,
        validate::parsePlanJson(io::planToJson(plan, &tp, names, &robot).dump(), "plan"));
  };
  const validate::ValidationResult ok = replay(timed);
  EXPECT_TRUE(ok.valid) << ok.first_violation;
  std::cout << ok.summary() << "\n";

  // Uncoordinated (a predicate that never sees a collision), the validator catches the arms.
  const execution::ArmsCollide never = [](const JointVector&, const collision::Attachment*,
                                          const JointVector&,
                                          const collision::Attachment*) { return false; };
  const execution::TimedPlan naive = execution::timePlan(robot, plan, never);
  EXPECT_EQ(naive.steps[0].coordination, execution::Coordination::Concurrent);
  const validate::ValidationResult bad = replay(naive);
  EXPECT_FALSE(bad.valid);
  EXPECT_NE(bad.first_violation.find("hits R2"), std::string::npos) << bad.first_violation;
  EXPECT_LT(naive.makespan, timed.makespan);
}

}  // namespace
}  // namespace duet
