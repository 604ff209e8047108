#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_map>
#include <vector>

#include "duet/core/types.hpp"
#include "duet/planning/planner_settings.hpp"

namespace duet::planning {

/// Answer of a minimum-constraint-removal search.
struct McrSearchResult {
  bool found = false;
  bool truncated = false;  ///< the label budget ran out before a goal was reached
  ObjectSet cover;         ///< objects (outside `ignore`) the path's edges hit
  double length = 0.0;
  std::vector<std::uint64_t> path;    ///< nodes, start first, goal last
  std::vector<std::uint64_t> tokens;  ///< tokens of the edges between them (path.size() - 1)
  std::size_t expansions = 0;
  std::size_t labels = 0;
  std::size_t edge_evaluations = 0;
};

/// Minimum-constraint-removal search (Hauser, "The minimum constraint removal problem with
/// three robotics applications", IJRR 2014) over an implicit graph whose edges carry labels
/// (sets of objects). Finds a start-to-goal path minimising first the size of the union of its
/// labels (the cover), then how many objects of `avoid` the cover holds, then its length.
/// Best-first on (|cover|, |cover & avoid|, length + heuristic); in Exact mode each node keeps
/// every non-dominated (cover, length) label, (C', g') dominating (C, g) when C' is a subset of
/// C and g' <= g; in Greedy mode one label per node.
///
/// Edge labels may be unknown until evaluated: such edges are pushed with the parent's cover
/// (a lower bound) and evaluated only when popped (lazy evaluation).
///
/// The Graph provides:
///   template <class F> void forEachEdge(std::uint64_t u, F&& f);
///       calls f(std::uint64_t v, double length, std::uint64_t token, const ObjectSet* label,
///       const ObjectSet* bound): label null when not evaluated yet, bound (may be null) a
///       subset of the label known without evaluating it; edges known to be invalid are not
///       reported.
///   bool evaluateEdge(std::uint64_t token, ObjectSet& label);  // false: edge invalid
///   bool isGoal(std::uint64_t node) const;
///   double heuristic(std::uint64_t node) const;  // consistent lower bound on remaining length;
///                                                // infinite: no goal reachable (pruned)
///
/// The searcher keeps its scratch memory between calls (reuse one per thread).
class McrSearcher {
 public:
  template <class Graph>
  McrSearchResult search(Graph& graph, std::uint64_t start, const ObjectSet& start_label,
                         const ObjectSet& ignore, McrMode mode, std::size_t max_labels = 2'000'000,
                         const ObjectSet& avoid = {});

 private:
  enum class LabelState : std::uint8_t { Pending, Alive, Dead };
  // The cover last: the dominance test reads state and g first, and most labels it meets
  // fail on g, so they cost one cache line and not the cover's (64 bytes at 512 objects).
  struct Label {
    std::uint64_t node;
    double g;
    std::uint64_t token;
    std::int32_t parent;
    LabelState state;
    ObjectSet cover;
  };
  struct Entry {
    std::uint32_t count;
    std::uint32_t avoided;
    double f;
    std::int32_t label;
    bool operator>(const Entry& o) const {
      if (count != o.count) return count > o.count;
      if (avoided != o.avoided) return avoided > o.avoided;
      if (f != o.f) return f > o.f;
      return label > o.label;  // deterministic: older first
    }
  };

  bool dominated(std::uint64_t node, const ObjectSet& cover, double g, McrMode mode);
  void insert(std::int32_t label, McrMode mode);
  /// Greedy mode's order of two labels at a node: (|cover|, |cover & avoid|, g).
  bool greedyBetter(const Label& a, const ObjectSet& cover, double g) const {
    const std::size_t x = a.cover.count(), y = cover.count();
    if (x != y) return x < y;
    const std::size_t ax = (a.cover & avoid_).count(), ay = (cover & avoid_).count();
    return ax < ay || (ax == ay && a.g <= g);
  }

  ObjectSet avoid_;

