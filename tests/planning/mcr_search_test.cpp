#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "duet/planning/mcr_search.hpp"

namespace duet::planning {
namespace {

/// An explicit undirected labelled graph; `lazy` edges report no label until evaluated.
struct ExplicitGraph {
  struct Edge {
    int u, v;
    double length;
    ObjectSet label;
    bool valid = true;
    bool evaluated = false;
  };
  int n = 0;
  std::vector<Edge> edges;
  std::vector<std::vector<int>> adj;
  std::vector<bool> goal;
  bool lazy = false;
  std::vector<double> h;          // per node; empty: 0
  std::vector<ObjectSet> bounds;  // per edge, reported while unevaluated; empty: none

  template <class F>
  void forEachEdge(std::uint64_t u, F&& f) {
    for (int e : adj[u]) {
      const Edge& ed = edges[e];
      if (ed.evaluated && !ed.valid) continue;
      const int v = ed.u == static_cast<int>(u) ? ed.v : ed.u;
      f(static_cast<std::uint64_t>(v), ed.length, static_cast<std::uint64_t>(e),
        (!lazy || ed.evaluated) && ed.valid ? &ed.label : nullptr,
        bounds.empty() ? nullptr : &bounds[static_cast<std::size_t>(e)]);
    }
  }
  bool evaluateEdge(std::uint64_t token, ObjectSet& label) {
    Edge& e = edges[token];
    e.evaluated = true;
    label = e.label;
    return e.valid;
  }
  bool isGoal(std::uint64_t node) const { return goal[node]; }
  double heuristic(std::uint64_t node) const { return h.empty() ? 0.0 : h[node]; }
  /// Exact distance to a goal over the valid edges, labels ignored (infinite when none is
  /// reachable): the tightest consistent heuristic.
  void exactHeuristic() {
    h.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    for (int v = 0; v < n; ++v)
      if (goal[v]) h[v] = 0.0;
    for (int round = 0; round < n; ++round)  // Bellman-Ford: tiny graphs
      for (const Edge& e : edges)
        if (e.valid) {
          h[e.u] = std::min(h[e.u], h[e.v] + e.length);
          h[e.v] = std::min(h[e.v], h[e.u] + e.length);
        }
  }
  /// Per edge a random subset of its label as the bound known before evaluation.
  void randomBounds(std::mt19937_64& rng) {
    bounds.clear();
    for (const Edge& e : edges) {
      ObjectSet b;
      for (std::size_t o = 0; o < e.label.size(); ++o)
        if (e.label.test(o) && (rng() & 1u)) b.set(o);
      bounds.push_back(b);
    }
  }
  /// A valid, evaluated edge u - v hitting `objects`.
  void add(int u, int v, double length, const std::vector<int>& objects) {
    ObjectSet label;
    for (int o : objects) label.set(static_cast<std::size_t>(o));
    adj[u].push_back(static_cast<int>(edges.size()));
    adj[v].push_back(static_cast<int>(edges.size()));
    edges.push_back({u, v, length, label, true, false});
  }
};

ExplicitGraph randomGraph(std::mt19937_64& rng, int n, int m, int objects, bool lazy) {
  ExplicitGraph g;
  g.n = n;
  g.adj.resize(n);
  g.goal.assign(n, false);
  g.lazy = lazy;
  std::uniform_int_distribution<int> node(0, n - 1), obj(0, objects - 1), nlab(0, 2);
  std::uniform_real_distribution<double> len(0.1, 1.0);
  std::bernoulli_distribution invalid(0.1);
  for (int i = 0; i < m; ++i) {
    ExplicitGraph::Edge e{node(rng), node(rng), len(rng), {}, !invalid(rng), false};
    if (e.u == e.v) continue;
    for (int k = nlab(rng); k > 0; --k) e.label.set(obj(rng));
    g.adj[e.u].push_back(static_cast<int>(g.edges.size()));
    g.adj[e.v].push_back(static_cast<int>(g.edges.size()));
    g.edges.push_back(e);
  }
  g.goal[n - 1] = true;
  if (n > 3) g.goal[n - 2] = true;
  return g;
}

/// Smallest subset S of the labels (outside `ignore`) such that a goal is reachable from 0 using
/// valid edges whose labels lie inside S; -1 when no subset works.
int bruteForceMinCover(const ExplicitGraph& g, int objects, const ObjectSet& ignore) {
  int best = -1;
  for (std::uint32_t mask = 0; mask < (1u << objects); ++mask) {
    ObjectSet allowed = ignore;
    for (int i = 0; i < objects; ++i)
      if (mask & (1u << i)) allowed.set(i);
    const int size = static_cast<int>((allowed & ~ignore).count());
    if (best >= 0 && size >= best) continue;
    std::vector<bool> seen(g.n, false);
    std::vector<int> stack{0};
    seen[0] = true;
    bool reached = false;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      if (g.goal[u]) reached = true;
      for (int e : g.adj[u]) {
        const auto& ed = g.edges[e];
        if (!ed.valid || !isSubset(ed.label, allowed)) continue;
        const int v = ed.u == u ? ed.v : ed.u;
        if (!seen[v]) seen[v] = true, stack.push_back(v);
      }
    }
    if (reached) best = size;
  }
  return best;
}

/// The path really uses valid edges whose labels union to the returned cover.
/// Exact: the length is the shortest over paths through these nodes within the cover; greedy
/// may have taken a longer parallel edge whose label only later joined the cover.
void expectConsistentPath(const ExplicitGraph& g, const McrSearchResult& r, const ObjectSet& ignore,
                          bool exact = true) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), 0u);
  EXPECT_TRUE(g.goal[r.path.back()]);
  ObjectSet cover;
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    // Cheapest valid edge between consecutive nodes whose label lies in the cover.
    double best = -1.0;
    for (int e : g.adj[r.path[i]]) {
      const auto& ed = g.edges[e];
      const auto other =
          static_cast<std::uint64_t>(ed.u == static_cast<int>(r.path[i]) ? ed.v : ed.u);
      if (other != r.path[i + 1] || !ed.valid || !isSubset(ed.label & ~ignore, r.cover)) continue;
      if (best < 0 || ed.length < best) best = ed.length;
      cover |= ed.label & ~ignore;
    }
    ASSERT_GE(best, 0.0) << "no edge " << r.path[i] << "-" << r.path[i + 1];
    length += best;
  }
  EXPECT_TRUE(isSubset(cover, r.cover));
  if (exact)
    EXPECT_NEAR(length, r.length, 1e-9);
  else
    EXPECT_LE(length, r.length + 1e-9);
}

