#include "duet/planning/rrtconnect_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <tuple>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../planning/action_tools.hpp"
#include "duet/core/error.hpp"

namespace duet::planning {
namespace {

/// OMPL's global RNG can be seeded only before the first RNG exists: once per process.
void seedOmplOnce(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // strict-mode failures are expected
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));
  });
}

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  return h;
}

/// Uniform sampler with its own seeded generator: RRT-Connect's only source of randomness
/// (with linear nearest neighbours), so each call is reproducible on its own.
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), gen_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const auto& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t j = 0; j < b.low.size(); ++j)
      s->values[j] = b.low[j] + (b.high[j] - b.low[j]) * uniform01(gen_);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const auto& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t j = 0; j < b.low.size(); ++j)
      s->values[j] =
          std::clamp(n->values[j] + distance * (2.0 * uniform01(gen_) - 1.0), b.low[j], b.high[j]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    sampleUniformNear(state, mean, stddev);
  }

 private:
  std::mt19937_64 gen_;
};

JointVector toJoints(const ob::State* state, int dof) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  JointVector q(dof);
  for (int j = 0; j < dof; ++j) q[j] = s->values[j];
  return q;
}

/// What invalidates a state or motion in one RRT-Connect call.
struct Validity {
  PlanningWorld* world;
  ArmId arm;
  const collision::Attachment* attached;
  ObjectSet keep;
  bool strict;  // removable objects (within keep) invalidate too
  double resolution;
  int dof;
  ObjectSet forbidden;  // removable objects that invalidate always (the action's own, before it)
  bool ok(const collision::CheckResult& r) const {
    return !r.fixed_collision && (r.hits & forbidden).none() && (!strict || (r.hits & keep).none());
  }
};

class StateChecker final : public ob::StateValidityChecker {
 public:
  StateChecker(const ob::SpaceInformationPtr& si, const Validity& v)
      : ob::StateValidityChecker(si), v_(v) {}
  bool isValid(const ob::State* state) const override {
    return v_.ok(v_.world->checkState({v_.arm, toJoints(state, v_.dof), v_.attached}));
  }

 private:
  Validity v_;
};

class MotionChecker final : public ob::MotionValidator {
 public:
  MotionChecker(const ob::SpaceInformationPtr& si, const Validity& v)
      : ob::MotionValidator(si), v_(v) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = v_.ok(v_.world->checkMotion(
        {v_.arm, toJoints(s1, v_.dof), toJoints(s2, v_.dof), v_.attached}, v_.resolution));
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const JointVector a = toJoints(s1, v_.dof), b = toJoints(s2, v_.dof);
    const double span = (b - a).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(span / v_.resolution)));
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      if (!v_.ok(v_.world->checkState({v_.arm, a + (b - a) * t, v_.attached}))) {
        last_valid.second = static_cast<double>(i - 1) / steps;
        if (last_valid.first)
          si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        invalid_++;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  Validity v_;
};

/// A planned polyline with the labels (within keep) of its segments.
struct Segment {
  std::vector<JointVector> points;
  std::vector<ObjectSet> labels;
  ObjectSet set() const {
    ObjectSet s;
    for (const auto& l : labels) s |= l;
    return s;
  }
};

/// One RRT-Connect call from a to b; nullopt when it finds nothing within the budget.
std::optional<std::vector<JointVector>> rrtPath(const PlannerSettings& settings,
                                                PlanningWorld& world, ArmId arm,
                                                const JointVector& a, const JointVector& b,
                                                const Validity& v, int iterations,
                                                std::uint64_t seed, MotionStats& stats) {
  // An invalid start or goal would make RRT-Connect wait for a valid goal sample (OMPL sleeps
  // between attempts): answer at once.
  if (!v.ok(world.checkState({arm, a, v.attached})) ||
      !v.ok(world.checkState({arm, b, v.attached})))
    return std::nullopt;
  const int dof = world.dof(arm);
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  // The joint limits, intersected with home +- sample_half_range (as the mcr roadmap), widened
  // to hold the start and goal.
  const JointVector lo = world.lowerLimits(arm), hi = world.upperLimits(arm),
                    home = world.home(arm);
  for (int j = 0; j < dof; ++j) {
    const double l = std::min({std::max(lo[j], home[j] - settings.sample_half_range), a[j], b[j]});
    const double h = std::max({std::min(hi[j], home[j] + settings.sample_half_range), a[j], b[j]});
    bounds.setLow(static_cast<unsigned>(j), l);
    bounds.setHigh(static_cast<unsigned>(j), h);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<StateChecker>(si, v));
  si->setMotionValidator(std::make_shared<MotionChecker>(si, v));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int j = 0; j < dof; ++j) {
    start[static_cast<unsigned>(j)] = a[j];
    goal[static_cast<unsigned>(j)] = b[j];
  }
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  if (settings.rrt_range > 0.0) planner->setRange(settings.rrt_range);
  planner->setProblemDefinition(pdef);
  int count = 0;
  const auto t0 = Clock::now();
  const double limit = settings.rrt_time_limit_s;
  const ob::PlannerTerminationCondition ptc([&] {
    return ++count > iterations ||
           (limit > 0.0 && std::chrono::duration<double>(Clock::now() - t0).count() > limit);
  });
  ++stats.paths_computed;
  const ob::PlannerStatus status = planner->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<JointVector> out;
  for (std::size_t i = 0; i < path->getStateCount(); ++i)
    out.push_back(toJoints(path->getState(i), dof));
  out.front() = a;
  out.back() = b;
  return out;
}

}  // namespace

