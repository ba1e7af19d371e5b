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
//
// Cost (issue 26: 2,000 obstacles took 465 s for 40 steps). Two things keep it near linear in
// what a query can see, and neither changes an answer:
//   - every point and segment test reads only the hulls of the grid cells it touches
//     (core/hull_grid.hpp), in place of all hulls;
//   - an edge is kept only on a line that can carry a shortest path: a shortest path turns
//     at a node only round the node's own hull, so the line from the node to the next point
//     leaves the hull's two edges at the node on one side (a supporting line; the "reduced
//     visibility graph"). A line that crosses the corner is not tested for visibility at all.
//     Nodes that touch another hull (where two hulls meet, e.g. the segments of one wall) keep
//     every visible edge, as do near-supporting lines (within 1e-6 rad), so that rounding can
//     drop no edge a shortest path uses.
// The build asks stopRequested() (core/stop_request.hpp) every few thousand node pairs and
// throws StopRequested when a stop was asked for: a Ctrl-C during a long build is honoured.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/convex_region.hpp"
#include "core/geometry.hpp"
#include "core/hull_grid.hpp"
#include "core/types.hpp"

namespace formsim {

/// What a road map's build did (for tests of its cost: counts, not times).
struct EscapeRoadMapStats {
  std::int64_t node_pairs = 0;     ///< pairs of nodes considered
  std::int64_t tested_pairs = 0;   ///< of them on a line that can carry a shortest path: tested for visibility
  std::int64_t hull_tests = 0;     ///< segment–hull interior tests made for those (all hulls each, before issue 26)
  std::int64_t edges = 0;          ///< visibility edges kept
};

class EscapeRoadMap {
 public:
  /// clearance c [m] > 0; circle_segments N in 8..256 (throws std::invalid_argument otherwise).
  /// Throws StopRequested (core/stop_request.hpp) when a stop is requested during the build.
  EscapeRoadMap(const std::vector<Obstacle>& obstacles, double clearance, int circle_segments);

  double clearance() const { return clearance_; }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t hullCount() const { return hulls_.size(); }
  const EscapeRoadMapStats& buildStats() const { return stats_; }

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
  /// The corner of its hull at a node: unit vectors along the two hull edges that meet there.
  struct Corner {
    Vec2 prev = Vec2::Zero(), next = Vec2::Zero();
    bool alone = false;  ///< no other hull within the grid's pad: a shortest path turns here only round this hull
  };
  /// False when the line from node k toward p crosses the node's corner (see the header):
  /// no shortest path turns at node k along it.
  bool mayTurnToward(std::size_t k, const Vec2& p) const;
  /// visible(a, b), counting the hull tests into *tests when given.
  bool visibleCounted(const Vec2& a, const Vec2& b, std::int64_t* tests) const;
  /// The first hull (lowest index) whose interior holds p, or nullptr.
  const ConvexRegion* hullHolding(const Vec2& p) const;

  double clearance_;
  std::vector<ConvexRegion> hulls_;
  HullGrid grid_;
  std::vector<Vec2> nodes_;
  std::vector<Corner> corners_;  ///< one per node
  std::vector<std::vector<std::pair<int, double>>> adjacency_;  ///< (node, length), ascending node
  EscapeRoadMapStats stats_;
};

}  // namespace formsim
