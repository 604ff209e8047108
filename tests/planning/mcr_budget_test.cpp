// mcr's budget (MotionPlanner::expand): growing the roadmap only adds vertices, edges and grasp
// connections, so no query's smallest blocking set grows; the budget caps the roadmap.
#include <gtest/gtest.h>

#include "duet/collision/collision_world.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/mcr_planner.hpp"
#include "duet/planning/planning_world.hpp"

namespace duet::planning {
namespace {

struct Fixture {
  robot::RobotModel robot = io::loadRobot("dual_ur5");
  scene::Scene scene;
  std::unique_ptr<collision::CollisionWorld> world;
  explicit Fixture(const std::string& file) {
    scene = io::loadScene(std::string(DUET_DATA_DIR) + "/scenes/" + file);
    world = std::make_unique<collision::CollisionWorld>(robot, scene);
  }
};

TEST(McrBudget, ExpandingNeverGrowsASmallestBlockingSet) {
  Fixture f("experiment1.yaml");
  PlannerSettings settings;
  settings.roadmap_budget = 1200;
  McrPlanner planner(settings, makePlanningWorld(*f.world));
  const int n = planner.numObjects();
  std::vector<std::vector<MotionResult>> rounds;
  for (int round = 0;; ++round) {
    std::vector<MotionResult> answers;
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      for (ObjectId o = 0; o < n; ++o) {
        MotionQuery q{arm, o, o < 2 ? ActionKind::Grasp : ActionKind::Remove, {}, {}};
        answers.push_back(planner.query(q));
      }
    rounds.push_back(std::move(answers));
    if (!planner.expand()) break;
  }
  // 302 -> 604 -> 1200: two expansions, then the budget is spent.
  ASSERT_EQ(rounds.size(), 3u);
  EXPECT_EQ(planner.roadmapStats(0).vertices, 1200u);
  EXPECT_EQ(planner.roadmapStats(0).growth_rounds, 2);
  EXPECT_NE(planner.budgetNote().find("budget 1200"), std::string::npos) << planner.budgetNote();
  int shrunk = 0;
  for (std::size_t r = 1; r < rounds.size(); ++r)
    for (std::size_t i = 0; i < rounds[r].size(); ++i) {
      const MotionResult& before = rounds[r - 1][i];
      const MotionResult& after = rounds[r][i];
      if (before.status != MotionStatus::Found) continue;
      ASSERT_EQ(after.status, MotionStatus::Found) << "query " << i << " round " << r;
      EXPECT_LE(after.blocking_set.count(), before.blocking_set.count())
          << "query " << i << " round " << r;
      shrunk += after.blocking_set.count() < before.blocking_set.count();
    }
  std::cout << shrunk << " blocking sets shrank over two expansions\n";
}

TEST(McrBudget, ABudgetBelowTheRoadmapMeansNoGrowth) {
  Fixture f("experiment1.yaml");
  PlannerSettings settings;
  settings.roadmap_budget = 10;
  McrPlanner planner(settings, makePlanningWorld(*f.world));
  planner.prepare(0);
  EXPECT_FALSE(planner.expand());
  EXPECT_EQ(planner.roadmapStats(0).vertices, 302u);  // roadmap_size + home and drop
}

}  // namespace
}  // namespace duet::planning
