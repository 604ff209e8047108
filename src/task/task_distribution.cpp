// taskDistribution (paper IV-C): the actions of SA paired into steps <R1, R2>.
#include "task_detail.hpp"

namespace duet::task {
namespace {

Action makeAction(const ManipulationTaskGraph& graph, ArmId arm, ObjectId object, ActionKind kind) {
  Action a;
  a.arm = arm;
  a.object = object;
  a.kind = kind;
  a.blocking_set = graph.answer(object, arm).blocking_set;
  a.path = graph.answer(object, arm).path;
  return a;
}

}  // namespace

// Alg. 1 l. 28: TS <- taskDistribution(G, SA) (IV-C).
DistributionResult taskDistribution(const ManipulationTaskGraph& graph,
                                    const std::vector<SequenceAction>& sa) {
  DistributionResult result;
  std::vector<SequenceAction> remaining = sa;
  std::array<bool, kNumArms> finished{};
  ObjectSet gone;
  auto ready = [&](const SequenceAction& a, ArmId r) {
    return a.arms[r] && isSubset(graph.answer(a.object, r).blocking_set, gone);
  };
  while (!remaining.empty()) {
    // Candidate actions per arm (indices into remaining; -1 = idle).
    std::array<std::vector<int>, kNumArms> options;
    for (ArmId r = 0; r < kNumArms; ++r) {
      options[r].push_back(-1);
      if (finished[r]) continue;
      for (std::size_t i = 0; i < remaining.size(); ++i)
        if (ready(remaining[i], r)) options[r].push_back(static_cast<int>(i));
    }
    static_assert(kNumArms == 2, "taskDistribution pairs actions for two arms");
    struct Score {
      int actions = -1, removals = 0, unlocked = 0;
      std::array<int, kNumArms> ids{};
    };
    auto better = [](const Score& a, const Score& b) {
      if (a.actions != b.actions) return a.actions > b.actions;
      if (a.removals != b.removals) return a.removals > b.removals;
      if (a.unlocked != b.unlocked) return a.unlocked > b.unlocked;
      return a.ids < b.ids;
    };
    auto unlocks = [&](ObjectId x) {
      int n = 0;
      for (const SequenceAction& y : remaining) {
        if (y.object == x) continue;
        for (ArmId r = 0; r < kNumArms; ++r)
          if (y.arms[r] && graph.answer(y.object, r).blocking_set.test(x)) {
            ++n;
            break;
          }
      }
      return n;
    };
    Score best;
    std::array<int, kNumArms> best_pair{-1, -1};
    for (int i : options[0]) {
      for (int j : options[1]) {
        if (i < 0 && j < 0) continue;
        if (i >= 0 && j >= 0 && remaining[i].object == remaining[j].object) continue;
        const std::array<int, kNumArms> pair{i, j};
        // A grasp ends its arm, which then holds its target where it lifted it, in the other
        // arm's way: a target is grasped in the last step (nothing left after it, so both
        // grasps run together, coordinated), or earlier only when a remaining action waits for
        // it. Every other remaining removal must stay possible for the other arm.
        bool valid = true;
        for (ArmId r = 0; r < kNumArms && valid; ++r) {
          if (pair[r] < 0 || remaining[pair[r]].kind != ActionKind::Grasp) continue;
          const ObjectId target = remaining[pair[r]].object;
          const ArmId h = 1 - r;
          const bool h_finishes =
              finished[h] || (pair[h] >= 0 && remaining[pair[h]].kind == ActionKind::Grasp);
          bool actions_left = false, awaited = false;
          for (std::size_t k = 0; k < remaining.size() && valid; ++k) {
            if (static_cast<int>(k) == pair[0] || static_cast<int>(k) == pair[1]) continue;
            const SequenceAction& other = remaining[k];
            actions_left = true;
            for (ArmId o = 0; o < kNumArms; ++o)
              if (other.arms[o] && graph.answer(other.object, o).blocking_set.test(target))
                awaited = true;
            if (other.kind != ActionKind::Remove) continue;
            if (h_finishes || !other.arms[h]) valid = false;
          }
          if (actions_left && !awaited) valid = false;
        }
        if (!valid) continue;
        Score s;
        s.actions = 0;
        for (ArmId r = 0; r < kNumArms; ++r) {
          if (pair[r] < 0) {
            s.ids[r] = static_cast<int>(kMaxObjects);
            continue;
          }
          const SequenceAction& a = remaining[pair[r]];
          ++s.actions;
          if (a.kind == ActionKind::Remove) {
            ++s.removals;
            s.unlocked += unlocks(a.object);
          }
          s.ids[r] = a.object;
        }
        if (better(s, best)) {
          best = s;
          best_pair = pair;
        }
      }
    }
    if (best.actions <= 0) {
      std::string left;
      for (const SequenceAction& a : remaining)
        left += (left.empty() ? "" : ", ") +
                std::string(a.kind == ActionKind::Grasp ? "grasp " : "remove ") +
                std::to_string(a.object);
      result.reason = "no action can run next (left: " + left + ")";
      return result;
    }
    Step step;
    ObjectSet done;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (best_pair[r] < 0) continue;
      const SequenceAction& a = remaining[best_pair[r]];
      step.actions[r] = makeAction(graph, r, a.object, a.kind);
      done.set(a.object);
      if (a.kind == ActionKind::Grasp) finished[r] = true;
    }
    std::vector<SequenceAction> rest;
    for (SequenceAction a : remaining) {
      if (done.test(a.object)) continue;
      for (ArmId r = 0; r < kNumArms; ++r)
        if (finished[r]) a.arms[r] = false;
      rest.push_back(a);
    }
    remaining = std::move(rest);
    gone |= done;
    result.steps.push_back(std::move(step));
  }
  result.ok = true;
  return result;
}

}  // namespace duet::task