class McrSearchRandom : public ::testing::TestWithParam<bool> {};

TEST_P(McrSearchRandom, ExactMatchesBruteForceOnRandomGraphs) {
  const bool lazy = GetParam();
  std::mt19937_64 rng(42);
  McrSearcher searcher;
  int found = 0, blocked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int objects = 2 + trial % 7;
    ExplicitGraph g = randomGraph(rng, 6 + trial % 15, 10 + trial % 40, objects, lazy);
    ObjectSet ignore;
    if (trial % 3 == 0) ignore.set(0);
    const int expected = bruteForceMinCover(g, objects, ignore);
    const McrSearchResult r = searcher.search(g, 0, ObjectSet{}, ignore, McrMode::Exact);
    if (expected < 0) {
      EXPECT_FALSE(r.found) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(r.found) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(r.cover.count()), expected) << "trial " << trial;
    EXPECT_TRUE((r.cover & ignore).none());
    expectConsistentPath(g, r, ignore);
    ++found;
    if (expected > 0) ++blocked;

    // A heuristic (exact distance, labels ignored; infinite: pruned) and bounds on unevaluated
    // labels change how much is evaluated, never the answer.
    if (lazy) {
      ExplicitGraph gi = g;
      for (auto& e : gi.edges) e.evaluated = false;
      gi.exactHeuristic();
      gi.randomBounds(rng);
      const McrSearchResult ri = searcher.search(gi, 0, ObjectSet{}, ignore, McrMode::Exact);
      ASSERT_TRUE(ri.found) << "trial " << trial;
      EXPECT_EQ(ri.cover.count(), r.cover.count()) << "trial " << trial;
      EXPECT_NEAR(ri.length, r.length, 1e-9) << "trial " << trial;
      expectConsistentPath(gi, ri, ignore);
      EXPECT_LE(ri.edge_evaluations, r.edge_evaluations) << "trial " << trial;
    }

    // Greedy never beats exact and always finds some path when one exists.
    ExplicitGraph g2 = g;
    for (auto& e : g2.edges) e.evaluated = false;
    const McrSearchResult greedy = searcher.search(g2, 0, ObjectSet{}, ignore, McrMode::Greedy);
    ASSERT_TRUE(greedy.found);
    EXPECT_GE(greedy.cover.count(), r.cover.count());
    expectConsistentPath(g2, greedy, ignore, false);
  }
  EXPECT_GT(found, 200);
  EXPECT_GT(blocked, 50);
}

