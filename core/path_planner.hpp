#pragma once
// Path planning for the virtual leader (beyond the thesis: docs/model.md §5, "safe navigation
// when the leader's path crosses obstacles"; the thesis requires a hand-drawn collision-free
// path). A shortest polyline from start to goal that keeps a clearance from every obstacle.
//
// Method: visibility graph + A*. Each obstacle is inflated by the clearance c: its vertices
// (a circle: its centre; a wall: each segment's two ends) are Minkowski-summed with a regular
// N-gon that CIRCUMSCRIBES the disc of radius c (vertex distance c / cos(π/N)), and the convex
// hull of the result is taken. That polygon contains the exact inflated set (shape ⊕ disc), so
// every point of a path that stays outside its interior is at least c from the obstacle; the
// price is a path at most a factor 1/cos(π/N) longer along the rounded corners (0.5 % for
// N = 32). Nodes are start, goal and the hull vertices not inside another inflated obstacle;
// an edge joins two nodes when the segment between them does not enter any hull's interior
// (touching a hull, running along its edge, is allowed). A* with the Euclidean heuristic on
// this graph gives the shortest such path. Deterministic: no randomness, ties broken by node
// index, node order fixed by the obstacle order.

#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "core/types.hpp"

namespace formsim {

struct PlannerConfig {
  /// N, the polygon approximating each rounded corner's circle: 8..256. Larger is closer to the
  /// true shortest path (length error ≤ factor 1/cos(π/N) on the arcs) and slower (O(N²)).
  int circle_segments = 32;
  /// Bisection stops when the bracket of the widest clearance is narrower than this [m], > 0.
  double clearance_tolerance = 1e-3;
};

/// The shortest path from start to goal keeping `clearance` [m] >= 0 from every obstacle, as a
/// polyline (first point start, last goal; a straight segment when nothing is in the way), or
/// nothing when no such path exists (start or goal closer than the clearance to an obstacle,
/// or the free space disconnected). Throws std::invalid_argument for a negative or non-finite
/// clearance, non-finite points or a config out of range.
std::optional<std::vector<Vec2>> planPath(const Vec2& start, const Vec2& goal, const std::vector<Obstacle>& obstacles,
                                          double clearance, const PlannerConfig& config = {});

struct PlannedPath {
  std::vector<Vec2> waypoints;  ///< [m], start first, goal last
  double clearance = 0.0;       ///< the clearance the path was planned with [m]
  double requested = 0.0;       ///< the clearance asked for [m]
  bool squeezed = false;        ///< true when clearance < requested: the formation must squeeze
  double length = 0.0;          ///< polyline length [m]
};

/// planPath with `requested` [m] >= 0 if that works; otherwise the widest clearance in
/// [0, requested) that still has a path, found by bisection (feasibility is monotone: a
/// larger clearance inflates every obstacle into a superset), to within
/// config.clearance_tolerance, and that clearance's path. Nothing when no path exists even at
/// clearance 0 (e.g. the goal inside a closed wall).
std::optional<PlannedPath> planWidestPath(const Vec2& start, const Vec2& goal, const std::vector<Obstacle>& obstacles,
                                          double requested, const PlannerConfig& config = {});

/// The inflated polygons planPath uses for `clearance` [m] (counter-clockwise convex hulls; a
/// wall gives one per segment). Exposed for tests and for drawing.
std::vector<std::vector<Vec2>> inflatedObstacles(const std::vector<Obstacle>& obstacles, double clearance,
                                                 const PlannerConfig& config = {});

}  // namespace formsim
