// Feedback linearization (eq. 2.5) on the ideal unicycle, and the handle-point maps (2.1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/unicycle_integrator.hpp"

namespace formsim {
namespace {

UnicycleState randomState(Rng& rng) {
  UnicycleState s;
  s.p_WA = Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10));
  s.theta = rng.uniform(-4, 4);
  s.v = rng.uniform(-2, 2);
  s.omega = rng.uniform(-3, 3);
  return s;
}

// Handle acceleration from one RK4 step of length dt with the input held:
// h(dt) = h + ḣ dt + ½ ḧ dt² + O(dt³), so 2(h(dt) − h − ḣ dt)/dt² = ḧ(0) + O(dt).
Vec2 fdAcceleration(const UnicycleState& s, const RobotParams& p, const WheelInput& in, double dt) {
  const HandleState h0 = handleState(s, p.handle_length);
  const Vec2 h1 = handlePosition(rk4Step(s, p, in, dt), p.handle_length);
  return 2.0 * (h1 - h0.p_WH - h0.v_WH * dt) / (dt * dt);
}

// Richardson extrapolation of fdAcceleration: O(dt²).
Vec2 fdAccelerationRichardson(const UnicycleState& s, const RobotParams& p, const WheelInput& in, double dt) {
  return 2.0 * fdAcceleration(s, p, in, 0.5 * dt) - fdAcceleration(s, p, in, dt);
}

TEST(RobotModel, DecouplingMatrixHasDeterminantL) {
  for (double th : {-2.0, 0.0, 0.3, 1.7}) {
    EXPECT_NEAR(decouplingMatrix(th, 0.35).determinant(), 0.35, 1e-14);
  }
}

TEST(RobotModel, HandleVelocityIsDerivativeOfHandlePosition) {
  Rng rng(7);
  RobotParams p;
  for (int k = 0; k < 50; ++k) {
    const UnicycleState s = randomState(rng);
    const double dt = 1e-5;
    // Zero input: the state moves kinematically; central difference over ±dt/2 would need
    // a backward step, so use a forward step and its O(dt) error bound.
    const Vec2 h0 = handlePosition(s, p.handle_length);
    const Vec2 h1 = handlePosition(rk4Step(s, p, WheelInput{}, dt), p.handle_length);
    const Vec2 fd = (h1 - h0) / dt;
    EXPECT_LT((fd - handleVelocity(s, p.handle_length)).norm(), 1e-3) << k;
  }
}

TEST(RobotModel, DriftIsHandleAccelerationWithZeroInput) {
  Rng rng(11);
  RobotParams p;
  p.handle_length = 0.3;
  for (int k = 0; k < 50; ++k) {
    const UnicycleState s = randomState(rng);
    const Vec2 acc = fdAccelerationRichardson(s, p, WheelInput{}, 1e-3);
    EXPECT_LT((acc - handleDrift(s, p.handle_length)).norm(), 1e-4) << k;
  }
}

TEST(RobotModel, FeedbackLinearizationMakesHandleAccelerationEqualU) {
  Rng rng(2024);
  RobotParams p;
  p.mass = 3.5;
  p.inertia = 0.21;
  p.handle_length = 0.25;
  for (int k = 0; k < 100; ++k) {
    const UnicycleState s = randomState(rng);
    const Vec2 u(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const WheelInput in = feedbackLinearize(s, p, u);
    const Vec2 acc = fdAccelerationRichardson(s, p, in, 1e-3);
    EXPECT_LT((acc - u).norm(), 1e-4 * (1.0 + u.norm())) << "sample " << k;
    // Without the drift compensation the error would be ‖c‖, far above the tolerance for
    // most samples: make sure the test can fail.
    if (handleDrift(s, p.handle_length).norm() > 0.1) {
      const WheelInput naive{p.mass * (decouplingMatrix(s.theta, p.handle_length).inverse() * u).x(),
                             p.inertia * (decouplingMatrix(s.theta, p.handle_length).inverse() * u).y()};
      EXPECT_GT((fdAccelerationRichardson(s, p, naive, 1e-3) - u).norm(), 1e-2);
    }
  }
}

TEST(RobotModel, InverseMapRoundTrips) {
  Rng rng(5);
  const double L = 0.2;
  for (int k = 0; k < 100; ++k) {
    const UnicycleState s = randomState(rng);
    const HandleState h = handleState(s, L);
    const UnicycleState back = unicycleFromHandle(h.p_WH, h.v_WH, s.theta, L);
    EXPECT_LT((back.p_WA - s.p_WA).norm(), 1e-12);
    EXPECT_NEAR(back.v, s.v, 1e-12);
    EXPECT_NEAR(back.omega, s.omega, 1e-12);
    EXPECT_EQ(back.theta, s.theta);

    const Vec2 ph(rng.uniform(-5, 5), rng.uniform(-5, 5)), vh(rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double th = rng.uniform(-3, 3);
    const HandleState again = handleState(unicycleFromHandle(ph, vh, th, L), L);
    EXPECT_LT((again.p_WH - ph).norm(), 1e-12);
    EXPECT_LT((again.v_WH - vh).norm(), 1e-12);
  }
}

TEST(UnicycleIntegrator, DerivativeMatchesModel) {
  RobotParams p;
  p.mass = 2.0;
  p.inertia = 0.5;
  UnicycleState s;
  s.theta = 0.5;
  s.v = 2.0;
  s.omega = -1.0;
  const UnicycleDerivative d = unicycleDerivative(s, p, WheelInput{3.0, 1.0});
  EXPECT_NEAR(d.p_dot.x(), 2.0 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(d.p_dot.y(), 2.0 * std::sin(0.5), 1e-15);
  EXPECT_EQ(d.theta_dot, -1.0);
  EXPECT_EQ(d.v_dot, 1.5);
  EXPECT_EQ(d.omega_dot, 2.0);
}

TEST(UnicycleIntegrator, ConstantTurnIsACircleToRk4Accuracy) {
  // Zero input, v and ω constant: the axle runs on a circle of radius v/ω.
  RobotParams p;
  UnicycleState s;
  s.v = 1.0;
  s.omega = 0.5;
  const double T = 2.0 * std::numbers::pi / s.omega;  // one full turn
  const int steps = 400;
  UnicycleState x = s;
  for (int k = 0; k < steps; ++k) x = rk4Step(x, p, WheelInput{}, T / steps);
  EXPECT_LT((x.p_WA - s.p_WA).norm(), 1e-6);   // back at the start
  EXPECT_NEAR(x.theta, s.theta + 2.0 * std::numbers::pi, 1e-12);
  // Halfway: diametrically opposite, 2 v/ω above the start.
  UnicycleState y = s;
  for (int k = 0; k < steps / 2; ++k) y = rk4Step(y, p, WheelInput{}, T / steps);
  EXPECT_LT((y.p_WA - Vec2(0.0, 2.0 * s.v / s.omega)).norm(), 1e-6);
}

TEST(UnicycleIntegrator, ConstantForceIsUniformAcceleration) {
  RobotParams p;
  p.mass = 2.0;
  UnicycleState s;
  s.theta = 0.0;
  const UnicycleState x = rk4Step(s, p, WheelInput{4.0, 0.0}, 1.5);
  EXPECT_NEAR(x.v, 3.0, 1e-12);                  // v = F/m t
  EXPECT_NEAR(x.p_WA.x(), 0.5 * 2.0 * 2.25, 1e-12);  // ½ a t², exact for RK4 on a quadratic
  EXPECT_NEAR(x.p_WA.y(), 0.0, 1e-15);
}

}  // namespace
}  // namespace formsim
