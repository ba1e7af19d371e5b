#pragma once
// Private to physics/: casting one robot's fan of range rays against the obstacle fixtures
// (docs/model.md §6: for each obstacle, the nearest of its rays' hits is its sensed point).
// Not installed.
//
// Cost: one broadphase query (of the obstacles-only tree, obstacle_index.hpp) of the square
// that bounds all rays; when it finds no obstacle nothing is cast at all (the common case in
// open space). Otherwise each ray is intersected only with the obstacle children found
// (b2Fixture::RayCast), its maximum fraction shrinking to the nearest hit so far. No
// allocation once the scratch vectors have grown.

#include <box2d/box2d.h>

#include <span>
#include <vector>

#include "core/types.hpp"
#include "physics/detail/box2d_tags.hpp"
#include "physics/detail/obstacle_index.hpp"

namespace formsim::detail {

/// The nearest obstacle hit of one ray.
struct RayHit {
  int obstacle = -1;      ///< obstacle index, -1 when the ray hits nothing within range
  float fraction = 1.0f;  ///< hit distance / range, in [0, 1]
};

/// Rays of one robot at one instant: from `origin`, directions `rotation` · local_dirs[k],
/// length `range`.
struct RayFan {
  b2Vec2 origin;
  b2Rot rotation;
  std::span<const Vec2> local_dirs;  ///< unit vectors in the robot frame, one per ray
  float range = 0.0f;                ///< [m] > 0
};

/// Unit directions of K rays evenly spaced around the robot frame, ray 0 along +x (the
/// heading): (cos 2πk/K, sin 2πk/K).
std::vector<Vec2> evenRayDirections(int rays);

/// Box2D's input for the fan's ray along the world direction d (unit), at full range.
inline b2RayCastInput rayInput(const RayFan& fan, const Vec2& d) {
  b2RayCastInput input;
  input.p1 = fan.origin;
  input.p2 = fan.origin + fan.range * toB2(d);
  input.maxFraction = 1.0f;
  return input;
}

/// Intersects the ray with one obstacle child and keeps the nearer of that hit and `best`.
/// input.maxFraction shrinks to the nearest hit, so farther surfaces are rejected early.
inline void keepNearerHit(const ObstacleChild& c, b2RayCastInput& input, RayHit& best) {
  b2RayCastOutput out;
  // What b2Fixture::RayCast does, from the copies in ObstacleChild.
  if (c.shape->RayCast(&out, input, c.xf, c.child) && (best.obstacle < 0 || out.fraction < best.fraction)) {
    best.obstacle = c.obstacle;
    best.fraction = out.fraction;
    input.maxFraction = out.fraction;
  }
}

/// Direction of ray k in the world, in double (from the same float rotation Box2D uses).
/// Inline: it runs for every ray of every robot near an obstacle.
inline Vec2 worldDirection(const RayFan& fan, int k) {
  const Vec2& u = fan.local_dirs[static_cast<std::size_t>(k)];
  const double c = fan.rotation.c, s = fan.rotation.s;
  return Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
}

/// Fills hits[k] (hits.size() == fan.local_dirs.size()) with the nearest obstacle hit of ray
/// k: a ray stops at the first surface it meets. Returns false, without casting, when no
/// obstacle is within range (then every hit is a miss). `candidates` is scratch.
bool castRayFan(const ObstacleIndex& obstacles, const RayFan& fan, std::vector<const ObstacleChild*>& candidates,
                std::span<RayHit> hits);

}  // namespace formsim::detail
