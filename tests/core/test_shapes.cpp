// Formation shapes and their default neighbour graphs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "core/formation_graph.hpp"
#include "core/rigidity.hpp"
#include "core/shapes.hpp"

namespace formsim {
namespace {

Vec2 centroid(const std::vector<Vec2>& p) {
  Vec2 c = Vec2::Zero();
  for (const auto& q : p) c += q;
  return c / static_cast<double>(p.size());
}

double minDistance(const std::vector<Vec2>& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) d = std::min(d, (p[i] - p[j]).norm());
  return d;
}

// Every point's mirror image y → −y is also a point.
bool mirrorSymmetric(const std::vector<Vec2>& p) {
  for (const auto& q : p) {
    const Vec2 m(q.x(), -q.y());
    if (std::none_of(p.begin(), p.end(), [&](const Vec2& r) { return (r - m).norm() < 1e-9; })) return false;
  }
  return true;
}

bool bothDirections(const std::vector<std::vector<int>>& nb) {
  for (std::size_t i = 0; i < nb.size(); ++i)
    for (int j : nb[i]) {
      const auto& back = nb[static_cast<std::size_t>(j)];
      if (std::find(back.begin(), back.end(), static_cast<int>(i)) == back.end()) return false;
    }
  return true;
}

struct Case {
  ShapeKind kind;
  int count;
  bool symmetric;
};

TEST(Shapes, CountsSpacingCentroidSymmetryAndNeighbours) {
  const std::vector<Case> cases{
      {ShapeKind::Diamond, 4, true},   {ShapeKind::Diamond, 6, true},   {ShapeKind::Diamond, 9, true},
      {ShapeKind::Diamond, 12, true},  {ShapeKind::Line, 2, true},      {ShapeKind::Line, 5, true},
      {ShapeKind::Triangle, 3, true},  {ShapeKind::Triangle, 6, true},  {ShapeKind::Triangle, 10, true},
      {ShapeKind::Triangle, 8, false}, {ShapeKind::Circle, 3, true},    {ShapeKind::Circle, 12, true},
      {ShapeKind::V, 7, true},         {ShapeKind::V, 6, false},        {ShapeKind::Square, 4, true},
      {ShapeKind::Square, 12, true},   {ShapeKind::Grid, 9, true},      {ShapeKind::Grid, 7, false},
      {ShapeKind::Grid, 1, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(static_cast<int>(c.kind)) + " n=" + std::to_string(c.count));
    ShapeParams p;
    p.kind = c.kind;
    p.count = c.count;
    p.spacing = 2.5;
    const Formation f = makeShape(p);
    ASSERT_EQ(f.size(), static_cast<std::size_t>(c.count));
    EXPECT_LT(centroid(f.offsets).norm(), 1e-12);
    if (c.count > 1) {
      EXPECT_NEAR(minDistance(f.offsets), 2.5, 1e-9);
    }
    if (c.symmetric) {
      EXPECT_TRUE(mirrorSymmetric(f.offsets));
    }
    EXPECT_NO_THROW(validateFormation(f));
    EXPECT_TRUE(isConnected(f.neighbors));
    EXPECT_TRUE(bothDirections(f.neighbors));
    // Every default edge joins robots a spacing apart (nearest neighbours), except the
    // closing edges of V arms to the apex, which are also s: so all of them.
    for (const Edge& e : edgesFromFormation(f)) EXPECT_NEAR(e.distance, 2.5, 1e-9);
  }
}

TEST(Shapes, ThesisDiamondOfSixIsApexPairPairApex) {
  ShapeParams p;
  p.kind = ShapeKind::Diamond;
  p.count = 6;
  p.spacing = 2.0;
  const Formation f = makeShape(p);
  std::map<long, int> rows;  // x (in mm) → robots
  for (const auto& o : f.offsets) ++rows[std::lround(o.x() * 1000)];
  ASSERT_EQ(rows.size(), 4u);
  std::vector<int> counts;
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) counts.push_back(it->second);  // front to back
  EXPECT_EQ(counts, (std::vector<int>{1, 2, 2, 1}));
  // Front apex on the axis of travel, the pairs s apart across it.
  const auto front = *std::max_element(f.offsets.begin(), f.offsets.end(),
                                       [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  EXPECT_NEAR(front.y(), 0.0, 1e-12);
  // Front-to-back length: two triangle heights and one spacing.
  EXPECT_NEAR((rows.rbegin()->first - rows.begin()->first) / 1000.0, 2.0 * std::sqrt(3.0) + 2.0, 1e-3);
}

TEST(Shapes, CircleRadiusAndOrder) {
  ShapeParams p;
  p.kind = ShapeKind::Circle;
  p.count = 12;
  p.spacing = 2.0;
  Formation f = makeShape(p);
  const double R = 2.0 / (2.0 * std::sin(std::numbers::pi / 12));
  for (const auto& o : f.offsets) EXPECT_NEAR(o.norm(), R, 1e-12);
  EXPECT_NEAR(f.offsets[0].x(), R, 1e-12);     // robot 0 at the front
  EXPECT_GT(f.offsets[1].y(), 0.0);            // counter-clockwise
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(f.neighbors[i].size(), 2u);  // ring
  p.radius = 6.0;
  f = makeShape(p);
  for (const auto& o : f.offsets) EXPECT_NEAR(o.norm(), 6.0, 1e-12);
}

TEST(Shapes, LineAbreastOrColumn) {
  ShapeParams p;
  p.kind = ShapeKind::Line;
  p.count = 5;
  p.spacing = 3.0;
  Formation f = makeShape(p);
  for (const auto& o : f.offsets) EXPECT_NEAR(o.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.offsets.front().y(), 6.0, 1e-12);
  p.column = true;
  f = makeShape(p);
  for (const auto& o : f.offsets) EXPECT_NEAR(o.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.offsets.front().x(), 6.0, 1e-12);
  // Chain: the ends have one neighbour, the others two.
  EXPECT_EQ(f.neighbors.front().size(), 1u);
  EXPECT_EQ(f.neighbors[2].size(), 2u);
}

TEST(Shapes, VApexLeadsAndArmsTrailAtHalfAngle) {
  ShapeParams p;
  p.kind = ShapeKind::V;
  p.count = 7;
  p.spacing = 2.0;
  p.v_angle = 0.5;
  const Formation f = makeShape(p);
  const Vec2 apex = f.offsets[0];
  for (std::size_t i = 1; i < 7; ++i) {
    const Vec2 d = f.offsets[i] - apex;
    EXPECT_LT(d.x(), 0.0);
    EXPECT_NEAR(std::atan2(std::abs(d.y()), -d.x()), 0.5, 1e-12);
  }
  EXPECT_EQ(f.neighbors[0].size(), 2u);  // apex joins both arms
}

TEST(Shapes, SquarePerimeterSides) {
  ShapeParams p;
  p.kind = ShapeKind::Square;
  p.count = 8;
  p.spacing = 1.0;
  const Formation f = makeShape(p);
  for (const auto& o : f.offsets) EXPECT_NEAR(std::max(std::abs(o.x()), std::abs(o.y())), 1.0, 1e-12);
  for (const auto& nb : f.neighbors) EXPECT_EQ(nb.size(), 2u);
}

TEST(Shapes, CountsThatDoNotFitThrow) {
  auto make = [](ShapeKind k, int n) {
    ShapeParams p;
    p.kind = k;
    p.count = n;
    return makeShape(p);
  };
  EXPECT_THROW(make(ShapeKind::Diamond, 5), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Diamond, 7), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Diamond, 2), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Square, 6), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Circle, 2), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Line, 1), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::V, 2), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Triangle, 2), std::invalid_argument);
  EXPECT_THROW(make(ShapeKind::Grid, 0), std::invalid_argument);
  ShapeParams p;
  p.kind = ShapeKind::V;
  p.count = 5;
  p.v_angle = std::numbers::pi / 2;
  EXPECT_THROW(makeShape(p), std::invalid_argument);
  p.kind = ShapeKind::Circle;
  p.v_angle = 0.5;
  p.spacing = 0.0;
  EXPECT_THROW(makeShape(p), std::invalid_argument);
  try {
    make(ShapeKind::Diamond, 5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("6"), std::string::npos);  // lists allowed counts
  }
}

