// Determinism: two identical worlds stepped identically give identical states, bit for bit,
// through collisions, obstacle contacts and noisy sensing.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/robot_model.hpp"
#include "physics_test_util.hpp"

namespace formsim {
namespace {

struct Trace {
  std::vector<double> values;  // every state, sensed distance and contact of the run
};

Trace run() {
  std::vector<RobotBodyDef> robots;
  for (int i = 0; i < 6; ++i) {
    RobotBodyDef r = test::diskRobot(Vec2(3.0 * std::cos(1.05 * i), 3.0 * std::sin(1.05 * i)), 0.5 * i, 0.1 * i);
    r.sensor.noise_stddev = 0.03;
    if (i % 2 == 1) r.chassis = ChassisShape::Box;
    r.max_lateral_impulse = 0.05;  // let contacts shove them: exercises the clamped path
    robots.push_back(r);
  }
  const std::vector<Obstacle> obstacles = {test::circle(Vec2(0.0, 0.0), 0.5),
                                           test::wall({Vec2(-5, -5), Vec2(5, -5), Vec2(5, 5), Vec2(-5, 5)}, true)};
  PhysicsConfig config;
  config.seed = 42;
  PhysicsWorld world(config, obstacles, robots);
  Trace t;
  std::vector<WheelInput> in(robots.size());
  std::vector<SensedObstacle> sensed;
  for (std::uint64_t step = 0; step < 600; ++step) {
    for (int i = 0; i < world.robotCount(); ++i) {
      world.sense(i, step, sensed);
      for (const SensedObstacle& s : sensed) t.values.insert(t.values.end(), {double(s.obstacle), s.p_W.x(), s.p_W.y()});
      // Everyone heads for the centre: they collide with each other and the circle.
      const HandleState h = handleState(world.robotState(i), world.effectiveParams(i).handle_length);
      const Vec2 u = -0.5 * h.p_WH - 0.8 * h.v_WH;
      in[static_cast<std::size_t>(i)] = feedbackLinearize(world.robotState(i), world.effectiveParams(i), u);
    }
    world.applyInputs(in);
    world.step(0.01);
    for (int i = 0; i < world.robotCount(); ++i) {
      const UnicycleState s = world.robotState(i);
      t.values.insert(t.values.end(), {s.p_WA.x(), s.p_WA.y(), s.theta, s.v, s.omega});
    }
    for (const ContactEvent& e : world.newContacts())
      t.values.insert(t.values.end(), {e.time, double(e.kind == ContactKind::RobotRobot), double(e.a), double(e.b)});
  }
  t.values.push_back(world.maxLateralSpeed());
  return t;
}

TEST(Determinism, IdenticalWorldsGiveIdenticalBits) {
  const Trace a = run();
  const Trace b = run();
  ASSERT_EQ(a.values.size(), b.values.size());
  EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)), 0);
  // The run really exercised contacts, slip and sensing (else the comparison proves little).
  EXPECT_GT(a.values.back(), 1e-3);
  EXPECT_GT(a.values.size(), 600u * 6u * 5u + 100u);
}

}  // namespace
}  // namespace formsim
