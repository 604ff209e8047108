#include "duet/planning/mcr_planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "action_tools.hpp"
#include "duet/core/error.hpp"
#include "duet/planning/mcr_search.hpp"

namespace duet::planning {
namespace {

using Clock = std::chrono::steady_clock;

enum : std::uint8_t { kUnknown = 0, kValid = 1, kInvalid = 2 };

// Nodes of the layered graph: type in the top 4 bits, candidate in bits 32..59, vertex below.
enum NodeType : std::uint64_t { kA = 0, kPre = 1, kGr = 2, kLift = 3, kB = 4, kC = 5, kGoal = 6 };
// Edge tokens: same layout.
enum EdgeType : std::uint64_t {
  kRm = 0,        // roadmap edge, nothing carried (layers A and C)
  kPreConn = 1,   // roadmap vertex -> pre-grasp of a candidate
  kApproach = 2,  // pre-grasp -> grasp
  kLiftEdge = 3,  // grasp -> lift, carrying
  kLiftConn = 4,  // lift -> roadmap vertex, carrying
  kCarry = 5,     // roadmap edge, carrying the candidate's attachment
  kKnown = 6,     // label given, never evaluated
};

constexpr std::uint64_t pack(std::uint64_t type, std::uint64_t c, std::uint64_t v) {
  return (type << 60) | (c << 32) | v;
}
constexpr std::uint64_t typeOf(std::uint64_t n) { return n >> 60; }
constexpr int candOf(std::uint64_t n) { return static_cast<int>((n >> 32) & 0x0FFFFFFFu); }
constexpr int vertOf(std::uint64_t n) { return static_cast<int>(n & 0xFFFFFFFFu); }

/// Uniform double in [0, 1) from 53 random bits (same on every platform).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

struct Edge {
  int u, v;
  double len;
  ObjectSet label;
  std::uint8_t state;
  bool certified = false;  ///< label and state come from PlanningWorld::certifyMotion
};

struct Roadmap {
  bool built = false;
  int version = 0;
  JointVector lo, hi;
  std::vector<JointVector> q;
  std::vector<ObjectSet> vlabel;
  std::vector<Edge> edges;
  std::vector<std::vector<int>> adj;
  std::unordered_set<std::uint64_t> edge_keys;
  std::mt19937_64 rng;
  RoadmapStats stats;
  // Best drop -> home path (computed once, nothing gone); used directly when it is free.
  bool dh_known = false, dh_free = false;
  std::vector<int> dh_vertices;
  std::vector<int> dh_edges;
  double dh_len = 0.0;
  std::vector<std::pair<double, int>> knn_scratch;
  /// Edges found invalid since the roadmap was built (the distances below depend on them).
  int invalidations = 0;
  /// Roadmap distances to home and to drop over the edges not known invalid, as of
  /// (version, invalidations) = dist_at.
  std::vector<double> d_home, d_drop;
  std::pair<int, int> dist_at{-1, -1};
  /// The edges not known invalid as adjacency lists in one array (neighbour, length), vertex
  /// v's from nb_start[v], as of dist_at; and Dijkstra's heap.
  std::vector<int> nb_start;
  std::vector<std::pair<int, double>> nb;
  std::vector<std::pair<double, int>> heap;
};

struct Conn {
  int v;
  double len;
  ObjectSet label;
  std::uint8_t state;
  bool certified = false;
};

/// Label of a roadmap edge carrying an attachment class.
struct CarrySlot {
  std::uint8_t state = kUnknown;
  ObjectSet label;
  bool certified = false;
};

struct CandCache {
  detail::Candidate cand;
  std::uint8_t approach_state = kUnknown, lift_state = kUnknown;
  bool approach_certified = false, lift_certified = false;
  ObjectSet approach_label, lift_label;
  /// What the pre-grasp and the lift configuration (carrying) hit: subsets of the labels of
  /// every edge leaving them.
  ObjectSet pregrasp_hits, lift_hits;
  std::vector<Conn> pre_conns, lift_conns;
  int carry_class = 0;  // index into ObjectCache::carry (candidates that collide alike share it)
  double approach_len = 0.0, lift_len = 0.0;
};

struct ObjectCache {
  bool loaded = false;
  int version = -1;
  std::vector<CandCache> cands;
  std::vector<std::vector<std::pair<int, int>>> pre_at_vertex;  // vertex -> (cand, conn)
  /// Carry labels per attachment class: roadmap edge -> (state, label).
  std::vector<std::unordered_map<int, CarrySlot>> carry;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Heuristic of one query's layered graph: per roadmap vertex for layers A (to the grasp),
/// B (carrying) and C (returning), per candidate for its pre-grasp, grasp and lift nodes.
struct LayerCosts {
  /// Layer A, computed when first asked (negative: not yet): the straight line to a pre-grasp
  /// plus that candidate's exact remainder. The search asks for few vertices of this layer.
  mutable std::vector<double> a;
  const std::vector<double>* b = nullptr;  // b[v] + b_tail
  double b_tail = 0.0;
  const std::vector<double>* c = nullptr;
  std::vector<double> pre, gr, lift;
};

/// Attachments collide alike when the object's frame sits at the same place in the TCP frame
/// and, for objects symmetric about z, with the same z axis (else the same rotation).
bool sameAttachment(const Pose& a, const Pose& b, bool symmetric_z) {
  if ((a.translation() - b.translation()).norm() > 1e-6) return false;
  if (symmetric_z) return (a.linear().col(2) - b.linear().col(2)).norm() < 1e-6;
  return (a.linear() - b.linear()).norm() < 1e-6;
}

}  // namespace

struct McrPlanner::Impl {
  PlannerSettings settings;
  PlanningWorld& world;
  std::array<Roadmap, kNumArms> roadmaps;
  std::array<std::vector<ObjectCache>, kNumArms> objects;
  std::array<McrSearcher, kNumArms> searchers;   // per arm: arms may be queried concurrently
  std::array<LayerCosts, kNumArms> layer_costs;  // per arm: the current query's heuristic

