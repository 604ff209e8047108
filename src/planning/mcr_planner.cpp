// McrPlanner's interface: construction, preparation, the budget, and queryAll's one thread per
// arm. The planner's parts: mcr_roadmap.cpp, mcr_layered_graph.cpp, mcr_query.cpp.
#include "duet/planning/mcr_planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "duet/core/error.hpp"
#include "mcr_impl.hpp"

namespace duet::planning {

McrPlanner::McrPlanner(const PlannerSettings& settings, PlanningWorld& world)
    : impl_(std::make_unique<Impl>(settings, world)) {}

McrPlanner::McrPlanner(const PlannerSettings& settings, std::unique_ptr<PlanningWorld> world)
    : owned_(std::move(world)), impl_(std::make_unique<Impl>(settings, *owned_)) {}

McrPlanner::~McrPlanner() = default;

int McrPlanner::numObjects() const { return impl_->world.numObjects(); }
std::string McrPlanner::objectName(ObjectId object) const {
  return impl_->world.objectName(object);
}
void McrPlanner::prepare(ArmId arm) {
  auto& rm = impl_->roadmap(arm);
  for (ObjectId o = 0; o < impl_->world.numObjects(); ++o) impl_->objectCache(arm, o, rm);
  impl_->ensureDropHome(arm, rm);
}
bool McrPlanner::expand() {
  bool grown = false;
  for (ArmId arm = 0; arm < kNumArms; ++arm) grown = impl_->grow(arm) || grown;
  return grown;
}
std::string McrPlanner::budgetNote() const {
  std::size_t most = 0;
  for (const auto& rm : impl_->roadmaps) most = std::max(most, rm.q.size());
  return "mcr roadmaps of up to " + std::to_string(most) + " vertices per arm, budget " +
         std::to_string(impl_->budgetVertices()) + " (--budget)";
}
RoadmapStats McrPlanner::roadmapStats(ArmId arm) const {
  const auto& rm = impl_->roadmaps.at(static_cast<std::size_t>(arm));
  RoadmapStats s = rm.stats;
  s.vertices = rm.q.size();
  s.edges = rm.edges.size();
  return s;
}

MotionResult McrPlanner::query(const MotionQuery& query) { return impl_->query(query); }

std::vector<MotionResult> McrPlanner::queryAll(const std::vector<MotionQuery>& queries) {
  std::vector<MotionResult> out(queries.size());
  std::array<std::vector<std::size_t>, kNumArms> by_arm;
  int arms_used = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const ArmId arm = queries[i].arm;
    DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "mcr: arm index " + std::to_string(arm));
    if (by_arm[static_cast<std::size_t>(arm)].empty()) ++arms_used;
    by_arm[static_cast<std::size_t>(arm)].push_back(i);
  }
  if (arms_used < 2 || impl_->settings.threads < 2 || !impl_->world.concurrentArms()) {
    for (std::size_t i = 0; i < queries.size(); ++i) out[i] = impl_->query(queries[i]);
    return out;
  }
  // One thread per arm (this one takes arm 0); the first error in query order is rethrown. An
  // error stops the other arm before any later query (earlier ones still run: one of them may
  // fail first in query order, and that is the error reported).
  std::array<std::exception_ptr, kNumArms> errors;
  std::array<std::size_t, kNumArms> failed_at;
  failed_at.fill(queries.size());
  std::atomic<std::size_t> first_failure{queries.size()};
  const auto run = [&](std::size_t arm) {
    for (std::size_t i : by_arm[arm]) {
      if (i > first_failure.load()) return;
      try {
        out[i] = impl_->query(queries[i]);
      } catch (...) {
        errors[arm] = std::current_exception();
        failed_at[arm] = i;
        std::size_t seen = first_failure.load();
        while (i < seen && !first_failure.compare_exchange_weak(seen, i)) {
        }
        return;
      }
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t arm = 1; arm < kNumArms; ++arm)
    if (!by_arm[arm].empty()) workers.emplace_back(run, arm);
  run(0);
  for (auto& w : workers) w.join();
  std::size_t first = 0;
  for (std::size_t arm = 1; arm < kNumArms; ++arm)
    if (failed_at[arm] < failed_at[first]) first = arm;
  if (errors[first]) std::rethrow_exception(errors[first]);
  return out;
}

}  // namespace duet::planning
