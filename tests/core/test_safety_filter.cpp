// The safety layer's barrier (core/braking_barrier.hpp) and filter (core/safety_filter.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/braking_barrier.hpp"
#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/safety_filter.hpp"

namespace formsim {
namespace {

// The definition brakingBound solves: holding a for dt keeps the gap ≥ 0 during the step and
// ends in S = {g ≥ 0, ġ ≥ 0 or ġ² ≤ 2 A g}.
bool safeAfter(double gap, double rate, double a, double A, double dt) {
  const double g1 = gap + rate * dt + 0.5 * a * dt * dt, r1 = rate + a * dt;
  if (g1 < 0) return false;
  if (rate < 0 && r1 > 0 && gap - rate * rate / (2 * a) < 0) return false;  // dip inside the step
  return r1 >= 0 || r1 * r1 <= 2 * A * g1;
}

bool safeState(double gap, double rate, double A) { return gap >= 0 && (rate >= 0 || rate * rate <= 2 * A * gap); }

TEST(BrakingBarrier, IsTheLeastSafeAcceleration) {
  Rng rng(3);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double gap = rng.uniform(0.0, 3.0), rate = rng.uniform(-3.0, 3.0);
    const double A = rng.uniform(0.2, 4.0), dt = rng.uniform(0.001, 0.5);
    if (!safeState(gap, rate, A)) continue;
    ++checked;
    const double a = brakingBound(gap, rate, A, dt);
    // From a safe state, braking at A always qualifies (a_min ≤ A) ...
    EXPECT_LE(a, A + 1e-12);
    // ... a_min is safe, and slightly less is not (unless a_min = A's cap was not needed).
    const double eps = 1e-7 * (1 + std::abs(a));
    EXPECT_TRUE(safeAfter(gap, rate, a + eps, A, dt)) << gap << " " << rate << " " << A << " " << dt;
    EXPECT_FALSE(safeAfter(gap, rate, a - 100 * eps, A, dt)) << gap << " " << rate << " " << A << " " << dt;
  }
  EXPECT_GT(checked, 10000);
}

TEST(BrakingBarrier, AtRestFarAwayAllowsApproach) {
  // 2 m of gap, at rest, A = 1: the robot may accelerate toward the obstacle.
  EXPECT_LT(brakingBound(2.0, 0.0, 1.0, 0.05), -1.0);
  // On the stopping parabola (ġ² = 2 A g) at small dt it must brake at about A.
  EXPECT_NEAR(brakingBound(0.5, -1.0, 1.0, 1e-4), 1.0, 1e-3);
  // Unsafe (inside the gap and approaching): capped at A.
  EXPECT_EQ(brakingBound(-0.1, -1.0, 1.0, 0.05), 1.0);
}

TEST(BrakingBarrier, ClosedLoopNeverClosesTheGap) {
  // A double integrator pushed at the obstacle as hard as 5 m/s², filtered: the exact
  // trajectory (checked at 20 points inside every step) keeps g ≥ 0, for several dt.
  for (double dt : {0.001, 0.01, 0.05, 0.2, 0.5}) {
    double g = 4.0, r = -1.5;
    const double A = 1.0;
    double min_gap = g;
    for (int k = 0; k < static_cast<int>(40.0 / dt); ++k) {
      const double a = std::max(-5.0, brakingBound(g, r, A, dt));
      for (int s = 1; s <= 20; ++s) {
        const double t = dt * s / 20.0;
        min_gap = std::min(min_gap, g + r * t + 0.5 * a * t * t);
      }
      g += r * dt + 0.5 * a * dt * dt;
      r += a * dt;
    }
    EXPECT_GE(min_gap, -1e-9) << "dt " << dt;
    // ... and it does get close: the barrier is not timid (to within a step's travel at A).
    EXPECT_LT(g, 0.05 + 0.5 * A * dt * dt) << "dt " << dt;
  }
}

SafetyRobot robotAt(const Vec2& axle, double theta, double v) {
  SafetyRobot r;
  r.params = RobotParams{1.0, 0.08, 0.2, 0.4};
  r.state.p_WA = axle;
  r.state.theta = theta;
  r.state.v = v;
  r.handle = handleState(r.state, r.params.handle_length);
  return r;
}

TEST(SafetyFilter, FreeSpaceLeavesTheCommandAlone) {
  SafetyConfig config;
  config.enabled = true;
  std::vector<HalfPlane> scratch;
  const SafetyRobot robot = robotAt(Vec2(0, 0), 0.0, 0.5);
  const SafetyResult r = filterHandleAcceleration(config, robot, Vec2(0.3, -0.2), {}, {}, 0.02, scratch);
  EXPECT_FALSE(r.active);
  EXPECT_EQ(r.u, Vec2(0.3, -0.2));
}

TEST(SafetyFilter, BrakesBeforeAWallAndKeepsTheTangentialPart) {
  SafetyConfig config;
  config.enabled = true;
  config.horizon = false;
  std::vector<HalfPlane> scratch;
  // Handle at x = 0.2 moving at 1 m/s toward a wall point 1 m ahead; the law pushes on.
  const SafetyRobot robot = robotAt(Vec2(0, 0), 0.0, 1.0);
  const std::vector<Vec2> wall{Vec2(1.2, 0.0)};
  const SafetyResult r = filterHandleAcceleration(config, robot, Vec2(2.0, 0.7), wall, {}, 0.02, scratch);
  EXPECT_TRUE(r.active);
  EXPECT_FALSE(r.infeasible);
  // The constraint is along −x: the x component becomes the barrier's bound, y is untouched.
  const double gap = 1.0 - (0.4 + 0.2) - config.margin;
  EXPECT_NEAR(r.u.x(), -brakingBound(gap, -1.0, config.decel, 0.02), 1e-12);
  EXPECT_NEAR(r.u.y(), 0.7, 1e-12);
}

TEST(SafetyFilter, ReciprocalPairSharesTheChangeSymmetrically) {
  SafetyConfig config;
  config.enabled = true;
  std::vector<HalfPlane> scratch;
  // Two robots head-on at 1 m/s each, handles 2.32 m apart: each has half of the 1.02 m gap,
  // just outside its stopping distance (1² ≤ 2a·0.51), so the bound is not the cap.
  const SafetyRobot a = robotAt(Vec2(-1.36, 0), 0.0, 1.0);
  const SafetyRobot b = robotAt(Vec2(1.36, 0), M_PI, 1.0);
  const double reach = 0.6;
  const SafetyNeighbor seen_by_a{b.handle.p_WH, b.handle.v_WH, reach};
  const SafetyNeighbor seen_by_b{a.handle.p_WH, a.handle.v_WH, reach};
  const SafetyResult ra = filterHandleAcceleration(config, a, Vec2(1, 0), {}, {&seen_by_a, 1}, 0.02, scratch);
  const SafetyResult rb = filterHandleAcceleration(config, b, Vec2(-1, 0), {}, {&seen_by_b, 1}, 0.02, scratch);
  EXPECT_TRUE(ra.active);
  EXPECT_TRUE(rb.active);
  EXPECT_NEAR(ra.u.x(), -rb.u.x(), 1e-12);
  EXPECT_NEAR(ra.u.y(), -rb.u.y(), 1e-9);
  // Each brakes its own approach within its share of the gap, here half of it (equal speeds).
  const double d = (a.handle.p_WH - b.handle.p_WH).norm();
  const double share = 0.5 * (d - 2 * reach - config.margin);
  EXPECT_NEAR(ra.u.x(), -brakingBound(share, -1.0, config.decel, 0.02), 1e-9);
}

TEST(SafetyFilter, StaysInTheMotorBox) {
  SafetyConfig config;
  config.enabled = true;
  config.horizon = false;
  std::vector<HalfPlane> scratch;
  SafetyRobot robot = robotAt(Vec2(0, 0), 0.3, 1.0);
  robot.state.omega = 0.4;
  robot.handle = handleState(robot.state, robot.params.handle_length);
  robot.max_force = 2.0;   // a_F = 2 m/s²
  robot.max_torque = 0.5;  // a_T = L T / J = 1.25 m/s²
  const std::vector<Vec2> wall{robot.handle.p_WH + Vec2(0.75, 0.2)};
  const SafetyResult r = filterHandleAcceleration(config, robot, Vec2(3, 3), wall, {}, 0.05, scratch);
  EXPECT_TRUE(r.active);
  // What the motors would be asked for: within their limits.
  const WheelInput in = feedbackLinearize(robot.state, robot.params, r.u);
  EXPECT_LE(std::abs(in.force), 2.0 + 1e-9);
  EXPECT_LE(std::abs(in.torque), 0.5 + 1e-9);
}

TEST(SafetyFilter, SqueezedBetweenTwoWallsHoldsWithoutAPush) {
  SafetyConfig config;
  config.enabled = true;
  config.horizon = false;
  std::vector<HalfPlane> scratch;
  // Walls 0.5 m either side of the handle: both inside the protective disk (0.6 + 0.1). At rest
  // the backup is to stay (u_b = 0), so each wall's line asks for no approach (n·u ≥ n·u_b = 0),
  // not for a push of decel away from it (the earlier cap, which made the two infeasible).
  const SafetyRobot robot = robotAt(Vec2(0, 0), 0.0, 0.0);
  const Vec2 h = robot.handle.p_WH;
  const std::vector<Vec2> walls{h + Vec2(0, 0.5), h - Vec2(0, 0.5)};
  const SafetyResult r = filterHandleAcceleration(config, robot, Vec2(0.2, 0.3), walls, {}, 0.02, scratch);
  EXPECT_TRUE(r.active);
  EXPECT_FALSE(r.infeasible);
  EXPECT_EQ(r.violation, 0.0);
  EXPECT_NEAR(r.u.y(), 0.0, 1e-9);  // toward neither wall
  EXPECT_NEAR(r.u.x(), 0.2, 1e-9);  // the free direction keeps the law's command
}

TEST(SafetyFilter, WeakMotorsBrakeAsHardAsTheyCan) {
  // Motors too weak to brake at decel (u_b outside the box), a wall ahead inside the braking
  // distance and a neighbour closing from behind: no u meets every line. The fallback relaxes
  // the world's lines by what they alone need (docs/safety.md §3, Infeasible), whatever the
  // neighbour's line asks, so the robot brakes as hard as its motors allow.
  SafetyConfig config;
  config.enabled = true;
  config.horizon = false;
  SafetyRobot robot = robotAt(Vec2(0, 0), 0.0, 1.5);  // 1.5 m/s along +x
  robot.max_force = 0.3;                            // 0.3 m/s² along the heading, decel 1
  std::vector<HalfPlane> scratch;
  const Vec2 h = robot.handle.p_WH;
  const double keep = robot.params.radius + robot.params.handle_length + config.margin;
  const std::vector<Vec2> wall{h + Vec2(keep + 0.9, 0.0)};       // ahead, inside 1.5²/2 m
  const SafetyNeighbor behind{h - Vec2(0.9, 0.0), Vec2(2.0, 0.0), 0.6};  // closing from behind
  const SafetyResult r = filterHandleAcceleration(config, robot, Vec2(0.5, 0.0), wall, {&behind, 1}, 0.02, scratch);
  EXPECT_TRUE(r.active);
  EXPECT_TRUE(r.infeasible);
  // As hard a brake as the motors give: the wall's line, relaxed by no more than it needs alone.
  EXPECT_NEAR(r.u.x(), -0.3, 1e-6);
}

TEST(SafetyFilter, ResultDoesNotDependOnTheOrderOfWhatItSees) {
  SafetyConfig config;
  config.enabled = true;
  Rng rng(11);
  std::vector<HalfPlane> scratch;
  for (int trial = 0; trial < 300; ++trial) {
    const SafetyRobot robot = robotAt(Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(-3, 3),
                                      rng.uniform(-1, 1.5));
    std::vector<Vec2> points;
    for (int k = 0; k < 4; ++k) points.push_back(robot.handle.p_WH + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2)));
    std::vector<SafetyNeighbor> others;
    for (int k = 0; k < 4; ++k)
      others.push_back({robot.handle.p_WH + Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3)),
                        Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), 0.6});
    const Vec2 u_nom(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const SafetyResult r = filterHandleAcceleration(config, robot, u_nom, points, others, 0.05, scratch);
    std::reverse(points.begin(), points.end());
    std::rotate(others.begin(), others.begin() + 1, others.end());
    const SafetyResult s = filterHandleAcceleration(config, robot, u_nom, points, others, 0.05, scratch);
    EXPECT_EQ(r.active, s.active);
    EXPECT_EQ(r.infeasible, s.infeasible);
    EXPECT_NEAR((r.u - s.u).norm(), 0.0, 1e-8 * (1 + r.u.norm())) << "trial " << trial;
  }
}

