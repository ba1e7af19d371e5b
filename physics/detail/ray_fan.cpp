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
    b2RayCastInput input = rayInput(fan, worldDirection(fan, static_cast<int>(k)));
    RayHit best;
    for (const ObstacleChild* c : candidates) keepNearerHit(*c, input, best);
    hits[k] = best;
  }
  return true;
}

}  // namespace formsim::detail
