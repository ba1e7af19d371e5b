#include "physics/detail/ray_fan.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {

std::vector<Vec2> evenRayDirections(int rays) {
  assert(rays >= 1);
  std::vector<Vec2> dirs;
  dirs.reserve(static_cast<std::size_t>(rays));
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * std::numbers::pi * k / rays;
    dirs.emplace_back(std::cos(a), std::sin(a));
  }
  return dirs;
}

Vec2 worldDirection(const RayFan& fan, int k) {
  const Vec2& u = fan.local_dirs[static_cast<std::size_t>(k)];
  const double c = fan.rotation.c, s = fan.rotation.s;
  return Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
}

bool castRayFan(const ObstacleIndex& obstacles, const RayFan& fan, std::vector<const ObstacleChild*>& candidates,
                std::span<RayHit> hits) {
  assert(hits.size() == fan.local_dirs.size());
  for (RayHit& h : hits) h = RayHit{};

  // Every ray lies in the square origin ± range, so it bounds the broadphase query exactly.
  b2AABB box;
  box.lowerBound = fan.origin - b2Vec2(fan.range, fan.range);
  box.upperBound = fan.origin + b2Vec2(fan.range, fan.range);
  obstacles.query(box, candidates);
  if (candidates.empty()) return false;

  for (std::size_t k = 0; k < hits.size(); ++k) {
    const Vec2 d = worldDirection(fan, static_cast<int>(k));
    b2RayCastInput input;
    input.p1 = fan.origin;
    input.p2 = fan.origin + fan.range * toB2(d);
    input.maxFraction = 1.0f;
    RayHit best;
    for (const ObstacleChild* c : candidates) {
      b2RayCastOutput out;
      // maxFraction shrinks to the nearest hit: farther surfaces are rejected early.
      if (c->fixture->RayCast(&out, input, c->child) && (best.obstacle < 0 || out.fraction < best.fraction)) {
        best.obstacle = c->obstacle;
        best.fraction = out.fraction;
        input.maxFraction = out.fraction;
      }
    }
    hits[k] = best;
  }
  return true;
}

}  // namespace formsim::detail
