// The re-query closure: the removal closure decided by asking the motion planner with the
// objects gone so far, for geometric planners whose answers depend on them.
#include <algorithm>
#include <chrono>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

/// One arm's answer for one object with `gone` gone, and the gone set it was asked with.
struct Asked {
  bool asked = false;
  ObjectSet gone;
  planning::MotionResult result;
};

class RequeryClosure {
 public:
  RequeryClosure(planning::MotionPlanner& planner, const TaskProblem& problem,
                 std::array<ArmStats, kNumArms>& stats)
      : planner_(planner), problem_(problem), stats_(stats), asked_(problem.targets.size()) {
    for (ObjectId t : problem.targets) targets_.set(t);
    n_ = planner.numObjects();
    for (auto& row : asked_) row.resize(static_cast<std::size_t>(n_) * kNumArms);
    removals_.resize(static_cast<std::size_t>(n_) * kNumArms);
  }

  RequeryResult run() {
    // Removals only ever help and only a grasp ends an arm: a plan exists iff one exists of the
    // form "rounds of every removal both arms can make; one target's grasp; rounds of every
    // removal the other arm can then make; the other target's grasp" (as removalClosure), each
    // removal and grasp possible with what is gone before it.
    ObjectSet gone;
    std::vector<Step> steps;
    for (;;) {
      if (graspTargets(gone, steps)) return finish(true, std::move(steps));
      if (!removeRound(gone, {0, 1}, steps)) return finish(false, {});
    }
  }

 private:
  RequeryResult finish(bool found, std::vector<Step> steps) {
    RequeryResult r;
    r.found = found;
    r.steps = std::move(steps);
    r.queries = queries_;
    return r;
  }

  bool assignedElsewhere(ObjectId t, ArmId r) const {
    const auto it = problem_.assign.find(t);
    return it != problem_.assign.end() && it->second != r;
  }

