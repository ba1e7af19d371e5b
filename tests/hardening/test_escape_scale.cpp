// The escape road map at scale (issue 26: 2,000 obstacles took 465 s for 40 steps and ignored
// Ctrl-C). Its grid and its reduced edge set must change no answer: every query is compared
// with a test of every hull (the road map as it was), paths with A* over the full visibility
// graph. Its cost is asserted as counts, not times: the segment–hull tests per tested node
// pair stay flat as the field grows, and most node pairs are never tested. A stop request
// during the build ends it with StopRequested.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "core/convex_region.hpp"
#include "core/escape_roadmap.hpp"
#include "core/path_planner.hpp"
#include "core/stop_request.hpp"

namespace formsim {
namespace {

constexpr double kClearance = 0.5;  // [m] chassis 0.4 + margin 0.1, the escape defaults
constexpr int kSegments = 12;

/// tests/hardening/obstacle_field.py's layout: `n` trees on a jittered grid 2.5 m apart, rows
/// alternating above and below a free lane, from the same fixed LCG.
std::vector<Obstacle> field(int n) {
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = (1103515245u * state + 12345u) % 2147483648u;
    return static_cast<double>(state) / 2147483648.0;
  };
  std::vector<Obstacle> out;
  for (int row = 0; static_cast<int>(out.size()) < n; ++row) {
    const double y0 = (3.0 + 2.5 * (row / 2)) * (row % 2 == 0 ? 1 : -1);
    for (int c = 0; c < 50 && static_cast<int>(out.size()) < n; ++c) {
      const double x = -10.0 + 2.5 * c + 0.6 * (uniform() - 0.5);
      const double y = y0 + 0.6 * (uniform() - 0.5);
      Obstacle o;
      o.shape = CircleObstacle{Vec2(x, y), 0.3 + 0.3 * uniform()};
      out.push_back(o);
    }
  }
  // A wall of joined segments and a box: hulls that meet (nodes that are not alone).
  Obstacle wall;
  wall.shape = WallObstacle{{{-12, -1}, {-12, 1}, {-11, 1.5}}, false};
  out.push_back(wall);
  Obstacle box;
  box.shape = BoxObstacle{Vec2(20, 0.9), Vec2(1, 0.5), 0.3};
  out.push_back(box);
  return out;
}

/// The hulls as the road map makes them (its private ones, rebuilt from the public parts).
std::vector<ConvexRegion> hullsOf(const std::vector<Obstacle>& obstacles) {
  PlannerConfig config;
  config.circle_segments = kSegments;
  std::vector<ConvexRegion> hulls;
  for (std::vector<Vec2>& v : inflatedObstacles(obstacles, kClearance, config))
    if (v.size() >= 3) hulls.push_back(makeConvexRegion(std::move(v)));
  return hulls;
}

/// The road map before issue 26: every query tests every hull, every visible node pair is
/// an edge.
struct BruteForce {
  std::vector<ConvexRegion> hulls;
  std::vector<Vec2> nodes;
  std::vector<std::vector<std::pair<int, double>>> adjacency;

