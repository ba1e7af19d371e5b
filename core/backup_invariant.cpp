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
  // n steps at −a v̂ (each runs s dt − a dt²/2 at the speed s it starts with), then one at
  // −v/dt from the speed left, s_r = speed − n a dt in (0, a dt], which runs s_r dt/2.
  const double n = std::max(0.0, std::ceil(speed / (a * dt)) - 1.0);
  const double rest = speed - n * a * dt;
  const double length = n * speed * dt - 0.5 * a * dt * dt * n * n + 0.5 * rest * dt;
  return v_WH * (length / speed);
}

double backupClearance(const Vec2& p_WH, const Vec2& v_WH, double a, double dt, const Vec2& p_W) {
  return (closestPointOnSegment(p_WH, p_WH + backupStop(v_WH, a, dt), p_W) - p_W).norm();
}

double stepClearance(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double dt, const Vec2& p_W) {
  assert(dt > 0.0);
  const Vec2 chord = v_WH * dt + 0.5 * dt * dt * u;
  const double length = chord.norm();
  if (!(length > 0.0)) {
    // No net motion: the path is h + u (t² − t dt)/2 (v = −u dt/2), within ‖u‖dt²/8 of h.
    return (p_WH - p_W).norm() - u.norm() * dt * dt / 8.0;
  }
  const Vec2 c = chord / length;
  const Vec2 c_perp(-c.y(), c.x());
  // Along the chord: s(t) = v_c t + u_c t²/2 over [0, dt], its range from the ends and the vertex.
  const double v_c = c.dot(v_WH), u_c = c.dot(u);
  double lo = std::min(0.0, length), hi = std::max(0.0, length);
  if (u_c != 0.0) {
    const double t_vertex = -v_c / u_c;
    if (t_vertex > 0.0 && t_vertex < dt) {
      const double s = v_c * t_vertex + 0.5 * u_c * t_vertex * t_vertex;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  }
  const double sag = std::abs(c_perp.dot(u)) * dt * dt / 8.0;
  const Vec2 nearest = closestPointOnSegment(p_WH + lo * c, p_WH + hi * c, p_W);
  return (nearest - p_W).norm() - sag;
}

bool keepsBackupClear(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double a, double dt,
                      std::span<const Vec2> points, double keep, double reach, double tolerance) {
  const Vec2 h_next = p_WH + v_WH * dt + 0.5 * dt * dt * u;
  const Vec2 v_next = v_WH + u * dt;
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
