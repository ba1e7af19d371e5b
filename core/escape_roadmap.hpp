#pragma once
// The static road map of the escape layer (core/escape.hpp): the obstacles inflated by a
// clearance c (core/path_planner.hpp's convex hulls, each obstacle ⊕ a circumscribing N-gon of
// radius c; a wall gives one hull per segment), their free vertices as nodes, and the
// visibility edges between the nodes, all built once for a run (the obstacles do not move).
// A query (start, goal) adds the two points, links them to the nodes they see and runs A*:
// the shortest path whose every point stays at least c from every obstacle (up to the N-gon's
// rounding), or nothing when the free space separates start from goal (e.g. a gap narrower
// than 2c between them). Deterministic: node order is the obstacles' order, ties go to the
// lower node index.

#include <optional>
#include <vector>

#include "core/convex_region.hpp"
#include "core/geometry.hpp"
#include "core/types.hpp"

namespace formsim {

class EscapeRoadMap {
 public:
  /// clearance c [m] > 0; circle_segments N in 8..256 (throws std::invalid_argument otherwise).
  EscapeRoadMap(const std::vector<Obstacle>& obstacles, double clearance, int circle_segments);

  double clearance() const { return clearance_; }
  std::size_t nodeCount() const { return nodes_.size(); }

  /// p lies in no hull's interior.
  bool isFree(const Vec2& p) const;
  /// The open segment (a, b) enters no hull's interior (running along an edge is allowed).
  bool visible(const Vec2& a, const Vec2& b) const;
  /// The parameter t ∈ [0, 1] where the segment a + t (b − a) first enters a hull's interior
  /// (hulls that contain a are skipped: only entries count); 1 when it enters none.
  double firstEntry(const Vec2& a, const Vec2& b) const;
  /// A point near p outside every hull: p itself when free, else the nearest boundary point
  /// of the hull it is in, repeated (a boundary point may lie in a neighbouring hull) up to a
  /// few times; p itself when that does not reach free space.
  Vec2 pushOut(const Vec2& p) const;
  /// The shortest free polyline from start to goal (start first, goal last), or nothing when
  /// none exists. start and goal should be free (pushOut); a point that is not free is linked
  /// only to what it sees without entering another hull.
  std::optional<std::vector<Vec2>> path(const Vec2& start, const Vec2& goal) const;

 private:
  double clearance_;
  std::vector<ConvexRegion> hulls_;
  std::vector<Vec2> nodes_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;  ///< (node, length), ascending node
};

}  // namespace formsim
