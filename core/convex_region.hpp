#pragma once
// A convex polygon as the obstacle-inflation code tests against it: the counter-clockwise
// vertices, each edge's inward unit normal and a bounding box. Shared by the leader's path
// planner (core/path_planner.hpp) and the escape layer's road map (core/escape_roadmap.hpp),
// which must agree on what "inside" means: a point counts as inside only when it is deeper than
// kInsideEps [m] from every edge, so paths may run along edges and through vertices.

#include <vector>

#include "core/geometry.hpp"

namespace formsim {

/// Depth [m] a point must have inside a region to count as inside (1e-9 m).
inline constexpr double kInsideEps = 1e-9;

struct ConvexRegion {
  std::vector<Vec2> v;  ///< vertices, counter-clockwise, at least 3
  std::vector<Vec2> n;  ///< n[k]: inward unit normal of edge v[k] → v[k+1]
  Vec2 lo, hi;          ///< bounding box
};

/// The region of a counter-clockwise convex polygon without repeated points (at least 3).
ConvexRegion makeConvexRegion(std::vector<Vec2> ccw);

/// p is deeper than kInsideEps inside r (on or near the boundary is outside).
bool strictlyInside(const ConvexRegion& r, const Vec2& p);

/// The open segment (a, b) passes through r's interior: Cyrus–Beck clipping of the segment
/// against r's half-planes shrunk by kInsideEps; a clipped piece longer than kInsideEps means
/// it enters. Runs along an edge or through a vertex do not count.
bool entersInterior(const ConvexRegion& r, const Vec2& a, const Vec2& b);

}  // namespace formsim
