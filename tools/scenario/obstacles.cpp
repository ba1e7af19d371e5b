// `obstacles:` — static boxes, circles, convex polygons and walls (docs/scenario-format.md,
// "obstacles"; core/geometry.hpp).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {
namespace {

// Box2D welds polygon vertices and rejects chain vertices closer than its linear slop
// (b2_linearSlop = 5 mm): such input would silently change shape or abort in the physics.
constexpr double kMinVertexDistance = 0.005;  // [m]
// A polygon with |area| at or below this is a segment or a point, not a solid [m²].
constexpr double kMinPolygonArea = 1e-9;
// Box2D's polygon vertex limit (b2_maxPolygonVertices).
constexpr std::size_t kMaxPolygonVertices = 8;

std::vector<Vec2> readPoints(const Value& value, std::size_t min, std::size_t max) {
  std::vector<Vec2> points;
  for (const Value& item : value.list(min, max)) points.push_back(item.point());
  return points;
}

// Consecutive points (and the closing pair when closed) at least kMinVertexDistance apart.
void checkSegments(const Value& value, const std::vector<Vec2>& points, bool closed) {
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    std::size_t next = (k + 1) % n;
    double length = (points[next] - points[k]).norm();
    if (length < kMinVertexDistance)
      value.fail("points " + std::to_string(k) + " and " + std::to_string(next) + " are " + numberText(length) +
                 " m apart: expected a segment of at least " + numberText(kMinVertexDistance) +
                 " m (no zero-length segments)");
  }
}

// Every vertex within a negligible area (kMinPolygonArea) of the line through the first
// vertex and the one farthest from it.
bool collinear(const std::vector<Vec2>& points) {
  std::size_t far = 0;
  for (std::size_t k = 1; k < points.size(); ++k)
    if ((points[k] - points[0]).squaredNorm() > (points[far] - points[0]).squaredNorm()) far = k;
  const Vec2 axis = points[far] - points[0];
  for (const Vec2& p : points) {
    const Vec2 d = p - points[0];
    if (std::abs(axis.x() * d.y() - axis.y() * d.x()) / 2.0 > kMinPolygonArea) return false;
  }
  return true;
}

// A box's angle: one turn either way [rad]. Beyond a few turns the float angle of the physics
// loses its precision, and past 3.4e38 it is infinite (and the box's corners NaN).
constexpr double kMaxBoxAngle = 2.0 * std::numbers::pi;

BoxObstacle readBox(const Value& value) {
  MapReader map = value.map({"center", "size", "angle", "angle_deg"});
  BoxObstacle box;
  box.center = map.require("center").point();
  Value size = map.require("size");
  auto parts = size.list(2, 2);
  // No side longer than the world is wide; the corners are checked below.
  const Range side{0.0, 2.0 * kWorldLimit, true, false, false};
  box.size = Vec2(parts[0].number(side), parts[1].number(side));
  // The degree range is the radian one converted, with a hair of slack so that 360 is in it.
  box.angle = map.angle("angle", "angle_deg", Range::closed(-kMaxBoxAngle * (1 + 1e-15), kMaxBoxAngle * (1 + 1e-15)))
                  .value_or(0.0);
  // Every corner, after size and angle, is a point of the world like any other.
  for (const Vec2& corner : boxVertices(box)) {
    if (!(std::abs(corner.x()) <= kWorldLimit && std::abs(corner.y()) <= kWorldLimit))
      value.fail("expected the box's corners within ±" + numberText(kWorldLimit) + " m, found a corner at (" +
                 numberText(corner.x()) + ", " + numberText(corner.y()) + ")");
  }
  return box;
}