TEST(Shapes, ValidateFormationRejectsBadNeighbours) {
  Formation f;
  f.offsets = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  f.neighbors = {{1}, {2}, {0}};
  EXPECT_NO_THROW(validateFormation(f));
  f.neighbors = {{1}, {3}, {0}};
  EXPECT_THROW(validateFormation(f), std::invalid_argument);
  f.neighbors = {{0}, {2}, {0}};
  EXPECT_THROW(validateFormation(f), std::invalid_argument);
  f.neighbors = {{1, 1}, {2}, {0}};
  EXPECT_THROW(validateFormation(f), std::invalid_argument);
  f.neighbors = {{1}, {2}};
  EXPECT_THROW(validateFormation(f), std::invalid_argument);
  f.neighbors.clear();
  EXPECT_NO_THROW(validateFormation(f));
}

TEST(Shapes, IsConnected) {
  EXPECT_TRUE(isConnected({{1}, {}, {1}}));   // one-way edges count
  EXPECT_FALSE(isConnected({{1}, {0}, {}}));
  EXPECT_TRUE(isConnected({{}}));
}

TEST(Shapes, RigidNeighborsAreMinimallyRigid) {
  for (auto [kind, n] : std::vector<std::pair<ShapeKind, int>>{
           {ShapeKind::Circle, 12}, {ShapeKind::Diamond, 6}, {ShapeKind::V, 7}, {ShapeKind::Square, 8},
           {ShapeKind::Grid, 9}}) {
    ShapeParams p;
    p.kind = kind;
    p.count = n;
    Formation f = makeShape(p);
    f.neighbors = rigidNeighbors(f.offsets);
    const auto edges = edgesFromFormation(f);
    EXPECT_EQ(edges.size(), static_cast<std::size_t>(2 * (2 * n - 3)));  // both directions
    EXPECT_TRUE(checkRigidity(f.offsets, edges).rigid);
    EXPECT_TRUE(bothDirections(f.neighbors));
  }
  // The elongated diamond's default lattice graph flexes in its middle square.
  ShapeParams p;
  p.kind = ShapeKind::Diamond;
  p.count = 6;
  const Formation d = makeShape(p);
  EXPECT_EQ(checkRigidity(d.offsets, edgesFromFormation(d)).missing, 1);
  p.count = 9;
  const Formation r = makeShape(p);
  EXPECT_TRUE(checkRigidity(r.offsets, edgesFromFormation(r)).rigid);
}

}  // namespace
}  // namespace formsim
