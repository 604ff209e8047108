// The makespan objective's search over task plans (MakespanSearch): depth-first branch and
// bound over action sequences, each timed by schedulePlan.
#include "duet/execution/makespan_search.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstring>
#include <deque>
#include <functional>
#include <set>
#include <tuple>

#include "duet/execution/schedule.hpp"
#include "duet/execution/timing.hpp"

namespace duet::execution {
namespace {

constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t mix(std::uint64_t h, const void* data, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * kFnvPrime;
  return h;
}

std::uint64_t pathKey(const planning::ActionPath& path) {
  std::uint64_t h = 14695981039346656037ull;
  const std::uint64_t head[] = {
      static_cast<std::uint64_t>(path.arm), static_cast<std::uint64_t>(path.object),
      static_cast<std::uint64_t>(path.kind), path.grasp_index, path.release_index};
  h = mix(h, head, sizeof head);
  for (const JointVector& q : path.waypoints) h = mix(h, q.data(), sizeof(double) * q.size());
  return mix(h, path.tcp_T_object.matrix().data(), sizeof(double) * 16);
}

/// The set's bits as words, for the search's signatures.
void appendWords(const ObjectSet& set, std::vector<std::uint64_t>& out) {
  const ObjectSet mask(~0ull);
  for (std::size_t w = 0; w < kMaxObjects / 64; ++w)
    out.push_back(((set >> (64 * w)) & mask).to_ullong());
}

}  // namespace

std::size_t MakespanSearch::KeyHash::operator()(const Key& k) const {
  return std::hash<ObjectSet>()(k.gone) * 31u + static_cast<std::size_t>(k.object) * 2u +
         static_cast<std::size_t>(k.arm);
}

MakespanSearch::MakespanSearch(collision::CollisionWorld& world, planning::MotionPlanner& planner,
                               std::vector<ObjectId> targets, std::map<ObjectId, ArmId> assign,
                               const ExecutionSettings& settings)
    : world_(world),
      planner_(planner),
      targets_(std::move(targets)),
      assign_(std::move(assign)),
      settings_(settings) {
  for (ObjectId t : targets_) target_set_.set(static_cast<std::size_t>(t));
  // The closure of the targets' blocking sets with nothing gone, breadth first.
  std::deque<ObjectId> queue(targets_.begin(), targets_.end());
  ObjectSet queued = target_set_;
  while (!queue.empty()) {
    const ObjectId x = queue.front();
    queue.pop_front();
    objects_.push_back(x);
    ask({}, {x});
    for (ArmId r = 0; r < kNumArms; ++r) {
      const auto it = answers_.find(Key{r, x, {}});
      if (it == answers_.end() || !it->second.found) continue;
      for (ObjectId c : members(it->second.blocking_set))
        if (c < planner_.numObjects() && !queued.test(static_cast<std::size_t>(c))) {
          queued.set(static_cast<std::size_t>(c));
          queue.push_back(c);
        }
    }
  }
}

bool MakespanSearch::mayGrasp(ArmId arm, ObjectId target) const {
  const auto it = assign_.find(target);
  return it == assign_.end() || it->second == arm;
}

void MakespanSearch::ask(const ObjectSet& gone, const std::vector<ObjectId>& objects) {
  std::vector<planning::MotionQuery> queries;
  for (ObjectId x : objects) {
    if (gone.test(static_cast<std::size_t>(x))) continue;
    const bool target = target_set_.test(static_cast<std::size_t>(x));
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (target && !mayGrasp(r, x)) continue;
      if (answers_.count(Key{r, x, gone})) continue;
      if (gone.any()) {  // unreachable with nothing gone: unreachable with anything gone
        const auto empty = answers_.find(Key{r, x, {}});
        if (empty != answers_.end() && !empty->second.found) continue;
      }
      planning::MotionQuery q;
      q.arm = r;
      q.object = x;
      q.kind = target ? task::ActionKind::Grasp : task::ActionKind::Remove;
      q.gone = gone;
      q.avoid = target_set_;
      q.avoid.reset(static_cast<std::size_t>(x));
      queries.push_back(q);
    }
  }
  if (queries.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<planning::MotionResult> results = planner_.queryAll(queries);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const planning::MotionResult& r = results.at(i);
    task::ArmStats& s = stats_[queries[i].arm];
    ++s.queries;
    s.paths_computed += r.stats.paths_computed;
    s.total_time_s += r.stats.time_s > 0.0 ? r.stats.time_s : wall;
    s.collision_checks += r.stats.collision_checks;
    keep(Key{queries[i].arm, queries[i].object, gone}, r);
  }
}

