#pragma once
// Private to physics/: static Box2D bodies for the obstacles of core/geometry.hpp. Not
// installed.

#include <box2d/box2d.h>

#include "core/geometry.hpp"

namespace formsim::detail {

/// Contact material of every fixture.
struct FixtureMaterial {
  float friction = 0.3f;     ///< [-], >= 0
  float restitution = 0.0f;  ///< [-], in [0, 1]
};

/// Throws std::invalid_argument (message naming obstacle `index`) if the obstacle cannot be
/// built faithfully in Box2D: box size <= 0, circle radius <= 0, polygon with fewer than 3 or
/// more than b2_maxPolygonVertices (8) vertices, non-convex, or with vertices closer than
/// b2_linearSlop (Box2D would weld them), wall with fewer than 2 points (3 when closed) or
/// consecutive points closer than b2_linearSlop, any non-finite coordinate.
void validateObstacle(const Obstacle& obstacle, int index);

/// Creates the one static body, at the world origin, that holds every obstacle's fixtures.
/// One body and not one per obstacle: Box2D 2.4 walks its whole body list several times a
/// step (island search, force clearing, continuous collision), so 10,000 static bodies cost
/// as much per step as the robots themselves (profile in docs/performance.md). A static
/// body's fixtures are never moved, and contacts name fixtures, so nothing else changes.
b2Body* createObstacleBody(b2World& world);

/// Adds the obstacle to `body` (from createObstacleBody) as fixtures in world coordinates,
/// tagged with `index` and the obstacle filter category:
///  - BoxObstacle: b2PolygonShape::SetAsBox(half size, centre, angle);
///  - CircleObstacle: b2CircleShape;
///  - PolygonObstacle: b2PolygonShape::Set (convex hull of the vertices = the polygon);
///  - WallObstacle: one two-sided b2EdgeShape per segment (and the closing segment when
///    closed). Not a b2ChainShape: Box2D 2.4 chains are one-sided (they collide with, and
///    are hit by rays from, the right-hand side of the point order only), while a wall of
///    formsim is a thin wall that blocks and is seen from both sides.
/// The obstacle must have passed validateObstacle.
void addObstacleFixtures(b2Body& body, const Obstacle& obstacle, int index, const FixtureMaterial& material);

}  // namespace formsim::detail
