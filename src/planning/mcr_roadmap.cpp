// mcr's roadmap per arm: building, sampling, k-nearest edges, growth within the budget, and the
// roadmap distances behind the search's heuristic.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "duet/core/error.hpp"
#include "mcr_impl.hpp"

namespace duet::planning {
namespace detail::mcr {

void evaluateRoadmapEdge(PlanningWorld& world, const PlannerSettings& settings, ArmId arm,
                         Roadmap& rm, Edge& e) {
  const auto r = world.checkMotion(
      {arm, rm.q[static_cast<std::size_t>(e.u)], rm.q[static_cast<std::size_t>(e.v)]},
      settings.roadmap_resolution);
  e.state = r.fixed_collision ? kInvalid : kValid;
  e.label = r.hits;
  rm.invalidations += e.state == kInvalid;
  ++rm.stats.edges_evaluated;
}

namespace {

/// Dijkstra over the roadmap's edges not known invalid: d holds the sources' values (others
/// infinite) and receives each vertex's least value of source value + roadmap distance.
void roadmapDistances(Roadmap& rm, std::vector<double>& d) {
  auto& open = rm.heap;
  const auto later = std::greater<std::pair<double, int>>{};
  open.clear();
  for (std::size_t v = 0; v < d.size(); ++v)
    if (d[v] < kInf) open.emplace_back(d[v], static_cast<int>(v));
  std::make_heap(open.begin(), open.end(), later);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const auto [du, u] = open.back();
    open.pop_back();
    const auto uu = static_cast<std::size_t>(u);
    if (du > d[uu]) continue;
    for (int k = rm.nb_start[uu]; k < rm.nb_start[uu + 1]; ++k) {
      const auto [w, len] = rm.nb[static_cast<std::size_t>(k)];
      double& dw = d[static_cast<std::size_t>(w)];
      if (du + len < dw) {
        dw = du + len;
        open.emplace_back(dw, w);
        std::push_heap(open.begin(), open.end(), later);
      }
    }
  }
}

/// The configurations growth samples around, for `object`'s candidates: the pre-grasp, the
/// lift and the retreats (the joint motion grasp -> pre-grasp extended 1 to 4 times beyond the
/// pre-grasp: the way out of a shelf is back along the approach).
void addAnchors(const ObjectCache& object, const Roadmap& rm, std::vector<JointVector>& out) {
  for (const CandidateCache& cc : object.cands) {
    const auto& g = cc.cand.grasp;
    out.push_back(g.pregrasp);
    out.push_back(g.lift);
    for (double s : {1.0, 2.0, 3.0, 4.0})
      out.push_back((g.pregrasp + s * (g.pregrasp - g.grasp)).cwiseMax(rm.lo).cwiseMin(rm.hi));
  }
}

}  // namespace

void updateRoadmapDistances(Roadmap& rm) {
  const std::size_t n = rm.q.size();
  if (rm.dist_at == std::make_pair(rm.version, rm.invalidations)) return;
  rm.nb_start.assign(n + 1, 0);
  rm.nb.clear();
  for (std::size_t v = 0; v < n; ++v) {
    rm.nb_start[v] = static_cast<int>(rm.nb.size());
    for (int e : rm.adj[v]) {
      const Edge& ed = rm.edges[static_cast<std::size_t>(e)];
      if (ed.state != kInvalid)
        rm.nb.emplace_back(ed.u == static_cast<int>(v) ? ed.v : ed.u, ed.len);
    }
  }
  rm.nb_start[n] = static_cast<int>(rm.nb.size());
  rm.d_home.assign(n, kInf);
  rm.d_home[0] = 0.0;
  roadmapDistances(rm, rm.d_home);
  rm.d_drop.assign(n, kInf);
  rm.d_drop[1] = 0.0;
  roadmapDistances(rm, rm.d_drop);
  rm.dist_at = {rm.version, rm.invalidations};
}

}  // namespace detail::mcr

using detail::mcr::kUnknown;

