// The re-query closure against brute force on problems whose answers depend on what is gone, as
// geometric ones do: each (object, arm) has a few alternative paths, each hitting a set of
// objects, and the answer with `gone` gone is the smallest remaining set over those paths.
#include <gtest/gtest.h>

#include <iostream>
#include <optional>
#include <random>
#include <set>

#include "duet/task/task_planner.hpp"

namespace duet::task {
namespace {

struct PathProblem {
  int n = 0;
  std::vector<ObjectId> targets;
  /// paths[object][arm]: the hit sets of the alternative paths (none: unreachable).
  std::vector<std::array<std::vector<ObjectSet>, kNumArms>> paths;

  TaskProblem taskProblem() const { return TaskProblem{targets, {}}; }
  bool isTarget(ObjectId x) const {
    return std::find(targets.begin(), targets.end(), x) != targets.end();
  }
  /// A path of `arm` for `x` hitting nothing outside `gone`.
  bool clear(ObjectId x, ArmId arm, const ObjectSet& gone) const {
    for (const ObjectSet& s : paths[x][arm])
      if (isSubset(s, gone)) return true;
    return false;
  }
};

/// Answers as a geometric planner does: the smallest set (hits minus gone) over the paths, ties
/// to the first; not proven (a roadmap's answer).
class PathOracle final : public planning::MotionPlanner {
 public:
  explicit PathOracle(const PathProblem& p) : p_(p) {}
  planning::MotionResult query(const planning::MotionQuery& q) override {
    ++queries;
    planning::MotionResult r;
    const auto& alternatives = p_.paths[q.object][q.arm];
    if (alternatives.empty()) {
      r.reason = "no path in the problem";
      return r;  // proven: no grasp at all
    }
    std::optional<ObjectSet> best;
    for (const ObjectSet& s : alternatives) {
      ObjectSet rest = s & ~q.gone;
      rest.reset(q.object);
      if (!best || rest.count() < best->count()) best = rest;
    }
    r.status = planning::MotionStatus::Found;
    r.blocking_set = *best;
    r.proven = false;
    return r;
  }
  int numObjects() const override { return p_.n; }
  std::string objectName(ObjectId o) const override { return "O" + std::to_string(o + 1); }
  std::string name() const override { return "paths"; }
  int queries = 0;

 private:
  const PathProblem& p_;
};

PathProblem generate(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](int lo, int hi) {
    return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
  };
  PathProblem p;
  p.n = uniform(4, 8);
  const int targets = uniform(0, 3) == 0 ? 1 : 2;
  while (static_cast<int>(p.targets.size()) < targets) {
    const ObjectId t = uniform(0, p.n - 1);
    if (!p.isTarget(t)) p.targets.push_back(t);
  }
  p.paths.resize(static_cast<std::size_t>(p.n));
  for (int x = 0; x < p.n; ++x)
    for (int r = 0; r < kNumArms; ++r) {
      if (uniform(0, 9) == 0) continue;  // unreachable
      const int alternatives = uniform(1, 3);
      for (int k = 0; k < alternatives; ++k) {
        ObjectSet s;
        const int size = uniform(0, 3);
        for (int i = 0; i < size; ++i) {
          const int y = uniform(0, p.n - 1);
          if (y != x) s.set(static_cast<std::size_t>(y));
        }
        p.paths[x][r].push_back(s);
      }
    }
  return p;
}

/// Breadth-first over (gone, finished arms) with the paths' semantics: an action may run when
/// one of its paths hits only objects already gone; a grasp ends its arm.
bool bruteForce(const PathProblem& p) {
  using State = std::pair<unsigned long, unsigned>;
  std::set<State> seen;
  std::vector<State> frontier{{0ul, 0u}};
  unsigned long all_targets = 0;
  for (ObjectId t : p.targets) all_targets |= 1ul << t;
  while (!frontier.empty()) {
    const State s = frontier.back();
    frontier.pop_back();
    if (!seen.insert(s).second) continue;
    if ((s.first & all_targets) == all_targets) return true;
    const ObjectSet gone(s.first);
    for (ObjectId x = 0; x < p.n; ++x) {
      if (gone.test(static_cast<std::size_t>(x))) continue;
      for (ArmId r = 0; r < kNumArms; ++r) {
        if ((s.second & (1u << r)) || !p.clear(x, r, gone)) continue;
        const unsigned finished = p.isTarget(x) ? s.second | (1u << r) : s.second;
        frontier.emplace_back(s.first | (1ul << x), finished);
      }
    }
  }
  return false;
}

/// The plan replayed with the paths' semantics: "" or the first violation.
std::string replay(const Plan& plan, const PathProblem& p) {
  ObjectSet gone;
  unsigned finished = 0;
  std::size_t grasped = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    ObjectSet now;
    for (ArmId r = 0; r < kNumArms; ++r) {
      const auto& a = plan.steps[i].actions[r];
      if (!a) continue;
      const std::string at = "step " + std::to_string(i + 1) + ": ";
      if ((finished & (1u << r)) || gone.test(static_cast<std::size_t>(a->object)))
        return at + "finished arm or object gone";
      if (!p.clear(a->object, r, gone)) return at + "no path with what is gone";
      if (p.isTarget(a->object)) {
        finished |= 1u << r;
        ++grasped;
      }
      now.set(static_cast<std::size_t>(a->object));
    }
    gone |= now;
  }
  return grasped == p.targets.size() ? "" : "not every target grasped";
}