  /// Asks every (object, arm) in `want` whose answer was given for another gone set; both
  /// arms' queries at once (a planner may answer them concurrently).
  void ask(const std::vector<std::tuple<ObjectId, ArmId, std::size_t>>& want,
           const ObjectSet& gone) {
    std::vector<planning::MotionQuery> queries;
    std::vector<Asked*> slots;
    for (const auto& [x, r, row] : want) {
      Asked& a = slot(row, x, r);
      if (a.asked && a.gone == gone) continue;
      planning::MotionQuery q;
      q.arm = r;
      q.object = x;
      q.kind = targets_.test(x) ? ActionKind::Grasp : ActionKind::Remove;
      q.gone = gone;
      q.gone.reset(x);
      q.avoid = targets_;
      q.avoid.reset(x);
      queries.push_back(q);
      slots.push_back(&a);
    }
    if (queries.empty()) return;
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<planning::MotionResult> results = planner_.queryAll(queries);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t i = 0; i < results.size(); ++i) {
      addQueryStats(stats_[queries[i].arm], results[i], wall);
      slots[i]->asked = true;
      slots[i]->gone = gone;
      slots[i]->result = std::move(results[i]);
    }
    queries_ += queries.size();
  }

  /// Row 0 holds removals; row 1 + k the grasp of target k once targets other than k are gone.
  Asked& slot(std::size_t row, ObjectId x, ArmId r) {
    auto& v = row == 0 ? removals_ : asked_[row - 1];
    return v[static_cast<std::size_t>(x) * kNumArms + static_cast<std::size_t>(r)];
  }

  bool clear(const Asked& a) const {
    return a.asked && a.result.status == planning::MotionStatus::Found &&
           a.result.blocking_set.none();
  }

  static Action action(ArmId r, ObjectId x, ActionKind kind, const ObjectSet& gone,
                       const Asked& a) {
    // The path was found with all of `gone` gone: the action waits for all of it.
    return Action{r, x, kind, gone, a.result.path};
  }

  /// One round: every non-target object that an arm in `arms` can now remove with nothing in
  /// the way goes (the arm with fewer removals in the round takes it; ties: lower index). The
  /// round's removals were all asked with the same gone set, so they are independent: they
  /// are paired into steps, one per arm. False when nothing can go.
  bool removeRound(ObjectSet& gone, const std::vector<ArmId>& arms, std::vector<Step>& steps) {
    std::vector<std::tuple<ObjectId, ArmId, std::size_t>> want;
    for (ObjectId x = 0; x < n_; ++x)
      if (!gone.test(x) && !targets_.test(x))
        for (ArmId r : arms) want.emplace_back(x, r, 0);
    ask(want, gone);
    std::array<std::vector<Action>, kNumArms> by_arm;
    ObjectSet removed;
    for (ObjectId x = 0; x < n_; ++x) {
      if (gone.test(x) || targets_.test(x)) continue;
      std::optional<ArmId> best;
      for (ArmId r : arms)
        if (clear(slot(0, x, r)) && (!best || by_arm[r].size() < by_arm[*best].size())) best = r;
      if (!best) continue;
      by_arm[*best].push_back(action(*best, x, ActionKind::Remove, gone, slot(0, x, *best)));
      removed.set(x);
    }
    if (removed.none()) return false;
    const std::size_t rows = std::max(by_arm[0].size(), by_arm[1].size());
    for (std::size_t i = 0; i < rows; ++i) {
      Step step;
      for (ArmId r = 0; r < kNumArms; ++r)
        if (i < by_arm[r].size()) step.actions[r] = by_arm[r][i];
      steps.push_back(std::move(step));
    }
    gone |= removed;
    return true;
  }

  /// With `gone` gone: one target's grasp, then (two targets) removals by the other arm until
  /// it can grasp the other target. Appends the steps and returns true when that succeeds.
  bool graspTargets(const ObjectSet& gone, std::vector<Step>& steps) {
    const std::size_t nt = problem_.targets.size();
    for (std::size_t first = 0; first < nt; ++first) {
      const ObjectId t = problem_.targets[first];
      for (ArmId r = 0; r < kNumArms; ++r) {
        if (assignedElsewhere(t, r)) continue;
        ask({{t, r, 1 + first}}, gone);
        if (!clear(slot(1 + first, t, r))) continue;
        std::vector<Step> tail(1);
        tail[0].actions[r] = action(r, t, ActionKind::Grasp, gone, slot(1 + first, t, r));
        if (nt == 1) return append(steps, tail);
        const std::size_t second = 1 - first;
        const ObjectId u = problem_.targets[second];
        const ArmId other = 1 - r;
        if (assignedElsewhere(u, other)) continue;
        ObjectSet later = gone;
        later.set(t);
        for (;;) {
          ask({{u, other, 1 + second}}, later);
          if (clear(slot(1 + second, u, other))) {
            Step s;
            s.actions[other] =
                action(other, u, ActionKind::Grasp, later, slot(1 + second, u, other));
            tail.push_back(std::move(s));
            return append(steps, tail);
          }
          if (!removeRound(later, {other}, tail)) break;
        }
      }
    }
    return false;
  }

  static bool append(std::vector<Step>& steps, std::vector<Step>& tail) {
    for (auto& s : tail) steps.push_back(std::move(s));
    return true;
  }

  planning::MotionPlanner& planner_;
  const TaskProblem& problem_;
  std::array<ArmStats, kNumArms>& stats_;
  ObjectSet targets_;
  int n_ = 0;
  std::vector<std::vector<Asked>> asked_;  ///< per target: its grasp answers per (object, arm)
  std::vector<Asked> removals_;            ///< per (object, arm)
  std::size_t queries_ = 0;
};

}  // namespace

RequeryResult requeryClosure(planning::MotionPlanner& planner, const TaskProblem& problem,
                             std::array<ArmStats, kNumArms>& stats) {
  return RequeryClosure(planner, problem, stats).run();
}

}  // namespace duet::task::detail