int McrPlanner::Impl::addVertex(Roadmap& rm, const JointVector& q, const ObjectSet& label) {
  rm.q.push_back(q);
  rm.vlabel.push_back(label);
  rm.adj.emplace_back();
  return static_cast<int>(rm.q.size()) - 1;
}

void McrPlanner::Impl::sampleVertices(ArmId arm, Roadmap& rm, int count) {
  const int dof = static_cast<int>(rm.lo.size());
  JointVector q(dof);
  const long max_attempts = 50L * count + 100;
  int added = 0;
  for (long attempt = 0; attempt < max_attempts && added < count; ++attempt) {
    for (int j = 0; j < dof; ++j)
      q[j] = rm.lo[j] + (rm.hi[j] - rm.lo[j]) * detail::mcr::uniform01(rm.rng);
    const auto r = world.checkState({arm, q});
    if (r.fixed_collision) continue;
    addVertex(rm, q, r.hits);
    ++added;
  }
}

const std::vector<std::pair<double, int>>& McrPlanner::Impl::nearest(Roadmap& rm,
                                                                     const JointVector& q,
                                                                     int limit, int self,
                                                                     int k_wanted) {
  auto& knn_scratch = rm.knn_scratch;
  knn_scratch.clear();
  for (int i = 0; i < limit; ++i) {
    if (i == self) continue;
    knn_scratch.emplace_back((rm.q[static_cast<std::size_t>(i)] - q).squaredNorm(), i);
  }
  const auto k = std::min<std::size_t>(
      static_cast<std::size_t>(k_wanted > 0 ? k_wanted : settings.k_neighbors), knn_scratch.size());
  std::partial_sort(knn_scratch.begin(), knn_scratch.begin() + static_cast<std::ptrdiff_t>(k),
                    knn_scratch.end());
  knn_scratch.resize(k);
  return knn_scratch;
}

void McrPlanner::Impl::addEdge(Roadmap& rm, int u, int v) {
  if (u > v) std::swap(u, v);
  const std::uint64_t key = (static_cast<std::uint64_t>(u) << 32) | static_cast<std::uint64_t>(v);
  if (!rm.edge_keys.insert(key).second) return;
  const int id = static_cast<int>(rm.edges.size());
  rm.edges.push_back(
      {u,
       v,
       detail::distance(rm.q[static_cast<std::size_t>(u)], rm.q[static_cast<std::size_t>(v)]),
       kUnknown,
       false,
       {}});
  rm.adj[static_cast<std::size_t>(u)].push_back(id);
  rm.adj[static_cast<std::size_t>(v)].push_back(id);
}

void McrPlanner::Impl::connectVertices(Roadmap& rm, int first) {
  const int n = static_cast<int>(rm.q.size());
  for (int i = first; i < n; ++i) {
    const auto nn = nearest(rm, rm.q[static_cast<std::size_t>(i)], n, i);
    for (const auto& [d, j] : std::vector<std::pair<double, int>>(nn)) addEdge(rm, i, j);
  }
}

McrPlanner::Impl::Roadmap& McrPlanner::Impl::roadmap(ArmId arm) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "mcr: arm index " + std::to_string(arm));
  Roadmap& rm = roadmaps[static_cast<std::size_t>(arm)];
  if (rm.built) return rm;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::uint64_t c0 = world.collisionChecks(arm);
  rm.rng.seed(settings.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(arm) + 1);
  const JointVector home = world.home(arm), drop = world.drop(arm);
  rm.lo = world.lowerLimits(arm);
  rm.hi = world.upperLimits(arm);
  for (Eigen::Index j = 0; j < rm.lo.size(); ++j) {
    rm.lo[j] = std::max(rm.lo[j], home[j] - settings.sample_half_range);
    rm.hi[j] = std::min(rm.hi[j], home[j] + settings.sample_half_range);
  }
  addVertex(rm, home, world.checkState({arm, home}).hits);
  addVertex(rm, drop, world.checkState({arm, drop}).hits);
  sampleVertices(arm, rm, settings.roadmap_size);
  connectVertices(rm, 0);
  if (settings.eager_edges)
    for (auto& e : rm.edges) detail::mcr::evaluateRoadmapEdge(world, settings, arm, rm, e);
  rm.built = true;
  rm.stats.build_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  rm.stats.build_collision_checks = world.collisionChecks(arm) - c0;
  return rm;
}