CircleObstacle readCircle(const Value& value) {
  MapReader map = value.map({"center", "radius"});
  CircleObstacle circle;
  circle.center = map.require("center").point();
  Value radius = map.require("radius");
  circle.radius = radius.number(Range{0.0, 2.0 * kWorldLimit, true, false, false});
  // The circle's extent, like a box's corners, within the world.
  const double reach = std::max(std::abs(circle.center.x()), std::abs(circle.center.y())) + circle.radius;
  if (!(reach <= kWorldLimit))
    radius.fail("expected the circle within ±" + numberText(kWorldLimit) + " m, found it reaching " +
                numberText(reach) + " m from the origin along an axis");
  return circle;
}

PolygonObstacle readPolygon(const Value& value) {
  MapReader map = value.map({"points"});
  Value points_value = map.require("points");
  if (!points_value.isList() || points_value.node().size() < 3 || points_value.node().size() > kMaxPolygonVertices)
    points_value.expected("a list of 3 to 8 points [x, y] (a convex polygon)");
  PolygonObstacle polygon;
  polygon.vertices = readPoints(points_value, 3, kMaxPolygonVertices);
  checkSegments(points_value, polygon.vertices, true);
  // Degenerate first (all vertices on one line: no solid), then the order of the vertices
  // (a bow tie is not degenerate, only misordered), then convexity.
  double area = polygonArea(polygon.vertices);
  if (collinear(polygon.vertices))
    points_value.fail("the polygon is degenerate (its points lie on one line): expected a solid convex polygon");
  if (!isSimplePolygon(polygon.vertices))
    points_value.fail("the polygon is self-intersecting: expected a convex polygon, vertices in order around it");
  if (std::abs(area) <= kMinPolygonArea)
    points_value.fail("the polygon is degenerate (area " + numberText(std::abs(area)) +
                      " m²): expected a solid convex polygon");
  if (!isConvex(polygon.vertices))
    points_value.fail("the polygon is not convex: expected a convex polygon (split a concave one into convex parts)");
  if (area < 0) std::reverse(polygon.vertices.begin(), polygon.vertices.end());  // CW → CCW
  return polygon;
}

WallObstacle readWall(const Value& value) {
  MapReader map = value.map({"points", "closed"});
  WallObstacle wall;
  wall.closed = map.boolean("closed", false);
  Value points_value = map.require("points");
  wall.points = readPoints(points_value, wall.closed ? 3 : 2, std::numeric_limits<std::size_t>::max());
  checkSegments(points_value, wall.points, wall.closed);
  return wall;
}

}  // namespace

std::string obstacleLabel(const std::vector<Obstacle>& obstacles, std::size_t index) {
  std::string label = "obstacle " + std::to_string(index);
  if (index < obstacles.size() && !obstacles[index].name.empty()) label += " '" + obstacles[index].name + "'";
  return label;
}

std::vector<Obstacle> readObstacles(const Value& section) {
  std::vector<Obstacle> obstacles;
  if (section.isNull()) return obstacles;
  if (!section.isList()) section.expected("a list of obstacles (- box: ..., - circle: ..., ...)");
  const std::vector<std::string> kinds = {"box", "circle", "polygon", "wall"};
  for (const Value& item : section.list()) {
    MapReader map = item.map({"box", "circle", "polygon", "wall", "name"});
    std::vector<std::string> given;
    for (const std::string& kind : kinds)
      if (map.has(kind)) given.push_back(kind);
    if (given.empty()) item.expected("an obstacle with one of box, circle, polygon, wall");
    if (given.size() > 1)
      map.find(given[1])->fail("an obstacle is exactly one of box, circle, polygon, wall; found " + given[0] +
                               " and " + given[1]);
    Obstacle obstacle;
    if (auto name = map.find("name")) obstacle.name = name->text();
    const Value shape = *map.find(given[0]);
    if (given[0] == "box") {
      obstacle.shape = readBox(shape);
    } else if (given[0] == "circle") {
      obstacle.shape = readCircle(shape);
    } else if (given[0] == "polygon") {
      obstacle.shape = readPolygon(shape);
    } else {
      obstacle.shape = readWall(shape);
    }
    obstacles.push_back(std::move(obstacle));
  }
  return obstacles;
}

}  // namespace formsim::scenario_yaml
