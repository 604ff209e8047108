// The exact search behind TaskSettings::optimal: Dijkstra over (objects gone, arms finished)
// with the lexicographic cost (actions, steps).
#include <deque>
#include <functional>
#include <queue>
#include <unordered_map>

#include "duet/core/error.hpp"
#include "task_detail.hpp"

namespace duet::task::detail {
namespace {

struct SearchState {
  ObjectSet gone;
  unsigned finished = 0;  ///< bit r: arm r has grasped its target
  bool operator==(const SearchState& o) const { return finished == o.finished && gone == o.gone; }
};

struct StateHash {
  std::size_t operator()(const SearchState& s) const {
    return std::hash<ObjectSet>()(s.gone) * 31u + s.finished;
  }
};

struct SearchNode {
  SearchState state;
  int actions = 0;
  int steps = 0;
  int parent = -1;
  std::array<ObjectId, kNumArms> step{-1, -1};  ///< what each arm did to get here (-1: idle)
};

using Answers = std::map<ObjectId, std::array<ArcAnswer, kNumArms>>;

struct SearchResult {
  bool found = false;
  bool cut = false;  ///< stopped at max_states
  std::vector<std::array<ObjectId, kNumArms>> steps;
  std::size_t states = 0;
};

SearchResult search(const Answers& answers, const std::vector<ObjectId>& objects,
                    const ObjectSet& targets, std::size_t max_states) {
  SearchResult result;
  std::vector<SearchNode> nodes;
  std::unordered_map<SearchState, int, StateHash> index;
  using Entry = std::tuple<int, int, int>;  // actions, steps, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  nodes.push_back(SearchNode{});
  index[nodes[0].state] = 0;
  open.emplace(0, 0, 0);
  while (!open.empty()) {
    const auto [actions, steps, id] = open.top();
    open.pop();
    if (actions != nodes[id].actions || steps != nodes[id].steps) continue;  // stale
    const SearchState state = nodes[id].state;
    if (isSubset(targets, state.gone)) {
      for (int n = id; nodes[n].parent >= 0; n = nodes[n].parent)
        result.steps.insert(result.steps.begin(), nodes[n].step);
      result.found = true;
      break;
    }
    std::array<std::vector<ObjectId>, kNumArms> options;
    for (ArmId r = 0; r < kNumArms; ++r) {
      options[r].push_back(-1);
      if (state.finished & (1u << r)) continue;
      for (ObjectId x : objects) {
        if (state.gone.test(x)) continue;
        const ArcAnswer& a = answers.at(x)[r];
        if (a.reachable && isSubset(a.blocking_set, state.gone)) options[r].push_back(x);
      }
    }
    for (ObjectId x0 : options[0]) {
      for (ObjectId x1 : options[1]) {
        if (x0 < 0 && x1 < 0) continue;
        if (x0 == x1) continue;
        SearchState next = state;
        const std::array<ObjectId, kNumArms> pair{x0, x1};
        int n_actions = 0;
        for (ArmId r = 0; r < kNumArms; ++r) {
          if (pair[r] < 0) continue;
          ++n_actions;
          next.gone.set(pair[r]);
          if (targets.test(pair[r])) next.finished |= 1u << r;
        }
        const int a = actions + n_actions, s = steps + 1;
        auto [it, inserted] = index.try_emplace(next, static_cast<int>(nodes.size()));
        if (inserted) {
          if (nodes.size() >= max_states) {
            result.cut = true;
            result.states = nodes.size();
            return result;
          }
          nodes.push_back(SearchNode{next, a, s, id, pair});
        } else {
          SearchNode& n = nodes[it->second];
          if (std::make_pair(a, s) >= std::make_pair(n.actions, n.steps)) continue;
          n.actions = a;
          n.steps = s;
          n.parent = id;
          n.step = pair;
        }
        open.emplace(a, s, it->second);
      }
    }
  }
  result.states = nodes.size();
  return result;
}

std::string noSolutionReason(const planning::MotionPlanner& planner,
                             const ManipulationTaskGraph& graph, const Answers& answers,
                             const std::vector<ObjectId>& order, const TaskProblem& problem,
                             std::size_t states, std::size_t max_states) {
  for (ObjectId t : problem.targets)
    if (graph.dead(t) && unreachableByEveryArm(graph.node(t)))
      return planner.objectName(t) + ": " + describeNullArcs(graph.node(t));
  for (ObjectId t : problem.targets) {
    ObjectSet single;
    single.set(t);
    if (!search(answers, order, single, max_states).found)
      return planner.objectName(t) + ": no sequence of removals clears it (exact search over " +
             std::to_string(states) + " states)";
  }
  return "no plan grasps every target: each alone has one, but not together (exact search "
         "over " +
         std::to_string(states) + " states)";
}

}  // namespace

Plan planOptimal(planning::MotionPlanner& planner, const TaskProblem& problem,
                 const TaskSettings& settings, const ManipulationTaskGraph* known) {
  Plan plan;
  plan.search = "exact";
  // Query every (object, arm) in the closure of the targets' blocking sets.
  Answers answers;
  std::vector<ObjectId> order;
  std::deque<ObjectId> queue(problem.targets.begin(), problem.targets.end());
  ObjectSet queued;
  for (ObjectId t : problem.targets) queued.set(t);
  while (!queue.empty()) {
    const ObjectId x = queue.front();
    queue.pop_front();
    order.push_back(x);
    if (known && known->contains(x) && known->explored(x)) {
      for (ArmId r = 0; r < kNumArms; ++r) answers[x][r] = known->answer(x, r);
    } else {
      answers[x] = queryObject(planner, problem, x, plan.stats);
    }
    for (const ArcAnswer& a : answers[x]) {
      if (!a.reachable) continue;
      for (ObjectId c : members(a.blocking_set)) {
        DUET_THROW_UNLESS(c < planner.numObjects(), "planner answered an out-of-range object");
        if (!queued.test(c)) {
          queued.set(c);
          queue.push_back(c);
        }
      }
    }
  }
  ManipulationTaskGraph graph = makeGraph(planner, problem);
  for (ObjectId x : order) {
    graph.addNode(x);
    graph.expand(x, answers.at(x));
  }
  plan.graph = graph.nodes();

  ObjectSet targets;
  for (ObjectId t : problem.targets) targets.set(t);
  const SearchResult found = search(answers, order, targets, settings.max_optimal_states);
  if (!found.found) {
    plan.status = PlanStatus::NoSolution;
    if (found.cut) {
      plan.proven = false;
      plan.reason = "no plan found within the exact search's budget (not proven: it stopped at " +
                    std::to_string(settings.max_optimal_states) + " states, " +
                    std::to_string(order.size()) + " objects in the targets' closure)";
      return plan;
    }
    plan.reason = noSolutionReason(planner, graph, answers, order, problem, found.states,
                                   settings.max_optimal_states);
    const std::string note = unprovenAnswer(graph, planner);
    if (!note.empty()) {
      plan.proven = false;
      plan.reason += " (not proven: " + note + ")";
    }
    return plan;
  }
  for (const auto& pair : found.steps) {
    Step step;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (pair[r] < 0) continue;
      Action a;
      a.arm = r;
      a.object = pair[r];
      a.kind = targets.test(pair[r]) ? ActionKind::Grasp : ActionKind::Remove;
      a.blocking_set = answers.at(pair[r])[r].blocking_set;
      a.path = answers.at(pair[r])[r].path;
      step.actions[r] = a;
    }
    plan.steps.push_back(std::move(step));
  }
  plan.status = PlanStatus::Solved;
  return plan;
}

}  // namespace duet::task::detail
