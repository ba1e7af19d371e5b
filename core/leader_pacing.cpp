#include "core/leader_pacing.hpp"

#include <algorithm>

namespace formsim {

double pacingFactor(const LeaderPacing& pacing, double lag) {
  if (!pacing.enabled) return 1.0;
  if (!(lag > pacing.slow_error)) return 1.0;  // also for NaN: never stall on garbage
  if (lag >= pacing.stop_error) return 0.0;
  return std::clamp((pacing.stop_error - lag) / (pacing.stop_error - pacing.slow_error), 0.0, 1.0);
}

double groupLag(std::span<const Vec2> p_WH, std::span<const Vec2> place_W) {
  if (p_WH.empty() || p_WH.size() != place_W.size()) return 0.0;
  Vec2 d = Vec2::Zero();
  for (std::size_t i = 0; i < p_WH.size(); ++i) d += p_WH[i] - place_W[i];
  return (d / static_cast<double>(p_WH.size())).norm();
}

}  // namespace formsim
