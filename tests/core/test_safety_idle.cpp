// The safety filter leaves out the lines that no command of the box can break (core/safety_filter.cpp):
// the tests that decide it (core/braking_barrier.hpp bindsNoAcceleration,
// core/stopping_point_barrier.hpp stoppingPointIdle, core/safety_box.hpp safetyBoxReach) are
// checked against the bounds they stand for, and the filter against a reference that builds
// every line: the same bits out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/backup_invariant.hpp"
#include "core/braking_barrier.hpp"
#include "core/qp2d.hpp"
#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/safety_box.hpp"
#include "core/safety_filter.hpp"
#include "core/stopping_point_barrier.hpp"

namespace formsim {
namespace {

TEST(SafetyIdle, BrakingLineIdleMeansItsBoundIsBelowMinusU) {
  Rng rng(21);
  int idle = 0;
  const int trials = 200000;
  for (int trial = 0; trial < trials; ++trial) {
    const double gap = rng.uniform(-0.5, 6.0), rate = rng.uniform(-3.0, 3.0);
    const double A = rng.uniform(1e-3, 3.0), dt = rng.uniform(1e-3, 0.5), U = rng.uniform(0.0, 25.0);
    if (!bindsNoAcceleration(gap, rate, A, dt, U)) continue;
    ++idle;
    ASSERT_LT(brakingBound(gap, rate, A, dt), -U) << "gap " << gap << " rate " << rate << " A " << A << " dt " << dt
                                                   << " U " << U;
  }
  // Not vacuous: a good part of the lines of such a sample are idle.
  EXPECT_GT(idle, trials / 5);
}

TEST(SafetyIdle, BrakingLineIdleNearItsThreshold) {
  // Receding lines: idle exactly beyond U (A + U) dt² / (2A); the bound there is just below −U.
  const double A = 1.0, dt = 0.05, U = 2.0;
  const double threshold = U * (A + U) * dt * dt / (2.0 * A);
  EXPECT_FALSE(bindsNoAcceleration(threshold * 0.999, 0.0, A, dt, U));
  EXPECT_TRUE(bindsNoAcceleration(threshold * 1.001, 0.0, A, dt, U));
  EXPECT_LT(brakingBound(threshold * 1.001, 0.0, A, dt), -U);
  EXPECT_GT(brakingBound(threshold * 0.99, 0.0, A, dt), -U);  // the test is tight at rate 0
}

TEST(SafetyIdle, StoppingPointIdleMeansItsBoundIsBelowMinusU) {
  Rng rng(22);
  int idle = 0;
  const int trials = 200000;
  for (int trial = 0; trial < trials; ++trial) {
    const double phi = rng.uniform(-M_PI, M_PI), psi = rng.uniform(-M_PI, M_PI);
    const Vec2 n(std::cos(phi), std::sin(phi));
    const Vec2 v = rng.uniform(1e-3, 3.0) * Vec2(std::cos(psi), std::sin(psi));
    const double w = -n.dot(v);
    if (!(w > 0.0)) continue;
    const double slack = rng.uniform(-1.0, 5.0), a = rng.uniform(0.05, 3.0), dt = rng.uniform(1e-3, 0.5);
    const double U = rng.uniform(0.0, 25.0);
    if (!stoppingPointIdle(w, v.norm(), slack, a, dt, U)) continue;
    ++idle;
    const HalfPlane c = stoppingPointBound(n, v, slack, a, dt);
    ASSERT_LT(c.b, -U) << "trial " << trial;  // unit normal: n·u ≥ −‖u‖ ≥ −U > b
  }
  EXPECT_GT(idle, trials / 20);
}

TEST(SafetyIdle, BoxReachBoundsEveryCornerOfTheBox) {
  Rng rng(23);
  for (int trial = 0; trial < 20000; ++trial) {
    const double theta = rng.uniform(-M_PI, M_PI);
    const Vec2 e(std::cos(theta), std::sin(theta)), e_perp(-e.y(), e.x());
    const double v = rng.uniform(-2.0, 2.0), omega = rng.uniform(-30.0, 30.0), L = rng.uniform(0.05, 0.5);
    const Vec2 c = v * omega * e_perp - L * omega * omega * e;
    const double motor_e = rng.uniform(0.1, 50.0), motor_perp = rng.uniform(0.1, 50.0), bound = rng.uniform(0.1, 10.0);
    HalfPlane box[4];
    safetyBox(e, c, motor_e, motor_perp, bound, box);
    const double reach = safetyBoxReach(-L * omega * omega, v * omega, motor_e, motor_perp, bound);
    double farthest = 0.0;
    for (const double along : {box[0].b, -box[1].b})
      for (const double across : {box[2].b, -box[3].b}) farthest = std::max(farthest, (along * e + across * e_perp).norm());
    ASSERT_LE(farthest, reach) << "trial " << trial;
    EXPECT_LE(reach, farthest * (1.0 + 1e-8) + 1e-8) << "trial " << trial;  // and no looser than rounding
  }
}

// The filter as it was before idle lines were left out: every line, the QP over all of them,
// the same fallback (the world's lines first) and the same exact check.
SafetyResult filterWithEveryLine(const SafetyConfig& config, const SafetyRobot& robot, const Vec2& u_nom,
                                 const std::vector<Vec2>& points, const std::vector<SafetyNeighbor>& neighbors, double dt) {
  const RobotParams& p = robot.params;
  const double L = p.handle_length;
  const UnicycleState& s = robot.state;
  const Vec2 e(std::cos(s.theta), std::sin(s.theta)), e_perp(-e.y(), e.x());
  const Vec2 c = s.v * s.omega * e_perp - L * s.omega * s.omega * e;
  const double a_f = robot.max_force / p.mass, a_t = L * robot.max_torque / p.inertia;
  HalfPlane box[4];
  safetyBox(e, c, a_f, a_t, std::max(config.decel, u_nom.norm()), box);
  const Vec2 u_box = c + std::clamp(e.dot(u_nom - c), -a_f, a_f) * e + std::clamp(e_perp.dot(u_nom - c), -a_t, a_t) * e_perp;
  const Vec2& h = robot.handle.p_WH;
  const Vec2& v = robot.handle.v_WH;
  const double a = config.decel, reach = p.radius + L, speed = v.norm();
  const Vec2 u_b = backupAcceleration(v, a, dt);
  const auto decel = [&](double w) { return w > 0.0 && speed > 0.0 ? a * (w / speed) : a; };
  const auto stop = [&](double w, double sp) { return w > 0.0 ? w * sp / (2.0 * a) : 0.0; };
  const auto line = [&](const Vec2& n, double gap, double w, double A) {
    return HalfPlane{n, std::min(brakingBound(gap, -w, A, dt), n.dot(u_b))};
  };
  std::vector<HalfPlane> lines;
  for (const Vec2& q : points) {
    const double d = (h - q).norm();
    if (!(d > 0.0)) continue;
    const Vec2 n = (h - q) / d;
    const double w = -n.dot(v), g = d - reach - config.margin;
    lines.push_back(line(n, g, w, decel(w)));
    if (w > 0.0) lines.push_back(stoppingPointBound(n, v, g - stop(w, speed), a, dt));
  }
  if (config.horizon && speed > 0.0) lines.push_back(line(-v / speed, safetyHorizonGap(config, p, robot.sensor_range), speed, a));
  const std::size_t world_lines = lines.size();
  for (const SafetyNeighbor& j : neighbors) {
    const double d = (h - j.p_WH).norm();
    if (!(d > 0.0)) continue;
    const Vec2 n = (h - j.p_WH) / d;
    const double w = -n.dot(v), w_j = n.dot(j.v_WH), g = d - reach - j.reach - config.margin;
    const double s_i = stop(w, speed), s_j = stop(w_j, j.v_WH.norm());
    lines.push_back(line(n, 0.5 * (g + s_i - s_j), w, decel(w)));
    if (w > 0.0) lines.push_back(stoppingPointBound(n, v, 0.5 * (g - s_i - s_j), a, dt));
  }
  SafetyResult r;
  r.u = u_nom;
  Vec2 u = u_box;
  bool all = true;
  for (const HalfPlane& l : lines) all = all && l.n.dot(u_box) >= l.b - 1e-12 * (1.0 + std::abs(l.b));
  if (!all) {
    Qp2dResult qp = projectLeastViolating(u_nom, box, lines, 1e-12);
    if (!qp.feasible && world_lines < lines.size()) {
      const std::span<const HalfPlane> every(lines);
      const Qp2dResult world = projectLeastViolating(u_nom, box, every.first(world_lines), 1e-12);
      std::vector<HalfPlane> hard(box, box + 4);
      for (std::size_t k = 0; k < world_lines; ++k)
        hard.push_back({lines[k].n, lines[k].b - world.violation - 1e-12 * (1.0 + std::abs(lines[k].b))});
      qp = projectLeastViolating(u_nom, hard, every.subspan(world_lines), 1e-12);
      qp.violation = std::max(world.violation, qp.violation);
      qp.feasible = false;
    }
    u = qp.u;
    r.active = true;
    r.infeasible = !qp.feasible;
    r.violation = qp.violation;
  }
  bool u_b_inside = true;
  for (const HalfPlane& l : box) u_b_inside = u_b_inside && l.n.dot(u_b) >= l.b - 1e-12 * (1.0 + std::abs(l.b));
  const double keep = reach + config.margin;
  if (!points.empty() && u_b_inside && !keepsBackupClear(h, v, u, a, dt, points, keep, 1e300, 1e-9)) {
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 20; ++k) {
      const double mid = 0.5 * (lo + hi);
      (keepsBackupClear(h, v, u_b + mid * (u - u_b), a, dt, points, keep, 1e300, 1e-9) ? lo : hi) = mid;
    }
    u = u_b + lo * (u - u_b);
    r.active = true;
    r.guarded = true;
  }
  if (r.active) r.u = u;
  return r;
}

TEST(SafetyIdle, LeavingOutIdleLinesChangesNoBit) {
  Rng rng(24);
  std::vector<HalfPlane> scratch;
  int active = 0, infeasible = 0;
  const int trials = 20000;
  for (int trial = 0; trial < trials; ++trial) {
    SafetyConfig config;
    config.enabled = true;
    config.decel = rng.uniform(0.3, 2.0);
    config.horizon = rng.uniform(0.0, 1.0) < 0.8;
    SafetyRobot robot;
    robot.params = RobotParams{1.0, 0.08, rng.uniform(0.1, 0.3), 0.4};
    robot.max_force = rng.uniform(1.0, 30.0);
    robot.max_torque = rng.uniform(0.2, 6.0);
    robot.state.p_WA = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
    robot.state.theta = rng.uniform(-M_PI, M_PI);
    robot.state.v = rng.uniform(-0.5, 2.0);
    robot.state.omega = rng.uniform(-3.0, 3.0);
    robot.handle = handleState(robot.state, robot.params.handle_length);
    const Vec2& h = robot.handle.p_WH;
    // A crowd at every distance up to the range, some of it inside the protective disks.
    std::vector<Vec2> points;
    const int np = static_cast<int>(rng.uniform(0.0, 6.0));
    for (int k = 0; k < np; ++k) points.push_back(h + Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3)));
    std::vector<SafetyNeighbor> others;
    const int nr = static_cast<int>(rng.uniform(0.0, 10.0));
    for (int k = 0; k < nr; ++k)
      others.push_back({h + Vec2(rng.uniform(-4, 4), rng.uniform(-4, 4)),
                        Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)), 0.5});
    const Vec2 u_nom(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const double dt = rng.uniform(0.005, 0.2);
    const SafetyResult got = filterHandleAcceleration(config, robot, u_nom, points, others, dt, scratch);
    const SafetyResult want = filterWithEveryLine(config, robot, u_nom, points, others, dt);
    // Bit for bit, except in the infeasible fallback: its second stage holds the world's lines
    // as hard lines, idle ones among them in the reference, and Seidel's 1-D steps then round
    // differently (measured: 1e-11 m/s² in 1 of 20,000 crowds).
    if (want.infeasible)
      ASSERT_LE((got.u - want.u).norm(), 1e-9 * (1.0 + want.u.norm())) << "trial " << trial;
    else
      ASSERT_EQ(got.u, want.u) << "trial " << trial;
    ASSERT_EQ(got.active, want.active) << "trial " << trial;
    ASSERT_EQ(got.infeasible, want.infeasible) << "trial " << trial;
    ASSERT_NEAR(got.violation, want.violation, want.infeasible ? 1e-9 : 0.0) << "trial " << trial;
    ASSERT_EQ(got.guarded, want.guarded) << "trial " << trial;
    active += want.active;
    infeasible += want.infeasible;
  }
  // The sample exercises the QP, feasible and not.
  EXPECT_GT(active, trials / 10);
  EXPECT_GT(infeasible, 10);
}

}  // namespace
}  // namespace formsim
