#pragma once

#include <cstdint>
#include <string>

#include "duet/grasp/grasps.hpp"
#include "duet/planning/motion_planner.hpp"

namespace duet::planning {

/// Which geometric planner answers the task graph's queries (`--planner`).
enum class PlannerKind {
  Mcr,         ///< Duet's minimum-constraint-removal roadmap planner (default)
  RrtConnect,  ///< the paper's method: OMPL RRT-Connect per grasp, blocking set along the path
};

/// How the MCR search keeps covers per vertex (Hauser, IJRR 2014).
enum class McrMode {
  Exact,   ///< every non-dominated (cover, length) label per vertex: minimum cover guaranteed
  Greedy,  ///< one label per vertex: faster, may return a larger cover
};

/// Settings of both geometric planners (aggregate with defaults).
struct PlannerSettings {
  PlannerKind kind = PlannerKind::Mcr;
  std::uint64_t seed = 1;
  /// Straight motions are checked so that no joint moves more than this between samples (rad).
  double resolution = 0.05;
  /// Shortcut planned segments (each shortcut re-checked: no new object, no fixed collision).
  bool shortcut = true;
  grasp::GraspSettings grasp;

  // --- mcr ---
  McrMode mcr_mode = McrMode::Exact;
  /// The joint resolution of mcr's edge labels (roadmap, grasp connections, carrying). Labels
  /// only guide the search: every path returned is certified continuously, so a coarser label
  /// costs a re-search at worst, never a missed collision.
  double roadmap_resolution = 0.2;
  int roadmap_size = 300;  ///< samples per arm valid w.r.t. fixed geometry
  int k_neighbors = 8;     ///< k-nearest edges of each vertex
  /// Roadmap vertices each grasp's pre-grasp and lift configurations connect to (plus home,
  /// resp. drop, always).
  int k_grasp_neighbors = 5;
  /// mcr's budget (`--budget`, robot-file key `roadmap_budget`): vertices per arm its roadmap
  /// may grow to before the task planner answers "no solution" (MotionPlanner::expand doubles
  /// the roadmap, up to this). A value below roadmap_size means roadmap_size: no growth.
  int roadmap_budget = 4800;
  int densify_samples = 300;  ///< samples added when a query fails to connect
  int max_densify_rounds = 2;
  /// Samples are drawn from the joint limits intersected with home +- this (rad); the grasp
  /// configurations are shifted by multiples of 2 pi towards home (same pose) where limits allow.
  double sample_half_range = 3.2;
  /// Check every roadmap edge against fixed geometry when the roadmap is built (true), or
  /// lazily when a search first needs it (false). Labels are cached either way.
  bool eager_edges = true;
  /// MotionPlanner::queryAll answers the arms' queries on this many threads (one arm each)
  /// when the world allows it (PlanningWorld::concurrentArms); 1: on the caller's thread.
  int threads = 2;
  std::size_t max_labels = 2'000'000;  ///< exact search falls back to greedy beyond this

  // --- rrtconnect ---
  int rrt_strict_iterations = 1500;   ///< removable objects invalidate states
  int rrt_relaxed_iterations = 6000;  ///< only fixed geometry invalidates states
  double rrt_range = 0.0;             ///< RRT-Connect extension distance (rad); 0: OMPL default
  /// Safety cap per RRT-Connect call (s); deterministic as long as it is not reached.
  double rrt_time_limit_s = 5.0;
  bool rrt_stop_at_free = true;  ///< stop trying grasps once an action with an empty set is found
};

}  // namespace duet::planning
