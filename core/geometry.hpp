#pragma once
// Plain obstacle geometry in the world frame. Used by physics/ to build static
// bodies, by metrics (clearance), by scenario validation (overlap of starts) and
// by the renderer's scene snapshot. No Box2D here.

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/types.hpp"

namespace formsim {

/// Rectangle: centre, full size (width along its local x, height along local y), angle.
struct BoxObstacle {
  Vec2 center = Vec2::Zero();  ///< [m]
  Vec2 size = Vec2(1.0, 1.0);  ///< full width and height [m], each > 0
  double angle = 0.0;          ///< rotation about the centre [rad]
};

struct CircleObstacle {
  Vec2 center = Vec2::Zero();  ///< [m]
  double radius = 1.0;         ///< [m], > 0
};

/// Convex polygon, vertices counter-clockwise or clockwise (normalized to CCW on load).
struct PolygonObstacle {
  std::vector<Vec2> vertices;  ///< [m], 3..8 vertices (Box2D's polygon limit), convex
};

/// Open polyline wall of zero thickness (a Box2D chain shape), e.g. corridor sides.
struct WallObstacle {
  std::vector<Vec2> points;  ///< [m], >= 2 points
  bool closed = false;       ///< true: the last point joins the first (an arena boundary)
};

using ObstacleShape = std::variant<BoxObstacle, CircleObstacle, PolygonObstacle, WallObstacle>;

struct Obstacle {
  std::string name;  ///< optional label, for messages and outputs
  ObstacleShape shape;
};

/// Vertices of a box in the world frame, counter-clockwise.
std::vector<Vec2> boxVertices(const BoxObstacle& box);

/// Closest point of the obstacle's boundary (or interior, for solid shapes) to p [m].
/// For solid shapes (box, circle, polygon) a point inside returns itself.
Vec2 closestPoint(const Obstacle& obstacle, const Vec2& p);

/// Signed distance from p to the obstacle [m]: negative inside solid shapes.
double signedDistance(const Obstacle& obstacle, const Vec2& p);

/// Axis-aligned bounding box of the obstacle: (lower, upper) corners [m].
std::pair<Vec2, Vec2> boundingBox(const Obstacle& obstacle);

/// Signed area of a polygon (shoelace formula) [m²]: positive when the vertices are
/// counter-clockwise, negative when clockwise, 0 for fewer than 3 vertices.
double polygonArea(const std::vector<Vec2>& vertices);

/// True when the polygon (>= 3 vertices, implicitly closed) is convex: every turn has the
/// same orientation (collinear vertices allowed), it winds once, and it has non-zero area.
/// Either orientation (CCW or CW) counts as convex.
bool isConvex(const std::vector<Vec2>& vertices);

/// True when the polygon (>= 3 vertices, implicitly closed) has no self-intersection:
/// non-adjacent edges do not touch, adjacent edges share only their common vertex.
/// O(n²); meant for validating user input, not for inner loops.
bool isSimplePolygon(const std::vector<Vec2>& vertices);

/// Closest point of the segment [a, b] to p [m] (a == b allowed).
Vec2 closestPointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p);

}  // namespace formsim
