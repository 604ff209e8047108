#pragma once

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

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
  /// Wall-clock cap per RRT-Connect call (s); 0: none. The iteration counts above bound every
  /// call; a cap, once reached, makes the answer depend on the machine's speed.
  double rrt_time_limit_s = 0.0;
  bool rrt_stop_at_free = true;  ///< stop trying grasps once an action with an empty set is found
};

/// One declared field of PlannerSettings, in the spirit of OMPL's declared parameters: its
/// name (snake_case, the robot file's key where `robot_key`), the member it sets, the range a
/// value must lie in (inclusive; not used for booleans) and what it means. plannerSettingFields()
/// is the one list that `duet plan`'s flags (`--name-with-dashes`, or `flag`), their `--help`
/// defaults and docs/formats.md's settings table (`duet settings --markdown`) come from.
struct SettingField {
  using Member = std::variant<int PlannerSettings::*, double PlannerSettings::*,
                              bool PlannerSettings::*, std::size_t PlannerSettings::*>;
  std::string_view name;
  Member member;
  double min = 0.0, max = 0.0;
  std::string_view description;
  bool robot_key = false;   ///< a robot description may set it (its value applies first)
  std::string_view flag{};  ///< the `duet plan` flag when not `--` + name with dashes
};

/// Every field of PlannerSettings that a run may set, in the order of the struct. Not listed:
/// kind (`--planner`), seed (`--seed`, else the scene's), grasp (fixed: the reachability check
/// and the planners share it) and mcr_mode.
inline const std::vector<SettingField>& plannerSettingFields() {
  using S = PlannerSettings;
  static const std::vector<SettingField> fields{
      {"resolution", &S::resolution, 1e-4, 1.0,
       "joint resolution of straight-motion checks: no joint moves more than this between "
       "samples (rad)"},
      {"shortcut", &S::shortcut, 0, 0,
       "shortcut planned segments (each shortcut re-checked: no new object, no fixed collision)"},
      {"roadmap_resolution", &S::roadmap_resolution, 1e-3, 3.2,
       "mcr: joint resolution of its edge labels (rad); labels only guide the search, every "
       "path returned is certified continuously"},
      {"roadmap_size", &S::roadmap_size, 1, 1000000,
       "mcr: roadmap samples per arm valid w.r.t. fixed geometry", true},
      {"k_neighbors", &S::k_neighbors, 1, 1000, "mcr: k-nearest edges of each roadmap vertex"},
      {"k_grasp_neighbors", &S::k_grasp_neighbors, 1, 1000,
       "mcr: roadmap vertices each pre-grasp and lift configuration connects to (plus home, "
       "resp. drop)"},
      {"roadmap_budget", &S::roadmap_budget, 1, 1000000,
       "mcr: roadmap vertices per arm it may grow to before answering \"no solution\"", true,
       "--budget"},
      {"densify_samples", &S::densify_samples, 0, 1000000,
       "mcr: samples added when a query finds no path (within the budget)"},
      {"max_densify_rounds", &S::max_densify_rounds, 0, 1000, "mcr: densifications per query"},
      {"sample_half_range", &S::sample_half_range, 0.01, 100.0,
       "mcr: samples are drawn from the joint limits intersected with home +- this (rad)"},
      {"eager_edges", &S::eager_edges, 0, 0,
       "mcr: check every roadmap edge against fixed geometry when the roadmap is built (else "
       "when a search first needs it)"},
      {"threads", &S::threads, 1, 64,
       "mcr: threads answering the arms' queries (one arm each); the answers do not depend on "
       "it"},
      {"max_labels", &S::max_labels, 1, 1e9,
       "mcr: labels of the exact search before it falls back to the greedy one"},
      {"rrt_strict_iterations", &S::rrt_strict_iterations, 0, 1e8,
       "rrtconnect: iterations with removable objects invalidating states"},
      {"rrt_relaxed_iterations", &S::rrt_relaxed_iterations, 0, 1e8,
       "rrtconnect: iterations with only fixed geometry invalidating states"},
      {"rrt_range", &S::rrt_range, 0.0, 100.0,
       "rrtconnect: RRT-Connect's extension distance (rad); 0: OMPL's default"},
      {"rrt_time_limit_s", &S::rrt_time_limit_s, 0.0, 3600.0,
       "rrtconnect: wall-clock cap per RRT-Connect call (s), 0: none; once reached, the answer "
       "depends on the machine's speed"},
      {"rrt_stop_at_free", &S::rrt_stop_at_free, 0, 0,
       "rrtconnect: stop trying grasps once an action with an empty blocking set is found"},
  };
  return fields;
}

/// The field's `duet plan` flag: `flag`, or `--` and the name with dashes.
inline std::string settingFlag(const SettingField& field) {
  if (!field.flag.empty()) return std::string(field.flag);
  std::string out = "--";
  for (char c : field.name) out += c == '_' ? '-' : c;
  return out;
}

/// A number as the docs and `--help` print it (shortest round-trip text of a double: 0.05,
/// 1e-04 as 0.0001, 1e+06 as 1000000).
inline std::string settingNumber(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  return out.str();
}

/// The field's value in `settings` as text ("300", "0.05", "true").
inline std::string settingValue(const SettingField& field, const PlannerSettings& settings = {}) {
  return std::visit(
      [&](auto member) {
        using T = std::remove_cvref_t<decltype(settings.*member)>;
        if constexpr (std::is_same_v<T, bool>) {
          return std::string(settings.*member ? "true" : "false");
        } else if constexpr (std::is_same_v<T, double>) {
          return settingNumber(settings.*member);
        } else {
          return std::to_string(settings.*member);
        }
      },
      field.member);
}

/// The range a value must lie in, as text ("[1, 1000000]", "true or false").
inline std::string settingRange(const SettingField& field) {
  if (std::holds_alternative<bool PlannerSettings::*>(field.member)) return "true or false";
  return "[" + settingNumber(field.min) + ", " + settingNumber(field.max) + "]";
}

/// docs/formats.md's settings table: one row per plannerSettingFields() entry.
inline std::string plannerSettingsMarkdown() {
  std::string out =
      "| setting | `duet plan` flag | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const SettingField& f : plannerSettingFields()) {
    out += "| `" + std::string(f.name) + "` | `" + settingFlag(f) + "` | `" + settingValue(f) +
           "` | " + settingRange(f) + " | " + std::string(f.description);
    if (f.robot_key) out += "; a robot description's `" + std::string(f.name) + "` sets it first";
    out += " |\n";
  }
  return out;
}

}  // namespace duet::planning
