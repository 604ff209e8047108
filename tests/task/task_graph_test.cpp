#include <gtest/gtest.h>

#include "duet/core/error.hpp"
#include "duet/task/task_graph.hpp"

namespace duet::task {
namespace {

ArcAnswer blockedBy(std::initializer_list<ObjectId> objects) {
  ArcAnswer a;
  a.reachable = true;
  for (ObjectId o : objects) a.blocking_set.set(o);
  return a;
}
ArcAnswer unreachable() { return ArcAnswer{false, {}, "unreachable", nullptr}; }

TEST(ManipulationTaskGraph, OrAndArcsRootAndLocalCosts) {
  ManipulationTaskGraph g({1});
  g.expand(1, {blockedBy({4}), blockedBy({5, 7})});  // Fig. 1: OR arc for R1, AND arc for R2
  EXPECT_EQ(g.node(1).state[0], RobotState::Blocked);
  EXPECT_TRUE(g.node(1).is_target);
  EXPECT_EQ(g.node(4).root_cost.at(1), 1);
  EXPECT_EQ(g.node(5).root_cost.at(1), 2);
  EXPECT_EQ(g.node(4).local_cost[0], 0);  // no sibling under R1's arc
  EXPECT_EQ(g.node(5).local_cost[1], 1);  // O7 is its sibling under R2's arc
  EXPECT_EQ(g.node(7).parents, (std::vector<ObjectId>{1}));
  EXPECT_EQ(g.nextUnexplored(1), 4);  // least root cost
  g.expand(4, {blockedBy({}), blockedBy({})});
  EXPECT_EQ(g.node(4).state[0], RobotState::Free);
  EXPECT_EQ(g.nextUnexplored(1), 5);  // ties by id
  EXPECT_THROW(g.expand(4, {blockedBy({}), blockedBy({})}), Error);
}

TEST(ManipulationTaskGraph, LoopMakesTheArcNullAndAddsNoChildren) {
  ManipulationTaskGraph g({0});
  g.expand(0, {blockedBy({1}), unreachable()});
  g.expand(1, {blockedBy({2}), blockedBy({0, 3})});  // R2 needs the root first: a loop
  EXPECT_EQ(g.node(1).state[1], RobotState::Null);
  EXPECT_EQ(g.node(1).null_reason[1], "loop via #0");
  EXPECT_FALSE(g.contains(3));
  EXPECT_TRUE(g.contains(2));
  g.expand(2, {blockedBy({1}), unreachable()});  // O2 needs its own parent: a loop
  EXPECT_EQ(g.node(2).state[0], RobotState::Null);
  // O2 is dead: Null propagates to O1's R1 arc, then O1 is dead, then the root's R1 arc.
  EXPECT_TRUE(g.dead(2));
  EXPECT_TRUE(g.dead(1));
  EXPECT_TRUE(g.dead(0));
  EXPECT_EQ(g.node(0).null_reason[0], "needs #1, which no arm can take");
  EXPECT_FALSE(g.nextUnexplored(0));
}

TEST(ManipulationTaskGraph, SharedChildIsNotALoop) {
  ManipulationTaskGraph g(
      {0, 1}, [](ObjectId o) { return std::string("O").append(std::to_string(o + 1)); });
  g.expand(0, {blockedBy({2}), unreachable()});
  g.expand(1, {unreachable(), blockedBy({2})});
  EXPECT_EQ(g.node(1).state[1], RobotState::Blocked);
  EXPECT_EQ(g.node(2).parents, (std::vector<ObjectId>{0, 1}));
  EXPECT_EQ(g.node(2).roots, (std::vector<ObjectId>{0, 1}));
  EXPECT_TRUE(g.reaches(0, 2));
  EXPECT_FALSE(g.reaches(2, 0));
  EXPECT_EQ(g.nodes().size(), 3u);
}

}  // namespace
}  // namespace duet::task