INSTANTIATE_TEST_SUITE_P(EagerAndLazy, McrSearchRandom, ::testing::Values(false, true));

TEST(McrSearch, TiesBrokenByLength) {
  // 0 -> 1 -> 3 (free, length 3) and 0 -> 2 -> 3 (free, length 2) and 0 -> 3 (label {1}, 0.5).
  ExplicitGraph g;
  g.n = 4;
  g.adj.resize(4);
  g.goal = {false, false, false, true};
  auto add = [&](int u, int v, double len, ObjectSet lab) {
    g.adj[u].push_back(static_cast<int>(g.edges.size()));
    g.adj[v].push_back(static_cast<int>(g.edges.size()));
    g.edges.push_back({u, v, len, lab, true, false});
  };
  ObjectSet one;
  one.set(1);
  add(0, 1, 1.5, {});
  add(1, 3, 1.5, {});
  add(0, 2, 1.0, {});
  add(2, 3, 1.0, {});
  add(0, 3, 0.5, one);
  McrSearcher s;
  auto r = s.search(g, 0, ObjectSet{}, ObjectSet{}, McrMode::Exact);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.cover.none());
  EXPECT_NEAR(r.length, 2.0, 1e-12);
  EXPECT_EQ(r.path, (std::vector<std::uint64_t>{0, 2, 3}));
  // With object 1 ignored (gone) the short labelled edge wins.
  ObjectSet gone = one;
  r = s.search(g, 0, ObjectSet{}, gone, McrMode::Exact);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, 0.5, 1e-12);
}

// Among covers of the smallest size the one with fewer `avoid` objects wins, even when longer;
// a larger cover never wins for it. 0 -> 3 directly hits {1} (0.5), via 1 hits {2} (2.0), via
// 2 hits {2, 4} (1.0).
TEST(McrSearch, AvoidBreaksTiesAmongSmallestCoversOnly) {
  ExplicitGraph g;
  g.n = 4;
  g.adj.resize(4);
  g.goal = {false, false, false, true};
  g.add(0, 3, 0.5, {1});
  g.add(0, 1, 1.0, {2});
  g.add(1, 3, 1.0, {});
  g.add(0, 2, 0.5, {2, 4});
  g.add(2, 3, 0.5, {});
  for (McrMode mode : {McrMode::Exact, McrMode::Greedy}) {
    McrSearcher s;
    auto r = s.search(g, 0, ObjectSet{}, ObjectSet{}, mode);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cover.to_ulong(), 0b10u);  // {1}: shortest of the smallest
    ObjectSet avoid;
    avoid.set(1);
    r = s.search(g, 0, ObjectSet{}, ObjectSet{}, mode, 2'000'000, avoid);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cover.to_ulong(), 0b100u);  // {2}: as small, avoids 1
    EXPECT_NEAR(r.length, 2.0, 1e-12);
    avoid.set(2);
    r = s.search(g, 0, ObjectSet{}, ObjectSet{}, mode, 2'000'000, avoid);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cover.count(), 1u);  // never {2, 4} to dodge both
    EXPECT_EQ(r.cover.to_ulong(), 0b10u);
  }
}

