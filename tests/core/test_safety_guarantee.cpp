// The safety layer's guarantee (docs/safety.md §4), as a property over random crowds: a robot
// whose backup keeps clear of a sensed obstacle point is never sent a command after which it
// comes within D of that point during the step, or after which its backup no longer keeps
// clear, whatever its neighbours do (receding, approaching, already inside the margin), with
// walls, corners and thin walls, and the motor box.
//
// The check here is independent of core/backup_invariant.cpp: the step's path is sampled at
// 65 points, and the next backup is stepped to rest and sampled along its way.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/backup_invariant.hpp"
#include "core/geometry.hpp"
#include "core/metrics.hpp"
#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/safety_filter.hpp"

namespace formsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The least distance from p of the handle's path during the step and of the next backup, as
// the physics takes the step (semi-implicit: v' = v + u dt, h' = h + v' dt, along the segment
// [h, h']). The next backup is stepped here, step by step to rest, not taken from backupStop.
struct Exact {
  double path = 0.0, backup = 0.0, resolution = 1e-9;
};

Exact exactClearances(const Vec2& h, const Vec2& v, const Vec2& u, double a, double dt, const Vec2& p) {
  Exact e;
  const Vec2 v1 = v + u * dt, h1 = h + v1 * dt;
  e.path = (closestPointOnSegment(h, h1, p) - p).norm();
  // Braking along v1 keeps its direction: the backup runs along v̂1, its speed stepped to rest.
  double run = 0.0;
  for (double speed = v1.norm(); speed > 0.0;) {
    speed = speed > a * dt ? speed - a * dt : 0.0;
    run += speed * dt;
  }
  const Vec2 stop = v1.norm() > 0.0 ? Vec2(h1 + v1.normalized() * run) : h1;
  e.backup = (closestPointOnSegment(h1, stop, p) - p).norm();
  return e;
}

struct Counts {
  long crowds = 0, points = 0, checked = 0, tight = 0, receding_inside = 0, approaching = 0, changed = 0, guarded = 0,
       infeasible = 0, failures = 0;
};

