#include "core/leader_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formsim {

namespace {
void validatePath(const LeaderPath& path, double speed) {
  if (path.waypoints.empty()) throw std::invalid_argument("leader path: needs at least one waypoint");
  if (!(speed >= 0.0) || std::isinf(speed))
    throw std::invalid_argument("leader path: speed must be finite and >= 0, got " + std::to_string(speed));
}
}  // namespace

double pathLength(const LeaderPath& path) {
  double len = 0.0;
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) len += (path.waypoints[k] - path.waypoints[k - 1]).norm();
  return len;
}

LeaderSample sampleAtArcLength(const LeaderPath& path, double s, double speed) {
  validatePath(path, speed);
  const auto& w = path.waypoints;
  const double total = pathLength(path);
  s = std::clamp(std::isnan(s) ? 0.0 : s, 0.0, total);

  LeaderSample out;
  out.s = s;
  out.p_WVL = w.front();
  out.heading = 0.0;  // +x for a single point (or all-coincident waypoints)

  // Walk the non-degenerate segments; the leader is on the first whose end lies beyond s
  // (so at a corner it already has the next segment's velocity); past them all it has
  // stopped with the last one's heading.
  double start = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Vec2 seg = w[k] - w[k - 1];
    const double len = seg.norm();
    if (len == 0.0) continue;  // repeated waypoint
    const Vec2 dir = seg / len;
    const double heading = std::atan2(dir.y(), dir.x());
    if (s < start + len) {
      out.p_WVL = w[k - 1] + (s - start) * dir;
      out.v_WVL = speed * dir;  // piecewise-constant velocity: zero acceleration on segments
      out.heading = heading;
      return out;
    }
    start += len;
    out.heading = heading;
  }
  // At (or clamped to) the end: stopped at the last waypoint, last segment's heading.
  out.p_WVL = w.back();
  out.v_WVL = Vec2::Zero();
  return out;
}

LeaderSample sampleLeader(const LeaderPath& path, double t) {
  validatePath(path, path.speed);
  if (!(t >= path.start_time)) {
    // Waiting at the first waypoint: position of s = 0 with zero velocity. From start_time
    // on it moves (velocity is right-continuous: at t = start_time it already has its speed).
    return sampleAtArcLength(path, 0.0, 0.0);
  }
  return sampleAtArcLength(path, path.speed * (t - path.start_time), path.speed);
}

}  // namespace formsim
