#pragma once

// mcr's roadmap of one arm: vertices valid w.r.t. fixed geometry, k-nearest edges with lazily
// computed labels, the cached drop -> home path and the roadmap distances the search's
// heuristic uses. Private to src/planning (McrPlanner, docs/architecture.md).

#include <cstdint>
#include <limits>
#include <random>
#include <unordered_set>
#include <utility>
#include <vector>

#include "duet/core/types.hpp"
#include "duet/planning/mcr_planner.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/planning/planning_world.hpp"

namespace duet::planning::detail::mcr {

/// What is known of an edge's label (roadmap edge, grasp connection, approach, lift, carry).
enum EdgeState : std::uint8_t { kUnknown = 0, kValid = 1, kInvalid = 2 };

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Uniform double in [0, 1) from 53 random bits (same on every platform).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

struct Edge {
  int u, v;
  double len;
  std::uint8_t state;
  bool certified = false;  ///< label and state come from PlanningWorld::certifyMotion
  ObjectSet label;         // last: walking the edges reads the fields above
};

/// Vertex 0 is home, vertex 1 the drop configuration.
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

/// Labels roadmap edge `e` of `arm` (sampled at settings.roadmap_resolution against the world).
void evaluateRoadmapEdge(PlanningWorld& world, const PlannerSettings& settings, ArmId arm,
                         Roadmap& rm, Edge& e);

/// Renews rm.d_home and rm.d_drop (roadmap distances to home and to drop over the edges not
/// known invalid) when edges were added or found invalid since they were computed.
void updateRoadmapDistances(Roadmap& rm);

}  // namespace duet::planning::detail::mcr