// One random crowd: robot, sensed points (walls, corners, thin walls, some tight, i.e. the
// backup passes within a few mm of D), neighbours, a hostile nominal command.
void randomCrowd(Rng& rng, Counts& counts) {
  RobotParams params;
  params.handle_length = rng.uniform(0.05, 0.4);
  params.radius = rng.uniform(0.1, 0.6);
  params.mass = rng.uniform(0.5, 20.0);
  params.inertia = params.mass * rng.uniform(0.02, 0.2);
  SafetyConfig config;
  config.enabled = true;
  config.margin = rng.uniform(0.0, 0.2);
  config.decel = rng.uniform(0.3, 3.0);
  config.range = 2.0 * (params.radius + params.handle_length) + config.margin + rng.uniform(0.5, 4.0);
  config.horizon = rng.uniform(0.0, 1.0) < 0.5;
  const double dt = std::array<double, 4>{0.005, 0.01, 0.02, 0.05}[rng.next() % 4];
  const double a = config.decel;

  UnicycleState state;
  state.theta = rng.uniform(-kPi, kPi);
  state.v = rng.uniform(-0.5, 2.5);
  state.omega = rng.uniform(-2.0, 2.0);
  SafetyRobot robot;
  robot.state = state;
  robot.params = params;
  robot.handle = handleState(state, params.handle_length);
  // Motors that can brake at a around the drift (the guarantee's assumption), in most crowds;
  // weak ones in the rest (then only the fallback's order is checked, below).
  const bool strong = rng.uniform(0.0, 1.0) < 0.85;
  const double drift = params.handle_length * state.omega * state.omega + std::abs(state.v * state.omega);
  const double motor = strong ? (a + drift) * rng.uniform(1.5, 6.0) : a * rng.uniform(0.1, 0.9);
  robot.max_force = motor * params.mass;
  robot.max_torque = motor * params.inertia / params.handle_length;
  robot.sensor_range = params.handle_length + params.radius + config.margin + rng.uniform(1.0, 5.0);

  const Vec2 h = robot.handle.p_WH, v = robot.handle.v_WH;
  const double keep = params.radius + params.handle_length + config.margin;
  const Vec2 stop = h + backupStop(v, a, dt);

  // Obstacle points.
  std::vector<Vec2> points;
  const int features = 1 + static_cast<int>(rng.next() % 4);
  for (int f = 0; f < features; ++f) {
    // An anchor at distance keep + slack from a point of the backup segment (tight when the
    // slack is small, and the anchor is then the point the backup passes nearest).
    const double along = rng.uniform(0.0, 1.0);
    const Vec2 base = h + (stop - h) * along;
    const double phi = rng.uniform(-kPi, kPi);
    const Vec2 dir(std::cos(phi), std::sin(phi));
    const double slack = rng.uniform(0.0, 1.0) < 0.5 ? rng.uniform(0.0, 0.005) : rng.uniform(0.0, 1.5);
    const Vec2 anchor = base + dir * (keep + slack);
    const int kind = static_cast<int>(rng.next() % 3);
    const double spacing = rng.uniform(0.01, 0.3);
    if (kind == 0) {
      // A wall through the anchor, across dir: points every `spacing`.
      const Vec2 along_wall(-dir.y(), dir.x());
      const double half = rng.uniform(0.2, 3.0);
      for (double s = -half; s <= half; s += spacing) points.push_back(anchor + along_wall * s);
    } else if (kind == 1) {
      // A corner: two walls meeting at the anchor.
      const double turn = rng.uniform(0.3, kPi - 0.3);
      const Vec2 d1(-dir.y(), dir.x());
      const Vec2 d2 = rotate(d1, turn);
      for (double s = 0.0; s <= 2.0; s += spacing) {
        points.push_back(anchor + d1 * s);
        points.push_back(anchor + d2 * s);
      }
    } else {
      // A thin wall seen edge-on: its end at the anchor, running away from the robot.
      for (double s = 0.0; s <= 2.0; s += spacing) points.push_back(anchor + dir * s);
    }
  }
  // The guarantee covers the points the backup keeps clear of; the others (already too close)
  // are in the crowd too, as a robot would sense them.
  long safe_points = 0;
  for (const Vec2& p : points) {
    const double c = backupClearance(h, v, a, dt, p);
    if (c >= keep) {
      ++safe_points;
      if (c < keep + 0.005) ++counts.tight;
    }
  }
  counts.points += safe_points;

  // Neighbours: around the robot, some inside the margin, receding or approaching.
  std::vector<SafetyNeighbor> neighbors;
  const int m = static_cast<int>(rng.next() % 7);
  for (int k = 0; k < m; ++k) {
    SafetyNeighbor j;
    j.reach = rng.uniform(0.15, 0.9);
    const double phi = rng.uniform(-kPi, kPi);
    const Vec2 dir(std::cos(phi), std::sin(phi));
    const double d = rng.uniform(0.3, config.range);
    j.p_WH = h + dir * d;
    const double speed_j = rng.uniform(0.0, 2.5);
    const double psi = rng.uniform(-kPi, kPi);
    j.v_WH = Vec2(std::cos(psi), std::sin(psi)) * speed_j;
    const bool inside = d < params.radius + params.handle_length + j.reach + config.margin;
    const bool receding = dir.dot(v) < 0.0;  // robot i moves away from j
    if (inside && receding) ++counts.receding_inside;
    if (!receding) ++counts.approaching;
    neighbors.push_back(j);
  }

  // A hostile nominal command: at the nearest point, or anywhere, up to 8 m/s².
  Vec2 u_nom;
  if (!points.empty() && rng.uniform(0.0, 1.0) < 0.7) {
    const Vec2& p = points[rng.next() % points.size()];
    u_nom = (p - h).normalized() * rng.uniform(0.0, 8.0);
  } else {
    const double phi = rng.uniform(-kPi, kPi);
    u_nom = Vec2(std::cos(phi), std::sin(phi)) * rng.uniform(0.0, 8.0);
  }

  std::vector<Vec2> surface = points;
  std::vector<HalfPlane> scratch;
  const SafetyResult r = filterHandleAcceleration(config, robot, u_nom, surface, neighbors, dt, scratch);
  ++counts.crowds;
  if (r.active) ++counts.changed;
  if (r.guarded) ++counts.guarded;
  if (r.infeasible) ++counts.infeasible;

  // What the motors deliver: the filtered u, or the law's command clamped by the motors.
  const Vec2 e(std::cos(state.theta), std::sin(state.theta)), e_perp(-e.y(), e.x());
  const Vec2 c = state.v * state.omega * e_perp - params.handle_length * state.omega * state.omega * e;
  const double a_f = robot.max_force / params.mass, a_t = params.handle_length * robot.max_torque / params.inertia;
  const Vec2 u = r.active ? r.u
                          : Vec2(c + std::clamp(e.dot(u_nom - c), -a_f, a_f) * e +
                                 std::clamp(e_perp.dot(u_nom - c), -a_t, a_t) * e_perp);
  // The filter's output is always one the motors deliver as asked.
  EXPECT_LE(std::abs(e.dot(u - c)), a_f * (1 + 1e-9) + 1e-9);
  EXPECT_LE(std::abs(e_perp.dot(u - c)), a_t * (1 + 1e-9) + 1e-9);

  const Vec2 u_b = backupAcceleration(v, a, dt);
  const bool backup_deliverable = std::abs(e.dot(u_b - c)) <= a_f && std::abs(e_perp.dot(u_b - c)) <= a_t;
  if (!backup_deliverable) return;  // outside the guarantee's assumption
  // Points beyond what the step and the next backup can reach (triangle inequality, from the
  // u sent) cannot be approached: the exact sampling is spent on the others.
  const Vec2 v1 = v + u * dt;
  const double reach_out = v1.norm() * dt + v1.squaredNorm() / (2.0 * a) + 1e-6;
  for (const Vec2& p : points) {
    if ((p - h).norm() > keep + reach_out) continue;
    if (backupClearance(h, v, a, dt, p) < keep) continue;
    ++counts.checked;
    const Exact x = exactClearances(h, v, u, a, dt, p);
    const bool ok = x.path >= keep - x.resolution - 1e-8 && x.backup >= keep - x.resolution - 1e-8;
    if (!ok) {
      ++counts.failures;
      ADD_FAILURE() << "point (" << p.x() << ", " << p.y() << "): path " << x.path << " backup " << x.backup
                    << " keep " << keep << " h (" << h.x() << ", " << h.y() << ") v (" << v.x() << ", " << v.y()
                    << ") u (" << u.x() << ", " << u.y() << ") dt " << dt << " a " << a;
      return;
    }
  }
}

