#include "render/triangulate.hpp"

#include <cmath>

namespace formsim::render {

namespace {

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// p inside or on the boundary of the CCW triangle (a, b, c).
bool inTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Point>& polygon) {
  std::vector<std::array<int, 3>> out;
  // Drop repeated consecutive vertices (including last == first).
  std::vector<int> idx;
  idx.reserve(polygon.size());
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) {
    if (!idx.empty()) {
      const Point& q = polygon[idx.back()];
      if (q.x == polygon[i].x && q.y == polygon[i].y) continue;
    }
    idx.push_back(i);
  }
  while (idx.size() > 1) {
    const Point& a = polygon[idx.front()];
    const Point& b = polygon[idx.back()];
    if (a.x == b.x && a.y == b.y) idx.pop_back(); else break;
  }
  if (idx.size() < 3) return out;

  // Work counter-clockwise (shoelace sign).
  double area2 = 0.0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const Point& p = polygon[idx[i]];
    const Point& q = polygon[idx[(i + 1) % idx.size()]];
    area2 += p.x * q.y - q.x * p.y;
  }
  if (area2 == 0.0) return out;
  if (area2 < 0.0) {
    for (std::size_t i = 0, j = idx.size() - 1; i < j; ++i, --j) std::swap(idx[i], idx[j]);
  }

  out.reserve(idx.size() - 2);
  while (idx.size() > 3) {
    const std::size_t n = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n; ++i) {
      const int ia = idx[(i + n - 1) % n], ib = idx[i], ic = idx[(i + 1) % n];
      const Point &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      const double turn = cross(a, b, c);
      if (turn < 0.0) continue;  // reflex vertex: not an ear
      if (turn == 0.0) {
        // Collinear vertex: drop it without emitting a (zero-area) triangle.
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
        break;
      }
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        const int ik = idx[k];
        if (ik == ia || ik == ib || ik == ic) continue;
        const Point& p = polygon[ik];
        // A vertex coinciding with a corner of the ear does not block it.
        if ((p.x == a.x && p.y == a.y) || (p.x == b.x && p.y == b.y) ||
            (p.x == c.x && p.y == c.y))
          continue;
        if (inTriangle(p, a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) {
      // No ear: the outline self-intersects. Fan the rest so the frame still draws.
      for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
        if (cross(polygon[idx[0]], polygon[idx[i]], polygon[idx[i + 1]]) >= 0.0)
          out.push_back({idx[0], idx[i], idx[i + 1]});
        else
          out.push_back({idx[0], idx[i + 1], idx[i]});
      }
      return out;
    }
  }
  if (cross(polygon[idx[0]], polygon[idx[1]], polygon[idx[2]]) > 0.0)
    out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

}  // namespace formsim::render
