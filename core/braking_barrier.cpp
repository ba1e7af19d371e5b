#include "core/braking_barrier.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace formsim {

double brakingBound(double gap, double rate, double A, double dt) {
  assert(A > 0.0 && dt > 0.0);
  // After the step: rate' = rate + a dt, gap' = gap + (rate + rate') dt / 2 = (Q + rate' dt) / 2
  // with Q = 2 gap + rate dt.
  const double Q = 2.0 * gap + rate * dt;
  double a_end;
  if (Q >= 0.0) {
    // rate' < 0 is safe iff rate'² ≤ 2 A gap' ⇔ rate'² − A dt rate' − A Q ≤ 0: rate' at least
    // the lower root (≤ 0 since Q ≥ 0); every rate' ≥ 0 has gap' ≥ Q/2 ≥ 0.
    const double root = 0.5 * (A * dt - std::sqrt(A * A * dt * dt + 4.0 * A * Q));
    a_end = (root - rate) / dt;
  } else {
    // No rate' < 0 is safe (rate'(rate' − A dt) > 0 > A Q); rate' ≥ 0 needs gap' ≥ 0.
    a_end = (-Q / dt - rate) / dt;
  }
  double a_min = a_end;
  // The dip inside the step: approaching (rate < 0) and turned around before its end
  // (rate' > 0), the gap's minimum gap − rate²/(2a) at t = −rate/a must be ≥ 0.
  if (rate < 0.0 && rate + a_end * dt > 0.0 && gap > 0.0) a_min = std::max(a_min, rate * rate / (2.0 * gap));
  return std::min(a_min, A);
}

bool bindsNoAcceleration(double gap, double rate, double A, double dt, double U) {
  assert(A > 0.0 && dt > 0.0 && U >= 0.0);
  if (rate >= 0.0) return 2.0 * A * gap > U * (A + U) * dt * dt;
  const double w = -rate, k = w + U * dt;
  return A * (2.0 * gap - 2.0 * w * dt - U * dt * dt) > k * k;
}

}  // namespace formsim
