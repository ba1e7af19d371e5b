#pragma once
// Small builders shared by the physics tests.

#include <cmath>
#include <vector>

#include "physics/physics_world.hpp"

namespace formsim::test {

/// A disk robot at p heading theta, moving forward at v.
inline RobotBodyDef diskRobot(const Vec2& p, double theta = 0.0, double v = 0.0, double mass = 1.0,
                              double radius = 0.3) {
  RobotBodyDef r;
  r.params.mass = mass;
  r.params.radius = radius;
  r.params.handle_length = 0.2;
  r.initial.p_WA = p;
  r.initial.theta = theta;
  r.initial.v = v;
  return r;
}

inline Obstacle box(const Vec2& center, const Vec2& size, double angle = 0.0) {
  return Obstacle{"box", BoxObstacle{center, size, angle}};
}

inline Obstacle circle(const Vec2& center, double radius) { return Obstacle{"circle", CircleObstacle{center, radius}}; }

inline Obstacle wall(std::vector<Vec2> points, bool closed = false) {
  return Obstacle{"wall", WallObstacle{std::move(points), closed}};
}

/// Sideways (left-normal) component of a world vector for heading theta.
inline double lateral(const Vec2& v, double theta) { return -std::sin(theta) * v.x() + std::cos(theta) * v.y(); }

}  // namespace formsim::test
