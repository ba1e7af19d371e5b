#include "physics/detail/obstacle_bodies.hpp"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {
namespace {

[[noreturn]] void fail(int index, const Obstacle& o, const std::string& what) {
  std::ostringstream msg;
  msg << "PhysicsWorld: obstacle " << index;
  if (!o.name.empty()) msg << " ('" << o.name << "')";
  msg << ": " << what;
  throw std::invalid_argument(msg.str());
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// Box2D welds polygon vertices closer than 0.5 b2_linearSlop and asserts on chain/edge
// vertices closer than b2_linearSlop; we refuse anything under b2_linearSlop (5 mm), which is
// below any meaningful obstacle feature for robots of decimetre size.
constexpr double kMinSpacing = static_cast<double>(b2_linearSlop);

b2FixtureDef fixtureDef(const b2Shape& shape, int index, const FixtureMaterial& material) {
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = 0.0f;  // static: no mass
  fd.friction = material.friction;
  fd.restitution = material.restitution;
  fd.filter = obstacleFilter();
  fd.userData.pointer = encodeIndex(index);
  return fd;
}

}  // namespace

void validateObstacle(const Obstacle& obstacle, int index) {
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          if (!finite(s.center) || !std::isfinite(s.angle)) fail(index, obstacle, "box centre and angle must be finite");
          if (!(s.size.x() > 0.0) || !(s.size.y() > 0.0) || !finite(s.size))
            fail(index, obstacle, "box size must be > 0 and finite");
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          if (!finite(s.center)) fail(index, obstacle, "circle centre must be finite");
          if (!(s.radius > 0.0) || !std::isfinite(s.radius)) fail(index, obstacle, "circle radius must be > 0 and finite");
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          const std::size_t n = s.vertices.size();
          if (n < 3 || n > static_cast<std::size_t>(b2_maxPolygonVertices))
            fail(index, obstacle, "polygon needs 3 to 8 vertices (Box2D's b2_maxPolygonVertices), got " + std::to_string(n));
          for (const Vec2& v : s.vertices)
            if (!finite(v)) fail(index, obstacle, "polygon vertices must be finite");
          for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
              if ((s.vertices[i] - s.vertices[j]).norm() < kMinSpacing)
                fail(index, obstacle, "polygon vertices " + std::to_string(i) + " and " + std::to_string(j) + " are closer than 5 mm");
          if (!isConvex(s.vertices)) fail(index, obstacle, "polygon must be convex (split a concave one into convex parts)");
        } else {
          static_assert(std::is_same_v<T, WallObstacle>);
          const std::size_t n = s.points.size();
          if (n < 2 || (s.closed && n < 3))
            fail(index, obstacle, s.closed ? "closed wall needs >= 3 points" : "wall needs >= 2 points");
          for (const Vec2& p : s.points)
            if (!finite(p)) fail(index, obstacle, "wall points must be finite");
          const std::size_t segments = s.closed ? n : n - 1;
          for (std::size_t i = 0; i < segments; ++i)
            if ((s.points[(i + 1) % n] - s.points[i]).norm() < kMinSpacing)
              fail(index, obstacle, "wall points " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " are closer than 5 mm");
        }
      },
      obstacle.shape);
}

b2Body* createObstacleBody(b2World& world) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.position.SetZero();
  bd.angle = 0.0f;
  return world.CreateBody(&bd);
}

void addObstacleFixtures(b2Body& body_ref, const Obstacle& obstacle, int index, const FixtureMaterial& material) {
  b2Body* body = &body_ref;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          b2PolygonShape shape;
          shape.SetAsBox(static_cast<float>(0.5 * s.size.x()), static_cast<float>(0.5 * s.size.y()), toB2(s.center),
                         static_cast<float>(s.angle));
          const b2FixtureDef fd = fixtureDef(shape, index, material);
          body->CreateFixture(&fd);
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          b2CircleShape shape;
          shape.m_p = toB2(s.center);
          shape.m_radius = static_cast<float>(s.radius);
          const b2FixtureDef fd = fixtureDef(shape, index, material);
          body->CreateFixture(&fd);
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          b2Vec2 pts[b2_maxPolygonVertices];
          const int n = static_cast<int>(s.vertices.size());
          for (int i = 0; i < n; ++i) pts[i] = toB2(s.vertices[static_cast<std::size_t>(i)]);
          b2PolygonShape shape;
          shape.Set(pts, n);  // the hull of a convex polygon is the polygon itself, made CCW
          const b2FixtureDef fd = fixtureDef(shape, index, material);
          body->CreateFixture(&fd);
        } else {
          const std::size_t n = s.points.size();
          const std::size_t segments = s.closed ? n : n - 1;
          for (std::size_t i = 0; i < segments; ++i) {
            b2EdgeShape shape;
            shape.SetTwoSided(toB2(s.points[i]), toB2(s.points[(i + 1) % n]));
            const b2FixtureDef fd = fixtureDef(shape, index, material);
            body->CreateFixture(&fd);
          }
        }
      },
      obstacle.shape);
}

}  // namespace formsim::detail
