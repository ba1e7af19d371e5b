#include "core/path_planner.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace formsim {
namespace {

double length(const std::vector<Vec2>& p) {
  double s = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
  return s;
}

// Smallest signed distance to any obstacle, sampled every `step` metres along the polyline.
double minClearanceAlong(const std::vector<Vec2>& path, const std::vector<Obstacle>& obstacles, double step = 0.01) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[k] - path[k - 1]).norm() / step)));
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = path[k - 1] + (path[k] - path[k - 1]) * (static_cast<double>(i) / n);
      for (const Obstacle& o : obstacles) best = std::min(best, signedDistance(o, p));
    }
  }
  return best;
}

Obstacle box(Vec2 c, Vec2 size) { return Obstacle{"", BoxObstacle{c, size, 0.0}}; }

// Shortest path from S around a rounded rectangle (box ⊕ disc r) to G, S and G on the box's
// axis: two tangents to the corner circles, two arcs, the top face. Exact, for comparison.
double analyticAroundBox(double sx, double half_w, double half_h, double r) {
  const Vec2 s(sx, 0.0), c(-half_w, half_h);
  const double d = (c - s).norm();
  const double tangent = std::sqrt(d * d - r * r);
  const double beta = std::atan2(c.y() - s.y(), c.x() - s.x());  // S → corner centre
  const double alpha = std::asin(r / d);                           // tangent beyond that
  return 2.0 * (tangent + r * (beta + alpha)) + 2.0 * half_w;
}

TEST(PathPlanner, StraightLineWhenNothingInTheWay) {
  const std::vector<Obstacle> obs = {box(Vec2(0, 10), Vec2(2, 2))};
  auto path = planPath(Vec2(-5, 0), Vec2(5, 0), obs, 1.0);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 2u);
  EXPECT_EQ(path->front(), Vec2(-5, 0));
  EXPECT_EQ(path->back(), Vec2(5, 0));
}

TEST(PathPlanner, AroundOneBoxMatchesAnalyticShortestInflatedPath) {
  // Box 4 m × 2 m at the origin, start and goal 10 m either side, clearance 1 m.
  const std::vector<Obstacle> obs = {box(Vec2(0, 0), Vec2(4, 2))};
  const double c = 1.0;
  auto path = planPath(Vec2(-10, 0), Vec2(10, 0), obs, c);
  ASSERT_TRUE(path);
  const double exact = analyticAroundBox(-10.0, 2.0, 1.0, c);
  const double got = length(*path);
  // Never shorter than the true shortest path (the planner's obstacle contains the exact
  // inflated one), longer by at most the N-gon's factor on the arcs (< 1 cm here).
  EXPECT_GE(got, exact - 1e-9);
  EXPECT_NEAR(got, exact, 0.01);
  EXPECT_GE(minClearanceAlong(*path, obs), c - 1e-6);
}

TEST(PathPlanner, ClearanceRespectedAmongMixedObstacles) {
  const std::vector<Obstacle> obs = {
      box(Vec2(0, 0), Vec2(3, 8)),
      Obstacle{"disc", CircleObstacle{Vec2(8, -2), 2.0}},
      Obstacle{"tri", PolygonObstacle{{Vec2(14, -6), Vec2(18, -6), Vec2(16, 3)}}},
      Obstacle{"wall", WallObstacle{{Vec2(22, -10), Vec2(22, 4), Vec2(26, 8)}, false}},
  };
  for (double c : {0.5, 1.5, 2.5}) {
    auto path = planPath(Vec2(-10, 0), Vec2(34, 0), obs, c);
    ASSERT_TRUE(path) << "clearance " << c;
    EXPECT_GE(minClearanceAlong(*path, obs), c - 1e-6) << "clearance " << c;
    EXPECT_EQ(path->front(), Vec2(-10, 0));
    EXPECT_EQ(path->back(), Vec2(34, 0));
  }
}

TEST(PathPlanner, NoPathIntoAClosedWall) {
  // The goal is inside a closed square wall: unreachable at any clearance, even 0.
  const std::vector<Obstacle> obs = {
      Obstacle{"pen", WallObstacle{{Vec2(-2, -2), Vec2(2, -2), Vec2(2, 2), Vec2(-2, 2)}, true}}};
  EXPECT_FALSE(planPath(Vec2(-10, 0), Vec2(0, 0), obs, 0.0));
  EXPECT_FALSE(planPath(Vec2(-10, 0), Vec2(0, 0), obs, 0.5));
  EXPECT_FALSE(planWidestPath(Vec2(-10, 0), Vec2(0, 0), obs, 1.0));
  // The same wall left open on one side lets the path in.
  const std::vector<Obstacle> open = {
      Obstacle{"pen", WallObstacle{{Vec2(-2, -2), Vec2(2, -2), Vec2(2, 2), Vec2(-2, 2)}, false}}};
  auto path = planPath(Vec2(-10, 0), Vec2(0, 0), open, 0.5);
  ASSERT_TRUE(path);
  EXPECT_GE(minClearanceAlong(*path, open), 0.5 - 1e-6);
}

