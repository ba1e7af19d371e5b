// The Box2D robot against the ideal models of core: the RK4 unicycle (rk4Step) and, through
// feedback linearization (eq. 2.5), the handle point's double integrator ḧ = u.
//
// Why the errors are not zero: Box2D integrates with semi-implicit Euler (first order in dt),
// and the wheel constraint is a velocity projection after each step: during a step the body
// moves along its heading at the start of the step, and the projection onto the new heading
// removes v·(1 − cos ω dt) of speed. Both are O(dt) over a fixed time span, so halving dt
// halves the error (checked below); floats add about 1e-6 m.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/robot_model.hpp"
#include "core/unicycle_integrator.hpp"
#include "physics_test_util.hpp"

namespace formsim {
namespace {

struct Errors {
  double position = 0.0;  // max over time of |p_box2d − p_ref| [m]
  double theta = 0.0;     // [rad]
  double v = 0.0;         // [m/s]
  double omega = 0.0;     // [rad/s]
};

// Constant F, sinusoidal T: the robot speeds up from 0.2 to about 2.2 m/s while turning at up
// to 0.74 rad/s, for 6 s (about 7 m of curved path).
WheelInput referenceInput(double t) { return WheelInput{0.4, 0.03 * std::sin(1.5 * t)}; }

Errors compareWithRk4(double dt, double duration) {
  PhysicsWorld world({}, {}, {test::diskRobot(Vec2(1.0, -2.0), 0.3, 0.2, 1.2, 0.3)});
  const RobotParams eff = world.effectiveParams(0);
  UnicycleState ref = world.robotState(0);  // same (float-rounded) start
  Errors e;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int n = 0; n < steps; ++n) {
    const WheelInput in = referenceInput(n * dt);  // zero-order hold over the step, for both
    world.applyInputs(std::span(&in, 1));
    world.step(dt);
    ref = rk4Step(ref, eff, in, dt);
    const UnicycleState s = world.robotState(0);
    e.position = std::max(e.position, (s.p_WA - ref.p_WA).norm());
    e.theta = std::max(e.theta, std::abs(s.theta - ref.theta));
    e.v = std::max(e.v, std::abs(s.v - ref.v));
    e.omega = std::max(e.omega, std::abs(s.omega - ref.omega));
  }
  return e;
}

// Measured at dt = 0.01 s: position 8.4e-3 m, θ 3.7e-3 rad, v 6.8e-3 m/s, ω 3e-7 rad/s (ω is
// integrated exactly by both: T is constant over a step). Bounds about 20 % above.
TEST(ReferenceDynamics, FollowsRk4UnicycleWithinFirstOrderBound) {
  const Errors e = compareWithRk4(0.01, 6.0);
  EXPECT_LT(e.position, 0.010);
  EXPECT_LT(e.theta, 0.0045);
  EXPECT_LT(e.v, 0.008);
  EXPECT_LT(e.omega, 1e-5);
  // Not a lucky cancellation: a real, non-zero first-order error.
  EXPECT_GT(e.position, 1e-3);
}

// The error is first order in dt: halving dt halves it (ratio 2 ± 15 %).
TEST(ReferenceDynamics, Rk4ErrorIsFirstOrderInDt) {
  const Errors e = compareWithRk4(0.01, 6.0);
  const Errors h = compareWithRk4(0.005, 6.0);
  EXPECT_NEAR(e.position / h.position, 2.0, 0.3);
  EXPECT_NEAR(e.theta / h.theta, 2.0, 0.3);
  EXPECT_NEAR(e.v / h.v, 2.0, 0.3);
}

// Handle point under feedback linearization with a known acceleration
// u(t) = (A cos ωt, B sin ωt): the ideal handle is h(t) = h0 + p0 t
// + (A/ω² (1 − cos ωt), B/ω (t − sin(ωt)/ω)).
struct HandleErrors {
  double position = 0.0;
  double velocity = 0.0;
};

HandleErrors trackDoubleIntegrator(double dt, double duration) {
  PhysicsWorld world({}, {}, {test::diskRobot(Vec2(0.0, 0.0), 0.0, 0.5, 1.0, 0.3)});
  const RobotParams eff = world.effectiveParams(0);
  const double L = eff.handle_length;
  const HandleState h0 = handleState(world.robotState(0), L);
  const double A = 0.3, B = 0.2, w = 1.2;
  HandleErrors e;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    const Vec2 u(A * std::cos(w * t), B * std::sin(w * t));
    const WheelInput in = feedbackLinearize(world.robotState(0), eff, u);
    world.applyInputs(std::span(&in, 1));
    world.step(dt);
    const double t1 = (n + 1) * dt;
    const Vec2 h_ideal = h0.p_WH + h0.v_WH * t1 +
                         Vec2(A / (w * w) * (1.0 - std::cos(w * t1)), B / w * (t1 - std::sin(w * t1) / w));
    const Vec2 p_ideal = h0.v_WH + Vec2(A / w * std::sin(w * t1), B / w * (1.0 - std::cos(w * t1)));
    const HandleState h = handleState(world.robotState(0), L);
    e.position = std::max(e.position, (h.p_WH - h_ideal).norm());
    e.velocity = std::max(e.velocity, (h.v_WH - p_ideal).norm());
  }
  return e;
}

// Measured over 5 s (the handle travels about 3 m): dt = 0.01 s gives 7.2e-3 m and 2.5e-3 m/s,
// dt = 0.005 s half of that. Besides the Box2D errors above, u is held over each step while
// the ideal solution uses u(t) continuously, also O(dt). Bounds about 20 % above.
TEST(ReferenceDynamics, HandleTracksDoubleIntegrator) {
  const HandleErrors e = trackDoubleIntegrator(0.01, 5.0);
  EXPECT_LT(e.position, 0.009);
  EXPECT_LT(e.velocity, 0.003);
  const HandleErrors h = trackDoubleIntegrator(0.005, 5.0);
  EXPECT_NEAR(e.position / h.position, 2.0, 0.3);
  EXPECT_NEAR(e.velocity / h.velocity, 2.0, 0.3);
}

}  // namespace
}  // namespace formsim
