#include "physics/detail/ray_fan.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {
namespace {

// Collects obstacle fixtures whose (fattened) broadphase box overlaps the query box. Robot
// fixtures are skipped: rays see obstacles only.
class ObstacleCollector final : public b2QueryCallback {
 public:
  explicit ObstacleCollector(std::vector<const b2Fixture*>& out) : out_(out) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (isObstacle(*fixture)) out_.push_back(fixture);
    return true;  // keep querying
  }

 private:
  std::vector<const b2Fixture*>& out_;
};

}  // namespace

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

bool castRayFan(const b2World& world, const RayFan& fan, std::vector<const b2Fixture*>& candidates,
                std::span<RayHit> hits) {
  assert(hits.size() == fan.local_dirs.size());
  for (RayHit& h : hits) h = RayHit{};

  // Every ray lies in the square origin ± range, so it bounds the broadphase query exactly.
  candidates.clear();
  b2AABB box;
  box.lowerBound = fan.origin - b2Vec2(fan.range, fan.range);
  box.upperBound = fan.origin + b2Vec2(fan.range, fan.range);
  ObstacleCollector collector(candidates);
  world.QueryAABB(&collector, box);
  if (candidates.empty()) return false;

  for (std::size_t k = 0; k < hits.size(); ++k) {
    const Vec2 d = worldDirection(fan, static_cast<int>(k));
    b2RayCastInput input;
    input.p1 = fan.origin;
    input.p2 = fan.origin + fan.range * toB2(d);
    input.maxFraction = 1.0f;
    RayHit best;
    for (const b2Fixture* f : candidates) {
      const int children = f->GetShape()->GetChildCount();
      for (int child = 0; child < children; ++child) {
        b2RayCastOutput out;
        // maxFraction shrinks to the nearest hit: farther surfaces are rejected early.
        if (f->RayCast(&out, input, child) && (best.obstacle < 0 || out.fraction < best.fraction)) {
          best.obstacle = tagIndex(*f);
          best.fraction = out.fraction;
          input.maxFraction = out.fraction;
        }
      }
    }
    hits[k] = best;
  }
  return true;
}

}  // namespace formsim::detail
