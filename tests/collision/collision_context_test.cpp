// One CollisionModel, many contexts: the answers of any number of threads, each with its own
// context, equal one context's sequential answers; and the allowed-collision table.

#include "duet/collision/collision_context.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <variant>

#include "collision/fixtures.hpp"
#include "duet/collision/collision_world.hpp"
#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"

namespace duet::collision {
namespace {

using testing::cell;
using testing::translation;
using testing::twoJointArm;

/// A query of every kind, on the dual_ur5 cell, and its answer.
struct Query {
  enum Kind { State, Motion, Carried, Certify, Arms } kind;
  ArmId arm;
  JointVector a, b;
  bool carrying;
};

struct Answer {
  bool fixed = false;
  ObjectSet hits;
  bool operator==(const Answer&) const = default;
};

Answer run(const CollisionWorld& world, CollisionContext& context, const Query& q,
           const Attachment& att) {
  const Attachment* held = q.carrying ? &att : nullptr;
  const auto of = [](const CheckResult& r) { return Answer{r.fixed_collision, r.hits}; };
  switch (q.kind) {
    case Query::State:
      return of(world.checkState(context, {q.arm, q.a, held}));
    case Query::Motion:
      return of(world.checkMotion(context, {q.arm, q.a, q.b, held, false}, 0.05));
    case Query::Carried:
      return of(world.checkCarriedMotion(context, {q.arm, q.a, q.b, &att, false}, 0.05));
    case Query::Certify:
      return of(world.certifyMotion(context, {q.arm, q.a, q.b, held, false}));
    case Query::Arms:
    default:
      return {world.armsCollide(context, {q.a, held, q.b, nullptr}), {}};
  }
}

TEST(CollisionContext, EightThreadsOnOneModelAnswerAsOneContextInSequence) {
  const robot::RobotModel robot = io::loadRobot("dual_ur5");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.3, 0.9), uy(-0.5, 0.5), ur(0.02, 0.04), u(-1, 1);
  scene::Scene scene;
  for (int i = 0; i < 20; ++i) {
    // Drawn in sequence: the order a call's arguments are evaluated in differs between GCC and
    // Clang, and so would the scene.
    const double x = ux(rng), y = uy(rng), r = ur(rng);
    scene.objects.push_back(testing::cylinder("O" + std::to_string(i), x, y, 0.06, r, 0.12));
  }
  scene.fixed = {testing::cylinder("post", 0.6, 0.0, 0.2, 0.02, 0.4)};
  const CollisionWorld world(robot, scene);
  const Attachment att{4, translation(0.0, 0.0, 0.01)};
  std::vector<Query> queries;
  for (int i = 0; i < 200; ++i) {
    Query q{static_cast<Query::Kind>(i % 5), i % 3 == 0 ? 1 : 0, {}, {}, i % 4 == 0};
    q.a = robot.arms[static_cast<std::size_t>(q.arm)].home;
    q.b = q.a;
    for (int j = 0; j < 6; ++j) {
      q.a[j] += 1.2 * u(rng);
      q.b[j] = q.a[j] + 0.8 * u(rng);
    }
    queries.push_back(std::move(q));
  }
  CollisionContext sequential(world.model());
  std::vector<Answer> expected;
  for (const Query& q : queries) expected.push_back(run(world, sequential, q, att));
  int fixed = 0, hits = 0;
  for (const Answer& e : expected) {
    fixed += e.fixed;
    hits += static_cast<int>(e.hits.count());
  }
  ASSERT_GT(fixed, 20);  // the queries meet every kind of answer
  ASSERT_LT(fixed, 180);
  ASSERT_GT(hits, 10);  // 18 with this seed