void McrPlanner::Impl::sampleNear(ArmId arm, Roadmap& rm,
                                  const std::vector<const JointVector*>& anchors, int count) {
  static constexpr std::array<double, 3> kNearSigma{0.1, 0.3, 0.7};
  if (anchors.empty()) return;
  const int dof = static_cast<int>(rm.lo.size());
  JointVector q(dof);
  const long max_attempts = 50L * count + 100;
  int added = 0;
  for (long attempt = 0; attempt < max_attempts && added < count; ++attempt) {
    const auto k = static_cast<std::size_t>(attempt) % anchors.size();
    const double sigma =
        kNearSigma[(static_cast<std::size_t>(attempt) / anchors.size()) % kNearSigma.size()];
    for (int j = 0; j < dof; ++j) {
      // Box-Muller: the same numbers with every standard library.
      const double u1 = 1.0 - detail::mcr::uniform01(rm.rng), u2 = detail::mcr::uniform01(rm.rng);
      const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
      q[j] = std::clamp((*anchors[k])[j] + sigma * g, rm.lo[j], rm.hi[j]);
    }
    const auto r = world.checkState({arm, q});
    if (r.fixed_collision) continue;
    addVertex(rm, q, r.hits);
    ++added;
  }
}

void McrPlanner::Impl::growBy(ArmId arm, Roadmap& rm, int count,
                              const std::vector<JointVector>& anchors) {
  const int n = static_cast<int>(rm.q.size());
  const auto added = [&] { return static_cast<int>(rm.q.size()) - n; };
  const int near = anchors.empty() ? 0 : count / 2;
  for (const JointVector& q : anchors) {
    if (added() >= near) break;
    if (std::find(rm.q.begin(), rm.q.end(), q) != rm.q.end()) continue;
    const auto r = world.checkState({arm, q});
    if (!r.fixed_collision) addVertex(rm, q, r.hits);
  }
  std::vector<const JointVector*> around;
  for (const JointVector& q : anchors) around.push_back(&q);
  sampleNear(arm, rm, around, near - added());
  sampleVertices(arm, rm, count - added());
  connectNew(arm, rm, n);
}

bool McrPlanner::Impl::grow(ArmId arm) {
  Roadmap& rm = roadmaps[static_cast<std::size_t>(arm)];
  if (!rm.built) return false;
  const int n = static_cast<int>(rm.q.size());
  const int count = std::min(n, budgetVertices() - n);
  if (count <= 0) return false;
  std::vector<JointVector> anchors;
  for (const ObjectCache& object : objects[static_cast<std::size_t>(arm)])
    detail::mcr::addAnchors(object, rm, anchors);
  growBy(arm, rm, count, anchors);
  ++rm.stats.growth_rounds;
  return static_cast<int>(rm.q.size()) > n;
}

bool McrPlanner::Impl::densify(ArmId arm, Roadmap& rm, const ObjectCache& object) {
  const int count =
      std::min(settings.densify_samples, budgetVertices() - static_cast<int>(rm.q.size()));
  if (count <= 0) return false;
  std::vector<JointVector> anchors;
  detail::mcr::addAnchors(object, rm, anchors);
  growBy(arm, rm, count, anchors);
  ++rm.stats.densify_rounds;
  return true;
}

void McrPlanner::Impl::connectNew(ArmId arm, Roadmap& rm, int first) {
  connectVertices(rm, first);
  if (settings.eager_edges)
    for (auto& e : rm.edges)
      if (e.state == kUnknown) detail::mcr::evaluateRoadmapEdge(world, settings, arm, rm, e);
  ++rm.version;
  rm.dh_known = false;
}

}  // namespace duet::planning
