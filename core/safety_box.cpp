#include "core/safety_box.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace formsim {
namespace {

// One axis of the box: the motors' interval mid ± motor, cut to [−bound, bound] where they meet.
void axisInterval(double mid, double motor, double bound, double& lo, double& hi) {
  lo = mid - motor;
  hi = mid + motor;
  if (std::max(lo, -bound) <= std::min(hi, bound)) {
    lo = std::max(lo, -bound);
    hi = std::min(hi, bound);
  }
}

}  // namespace

void safetyBox(const Vec2& e, const Vec2& c, double motor_e, double motor_perp, double bound, HalfPlane out[4]) {
  assert(motor_e > 0.0 && motor_perp > 0.0 && bound > 0.0);
  const Vec2 e_perp(-e.y(), e.x());
  const Vec2 axes[2] = {e, e_perp};
  const double motor[2] = {motor_e, motor_perp};
  for (int k = 0; k < 2; ++k) {
    double lo, hi;
    axisInterval(axes[k].dot(c), motor[k], bound, lo, hi);
    out[2 * k] = {axes[k], lo};       // axis·u ≥ lo
    out[2 * k + 1] = {-axes[k], -hi};  // axis·u ≤ hi
  }
}

double safetyBoxReach(double c_e, double c_perp, double motor_e, double motor_perp, double bound) {
  assert(motor_e > 0.0 && motor_perp > 0.0 && bound > 0.0);
  double lo, hi;
  axisInterval(c_e, motor_e, bound, lo, hi);
  const double along = std::max(std::abs(lo), std::abs(hi));
  axisInterval(c_perp, motor_perp, bound, lo, hi);
  const double across = std::max(std::abs(lo), std::abs(hi));
  return std::sqrt(along * along + across * across) * (1.0 + 1e-9) + 1e-9;
}

}  // namespace formsim
