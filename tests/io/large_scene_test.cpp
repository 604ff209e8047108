// Scenes of up to kMaxObjects (512) objects: a generated 500-object scene loads (geometry
// check, collision world, the targets' grasps) and the checks report objects past the 128 an
// ObjectSet used to hold; an abstract problem of 500 objects plans through them.

#include <gtest/gtest.h>

#include <random>

#include "duet/io/problem_io.hpp"
#include "duet/io/scene_generator.hpp"
#include "duet/io/world.hpp"
#include "duet/task/abstract_oracle.hpp"
#include "duet/task/task_planner.hpp"

namespace duet {
namespace {

TEST(LargeScenes, FiveHundredGeneratedObjectsLoadAndAreHit) {
  io::GeneratorSettings g;
  g.num_objects = 500;
  g.layout = io::Layout::Sparse;
  const std::unique_ptr<World> world = loadWorld(io::generateScene(g));
  ASSERT_EQ(world->scene.objects.size(), 500u);
  EXPECT_TRUE(world->unreachable_targets.empty());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  ObjectSet hit;
  for (int i = 0; i < 300; ++i) {
    const ArmId arm = i % 2;
    JointVector q = world->robot.arms[static_cast<std::size_t>(arm)].home;
    for (int j = 0; j < q.size(); ++j) q[j] += 1.5 * u(rng);
    hit |= world->collision->checkState({arm, q, nullptr}).hits;
  }
  std::size_t beyond = 0;
  for (std::size_t o = 128; o < 500; ++o) beyond += hit.test(o);
  EXPECT_GT(beyond, 5u);
}

TEST(LargeScenes, FiveHundredObjectProblemPlans) {
  // O1 needs O300 gone, which needs O450 gone; every other object is free.
  std::string text = "targets: [O1]\npaths:\n  O1: {R1: [O300], R2: [O300]}\n";
  text += "  O300: {R1: [O450], R2: [O450]}\n";
  for (int i = 2; i <= 500; ++i)
    if (i != 300) text += "  O" + std::to_string(i) + ": {R1: [], R2: []}\n";
  const task::AbstractProblem p = io::parseProblem(text, "large.yaml");
  ASSERT_EQ(p.objects.size(), 500u);
  task::AbstractOracle oracle(p);
  const task::Plan plan = task::planTasks(oracle, p.taskProblem());
  ASSERT_EQ(plan.status, task::PlanStatus::Solved) << plan.reason;
  EXPECT_EQ(plan.removals(), 2);
}

}  // namespace
}  // namespace duet