TEST(RequeryClosure, ARingedTargetIsGraspedOnceTheNearSideIsGone) {
  // T (0) ringed by N, S, E, W (1-4): with nothing gone its smallest set is {N, S, E} (the first
  // of two of size 3), and N is blocked by T: a loop over G's sets. With S, E, W gone the other
  // path needs nothing.
  PathProblem p;
  p.n = 5;
  p.targets = {0};
  p.paths.resize(5);
  auto set = [](std::initializer_list<int> xs) {
    ObjectSet s;
    for (int x : xs) s.set(static_cast<std::size_t>(x));
    return s;
  };
  for (ArmId r = 0; r < kNumArms; ++r) {
    p.paths[0][r] = {set({1, 2, 3}), set({2, 3, 4})};
    p.paths[1][r] = {set({0, 3})};
    for (int x : {2, 3, 4}) p.paths[x][r] = {ObjectSet{}};
  }
  PathOracle oracle(p);
  TaskSettings without;
  without.complete = false;  // Algorithm 1 alone: the loop
  EXPECT_EQ(planTasks(oracle, p.taskProblem(), without).status, PlanStatus::NoSolution);
  const Plan plan = planTasks(oracle, p.taskProblem());
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  EXPECT_EQ(plan.search, "requery");
  EXPECT_EQ(replay(plan, p), "");
  EXPECT_FALSE(checkPlanSemantics(plan, p.taskProblem()));
}

TEST(RequeryClosure, SolvesEveryProblemBruteForceSolves) {
  int brute_solved = 0, by_requery = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const PathProblem p = generate(seed);
    const bool brute = bruteForce(p);
    brute_solved += brute;
    PathOracle oracle(p);
    const Plan plan = planTasks(oracle, p.taskProblem());
    ASSERT_EQ(plan.status == PlanStatus::Solved, brute) << "seed " << seed << ": " << plan.reason;
    if (!brute) {
      // Unproven answers: the no must say so.
      EXPECT_FALSE(plan.proven && plan.reason.find("(proven)") == std::string::npos) << seed;
      continue;
    }
    by_requery += plan.search == "requery";
    EXPECT_EQ(replay(plan, p), "") << "seed " << seed;
    EXPECT_FALSE(checkPlanSemantics(plan, p.taskProblem())) << "seed " << seed;
  }
  // The sample must hold both answers, and plans only the re-query finds.
  EXPECT_GT(brute_solved, 50);
  EXPECT_LT(brute_solved, 300);
  EXPECT_GT(by_requery, 0);
  std::cout << "brute force solves " << brute_solved << "/300, " << by_requery
            << " of them by the re-query closure\n";
}

}  // namespace
}  // namespace duet::task
