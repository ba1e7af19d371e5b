#include <gtest/gtest.h>

#include <cmath>

#include "render/triangulate.hpp"

namespace formsim::render {
namespace {

double signedArea(const Point& a, const Point& b, const Point& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

double polygonArea(const std::vector<Point>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}

// Even-odd rule point-in-polygon.
bool inside(const std::vector<Point>& poly, Point q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point &a = poly[i], &b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

// Triangles are CCW, cover exactly the polygon's area, and lie inside it.
void expectValidTriangulation(const std::vector<Point>& poly, std::size_t expected_triangles) {
  const auto tris = triangulatePolygon(poly);
  ASSERT_EQ(tris.size(), expected_triangles);
  double area = 0;
  for (const auto& t : tris) {
    const double a = signedArea(poly[t[0]], poly[t[1]], poly[t[2]]);
    EXPECT_GT(a, 0.0);
    area += a;
    const Point c{(poly[t[0]].x + poly[t[1]].x + poly[t[2]].x) / 3,
                  (poly[t[0]].y + poly[t[1]].y + poly[t[2]].y) / 3};
    EXPECT_TRUE(inside(poly, c)) << "centroid " << c.x << "," << c.y;
  }
  EXPECT_NEAR(area, std::fabs(polygonArea(poly)), 1e-12);
}

TEST(Triangulate, ConvexSquareEitherOrientation) {
  const std::vector<Point> ccw = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  expectValidTriangulation(ccw, 2);
  const std::vector<Point> cw = {{0, 0}, {0, 2}, {2, 2}, {2, 0}};
  expectValidTriangulation(cw, 2);
}

TEST(Triangulate, ConcaveShapes) {
  // An L: area 3.
  const std::vector<Point> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  expectValidTriangulation(l, 4);
  EXPECT_DOUBLE_EQ(polygonArea(l), 3.0);
  // A U (a notch from the top), clockwise.
  const std::vector<Point> u = {{0, 0}, {0, 3}, {1, 3}, {1, 1}, {2, 1}, {2, 3}, {3, 3}, {3, 0}};
  expectValidTriangulation(u, 6);
}

TEST(Triangulate, RepeatedAndCollinearVerticesAreHandled) {
  // Square with a repeated vertex, a collinear mid-edge vertex and a closing duplicate.
  const std::vector<Point> p = {{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  const auto tris = triangulatePolygon(p);
  double area = 0;
  for (const auto& t : tris) {
    const double a = signedArea(p[t[0]], p[t[1]], p[t[2]]);
    EXPECT_GT(a, 0.0);
    area += a;
  }
  EXPECT_NEAR(area, 4.0, 1e-12);
}

TEST(Triangulate, DegenerateInputsGiveNoTriangles) {
  EXPECT_TRUE(triangulatePolygon({}).empty());
  EXPECT_TRUE(triangulatePolygon({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(triangulatePolygon({{0, 0}, {1, 1}, {2, 2}}).empty());  // zero area
}

TEST(Triangulate, SelfIntersectingInputTerminates) {
  const std::vector<Point> bowtie = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  const auto tris = triangulatePolygon(bowtie);
  EXPECT_LE(tris.size(), 2u);
  for (const auto& t : tris)
    for (int i : t) EXPECT_LT(i, 4);
}

}  // namespace
}  // namespace formsim::render