struct RrtConnectPlanner::Impl {
  PlannerSettings settings;
  PlanningWorld& world;
  std::array<std::vector<std::optional<std::vector<detail::Candidate>>>, kNumArms> candidates;

  Impl(const PlannerSettings& s, PlanningWorld& w) : settings(s), world(w) {
    for (auto& c : candidates) c.resize(static_cast<std::size_t>(w.numObjects()));
  }

  const std::vector<detail::Candidate>& candidatesOf(ArmId arm, ObjectId object) {
    auto& slot = candidates.at(static_cast<std::size_t>(arm)).at(static_cast<std::size_t>(object));
    if (!slot) slot = detail::prepareCandidates(world, arm, object);
    return *slot;
  }

  std::optional<std::vector<JointVector>> rrt(ArmId arm, const JointVector& a, const JointVector& b,
                                              const Validity& v, int iterations, std::uint64_t seed,
                                              MotionStats& stats) {
    return rrtPath(settings, world, arm, a, b, v, iterations, seed, stats);
  }

  /// Plans a -> b strictly, then relaxed; labels collected at the resolution.
  std::optional<Segment> plan(ArmId arm, const JointVector& a, const JointVector& b,
                              const collision::Attachment* att, const ObjectSet& keep,
                              std::uint64_t seed, MotionStats& stats,
                              const ObjectSet& forbidden = {}) {
    Validity v{&world, arm, att, keep, true, settings.resolution, world.dof(arm), forbidden};
    auto pts = rrt(arm, a, b, v, settings.rrt_strict_iterations, mix(seed, 1), stats);
    if (!pts) {
      v.strict = false;
      pts = rrt(arm, a, b, v, settings.rrt_relaxed_iterations, mix(seed, 2), stats);
    }
    if (!pts) return std::nullopt;
    Segment s;
    s.points = std::move(*pts);
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
      const auto r =
          world.checkMotion({arm, s.points[i], s.points[i + 1], att}, settings.resolution);
      if (r.fixed_collision || (r.hits & forbidden).any())
        return std::nullopt;  // cannot happen: motions were validated
      s.labels.push_back(r.hits & keep);
    }
    return s;
  }

  MotionResult query(const MotionQuery& q);
};

RrtConnectPlanner::RrtConnectPlanner(const PlannerSettings& settings, PlanningWorld& world)
    : impl_((seedOmplOnce(settings.seed), std::make_unique<Impl>(settings, world))) {}
RrtConnectPlanner::RrtConnectPlanner(const PlannerSettings& settings,
                                     std::unique_ptr<PlanningWorld> world)
    : owned_(std::move(world)),
      impl_((seedOmplOnce(settings.seed), std::make_unique<Impl>(settings, *owned_))) {}
RrtConnectPlanner::~RrtConnectPlanner() = default;
int RrtConnectPlanner::numObjects() const { return impl_->world.numObjects(); }
std::string RrtConnectPlanner::objectName(ObjectId object) const {
  return impl_->world.objectName(object);
}
MotionResult RrtConnectPlanner::query(const MotionQuery& query) { return impl_->query(query); }
void RrtConnectPlanner::prepare(ArmId arm) {
  for (ObjectId o = 0; o < impl_->world.numObjects(); ++o) impl_->candidatesOf(arm, o);
}