TEST(SafetySurfacePoints, ChordsBetweenAdjacentHitsOfOneObstacle) {
  // Rays 0 and 1 hit obstacle 3 at (1, −1) and (1, 1): the chord's nearest point to the
  // origin is (1, 0). Ray 5 alone hits obstacle 4. Ray 7 and ray 0 are adjacent (K = 8) but hit
  // different obstacles: no chord across the gap between them.
  const std::vector<RayHitPoint> hits{{0, 3, Vec2(1, -1)}, {1, 3, Vec2(1, 1)}, {5, 4, Vec2(-2, 0)},
                                      {7, 5, Vec2(0.5, -3)}};
  std::vector<Vec2> out;
  safetySurfacePoints(Vec2(0, 0), hits, 8, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR((out[0] - Vec2(1, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(out[1], Vec2(-2, 0));
  EXPECT_EQ(out[2], Vec2(0.5, -3));
}

TEST(SafetyHorizon, GapIsTheSmallerOfSensingAndRobotRange) {
  SafetyConfig config;
  const RobotParams p{1.0, 0.08, 0.2, 0.4};
  config.range = 4.0;
  // sensed: 3 − 0.2 − 0.7 = 2.1; robots: (4 − 1.3)/2 = 1.35.
  EXPECT_NEAR(safetyHorizonGap(config, p, 3.0), 1.35, 1e-12);
  config.range = 10.0;
  EXPECT_NEAR(safetyHorizonGap(config, p, 3.0), 2.1, 1e-12);
}

}  // namespace
}  // namespace formsim
