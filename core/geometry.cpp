#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace formsim {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Orientation of the triple (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

// c lies within the bounding box of [a, b] (used once a, b, c are known collinear).
bool withinBox(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
         c.y() <= std::max(a.y(), b.y());
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& c) { return orient(a, b, c) == 0.0 && withinBox(a, b, c); }

// Closed segments [a, b] and [c, d] share at least one point.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return onSegment(a, b, c) || onSegment(a, b, d) || onSegment(c, d, a) || onSegment(c, d, b);
}

// Closest point of the polyline (closed: with the segment last → first) to p.
Vec2 closestOnPolyline(const std::vector<Vec2>& pts, bool closed, const Vec2& p) {
  if (pts.empty()) throw std::invalid_argument("closestPoint: obstacle has no points");
  if (pts.size() == 1) return pts[0];
  Vec2 best = pts[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  const std::size_t n = pts.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 q = closestPointOnSegment(pts[k], pts[(k + 1) % n], p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

// Crossing-number point-in-polygon test (any simple polygon, either orientation).
bool insidePolygon(const std::vector<Vec2>& v, const Vec2& p) {
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = v[i];
    const Vec2& b = v[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

std::pair<Vec2, Vec2> pointsBox(const std::vector<Vec2>& pts) {
  if (pts.empty()) throw std::invalid_argument("boundingBox: obstacle has no points");
  Vec2 lo = pts[0], hi = pts[0];
  for (const Vec2& q : pts) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return {lo, hi};
}

// Signed distance to a solid polygon: −(distance to boundary) inside.
double polygonSignedDistance(const std::vector<Vec2>& v, const Vec2& p) {
  if (v.size() < 3) return (closestOnPolyline(v, true, p) - p).norm();
  const double d = (closestOnPolyline(v, true, p) - p).norm();
  return insidePolygon(v, p) ? -d : d;
}

Vec2 polygonClosestPoint(const std::vector<Vec2>& v, const Vec2& p) {
  if (v.size() >= 3 && insidePolygon(v, p)) return p;
  return closestOnPolyline(v, true, p);
}

}  // namespace

Vec2 closestPointOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

std::vector<Vec2> boxVertices(const BoxObstacle& box) {
  const double hx = 0.5 * box.size.x(), hy = 0.5 * box.size.y();
  const double c = std::cos(box.angle), s = std::sin(box.angle);
  std::vector<Vec2> out;
  out.reserve(4);
  for (const Vec2& local : {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)})
    out.push_back(box.center + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  return out;
}

Vec2 closestPoint(const Obstacle& obstacle, const Vec2& p) {
  return std::visit(
      [&](const auto& shape) -> Vec2 {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          return polygonClosestPoint(boxVertices(shape), p);
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          const Vec2 r = p - shape.center;
          const double d = r.norm();
          if (d <= shape.radius) return p;  // inside (or on) the solid disc
          return shape.center + r * (shape.radius / d);
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          return polygonClosestPoint(shape.vertices, p);
        } else {
          return closestOnPolyline(shape.points, shape.closed, p);
        }
      },
      obstacle.shape);
}

double signedDistance(const Obstacle& obstacle, const Vec2& p) {
  return std::visit(
      [&](const auto& shape) -> double {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          return polygonSignedDistance(boxVertices(shape), p);
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          return (p - shape.center).norm() - shape.radius;
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          return polygonSignedDistance(shape.vertices, p);
        } else {
          // Zero thickness: a wall has no inside, even when closed (an arena boundary is
          // a fence, not a solid), so this is the unsigned distance.
          return (closestOnPolyline(shape.points, shape.closed, p) - p).norm();
        }
      },
      obstacle.shape);
}

std::pair<Vec2, Vec2> boundingBox(const Obstacle& obstacle) {
  return std::visit(
      [&](const auto& shape) -> std::pair<Vec2, Vec2> {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          return pointsBox(boxVertices(shape));
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          const Vec2 r(shape.radius, shape.radius);
          return {shape.center - r, shape.center + r};
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          return pointsBox(shape.vertices);
        } else {
          return pointsBox(shape.points);
        }
      },
      obstacle.shape);
}

double polygonArea(const std::vector<Vec2>& v) {
  if (v.size() < 3) return 0.0;
  double twice = 0.0;  // shoelace
  for (std::size_t i = 0, n = v.size(); i < n; ++i) twice += cross(v[i], v[(i + 1) % n]);
  return 0.5 * twice;
}

bool isConvex(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = v[(i + 1) % n] - v[i];
    const Vec2 e1 = v[(i + 2) % n] - v[(i + 1) % n];
    if (e0.squaredNorm() == 0.0) return false;  // repeated vertex
    const double c = cross(e0, e1), d = e0.dot(e1);
    if (c == 0.0 && d < 0.0) return false;  // the boundary doubles back (a spike)
    if (c != 0.0) {
      const int s = c > 0.0 ? 1 : -1;
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    turning += std::atan2(c, d);
  }
  // Same-sign turns can still wind twice (a pentagram); a convex polygon turns once.
  return sign != 0 && std::abs(std::abs(turning) - 2.0 * std::numbers::pi) < 1e-6;
}

bool isSimplePolygon(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n]) return false;  // zero-length edge
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2& c = v[j];
      const Vec2& d = v[(j + 1) % n];
      const bool next = j == i + 1;           // edge j starts where edge i ends (shared b == c)
      const bool prev = (j + 1) % n == i;     // edge j ends where edge i starts (shared d == a)
      if (next && prev) continue;             // only for n == 2, excluded above
      if (next) {
        // Adjacent edges may only share b: fail if they overlap along a line.
        if (onSegment(a, b, d) || onSegment(c, d, a)) return false;
      } else if (prev) {
        if (onSegment(a, b, c) || onSegment(c, d, b)) return false;
      } else if (segmentsIntersect(a, b, c, d)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace formsim
