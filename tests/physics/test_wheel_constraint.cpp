// The nonholonomic wheel constraint (docs/model.md §1: no sideways slip), implemented as a
// bounded lateral impulse per step (physics_world.hpp, step order).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics_test_util.hpp"

namespace formsim {
namespace {

constexpr double kDt = 0.01;

// A large sideways force every step (50 N on 1 kg: 5 g), wheels strong enough: the robot
// keeps rolling straight along its heading at its speed, with no sideways speed and no
// sideways drift.
TEST(WheelConstraint, HoldsAgainstLargeSidewaysForce) {
  const double theta = std::numbers::pi / 6.0, v = 0.5;
  const Vec2 p0(1.0, 2.0);
  PhysicsWorld world({}, {}, {test::diskRobot(p0, theta, v)});
  const Vec2 left(-std::sin(theta), std::cos(theta));
  for (int n = 1; n <= 300; ++n) {
    world.applyExternalForce(0, 50.0 * left);
    world.step(kDt);
    ASSERT_LT(world.lastMaxLateralSpeed(), 1e-3) << "step " << n;
    const UnicycleState s = world.robotState(0);
    const Vec2 expected = p0 + v * n * kDt * Vec2(std::cos(theta), std::sin(theta));
    ASSERT_LT((s.p_WA - expected).norm(), 1e-4) << "step " << n;
    ASSERT_NEAR(s.v, v, 1e-5);
    ASSERT_NEAR(s.theta, theta, 1e-6);
  }
  EXPECT_LT(world.maxLateralSpeed(), 1e-3);
}

// The same with a force not perpendicular to the heading: its forward part accelerates the
// robot (v̇ = F_fwd / m), the sideways part is held.
TEST(WheelConstraint, ForwardPartOfExternalForceStillActs) {
  const double theta = 0.0;
  PhysicsWorld world({}, {}, {test::diskRobot(Vec2::Zero(), theta, 0.0, 2.0)});
  for (int n = 0; n < 100; ++n) {
    world.applyExternalForce(0, Vec2(1.0, -30.0));  // 1 N forward, 30 N to the right
    world.step(kDt);
  }
  const UnicycleState s = world.robotState(0);
  EXPECT_NEAR(s.v, 1.0 / 2.0 * 1.0, 1e-5);  // a = 0.5 m/s² for 1 s
  EXPECT_NEAR(s.p_WA.y(), 0.0, 1e-6);
  EXPECT_LT(world.maxLateralSpeed(), 1e-3);
}

// Wheels weaker than the push: the per-step budget max_lateral_impulse is spent and the rest
// of the push accelerates the robot sideways. With push impulse f·dt = 0.2 N·s and budget
// 0.1 N·s per step, the net sideways acceleration is (f − J/dt)/m = 10 m/s²; semi-implicit
// Euler gives v_lat(n) = n·a·dt and a sideways displacement a·dt²·n(n+1)/2.
TEST(WheelConstraint, SlipsWhenPushExceedsLateralImpulseBound) {
  RobotBodyDef r = test::diskRobot(Vec2::Zero(), std::numbers::pi / 2.0);  // heading +y, left = −x
  r.max_lateral_impulse = 0.1;
  PhysicsWorld world({}, {}, {r});
  const double a = (20.0 - 0.1 / kDt) / 1.0;
  for (int n = 1; n <= 50; ++n) {
    world.applyExternalForce(0, Vec2(-20.0, 0.0));
    world.step(kDt);
    ASSERT_NEAR(world.lastMaxLateralSpeed(), n * a * kDt, 1e-4 * n) << "step " << n;
    ASSERT_NEAR(world.robotState(0).p_WA.x(), -a * kDt * kDt * n * (n + 1) / 2.0, 1e-4) << "step " << n;
  }
  EXPECT_NEAR(world.maxLateralSpeed(), 50 * a * kDt, 1e-2);
}

// A hard contact shoves a robot sideways only when its wheels are weak. Robot 1 stands still
// heading +y; robot 0 rams it from the side at 3 m/s.
double sideImpactLateralSpeed(double max_lateral_impulse) {
  RobotBodyDef rammer = test::diskRobot(Vec2(-1.5, 0.0), 0.0, 3.0);
  RobotBodyDef target = test::diskRobot(Vec2(0.0, 0.0), std::numbers::pi / 2.0);
  target.max_lateral_impulse = max_lateral_impulse;
  PhysicsWorld world({}, {}, {rammer, target});
  for (int n = 0; n < 100; ++n) world.step(kDt);
  return world.maxLateralSpeed();
}

TEST(WheelConstraint, HardContactShovesOnlyWeakWheels) {
  EXPECT_LT(sideImpactLateralSpeed(1e9), 1e-3);   // strong wheels: every slip cancelled
  EXPECT_GT(sideImpactLateralSpeed(1e-3), 0.5);   // weak wheels: the target is knocked sideways
}

}  // namespace
}  // namespace formsim