TEST(McrSearch, ExactBeatsGreedyOnTheClassicTrap) {
  // Greedy keeps at node 2 the cover {0} (via 1) and loses the route {1} that joins {1} later.
  //   0 -{0}- 1 -- 2 -{1}- 3 (goal) and 0 -{1}- 4 -- 2 (longer).
  ExplicitGraph g;
  g.n = 5;
  g.adj.resize(5);
  g.goal = {false, false, false, true, false};
  g.add(0, 1, 1.0, {0});
  g.add(1, 2, 1.0, {});
  g.add(2, 3, 1.0, {1});
  g.add(0, 4, 1.0, {1});
  g.add(4, 2, 5.0, {});
  McrSearcher s;
  const auto exact = s.search(g, 0, ObjectSet{}, ObjectSet{}, McrMode::Exact);
  ASSERT_TRUE(exact.found);
  EXPECT_EQ(exact.cover.count(), 1u);
  EXPECT_TRUE(exact.cover.test(1));
  const auto greedy = s.search(g, 0, ObjectSet{}, ObjectSet{}, McrMode::Greedy);
  ASSERT_TRUE(greedy.found);
  EXPECT_EQ(greedy.cover.count(), 2u);
}

// A label popped while unevaluated is not evaluated when a label already at its node dominates
// it: its cover can only grow. 0 -> 1 -> 3 (free, 2) reaches 3 first; 0 -> 2 -> 3 (2.5) is then
// dominated, and the lazy edge 2 - 3 stays unevaluated.
TEST(McrSearch, DominatedPendingLabelsAreNotEvaluated) {
  ExplicitGraph g;
  g.n = 5;
  g.adj.resize(5);
  g.goal = {false, false, false, false, true};
  g.lazy = true;
  g.add(0, 1, 1.0, {});
  g.add(0, 2, 1.0, {});
  g.add(1, 3, 1.0, {});
  g.add(2, 3, 1.5, {0});
  g.add(3, 4, 10.0, {});
  McrSearcher s;
  const auto r = s.search(g, 0, ObjectSet{}, ObjectSet{}, McrMode::Exact);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.cover.none());
  EXPECT_EQ(r.path, (std::vector<std::uint64_t>{0, 1, 3, 4}));
  EXPECT_TRUE(g.edges[2].evaluated);
  EXPECT_FALSE(g.edges[3].evaluated);
}

// Nodes with an infinite heuristic (no goal reachable) are never pushed: with the start pruned
// the search fails without evaluating anything.
TEST(McrSearch, InfiniteHeuristicPrunes) {
  ExplicitGraph g;
  g.n = 4;
  g.adj.resize(4);
  g.goal = {false, false, false, true};
  g.lazy = true;
  g.add(0, 1, 0.1, {});
  g.add(1, 2, 0.1, {});
  g.add(2, 3, 5.0, {});
  g.edges[2].valid = false;  // 3 is cut off
  g.exactHeuristic();
  EXPECT_EQ(g.h[0], std::numeric_limits<double>::infinity());
  McrSearcher s;
  const auto r = s.search(g, 0, ObjectSet{}, ObjectSet{}, McrMode::Exact);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.edge_evaluations, 0u);
  for (const auto& e : g.edges) EXPECT_FALSE(e.evaluated);
}

}  // namespace
}  // namespace duet::planning
