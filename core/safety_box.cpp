#include "core/safety_box.hpp"

#include <algorithm>
#include <cassert>

namespace formsim {

void safetyBox(const Vec2& e, const Vec2& c, double motor_e, double motor_perp, double bound, HalfPlane out[4]) {
  assert(motor_e > 0.0 && motor_perp > 0.0 && bound > 0.0);
  const Vec2 e_perp(-e.y(), e.x());
  const Vec2 axes[2] = {e, e_perp};
  const double motor[2] = {motor_e, motor_perp};
  for (int k = 0; k < 2; ++k) {
    const double mid = axes[k].dot(c);
    double lo = mid - motor[k], hi = mid + motor[k];
    if (std::max(lo, -bound) <= std::min(hi, bound)) {
      lo = std::max(lo, -bound);
      hi = std::min(hi, bound);
    }
    out[2 * k] = {axes[k], lo};       // axis·u ≥ lo
    out[2 * k + 1] = {-axes[k], -hi};  // axis·u ≤ hi
  }
}

}  // namespace formsim