TEST(SafetyGuarantee, HoldsOverAHundredThousandRandomCrowds) {
  Rng rng(2025);
  Counts counts;
  for (int k = 0; k < 100000 && counts.failures == 0; ++k) randomCrowd(rng, counts);
  std::printf(
      "crowds %ld, sensed points kept clear %ld (tight, within 5 mm: %ld; within reach, checked exactly: %ld), receding neighbours inside the "
      "margin %ld, approaching neighbours %ld; commands changed %ld, moved toward the backup %ld, infeasible %ld, "
      "failures %ld\n",
      counts.crowds, counts.points, counts.tight, counts.checked, counts.receding_inside, counts.approaching, counts.changed,
      counts.guarded, counts.infeasible, counts.failures);
  EXPECT_EQ(counts.crowds, 100000);
  EXPECT_EQ(counts.failures, 0);
  // The crowds exercise what they claim to.
  EXPECT_GT(counts.tight, 10000);
  EXPECT_GT(counts.receding_inside, 10000);
  EXPECT_GT(counts.guarded, 100);
}

// The cup-trap report (issue 25): a robot at 1.6 m/s heading into a wall just beyond its
// braking distance, its two neighbours inside the margin on either side and behind, so the
// robot recedes from both. The earlier layer capped both receding lines at the full braking
// value, pushing away from each neighbour: opposite demands, with the wall's braking demand
// infeasible, and the equal relaxation cancelled the braking. Now the robot brakes.
TEST(SafetyGuarantee, ReceivingNeighboursInsideTheMarginDoNotCancelTheBraking) {
  SafetyConfig config;
  config.enabled = true;
  SafetyRobot robot;
  robot.params = RobotParams{};
  robot.max_force = 20.0;
  robot.max_torque = 5.0;
  robot.state.theta = 0.0;
  robot.state.v = 1.6;
  robot.handle = handleState(robot.state, robot.params.handle_length);
  const double dt = 0.02, a = config.decel;
  const Vec2 h = robot.handle.p_WH, v = robot.handle.v_WH;
  const double keep = robot.params.radius + robot.params.handle_length + config.margin;
  // The wall ahead, across x, 2 mm beyond where the backup stops.
  const double x_wall = h.x() + backupStop(v, a, dt).x() + keep + 0.002;
  std::vector<Vec2> wall;
  for (double y = -2.0; y <= 2.0; y += 0.05) wall.push_back(Vec2(x_wall, y));
  // The neighbours: behind-left and behind-right, inside the margin, drifting toward it.
  const double reach = robot.params.radius + robot.params.handle_length;
  const SafetyNeighbor left{h + Vec2(-0.3, 1.0), Vec2(0.3, -0.3), reach};
  const SafetyNeighbor right{h + Vec2(-0.3, -1.0), Vec2(0.3, 0.3), reach};
  ASSERT_LT((left.p_WH - h).norm(), 2 * reach + config.margin);
  std::vector<SafetyNeighbor> neighbors{left, right};
  std::vector<HalfPlane> scratch;
  const Vec2 u_nom(0.0, 0.0);  // the law coasts: zero force, as in the report
  const SafetyResult r = filterHandleAcceleration(config, robot, u_nom, wall, neighbors, dt, scratch);
  EXPECT_TRUE(r.active);
  EXPECT_FALSE(r.infeasible);
  // It brakes at (about) a, and its backup still keeps clear of the wall.
  EXPECT_LT(r.u.x(), -0.9 * a);
  EXPECT_TRUE(keepsBackupClear(h, v, r.u, a, dt, wall, keep, 10.0, 1e-9));
}

