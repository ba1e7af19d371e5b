// The fast paths of the run against the plain computations they replace:
//  - CellGrid (tools/sim/cell_grid.hpp) finds exactly the points and boxes a brute-force scan does;
//  - PhysicsWorld::sense's culled ray fan sees what the unculled fan of senseRays sees.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "physics/physics_world.hpp"
#include "cli/bench_workload.hpp"
#include "sim/cell_grid.hpp"

namespace formsim {
namespace {

std::vector<Vec2> randomPoints(int n, double size, std::uint64_t seed) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(size * hashUniform(seed, 0, static_cast<std::uint64_t>(i), 0),
                   size * hashUniform(seed, 0, static_cast<std::uint64_t>(i), 1));
  return p;
}

TEST(CellGrid, PointQueriesMatchBruteForce) {
  const std::vector<Vec2> points = randomPoints(2000, 100.0, 1);
  CellGrid grid;
  grid.buildPoints(points, 1.5);
  for (int q = 0; q < 200; ++q) {
    const Vec2 p = randomPoints(1, 110.0, 100 + static_cast<std::uint64_t>(q))[0] - Vec2(5, 5);
    const double r = 0.5 + 0.02 * q;  // up to 4.5 m, several cells
    std::vector<int> fast, slow;
    grid.query(p - Vec2(r, r), p + Vec2(r, r), [&](int j) {
      if ((points[static_cast<std::size_t>(j)] - p).norm() <= r) fast.push_back(j);
    });
    for (std::size_t j = 0; j < points.size(); ++j)
      if ((points[j] - p).norm() <= r) slow.push_back(static_cast<int>(j));
    std::sort(fast.begin(), fast.end());
    EXPECT_EQ(fast, slow) << "query " << q;
    EXPECT_TRUE(std::adjacent_find(fast.begin(), fast.end()) == fast.end()) << "a point reported twice";
  }
}

TEST(CellGrid, SpreadOutPointsKeepTheCellBudget) {
  // Two clusters 1 km apart: the cell grows so the grid stays O(n), and queries still work.
  std::vector<Vec2> points = {Vec2(0, 0), Vec2(0.5, 0), Vec2(1000, 1000), Vec2(1000.2, 1000)};
  CellGrid grid;
  grid.buildPoints(points, 0.1);
  EXPECT_GT(grid.cellSize(), 0.1);
  std::vector<int> found;
  grid.query(Vec2(999, 999), Vec2(1001, 1001), [&](int j) {
    if ((points[static_cast<std::size_t>(j)] - Vec2(1000, 1000)).norm() <= 1.0) found.push_back(j);
  });
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<int>{2, 3}));
}

TEST(CellGrid, BoxesOverlappingAPointAreListedOnce) {
  const std::vector<Vec2> centres = randomPoints(300, 60.0, 2);
  std::vector<Vec2> lo, hi;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double half = 0.2 + 3.0 * hashUniform(3, 0, k, 0);
    lo.push_back(centres[k] - Vec2(half, half));
    hi.push_back(centres[k] + Vec2(half, half));
  }
  CellGrid grid;
  grid.buildBoxes(lo, hi, 2.0);
  for (const Vec2& p : randomPoints(300, 60.0, 4)) {
    std::vector<int> fast, slow;
    grid.query(p, p, [&](int k) {
      const auto u = static_cast<std::size_t>(k);
      if ((p.array() >= lo[u].array()).all() && (p.array() <= hi[u].array()).all()) fast.push_back(k);
    });
    for (std::size_t k = 0; k < lo.size(); ++k)
      if ((p.array() >= lo[k].array()).all() && (p.array() <= hi[k].array()).all()) slow.push_back(static_cast<int>(k));
    EXPECT_EQ(fast, slow);  // one cell per point query: ascending, no repeats
  }
}

TEST(CulledRayFan, SensesWhatTheFullFanSees) {
  // The bench world (boxes and circles at 5 % cover): without noise, every sensed point is
  // exactly the end of one of the robot's rays (senseRays casts every ray against every
  // candidate), and the nearest sensed distance is the nearest ray hit.
  BenchWorkloadDef def;
  def.robots = 600;
  const ScenarioSpec spec = benchScenario(def);
  std::vector<RobotBodyDef> defs(static_cast<std::size_t>(spec.count), spec.robot);
  for (std::size_t i = 0; i < defs.size(); ++i) {
    defs[i].initial = spec.start.states[i];
    defs[i].sensor.noise_stddev = 0.0;
    // Spread the robots over their cells so many stand near obstacles.
    defs[i].initial.p_WA += Vec2(8.0 * (hashUniform(9, 1, i, 0) - 0.5), 8.0 * (hashUniform(9, 1, i, 1) - 0.5));
    defs[i].initial.theta = 6.283 * hashUniform(9, 1, i, 2);
  }
  PhysicsWorld world(PhysicsConfig{}, spec.obstacles, defs);
  std::vector<SensedObstacle> sensed;
  std::vector<Vec2> ends;
  int robots_sensing = 0;
  for (int i = 0; i < spec.count; ++i) {
    world.sense(i, 0, sensed);
    world.senseRays(i, ends);
    const Vec2 origin = world.robotState(i).p_WA;
    // A ray that hits nothing ends at the full range (up to rounding): not a hit.
    const double no_hit = spec.robot.sensor.range * (1.0 - 1e-7);
    double nearest_ray = no_hit;
    for (const Vec2& e : ends) nearest_ray = std::min(nearest_ray, (e - origin).norm());
    double nearest_sensed = no_hit;
    for (const SensedObstacle& s : sensed) {
      nearest_sensed = std::min(nearest_sensed, (s.p_W - origin).norm());
      EXPECT_TRUE(std::find(ends.begin(), ends.end(), s.p_W) != ends.end()) << "robot " << i << " obstacle " << s.obstacle;
    }
    EXPECT_EQ(nearest_sensed, nearest_ray) << "robot " << i;
    if (!sensed.empty()) ++robots_sensing;
  }
  EXPECT_GT(robots_sensing, 50);  // the test sees obstacles, not just empty space
}

}  // namespace
}  // namespace formsim