  Impl(const PlannerSettings& s, PlanningWorld& w) : settings(s), world(w) {
    for (auto& o : objects) o.resize(static_cast<std::size_t>(w.numObjects()));
  }

  // ---- roadmap ----

  int addVertex(Roadmap& rm, const JointVector& q, const ObjectSet& label) {
    rm.q.push_back(q);
    rm.vlabel.push_back(label);
    rm.adj.emplace_back();
    return static_cast<int>(rm.q.size()) - 1;
  }

  /// Draws samples until `count` more vertices valid w.r.t. fixed geometry exist.
  void sampleVertices(ArmId arm, Roadmap& rm, int count) {
    const int dof = static_cast<int>(rm.lo.size());
    JointVector q(dof);
    const long max_attempts = 50L * count + 100;
    int added = 0;
    for (long attempt = 0; attempt < max_attempts && added < count; ++attempt) {
      for (int j = 0; j < dof; ++j) q[j] = rm.lo[j] + (rm.hi[j] - rm.lo[j]) * uniform01(rm.rng);
      const auto r = world.checkState({arm, q});
      if (r.fixed_collision) continue;
      addVertex(rm, q, r.hits);
      ++added;
    }
  }

  /// The k nearest vertices of q among the first `limit` (ties by index), excluding `self`.
  const std::vector<std::pair<double, int>>& nearest(Roadmap& rm, const JointVector& q, int limit,
                                                     int self, int k_wanted = -1) {
    auto& knn_scratch = rm.knn_scratch;
    knn_scratch.clear();
    for (int i = 0; i < limit; ++i) {
      if (i == self) continue;
      knn_scratch.emplace_back((rm.q[static_cast<std::size_t>(i)] - q).squaredNorm(), i);
    }
    const auto k = std::min<std::size_t>(
        static_cast<std::size_t>(k_wanted > 0 ? k_wanted : settings.k_neighbors),
        knn_scratch.size());
    std::partial_sort(knn_scratch.begin(), knn_scratch.begin() + static_cast<std::ptrdiff_t>(k),
                      knn_scratch.end());
    knn_scratch.resize(k);
    return knn_scratch;
  }

  void addEdge(Roadmap& rm, int u, int v) {
    if (u > v) std::swap(u, v);
    const std::uint64_t key = (static_cast<std::uint64_t>(u) << 32) | static_cast<std::uint64_t>(v);
    if (!rm.edge_keys.insert(key).second) return;
    const int id = static_cast<int>(rm.edges.size());
    rm.edges.push_back(
        {u,
         v,
         detail::distance(rm.q[static_cast<std::size_t>(u)], rm.q[static_cast<std::size_t>(v)]),
         {},
         kUnknown});
    rm.adj[static_cast<std::size_t>(u)].push_back(id);
    rm.adj[static_cast<std::size_t>(v)].push_back(id);
  }

  void connectVertices(Roadmap& rm, int first) {
    const int n = static_cast<int>(rm.q.size());
    for (int i = first; i < n; ++i) {
      const auto nn = nearest(rm, rm.q[static_cast<std::size_t>(i)], n, i);
      for (const auto& [d, j] : std::vector<std::pair<double, int>>(nn)) addEdge(rm, i, j);
    }
  }

  void evaluateRoadmapEdge(ArmId arm, Roadmap& rm, Edge& e) {
    const auto r = world.checkMotion(
        {arm, rm.q[static_cast<std::size_t>(e.u)], rm.q[static_cast<std::size_t>(e.v)]},
        settings.roadmap_resolution);
    e.state = r.fixed_collision ? kInvalid : kValid;
    e.label = r.hits;
    rm.invalidations += e.state == kInvalid;
    ++rm.stats.edges_evaluated;
  }

  Roadmap& roadmap(ArmId arm) {
    DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "mcr: arm index " + std::to_string(arm));
    Roadmap& rm = roadmaps[static_cast<std::size_t>(arm)];
    if (rm.built) return rm;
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
      for (auto& e : rm.edges) evaluateRoadmapEdge(arm, rm, e);
    rm.built = true;
    rm.stats.build_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    rm.stats.build_collision_checks = world.collisionChecks(arm) - c0;
    return rm;
  }

