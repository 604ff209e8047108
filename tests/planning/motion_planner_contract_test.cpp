// The contract every MotionPlanner (mcr, rrtconnect, the abstract oracle) must keep, checked on
// the same questions for each: what a blocking set may hold, what a path looks like, how an
// unreachable answer explains itself, and that answers repeat for the same seed.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "duet/collision/collision_world.hpp"
#include "duet/io/problem_io.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/task/abstract_oracle.hpp"

namespace duet::planning {
namespace {

/// A planner under test with what it plans on; `targets` decides the action kind.
struct Subject {
  std::unique_ptr<scene::Scene> scene;
  std::unique_ptr<robot::RobotModel> robot;
  std::unique_ptr<collision::CollisionWorld> world;
  std::unique_ptr<MotionPlanner> planner;
  ObjectSet targets;
  bool geometric = false;
};

using Factory = std::function<Subject()>;
/// One implementation under test: its name and how to build it.
struct Case {
  std::string name;
  Factory make;
};
// gtest prints a parameter with this; the factory has nothing worth printing.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

Subject geometric(PlannerKind kind) {
  Subject s;
  s.scene = std::make_unique<scene::Scene>(
      io::loadScene(std::string(DUET_DATA_DIR) + "/scenes/test/design_example.yaml"));
  s.robot = std::make_unique<robot::RobotModel>(io::loadRobot(s.scene->robot));
  s.world = std::make_unique<collision::CollisionWorld>(*s.robot, *s.scene);
  PlannerSettings settings;
  settings.kind = kind;
  settings.seed = 7;
  s.planner = makeMotionPlanner(settings, *s.world);
  for (ObjectId t : s.scene->targets) s.targets.set(t);
  s.geometric = true;
  return s;
}

Subject abstract() {
  Subject s;
  auto problem = io::loadProblem(std::string(DUET_DATA_DIR) + "/problems/experiment1.yaml");
  for (ObjectId t : problem.targets) s.targets.set(t);
  s.planner = std::make_unique<task::AbstractOracle>(std::move(problem));
  return s;
}

class MotionPlannerContract : public ::testing::TestWithParam<Case> {};

TEST_P(MotionPlannerContract, AnswersKeepTheContract) {
  Subject s = GetParam().make();
  const int n = s.planner->numObjects();
  ASSERT_GT(n, 0);
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    for (ObjectId object = 0; object < n; ++object) {
      for (bool with_gone : {false, true}) {
        MotionQuery q;
        q.arm = arm;
        q.object = object;
        q.kind = s.targets.test(object) ? ActionKind::Grasp : ActionKind::Remove;
        if (with_gone) q.gone.set((object + 1) % n);
        q.gone.reset(object);
        const MotionResult r = s.planner->query(q);
        const std::string where = s.planner->objectName(object) + " by " + armName(arm);
        EXPECT_FALSE(r.blocking_set.test(object)) << where << ": its own blocking set";
        EXPECT_TRUE((r.blocking_set & q.gone).none()) << where << ": a gone object blocks";
        EXPECT_EQ(r.blocking_set >> n, ObjectSet{}) << where << ": an id beyond the objects";
        if (r.status == MotionStatus::Unreachable) {
          EXPECT_FALSE(r.reason.empty()) << where << ": unreachable without a reason";
          EXPECT_TRUE(r.blocking_set.none()) << where;
          continue;
        }
        if (!s.geometric) continue;
        ASSERT_TRUE(r.path) << where << ": a geometric answer without a path";
        const ActionPath& p = *r.path;
        EXPECT_EQ(p.arm, arm);
        EXPECT_EQ(p.object, object);
        EXPECT_EQ(p.kind, q.kind);
        ASSERT_GE(p.waypoints.size(), 3u) << where;
        const JointVector& home = s.robot->arms[arm].home;
        EXPECT_LT((p.waypoints.front() - home).cwiseAbs().maxCoeff(), 1e-9) << where;
        EXPECT_LT(p.grasp_index, p.waypoints.size()) << where;
        if (q.kind == ActionKind::Remove) {
          EXPECT_GT(p.release_index, p.grasp_index) << where;
          EXPECT_LT(p.release_index, p.waypoints.size()) << where;
          EXPECT_LT((p.waypoints.back() - home).cwiseAbs().maxCoeff(), 1e-9) << where;
        } else {
          EXPECT_EQ(p.release_index, p.waypoints.size()) << where << ": a target is never released";
        }
        for (const auto& w : p.waypoints) EXPECT_EQ(w.size(), s.robot->arms[arm].dof()) << where;
      }
    }
  }
}

TEST_P(MotionPlannerContract, SameSeedSameAnswers) {
  Subject a = GetParam().make(), b = GetParam().make();
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    for (ObjectId object = 0; object < a.planner->numObjects(); ++object) {
      MotionQuery q;
      q.arm = arm;
      q.object = object;
      q.kind = a.targets.test(object) ? ActionKind::Grasp : ActionKind::Remove;
      const MotionResult ra = a.planner->query(q), rb = b.planner->query(q);
      EXPECT_EQ(ra.status, rb.status);
      EXPECT_EQ(ra.blocking_set, rb.blocking_set);
      ASSERT_EQ(static_cast<bool>(ra.path), static_cast<bool>(rb.path));
      if (!ra.path) continue;
      ASSERT_EQ(ra.path->waypoints.size(), rb.path->waypoints.size());
      for (std::size_t i = 0; i < ra.path->waypoints.size(); ++i)
        EXPECT_EQ(ra.path->waypoints[i], rb.path->waypoints[i]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryImplementation, MotionPlannerContract,
                         ::testing::Values(Case{"mcr", [] { return geometric(PlannerKind::Mcr); }},
                                           Case{"rrtconnect",
                                                [] { return geometric(PlannerKind::RrtConnect); }},
                                           Case{"abstract", abstract}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace duet::planning
