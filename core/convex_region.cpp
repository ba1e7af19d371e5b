#include "core/convex_region.hpp"

#include <algorithm>
#include <cassert>

namespace formsim {

ConvexRegion makeConvexRegion(std::vector<Vec2> ccw) {
  assert(ccw.size() >= 3);
  ConvexRegion r;
  r.v = std::move(ccw);
  r.lo = r.hi = r.v.front();
  for (std::size_t k = 0; k < r.v.size(); ++k) {
    const Vec2 e = r.v[(k + 1) % r.v.size()] - r.v[k];
    r.n.push_back(Vec2(-e.y(), e.x()).normalized());  // left of a CCW edge = inside
    r.lo = r.lo.cwiseMin(r.v[k]);
    r.hi = r.hi.cwiseMax(r.v[k]);
  }
  return r;
}

bool strictlyInside(const ConvexRegion& r, const Vec2& p) {
  // Outside or on the box is outside the polygon (its points all lie in the closed box).
  if (p.x() <= r.lo.x() || p.x() >= r.hi.x() || p.y() <= r.lo.y() || p.y() >= r.hi.y()) return false;
  for (std::size_t k = 0; k < r.v.size(); ++k)
    if (r.n[k].dot(p - r.v[k]) <= kInsideEps) return false;
  return true;
}

bool entersInterior(const ConvexRegion& r, const Vec2& a, const Vec2& b) {
  if (std::max(a.x(), b.x()) < r.lo.x() || std::min(a.x(), b.x()) > r.hi.x() || std::max(a.y(), b.y()) < r.lo.y() ||
      std::min(a.y(), b.y()) > r.hi.y())
    return false;
  const Vec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t k = 0; k < r.v.size(); ++k) {
    // inside: n·(a + t d − v) > eps  ⇔  t (n·d) > eps − n·(a − v)
    const double num = kInsideEps - r.n[k].dot(a - r.v[k]);
    const double den = r.n[k].dot(d);
    if (den == 0.0) {
      if (num >= 0.0) return false;  // parallel and outside (or on) this edge's line
    } else if (den > 0.0) {
      t0 = std::max(t0, num / den);
    } else {
      t1 = std::min(t1, num / den);
    }
    if (t0 >= t1) return false;
  }
  return (t1 - t0) * d.norm() > kInsideEps;
}

}  // namespace formsim
