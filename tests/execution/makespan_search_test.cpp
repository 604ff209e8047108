// MakespanSearch against a brute force over every task plan of its space (every assignment and
// order, each timed by the same schedulePlan) on random generated scenes of 3 to 6 removable
// objects, with the real world and planner (dual_ur5, mcr).
#include "duet/execution/makespan_search.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "duet/execution/schedule.hpp"
#include "duet/execution/timing.hpp"
#include "duet/io/plan_json.hpp"
#include "duet/io/scene_generator.hpp"
#include "duet/io/world.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/task/task_planner.hpp"
#include "duet/validate/validator.hpp"

namespace duet {
namespace {

/// Every sequence of MakespanSearch's space from `gone` on, each complete one timed: the
/// smallest makespan below `best` (or `best`).
void bruteForce(execution::MakespanSearch& search, const ObjectSet& gone, unsigned finished,
                std::vector<const execution::CandidateAction*>& sequence, double& best,
                std::size_t& plans) {
  ObjectSet targets;
  for (ObjectId t : search.targets()) targets.set(static_cast<std::size_t>(t));
  if (isSubset(targets, gone)) {
    ++plans;
    if (auto timed = search.time(search.plan(sequence), best)) best = timed->makespan;
    return;
  }
  for (ArmId r = 0; r < kNumArms; ++r) {
    if (finished & (1u << r)) continue;
    for (ObjectId x : search.objects()) {
      const execution::CandidateAction* c = search.action(r, x, gone);
      if (!c) continue;
      ObjectSet next = gone;
      next.set(static_cast<std::size_t>(x));
      sequence.push_back(c);
      bruteForce(search, next,
                 targets.test(static_cast<std::size_t>(x)) ? finished | (1u << r) : finished,
                 sequence, best, plans);
      sequence.pop_back();
    }
  }
}

/// 100 (8 in sanitizer trees); the environment's DUET_MAKESPAN_SCENES overrides it.
int scenesToCheck() {
  if (const char* n = std::getenv("DUET_MAKESPAN_SCENES")) return std::atoi(n);
#ifdef DUET_MAKESPAN_SCENES
  return DUET_MAKESPAN_SCENES;
#else
  return 100;
#endif
}

/// Four shards of the scenes, for ctest to run side by side: scenes 4k to 4k + 3 (3 to 6
/// objects) in shard k % 4.
constexpr int kShards = 4;
class BruteForce : public ::testing::TestWithParam<int> {};

TEST_P(BruteForce, EqualsTheSearchOnSmallGeneratedScenes) {
  const int scenes = scenesToCheck();
  int tried = 0, solved = 0, improved = 0, checked_valid = 0;
  double base_sum = 0.0, best_sum = 0.0;
  for (int i = 0; i < scenes; ++i) {
    if ((i / kShards) % kShards != GetParam()) continue;
    ++tried;
    io::GeneratorSettings g;
    g.num_objects = 3 + i % 4;
    g.seed = static_cast<std::uint64_t>(1 + i);
    const auto world = loadWorld(io::generateScene(g));
    const Settings settings = world->settings();
    auto planner =
        planning::makeMotionPlanner(settings.planner, *world->collision, world->known_grasps);
    const task::TaskProblem problem{world->scene.targets, world->scene.assign};
    const task::Plan plan = task::planTasks(*planner, problem, settings.task);
    if (plan.status != task::PlanStatus::Solved) continue;
    ++solved;
    // The default objective's plan, as planMakespan times it: the first candidate.
    double beat = execution::timePlan(*world->collision, plan).makespan;
    if (auto scheduled = execution::schedulePlan(*world->collision, plan, {}, beat))
      beat = scheduled->makespan;
    execution::MakespanSearch search(*world->collision, *planner, problem.targets, problem.assign);
    const auto found = search.search(beat, std::numeric_limits<std::size_t>::max());
    ASSERT_FALSE(found.cut);
    const double searched = found.improved ? found.timed.makespan : beat;

    double brute = beat;
    std::size_t plans = 0;
    std::vector<const execution::CandidateAction*> sequence;
    bruteForce(search, {}, 0, sequence, brute, plans);
    SCOPED_TRACE(world->scene.name + ": " + std::to_string(plans) + " plans, " +
                 std::to_string(found.nodes) + " nodes");
    EXPECT_NEAR(searched, brute, 1e-9);
    EXPECT_LE(searched, beat);
    base_sum += beat;
    best_sum += searched;
    if (!found.improved) continue;
    ++improved;
    // What the search optimised is what the chosen plan's timing reports, and it is valid.
    const auto again = search.time(found.plan, std::numeric_limits<double>::infinity());
    ASSERT_TRUE(again.has_value());
    EXPECT_DOUBLE_EQ(again->makespan, found.timed.makespan);
    if (improved % 4 == 1) {  // a quarter of them: the validator is the slow part
      task::Plan shown = plan;
      shown.steps = found.plan.steps;
      const std::string text =
          io::planToJson(shown, &found.timed, world->objectNames(), &world->robot).dump();
      const auto v =
          validate::validatePlan(world->robot, world->scene, validate::parsePlanJson(text, "plan"));
      EXPECT_TRUE(v.valid) << v.first_violation;
      ++checked_valid;
    }
  }
  std::cout << "shard " << GetParam() << ": " << tried << " scenes, " << solved << " solved, "
            << improved << " shorter than the default plan's schedule (" << checked_valid
            << " validated); makespan sum " << base_sum << " -> " << best_sum << " s\n";
  EXPECT_GE(2 * solved, tried);
}

INSTANTIATE_TEST_SUITE_P(MakespanSearch, BruteForce, ::testing::Range(0, kShards));

TEST(MakespanSearch, PlanWorldIsDeterministicAndNeverLonger) {
  io::GeneratorSettings g;
  g.num_objects = 10;  // solved; the search finds a shorter plan (22.94 -> 19.14 s)
  g.seed = 8;
  const auto world = loadWorld(io::generateScene(g));
  PlanOptions options;
  const PlanRun removals = planWorld(*world, options);
  options.objective = Objective::Makespan;
  const PlanRun first = planWorld(*world, options);
  const PlanRun second = planWorld(*world, options);
  ASSERT_EQ(removals.plan.status, task::PlanStatus::Solved) << removals.plan.reason;
  ASSERT_TRUE(first.timed && second.timed && removals.timed);
  EXPECT_LT(first.timed->makespan, removals.timed->makespan);
  EXPECT_EQ(first.plan.search, "makespan");
  const auto json = [&world](const PlanRun& run) {
    io::PlanJsonOptions options;
    options.include_wall_times = false;
    return io::planToJson(run.plan, &*run.timed, world->objectNames(), &world->robot, options)
        .dump();
  };
  EXPECT_EQ(json(first), json(second));
}

}  // namespace
}  // namespace duet