TEST(PathPlanner, StartTooCloseToAnObstacleHasNoPath) {
  const std::vector<Obstacle> obs = {box(Vec2(0, 0), Vec2(2, 2))};
  EXPECT_FALSE(planPath(Vec2(1.5, 0), Vec2(10, 0), obs, 1.0));  // 0.5 m from the box
  EXPECT_TRUE(planPath(Vec2(1.5, 0), Vec2(10, 0), obs, 0.4));
}

TEST(PathPlanner, WidestClearanceThroughAGapIsHalfTheGap) {
  // An arena (closed wall 40 m × 20 m) split by a barrier at x ∈ [-1, 1] with one gap of
  // width w around y = 0: the only way from left to right is the gap, so the widest clearance
  // is w/2 (the arena walls are 9 m or more from start, goal and gap).
  const double w = 3.0;
  const std::vector<Obstacle> obs = {
      Obstacle{"arena", WallObstacle{{Vec2(-20, -10), Vec2(20, -10), Vec2(20, 10), Vec2(-20, 10)}, true}},
      box(Vec2(0, -10 + 0.5 * (10 - w / 2)), Vec2(2, 10 - w / 2)),
      box(Vec2(0, 10 - 0.5 * (10 - w / 2)), Vec2(2, 10 - w / 2)),
  };
  PlannerConfig config;
  config.clearance_tolerance = 1e-3;
  auto planned = planWidestPath(Vec2(-10, 0), Vec2(10, 0), obs, 4.0, config);
  ASSERT_TRUE(planned);
  EXPECT_TRUE(planned->squeezed);
  EXPECT_DOUBLE_EQ(planned->requested, 4.0);
  EXPECT_NEAR(planned->clearance, w / 2, 2e-3);
  EXPECT_LE(planned->clearance, w / 2 + 1e-9);
  EXPECT_GE(minClearanceAlong(planned->waypoints, obs), planned->clearance - 1e-6);
  EXPECT_NEAR(planned->length, 20.0, 1e-6);  // straight through the gap's middle

  // A clearance that fits is used as asked.
  auto easy = planWidestPath(Vec2(-10, 0), Vec2(10, 0), obs, 1.0, config);
  ASSERT_TRUE(easy);
  EXPECT_FALSE(easy->squeezed);
  EXPECT_DOUBLE_EQ(easy->clearance, 1.0);
}

TEST(PathPlanner, ZeroThicknessWallBlocksAtZeroClearance) {
  const std::vector<Obstacle> obs = {Obstacle{"w", WallObstacle{{Vec2(0, -5), Vec2(0, 5)}, false}}};
  auto path = planPath(Vec2(-3, 0), Vec2(3, 0), obs, 0.0);
  ASSERT_TRUE(path);
  EXPECT_GT(path->size(), 2u);  // goes around an end, not through the wall
  EXPECT_NEAR(length(*path), 2.0 * std::hypot(3.0, 5.0), 1e-3);
}

TEST(PathPlanner, DeterministicAndSymmetricTieBroken) {
  // Symmetric problem: going over or under is equally long; the answer must be the same
  // every call.
  const std::vector<Obstacle> obs = {box(Vec2(0, 0), Vec2(2, 2))};
  auto a = planPath(Vec2(-6, 0), Vec2(6, 0), obs, 1.0);
  auto b = planPath(Vec2(-6, 0), Vec2(6, 0), obs, 1.0);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t k = 0; k < a->size(); ++k) EXPECT_EQ((*a)[k], (*b)[k]);
}

TEST(PathPlanner, InflatedPolygonsContainTheExactInflatedSet) {
  const std::vector<Obstacle> obs = {Obstacle{"c", CircleObstacle{Vec2(1, 2), 1.5}}};
  const double c = 0.7;
  auto polys = inflatedObstacles(obs, c);
  ASSERT_EQ(polys.size(), 1u);
  // Every hull vertex is at least r + c from the centre, and every edge's midpoint too.
  for (std::size_t k = 0; k < polys[0].size(); ++k) {
    const Vec2 mid = 0.5 * (polys[0][k] + polys[0][(k + 1) % polys[0].size()]);
    EXPECT_GE((mid - Vec2(1, 2)).norm(), 1.5 + c - 1e-9);
  }
}

TEST(PathPlanner, RejectsBadArguments) {
  EXPECT_THROW(planPath(Vec2(0, 0), Vec2(1, 0), {}, -1.0), std::invalid_argument);
  EXPECT_THROW(planPath(Vec2(0, 0), Vec2(NAN, 0), {}, 1.0), std::invalid_argument);
  PlannerConfig bad;
  bad.circle_segments = 3;
  EXPECT_THROW(planPath(Vec2(0, 0), Vec2(1, 0), {}, 1.0, bad), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
