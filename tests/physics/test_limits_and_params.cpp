// Motor limits, the effective parameters the controller must use, state round trip, and the
// constructor's refusal of bad values.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "physics_test_util.hpp"

namespace formsim {
namespace {

using test::diskRobot;

TEST(MotorLimits, ForceAndTorqueAreClamped) {
  RobotBodyDef r = diskRobot(Vec2::Zero(), 0.4, 0.0, 2.0, 0.3);
  r.max_force = 0.5;
  r.max_torque = 0.02;
  RobotBodyDef r1 = r;
  r1.initial.p_WA = Vec2(5.0, 0.0);
  PhysicsWorld world({}, {}, {r, r1});
  const RobotParams eff = world.effectiveParams(0);
  const std::vector<WheelInput> in = {{3.0, -1.0}, {-0.2, 0.01}};  // robot 1 within limits
  world.applyInputs(in);
  EXPECT_EQ(world.appliedInput(0).force, 0.5);
  EXPECT_EQ(world.appliedInput(0).torque, -0.02);
  EXPECT_EQ(world.appliedInput(1).force, -0.2);
  EXPECT_EQ(world.appliedInput(1).torque, 0.01);
  const double dt = 0.01;
  world.step(dt);
  // What was applied is what acts: v = F/m dt, ω = T/J dt after one step from rest.
  EXPECT_NEAR(world.robotState(0).v, 0.5 / eff.mass * dt, 1e-7);
  EXPECT_NEAR(world.robotState(0).omega, -0.02 / eff.inertia * dt, 1e-6);
  EXPECT_NEAR(world.robotState(1).v, -0.2 / eff.mass * dt, 1e-7);
  EXPECT_NEAR(world.robotState(1).omega, 0.01 / eff.inertia * dt, 1e-6);
}

TEST(MotorLimits, InputsActForOneStepOnly) {
  PhysicsWorld world({}, {}, {diskRobot(Vec2::Zero())});
  const WheelInput in{1.0, 0.1};
  world.applyInputs(std::span(&in, 1));
  world.step(0.01);
  const UnicycleState after_one = world.robotState(0);
  world.step(0.01);  // no input: coasts
  EXPECT_NEAR(world.robotState(0).v, after_one.v, 1e-7);
  EXPECT_NEAR(world.robotState(0).omega, after_one.omega, 1e-7);
}

// Mass from Box2D equals params.mass; the inertia is the chassis' own about the axle (the
// input value is ignored): ½ m r² for a disk, m (l² + w²) / 12 for a box.
TEST(EffectiveParams, MatchBox2dBodyAndChassis) {
  RobotBodyDef disk = diskRobot(Vec2(1.0, 1.0), 0.0, 0.0, 1.7, 0.35);
  disk.params.inertia = 123.0;
  disk.params.handle_length = 0.25;
  RobotBodyDef boxy = diskRobot(Vec2(-1.0, -1.0), 1.0, 0.0, 2.5, 0.4);
  boxy.chassis = ChassisShape::Box;
  boxy.box_size = Vec2(0.8, 0.5);
  PhysicsWorld world({}, {}, {disk, boxy});

  const RobotParams d = world.effectiveParams(0);
  EXPECT_NEAR(d.mass, 1.7, 1.7 * 1e-6);
  EXPECT_NEAR(d.inertia, 0.5 * 1.7 * 0.35 * 0.35, 1e-6);
  EXPECT_EQ(d.radius, 0.35);
  EXPECT_EQ(d.handle_length, 0.25);

  const RobotParams b = world.effectiveParams(1);
  EXPECT_NEAR(b.mass, 2.5, 2.5 * 1e-6);
  EXPECT_NEAR(b.inertia, 2.5 * (0.8 * 0.8 + 0.5 * 0.5) / 12.0, 1e-6);
  EXPECT_EQ(b.radius, 0.4);
}

// The centre of mass is at the axle: a pure torque spins the robot in place.
TEST(EffectiveParams, CentreOfMassAtAxle) {
  RobotBodyDef r = diskRobot(Vec2(2.0, -1.0));
  r.chassis = ChassisShape::Box;
  PhysicsWorld world({}, {}, {r});
  const WheelInput spin{0.0, 0.5};
  for (int n = 0; n < 200; ++n) {
    world.applyInputs(std::span(&spin, 1));
    world.step(0.01);
  }
  EXPECT_GT(world.robotState(0).omega, 1.0);
  EXPECT_LT((world.robotState(0).p_WA - Vec2(2.0, -1.0)).norm(), 1e-5);
}

TEST(RobotState, InitialStateRoundTrips) {
  RobotBodyDef r = diskRobot(Vec2(3.25, -7.5), 2.0, 0.7);
  r.initial.omega = -0.3;
  PhysicsWorld world({}, {}, {r});
  EXPECT_EQ(world.robotCount(), 1);
  const UnicycleState s = world.robotState(0);
  EXPECT_NEAR(s.p_WA.x(), 3.25, 1e-6);
  EXPECT_NEAR(s.p_WA.y(), -7.5, 1e-6);
  EXPECT_NEAR(s.theta, 2.0, 1e-6);
  EXPECT_NEAR(s.v, 0.7, 1e-6);
  EXPECT_NEAR(s.omega, -0.3, 1e-6);
  EXPECT_EQ(world.time(), 0.0);
  world.step(0.01);
  world.step(0.02);
  EXPECT_DOUBLE_EQ(world.time(), 0.03);
}

TEST(Validation, BadValuesThrow) {
  auto build = [](std::vector<Obstacle> obstacles, RobotBodyDef r, PhysicsConfig c = {}) {
    PhysicsWorld w(c, obstacles, {r});
  };
  const RobotBodyDef ok = diskRobot(Vec2::Zero());
  EXPECT_NO_THROW(build({}, ok));

  RobotBodyDef r = ok;
  r.params.mass = 0.0;
  EXPECT_THROW(build({}, r), std::invalid_argument);
  r = ok;
  r.sensor.rays = 0;
  EXPECT_THROW(build({}, r), std::invalid_argument);
  r = ok;
  r.sensor.noise_stddev = -0.1;
  EXPECT_THROW(build({}, r), std::invalid_argument);
  r = ok;
  r.max_lateral_impulse = 0.0;
  EXPECT_THROW(build({}, r), std::invalid_argument);
  r = ok;
  r.chassis = ChassisShape::Box;
  r.box_size = Vec2(0.5, 0.0);
  EXPECT_THROW(build({}, r), std::invalid_argument);

  PhysicsConfig c;
  c.velocity_iterations = 0;
  EXPECT_THROW(build({}, ok, c), std::invalid_argument);

  const Obstacle concave{"L", PolygonObstacle{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 0.5), Vec2(0, 2)}}};
  EXPECT_THROW(build({concave}, ok), std::invalid_argument);
  PolygonObstacle nine;
  for (int k = 0; k < 9; ++k) nine.vertices.emplace_back(5 + std::cos(2 * std::numbers::pi * k / 9), std::sin(2 * std::numbers::pi * k / 9));
  EXPECT_THROW(build({Obstacle{"nine", nine}}, ok), std::invalid_argument);
  nine.vertices.pop_back();  // eight is Box2D's limit, accepted
  EXPECT_NO_THROW(build({Obstacle{"eight", nine}}, ok));
  EXPECT_THROW(build({test::wall({Vec2(1, 1)})}, ok), std::invalid_argument);
  EXPECT_THROW(build({test::wall({Vec2(1, 1), Vec2(1, 1.001)})}, ok), std::invalid_argument);
  EXPECT_THROW(build({test::circle(Vec2(3, 3), 0.0)}, ok), std::invalid_argument);

  PhysicsWorld w({}, {}, {ok, ok});
  EXPECT_THROW(w.step(0.0), std::invalid_argument);
  const WheelInput one{};
  EXPECT_THROW(w.applyInputs(std::span(&one, 1)), std::invalid_argument);
  EXPECT_THROW(w.robotState(2), std::out_of_range);
}

}  // namespace
}  // namespace formsim