MotionResult RrtConnectPlanner::Impl::query(const MotionQuery& q) {
  DUET_THROW_UNLESS(q.arm >= 0 && q.arm < kNumArms,
                    "rrtconnect: arm index " + std::to_string(q.arm));
  const detail::QueryMeter finish(world, q.arm);
  MotionResult result;
  DUET_THROW_UNLESS(q.object >= 0 && q.object < world.numObjects(),
                    "rrtconnect: object index " + std::to_string(q.object) + " out of range");
  const auto& cands = candidatesOf(q.arm, q.object);
  if (cands.empty()) {
    result.reason = "no reachable grasp";
    return finish(result);
  }
  const ObjectSet keep = detail::keepMask(q.object, q.gone);
  // Before the grasp the object is an obstacle: the motions there look at it and must miss it.
  const ObjectSet own = detail::ownObject(q.object), keep_before = keep | own;
  const JointVector home = world.home(q.arm), drop = world.drop(q.arm);
  const std::uint64_t qseed = mix(mix(mix(settings.seed, static_cast<std::uint64_t>(q.arm)),
                                      static_cast<std::uint64_t>(q.object)),
                                  static_cast<std::uint64_t>(q.kind));
  std::optional<Segment> back;  // drop -> home, planned once per query (again if uncertified)
  bool back_tried = false;
  int back_attempt = 0;
  std::uint64_t& cert_checks = result.stats.certification_checks;
  int uncertified = 0;  // candidates whose path certification found a fixed collision

  std::shared_ptr<ActionPath> best;
  ObjectSet best_set;
  double best_len = std::numeric_limits<double>::infinity();
  for (std::size_t ci = 0; ci < cands.size(); ++ci) {
    const auto& c = cands[ci];
    const auto& g = c.grasp;
    const auto approach = world.checkMotion({q.arm, g.pregrasp, g.grasp}, settings.resolution);
    const auto lifting =
        world.checkMotion({q.arm, g.grasp, g.lift, &c.lifting}, settings.resolution);
    if (approach.fixed_collision || (approach.hits & own).any() || lifting.fixed_collision)
      continue;
    // A path that fails certification is planned once more with other seeds.
    for (int attempt = 0; attempt < 2; ++attempt) {
      const std::uint64_t cseed = mix(mix(qseed, ci), static_cast<std::uint64_t>(attempt));
      auto to_pre = plan(q.arm, home, g.pregrasp, nullptr, keep, mix(cseed, 10), result.stats, own);
      if (!to_pre) break;
      // Remove: lift -> drop carrying, then drop -> home. Grasp: lift -> home carrying (the
      // target is held at home).
      const bool removal = q.kind == ActionKind::Remove;
      auto carry = plan(q.arm, g.lift, removal ? drop : home, &c.attachment, keep, mix(cseed, 20),
                        result.stats);
      if (!carry) break;
      if (removal && !back_tried) {
        back = plan(q.arm, drop, home, nullptr, keep,
                    mix(mix(qseed, 30), static_cast<std::uint64_t>(back_attempt)), result.stats);
        back_tried = true;
      }
      if (removal && !back) break;
      std::optional<Segment> back_used;
      if (removal) back_used = back;
      ObjectSet set = to_pre->set() | (approach.hits & keep) | (lifting.hits & keep) | carry->set();
      if (back_used) set |= back_used->set();
      if (settings.shortcut) {
        detail::shortcut(world, q.arm, to_pre->points, to_pre->labels, nullptr, set, keep_before,
                         settings.resolution);
        detail::shortcut(world, q.arm, carry->points, carry->labels, &c.attachment, set, keep,
                         settings.resolution);
        if (back_used)
          detail::shortcut(world, q.arm, back_used->points, back_used->labels, nullptr, set, keep,
                           settings.resolution);
      }
      auto path = std::make_shared<ActionPath>();
      path->arm = q.arm;
      path->object = q.object;
      path->kind = q.kind;
      path->tcp_T_object = c.attachment.tcp_T_object;
      path->waypoints = to_pre->points;
      path->waypoints.push_back(g.grasp);
      path->grasp_index = path->waypoints.size() - 1;
      path->waypoints.push_back(g.lift);
      path->waypoints.insert(path->waypoints.end(), carry->points.begin() + 1, carry->points.end());
      std::size_t back_from = path->waypoints.size();
      if (back_used) {
        path->release_index = path->waypoints.size() - 1;
        back_from = path->release_index;
        path->waypoints.insert(path->waypoints.end(), back_used->points.begin() + 1,
                               back_used->points.end());
      } else {
        path->release_index = path->waypoints.size();
      }
      // Certification of the final path: its blocking set is exactly what it hits.
      bool fixed = false, back_fixed = false;
      set.reset();
      for (std::size_t i = 0; i + 1 < path->waypoints.size() && !fixed; ++i) {
        const bool before = i < path->grasp_index;
        const collision::Attachment* att = !path->carriedOn(i)      ? nullptr
                                           : i == path->grasp_index ? &c.lifting
                                                                    : &c.attachment;
        const auto r = detail::certify(world,
                                       {q.arm, path->waypoints[i], path->waypoints[i + 1], att,
                                        true, before ? ~keep_before : ~keep},
                                       cert_checks);
        if (r.fixed_collision || (before && (r.hits & own).any())) {
          fixed = true;
          back_fixed = i >= back_from;
        }
        set |= r.hits & keep;
      }
      if (fixed) {
        ++uncertified;
        if (back_fixed) {  // plan drop -> home again for the next attempt
          back_tried = false;
          ++back_attempt;
        }
        continue;
      }
      const double len = detail::pathLength(path->waypoints);
      // Fewest objects, then fewest the caller would rather keep (targets), then shortest.
      const auto rank = [&](const ObjectSet& x, double l) {
        return std::make_tuple(x.count(), (x & q.avoid).count(), l);
      };
      if (!best || rank(set, len) < rank(best_set, best_len)) {
        best = path;
        best_set = set;
        best_len = len;
      }
      break;
    }
    if (q.kind == ActionKind::Remove && back_tried && !back) break;  // no way back home
    if (best && best_set.none() && settings.rrt_stop_at_free) break;
  }
  result.proven = false;  // RRT-Connect's paths are samples: neither "none" nor "smallest" is exact
  if (!best) {
    result.reason = uncertified > 0 ? "no certified path"
                                    : "RRT-Connect found no path for any of " +
                                          std::to_string(cands.size()) + " grasps";
    return finish(result);
  }
  result.status = MotionStatus::Found;
  result.blocking_set = best_set;
  result.path = std::move(best);
  return finish(result);
}