// Closed loop: a handle point driven at a wall (a thin wall's end, a corner) by a law that
// pushes at 5 m/s², filtered every step, never comes within D of a point it sensed.
TEST(SafetyGuarantee, ClosedLoopNeverReachesASensedPoint) {
  Rng rng(7);
  for (int episode = 0; episode < 200; ++episode) {
    SafetyConfig config;
    config.enabled = true;
    config.horizon = false;
    config.decel = rng.uniform(0.5, 2.0);
    SafetyRobot robot;
    robot.params = RobotParams{};
    robot.max_force = 1e4;
    robot.max_torque = 1e4;
    const double dt = 0.02, a = config.decel;
    const double keep = robot.params.radius + robot.params.handle_length + config.margin;
    // Thin wall (a row of points) with its end toward the robot, at a random angle.
    const double phi = rng.uniform(-kPi, kPi);
    const Vec2 end(std::cos(phi) * 4.0, std::sin(phi) * 4.0);
    std::vector<Vec2> points;
    for (double s = 0.0; s <= 1.0; s += 0.02) points.push_back(end + end.normalized() * s);
    Vec2 h = Vec2::Zero(), v = Vec2::Zero();
    double least = 1e300;
    std::vector<HalfPlane> scratch;
    for (int step = 0; step < 600; ++step) {
      // The handle's heading follows its velocity (feedback linearisation); ω from the turn.
      const double theta = v.norm() > 1e-9 ? std::atan2(v.y(), v.x()) : phi;
      robot.state = unicycleFromHandle(h, v, theta, robot.params.handle_length);
      robot.handle = {h, v};
      // Aim slightly off the end so the robot grazes it.
      const Vec2 aim = end + Vec2(-end.y(), end.x()).normalized() * rng.uniform(-0.3, 0.3);
      const Vec2 u_nom = (aim - h).normalized() * 5.0;
      const SafetyResult r = filterHandleAcceleration(config, robot, u_nom, points, {}, dt, scratch);
      const Vec2 u = r.u;
      const double reach_out = (v + u * dt).norm() * dt + 1e-6;
      for (const Vec2& p : points)
        if ((p - h).norm() <= keep + reach_out) least = std::min(least, exactClearances(h, v, u, a, dt, p).path);
      v = v + u * dt;  // as the physics steps (semi-implicit)
      h = h + v * dt;
    }
    EXPECT_GE(least, keep - 1e-6) << "episode " << episode;
  }
}

}  // namespace
}  // namespace formsim
