#include "core/escape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formsim {
namespace {

// A goal pulled back toward the leader stops this far before the inflated obstacle [m], so it
// is free rather than on the boundary.
constexpr double kGoalBackoff = 1e-3;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("controller.escape: " + what);
}

}  // namespace

void validateEscapeConfig(const EscapeConfig& c) {
  require(c.margin >= 0.0 && std::isfinite(c.margin), "margin must be a finite number >= 0 (metres)");
  require(c.lookahead > 0.0 && std::isfinite(c.lookahead), "lookahead must be a finite number > 0 (metres)");
  require(c.replan_period > 0.0 && std::isfinite(c.replan_period),
          "replan_period must be a finite number > 0 (seconds)");
  require(c.blocked_timeout > 0.0 && std::isfinite(c.blocked_timeout),
          "blocked_timeout must be a finite number > 0 (seconds)");
  require(c.settle_radius >= 0.0 && std::isfinite(c.settle_radius),
          "settle_radius must be a finite number >= 0 (metres)");
  require(c.circle_segments >= 8 && c.circle_segments <= 256, "circle_segments must be an integer in 8..256");
}

EscapeLayer::EscapeLayer(const EscapeConfig& config, const std::vector<Obstacle>& obstacles, double chassis_radius,
                         int count, double dt)
    : config_(config), robots_(static_cast<std::size_t>(count)) {
  validateEscapeConfig(config);
  if (!(chassis_radius > 0.0) || !(dt > 0.0)) throw std::invalid_argument("escape: chassis radius and dt must be > 0");
  map_ = std::make_unique<EscapeRoadMap>(obstacles, chassis_radius + config.margin, config.circle_segments);
  period_steps_ = std::max<std::int64_t>(1, std::llround(config.replan_period / dt));
}

Vec2 EscapeLayer::goalOf(const Observation& obs) const {
  const Vec2& q = obs.leader.p_WVL;
  Vec2 g = obs.place_W;
  if (map_->isFree(q)) {
    const double t = map_->firstEntry(q, g);
    if (t < 1.0) {
      const double length = (g - q).norm();
      const double s = std::max(0.0, t * length - kGoalBackoff);
      g = length > 0.0 ? Vec2(q + (g - q) * (s / length)) : q;
    }
  }
  return map_->pushOut(g);
}

std::pair<Vec2, double> EscapeLayer::carrot(const std::vector<Vec2>& path, const Vec2& h) const {
  // h's projection onto the polyline: the nearest point of any segment (first one on ties).
  double best = std::numeric_limits<double>::infinity(), s_at = 0.0, s = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vec2 a = path[k], d = path[k + 1] - path[k];
    const double len = d.norm();
    const double t = len > 0.0 ? std::clamp((h - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    const double dist = (a + t * d - h).norm();
    if (dist < best) {
      best = dist;
      s_at = s + t * len;
    }
    s += len;
  }
  const double total = s;
  const double target = std::min(total, s_at + config_.lookahead);
  s = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double len = (path[k + 1] - path[k]).norm();
    if (s + len >= target && len > 0.0) return {path[k] + (path[k + 1] - path[k]) * ((target - s) / len), total - s_at};
    s += len;
  }
  return {path.back(), total - s_at};
}

void EscapeLayer::adjust(Observation& obs, std::int64_t step) {
  Robot& r = robots_[static_cast<std::size_t>(obs.id)];
  const Vec2 h = obs.handle.p_WH;
  const Vec2 start = map_->pushOut(h);
  const Vec2 g = goalOf(obs);
  r.goal = g;
  // The law's place becomes `place`; detached: no leader motion, no neighbours (see header).
  auto tell = [&obs](const Vec2& place, bool detached) {
    if (detached) {
      obs.offset_W = Vec2::Zero();
      obs.leader.p_WVL = place;
      obs.leader.v_WVL = Vec2::Zero();
      obs.leader.a_WVL = Vec2::Zero();
      obs.neighbor_id = {};
      obs.neighbor_p_WH = {};
      obs.neighbor_v_WH = {};
      obs.neighbor_offset_W = {};
      obs.neighbor_distance = {};
    } else {
      obs.offset_W = place - obs.leader.p_WVL;
    }
    obs.place_W = place;
  };

  if (map_->visible(start, g)) {
    r.mode = EscapeMode::Direct;
    r.path.clear();
    r.blocked_since = std::numeric_limits<double>::quiet_NaN();
    tell(g, false);
    if (obs.leader.v_WVL.squaredNorm() == 0.0 && (g - h).norm() < config_.settle_radius) obs.obstacle_points_W = {};
    return;
  }
  const bool due = (r.path.empty() && r.mode != EscapeMode::Blocked) || (step + obs.id) % period_steps_ == 0;
  if (due) {
    r.planned = step;
    if (auto planned = map_->path(start, g)) {
      r.path = std::move(*planned);
    } else {
      r.path.clear();
      r.mode = EscapeMode::Blocked;
    }
  }
  if (r.mode == EscapeMode::Blocked && r.path.empty()) {
    if (std::isnan(r.blocked_since)) r.blocked_since = obs.t;
    r.where = h;
    tell(h, true);
    return;
  }
  r.mode = EscapeMode::Detour;
  r.blocked_since = std::numeric_limits<double>::quiet_NaN();
  r.path.back() = g;
  const auto [aim, remaining] = carrot(r.path, h);
  const Vec2 d = aim - h;
  const double n = d.norm();
  tell(n > 0.0 ? Vec2(h + d * (remaining / n)) : g, true);
}

std::vector<BlockedRobot> EscapeLayer::blocked() const {
  std::vector<BlockedRobot> out;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    if (r.mode != EscapeMode::Blocked) continue;
    out.push_back({static_cast<int>(i), r.blocked_since, r.where, r.goal});
  }
  return out;
}

bool EscapeLayer::timedOut(double t) const {
  for (const Robot& r : robots_)
    if (r.mode == EscapeMode::Blocked && t - r.blocked_since >= config_.blocked_timeout - 1e-9) return true;
  return false;
}

}  // namespace formsim
