#include "core/saturation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace formsim {

Vec2 saturate(const Vec2& u, double limit, SaturationMode mode) {
  assert(limit > 0.0);  // also false for NaN
  if (mode == SaturationMode::None || std::isinf(limit)) return u;
  if (mode == SaturationMode::ComponentWise) {
    // eq. 3.21 as the thesis writes it
    return Vec2(std::clamp(u.x(), -limit, limit), std::clamp(u.y(), -limit, limit));
  }
  const double n = u.norm();
  if (n <= limit) return u;
  return u * (limit / n);  // keeps the direction, ‖result‖ = limit
}

}  // namespace formsim
