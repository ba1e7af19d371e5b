// The safety layer's 2-D QP (core/qp2d.hpp): analytic cases, and random polygons against a
// brute-force enumeration of every candidate optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/qp2d.hpp"
#include "core/rng.hpp"

namespace formsim {
namespace {

HalfPlane plane(double nx, double ny, double b) {
  const Vec2 n(nx, ny);
  return {n.normalized(), b};
}

bool holds(const Vec2& u, const std::vector<HalfPlane>& cs, double tol) {
  return std::all_of(cs.begin(), cs.end(), [&](const HalfPlane& c) { return c.n.dot(u) >= c.b - tol; });
}

// The optimum of a projection onto a polygon is u0 itself, the projection onto one line, or a
// vertex (two lines): the nearest feasible one of all those candidates.
std::optional<Vec2> bruteForce(const Vec2& u0, const std::vector<HalfPlane>& cs) {
  std::vector<Vec2> candidates{u0};
  for (const HalfPlane& c : cs) candidates.push_back(u0 - (c.n.dot(u0) - c.b) * c.n);
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      // Cramer's rule for n_i·u = b_i, n_j·u = b_j.
      const Vec2 &a = cs[i].n, &c = cs[j].n;
      const double det = a.x() * c.y() - a.y() * c.x();
      if (std::abs(det) < 1e-9) continue;
      candidates.push_back(Vec2(cs[i].b * c.y() - a.y() * cs[j].b, a.x() * cs[j].b - cs[i].b * c.x()) / det);
    }
  std::optional<Vec2> best;
  for (const Vec2& c : candidates)
    if (holds(c, cs, 1e-9) && (!best || (c - u0).norm() < (*best - u0).norm())) best = c;
  return best;
}

TEST(Qp2d, FeasiblePointIsKept) {
  const std::vector<HalfPlane> cs{plane(1, 0, -1), plane(0, 1, -2)};
  const Qp2dResult r = projectOntoHalfPlanes(Vec2(0.5, 0.5), cs);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.u, Vec2(0.5, 0.5));
}

TEST(Qp2d, OneConstraintIsAnOrthogonalProjection) {
  // x + y ≥ 2 from the origin: the nearest point is (1, 1).
  const std::vector<HalfPlane> cs{plane(1, 1, std::sqrt(2.0))};
  const Qp2dResult r = projectOntoHalfPlanes(Vec2(0, 0), cs);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.u.x(), 1.0, 1e-14);
  EXPECT_NEAR(r.u.y(), 1.0, 1e-14);
}

TEST(Qp2d, WedgeGivesItsVertex) {
  // x ≥ 1 and y ≥ 2 from (0, 0): the vertex (1, 2); from (0, 5): the edge point (1, 5).
  const std::vector<HalfPlane> cs{plane(1, 0, 1), plane(0, 1, 2)};
  Qp2dResult r = projectOntoHalfPlanes(Vec2(0, 0), cs);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR((r.u - Vec2(1, 2)).norm(), 0.0, 1e-14);
  r = projectOntoHalfPlanes(Vec2(0, 5), cs);
  EXPECT_NEAR((r.u - Vec2(1, 5)).norm(), 0.0, 1e-14);
}

TEST(Qp2d, DisjointConstraintsAreInfeasible) {
  const std::vector<HalfPlane> cs{plane(1, 0, 1), plane(-1, 0, 1)};  // x ≥ 1 and x ≤ −1
  EXPECT_FALSE(projectOntoHalfPlanes(Vec2(0, 3), cs).feasible);
  // Triangle cut away by a fourth line.
  const std::vector<HalfPlane> tri{plane(1, 0, 0), plane(0, 1, 0), plane(-1, -1, -1 / std::sqrt(2.0)),
                                   plane(1, 1, 2)};
  EXPECT_FALSE(projectOntoHalfPlanes(Vec2(5, 5), tri).feasible);
}