  std::vector<Label> labels_;
  /// Per node reached, the index of its list of labels in lists_ (lists_ keeps its memory from
  /// search to search; the first lists_used_ are this search's).
  std::unordered_map<std::uint64_t, std::int32_t> at_node_;
  std::vector<std::vector<std::int32_t>> lists_;
  std::size_t lists_used_ = 0;
  std::vector<Entry> heap_;
};

inline bool McrSearcher::dominated(std::uint64_t node, const ObjectSet& cover, double g,
                                   McrMode mode) {
  auto it = at_node_.find(node);
  if (it == at_node_.end()) return false;
  for (std::int32_t id : lists_[static_cast<std::size_t>(it->second)]) {
    const Label& l = labels_[static_cast<std::size_t>(id)];
    if (l.state != LabelState::Alive) continue;
    if (mode == McrMode::Exact) {
      if (l.g <= g && isSubset(l.cover, cover)) return true;
    } else if (greedyBetter(l, cover, g)) {
      return true;
    }
  }
  return false;
}

inline void McrSearcher::insert(std::int32_t label, McrMode mode) {
  Label& nl = labels_[static_cast<std::size_t>(label)];
  const auto [it, fresh] = at_node_.try_emplace(nl.node, static_cast<std::int32_t>(lists_used_));
  if (fresh) {
    if (lists_used_ == lists_.size()) lists_.emplace_back();
    lists_[lists_used_++].clear();
  }
  auto& list = lists_[static_cast<std::size_t>(it->second)];
  std::size_t keep = 0;
  for (std::int32_t id : list) {
    Label& l = labels_[static_cast<std::size_t>(id)];
    bool kill = false;
    if (l.state == LabelState::Alive) {
      kill = mode == McrMode::Greedy || (nl.g <= l.g && isSubset(nl.cover, l.cover));
      if (kill) l.state = LabelState::Dead;
    }
    if (!kill && l.state == LabelState::Alive) list[keep++] = id;
  }
  list.resize(keep);
  list.push_back(label);
  nl.state = LabelState::Alive;
}

template <class Graph>
McrSearchResult McrSearcher::search(Graph& graph, std::uint64_t start, const ObjectSet& start_label,
                                    const ObjectSet& ignore, McrMode mode, std::size_t max_labels,
                                    const ObjectSet& avoid) {
  McrSearchResult result;
  avoid_ = avoid & ~ignore;
  labels_.clear();
  at_node_.clear();
  lists_used_ = 0;
  heap_.clear();
  const ObjectSet keep = ~ignore;
  const auto push = [&](std::int32_t id) {
    const Label& l = labels_[static_cast<std::size_t>(id)];
    const double h = graph.heuristic(l.node);
    if (!(h < std::numeric_limits<double>::infinity())) return;  // no goal reachable from here
    heap_.push_back({static_cast<std::uint32_t>(l.cover.count()),
                     static_cast<std::uint32_t>((l.cover & avoid_).count()), l.g + h, id});
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>{});
  };
  labels_.push_back({start, 0.0, 0, -1, LabelState::Pending, start_label & keep});
  insert(0, mode);
  push(0);

  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>{});
    const Entry top = heap_.back();
    heap_.pop_back();
    const std::int32_t id = top.label;
    Label* l = &labels_[static_cast<std::size_t>(id)];
    if (l->state == LabelState::Dead) continue;
    if (l->state == LabelState::Pending) {
      // Its cover can only grow: a label dominated already needs no evaluation.
      if (dominated(l->node, l->cover, l->g, mode)) {
        l->state = LabelState::Dead;
        continue;
      }
      ObjectSet edge_label;
      ++result.edge_evaluations;
      if (!graph.evaluateEdge(l->token, edge_label)) {
        l->state = LabelState::Dead;
        continue;
      }
      l = &labels_[static_cast<std::size_t>(id)];
      const ObjectSet cover = l->cover | (edge_label & keep);
      const bool grew = cover != l->cover;
      l->cover = cover;
      if (dominated(l->node, l->cover, l->g, mode)) {
        l->state = LabelState::Dead;
        continue;
      }
      insert(id, mode);
      if (grew) {
        push(id);
        continue;
      }
      l = &labels_[static_cast<std::size_t>(id)];
    }
    ++result.expansions;
    if (graph.isGoal(l->node)) {
      result.found = true;
      result.cover = l->cover;
      result.length = l->g;
      for (std::int32_t p = id; p >= 0; p = labels_[static_cast<std::size_t>(p)].parent) {
        result.path.push_back(labels_[static_cast<std::size_t>(p)].node);
        if (p != 0) result.tokens.push_back(labels_[static_cast<std::size_t>(p)].token);
      }
      std::reverse(result.path.begin(), result.path.end());
      std::reverse(result.tokens.begin(), result.tokens.end());
      break;
    }
    if (labels_.size() > max_labels) {
      result.truncated = true;
      break;
    }
    const std::uint64_t u = l->node;
    const ObjectSet ucover = l->cover;
    const double ug = l->g;
    graph.forEachEdge(u, [&](std::uint64_t v, double length, std::uint64_t token,
                             const ObjectSet* label, const ObjectSet* bound) {
      const ObjectSet* known = label ? label : bound;
      const ObjectSet cover = known ? (ucover | (*known & keep)) : ucover;
      const double g = ug + length;
      if (dominated(v, cover, g, mode)) return;
      const auto nid = static_cast<std::int32_t>(labels_.size());
      labels_.push_back({v, g, token, id, LabelState::Pending, cover});
      if (label) insert(nid, mode);
      push(nid);
    });
  }
  result.labels = labels_.size();
  return result;
}

}  // namespace duet::planning