  constexpr int kThreads = 8;
  std::vector<std::vector<Answer>> answers(kThreads);
  std::vector<std::unique_ptr<CollisionContext>> contexts;
  for (int t = 0; t < kThreads; ++t)
    contexts.push_back(std::make_unique<CollisionContext>(world.model()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Each thread starts elsewhere in the list: different queries run at the same time.
      auto& out = answers[static_cast<std::size_t>(t)];
      out.resize(queries.size());
      for (std::size_t k = 0; k < queries.size(); ++k) {
        const std::size_t i = (k + 25 * static_cast<std::size_t>(t)) % queries.size();
        out[i] = run(world, *contexts[static_cast<std::size_t>(t)], queries[i], att);
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    for (std::size_t i = 0; i < queries.size(); ++i)
      ASSERT_EQ(answers[static_cast<std::size_t>(t)][i], expected[i])
          << "thread " << t << " query " << i;
    // Each context counted its own checks, the same as the sequential one.
    for (ArmId arm = 0; arm < kNumArms; ++arm)
      EXPECT_EQ(contexts[static_cast<std::size_t>(t)]->checks(arm), sequential.checks(arm));
    EXPECT_EQ(contexts[static_cast<std::size_t>(t)]->armsChecks(), sequential.armsChecks());
  }
  EXPECT_EQ(world.collisionChecks(), 0u);  // the world's own contexts were not used
}

TEST(CollisionContext, BelongsToItsModel) {
  const robot::RobotModel two =
      cell(twoJointArm("R1", translation(0, 0, 0.3)), twoJointArm("R2", translation(0, 2, 0.3)));
  const CollisionWorld a(two, scene::Scene{}), b(two, scene::Scene{});
  CollisionContext of_b(b.model());
  const JointVector q = JointVector::Zero(2);
  try {
    a.checkState(of_b, {0, q});
    FAIL() << "expected duet::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "collision world: the context was made for another collision model");
  }
  EXPECT_NO_THROW(b.checkState(of_b, {0, q}));
  EXPECT_EQ(of_b.checks(0), 1u);
}

// Two worlds over one model answer alike and count their own checks; a context of the model
// serves either.
TEST(CollisionContext, WorldsShareAModel) {
  const robot::RobotModel two =
      cell(twoJointArm("R1", translation(0, 0, 0.3)), twoJointArm("R2", translation(0, 2, 0.3)));
  CollisionWorld first(two, scene::Scene{});
  CollisionWorld second(first.sharedModel());
  EXPECT_EQ(&first.model(), &second.model());
  const JointVector folded = (JointVector(2) << 0.0, M_PI).finished();
  EXPECT_TRUE(first.checkState({0, folded}).fixed_collision);
  EXPECT_TRUE(second.checkState({0, folded}).fixed_collision);
  const JointVector stretched = JointVector::Zero(2);
  EXPECT_TRUE(second.checkMotion({0, stretched, folded, nullptr, false}, 0.1).fixed_collision);
  EXPECT_EQ(first.collisionChecks(), 1u);
  EXPECT_EQ(second.collisionChecks(0), 1u + 33u);  // pi / 0.1: 32 segments, 33 samples
  CollisionContext own(first.model());
  EXPECT_EQ(second.describeFixedCollision(own, {0, folded}), "self 'R1_upper/0' vs 'R1_palm/0'");
}

// The two-joint fixture lists one self pair (upper arm, palm); the forearm and the palm move
// with the last joint, so they hold a carried object; the table is the only cell body.
TEST(CollisionContext, AllowedCollisionTable) {
  robot::RobotModel two =
      cell(twoJointArm("R1", translation(0, 0, 0.3)), twoJointArm("R2", translation(0, 2, 0.3)));
  two.arms[0].bodies[1].preshape = robot::HandPreshape::Open;  // the forearm only while open
  const CollisionModel model(two, scene::Scene{});
  for (const bool closed : {false, true}) {
    EXPECT_FALSE(model.allowed(0, closed, "R1_upper/0", "R1_palm/0"));
    EXPECT_FALSE(model.allowed(0, closed, "R1_palm/0", "R1_upper/0"));
    EXPECT_FALSE(model.allowed(0, closed, "R1_upper/0", "carried"));
    EXPECT_TRUE(model.allowed(0, closed, "R1_palm/0", "carried"));
    EXPECT_FALSE(model.allowed(0, closed, "R1_palm/0", "table"));
  }
  EXPECT_TRUE(model.allowed(0, false, "R1_upper/0", "R1_fore/0"));
  EXPECT_TRUE(model.allowed(0, false, "R1_fore/0", "carried"));
  EXPECT_THROW(model.allowed(0, true, "R1_fore/0", "carried"), Error);  // not in the closed hand
  try {
    model.allowed(1, false, "R2_upper/0", "mount");
    FAIL() << "expected duet::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(
        e.what(),
        "collision world: 'mount' is neither a body of arm R2, a cell body nor \"carried\"");
  }
  two.arms[0].cell_exclusions = {{2, 0}};  // the palm never against the table
  const CollisionModel excluded(two, scene::Scene{});
  EXPECT_TRUE(excluded.allowed(0, false, "R1_palm/0", "table"));
  EXPECT_FALSE(excluded.allowed(0, false, "R1_upper/0", "table"));
}

}  // namespace
}  // namespace duet::collision
