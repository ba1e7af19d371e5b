#include "core/stopping_point_barrier.hpp"

#include <algorithm>
#include <cassert>

namespace formsim {

HalfPlane stoppingPointBound(const Vec2& n, const Vec2& v, double slack, double a, double dt) {
  assert(a > 0.0 && dt > 0.0);
  const double speed = v.norm();
  const double w = -n.dot(v);
  assert(w > 0.0 && speed > 0.0);
  const Vec2 v_hat = v / speed;
  const Vec2 m = (0.5 * dt + speed / (2.0 * a)) * n - (w / (2.0 * a)) * v_hat;
  // The backup: brake along v at a, or stop within the step.
  const Vec2 u_b = speed > a * dt ? Vec2(-a * v_hat) : Vec2(-v / dt);
  const double b = std::min(w - slack / dt, m.dot(u_b));
  const double k = m.norm();  // ≥ m·n = dt/2 + (‖v‖² + w²)/(2a‖v‖) > 0
  return {m / k, b / k};
}

bool stoppingPointIdle(double w, double speed, double slack, double a, double dt, double U) {
  assert(a > 0.0 && dt > 0.0 && U >= 0.0);
  return slack > dt * (w + U * (0.5 * dt + (speed + w) / (2.0 * a)));
}

}  // namespace formsim