TEST(Qp2d, LeastViolatingRelaxesTheSoftConstraintsEqually) {
  // x ≥ 1 and x ≤ −1: relaxed by t = 1 they meet on x = 0; y is kept from u0.
  const std::vector<HalfPlane> soft{plane(1, 0, 1), plane(-1, 0, 1)};
  const std::vector<HalfPlane> hard{plane(0, 1, -10)};  // y ≥ −10
  const Qp2dResult r = projectLeastViolating(Vec2(0.3, 4), hard, soft);
  EXPECT_FALSE(r.feasible);
  EXPECT_NEAR(r.violation, 1.0, 1e-9);
  EXPECT_NEAR(r.u.x(), 0.0, 1e-9);
  EXPECT_NEAR(r.u.y(), 4.0, 1e-9);
  // The hard constraint holds even when the soft ones want otherwise.
  const std::vector<HalfPlane> soft2{plane(0, -1, 20), plane(1, 0, 1), plane(-1, 0, 1)};  // y ≤ −20
  const Qp2dResult r2 = projectLeastViolating(Vec2(0, 0), hard, soft2);
  EXPECT_GE(r2.u.y(), -10.0 - 1e-9);
  // y ≤ −20 relaxed to y ≤ −20 + t meets y ≥ −10 at t = 10, which also covers the x pair.
  EXPECT_NEAR(r2.violation, 10.0, 1e-8);
  // Feasible problems are not relaxed.
  const Qp2dResult r3 = projectLeastViolating(Vec2(0, 0), hard, std::vector<HalfPlane>{plane(1, 0, 1)});
  EXPECT_TRUE(r3.feasible);
  EXPECT_EQ(r3.violation, 0.0);
  EXPECT_NEAR((r3.u - Vec2(1, 0)).norm(), 0.0, 1e-14);
}

TEST(Qp2d, RandomPolygonsMatchBruteForceInAnyOrder) {
  Rng rng(2026);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int m = 1 + static_cast<int>(rng.next() % 8);
    std::vector<HalfPlane> cs;
    for (int k = 0; k < m; ++k) {
      const double phi = rng.uniform(-M_PI, M_PI);
      cs.push_back({Vec2(std::cos(phi), std::sin(phi)), rng.uniform(-2.0, 1.0)});
    }
    const Vec2 u0(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const std::optional<Vec2> expected = bruteForce(u0, cs);
    const Qp2dResult r = projectOntoHalfPlanes(u0, cs);
    ASSERT_EQ(r.feasible, expected.has_value()) << "trial " << trial;
    if (!expected) {
      ++infeasible;
      continue;
    }
    ++feasible;
    EXPECT_NEAR((r.u - *expected).norm(), 0.0, 1e-9) << "trial " << trial;
    EXPECT_TRUE(holds(r.u, cs, 1e-9));
    // The optimum is unique: the order of the constraints changes at most the rounding.
    std::vector<HalfPlane> reversed(cs.rbegin(), cs.rend());
    EXPECT_NEAR((projectOntoHalfPlanes(u0, reversed).u - r.u).norm(), 0.0, 1e-9);
  }
  // Both kinds of problem were exercised.
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 100);
}

TEST(Qp2d, LeastViolatingMatchesAGridSearchOfTheMaxViolation) {
  Rng rng(7);
  const std::vector<HalfPlane> box{plane(1, 0, -2), plane(-1, 0, -2), plane(0, 1, -2), plane(0, -1, -2)};
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<HalfPlane> soft;
    for (int k = 0; k < 5; ++k) {
      const double phi = rng.uniform(-M_PI, M_PI);
      soft.push_back({Vec2(std::cos(phi), std::sin(phi)), rng.uniform(0.5, 3.0)});
    }
    const Qp2dResult r = projectLeastViolating(Vec2(0, 0), box, soft);
    // The max violation over the box, on a fine grid, is never below the solver's t.
    double best = std::numeric_limits<double>::infinity();
    for (double x = -2; x <= 2; x += 0.02)
      for (double y = -2; y <= 2; y += 0.02) {
        double worst = 0;
        for (const HalfPlane& s : soft) worst = std::max(worst, s.b - s.n.dot(Vec2(x, y)));
        best = std::min(best, worst);
      }
    EXPECT_LE(r.violation, best + 1e-9) << "trial " << trial;
    EXPECT_GE(r.violation, best - 0.04) << "trial " << trial;  // the grid's resolution
    EXPECT_TRUE(holds(r.u, box, 1e-9));
    double worst = 0;
    for (const HalfPlane& s : soft) worst = std::max(worst, s.b - s.n.dot(r.u));
    EXPECT_LE(worst, r.violation + 1e-9);
  }
}

}  // namespace
}  // namespace formsim