  explicit BruteForce(const std::vector<Obstacle>& obstacles) : hulls(hullsOf(obstacles)) {
    for (const ConvexRegion& h : hulls)
      for (const Vec2& v : h.v)
        if (isFree(v)) nodes.push_back(v);
    adjacency.resize(nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (std::size_t b = a + 1; b < nodes.size(); ++b)
        if (visible(nodes[a], nodes[b])) {
          const double d = (nodes[b] - nodes[a]).norm();
          adjacency[a].push_back({static_cast<int>(b), d});
          adjacency[b].push_back({static_cast<int>(a), d});
        }
    for (auto& list : adjacency) std::sort(list.begin(), list.end());
  }
  bool isFree(const Vec2& p) const {
    for (const ConvexRegion& h : hulls)
      if (strictlyInside(h, p)) return false;
    return true;
  }
  bool visible(const Vec2& a, const Vec2& b) const {
    for (const ConvexRegion& h : hulls)
      if (entersInterior(h, a, b)) return false;
    return true;
  }
  std::optional<std::vector<Vec2>> path(const Vec2& start, const Vec2& goal) const {
    if (visible(start, goal)) return std::vector<Vec2>{start, goal};
    const std::size_t n = nodes.size(), s = n, gn = n + 1;
    std::vector<char> goal_sees(n);
    for (std::size_t k = 0; k < n; ++k) goal_sees[k] = visible(nodes[k], goal);
    auto point = [&](std::size_t k) -> const Vec2& { return k == s ? start : k == gn ? goal : nodes[k]; };
    std::vector<double> g(n + 2, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> parent(n + 2, n + 2);
    std::vector<char> closed(n + 2, 0);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[s] = 0;
    open.push({(goal - start).norm(), s});
    auto relax = [&](std::size_t u, std::size_t w, double len) {
      const double cand = g[u] + len;
      if (closed[w] || !(cand < g[w])) return;
      g[w] = cand;
      parent[w] = u;
      open.push({cand + (goal - point(w)).norm(), w});
    };
    while (!open.empty()) {
      const auto [f, u] = open.top();
      open.pop();
      if (closed[u]) continue;
      closed[u] = 1;
      if (u == gn) break;
      if (u == s) {
        for (std::size_t w = 0; w < n; ++w)
          if (visible(start, nodes[w])) relax(u, w, (nodes[w] - start).norm());
        continue;
      }
      for (const auto& [w, d] : adjacency[u]) relax(u, static_cast<std::size_t>(w), d);
      if (goal_sees[u]) relax(u, gn, (goal - nodes[u]).norm());
    }
    if (!closed[gn]) return std::nullopt;
    std::vector<Vec2> out;
    for (std::size_t k = gn; k != s; k = parent[k]) out.push_back(point(k));
    out.push_back(start);
    std::reverse(out.begin(), out.end());
    return out;
  }
};

/// Deterministic points over the field's box (a second LCG).
struct Points {
  std::uint64_t state = 777;
  Vec2 next() {
    auto u = [&] {
      state = (6364136223846793005ull * state + 1442695040888963407ull);
      return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    const double x = -14.0 + 144.0 * u();
    const double y = -12.0 + 24.0 * u();
    return {x, y};
  }
};

TEST(EscapeScale, GridAndReducedEdgesGiveTheAnswersOfTestingEveryHull) {
  const std::vector<Obstacle> obstacles = field(120);
  const EscapeRoadMap map(obstacles, kClearance, kSegments);
  const BruteForce brute(obstacles);
  ASSERT_EQ(map.nodeCount(), brute.nodes.size());
  Points pts;
  int paths = 0, detours = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 a = pts.next();
    // Long and short segments, and ones that run exactly along a hull edge or through a node.
    const Vec2 b = k % 3 == 0 ? Vec2(a + 0.05 * (pts.next() - a)) : k % 7 == 0 ? brute.nodes[k % brute.nodes.size()] : pts.next();
    ASSERT_EQ(map.isFree(a), brute.isFree(a)) << k;
    ASSERT_EQ(map.visible(a, b), brute.visible(a, b)) << k;
    const Vec2 pa = map.pushOut(a);
    // pushOut's first hull is the lowest index holding the point, as a scan of all would find.
    if (brute.isFree(a)) {
      ASSERT_EQ(pa, a);
    }
    if (k % 10 != 0) continue;
    const Vec2 start = map.pushOut(a), goal = map.pushOut(b);
    const auto got = map.path(start, goal);
    const auto want = brute.path(start, goal);
    ASSERT_EQ(got.has_value(), want.has_value()) << k;
    ++paths;
    if (!got) continue;
    detours += got->size() > 2 ? 1 : 0;
    ASSERT_EQ(*got, *want) << "path " << k << ": the reduced graph must give the same shortest path, point for point";
  }
  EXPECT_GT(detours, 50) << "the queries must exercise detours, not only straight lines (" << paths << " paths)";
}

TEST(EscapeScale, FirstEntryMatchesTestingEveryHull) {
  const std::vector<Obstacle> obstacles = field(120);
  const EscapeRoadMap map(obstacles, kClearance, kSegments);
  const std::vector<ConvexRegion> hulls = hullsOf(obstacles);
  Points pts;
  int entered = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 a = pts.next(), b = pts.next();
    // The hulls' entries, each as the road map computes it (the largest entering half-plane t).
    double want = 1.0;
    for (const ConvexRegion& h : hulls) {
      if (!entersInterior(h, a, b)) continue;
      double t0 = 0.0;
      bool inside = true;
      for (std::size_t e = 0; e < h.v.size(); ++e) {
        const double side = h.n[e].dot(a - h.v[e]);
        if (side <= kInsideEps) inside = false;
        const double den = h.n[e].dot(b - a);
        if (den > 0.0) t0 = std::max(t0, (kInsideEps - side) / den);
      }
      if (!inside) want = std::min(want, t0);
    }
    entered += want < 1.0 ? 1 : 0;
    ASSERT_EQ(map.firstEntry(a, b), want) << k;
  }
  EXPECT_GT(entered, 500);
}

TEST(EscapeScale, SegmentTestsPerNodePairStayFlatAsTheFieldGrows) {
  // Before issue 26 each node pair tested every hull until one blocked it (up to
  // pairs × hulls). Now only pairs on a supporting line are tested at all, and each test reads
  // the hulls of the cells along the segment up to the first that blocks it.
  const EscapeRoadMap small(field(100), kClearance, kSegments), large(field(800), kClearance, kSegments);
  const EscapeRoadMapStats& s = small.buildStats();
  const EscapeRoadMapStats& l = large.buildStats();
  for (const EscapeRoadMapStats* st : {&s, &l}) {
    EXPECT_LT(st->tested_pairs * 10, st->node_pairs) << "most pairs cross a corner and are never tested";
    EXPECT_GT(st->edges, 0);
  }
  const double per_pair_small = static_cast<double>(s.hull_tests) / static_cast<double>(s.tested_pairs);
  const double per_pair_large = static_cast<double>(l.hull_tests) / static_cast<double>(l.tested_pairs);
  // 8× the hulls: a test of every hull would read 8× as many per pair.
  EXPECT_LT(per_pair_large, 2.0 * per_pair_small) << per_pair_small << " -> " << per_pair_large;
  EXPECT_LT(static_cast<double>(l.hull_tests), 0.01 * static_cast<double>(l.node_pairs) * large.hullCount())
      << "at least 100× fewer segment tests than pairs × hulls";
}

std::atomic<int> g_stop_after{-1};
bool stopAfterSomeCalls() { return g_stop_after.fetch_sub(1) <= 0; }

TEST(EscapeScale, AStopRequestEndsTheBuild) {
  g_stop_after = 50;  // the build asks once per node row: stop 50 rows in
  const StopQuery before = setStopQuery(&stopAfterSomeCalls);
  EXPECT_THROW(EscapeRoadMap(field(400), kClearance, kSegments), StopRequested);
  setStopQuery(before);
  // Without a query nothing stops.
  EXPECT_NO_THROW(EscapeRoadMap(field(50), kClearance, kSegments));
}

}  // namespace
}  // namespace formsim