MakespanSearch::Answer& MakespanSearch::keep(const Key& key, const planning::MotionResult& result) {
  Answer& a = answers_[key];
  a.found = result.status == planning::MotionStatus::Found;
  if (!a.found) return a;
  a.blocking_set = result.blocking_set & ~key.gone;
  a.blocking_set.reset(static_cast<std::size_t>(key.object));
  if (a.blocking_set.any() || !result.path) return a;
  task::Action action{key.arm,
                      key.object,
                      target_set_.test(static_cast<std::size_t>(key.object))
                          ? task::ActionKind::Grasp
                          : task::ActionKind::Remove,
                      {},
                      result.path};
  // The path may pass where gone objects stood: it waits for them. A hit that is not gone
  // (the certificate finding what the planner's answer did not) makes it unusable.
  const ObjectSet hits = pathHits(world_, action);
  if (!isSubset(hits, key.gone)) return a;
  action.blocking_set = hits;
  const robot::ArmModel& arm = world_.robot().arms[static_cast<std::size_t>(key.arm)];
  const ActionTiming timing = timeActionPath(*result.path, arm, settings_);
  a.usable = std::make_unique<CandidateAction>(
      CandidateAction{action, timing.duration, timing.grasp_t, pathKey(*result.path)});
  return a;
}

const CandidateAction* MakespanSearch::action(ArmId arm, ObjectId object, const ObjectSet& gone) {
  if (gone.test(static_cast<std::size_t>(object))) return nullptr;
  if (target_set_.test(static_cast<std::size_t>(object)) && !mayGrasp(arm, object)) return nullptr;
  auto it = answers_.find(Key{arm, object, gone});
  if (it == answers_.end()) {
    ask(gone, objects_);
    it = answers_.find(Key{arm, object, gone});
    if (it == answers_.end()) return nullptr;  // unreachable with nothing gone
  }
  return it->second.usable.get();
}

task::Plan MakespanSearch::plan(const std::vector<const CandidateAction*>& sequence) const {
  task::Plan p;
  p.status = task::PlanStatus::Solved;
  for (const CandidateAction* c : sequence) {
    const task::Action& a = c->action;
    bool join = false;
    if (!p.steps.empty()) {
      const task::Step& last = p.steps.back();
      const auto& other = last.actions[static_cast<std::size_t>(1 - a.arm)];
      join = !last.actions[static_cast<std::size_t>(a.arm)] && other &&
             !a.blocking_set.test(static_cast<std::size_t>(other->object)) &&
             !other->blocking_set.test(static_cast<std::size_t>(a.object));
    }
    if (!join) p.steps.emplace_back();
    p.steps.back().actions[static_cast<std::size_t>(a.arm)] = a;
  }
  return p;
}

std::optional<TimedPlan> MakespanSearch::time(const task::Plan& plan, double beat) const {
  return schedulePlan(world_, plan, settings_, beat,
                      [](const task::Action& a) { return a.blocking_set; });
}

