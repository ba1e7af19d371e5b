// Obstacle geometry: closest points, signed distances, bounding boxes, polygon checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry.hpp"

namespace formsim {
namespace {

Obstacle box(Vec2 c, Vec2 size, double angle = 0.0) { return Obstacle{"box", BoxObstacle{c, size, angle}}; }

TEST(Geometry, BoxVerticesCounterClockwise) {
  const auto v = boxVertices(BoxObstacle{Vec2(1, 1), Vec2(4, 2), 0.0});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_LT((v[0] - Vec2(-1, 0)).norm(), 1e-15);
  EXPECT_LT((v[2] - Vec2(3, 2)).norm(), 1e-15);
  EXPECT_NEAR(polygonArea(v), 8.0, 1e-12);
  const auto r = boxVertices(BoxObstacle{Vec2(0, 0), Vec2(2, 2), std::numbers::pi / 4});
  EXPECT_NEAR(r[0].y(), -std::sqrt(2.0), 1e-12);  // corner (−1,−1) rotated to straight down
  EXPECT_NEAR(r[0].x(), 0.0, 1e-12);
}

TEST(Geometry, BoxClosestPointAndSignedDistance) {
  const Obstacle b = box(Vec2(0, 0), Vec2(4, 2));
  EXPECT_LT((closestPoint(b, Vec2(5, 0)) - Vec2(2, 0)).norm(), 1e-15);
  EXPECT_NEAR(signedDistance(b, Vec2(5, 0)), 3.0, 1e-15);
  EXPECT_LT((closestPoint(b, Vec2(5, 5)) - Vec2(2, 1)).norm(), 1e-15);  // corner
  EXPECT_NEAR(signedDistance(b, Vec2(5, 5)), 5.0, 1e-12);
  EXPECT_EQ(closestPoint(b, Vec2(0.5, 0.2)), Vec2(0.5, 0.2));  // inside: itself
  EXPECT_NEAR(signedDistance(b, Vec2(0.5, 0.2)), -0.8, 1e-12);  // nearest face y = 1
  // Rotated 90°: now 2 wide in x, 4 tall in y.
  const Obstacle r = box(Vec2(10, 0), Vec2(4, 2), std::numbers::pi / 2);
  EXPECT_NEAR(signedDistance(r, Vec2(10, 5)), 3.0, 1e-12);
  EXPECT_NEAR(signedDistance(r, Vec2(12, 0)), 1.0, 1e-12);
  const auto bb = boundingBox(r);
  EXPECT_LT((bb.first - Vec2(9, -2)).norm(), 1e-12);
  EXPECT_LT((bb.second - Vec2(11, 2)).norm(), 1e-12);
}

TEST(Geometry, Circle) {
  const Obstacle c{"c", CircleObstacle{Vec2(1, 1), 2.0}};
  EXPECT_LT((closestPoint(c, Vec2(1, 6)) - Vec2(1, 3)).norm(), 1e-15);
  EXPECT_NEAR(signedDistance(c, Vec2(4, 5)), 3.0, 1e-15);
  EXPECT_NEAR(signedDistance(c, Vec2(1.5, 1)), -1.5, 1e-15);
  EXPECT_EQ(closestPoint(c, Vec2(1.5, 1)), Vec2(1.5, 1));
  const auto bb = boundingBox(c);
  EXPECT_EQ(bb.first, Vec2(-1, -1));
  EXPECT_EQ(bb.second, Vec2(3, 3));
}

TEST(Geometry, ConvexPolygonEitherOrientation) {
  const std::vector<Vec2> tri{Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)};
  for (bool reversed : {false, true}) {
    std::vector<Vec2> v = tri;
    if (reversed) std::reverse(v.begin(), v.end());
    const Obstacle p{"p", PolygonObstacle{v}};
    EXPECT_NEAR(signedDistance(p, Vec2(2, -2)), 2.0, 1e-15);
    EXPECT_LT((closestPoint(p, Vec2(2, -2)) - Vec2(2, 0)).norm(), 1e-15);
    // Beyond the hypotenuse 3x + 4y = 12: the point (4, 3) is 12/5 away.
    EXPECT_NEAR(signedDistance(p, Vec2(4, 3)), 12.0 / 5.0, 1e-12);
    EXPECT_NEAR(signedDistance(p, Vec2(0.5, 0.5)), -0.5, 1e-12);
    const auto bb = boundingBox(p);
    EXPECT_EQ(bb.first, Vec2(0, 0));
    EXPECT_EQ(bb.second, Vec2(4, 3));
  }
}

TEST(Geometry, WallIsUnsignedDistanceToPolyline) {
  const Obstacle open{"w", WallObstacle{{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, false}};
  EXPECT_NEAR(signedDistance(open, Vec2(5, -3)), 3.0, 1e-15);
  EXPECT_NEAR(signedDistance(open, Vec2(5, 3)), 3.0, 1e-15);   // no inside
  EXPECT_NEAR(signedDistance(open, Vec2(2, 8)), 8.0, 1e-12);  // open: nearest is (10, 8), no closing segment
  EXPECT_LT((closestPoint(open, Vec2(12, 5)) - Vec2(10, 5)).norm(), 1e-15);
  const Obstacle closed{"w", WallObstacle{{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, true}};
  // Closed: the segment (10,10) → (0,0) is the nearest, distance |8 − 2|/√2.
  EXPECT_NEAR(signedDistance(closed, Vec2(2, 8)), 6.0 / std::sqrt(2.0), 1e-12);
  EXPECT_GE(signedDistance(closed, Vec2(7, 2)), 0.0);  // inside the loop still positive
  const auto bb = boundingBox(closed);
  EXPECT_EQ(bb.second, Vec2(10, 10));
}

TEST(Geometry, PolygonAreaSign) {
  const std::vector<Vec2> sq{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  EXPECT_NEAR(polygonArea(sq), 1.0, 1e-15);
  std::vector<Vec2> cw(sq.rbegin(), sq.rend());
  EXPECT_NEAR(polygonArea(cw), -1.0, 1e-15);
  EXPECT_EQ(polygonArea({Vec2(0, 0), Vec2(1, 1)}), 0.0);
}

TEST(Geometry, IsConvex) {
  const std::vector<Vec2> sq{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  EXPECT_TRUE(isConvex(sq));
  EXPECT_TRUE(isConvex(std::vector<Vec2>(sq.rbegin(), sq.rend())));
  EXPECT_TRUE(isConvex({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1, 1)}));  // collinear vertex allowed
  EXPECT_FALSE(isConvex({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0.5), Vec2(2, 2), Vec2(0, 2)}));  // concave
  // Pentagram: all turns the same way, but it winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * (2 * k) / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_FALSE(isConvex(star));
  EXPECT_FALSE(isConvex({Vec2(0, 0), Vec2(1, 0)}));
  EXPECT_FALSE(isConvex({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)}));  // degenerate
}

TEST(Geometry, IsSimplePolygon) {
  EXPECT_TRUE(isSimplePolygon({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0.5), Vec2(2, 2), Vec2(0, 2)}));  // concave, simple
  EXPECT_FALSE(isSimplePolygon({Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)}));  // bow-tie
  EXPECT_FALSE(isSimplePolygon({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0)}));  // folds back on itself
  EXPECT_FALSE(isSimplePolygon({Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 0), Vec2(0, 2)}));  // vertex touches edge
  EXPECT_TRUE(isSimplePolygon({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}));
}

TEST(Geometry, ClosestPointOnSegment) {
  EXPECT_EQ(closestPointOnSegment(Vec2(0, 0), Vec2(2, 0), Vec2(-1, 1)), Vec2(0, 0));
  EXPECT_EQ(closestPointOnSegment(Vec2(0, 0), Vec2(2, 0), Vec2(1, 1)), Vec2(1, 0));
  EXPECT_EQ(closestPointOnSegment(Vec2(1, 1), Vec2(1, 1), Vec2(5, 5)), Vec2(1, 1));
}

}  // namespace
}  // namespace formsim
