#include "core/escape_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "core/convex_region.hpp"
#include "core/path_planner.hpp"
#include "core/stop_request.hpp"

namespace formsim {
namespace {

// pushOut steps this far past the boundary [m], so the result is free, not on the boundary.
constexpr double kPushPast = 1e-6;

// A line within this angle [rad] of a node's hull edge counts as supporting (kept): rounding
// of the corner's unit vectors and of kInsideEps grazing is far below it.
constexpr double kTurnTolerance = 1e-6;

// A segment meets a hull that spans several grid cells once per cell; the last few such hulls
// are remembered so that each is tested once (a short list: they are met in neighbouring cells).
constexpr int kSeenHulls = 32;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

EscapeRoadMap::EscapeRoadMap(const std::vector<Obstacle>& obstacles, double clearance, int circle_segments)
    : clearance_(clearance) {
  if (!(clearance > 0.0) || !std::isfinite(clearance))
    throw std::invalid_argument("escape road map: clearance must be finite and > 0");
  PlannerConfig config;
  config.circle_segments = circle_segments;  // checked by inflatedObstacles (8..256)
  for (std::vector<Vec2>& v : inflatedObstacles(obstacles, clearance, config)) {
    if (v.size() < 3) continue;
    hulls_.push_back(makeConvexRegion(std::move(v)));
  }
  grid_ = HullGrid(hulls_);
  const double pad = grid_.pad();
  for (std::size_t h = 0; h < hulls_.size(); ++h) {
    const ConvexRegion& hull = hulls_[h];
    const std::size_t m = hull.v.size();
    for (std::size_t j = 0; j < m; ++j) {
      const Vec2& v = hull.v[j];
      if (!isFree(v)) continue;
      Corner c;
      c.prev = (hull.v[(j + m - 1) % m] - v).normalized();
      c.next = (hull.v[(j + 1) % m] - v).normalized();
      // Alone: no other hull within pad of v (v outside every other hull grown by pad).
      c.alone = grid_.forEachAt(v, [&](int r) {
        if (static_cast<std::size_t>(r) == h) return true;
        const ConvexRegion& other = hulls_[static_cast<std::size_t>(r)];
        for (std::size_t k = 0; k < other.v.size(); ++k)
          if (other.n[k].dot(v - other.v[k]) <= -pad) return true;  // clearly outside this edge
        return false;
      });
      nodes_.push_back(v);
      corners_.push_back(c);
    }
  }
  adjacency_.resize(nodes_.size());
  for (std::size_t a = 0; a < nodes_.size(); ++a) {
    if (stopRequested()) throw StopRequested("stopped while building the escape road map");
    for (std::size_t b = a + 1; b < nodes_.size(); ++b) {
      ++stats_.node_pairs;
      if (!mayTurnToward(a, nodes_[b]) || !mayTurnToward(b, nodes_[a])) continue;
      ++stats_.tested_pairs;
      if (visibleCounted(nodes_[a], nodes_[b], &stats_.hull_tests)) {
        const double d = (nodes_[b] - nodes_[a]).norm();
        adjacency_[a].push_back({static_cast<int>(b), d});
        adjacency_[b].push_back({static_cast<int>(a), d});
        ++stats_.edges;
      }
    }
  }
  for (auto& list : adjacency_) std::sort(list.begin(), list.end());
}

bool EscapeRoadMap::mayTurnToward(std::size_t k, const Vec2& p) const {
  const Corner& c = corners_[k];
  if (!c.alone) return true;
  const Vec2 d = p - nodes_[k];
  const double s1 = cross(d, c.prev), s2 = cross(d, c.next);
  // The two edges strictly on opposite sides of the line (beyond the tolerance angle): the
  // line crosses the corner.
  const double tol2 = kTurnTolerance * kTurnTolerance * d.squaredNorm();
  const bool crosses = (s1 > 0.0) != (s2 > 0.0) && s1 * s1 > tol2 && s2 * s2 > tol2;
  return !crosses;
}

bool EscapeRoadMap::isFree(const Vec2& p) const { return hullHolding(p) == nullptr; }

const ConvexRegion* EscapeRoadMap::hullHolding(const Vec2& p) const {
  const ConvexRegion* in = nullptr;
  grid_.forEachAt(p, [&](int r) {
    if (!strictlyInside(hulls_[static_cast<std::size_t>(r)], p)) return true;
    in = &hulls_[static_cast<std::size_t>(r)];
    return false;
  });
  return in;
}

bool EscapeRoadMap::visible(const Vec2& a, const Vec2& b) const { return visibleCounted(a, b, nullptr); }

bool EscapeRoadMap::visibleCounted(const Vec2& a, const Vec2& b, std::int64_t* tests) const {
  int seen[kSeenHulls];
  int n_seen = 0;
  return grid_.forEachAlong(a, b, [&](int r) {
    if (grid_.spansCells(r)) {
      for (int i = 0; i < std::min(n_seen, kSeenHulls); ++i)
        if (seen[i] == r) return true;
      seen[n_seen++ % kSeenHulls] = r;
    }
    if (tests) ++*tests;
    return !entersInterior(hulls_[static_cast<std::size_t>(r)], a, b);
  });
}

double EscapeRoadMap::firstEntry(const Vec2& a, const Vec2& b) const {
  double first = 1.0;
  const Vec2 d = b - a;
  int seen[kSeenHulls];
  int n_seen = 0;
  grid_.forEachAlong(a, b, [&](int r) {
    if (grid_.spansCells(r)) {
      for (int i = 0; i < std::min(n_seen, kSeenHulls); ++i)
        if (seen[i] == r) return true;
      seen[n_seen++ % kSeenHulls] = r;
    }
    const ConvexRegion& h = hulls_[static_cast<std::size_t>(r)];
    if (!entersInterior(h, a, b)) return true;
    // Entry parameter: the largest t of the half-planes the segment enters (den > 0).
    double t0 = 0.0;
    bool starts_inside = true;
    for (std::size_t k = 0; k < h.v.size(); ++k) {
      const double side = h.n[k].dot(a - h.v[k]);
      if (side <= kInsideEps) starts_inside = false;
      const double den = h.n[k].dot(d);
      if (den > 0.0) t0 = std::max(t0, (kInsideEps - side) / den);
    }
    // The minimum does not depend on the order the hulls come in.
    if (!starts_inside) first = std::min(first, t0);
    return true;
  });
  return first;
}

Vec2 EscapeRoadMap::pushOut(const Vec2& p) const {
  Vec2 q = p;
  for (int round = 0; round < 4; ++round) {
    const ConvexRegion* in = hullHolding(q);
    if (!in) return q;
    // Inside a convex polygon the nearest boundary point is the foot on the nearest edge line.
    std::size_t best = 0;
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < in->v.size(); ++k) {
      const double s = in->n[k].dot(q - in->v[k]);
      if (s < depth) {
        depth = s;
        best = k;
      }
    }
    q -= (depth + kPushPast) * in->n[best];
  }
  return isFree(q) ? q : p;
}

std::optional<std::vector<Vec2>> EscapeRoadMap::path(const Vec2& start, const Vec2& goal) const {
  if (visible(start, goal)) return std::vector<Vec2>{start, goal};
  // Node indices: the road map's nodes 0..n−1, then start = n, goal = n + 1.
  const std::size_t n = nodes_.size();
  const std::size_t s = n, g_node = n + 1;
  // A path turns at every node it visits, so start and goal link only to nodes they reach on
  // a supporting line (see the header), as the nodes among themselves.
  std::vector<char> goal_sees(n, 0);
  for (std::size_t k = 0; k < n; ++k) goal_sees[k] = mayTurnToward(k, goal) && visible(nodes_[k], goal) ? 1 : 0;
  auto point = [&](std::size_t k) -> const Vec2& { return k == s ? start : k == g_node ? goal : nodes_[k]; };

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n + 2, inf);
  std::vector<std::size_t> parent(n + 2, n + 2);
  std::vector<char> closed(n + 2, 0);
  using Item = std::pair<double, std::size_t>;  // (f, node): ties go to the lower index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[s] = 0.0;
  open.push({(goal - start).norm(), s});
  auto relax = [&](std::size_t u, std::size_t w, double length) {
    const double cand = g[u] + length;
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
    if (u == g_node) break;
    if (u == s) {
      for (std::size_t w = 0; w < n; ++w)
        if (mayTurnToward(w, start) && visible(start, nodes_[w])) relax(u, w, (nodes_[w] - start).norm());
      continue;
    }
    for (const auto& [w, d] : adjacency_[u]) relax(u, static_cast<std::size_t>(w), d);
    if (goal_sees[u]) relax(u, g_node, (goal - nodes_[u]).norm());
  }
  if (!closed[g_node]) return std::nullopt;
  std::vector<Vec2> out;
  for (std::size_t k = g_node; k != s; k = parent[k]) out.push_back(point(k));
  out.push_back(start);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace formsim
