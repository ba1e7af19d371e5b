// Contact events: robot–robot and robot–obstacle contacts that began during a step, and walls
// that block from both sides.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics_test_util.hpp"

namespace formsim {
namespace {

using test::box;
using test::diskRobot;
using test::wall;

constexpr double kDt = 0.01;

struct Count {
  int robot_robot = 0;
  int robot_obstacle = 0;
  std::vector<ContactEvent> events;
};

// Drives every robot with a constant forward force for `seconds`, counting contact events.
Count driveAndCount(PhysicsWorld& world, double force, double seconds) {
  Count c;
  const std::vector<WheelInput> in(static_cast<std::size_t>(world.robotCount()), WheelInput{force, 0.0});
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int n = 0; n < steps; ++n) {
    world.applyInputs(in);
    world.step(kDt);
    for (const ContactEvent& e : world.newContacts()) {
      EXPECT_DOUBLE_EQ(e.time, world.time());
      (e.kind == ContactKind::RobotRobot ? c.robot_robot : c.robot_obstacle)++;
      c.events.push_back(e);
    }
  }
  return c;
}

// Two robots 2 m apart (gap 1.4 m between their 0.3 m disks) drive at each other with 1 N on
// 1 kg: they meet when each has covered 0.7 m, at t = √(2·0.7/1) = 1.183 s, then keep pushing
// (no restitution): exactly one robot–robot contact, (0, 1), at that time.
TEST(Contacts, HeadOnCollisionCountsOnce) {
  PhysicsWorld world({}, {}, {diskRobot(Vec2(1.0, 0.0), std::numbers::pi), diskRobot(Vec2(-1.0, 0.0), 0.0)});
  const Count c = driveAndCount(world, 1.0, 3.0);
  EXPECT_EQ(c.robot_robot, 1);
  EXPECT_EQ(c.robot_obstacle, 0);
  ASSERT_EQ(c.events.size(), 1u);
  EXPECT_EQ(c.events[0].a, 0);
  EXPECT_EQ(c.events[0].b, 1);
  EXPECT_NEAR(c.events[0].time, std::sqrt(1.4), 2.0 * kDt);
  // They stay pressed together, not interpenetrating by more than Box2D's slop.
  const double gap = (world.robotState(0).p_WA - world.robotState(1).p_WA).norm() - 0.6;
  EXPECT_NEAR(gap, 0.0, 0.01);
}

// A robot driven into a box wall: exactly one robot–obstacle contact, with the wall's index
// (obstacle 1; obstacle 0 is far away), at t = √(2·1.7/1) (face at x = 2, disk edge at 0.3).
TEST(Contacts, DrivenIntoWallCountsOnce) {
  const std::vector<Obstacle> obstacles = {box(Vec2(-20.0, 0.0), Vec2(1.0, 1.0)), box(Vec2(2.5, 0.0), Vec2(1.0, 6.0))};
  PhysicsWorld world({}, obstacles, {diskRobot(Vec2::Zero(), 0.0)});
  const Count c = driveAndCount(world, 1.0, 4.0);
  EXPECT_EQ(c.robot_robot, 0);
  ASSERT_EQ(c.robot_obstacle, 1);
  EXPECT_EQ(c.events[0].a, 0);
  EXPECT_EQ(c.events[0].b, 1);
  EXPECT_NEAR(c.events[0].time, std::sqrt(3.4), 2.0 * kDt);
  // Stopped at the face (Box2D polygons have a 1 cm skin).
  EXPECT_NEAR(world.robotState(0).p_WA.x(), 2.0 - 0.3, 0.015);
  EXPECT_NEAR(world.robotState(0).v, 0.0, 1e-3);
}

// A wall made of several segments, hit exactly at the joint of two of them: the robot touches
// both edge fixtures, which is still one contact with the wall.
TEST(Contacts, WallJointCountsOnce) {
  PhysicsWorld world({}, {wall({Vec2(2.0, -3.0), Vec2(2.0, 0.0), Vec2(2.0, 3.0)})}, {diskRobot(Vec2::Zero(), 0.0)});
  const Count c = driveAndCount(world, 1.0, 4.0);
  EXPECT_EQ(c.robot_obstacle, 1);
  EXPECT_NEAR(world.robotState(0).p_WA.x(), 2.0 - 0.3, 0.015);
}

// A wall blocks from both sides (Box2D chains would be one-sided), and a closed wall keeps a
// robot inside.
TEST(Contacts, WallsBlockFromBothSides) {
  const Obstacle w = wall({Vec2(0.0, -3.0), Vec2(0.0, 3.0)});
  PhysicsWorld world({}, {w}, {diskRobot(Vec2(-1.5, 0.0), 0.0), diskRobot(Vec2(1.5, 1.0), std::numbers::pi)});
  const Count c = driveAndCount(world, 1.0, 4.0);
  EXPECT_EQ(c.robot_obstacle, 2);
  EXPECT_NEAR(world.robotState(0).p_WA.x(), -0.3, 0.015);
  EXPECT_NEAR(world.robotState(1).p_WA.x(), 0.3, 0.015);

  const Obstacle arena = wall({Vec2(-2.0, -2.0), Vec2(2.0, -2.0), Vec2(2.0, 2.0), Vec2(-2.0, 2.0)}, true);
  PhysicsWorld inside({}, {arena}, {diskRobot(Vec2::Zero(), 0.3)});
  driveAndCount(inside, 2.0, 5.0);
  const Vec2 p = inside.robotState(0).p_WA;
  EXPECT_LT(p.cwiseAbs().maxCoeff(), 2.0 - 0.3 + 0.015);
}

// Contacts that persist are not reported again; a new contact after separating is.
TEST(Contacts, OnlyNewContactsAreReported) {
  PhysicsWorld world({}, {box(Vec2(2.5, 0.0), Vec2(1.0, 6.0))}, {diskRobot(Vec2::Zero(), 0.0)});
  int events = 0;
  const WheelInput forward{1.0, 0.0}, backward{-1.0, 0.0};
  for (int n = 0; n < 400; ++n) {  // into the wall and stay pressed
    world.applyInputs(std::span(&forward, 1));
    world.step(kDt);
    events += static_cast<int>(world.newContacts().size());
  }
  EXPECT_EQ(events, 1);
  for (int n = 0; n < 100; ++n) {  // back off
    world.applyInputs(std::span(&backward, 1));
    world.step(kDt);
    events += static_cast<int>(world.newContacts().size());
  }
  EXPECT_EQ(events, 1);
  EXPECT_LT(world.robotState(0).p_WA.x(), 1.5);
  for (int n = 0; n < 400; ++n) {  // and in again
    world.applyInputs(std::span(&forward, 1));
    world.step(kDt);
    events += static_cast<int>(world.newContacts().size());
  }
  EXPECT_EQ(events, 2);
}

}  // namespace
}  // namespace formsim
