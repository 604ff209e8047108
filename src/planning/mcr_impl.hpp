#pragma once

// McrPlanner's state and its parts: the roadmap (mcr_roadmap.cpp), the per-object caches of the
// layered graph (mcr_layered_graph.cpp), the query (mcr_query.cpp). Private to src/planning.

#include <array>
#include <vector>

#include "duet/planning/mcr_planner.hpp"
#include "duet/planning/mcr_search.hpp"
#include "mcr_layered_graph.hpp"
#include "mcr_roadmap.hpp"

namespace duet::planning {

struct McrPlanner::Impl {
  using Roadmap = detail::mcr::Roadmap;
  using ObjectCache = detail::mcr::ObjectCache;
  using LayerCosts = detail::mcr::LayerCosts;

  PlannerSettings settings;
  PlanningWorld& world;
  std::array<Roadmap, kNumArms> roadmaps;
  std::array<std::vector<ObjectCache>, kNumArms> objects;
  std::array<McrSearcher, kNumArms> searchers;   // per arm: arms may be queried concurrently
  std::array<LayerCosts, kNumArms> layer_costs;  // per arm: the current query's heuristic

  Impl(const PlannerSettings& s, PlanningWorld& w) : settings(s), world(w) {
    for (auto& o : objects) o.resize(static_cast<std::size_t>(w.numObjects()));
  }

  // ---- the roadmap (mcr_roadmap.cpp) ----

  /// `arm`'s roadmap, built on first use: home, drop and settings.roadmap_size samples valid
  /// w.r.t. fixed geometry, each joined to its k nearest.
  Roadmap& roadmap(ArmId arm);
  int addVertex(Roadmap& rm, const JointVector& q, const ObjectSet& label);
  /// Draws samples until `count` more vertices valid w.r.t. fixed geometry exist.
  void sampleVertices(ArmId arm, Roadmap& rm, int count);
  /// Draws samples around `anchors` (round robin, Gaussian per joint with a standard deviation
  /// cycling through 0.1, 0.3, 0.7) until `count` more vertices valid w.r.t. fixed geometry
  /// exist.
  void sampleNear(ArmId arm, Roadmap& rm, const std::vector<const JointVector*>& anchors,
                  int count);
  /// The k nearest vertices of q among the first `limit` (ties by index), excluding `self`.
  const std::vector<std::pair<double, int>>& nearest(Roadmap& rm, const JointVector& q, int limit,
                                                     int self, int k_wanted = -1);
  void addEdge(Roadmap& rm, int u, int v);
  /// Vertices from `first` on connect to their k nearest (old vertices gain edges to close new
  /// ones).
  void connectVertices(Roadmap& rm, int first);
  /// connectVertices, then the graph's caches are renewed.
  void connectNew(ArmId arm, Roadmap& rm, int first);
  /// Adds up to `count` vertices valid w.r.t. fixed geometry: with anchors, each anchor itself
  /// (where new and valid) and Gaussian samples around them for half, uniform samples for the
  /// rest; then connects them.
  void growBy(ArmId arm, Roadmap& rm, int count, const std::vector<JointVector>& anchors);
  /// One step of the budget (MotionPlanner::expand): doubles a built roadmap, up to
  /// settings.roadmap_budget vertices, half of the new vertices around the grasps of the
  /// objects queried so far (where the narrow passages are: under a shelf's board, between
  /// close objects), half uniform. Vertices, edges and grasp connections are only ever added,
  /// so every path of the smaller graph is still there: a query's smallest blocking set can
  /// only shrink.
  bool grow(ArmId arm);
  /// A query that found no path at all adds settings.densify_samples vertices (within the
  /// budget), half around its object's grasps; false when the budget is spent.
  bool densify(ArmId arm, Roadmap& rm, const ObjectCache& object);
  int budgetVertices() const {
    return std::max(settings.roadmap_budget, settings.roadmap_size + 2);  // + home and drop
  }

  // ---- the per-object part of the layered graph (mcr_layered_graph.cpp) ----

  /// `object`'s candidates for `arm` (loaded once) with their connections to the current
  /// roadmap (renewed when it grew; connections are never dropped).
  ObjectCache& objectCache(ArmId arm, ObjectId object, Roadmap& rm);

  // ---- the query (mcr_query.cpp) ----

  /// The best drop -> home path over the roadmap with nothing gone (cached until the roadmap
  /// changes); used directly when it is free.
  void ensureDropHome(ArmId arm, Roadmap& rm);
  MotionResult query(const MotionQuery& query);
  struct QueryRun;  ///< one query's steps (mcr_query.cpp)
};

}  // namespace duet::planning