MakespanSearch::Result MakespanSearch::search(double beat, std::size_t max_nodes) {
  Result result;
  double best = beat;
  std::vector<const CandidateAction*> sequence;
  // The chain bound: where each arm's chain ends, when each object is taken and by which arm.
  std::array<double, kNumArms> end{0.0, 0.0};
  std::vector<double> taken_t(kMaxObjects, 0.0);
  std::vector<ArmId> taken_by(kMaxObjects, -1);
  const auto chainEnd = [&](ArmId r, const CandidateAction& c) {
    double start = end[r];
    for (ObjectId o : members(c.action.blocking_set))
      if (taken_by[static_cast<std::size_t>(o)] == 1 - r)
        start = std::max(start, taken_t[static_cast<std::size_t>(o)]);
    return start;
  };
  std::array<std::vector<std::uint64_t>, kNumArms> keys;
  std::set<std::vector<std::uint64_t>> seen;
  const std::size_t num_targets = targets_.size();

  std::function<void(const ObjectSet&, unsigned)> visit = [&](const ObjectSet& gone,
                                                              unsigned finished) {
    ++result.nodes;
    if (isSubset(target_set_, gone)) {
      task::Plan p = plan(sequence);
      if (auto timed = time(p, best)) {
        best = timed->makespan;
        result.improved = true;
        result.plan = std::move(p);
        result.timed = std::move(*timed);
      }
      return;
    }
    std::size_t left = 0;
    for (ObjectId t : targets_) left += gone.test(static_cast<std::size_t>(t)) ? 0 : 1;
    const std::size_t idle = static_cast<std::size_t>(kNumArms - std::popcount(finished));
    if (left > idle || num_targets == 0) return;
    // Children, most promising first: the chain bound after it, then the action's own time.
    std::vector<std::tuple<double, double, ArmId, std::size_t, const CandidateAction*>> children;
    for (ArmId r = 0; r < kNumArms; ++r) {
      if (finished & (1u << r)) continue;
      for (std::size_t i = 0; i < objects_.size(); ++i) {
        const CandidateAction* c = action(r, objects_[i], gone);
        if (!c) continue;
        const double bound = std::max(chainEnd(r, *c) + c->duration, end[1 - r]);
        if (bound < best - 1e-9) children.emplace_back(bound, c->duration, r, i, c);
      }
    }
    std::sort(children.begin(), children.end());
    for (const auto& [bound, duration, r, i, c] : children) {
      if (bound >= best - 1e-9) continue;  // the best may have improved since
      if (result.nodes >= max_nodes) {
        result.cut = true;
        return;
      }
      const ObjectId x = objects_[i];
      ObjectSet next = gone;
      next.set(static_cast<std::size_t>(x));
      keys[r].push_back(c->key);
      std::vector<std::uint64_t> signature;
      appendWords(next, signature);
      for (ArmId a = 0; a < kNumArms; ++a) {
        signature.push_back(keys[a].size());
        signature.insert(signature.end(), keys[a].begin(), keys[a].end());
      }
      if (seen.insert(std::move(signature)).second) {
        sequence.push_back(c);
        const double before = end[r], start = chainEnd(r, *c);
        const auto ox = static_cast<std::size_t>(x);
        end[r] = start + duration;
        taken_t[ox] = start + c->grasp_t;
        taken_by[ox] = r;
        visit(next, target_set_.test(ox) ? finished | (1u << r) : finished);
        taken_by[ox] = -1;
        end[r] = before;
        sequence.pop_back();
      }
      keys[r].pop_back();
      if (result.cut) return;
    }
  };
  visit({}, 0);
  return result;
}

TimedPlan planMakespan(collision::CollisionWorld& world, planning::MotionPlanner& planner,
                       const std::vector<ObjectId>& targets,
                       const std::map<ObjectId, ArmId>& assign, const ExecutionSettings& settings,
                       task::Plan& plan) {
  TimedPlan timed = timePlan(world, plan, settings);
  MakespanSearch search(world, planner, targets, assign, settings);
  MakespanSearch::Result found = search.search(timed.makespan, settings.max_makespan_nodes);
  const double beat = found.improved ? found.timed.makespan : timed.makespan;
  if (auto scheduled = schedulePlan(world, plan, settings, beat)) {
    found.improved = false;
    timed = std::move(*scheduled);
  }
  for (ArmId r = 0; r < kNumArms; ++r) {
    const task::ArmStats& s = search.stats()[r];
    plan.stats[r].queries += s.queries;
    plan.stats[r].paths_computed += s.paths_computed;
    plan.stats[r].total_time_s += s.total_time_s;
    plan.stats[r].collision_checks += s.collision_checks;
  }
  if (!found.improved) return timed;
  plan.steps = std::move(found.plan.steps);
  plan.search = "makespan";
  return std::move(found.timed);
}

}  // namespace duet::execution
