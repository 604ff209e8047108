// Both geometric planners on constructed dual_ur5 scenes with known answers; every returned path
// is re-checked with CollisionWorld::checkMotion at a finer resolution and certified with
// CollisionWorld::certifyMotion (free once its blocking set is gone).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "duet/collision/collision_world.hpp"
#include "duet/core/error.hpp"
#include "duet/grasp/grasps.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/planning/planner_factory.hpp"
#include "result_text.hpp"

namespace duet::planning {
namespace {

const robot::RobotModel& dualUr5() {
  static const robot::RobotModel robot = io::loadRobot("dual_ur5");
  return robot;
}

/// "O" + n without operator+ on strings (GCC 12 -Wrestrict false positive, PR105651).
std::string name(const char* prefix, int n) {
  return std::string(prefix).append(std::to_string(n));
}

scene::Object cylinder(const std::string& id, double x, double y, double r, double h) {
  scene::Object o;
  o.id = id;
  o.shape = Shape::cylinder(r, h);
  o.pose = Pose::Identity();
  o.pose.translation() = Eigen::Vector3d(x, y, 0.5 * h);
  return o;
}

/// Target O1 (r 3 cm, h 15 cm) at (x, y) inside a ring (radius `ring`) of 60 cm fixed posts
/// whose one gap (half-angle `gap_half`) faces direction `gap` (rad, world frame); the gap
/// holds removable plugs O2, ... (r `plug_r`, h `plug_h`) on the ring at angles gap + offset.
scene::Scene pluggedRing(double x, double y, double ring, double gap, double gap_half,
                         std::vector<double> offsets, double plug_r = 0.06, double plug_h = 0.3) {
  scene::Scene s;
  s.robot = "dual_ur5";
  s.objects.push_back(cylinder("O1", x, y, 0.03, 0.15));
  int id = 2;
  for (double d : offsets)
    s.objects.push_back(cylinder(name("O", id++), x + ring * std::cos(gap + d),
                                 y + ring * std::sin(gap + d), plug_r, plug_h));
  const int n = static_cast<int>(std::ceil(2 * M_PI * ring / 0.035));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    if (std::abs(std::remainder(a - gap, 2 * M_PI)) < gap_half) continue;
    s.fixed.push_back(
        cylinder(name("post", i), x + ring * std::cos(a), y + ring * std::sin(a), 0.02, 0.6));
  }
  s.targets = {0};
  return s;
}

PlannerSettings settingsFor(PlannerKind kind) {
  PlannerSettings s;
  s.kind = kind;
  s.seed = 3;
  return s;
}

/// The attachment of segment i of `p`: the object lifted off the table on the segment after
/// the grasp, carried on the later ones.
collision::Attachment attachmentOn(const MotionQuery& q, const ActionPath& p, std::size_t i) {
  return {q.object, p.tcp_T_object, i == p.grasp_index};
}

/// Certifies every segment (CollisionWorld::certifyMotion, carried object on the carried
/// segments): no fixed collision anywhere, and the removable objects hit (outside the object
/// itself and `gone`) are exactly the blocking set, so the path is free once it is gone.
void expectCertifiedFree(collision::CollisionWorld& world, const MotionQuery& q,
                         const MotionResult& r) {
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  const ActionPath& p = *r.path;
  ObjectSet keep = ~q.gone;
  keep.reset(static_cast<std::size_t>(q.object));
  ObjectSet hit;
  for (std::size_t i = 0; i + 1 < p.waypoints.size(); ++i) {
    const collision::Attachment att = attachmentOn(q, p, i);
    const auto c = world.certifyMotion(
        {q.arm, p.waypoints[i], p.waypoints[i + 1], p.carriedOn(i) ? &att : nullptr, false});
    EXPECT_FALSE(c.fixed_collision) << "segment " << i << " of " << p.waypoints.size() - 1;
    if (i < p.grasp_index)  // the object is an obstacle until the hand closes on it
      EXPECT_FALSE(c.hits.test(static_cast<std::size_t>(q.object))) << "segment " << i;
    hit |= c.hits & keep;
  }
  EXPECT_EQ(hit, r.blocking_set) << "certified hits vs blocking set";
}

/// Re-checks every segment at resolution 0.01 with its attachment: no fixed collision, hits only
/// inside blocking_set (plus gone and the object itself).
void expectPathRespectsBlockingSet(collision::CollisionWorld& world, const MotionQuery& q,
                                   const MotionResult& r) {
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  ASSERT_TRUE(r.path);
  const ActionPath& p = *r.path;
  const robot::ArmModel& arm = world.robot().arms[static_cast<std::size_t>(q.arm)];
  EXPECT_TRUE(p.waypoints.front().isApprox(arm.home));
  EXPECT_TRUE(p.waypoints.back().isApprox(arm.home));  // a target is carried home and held
  if (q.kind == ActionKind::Remove) {
    EXPECT_TRUE(p.waypoints.at(p.release_index).isApprox(arm.drop));
  } else {
    EXPECT_EQ(p.release_index, p.waypoints.size());
    EXPECT_LT(p.grasp_index + 1, p.waypoints.size() - 1);  // grasp -> lift -> ... -> home
  }
  EXPECT_FALSE(r.blocking_set.test(static_cast<std::size_t>(q.object)));
  ObjectSet allowed = r.blocking_set | q.gone;
  for (std::size_t i = 0; i + 1 < p.waypoints.size(); ++i) {
    if (i == p.grasp_index) allowed.set(static_cast<std::size_t>(q.object));  // held from here
    const collision::Attachment att = attachmentOn(q, p, i);
    const auto c = world.checkMotion(
        {q.arm, p.waypoints[i], p.waypoints[i + 1], p.carriedOn(i) ? &att : nullptr, false}, 0.01);
    EXPECT_FALSE(c.fixed_collision)
        << "segment " << i << ": " << world.describeFixedCollision({q.arm, p.waypoints[i + 1]});
    EXPECT_TRUE(isSubset(c.hits, allowed)) << "segment " << i << " hits " << c.hits.to_string();
  }
  expectCertifiedFree(world, q, r);
}

using testing::serialize;
using testing::setOf;

class DualUr5Planners : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(DualUr5Planners, TargetBehindExactlyOneObstacle) {
  const scene::Scene scene = pluggedRing(0.6, 0.3, 0.25, M_PI, 0.75, {0.0});
  collision::CollisionWorld world(dualUr5(), scene);
  auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
  MotionQuery q{0, 0, ActionKind::Grasp, {}, {}};
  const auto r = planner->query(q);
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  EXPECT_EQ(r.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(world, q, r);
  q.gone = setOf({1});
  const auto free = planner->query(q);
  ASSERT_EQ(free.status, MotionStatus::Found) << free.reason;
  EXPECT_TRUE(free.blocking_set.none()) << free.blocking_set.to_string();
  expectPathRespectsBlockingSet(world, q, free);
  // Removing the target (carried out through the gap) needs the plug gone too.
  const MotionQuery remove{0, 0, ActionKind::Remove, {}, {}};
  const auto rr = planner->query(remove);
  ASSERT_EQ(rr.status, MotionStatus::Found) << rr.reason;
  EXPECT_EQ(rr.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(world, remove, rr);
}

TEST_P(DualUr5Planners, TargetBehindTwoObstaclesThatMustBothGo) {
  const scene::Scene scene = pluggedRing(0.6, 0.3, 0.28, M_PI, 0.75, {-0.22, 0.22});
  collision::CollisionWorld world(dualUr5(), scene);
  auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
  MotionQuery q{0, 0, ActionKind::Grasp, {}, {}};
  const auto r = planner->query(q);
  ASSERT_EQ(r.status, MotionStatus::Found) << r.reason;
  EXPECT_EQ(r.blocking_set, setOf({1, 2}));
  expectPathRespectsBlockingSet(world, q, r);
  q.gone = setOf({1, 2});
  const auto free = planner->query(q);
  ASSERT_EQ(free.status, MotionStatus::Found) << free.reason;
  EXPECT_TRUE(free.blocking_set.none()) << free.blocking_set.to_string();
}

/// The ring's gap faces R2's side (-y) and holds a plug: R1 cannot reach the target at all
/// (no grasp candidate), R2 must remove the plug.
TEST_P(DualUr5Planners, RingWithAGapOnlyR2CanUse) {
  const scene::Scene scene = pluggedRing(0.6, 0.3, 0.25, -M_PI / 2, 0.75, {0.0}, 0.07, 0.4);
  collision::CollisionWorld world(dualUr5(), scene);
  auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
  const auto r1 = planner->query({0, 0, ActionKind::Grasp, {}, {}});
  EXPECT_EQ(r1.status, MotionStatus::Unreachable);
  MotionQuery q2{1, 0, ActionKind::Grasp, {}, {}};
  const auto r2 = planner->query(q2);
  ASSERT_EQ(r2.status, MotionStatus::Found) << r2.reason;
  EXPECT_EQ(r2.blocking_set, setOf({1}));
  expectPathRespectsBlockingSet(world, q2, r2);
  q2.gone = setOf({1});
  const auto free = planner->query(q2);
  ASSERT_EQ(free.status, MotionStatus::Found);
  EXPECT_TRUE(free.blocking_set.none()) << free.blocking_set.to_string();
  expectPathRespectsBlockingSet(world, q2, free);
}

/// O1 ringed by removable cylinders O2..O9 with one gap.
scene::Scene ringWithGap() {
  scene::Scene s;
  s.robot = "dual_ur5";
  const double x = 0.6, y = 0.0;
  s.objects.push_back(cylinder("O1", x, y, 0.03, 0.15));
  int id = 2;
  for (int i = 1; i < 9; ++i) {
    const double a = 2 * M_PI * i / 9 - M_PI / 2;
    s.objects.push_back(
        cylinder(name("O", id++), x + 0.16 * std::cos(a), y + 0.16 * std::sin(a), 0.035, 0.15));
  }
  s.targets = {0};
  return s;
}

TEST_P(DualUr5Planners, TargetReachableOnlyByR2) {
  // Far on R2's side (-y) and near the table's front edge: R1 has no grasp candidate.
  scene::Scene scene;
  scene.robot = "dual_ur5";
  scene.objects.push_back(cylinder("O1", 0.35, -0.75, 0.03, 0.15));
  scene.targets = {0};
  collision::CollisionWorld world(dualUr5(), scene);
  ASSERT_TRUE(grasp::graspCandidates(world, 0, 0).empty());
  ASSERT_FALSE(grasp::graspCandidates(world, 1, 0).empty());
  auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
  const auto r1 = planner->query({0, 0, ActionKind::Grasp, {}, {}});
  EXPECT_EQ(r1.status, MotionStatus::Unreachable);
  EXPECT_EQ(r1.reason, "no reachable grasp");
  const MotionQuery q2{1, 0, ActionKind::Remove, {}, {}};
  const auto r2 = planner->query(q2);
  ASSERT_EQ(r2.status, MotionStatus::Found) << r2.reason;
  EXPECT_TRUE(r2.blocking_set.none());
  expectPathRespectsBlockingSet(world, q2, r2);
}

TEST_P(DualUr5Planners, SameSceneSameSeedSameAnswersByteForByte) {
  const scene::Scene scene = ringWithGap();
  std::string first;
  for (int run = 0; run < 2; ++run) {
    collision::CollisionWorld world(dualUr5(), scene);
    auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
    std::string all;
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      for (ObjectId o : {0, 1, 4})
        all += serialize(
            planner->query({arm, o, o == 0 ? ActionKind::Grasp : ActionKind::Remove, {}, {}}));
    if (run == 0)
      first = all;
    else
      EXPECT_EQ(all, first);
  }
}

/// queryAll may answer the two arms on two threads: the answers and each arm's check counts
/// equal those of the same queries asked one by one on the caller's thread.
TEST_P(DualUr5Planners, QueryAllEqualsSequentialQueries) {
  const scene::Scene scene = ringWithGap();
  std::vector<MotionQuery> queries;
  for (ObjectId o : {0, 4, 1})
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      queries.push_back({arm, o, o == 0 ? ActionKind::Grasp : ActionKind::Remove, {}, {}});
  std::string sequential, batched;
  std::array<std::uint64_t, kNumArms> seq_checks{}, batch_checks{};
  {
    collision::CollisionWorld world(dualUr5(), scene);
    auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
    for (const auto& q : queries) sequential += serialize(planner->query(q));
    for (ArmId arm = 0; arm < kNumArms; ++arm) seq_checks[arm] = world.collisionChecks(arm);
  }
  {
    collision::CollisionWorld world(dualUr5(), scene);
    PlannerSettings settings = settingsFor(GetParam());
    settings.threads = 2;
    auto planner = makeMotionPlanner(settings, world);
    const auto results = planner->queryAll(queries);
    ASSERT_EQ(results.size(), queries.size());
    for (const auto& r : results) batched += serialize(r);
    for (ArmId arm = 0; arm < kNumArms; ++arm) batch_checks[arm] = world.collisionChecks(arm);
    EXPECT_EQ(world.collisionChecks(), batch_checks[0] + batch_checks[1]);
  }
  EXPECT_EQ(batched, sequential);
  EXPECT_EQ(batch_checks, seq_checks);
  EXPECT_GT(seq_checks[0], 0u);
  EXPECT_GT(seq_checks[1], 0u);
}

/// An error in queryAll is the one the same queries asked in order raise first, whichever arm's
/// thread meets it: here arm 1's bad object (query 3) before arm 0's (query 4).
TEST_P(DualUr5Planners, QueryAllReportsTheFirstErrorInQueryOrder) {
  const scene::Scene scene = ringWithGap();
  const ObjectId bad = static_cast<ObjectId>(scene.objects.size()) + 3;
  const std::vector<MotionQuery> queries = {
      {0, 4, ActionKind::Remove, {}, {}},       {1, 4, ActionKind::Remove, {}, {}},
      {0, 1, ActionKind::Remove, {}, {}},       {1, bad, ActionKind::Remove, {}, {}},
      {0, bad + 1, ActionKind::Remove, {}, {}}, {1, 1, ActionKind::Remove, {}, {}}};
  const auto firstError = [&](bool batched) {
    collision::CollisionWorld world(dualUr5(), scene);
    PlannerSettings settings = settingsFor(GetParam());
    settings.threads = 2;
    auto planner = makeMotionPlanner(settings, world);
    try {
      if (batched)
        planner->queryAll(queries);
      else
        for (const auto& q : queries) planner->query(q);
    } catch (const duet::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string sequential = firstError(false);
  EXPECT_NE(sequential.find(std::to_string(bad)), std::string::npos) << sequential;
  for (int run = 0; run < 5; ++run) EXPECT_EQ(firstError(true), sequential);
}

/// Grasp candidates handed in (KnownGrasps, as the CLI's reachability check computes them)
/// give the same answers as computing them, with fewer checks; handed in with other grasp
/// settings they are ignored.
TEST_P(DualUr5Planners, KnownGraspsGiveTheSameAnswers) {
  const scene::Scene scene = ringWithGap();
  std::string fresh_text, known_text;
  std::uint64_t fresh_checks = 0, known_checks = 0;
  for (const bool use_known : {false, true}) {
    collision::CollisionWorld world(dualUr5(), scene);
    KnownGrasps known{settingsFor(GetParam()).grasp, {}};
    if (use_known)
      for (ArmId arm = 0; arm < kNumArms; ++arm)
        known.candidates[{arm, 0}] =
            grasp::graspCandidates(world, arm, 0, settingsFor(GetParam()).grasp);
    const std::uint64_t c0 = world.collisionChecks();
    auto planner = makeMotionPlanner(settingsFor(GetParam()), world, known);
    std::string& text = use_known ? known_text : fresh_text;
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      text += serialize(planner->query({arm, 0, ActionKind::Grasp, {}, {}}));
    (use_known ? known_checks : fresh_checks) = world.collisionChecks() - c0;
  }
  EXPECT_EQ(known_text, fresh_text);
  EXPECT_LT(known_checks, fresh_checks);

  // Candidates computed with other settings are not used: the planner computes its own.
  collision::CollisionWorld world(dualUr5(), scene);
  KnownGrasps other{settingsFor(GetParam()).grasp, {}};
  other.settings.approach_angles = 3;
  for (ArmId arm = 0; arm < kNumArms; ++arm)
    other.candidates[{arm, 0}] = grasp::graspCandidates(world, arm, 0, other.settings);
  const std::uint64_t c0 = world.collisionChecks();
  auto planner = makeMotionPlanner(settingsFor(GetParam()), world, other);
  std::string other_text;
  for (ArmId arm = 0; arm < kNumArms; ++arm)
    other_text += serialize(planner->query({arm, 0, ActionKind::Grasp, {}, {}}));
  EXPECT_EQ(other_text, fresh_text);
  EXPECT_EQ(world.collisionChecks() - c0, fresh_checks);
}

/// Every answer (both arms, every object, both kinds) on two scenes certifies free once its
/// blocking set is gone.
TEST_P(DualUr5Planners, EveryPathCertifiesFreeWithItsBlockingSetGone) {
  const std::vector<scene::Scene> scenes = {ringWithGap(),
                                            pluggedRing(0.6, 0.3, 0.25, M_PI, 0.75, {0.0})};
  int found = 0;
  for (const auto& scene : scenes) {
    collision::CollisionWorld world(dualUr5(), scene);
    auto planner = makeMotionPlanner(settingsFor(GetParam()), world);
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      for (ObjectId o = 0; o < static_cast<ObjectId>(scene.objects.size()); ++o)
        for (auto kind : {ActionKind::Grasp, ActionKind::Remove}) {
          if (o > 3 && kind == ActionKind::Grasp) continue;  // keep the test short
          const MotionQuery q{arm, o, kind, {}, {}};
          const auto r = planner->query(q);
          if (r.status != MotionStatus::Found) continue;
          ++found;
          EXPECT_GT(r.stats.certification_checks, 0u);
          EXPECT_LE(r.stats.certification_checks, r.stats.collision_checks);
          SCOPED_TRACE("arm " + std::to_string(arm) + " object " + std::to_string(o));
          expectPathRespectsBlockingSet(world, q, r);
        }
  }
  EXPECT_GE(found, 10);
}

INSTANTIATE_TEST_SUITE_P(BothPlanners, DualUr5Planners,
                         ::testing::Values(PlannerKind::Mcr, PlannerKind::RrtConnect),
                         [](const auto& info) { return toString(info.param); });

TEST(DualUr5Mcr, NeverLargerThanRrtConnectOnTheRing) {
  const scene::Scene scene = ringWithGap();
  collision::CollisionWorld w1(dualUr5(), scene), w2(dualUr5(), scene);
  auto mcr = makeMotionPlanner(settingsFor(PlannerKind::Mcr), w1);
  auto rrt = makeMotionPlanner(settingsFor(PlannerKind::RrtConnect), w2);
  for (ArmId arm = 0; arm < kNumArms; ++arm) {
    const MotionQuery q{arm, 0, ActionKind::Grasp, {}, {}};
    const auto a = mcr->query(q), b = rrt->query(q);
    ASSERT_EQ(a.status, MotionStatus::Found);
    if (b.status == MotionStatus::Found) {
      EXPECT_LE(a.blocking_set.count(), b.blocking_set.count());
    }
  }
}

}  // namespace
}  // namespace duet::planning