bool connectWithin(PlanningWorld& world, const PlannerSettings& settings, const ConnectQuery& q,
                   std::vector<JointVector>& out) {
  seedOmplOnce(settings.seed);
  const collision::Attachment* att = q.attached ? &*q.attached : nullptr;
  const Validity v{&world, q.arm, att, {}, false, settings.resolution, world.dof(q.arm), q.avoid};
  MotionStats stats;
  auto pts = rrtPath(settings, world, q.arm, q.from, q.to, v, q.iterations, q.seed, stats);
  if (!pts) return false;
  // Shortcut greedily (the farthest waypoint reachable in one certified straight motion), and
  // keep the result only when every segment is certified.
  auto certified = [&](const JointVector& x, const JointVector& y) {
    const auto r = world.certifyMotion({q.arm, x, y, att, true, ~q.avoid});
    return !r.fixed_collision && r.hits.none();
  };
  out.assign(1, pts->front());
  for (std::size_t i = 0; i + 1 < pts->size();) {
    std::size_t j = pts->size() - 1;
    while (j > i + 1 && !certified((*pts)[i], (*pts)[j])) --j;
    if (j == i + 1 && !certified((*pts)[i], (*pts)[j])) return false;
    out.push_back((*pts)[j]);
    i = j;
  }
  return true;
}

}  // namespace duet::planning

/// The module's entry point (planning::makeMotionPlanner loads it with dlopen, so that only
/// runs using rrtconnect load OMPL): a planner owning `world`.
extern "C" bool duet_rrtconnect_connect(duet::planning::PlanningWorld& world,
                                        const duet::planning::PlannerSettings& settings,
                                        const duet::planning::ConnectQuery& query,
                                        std::vector<duet::JointVector>& out) {
  return duet::planning::connectWithin(world, settings, query, out);
}

extern "C" duet::planning::MotionPlanner* duet_make_rrtconnect(
    const duet::planning::PlannerSettings& settings, duet::planning::PlanningWorld* world) {
  return new duet::planning::RrtConnectPlanner(
      settings, std::unique_ptr<duet::planning::PlanningWorld>(world));
}
