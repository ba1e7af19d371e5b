// Range sensing (docs/model.md §6): K rays from the axle, nearest hit per ray, nearest ray hit
// per obstacle. Distances are checked against the known geometry.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "core/rng.hpp"
#include "physics_test_util.hpp"

namespace formsim {
namespace {

using test::box;
using test::circle;
using test::diskRobot;
using test::wall;

RobotBodyDef sensingRobot(const Vec2& p, double theta, int rays = 16, double range = 3.0) {
  RobotBodyDef r = diskRobot(p, theta);
  r.sensor.rays = rays;
  r.sensor.range = range;
  return r;
}

// A wall face 2 m ahead along the heading: ray 0 hits it perpendicularly at exactly 2 m, every
// other ray farther (2 / cos of its angle), so the sensed point is the foot of the
// perpendicular.
TEST(Sensing, WallAtKnownDistance) {
  const double theta = 0.7;
  const Vec2 p(0.5, -1.0), fwd(std::cos(theta), std::sin(theta));
  // A box 1 m thick whose near face is 2 m ahead, rotated with the robot's heading.
  const Vec2 center = p + 2.5 * fwd;
  PhysicsWorld world({}, {box(center, Vec2(1.0, 10.0), theta)}, {sensingRobot(p, theta)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].obstacle, 0);
  EXPECT_NEAR(out[0].distance, 2.0, 1e-4);
  EXPECT_LT((out[0].p_W - (p + 2.0 * fwd)).norm(), 1e-4);
}

// Every obstacle kind at a known distance from the axle, each seen by a ray that meets it
// perpendicularly (ray k at 2πk/16): box face, circle, polygon edge, wall segment.
TEST(Sensing, EachObstacleKindAtKnownDistance) {
  const std::vector<Obstacle> obstacles = {
      box(Vec2(2.5, 0.0), Vec2(1.0, 1.0)),                              // face at x = 2 (ray 0)
      circle(Vec2(0.0, 2.8), 0.6),                                      // nearest point y = 2.2 (ray 4)
      Obstacle{"tri", PolygonObstacle{{Vec2(-1.5, -1.0), Vec2(-1.5, 1.0), Vec2(-2.5, 0.0)}}},  // edge x = −1.5 (ray 8)
      wall({Vec2(-3.0, -1.3), Vec2(3.0, -1.3)}),                        // y = −1.3 (ray 12)
  };
  PhysicsWorld world({}, obstacles, {sensingRobot(Vec2::Zero(), 0.0)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  ASSERT_EQ(out.size(), 4u);
  const double expected[] = {2.0, 2.2, 1.5, 1.3};
  const Vec2 points[] = {Vec2(2.0, 0.0), Vec2(0.0, 2.2), Vec2(-1.5, 0.0), Vec2(0.0, -1.3)};
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(out[static_cast<std::size_t>(m)].obstacle, m);
    EXPECT_NEAR(out[static_cast<std::size_t>(m)].distance, expected[m], 1e-4) << "obstacle " << m;
    EXPECT_LT((out[static_cast<std::size_t>(m)].p_W - points[m]).norm(), 1e-4) << "obstacle " << m;
  }
}

// Two obstacles give two closest points, listed by obstacle index whatever the ray order.
TEST(Sensing, TwoObstaclesTwoClosestPoints) {
  // Obstacle 0 behind the robot (ray 8, 1.8 m), obstacle 1 ahead (ray 0, 1.0 m).
  const std::vector<Obstacle> obstacles = {circle(Vec2(-2.3, 0.0), 0.5), box(Vec2(1.5, 0.0), Vec2(1.0, 0.4))};
  PhysicsWorld world({}, obstacles, {sensingRobot(Vec2::Zero(), 0.0)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].obstacle, 0);
  EXPECT_NEAR(out[0].distance, 1.8, 1e-4);
  EXPECT_EQ(out[1].obstacle, 1);
  EXPECT_NEAR(out[1].distance, 1.0, 1e-4);
}

// A ray stops at the first surface: with one ray along the heading, a circle 1 m ahead hides
// the box 2 m ahead behind it.
TEST(Sensing, RayStopsAtFirstSurface) {
  const std::vector<Obstacle> obstacles = {box(Vec2(2.5, 0.0), Vec2(1.0, 4.0)), circle(Vec2(1.3, 0.0), 0.3)};
  PhysicsWorld world({}, obstacles, {sensingRobot(Vec2::Zero(), 0.0, 1)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].obstacle, 1);
  EXPECT_NEAR(out[0].distance, 1.0, 1e-4);
}

// An obstacle just beyond the range (nearest point 3.05 m, R = 3 m: inside the broadphase's
// fattened box, so rays are cast and miss) and one far away (10 m: no broadphase candidate at
// all) give nothing.
TEST(Sensing, BeyondRangeGivesNothing) {
  PhysicsWorld near_miss({}, {box(Vec2(3.55, 0.0), Vec2(1.0, 1.0))}, {sensingRobot(Vec2::Zero(), 0.0)});
  std::vector<SensedObstacle> out = {SensedObstacle{7, Vec2::Zero(), 0.0}};  // cleared by sense
  near_miss.sense(0, 0, out);
  EXPECT_TRUE(out.empty());

  PhysicsWorld far_away({}, {circle(Vec2(10.0, 0.0), 0.5)}, {sensingRobot(Vec2::Zero(), 0.0)});
  out = {SensedObstacle{7, Vec2::Zero(), 0.0}};
  far_away.sense(0, 0, out);
  EXPECT_TRUE(out.empty());

  // The same box moved to 2.95 m is seen.
  PhysicsWorld in_range({}, {box(Vec2(3.45, 0.0), Vec2(1.0, 1.0))}, {sensingRobot(Vec2::Zero(), 0.0)});
  in_range.sense(0, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, 2.95, 1e-4);
}

// Robots are not obstacles: another robot right in front is not sensed, and a robot alone in
// an empty world gets an empty list.
TEST(Sensing, RobotsAreNotSensed) {
  PhysicsWorld world({}, {}, {sensingRobot(Vec2::Zero(), 0.0), sensingRobot(Vec2(1.0, 0.0), 0.0)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  EXPECT_TRUE(out.empty());
}

// A wall (zero thickness) is seen from both sides.
TEST(Sensing, WallSeenFromBothSides) {
  const Obstacle w = wall({Vec2(1.0, -3.0), Vec2(1.0, 3.0)});
  PhysicsWorld world({}, {w}, {sensingRobot(Vec2(0.0, 0.0), 0.0), sensingRobot(Vec2(2.5, 0.0), std::numbers::pi)});
  std::vector<SensedObstacle> out;
  world.sense(0, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, 1.0, 1e-4);
  world.sense(1, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, 1.5, 1e-4);
}

// Rays for drawing: end at the hit point, or at full range.
TEST(Sensing, SenseRaysEndAtHitOrRange) {
  PhysicsWorld world({}, {box(Vec2(2.5, 0.0), Vec2(1.0, 0.5))}, {sensingRobot(Vec2(0.0, 0.0), 0.0, 4, 3.0)});
  std::vector<Vec2> ends;
  world.senseRays(0, ends);
  ASSERT_EQ(ends.size(), 4u);
  EXPECT_LT((ends[0] - Vec2(2.0, 0.0)).norm(), 1e-4);   // hit
  EXPECT_LT((ends[1] - Vec2(0.0, 3.0)).norm(), 1e-4);   // free: full range
  EXPECT_LT((ends[2] - Vec2(-3.0, 0.0)).norm(), 1e-4);
  EXPECT_LT((ends[3] - Vec2(0.0, -3.0)).norm(), 1e-4);
}

// Noise: the range of each ray hit gets σ·hashNormal(seed, step, robot, ray), clipped to
// [0, R]. With one ray the sensed distance is exactly that.
TEST(Sensing, NoiseIsTheSeededCounterHash) {
  RobotBodyDef r = sensingRobot(Vec2::Zero(), 0.0, 1, 3.0);
  r.sensor.noise_stddev = 0.05;
  PhysicsConfig config;
  config.seed = 1234;
  PhysicsWorld world(config, {box(Vec2(2.5, 0.0), Vec2(1.0, 1.0))}, {r, r});
  std::vector<SensedObstacle> out;
  int differs_from_truth = 0;
  for (std::uint64_t step = 0; step < 50; ++step) {
    for (int i = 0; i < 2; ++i) {
      world.sense(i, step, out);
      ASSERT_EQ(out.size(), 1u);
      const double expected = std::clamp(2.0 + 0.05 * hashNormal(1234, step, static_cast<std::uint64_t>(i), 0), 0.0, 3.0);
      EXPECT_NEAR(out[0].distance, expected, 1e-5);
      EXPECT_NEAR(out[0].p_W.x(), expected, 1e-5);  // the point moves with the noisy range
      if (std::abs(out[0].distance - 2.0) > 1e-3) ++differs_from_truth;
    }
  }
  EXPECT_GT(differs_from_truth, 80);  // noise is really applied

  // Large noise is clipped to [0, R].
  r.sensor.noise_stddev = 100.0;
  PhysicsWorld noisy(config, {box(Vec2(2.5, 0.0), Vec2(1.0, 1.0))}, {r});
  for (std::uint64_t step = 0; step < 20; ++step) {
    noisy.sense(0, step, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_GE(out[0].distance, 0.0);
    EXPECT_LE(out[0].distance, 3.0);
  }
}

// sense() is const and thread-safe: two threads sensing all robots concurrently get what a
// single thread gets.
TEST(Sensing, ConcurrentSensingMatchesSequential) {
  std::vector<RobotBodyDef> robots;
  for (int i = 0; i < 8; ++i) {
    RobotBodyDef r = sensingRobot(Vec2(0.7 * i - 2.5, 0.3 * (i % 3)), 0.4 * i);
    r.sensor.noise_stddev = 0.02;
    robots.push_back(r);
  }
  const std::vector<Obstacle> obstacles = {box(Vec2(0.0, 2.5), Vec2(8.0, 1.0)), circle(Vec2(1.0, -2.0), 0.5),
                                           wall({Vec2(-4.0, -3.0), Vec2(4.0, -3.0)})};
  PhysicsWorld world({}, obstacles, robots);
  std::vector<std::vector<SensedObstacle>> sequential(8), parallel(8);
  for (int i = 0; i < 8; ++i) world.sense(i, 5, sequential[static_cast<std::size_t>(i)]);
  auto worker = [&](int first) {
    for (int rep = 0; rep < 200; ++rep)
      for (int i = first; i < 8; i += 2) world.sense(i, 5, parallel[static_cast<std::size_t>(i)]);
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  int seen = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_EQ(parallel[i].size(), sequential[i].size());
    seen += static_cast<int>(sequential[i].size());
    for (std::size_t m = 0; m < sequential[i].size(); ++m) {
      EXPECT_EQ(parallel[i][m].obstacle, sequential[i][m].obstacle);
      EXPECT_EQ(parallel[i][m].distance, sequential[i][m].distance);
    }
  }
  EXPECT_GT(seen, 8);  // the scene really has obstacles in range
}

}  // namespace
}  // namespace formsim
