// Neighbourhood queries used by the runner (dynamic neighbourhood, metrics): exact distance
// thresholds on top of broadphase queries.

#include <gtest/gtest.h>

#include "physics_test_util.hpp"

namespace formsim {
namespace {

TEST(Proximity, RobotsNearUsesAxleDistance) {
  // Robots on the x axis at 0, 1, 2.5, 4 and one at (0, 3).
  std::vector<RobotBodyDef> robots = {test::diskRobot(Vec2(0, 0)), test::diskRobot(Vec2(1, 0)),
                                      test::diskRobot(Vec2(2.5, 0)), test::diskRobot(Vec2(4, 0)),
                                      test::diskRobot(Vec2(0, 3))};
  PhysicsWorld world({}, {}, robots);
  std::vector<int> ids = {99};
  world.robotsNear(Vec2(0, 0), 2.6, ids);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2}));
  world.robotsNear(Vec2(0, 0), 2.4, ids);  // robot 2 at 2.5 just outside, though its disk reaches 2.2
  EXPECT_EQ(ids, (std::vector<int>{0, 1}));
  world.robotsNear(Vec2(0, 1.5), 1.6, ids);  // (0,0) at 1.5, (0,3) at 1.5, (1,0) at 1.80
  EXPECT_EQ(ids, (std::vector<int>{0, 4}));
  world.robotsNear(Vec2(10, 10), 1.0, ids);
  EXPECT_TRUE(ids.empty());
}

TEST(Proximity, ObstaclesNearUsesExactDistance) {
  const std::vector<Obstacle> obstacles = {
      test::box(Vec2(3.0, 0.0), Vec2(2.0, 2.0)),                    // distance 2 from the origin
      test::circle(Vec2(0.0, -4.0), 1.0),                          // 3
      test::wall({Vec2(-5.0, -5.0), Vec2(-5.0, 5.0), Vec2(5.0, 5.0)}),  // 5 (two segments)
      test::box(Vec2(2.8, 2.8), Vec2(1.0, 1.0)),                   // nearest corner (2.3, 2.3): 3.25
  };
  PhysicsWorld world({}, obstacles, {test::diskRobot(Vec2(20, 20))});
  std::vector<int> ids;
  world.obstaclesNear(Vec2::Zero(), 3.1, ids);
  EXPECT_EQ(ids, (std::vector<int>{0, 1}));  // obstacle 3's box reaches the query square, not the disc
  world.obstaclesNear(Vec2::Zero(), 3.3, ids);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 3}));
  world.obstaclesNear(Vec2::Zero(), 5.01, ids);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3}));  // the wall once
  world.obstaclesNear(Vec2(3.0, 0.0), 0.0, ids);   // inside the first box
  EXPECT_EQ(ids, (std::vector<int>{0}));
}

}  // namespace
}  // namespace formsim
