#include "core/qp2d.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace formsim {
namespace {

// Constraint k of the hard list followed by the soft list, the soft ones relaxed by t.
struct Constraints {
  std::span<const HalfPlane> hard, soft;
  double t = 0.0;
  std::size_t size() const { return hard.size() + soft.size(); }
  HalfPlane operator[](std::size_t k) const {
    if (k < hard.size()) return hard[k];
    const HalfPlane& s = soft[k - hard.size()];
    return {s.n, s.b - t};
  }
};

// How far a point may miss constraint c and still satisfy it: rounding grows with |b|.
double slack(const HalfPlane& c, double tolerance) { return tolerance * (1.0 + std::abs(c.b)); }

Qp2dResult solve(const Vec2& u0, const Constraints& cs, double tolerance) {
  Qp2dResult r;
  r.u = u0;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const HalfPlane ci = cs[i];
    assert(std::abs(ci.n.squaredNorm() - 1.0) < 1e-9);
    if (ci.n.dot(r.u) >= ci.b - slack(ci, tolerance)) continue;
    // The optimum of constraints 0..i lies on line i: p(s) = p0 + s d.
    const Vec2 p0 = ci.b * ci.n;
    const Vec2 d(-ci.n.y(), ci.n.x());
    double lo = -inf, hi = inf;
    for (std::size_t j = 0; j < i; ++j) {
      const HalfPlane cj = cs[j];
      const double denom = cj.n.dot(d);
      const double numer = cj.b - cj.n.dot(p0);  // cj holds at p(s) iff denom · s ≥ numer
      if (std::abs(denom) <= 1e-12) {
        if (numer > slack(cj, tolerance)) {  // parallel and disjoint
          r.feasible = false;
          return r;
        }
        continue;
      }
      const double s = numer / denom;
      if (denom > 0.0)
        lo = std::max(lo, s);
      else
        hi = std::min(hi, s);
    }
    if (lo > hi) {
      // Empty, unless only by rounding (constraints through one point).
      if (lo - hi > tolerance * (1.0 + std::abs(lo) + std::abs(hi))) {
        r.feasible = false;
        return r;
      }
      lo = hi = 0.5 * (lo + hi);
    }
    r.u = p0 + std::clamp(d.dot(u0 - p0), lo, hi) * d;
  }
  return r;
}

}  // namespace

Qp2dResult projectOntoHalfPlanes(const Vec2& u0, std::span<const HalfPlane> constraints, double tolerance) {
  assert(tolerance >= 0.0);
  return solve(u0, Constraints{constraints, {}, 0.0}, tolerance);
}

Qp2dResult projectLeastViolating(const Vec2& u0, std::span<const HalfPlane> hard, std::span<const HalfPlane> soft,
                                 double tolerance) {
  assert(tolerance >= 0.0);
  Qp2dResult r = solve(u0, Constraints{hard, soft, 0.0}, tolerance);
  if (r.feasible) return r;
  const Qp2dResult on_hard = solve(u0, Constraints{hard, {}, 0.0}, tolerance);
  assert(on_hard.feasible && "the hard constraints must have a common point");
  // At t = hi every soft constraint holds at on_hard.u, so the relaxed set is not empty.
  double lo = 0.0, hi = 0.0;
  for (const HalfPlane& s : soft) hi = std::max(hi, s.b - s.n.dot(on_hard.u));
  // Feasibility is monotone in t: bisection to a relative 1e-12 (at most ~45 halvings).
  while (hi - lo > 1e-12 * std::max(1.0, hi)) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (solve(u0, Constraints{hard, soft, mid}, tolerance).feasible)
      hi = mid;
    else
      lo = mid;
  }
  r = solve(u0, Constraints{hard, soft, hi}, tolerance);
  if (!r.feasible) r = on_hard;  // rounding at the very boundary: the hard set's point still holds
  r.feasible = false;
  r.violation = hi;
  return r;
}

}  // namespace formsim
