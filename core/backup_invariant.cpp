#include "core/backup_invariant.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/geometry.hpp"

namespace formsim {

Vec2 backupAcceleration(const Vec2& v, double a, double dt) {
  assert(a > 0.0 && dt > 0.0);
  const double speed = v.norm();
  if (speed > a * dt) return -a * (v / speed);
  return -v / dt;
}

Vec2 backupStop(const Vec2& v_WH, double a, double dt) {
  assert(a > 0.0 && dt > 0.0);
  const double speed = v_WH.norm();
  if (!(speed > 0.0)) return Vec2::Zero();
  // n steps at −a v̂ leave the speeds s − k a dt > 0 (k = 1..n), each run for dt; the step at
  // −v/dt that follows leaves 0 and runs nothing.
  const double n = std::max(0.0, std::ceil(speed / (a * dt)) - 1.0);
  const double length = dt * (n * speed - 0.5 * a * dt * n * (n + 1.0));
  return v_WH * (std::max(0.0, length) / speed);
}

double backupClearance(const Vec2& p_WH, const Vec2& v_WH, double a, double dt, const Vec2& p_W) {
  return (closestPointOnSegment(p_WH, p_WH + backupStop(v_WH, a, dt), p_W) - p_W).norm();
}

double stepClearance(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double dt, const Vec2& p_W) {
  assert(dt > 0.0);
  // The step as the physics takes it: v' = v + u dt, then h' = h + v' dt along a straight line.
  const Vec2 h_next = p_WH + (v_WH + u * dt) * dt;
  return (closestPointOnSegment(p_WH, h_next, p_W) - p_W).norm();
}

bool keepsBackupClear(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double a, double dt,
                      std::span<const Vec2> points, double keep, double reach, double tolerance) {
  const Vec2 v_next = v_WH + u * dt;
  const Vec2 h_next = p_WH + v_next * dt;
  const double need = keep - tolerance;
  const double far_sq = (keep + reach) * (keep + reach);
  for (const Vec2& p : points) {
    if ((p - p_WH).squaredNorm() > far_sq) continue;
    if (!(backupClearance(p_WH, v_WH, a, dt, p) >= need)) continue;  // not safe now: no promise to keep
    if (!(stepClearance(p_WH, v_WH, u, dt, p) >= need)) return false;
    if (!(backupClearance(h_next, v_next, a, dt, p) >= need)) return false;
  }
  return true;
}

}  // namespace formsim