  /// Draws samples around `anchors` (round robin, Gaussian per joint with a standard deviation
  /// cycling through kNearSigma) until `count` more vertices valid w.r.t. fixed geometry exist.
  void sampleNear(ArmId arm, Roadmap& rm, const std::vector<const JointVector*>& anchors,
                  int count) {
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
        const double u1 = 1.0 - uniform01(rm.rng), u2 = uniform01(rm.rng);
        const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
        q[j] = std::clamp((*anchors[k])[j] + sigma * g, rm.lo[j], rm.hi[j]);
      }
      const auto r = world.checkState({arm, q});
      if (r.fixed_collision) continue;
      addVertex(rm, q, r.hits);
      ++added;
    }
  }

  /// The configurations growth samples around, for `oc`'s candidates: the pre-grasp, the lift
  /// and the retreats (the joint motion grasp -> pre-grasp extended 1 to 4 times beyond the
  /// pre-grasp: the way out of a shelf is back along the approach).
  static void addAnchors(const ObjectCache& oc, const Roadmap& rm, std::vector<JointVector>& out) {
    for (const CandCache& cc : oc.cands) {
      const auto& g = cc.cand.grasp;
      out.push_back(g.pregrasp);
      out.push_back(g.lift);
      for (double s : {1.0, 2.0, 3.0, 4.0})
        out.push_back((g.pregrasp + s * (g.pregrasp - g.grasp)).cwiseMax(rm.lo).cwiseMin(rm.hi));
    }
  }

  /// Adds up to `count` vertices valid w.r.t. fixed geometry: with anchors, each anchor itself
  /// (where new and valid) and Gaussian samples around them for half, uniform samples for the
  /// rest; then connects them.
  void growBy(ArmId arm, Roadmap& rm, int count, const std::vector<JointVector>& anchors) {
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

  /// One step of the budget (MotionPlanner::expand): doubles a built roadmap, up to
  /// settings.roadmap_budget vertices, half of the new vertices around the grasps of the
  /// objects queried so far (where the narrow passages are: under a shelf's board, between
  /// close objects), half uniform. Vertices, edges and grasp connections are only ever added,
  /// so every path of the smaller graph is still there: a query's smallest blocking set can
  /// only shrink.
  bool grow(ArmId arm) {
    Roadmap& rm = roadmaps[static_cast<std::size_t>(arm)];
    if (!rm.built) return false;
    const int n = static_cast<int>(rm.q.size());
    const int count = std::min(n, budgetVertices() - n);
    if (count <= 0) return false;
    std::vector<JointVector> anchors;
    for (const ObjectCache& oc : objects[static_cast<std::size_t>(arm)])
      addAnchors(oc, rm, anchors);
    growBy(arm, rm, count, anchors);
    ++rm.stats.growth_rounds;
    return static_cast<int>(rm.q.size()) > n;
  }

  int budgetVertices() const {
    return std::max(settings.roadmap_budget, settings.roadmap_size + 2);  // + home and drop
  }

  /// A query that found no path at all adds settings.densify_samples vertices (within the
  /// budget), half around its object's grasps; false when the budget is spent.
  bool densify(ArmId arm, Roadmap& rm, const ObjectCache& oc) {
    const int count =
        std::min(settings.densify_samples, budgetVertices() - static_cast<int>(rm.q.size()));
    if (count <= 0) return false;
    std::vector<JointVector> anchors;
    addAnchors(oc, rm, anchors);
    growBy(arm, rm, count, anchors);
    ++rm.stats.densify_rounds;
    return true;
  }

  /// Vertices from `first` on connect to their k nearest (old vertices gain edges to close new
  /// ones); the graph's caches are renewed.
  void connectNew(ArmId arm, Roadmap& rm, int first) {
    const int n = static_cast<int>(rm.q.size());
    for (int i = first; i < n; ++i) {
      const auto nn = nearest(rm, rm.q[static_cast<std::size_t>(i)], n, i);
      for (const auto& [d, j] : std::vector<std::pair<double, int>>(nn)) addEdge(rm, i, j);
    }
    if (settings.eager_edges)
      for (auto& e : rm.edges)
        if (e.state == kUnknown) evaluateRoadmapEdge(arm, rm, e);
    ++rm.version;
    rm.dh_known = false;
  }

  // ---- per-object caches ----

  ObjectCache& objectCache(ArmId arm, ObjectId object, Roadmap& rm) {
    auto& list = objects[static_cast<std::size_t>(arm)];
    DUET_THROW_UNLESS(object >= 0 && object < static_cast<int>(list.size()),
                      "mcr: object index " + std::to_string(object) + " out of range");
    ObjectCache& oc = list[static_cast<std::size_t>(object)];
    if (!oc.loaded) {
      const bool symmetric = world.symmetricAboutZ(object);
      std::vector<Pose> classes;
      for (auto& c : detail::prepareCandidates(world, arm, object)) {
        CandCache cc;
        cc.cand = std::move(c);
        const Pose& t = cc.cand.attachment.tcp_T_object;
        std::size_t k = 0;
        while (k < classes.size() && !sameAttachment(classes[k], t, symmetric)) ++k;
        if (k == classes.size()) classes.push_back(t);
        cc.carry_class = static_cast<int>(k);
        const auto& g = cc.cand.grasp;
        cc.pregrasp_hits = world.checkState({arm, g.pregrasp}).hits;
        cc.lift_hits = world.checkState({arm, g.lift, &cc.cand.attachment}).hits;
        cc.approach_len = detail::distance(g.pregrasp, g.grasp);
        cc.lift_len = detail::distance(g.grasp, g.lift);
        oc.cands.push_back(std::move(cc));
      }
      oc.carry.resize(classes.size());
      oc.loaded = true;
    }
    if (oc.version != rm.version) {
      oc.pre_at_vertex.assign(rm.q.size(), {});
      const int n = static_cast<int>(rm.q.size());
      for (std::size_t c = 0; c < oc.cands.size(); ++c) {
        CandCache& cc = oc.cands[c];
        const auto connect = [&](const JointVector& q, std::initializer_list<int> always,
                                 std::vector<Conn>& conns) {
          std::vector<Conn> old = std::move(conns);
          conns.clear();
          auto nn = nearest(rm, q, n, -1, settings.k_grasp_neighbors);
          for (int a : always)
            if (std::none_of(nn.begin(), nn.end(), [&](const auto& p) { return p.second == a; }))
              nn.emplace_back(0.0, a);
          for (const auto& [d, v] : nn) {
            Conn conn{v, detail::distance(q, rm.q[static_cast<std::size_t>(v)]), {}, kUnknown};
            for (const Conn& o : old)
              if (o.v == v) conn = o;  // keep what is known
            conns.push_back(conn);
          }
          // Connections are never dropped (the roadmap only grows): the graph searched after a
          // growth contains the one before.
          for (const Conn& o : old)
            if (std::none_of(conns.begin(), conns.end(), [&](const Conn& c) { return c.v == o.v; }))
              conns.push_back(o);
        };
        connect(cc.cand.grasp.pregrasp, {0}, cc.pre_conns);
        for (std::size_t i = 0; i < cc.pre_conns.size(); ++i)
          oc.pre_at_vertex[static_cast<std::size_t>(cc.pre_conns[i].v)].emplace_back(
              static_cast<int>(c), static_cast<int>(i));
        // Lift -> drop (removal) and lift -> home (a target is carried home and held there).
        connect(cc.cand.grasp.lift, {1, 0}, cc.lift_conns);
      }
      oc.version = rm.version;
    }
    return oc;
  }

  // ---- the layered graph of one query ----

  struct Graph {
    Impl& impl;
    ArmId arm;
    Roadmap& rm;
    ObjectCache* oc;  // null: plain roadmap search (drop -> home)
    ActionKind kind;
    int plain_goal = 0;
    const LayerCosts* costs = nullptr;  // null: plain search, straight-line heuristic
    const JointVector* home = nullptr;
    /// The query's object: an obstacle until the hand closes on it, so edges before the grasp
    /// (layer A, to the pre-grasp, the approach) whose labels hold it are invalid here.
    ObjectSet own;

    bool touchesOwn(const ObjectSet& label) const { return (label & own).any(); }

    template <class F>
    void forEachEdge(std::uint64_t u, F&& f) {
      const std::uint64_t type = typeOf(u);
      const int c = candOf(u), v = vertOf(u);
      if (type == kA || type == kC) {
        // Layer A's tokens say so (c = 1): its edges must miss the object.
        const std::uint64_t before = type == kA ? 1 : 0;
        roadmapEdges(v, [&](int e, int other, const ObjectSet* label) {
          if (before && label && touchesOwn(*label)) return;
          f(pack(type, 0, static_cast<std::uint64_t>(other)),
            rm.edges[static_cast<std::size_t>(e)].len,
            pack(kRm, before, static_cast<std::uint64_t>(e)), label, nullptr);
        });
        if (type == kA && oc) {
          for (const auto& [cand, i] : oc->pre_at_vertex[static_cast<std::size_t>(v)]) {
            const CandCache& cc = oc->cands[static_cast<std::size_t>(cand)];
            const Conn& conn = cc.pre_conns[static_cast<std::size_t>(i)];
            if (conn.state == kInvalid || touchesOwn(cc.pregrasp_hits) ||
                (conn.state == kValid && touchesOwn(conn.label)))
              continue;
            f(pack(kPre, static_cast<std::uint64_t>(cand), 0), conn.len,
              pack(kPreConn, static_cast<std::uint64_t>(cand), static_cast<std::uint64_t>(i)),
              conn.state == kValid ? &conn.label : nullptr,
              &oc->cands[static_cast<std::size_t>(cand)].pregrasp_hits);
          }
        }
        return;
      }
      CandCache& cc = oc->cands[static_cast<std::size_t>(c)];
      const auto uc = static_cast<std::uint64_t>(c);
      switch (type) {
        case kPre:
          if (cc.approach_state != kInvalid &&
              !(cc.approach_state == kValid && touchesOwn(cc.approach_label)))
            f(pack(kGr, uc, 0), cc.approach_len, pack(kApproach, uc, 0),
              cc.approach_state == kValid ? &cc.approach_label : nullptr, &cc.pregrasp_hits);
          return;
        case kGr:
          if (cc.lift_state != kInvalid)
            f(pack(kLift, uc, 0), cc.lift_len, pack(kLiftEdge, uc, 0),
              cc.lift_state == kValid ? &cc.lift_label : nullptr, &cc.lift_hits);
          return;
        case kLift:
          for (std::size_t i = 0; i < cc.lift_conns.size(); ++i) {
            const Conn& conn = cc.lift_conns[i];
            if (conn.state == kInvalid) continue;
            f(pack(kB, uc, static_cast<std::uint64_t>(conn.v)), conn.len, pack(kLiftConn, uc, i),
              conn.state == kValid ? &conn.label : nullptr, &cc.lift_hits);
          }
          return;
        case kB: {
          for (int e : rm.adj[static_cast<std::size_t>(v)]) {
            const Edge& ed = rm.edges[static_cast<std::size_t>(e)];
            if (ed.state == kInvalid) continue;
            const int other = ed.u == v ? ed.v : ed.u;
            auto& carry = oc->carry[static_cast<std::size_t>(cc.carry_class)];
            const auto it = carry.find(e);
            if (it != carry.end() && it->second.state == kInvalid) continue;
            // Carrying hits what the arm hits: keep up with the edge's label, which
            // certification may have grown since this slot was evaluated.
            if (it != carry.end() && it->second.state == kValid) it->second.label |= ed.label;
            f(pack(kB, uc, static_cast<std::uint64_t>(other)), ed.len,
              pack(kCarry, uc, static_cast<std::uint64_t>(e)),
              it != carry.end() && it->second.state == kValid ? &it->second.label : nullptr,
              ed.state == kValid ? &ed.label : nullptr);  // carrying hits what the arm hits
          }
          if (v == 1 && kind == ActionKind::Remove) {
            static const ObjectSet kEmpty;
            if (rm.dh_free)
              f(pack(kGoal, 0, 0), rm.dh_len, pack(kKnown, 0, 0), &kEmpty, nullptr);
            else
              f(pack(kC, 0, 1), 0.0, pack(kKnown, 0, 0), &kEmpty, nullptr);
          }
          return;
        }
        default:
          return;
      }
    }

    template <class F>
    void roadmapEdges(int v, F&& f) {
      for (int e : rm.adj[static_cast<std::size_t>(v)]) {
        const Edge& ed = rm.edges[static_cast<std::size_t>(e)];
        if (ed.state == kInvalid) continue;
        f(e, ed.u == v ? ed.v : ed.u, ed.state == kValid ? &ed.label : nullptr);
      }
    }

    bool evaluateEdge(std::uint64_t token, ObjectSet& label) {
      const std::uint64_t type = typeOf(token);
      const int c = candOf(token), i = vertOf(token);
      const double res = impl.settings.roadmap_resolution;
      // The motions beside the object (to the pre-grasp, the approach, the lift and from it)
      // pass close to it and its neighbours: sampled twice as finely, their labels are seldom
      // contradicted by certification (which costs a search).
      const double near = 0.5 * res;
      PlanningWorld& w = impl.world;
      const auto apply = [&](const collision::CheckResult& r, std::uint8_t& state, ObjectSet& l) {
        state = r.fixed_collision ? kInvalid : kValid;
        l = r.hits;
        label = l;
        return state == kValid;
      };
      if (type == kRm) {
        Edge& e = rm.edges[static_cast<std::size_t>(i)];
        if (e.state == kUnknown) impl.evaluateRoadmapEdge(arm, rm, e);
        label = e.label;
        return e.state == kValid && !(c == 1 && touchesOwn(label));
      }
      CandCache& cc = oc->cands[static_cast<std::size_t>(c)];
      const auto& g = cc.cand.grasp;
      const collision::Attachment* att = &cc.cand.attachment;
      switch (type) {
        case kPreConn: {
          Conn& conn = cc.pre_conns[static_cast<std::size_t>(i)];
          return apply(
                     w.checkMotion({arm, rm.q[static_cast<std::size_t>(conn.v)], g.pregrasp}, near),
                     conn.state, conn.label) &&
                 !touchesOwn(label);
        }
        case kApproach:
          return apply(w.checkMotion({arm, g.pregrasp, g.grasp}, near), cc.approach_state,
                       cc.approach_label) &&
                 !touchesOwn(label);
        case kLiftEdge:
          return apply(w.checkMotion({arm, g.grasp, g.lift, &cc.cand.lifting}, near), cc.lift_state,
                       cc.lift_label);
        case kLiftConn: {
          Conn& conn = cc.lift_conns[static_cast<std::size_t>(i)];
          return apply(
              w.checkMotion({arm, g.lift, rm.q[static_cast<std::size_t>(conn.v)], att}, near),
              conn.state, conn.label);
        }
        case kCarry: {
          // The arm's part is the roadmap edge's label (same motion, same samples): only the
          // carried object is checked.
          Edge& e = rm.edges[static_cast<std::size_t>(i)];
          if (e.state == kUnknown) impl.evaluateRoadmapEdge(arm, rm, e);
          auto& slot = oc->carry[static_cast<std::size_t>(cc.carry_class)][i];
          if (e.state == kInvalid) {
            slot.state = kInvalid;
            return false;
          }
          collision::CheckResult r = w.checkCarriedMotion(
              {arm, rm.q[static_cast<std::size_t>(e.u)], rm.q[static_cast<std::size_t>(e.v)], att},
              res);
          r.hits |= e.label;
          return apply(r, slot.state, slot.label);
        }
        default:
          label.reset();
          return true;
      }
    }

    bool isGoal(std::uint64_t n) const {
      const std::uint64_t type = typeOf(n);
      if (!oc) return type == kA && vertOf(n) == plain_goal;
      if (kind == ActionKind::Grasp) return type == kB && vertOf(n) == 0;  // carried home
      return type == kGoal || (type == kC && vertOf(n) == 0);
    }

    double heuristic(std::uint64_t n) const {
      const auto v = static_cast<std::size_t>(vertOf(n));
      if (!oc) return detail::distance(rm.q[v], *home);
      const auto c = static_cast<std::size_t>(candOf(n));
      switch (typeOf(n)) {
        case kA: {
          double& h = costs->a[v];
          if (h < 0.0) {
            h = kInf;
            for (std::size_t k = 0; k < oc->cands.size(); ++k)
              if (costs->pre[k] < kInf)
                h = std::min(
                    h, detail::distance(rm.q[v], oc->cands[k].cand.grasp.pregrasp) + costs->pre[k]);
          }
          return h;
        }
        case kPre:
          return costs->pre[c];
        case kGr:
          return costs->gr[c];
        case kLift:
          return costs->lift[c];
        case kB:
          return (*costs->b)[v] + costs->b_tail;
        case kC:
          return (*costs->c)[v];
        default:
          return 0.0;
      }
    }
  };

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

  /// The query graph's remaining length with labels ignored and every edge not known invalid
  /// kept, exact from the pre-grasps on (layer A: see LayerCosts::a): a consistent lower bound
  /// for the search, infinite where no goal is left.
  void layerCosts(Roadmap& rm, const ObjectCache& oc, ActionKind kind, LayerCosts& h) {
    const std::size_t n = rm.q.size();
    if (rm.dist_at != std::make_pair(rm.version, rm.invalidations)) {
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
    h.c = &rm.d_home;
    if (kind == ActionKind::Remove) {  // carried to drop, then home
      h.b = &rm.d_drop;
      h.b_tail = rm.dh_free ? rm.dh_len : rm.d_home[1];
    } else {  // carried home
      h.b = &rm.d_home;
      h.b_tail = 0.0;
    }
    h.a.assign(n, -1.0);
    const std::size_t nc = oc.cands.size();
    h.pre.assign(nc, kInf);
    h.gr.assign(nc, kInf);
    h.lift.assign(nc, kInf);
    for (std::size_t c = 0; c < nc; ++c) {
      const CandCache& cc = oc.cands[c];
      for (const Conn& conn : cc.lift_conns)
        if (conn.state != kInvalid)
          h.lift[c] =
              std::min(h.lift[c], conn.len + (*h.b)[static_cast<std::size_t>(conn.v)] + h.b_tail);
      if (cc.lift_state != kInvalid) h.gr[c] = cc.lift_len + h.lift[c];
      if (cc.approach_state != kInvalid) h.pre[c] = cc.approach_len + h.gr[c];
    }
  }

  void ensureDropHome(ArmId arm, Roadmap& rm) {
    if (rm.dh_known) return;
    Graph g{*this, arm, rm, nullptr, ActionKind::Remove, 0, nullptr, &rm.q[0], {}};
    const auto r = searchers[static_cast<std::size_t>(arm)].search(
        g, pack(kA, 0, 1), rm.vlabel[1], ObjectSet{}, settings.mcr_mode, settings.max_labels);
    rm.dh_known = true;
    rm.dh_free = r.found && r.cover.none();
    rm.dh_vertices.clear();
    rm.dh_edges.clear();
    if (rm.dh_free) {
      for (auto n : r.path) rm.dh_vertices.push_back(vertOf(n));
      for (auto t : r.tokens) rm.dh_edges.push_back(vertOf(t));
      rm.dh_len = r.length;
    }
  }

  MotionResult query(const MotionQuery& query);
};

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
  Roadmap& rm = impl_->roadmap(arm);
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
  const Roadmap& rm = impl_->roadmaps.at(static_cast<std::size_t>(arm));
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

namespace {

/// Where a segment of a reconstructed path comes from: the cached label, state and
/// certification flag of the graph edge it follows, and what it carries.
struct SegRef {
  ObjectSet* label = nullptr;
  std::uint8_t* state = nullptr;
  bool* certified = nullptr;
  const collision::Attachment* attached = nullptr;
  bool roadmap = false;  ///< a roadmap edge (nothing carried)
};

/// Certification rounds of one query: a fixed collision or a larger cover found by
/// certification re-runs the search with the corrected labels.
constexpr int kCertifyRounds = 16;

}  // namespace

MotionResult McrPlanner::Impl::query(const MotionQuery& q) {
  DUET_THROW_UNLESS(q.arm >= 0 && q.arm < kNumArms, "mcr: arm index " + std::to_string(q.arm));
  const detail::QueryMeter finish(world, q.arm);  // the first query of an arm builds its roadmap
  Roadmap& rm = roadmap(q.arm);
  McrSearcher& searcher = searchers[static_cast<std::size_t>(q.arm)];
  LayerCosts& costs = layer_costs[static_cast<std::size_t>(q.arm)];
  MotionResult result;
  ObjectCache* oc = &objectCache(q.arm, q.object, rm);
  if (oc->cands.empty()) {
    result.reason = "no reachable grasp";
    return finish(result);
  }
  const ObjectSet keep = detail::keepMask(q.object, q.gone);
  // Before the grasp the object is an obstacle: there labels keep it, and a path touching it
  // is invalid.
  const ObjectSet self = detail::ownObject(q.object), keep_before = keep | self;
  std::uint64_t& cert_checks = result.stats.certification_checks;
  int densified = 0;

  // Search, reconstruct, certify every edge of the path; repeat while certification changes
  // what the search relied on.
  std::vector<JointVector> pts;
  std::size_t pre = 0, gr = 0, lift = 0, drop = 0;
  const detail::Candidate* cand = nullptr;
  // The answer: waypoints, the certified label of each segment, the hand's events.
  std::vector<JointVector> out;
  std::vector<ObjectSet> out_labels;
  std::size_t grasp_index = 0, release_index = 0;
  for (int cround = 0;; ++cround) {
    McrSearchResult sr;
    for (;;) {
      if (q.kind == ActionKind::Remove) ensureDropHome(q.arm, rm);
      layerCosts(rm, *oc, q.kind, costs);
      Graph g{*this, q.arm, rm, oc, q.kind, 0, &costs, &rm.q[0], self};
      sr = searcher.search(g, pack(kA, 0, 0), rm.vlabel[0], ~keep, settings.mcr_mode,
                           settings.max_labels, q.avoid);
      ++result.stats.paths_computed;
      if (!sr.found && sr.truncated) {
        sr = searcher.search(g, pack(kA, 0, 0), rm.vlabel[0], ~keep, McrMode::Greedy,
                             settings.max_labels, q.avoid);
        ++result.stats.paths_computed;
      }
      if (sr.found || densified >= settings.max_densify_rounds || !densify(q.arm, rm, *oc)) break;
      ++densified;
      oc = &objectCache(q.arm, q.object, rm);
    }
    if (!sr.found) {
      result.reason = cround > 0 ? "no certified path"
                                 : "no path in the roadmap for any of " +
                                       std::to_string(oc->cands.size()) + " grasps";
      result.proven = false;  // on this roadmap, within its budget
      return finish(result);
    }

    // Path reconstruction: waypoints, the graph edge of each segment, phase boundaries.
    pts.clear();
    std::vector<SegRef> refs;
    cand = nullptr;
    const auto roadmapRef = [&](int e) {
      Edge& ed = rm.edges[static_cast<std::size_t>(e)];
      return SegRef{&ed.label, &ed.state, &ed.certified, nullptr, true};
    };
    for (std::size_t k = 0; k < sr.path.size(); ++k) {
      const std::uint64_t n = sr.path[k];
      const std::uint64_t type = typeOf(n);
      if (k > 0) {
        const std::uint64_t t = sr.tokens[k - 1];
        const int tc = candOf(t), ti = vertOf(t);
        SegRef ref;
        if (typeOf(t) != kRm && typeOf(t) != kKnown) {
          CandCache& cc = oc->cands[static_cast<std::size_t>(tc)];
          const collision::Attachment* att = &cc.cand.attachment;
          switch (typeOf(t)) {
            case kPreConn: {
              Conn& c = cc.pre_conns[static_cast<std::size_t>(ti)];
              ref = {&c.label, &c.state, &c.certified, nullptr, false};
              break;
            }
            case kApproach:
              ref = {&cc.approach_label, &cc.approach_state, &cc.approach_certified, nullptr,
                     false};
              break;
            case kLiftEdge:
              ref = {&cc.lift_label, &cc.lift_state, &cc.lift_certified, &cc.cand.lifting, false};
              break;
            case kLiftConn: {
              Conn& c = cc.lift_conns[static_cast<std::size_t>(ti)];
              ref = {&c.label, &c.state, &c.certified, att, false};
              break;
            }
            case kCarry: {
              CarrySlot& slot = oc->carry[static_cast<std::size_t>(cc.carry_class)][ti];
              ref = {&slot.label, &slot.state, &slot.certified, att, false};
              break;
            }
            default:
              break;
          }
        } else if (typeOf(t) == kRm) {
          ref = roadmapRef(ti);
        }
        if (type == kC && typeOf(sr.path[k - 1]) == kB) continue;  // hand opens at drop
        if (type == kGoal) {
          for (std::size_t e = 0; e < rm.dh_edges.size(); ++e) {
            refs.push_back(roadmapRef(rm.dh_edges[e]));
            pts.push_back(rm.q[static_cast<std::size_t>(rm.dh_vertices[e + 1])]);
          }
          continue;
        }
        refs.push_back(ref);
      }
      switch (type) {
        case kPre:
          cand = &oc->cands[static_cast<std::size_t>(candOf(n))].cand;
          pre = pts.size();
          pts.push_back(cand->grasp.pregrasp);
          break;
        case kGr:
          gr = pts.size();
          pts.push_back(cand->grasp.grasp);
          break;
        case kLift:
          lift = pts.size();
          pts.push_back(cand->grasp.lift);
          break;
        default:
          if (type == kB && vertOf(n) == 1 && q.kind == ActionKind::Remove) drop = pts.size();
          pts.push_back(rm.q[static_cast<std::size_t>(vertOf(n))]);
      }
    }

    // The answer, phase by phase (each with its own attachment): shortcuts on the search's
    // cover, each certified, and where none applies the search path's own segment, certified
    // (cached across queries). A kept segment that turns out invalid, or hitting more than the
    // search counted, re-runs the search on the corrected labels; in the last round a larger
    // cover is accepted.
    const bool last_round = cround + 1 >= kCertifyRounds;
    // A segment before the grasp that touches the object is invalid for this query; the search
    // sees the certified label and leaves it.
    const auto keepSegment = [&](std::size_t i, ObjectSet& label, const ObjectSet& mask) {
      const SegRef& ref = refs[i];
      if (!ref.label) return false;  // cannot happen: every segment follows an evaluated edge
      if (!*ref.certified) {
        // Roadmap edges serve every object and the motions to the grasp look at this one; a
        // carried object is never reported.
        const auto r =
            detail::certify(world, {q.arm, pts[i], pts[i + 1], ref.attached}, cert_checks);
        *ref.certified = true;
        *ref.label = r.hits;
        *ref.state = r.fixed_collision ? kInvalid : kValid;
        if (ref.roadmap) {
          rm.dh_known = false;  // the drop -> home path may have changed
          rm.invalidations += *ref.state == kInvalid;
        }
      }
      label = *ref.label & mask;
      return *ref.state != kInvalid && (label & self & mask).none() &&
             (last_round || isSubset(label, sr.cover));
    };
    out.clear();
    out_labels.clear();
    out.push_back(pts.front());
    bool redo = false;
    const auto part = [&](std::size_t a, std::size_t b, const collision::Attachment* att,
                          const ObjectSet& mask) {
      for (std::size_t i = a; i < b && !redo;) {
        std::size_t next = i + 1;
        ObjectSet label;
        bool cut = false;
        if (settings.shortcut)
          for (std::size_t j = b; j >= i + 2 && !cut; --j)
            if ((cut =
                     detail::certifiedShortcut(world, {q.arm, pts[i], pts[j], att}, sr.cover, mask,
                                               settings.roadmap_resolution, cert_checks, label)))
              next = j;
        if (!cut && !keepSegment(i, label, mask)) {
          redo = true;
          return;
        }
        out.push_back(pts[next]);
        out_labels.push_back(label);
        i = next;
      }
    };
    part(0, pre, nullptr, keep_before);
    part(pre, gr, nullptr, keep_before);
    grasp_index = out.size() - 1;
    part(gr, lift, &cand->lifting, keep);
    if (q.kind == ActionKind::Remove) {
      part(lift, drop, &cand->attachment, keep);
      release_index = out.size() - 1;
      part(drop, pts.size() - 1, nullptr, keep);
    } else {
      part(lift, pts.size() - 1, &cand->attachment, keep);  // carried home, held there
      release_index = out.size();
    }
    if (!redo) break;
    if (last_round) {
      result.reason = "no certified path";
      result.proven = false;
      return finish(result);
    }
  }

  auto path = std::make_shared<ActionPath>();
  path->arm = q.arm;
  path->object = q.object;
  path->kind = q.kind;
  path->tcp_T_object = cand->attachment.tcp_T_object;
  path->grasp_index = grasp_index;
  path->release_index = release_index;
  path->waypoints = std::move(out);
  // Every segment is certified (a kept edge of the search path, or a certified shortcut): the
  // set is exactly what the path hits.
  for (const auto& l : out_labels) result.blocking_set |= l;
  result.blocking_set &= keep;
  result.status = MotionStatus::Found;
  result.proven = false;  // the smallest set on the roadmap, not over every path
  result.path = std::move(path);
  return finish(result);
}

}  // namespace duet::planning
