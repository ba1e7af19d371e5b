#include "core/escape_roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "core/convex_region.hpp"
#include "core/path_planner.hpp"

namespace formsim {
namespace {

// pushOut steps this far past the boundary [m], so the result is free, not on the boundary.
constexpr double kPushPast = 1e-6;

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
  for (const ConvexRegion& h : hulls_)
    for (const Vec2& v : h.v)
      if (isFree(v)) nodes_.push_back(v);
  adjacency_.resize(nodes_.size());
  for (std::size_t a = 0; a < nodes_.size(); ++a)
    for (std::size_t b = a + 1; b < nodes_.size(); ++b)
      if (visible(nodes_[a], nodes_[b])) {
        const double d = (nodes_[b] - nodes_[a]).norm();
        adjacency_[a].push_back({static_cast<int>(b), d});
        adjacency_[b].push_back({static_cast<int>(a), d});
      }
  for (auto& list : adjacency_) std::sort(list.begin(), list.end());
}

bool EscapeRoadMap::isFree(const Vec2& p) const {
  for (const ConvexRegion& h : hulls_)
    if (strictlyInside(h, p)) return false;
  return true;
}

bool EscapeRoadMap::visible(const Vec2& a, const Vec2& b) const {
  for (const ConvexRegion& h : hulls_)
    if (entersInterior(h, a, b)) return false;
  return true;
}

double EscapeRoadMap::firstEntry(const Vec2& a, const Vec2& b) const {
  double first = 1.0;
  const Vec2 d = b - a;
  for (const ConvexRegion& h : hulls_) {
    if (!entersInterior(h, a, b)) continue;
    // Entry parameter: the largest t of the half-planes the segment enters (den > 0).
    double t0 = 0.0;
    bool starts_inside = true;
    for (std::size_t k = 0; k < h.v.size(); ++k) {
      const double side = h.n[k].dot(a - h.v[k]);
      if (side <= kInsideEps) starts_inside = false;
      const double den = h.n[k].dot(d);
      if (den > 0.0) t0 = std::max(t0, (kInsideEps - side) / den);
    }
    if (!starts_inside) first = std::min(first, t0);
  }
  return first;
}

Vec2 EscapeRoadMap::pushOut(const Vec2& p) const {
  Vec2 q = p;
  for (int round = 0; round < 4; ++round) {
    const ConvexRegion* in = nullptr;
    for (const ConvexRegion& h : hulls_) {
      if (strictlyInside(h, q)) {
        in = &h;
        break;
      }
    }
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
  std::vector<char> goal_sees(n, 0);
  for (std::size_t k = 0; k < n; ++k) goal_sees[k] = visible(nodes_[k], goal) ? 1 : 0;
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
        if (visible(start, nodes_[w])) relax(u, w, (nodes_[w] - start).norm());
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
