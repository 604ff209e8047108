// Both geometric planners on constructed point-robot scenes with known blocking sets
// (tests/planning/disc_world.hpp computes collisions independently of the planners).
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "disc_world.hpp"
#include "duet/planning/planner_factory.hpp"
#include "result_text.hpp"

namespace duet::planning {
namespace {

using testing::DiscWorld;

PlannerSettings settingsFor(PlannerKind kind) {
  PlannerSettings s;
  s.kind = kind;
  s.seed = 7;
  s.resolution = 0.01;  // the disc world's discs are 2-6 cm across
  s.roadmap_resolution = 0.01;
  s.roadmap_size = 800;
  s.k_neighbors = 10;
  s.rrt_range = 0.3;
  return s;
}

/// Every segment re-checked at a finer resolution with its attachment: no fixed collision and
/// no removable object outside the blocking set (and never the object itself, never `gone`).
void expectPathRespectsBlockingSet(DiscWorld& w, const MotionQuery& q, const MotionResult& r) {
  ASSERT_EQ(r.status, MotionStatus::Found);
  ASSERT_TRUE(r.path);
  const ActionPath& p = *r.path;
  EXPECT_FALSE(r.blocking_set.test(static_cast<std::size_t>(q.object)));
  EXPECT_TRUE((r.blocking_set & q.gone).none());
  ASSERT_GE(p.waypoints.size(), 3u);
  EXPECT_TRUE(p.waypoints.front().isApprox(w.home(q.arm)));
  if (q.kind == ActionKind::Remove) {
    EXPECT_TRUE(p.waypoints.back().isApprox(w.home(q.arm)));
    ASSERT_LT(p.release_index, p.waypoints.size());
    EXPECT_TRUE(p.waypoints[p.release_index].isApprox(w.drop(q.arm)));
  } else {
    // A target is carried back home and held there.
    EXPECT_EQ(p.release_index, p.waypoints.size());
    EXPECT_TRUE(p.waypoints.back().isApprox(w.home(q.arm)));
    EXPECT_LT(p.grasp_index + 1, p.waypoints.size() - 1);
  }
  ASSERT_GT(p.grasp_index, 0u);
  collision::Attachment att{q.object, p.tcp_T_object};
  ObjectSet allowed = r.blocking_set | q.gone;
  allowed.set(static_cast<std::size_t>(q.object));
  for (std::size_t i = 0; i + 1 < p.waypoints.size(); ++i) {
    const auto c = w.checkMotion(
        {q.arm, p.waypoints[i], p.waypoints[i + 1], p.carriedOn(i) ? &att : nullptr, false},
        0.0025);
    EXPECT_FALSE(c.fixed_collision) << "segment " << i;
    EXPECT_TRUE(isSubset(c.hits, allowed)) << "segment " << i << " hits " << c.hits.to_string();
  }
}

using testing::serialize;
using testing::setOf;

/// Target O1 at (0.3, 0) inside a closed fixed ring whose single gap (towards R1) is plugged by
/// O2; with `second_ring`, an outer ring whose gap is plugged by O3. O1 is small enough to be
/// carried out through the gaps (a grasped target is carried home).
std::unique_ptr<DiscWorld> ringedTarget(bool second_ring) {
  auto w = std::make_unique<DiscWorld>();
  w->pregrasp_gap = 0.07;
  w->objects.push_back({0.3, 0.0, 0.02});  // O1: target
  w->objects.push_back({0.1, 0.0, 0.06});  // O2: plugs the inner gap
  w->addFixedRing(0.3, 0.0, 0.2, 0.04, {M_PI}, 0.35);
  if (second_ring) {
    w->objects.push_back({-0.05, 0.0, 0.06});  // O3: plugs the outer gap
    w->addFixedRing(0.3, 0.0, 0.35, 0.04, {M_PI}, 0.2);
  }
  w->objects.push_back({-0.5, 0.6, 0.05});  // O4 (or O3): out of the way
  return w;
}

class DiscPlanners : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(DiscPlanners, TargetBehindExactlyOneObstacle) {
  auto world = ringedTarget(false);
  DiscWorld& w = *world;
  auto planner = makeMotionPlanner(settingsFor(GetParam()), std::move(world));
  MotionQuery q{0, 0, ActionKind::Grasp, {}, {}};
  const auto r = planner->query(q);
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  EXPECT_EQ(r.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(w, q, r);
  EXPECT_GT(r.stats.collision_checks, 0u);
  EXPECT_GT(r.stats.paths_computed, 0u);
  // Once O2 is gone the target is free.
  q.gone = setOf({1});
  const auto free = planner->query(q);
  ASSERT_EQ(free.status, MotionStatus::Found);
  EXPECT_TRUE(free.blocking_set.none()) << free.blocking_set.to_string();
  expectPathRespectsBlockingSet(w, q, free);
  // Removing the object out of the way: free. (The plug overlaps the fixed ring: carrying it
  // would be a fixed collision, so it is unreachable.)
  EXPECT_EQ(planner->query({0, 1, ActionKind::Remove, {}, {}}).status, MotionStatus::Unreachable);
  const MotionQuery plug{0, 2, ActionKind::Remove, {}, {}};
  const auto rp = planner->query(plug);
  ASSERT_EQ(rp.status, MotionStatus::Found) << rp.reason;
  EXPECT_TRUE(rp.blocking_set.none()) << rp.blocking_set.to_string();
  expectPathRespectsBlockingSet(w, plug, rp);
}

TEST_P(DiscPlanners, TargetBehindTwoObstaclesThatMustBothGo) {
  auto world = ringedTarget(true);
  DiscWorld& w = *world;
  auto planner = makeMotionPlanner(settingsFor(GetParam()), std::move(world));
  MotionQuery q{0, 0, ActionKind::Grasp, {}, {}};
  const auto r = planner->query(q);
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  EXPECT_EQ(r.blocking_set, setOf({1, 2}));
  expectPathRespectsBlockingSet(w, q, r);
  q.gone = setOf({2});
  const auto r2 = planner->query(q);
  ASSERT_EQ(r2.status, MotionStatus::Found);
  EXPECT_EQ(r2.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(w, q, r2);
}

/// O1 ringed by removable discs O2..O12 with a gap facing +x that only R2 can reach (R1 is
/// limited to x <= 0.6, R2 to x >= 0.4); O1 fits through the gap, carried.
std::unique_ptr<DiscWorld> gapForTheOtherArm() {
  auto w = std::make_unique<DiscWorld>();
  w->arms[0].hi = Eigen::Vector2d(0.6, 1.0);
  w->arms[1].lo = Eigen::Vector2d(0.4, -1.0);
  w->arms[1].home = Eigen::Vector2d(0.9, 0.0);
  w->arms[1].drop = Eigen::Vector2d(0.9, 0.9);
  w->objects.push_back({0.5, 0.0, 0.02});
  for (int i = 1; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    w->objects.push_back({0.5 + 0.2 * std::cos(a), 0.2 * std::sin(a), 0.06});
  }
  return w;
}

TEST_P(DiscPlanners, RingWithAGapOnlyTheOtherArmCanUse) {
  auto world = gapForTheOtherArm();
  DiscWorld& w = *world;
  auto planner = makeMotionPlanner(settingsFor(GetParam()), std::move(world));
  const MotionQuery q1{0, 0, ActionKind::Grasp, {}, {}};
  const auto r1 = planner->query(q1);
  ASSERT_EQ(r1.status, MotionStatus::Found) << r1.reason;
  expectPathRespectsBlockingSet(w, q1, r1);
  const MotionQuery q2{1, 0, ActionKind::Grasp, {}, {}};
  const auto r2 = planner->query(q2);
  ASSERT_EQ(r2.status, MotionStatus::Found) << r2.reason;
  EXPECT_TRUE(r2.blocking_set.none()) << r2.blocking_set.to_string();
  expectPathRespectsBlockingSet(w, q2, r2);
  if (GetParam() == PlannerKind::Mcr) {
    EXPECT_EQ(r1.blocking_set.count(), 1u);  // exact: one ring disc is enough
  } else {
    EXPECT_GE(r1.blocking_set.count(), 1u);
  }
}

TEST_P(DiscPlanners, TargetReachableOnlyByR2) {
  auto world = gapForTheOtherArm();
  world->arms[0].approach_angles.clear();
  auto planner = makeMotionPlanner(settingsFor(GetParam()), std::move(world));
  const auto r1 = planner->query({0, 0, ActionKind::Grasp, {}, {}});
  EXPECT_EQ(r1.status, MotionStatus::Unreachable);
  EXPECT_FALSE(r1.reason.empty());
  EXPECT_EQ(planner->query({1, 0, ActionKind::Grasp, {}, {}}).status, MotionStatus::Found);
}

/// O1 inside a fixed ring whose wide gap holds a small removable O2: the point robot passes
/// beside O2 but O1 carried out does not (removal, and grasp, which carries O1 home, need O2
/// gone); a target carried only as far as the lift would be free.
std::unique_ptr<DiscWorld> carryBlocked() {
  auto w = std::make_unique<DiscWorld>();
  w->pregrasp_gap = 0.07;
  w->objects.push_back({0.3, 0.0, 0.05});
  w->objects.push_back({0.1, 0.0, 0.03});
  w->addFixedRing(0.3, 0.0, 0.2, 0.04, {M_PI}, 0.5);
  return w;
}

TEST_P(DiscPlanners, CarriedObjectCollisionsCount) {
  auto world = carryBlocked();
  DiscWorld& w = *world;
  auto planner = makeMotionPlanner(settingsFor(GetParam()), std::move(world));
  const MotionQuery grasp{0, 0, ActionKind::Grasp, {}, {}};
  const auto rg = planner->query(grasp);
  ASSERT_EQ(rg.status, MotionStatus::Found) << rg.reason;
  EXPECT_EQ(rg.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(w, grasp, rg);
  // With O2 gone both are free.
  const auto rg2 = planner->query({0, 0, ActionKind::Grasp, setOf({1}), {}});
  ASSERT_EQ(rg2.status, MotionStatus::Found) << rg2.reason;
  EXPECT_TRUE(rg2.blocking_set.none()) << rg2.blocking_set.to_string();
  expectPathRespectsBlockingSet(w, {0, 0, ActionKind::Grasp, setOf({1}), {}}, rg2);
  const MotionQuery remove{0, 0, ActionKind::Remove, {}, {}};
  const auto rr = planner->query(remove);
  ASSERT_EQ(rr.status, MotionStatus::Found) << rr.reason;
  EXPECT_EQ(rr.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(w, remove, rr);
}

TEST_P(DiscPlanners, SameSeedSameAnswersByteForByte) {
  std::string first;
  for (int run = 0; run < 2; ++run) {
    auto planner = makeMotionPlanner(settingsFor(GetParam()), ringedTarget(true));
    std::string all;
    for (ObjectId o = 0; o < 4; ++o)
      for (auto kind : {ActionKind::Grasp, ActionKind::Remove})
        all += serialize(planner->query({0, o, kind, {}, {}}));
    if (run == 0)
      first = all;
    else
      EXPECT_EQ(all, first);
  }
}

INSTANTIATE_TEST_SUITE_P(BothPlanners, DiscPlanners,
                         ::testing::Values(PlannerKind::Mcr, PlannerKind::RrtConnect),
                         [](const auto& info) { return toString(info.param); });

TEST(McrPlanner, GreedyNeverBeatsExactAndCachesLabels) {
  for (auto mode : {McrMode::Exact, McrMode::Greedy}) {
    auto s = settingsFor(PlannerKind::Mcr);
    s.mcr_mode = mode;
    auto world = ringedTarget(true);
    DiscWorld& w = *world;
    auto planner = makeMotionPlanner(s, std::move(world));
    const auto r = planner->query({0, 0, ActionKind::Grasp, {}, {}});
    ASSERT_EQ(r.status, MotionStatus::Found);
    EXPECT_GE(r.blocking_set.count(), 2u);
    expectPathRespectsBlockingSet(w, {0, 0, ActionKind::Grasp, {}, {}}, r);
    // The same query again reuses every cached label: only the shortcut re-checks.
    const auto again = planner->query({0, 0, ActionKind::Grasp, {}, {}});
    EXPECT_EQ(again.blocking_set, r.blocking_set);
    EXPECT_LT(again.stats.collision_checks, r.stats.collision_checks);
  }
}

}  // namespace
}  // namespace duet::planning
