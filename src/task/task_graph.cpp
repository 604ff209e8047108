#include "duet/task/task_graph.hpp"

#include <algorithm>
#include <deque>
#include <limits>

#include "duet/core/error.hpp"

namespace duet::task {

const char* stateLetter(RobotState state) {
  switch (state) {
    case RobotState::Empty:
      return "E";
    case RobotState::Null:
      return "N";
    case RobotState::Free:
      return "F";
    case RobotState::Blocked:
      return "B";
  }
  return "?";
}

ManipulationTaskGraph::ManipulationTaskGraph(const std::vector<ObjectId>& targets, NameFn name)
    : targets_(targets), name_(std::move(name)) {
  if (!name_) name_ = [](ObjectId o) { return std::string("#").append(std::to_string(o)); };
  for (ObjectId t : targets) {
    DUET_THROW_UNLESS(!contains(t), "task graph: target " + std::to_string(t) + " given twice");
    addNode(t);
    entries_.back().node.is_target = true;
  }
  recompute();
}

void ManipulationTaskGraph::addNode(ObjectId object) {
  DUET_THROW_UNLESS(object >= 0 && static_cast<std::size_t>(object) < kMaxObjects,
                    "task graph: object id out of range");
  if (contains(object)) return;
  Entry e;
  e.node.object = object;
  e.node.state.fill(RobotState::Empty);
  index_[object] = entries_.size();
  entries_.push_back(std::move(e));
}

ManipulationTaskGraph::Entry& ManipulationTaskGraph::entry(ObjectId object) {
  auto it = index_.find(object);
  DUET_THROW_UNLESS(it != index_.end(), "task graph: no node for object " + std::to_string(object));
  return entries_[it->second];
}

const ManipulationTaskGraph::Entry& ManipulationTaskGraph::entry(ObjectId object) const {
  auto it = index_.find(object);
  DUET_THROW_UNLESS(it != index_.end(), "task graph: no node for object " + std::to_string(object));
  return entries_[it->second];
}

const GraphNode& ManipulationTaskGraph::node(ObjectId object) const { return entry(object).node; }
bool ManipulationTaskGraph::explored(ObjectId object) const { return entry(object).explored; }
const ArcAnswer& ManipulationTaskGraph::answer(ObjectId object, ArmId arm) const {
  return entry(object).answers.at(arm);
}

bool ManipulationTaskGraph::dead(ObjectId object) const {
  const Entry& e = entry(object);
  if (!e.explored) return false;
  return std::all_of(e.node.state.begin(), e.node.state.end(),
                     [](RobotState s) { return s == RobotState::Null; });
}

bool ManipulationTaskGraph::reaches(ObjectId ancestor, ObjectId object) const {
  if (ancestor == object) return true;
  if (!contains(ancestor)) return false;
  ObjectSet seen;
  std::vector<ObjectId> stack{ancestor};
  seen.set(ancestor);
  while (!stack.empty()) {
    const ObjectId u = stack.back();
    stack.pop_back();
    const GraphNode& n = node(u);
    for (int r = 0; r < kNumArms; ++r) {
      if (n.state[r] != RobotState::Blocked) continue;
      for (ObjectId c : members(n.blocking_set[r])) {
        if (c == object) return true;
        if (!seen.test(c) && contains(c)) {
          seen.set(c);
          stack.push_back(c);
        }
      }
    }
  }
  return false;
}

void ManipulationTaskGraph::expand(ObjectId object,
                                   const std::array<ArcAnswer, kNumArms>& answers) {
  DUET_THROW_UNLESS(!entry(object).explored,
                    "task graph: object " + std::to_string(object) + " expanded twice");
  std::array<RobotState, kNumArms> states{};
  std::array<std::string, kNumArms> reasons;
  for (int r = 0; r < kNumArms; ++r) {
    const ArcAnswer& a = answers[r];
    if (!a.reachable) {
      states[r] = RobotState::Null;
      reasons[r] = a.reason.empty() ? "unreachable" : a.reason;
    } else if (a.blocking_set.none()) {
      states[r] = RobotState::Free;
    } else {
      states[r] = RobotState::Blocked;
      // Alg. 1 l. 11-12, loop detection (IV-C): an object that must go first but already
      // precedes `object`.
      for (ObjectId c : members(a.blocking_set)) {
        if (c == object || (contains(c) && reaches(c, object))) {
          states[r] = RobotState::Null;
          reasons[r] = "loop via " + name_(c);
          break;
        }
      }
    }
  }
  // Alg. 1 l. 10, 14-15: each obstacle not yet in G is added as a child.
  for (int r = 0; r < kNumArms; ++r) {
    if (states[r] != RobotState::Blocked) continue;
    for (ObjectId c : members(answers[r].blocking_set)) addNode(c);
  }
  Entry& e = entry(object);  // addNode may have moved the entries
  e.explored = true;
  e.answers = answers;
  for (int r = 0; r < kNumArms; ++r) {
    e.node.state[r] = states[r];
    e.node.blocking_set[r] = answers[r].reachable ? answers[r].blocking_set : ObjectSet{};
    e.node.null_reason[r] = reasons[r];
  }
  // Alg. 1 l. 22-23: a node Null for every robot updates its parents; l. 13, 16: the
  // properties (roots, root costs, local costs) of every node.
  propagateNull();
  recompute();
}

void ManipulationTaskGraph::propagateNull() {
  bool changed = true;
  while (changed) {
    changed = false;
    for (Entry& e : entries_) {
      for (int r = 0; r < kNumArms; ++r) {
        if (e.node.state[r] != RobotState::Blocked) continue;
        for (ObjectId c : members(e.node.blocking_set[r])) {
          if (contains(c) && dead(c)) {
            e.node.state[r] = RobotState::Null;
            e.node.null_reason[r] = "needs " + name_(c) + ", which no arm can take";
            changed = true;
            break;
          }
        }
      }
    }
  }
}

void ManipulationTaskGraph::recompute() {
  for (Entry& e : entries_) {
    e.node.parents.clear();
    e.node.roots.clear();
    e.node.root_cost.clear();
    e.node.local_cost.fill(std::numeric_limits<int>::max());
  }
  for (const Entry& e : entries_) {
    for (int r = 0; r < kNumArms; ++r) {
      if (e.node.state[r] != RobotState::Blocked) continue;
      const int size = static_cast<int>(e.node.blocking_set[r].count());
      for (ObjectId c : members(e.node.blocking_set[r])) {
        GraphNode& child = entry(c).node;
        if (std::find(child.parents.begin(), child.parents.end(), e.node.object) ==
            child.parents.end())
          child.parents.push_back(e.node.object);
        child.local_cost[r] = std::min(child.local_cost[r], size - 1);
      }
    }
  }
  for (Entry& e : entries_) {
    std::sort(e.node.parents.begin(), e.node.parents.end());
    for (int& c : e.node.local_cost)
      if (c == std::numeric_limits<int>::max()) c = 0;
  }
  // Root costs: shortest chains over the live DAG (label correcting; graphs are small).
  for (ObjectId root : targets_) {
    std::map<ObjectId, int> cost{{root, 0}};
    std::deque<ObjectId> queue{root};
    while (!queue.empty()) {
      const ObjectId u = queue.front();
      queue.pop_front();
      const GraphNode& n = node(u);
      for (int r = 0; r < kNumArms; ++r) {
        if (n.state[r] != RobotState::Blocked) continue;
        const int next = cost[u] + static_cast<int>(n.blocking_set[r].count());
        for (ObjectId c : members(n.blocking_set[r])) {
          auto it = cost.find(c);
          if (it == cost.end() || next < it->second) {
            cost[c] = next;
            queue.push_back(c);
          }
        }
      }
    }
    for (const auto& [object, c] : cost) {
      GraphNode& n = entry(object).node;
      n.roots.push_back(root);
      n.root_cost[root] = c;
    }
  }
}

std::optional<ObjectId> ManipulationTaskGraph::nextUnexplored(ObjectId root) const {
  std::optional<ObjectId> best;
  int best_cost = std::numeric_limits<int>::max();
  for (const Entry& e : entries_) {
    if (e.explored) continue;
    auto it = e.node.root_cost.find(root);
    if (it == e.node.root_cost.end()) continue;
    if (it->second < best_cost || (it->second == best_cost && e.node.object < *best)) {
      best = e.node.object;
      best_cost = it->second;
    }
  }
  return best;
}

std::vector<ObjectId> ManipulationTaskGraph::objects() const {
  std::vector<ObjectId> out;
  for (const Entry& e : entries_) out.push_back(e.node.object);
  return out;
}

std::vector<GraphNode> ManipulationTaskGraph::nodes() const {
  std::vector<GraphNode> out;
  for (const Entry& e : entries_) out.push_back(e.node);
  return out;
}

}  // namespace duet::task
