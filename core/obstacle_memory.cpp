#include "core/obstacle_memory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace formsim {
namespace {

std::int64_t cellKey(const Vec2& p) {
  // Cells of kCell: ±1e7 m is ±5e8 cells, inside 32 bits each way.
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / ObstacleMemory::kCell));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / ObstacleMemory::kCell));
  return ix * (std::int64_t{1} << 32) + (iy + (std::int64_t{1} << 31));
}

}  // namespace

void ObstacleMemory::update(double t, const Vec2& p_WH, std::span<const RayHitPoint> hits, double duration,
                            double radius) {
  assert(duration >= 0.0 && radius > 0.0);
  const double radius_sq = radius * radius;
  std::erase_if(entries_, [&](const Entry& e) { return t - e.t > duration || (e.p_W - p_WH).squaredNorm() > radius_sq; });
  for (const RayHitPoint& hit : hits) {
    assert(std::abs(hit.p_W.x()) <= 1e7 && std::abs(hit.p_W.y()) <= 1e7);
    const Entry e{cellKey(hit.p_W), hit.p_W, t};
    const auto at = std::lower_bound(entries_.begin(), entries_.end(), e.key,
                                     [](const Entry& a, std::int64_t key) { return a.key < key; });
    if (at != entries_.end() && at->key == e.key)
      *at = e;  // the newest hit of the cell
    else
      entries_.insert(at, e);
  }
  while (entries_.size() > kMaxPoints) {
    // The oldest first; among equally old ones the first in cell order.
    const auto oldest =
        std::min_element(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.t < b.t; });
    entries_.erase(oldest);
  }
  points_.clear();
  for (const Entry& e : entries_) points_.push_back(e.p_W);
}

void ObstacleMemory::clear() {
  entries_.clear();
  points_.clear();
}

}  // namespace formsim
