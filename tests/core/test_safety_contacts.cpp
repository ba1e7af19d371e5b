// The safety layer's answers to the contacts of the challenge suite (docs/safety.md, "The
// challenge table"): the stopping-point barrier (core/stopping_point_barrier.hpp) and the
// bounded box (core/safety_box.hpp), alone and inside filterHandleAcceleration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/safety_box.hpp"
#include "core/safety_filter.hpp"
#include "core/stopping_point_barrier.hpp"

namespace formsim {
namespace {

Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

TEST(StoppingPointBarrier, TheBackupAlwaysMeetsIt) {
  // Braking along the own velocity at a (or stopping within the step) meets the bound for
  // every slack, so the safety QP keeps its common point (docs/safety.md §3).
  Rng rng(5);
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 n = unit(rng.uniform(-M_PI, M_PI));
    Vec2 v = unit(rng.uniform(-M_PI, M_PI)) * rng.uniform(1e-4, 3.0);
    if (-n.dot(v) <= 0.0) v = -v;  // approaching
    const double a = rng.uniform(0.2, 3.0), dt = rng.uniform(0.001, 0.2), slack = rng.uniform(-1.0, 2.0);
    const HalfPlane c = stoppingPointBound(n, v, slack, a, dt);
    EXPECT_NEAR(c.n.norm(), 1.0, 1e-12);
    const Vec2 u_b = v.norm() > a * dt ? Vec2(-a * v.normalized()) : Vec2(-v / dt);
    EXPECT_GE(c.n.dot(u_b), c.b - 1e-12 * (1 + std::abs(c.b))) << trial;
  }
}

TEST(StoppingPointBarrier, OnItsLineTheStoppingPointAdvancesBySlack) {
  // On the constraint's line the stopping point h + v‖v‖/(2a) moves toward the other point
  // along n by `slack` in one step, up to the linearisation (second order in u dt).
  const Vec2 n(0.0, 1.0);                // the other point is below
  const Vec2 v = 1.5 * unit(-0.3);       // moving east and a little down: approaching
  const double a = 1.0;
  for (double dt : {0.05, 0.01, 0.001}) {
    const double slack = 0.3 * dt;  // a step's worth: the command stays O(1)
    const HalfPlane c = stoppingPointBound(n, v, slack, a, dt);
    const Vec2 tangent(-c.n.y(), c.n.x());
    const Vec2 u = c.b * c.n + 0.1 * tangent;  // a point on the line
    const auto stopAlongN = [&](const Vec2& h, const Vec2& vel) { return n.dot(h + vel * vel.norm() / (2 * a)); };
    const Vec2 h1 = v * dt + 0.5 * u * dt * dt, v1 = v + u * dt;
    const double advance = stopAlongN(Vec2::Zero(), v) - stopAlongN(h1, v1);
    EXPECT_NEAR(advance, slack, 3.0 * dt * dt) << dt;
  }
}

// A robot state whose handle moves at velocity `v` (heading along v, no turn rate: ḣ = v e).
SafetyRobot robotMoving(const Vec2& handle, const Vec2& v) {
  SafetyRobot r;
  r.params = RobotParams{1.0, 0.08, 0.2, 0.4};
  r.state.theta = std::atan2(v.y(), v.x());
  r.state.v = v.norm();
  r.state.p_WA = handle - r.params.handle_length * unit(r.state.theta);
  r.handle = handleState(r.state, r.params.handle_length);
  return r;
}

TEST(SafetyFilter, PairConvergingAtAShallowAngleKeepsItsGap) {
  // Two handle points 4 m apart, both driven at 1.6 m/s toward one goal 20 m ahead: their
  // paths converge at a shallow angle. Braking each line at the backup's deceleration alone
  // let the pair lose 0.4 m of their 0.1 m margin (uturn_world seed 6); with the stopping-
  // point barrier the handle points stay 2 (r + L) + margin apart, up to millimetres.
  SafetyConfig config;
  config.enabled = true;
  const double dt = 0.05, reach = 0.6, keep = 2 * reach + config.margin;
  Vec2 h[2] = {Vec2(0, 2), Vec2(0, -2)}, v[2] = {Vec2(1.6, 0), Vec2(1.6, 0)};
  const Vec2 goal(20, 0);
  std::vector<HalfPlane> scratch;
  double least = 1e9;
  for (int step = 0; step < 400; ++step) {
    Vec2 u[2];
    for (int i = 0; i < 2; ++i) {
      const int j = 1 - i;
      const Vec2 to_goal = goal - h[i];
      const Vec2 wanted = to_goal.norm() > 1.0 ? Vec2(1.6 * to_goal.normalized()) : Vec2::Zero();
      const Vec2 u_nom = 2.0 * (wanted - v[i]);
      const SafetyNeighbor other{h[j], v[j], reach};
      u[i] = filterHandleAcceleration(config, robotMoving(h[i], v[i]), u_nom, {}, {&other, 1}, dt, scratch).u;
    }
    for (int i = 0; i < 2; ++i) {
      h[i] += v[i] * dt + 0.5 * u[i] * dt * dt;
      v[i] += u[i] * dt;
    }
    least = std::min(least, (h[0] - h[1]).norm() - keep);
  }
  EXPECT_GT(least, -0.005);
  EXPECT_LT(least, 0.05);  // they did come together: the barrier held them at the margin
}

TEST(SafetyBox, IsTheMotorsBoxCutToTheBound) {
  const Vec2 e = unit(0.4), e_perp(-e.y(), e.x()), c = 0.3 * e + 0.2 * e_perp;
  HalfPlane box[4];
  safetyBox(e, c, 1e9, 1e9, 1.5, box);  // strong motors: the bound decides
  EXPECT_NEAR(box[0].b, -1.5, 1e-12);    // e·u ≥ −1.5
  EXPECT_NEAR(box[1].b, -1.5, 1e-12);    // e·u ≤ 1.5
  safetyBox(e, c, 0.5, 0.5, 1.5, box);   // weak motors: their box around c decides
  EXPECT_NEAR(box[0].b, 0.3 - 0.5, 1e-12);
  EXPECT_NEAR(box[1].b, -(0.3 + 0.5), 1e-12);
  EXPECT_NEAR(box[2].b, 0.2 - 0.5, 1e-12);
  safetyBox(e, 5.0 * e, 0.5, 0.5, 1.5, box);  // the motors cannot reach [−1.5, 1.5] along e: theirs
  EXPECT_NEAR(box[0].b, 4.5, 1e-12);
  EXPECT_NEAR(box[1].b, -5.5, 1e-12);
}

TEST(SafetyFilter, SqueezedNearlyHeadOnDoesNotShootSideways) {
  // A robot at rest inside the margin of a robot below and of a wall point above, the two
  // lines 0.5° from opposite. When each demanded a push of decel away (the earlier cap), their
  // common points lay ~100 m/s² sideways, and with unbounded motors the exact projection went
  // there (dead_end_cup seed 7: −650 m/s², a 31 rad/s spin into the neighbours). Capped at the
  // backup's own n·u_b = 0 (at rest), they ask for no approach: a thin wedge at the origin, and
  // the command stays within max(decel, ‖u_nom‖), along the wedge.
  SafetyConfig config;
  config.enabled = true;
  config.horizon = false;
  std::vector<HalfPlane> scratch;
  const SafetyRobot robot = robotMoving(Vec2(0, 0), Vec2::Zero());  // heading east, at rest
  const Vec2 h = robot.handle.p_WH;
  const SafetyNeighbor below{h - 1.25 * unit(M_PI / 2 + 0.0044), Vec2::Zero(), 0.6};
  const std::vector<Vec2> wall{h + 0.65 * unit(M_PI / 2 - 0.0044)};
  const Vec2 u_nom(0.6, 0.1);
  const SafetyResult r = filterHandleAcceleration(config, robot, u_nom, wall, {&below, 1}, 0.05, scratch);
  EXPECT_TRUE(r.active);
  EXPECT_FALSE(r.infeasible);
  const double bound = std::max(config.decel, u_nom.norm());
  EXPECT_LE(std::abs(r.u.x()), bound + 1e-9);
  EXPECT_LE(std::abs(r.u.y()), bound + 1e-9);
  EXPECT_NEAR(r.u.y(), 0.0, 0.02);  // balanced between the two pushes
}

}  // namespace
}  // namespace formsim
