#pragma once
// Formation quality measures (docs/model.md §2: report both formation and shape error).
// All throw std::invalid_argument when paired spans differ in size or an edge index is out
// of range; empty inputs give 0.

#include <span>
#include <vector>

#include "core/formation_graph.hpp"
#include "core/types.hpp"

namespace formsim {

/// RMS over robots of ‖h_i − (q_VL + o_i)‖ [m]: distance to the places around the leader.
double formationError(std::span<const Vec2> p_WH, const Vec2& p_WVL, std::span<const Vec2> offset_W);

/// The same after removing the common translation: RMS of ‖(h_i − h̄) − (o_i − ō)‖ [m], with
/// h̄, ō the centroids. A formation lagging its leader with a perfect shape has 0 here.
/// Rotation is not removed (world-frame orientation matters for the potential controller).
double shapeError(std::span<const Vec2> p_WH, std::span<const Vec2> offset_W);

/// RMS over edges of (‖h_i − h_j‖ − d_ij) [m].
double edgeDistanceError(std::span<const Vec2> p_WH, const std::vector<Edge>& edges);

/// max over edges of |‖h_i − h_j‖ − d_ij| / d_ij (dimensionless).
double maxRelativeEdgeError(std::span<const Vec2> p_WH, const std::vector<Edge>& edges);

/// Placement of a final formation relative to its offsets.
struct PlacementFit {
  Vec2 centroid = Vec2::Zero();  ///< centroid of the robots [m]
  double orientation = 0.0;      ///< Procrustes rotation [rad] in (−π, π] best mapping the centred offsets onto the centred positions
};

/// Least-squares rigid fit (2-D Procrustes, no reflection, no scaling):
/// orientation = atan2(Σ o'_i × h'_i, Σ o'_i · h'_i) with primes the centred points.
PlacementFit fitPlacement(std::span<const Vec2> p_WH, std::span<const Vec2> offsets);

/// v rotated counter-clockwise by angle [rad].
Vec2 rotate(const Vec2& v, double angle);

/// angle wrapped to (−π, π] [rad].
double wrapAngle(double angle);

}  // namespace formsim
