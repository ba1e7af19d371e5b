#include "core/path_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/convex_region.hpp"

namespace formsim {

namespace {

// Zero-thickness walls still block at clearance 0: they are inflated by at least this [m].
constexpr double kMinInflation = 1e-6;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Andrew's monotone chain: counter-clockwise convex hull without collinear points.
std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    const Vec2& p = pts[i];
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

using Hull = ConvexRegion;  // one inflated obstacle

void checkConfig(const PlannerConfig& config) {
  if (config.circle_segments < 8 || config.circle_segments > 256)
    throw std::invalid_argument("path planner: circle_segments must be in 8..256, got " +
                                std::to_string(config.circle_segments));
  if (!(config.clearance_tolerance > 0.0) || !std::isfinite(config.clearance_tolerance))
    throw std::invalid_argument("path planner: clearance_tolerance must be finite and > 0");
}

// The point sets whose hulls (each ⊕ the N-gon) are the inflated obstacles.
std::vector<std::pair<std::vector<Vec2>, double>> cores(const std::vector<Obstacle>& obstacles) {
  std::vector<std::pair<std::vector<Vec2>, double>> out;  // (points, extra radius)
  for (const Obstacle& o : obstacles) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, BoxObstacle>) {
            out.push_back({boxVertices(s), 0.0});
          } else if constexpr (std::is_same_v<T, CircleObstacle>) {
            out.push_back({{s.center}, s.radius});
          } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
            out.push_back({s.vertices, 0.0});
          } else {
            // A wall is not convex as a whole: one capsule per segment.
            const std::size_t n = s.points.size();
            const std::size_t segments = s.closed ? n : n - 1;
            for (std::size_t k = 0; n >= 2 && k < segments; ++k) out.push_back({{s.points[k], s.points[(k + 1) % n]}, 0.0});
          }
        },
        o.shape);
  }
  return out;
}

std::vector<Hull> inflate(const std::vector<Obstacle>& obstacles, double clearance, const PlannerConfig& config) {
  const int N = config.circle_segments;
  std::vector<Hull> hulls;
  for (const auto& [points, radius] : cores(obstacles)) {
    // Circumscribing N-gon of the disc of radius r: vertex distance r / cos(π/N), vertices at
    // angles 2π(k + ½)/N so that its edges touch the disc at angles 2πk/N: for N divisible by 4
    // the faces parallel to an axis-aligned box's sides are exactly r away (a gap of width w
    // then admits clearance w/2, not less).
    const double r = std::max(clearance + radius, kMinInflation) / std::cos(std::numbers::pi / N);
    std::vector<Vec2> pts;
    pts.reserve(points.size() * static_cast<std::size_t>(N));
    for (const Vec2& p : points)
      for (int k = 0; k < N; ++k) {
        const double a = 2.0 * std::numbers::pi * (k + 0.5) / N;
        pts.push_back(p + r * Vec2(std::cos(a), std::sin(a)));
      }
    hulls.push_back(makeConvexRegion(convexHull(std::move(pts))));
  }
  return hulls;
}

bool visible(const std::vector<Hull>& hulls, const Vec2& a, const Vec2& b) {
  for (const Hull& h : hulls)
    if (entersInterior(h, a, b)) return false;
  return true;
}

}  // namespace

std::vector<std::vector<Vec2>> inflatedObstacles(const std::vector<Obstacle>& obstacles, double clearance,
                                                 const PlannerConfig& config) {
  checkConfig(config);
  std::vector<std::vector<Vec2>> out;
  for (Hull& h : inflate(obstacles, clearance, config)) out.push_back(std::move(h.v));
  return out;
}

std::optional<std::vector<Vec2>> planPath(const Vec2& start, const Vec2& goal, const std::vector<Obstacle>& obstacles,
                                          double clearance, const PlannerConfig& config) {
  checkConfig(config);
  if (!(clearance >= 0.0) || !std::isfinite(clearance))
    throw std::invalid_argument("path planner: clearance must be finite and >= 0");
  if (!start.allFinite() || !goal.allFinite()) throw std::invalid_argument("path planner: start and goal must be finite");

  const std::vector<Hull> hulls = inflate(obstacles, clearance, config);
  for (const Hull& h : hulls)
    if (strictlyInside(h, start) || strictlyInside(h, goal)) return std::nullopt;

  // Nodes: 0 = start, 1 = goal, then every hull vertex in free space.
  std::vector<Vec2> nodes = {start, goal};
  for (std::size_t i = 0; i < hulls.size(); ++i)
    for (const Vec2& v : hulls[i].v) {
      bool free = true;
      for (std::size_t j = 0; j < hulls.size() && free; ++j) free = j == i || !strictlyInside(hulls[j], v);
      if (free) nodes.push_back(v);
    }
  if (start == goal) return std::vector<Vec2>{start};

  // A*: g = path length so far, f = g + ‖node − goal‖ (admissible, consistent). Visibility is
  // tested lazily, only from expanded nodes.
  const std::size_t n = nodes.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, inf);
  std::vector<std::size_t> parent(n, n);
  std::vector<bool> closed(n, false);
  using Item = std::pair<double, std::size_t>;  // (f, node): ties go to the lower index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0.0;
  open.push({(goal - start).norm(), 0});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    closed[u] = true;
    if (u == 1) break;
    for (std::size_t w = 0; w < n; ++w) {
      if (closed[w] || w == u) continue;
      const double cand = g[u] + (nodes[w] - nodes[u]).norm();
      if (cand >= g[w]) continue;
      if (!visible(hulls, nodes[u], nodes[w])) continue;
      g[w] = cand;
      parent[w] = u;
      open.push({cand + (goal - nodes[w]).norm(), w});
    }
  }
  if (!closed[1]) return std::nullopt;
  std::vector<Vec2> path;
  for (std::size_t k = 1; k != n; k = parent[k]) path.push_back(nodes[k]);
  std::reverse(path.begin(), path.end());
  return path;
}

std::optional<PlannedPath> planWidestPath(const Vec2& start, const Vec2& goal, const std::vector<Obstacle>& obstacles,
                                          double requested, const PlannerConfig& config) {
  auto finish = [&](std::vector<Vec2> pts, double c) {
    PlannedPath out;
    out.waypoints = std::move(pts);
    out.clearance = c;
    out.requested = requested;
    out.squeezed = c < requested;
    for (std::size_t k = 1; k < out.waypoints.size(); ++k) out.length += (out.waypoints[k] - out.waypoints[k - 1]).norm();
    return out;
  };
  if (auto path = planPath(start, goal, obstacles, requested, config)) return finish(std::move(*path), requested);
  auto best = planPath(start, goal, obstacles, 0.0, config);
  if (!best) return std::nullopt;
  // Invariant: lo feasible (path `best`), hi infeasible.
  double lo = 0.0, hi = requested;
  while (hi - lo > config.clearance_tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (auto path = planPath(start, goal, obstacles, mid, config)) {
      lo = mid;
      best = std::move(path);
    } else {
      hi = mid;
    }
  }
  return finish(std::move(*best), lo);
}

}  // namespace formsim
