#include "core/escape.hpp"

#include <algorithm>
#include <cassert>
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
  require(c.open_hold >= 0.0 && std::isfinite(c.open_hold), "open_hold must be a finite number >= 0 (seconds)");
  require(c.held_speed >= 0.0 && std::isfinite(c.held_speed), "held_speed must be a finite number >= 0 (m/s)");
  require(c.held_delay >= 0.0 && std::isfinite(c.held_delay), "held_delay must be a finite number >= 0 (seconds)");
  require(c.open_scale_max >= 1.0 && std::isfinite(c.open_scale_max), "open_scale_max must be a finite number >= 1");
  require(c.yield_time >= 0.0 && std::isfinite(c.yield_time), "yield_time must be a finite number >= 0 (seconds)");
  require(c.reassign_period >= 0.0 && std::isfinite(c.reassign_period),
          "reassign_period must be a finite number >= 0 (seconds)");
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

namespace {

// D: the least distance two robots' protective disks keep between their handle points
// (2 (r + L) + margin, core/safety_filter.hpp's D_rr with the escape margin).
double disksApart(const Observation& obs, double margin) {
  return 2.0 * (obs.params.radius + obs.params.handle_length) + margin;
}

}  // namespace

void EscapeLayer::beginStep(std::int64_t step, std::span<const Vec2> offset_W, bool leader_stopped) {
  // Every robot's record of the previous step (written in slot (step − 1) mod 2; this step's
  // records go to the other slot): one answer for every robot, in any order or thread.
  held_before_ = false;
  if (step >= 1) {
    const std::int64_t prev = step - 1;
    for (const Robot& other : robots_)
      if (other.held_at[prev & 1] == prev) {
        held_before_ = true;
        break;
      }
  }
  if (config_.open_hold <= 0.0 || !leader_stopped || !std::isnan(place_gap_)) return;
  // d_min, once: the places' least distance (pairs closer than a micrometre are one place,
  // e.g. two groups' offsets).
  double d_min = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < offset_W.size(); ++a)
    for (std::size_t b = a + 1; b < offset_W.size(); ++b) {
      const double d = (offset_W[a] - offset_W[b]).norm();
      if (d > 1e-6) d_min = std::min(d_min, d);
    }
  place_gap_ = d_min;
}

double EscapeLayer::open(Observation& obs, Robot& r) {
  r.applied_scale = 1.0;
  if (config_.open_hold <= 0.0 || obs.swarm == nullptr || obs.leader.v_WVL.squaredNorm() != 0.0) return 1.0;
  assert(!std::isnan(place_gap_) && "beginStep computes d_min when a leader has stopped");
  if (r.open_scale == 0.0) {
    // s: room for one robot, D from each, between any two places.
    const double need = 2.0 * disksApart(obs, config_.margin) + config_.margin;
    r.open_scale = std::isfinite(place_gap_) ? std::clamp(need / place_gap_, 1.0, config_.open_scale_max) : 1.0;
  }
  if (held_before_) r.open_until = obs.t + config_.open_hold;
  if (!(obs.t < r.open_until) || r.open_scale <= 1.0) return 1.0;
  const double s = r.open_scale;
  obs.offset_W *= s;
  obs.place_W = obs.leader.p_WVL + obs.offset_W;
  r.neighbor_offset.assign(obs.neighbor_offset_W.begin(), obs.neighbor_offset_W.end());
  for (Vec2& v : r.neighbor_offset) v *= s;
  r.neighbor_distance.assign(obs.neighbor_distance.begin(), obs.neighbor_distance.end());
  for (double& d : r.neighbor_distance) d *= s;
  obs.neighbor_offset_W = r.neighbor_offset;
  obs.neighbor_distance = r.neighbor_distance;
  r.applied_scale = s;
  return s;
}

namespace {

// True when point p lies within D of the leg h → aim, ahead of h (its projection past h).
bool onLeg(const Vec2& h, const Vec2& aim, const Vec2& p, double D) {
  const Vec2 d = aim - h;
  const double len2 = d.squaredNorm();
  if (!(len2 > 0.0)) return false;
  const double t = (p - h).dot(d) / len2;
  return t > 0.0 && (h + std::min(t, 1.0) * d - p).norm() < D;
}

}  // namespace

void EscapeLayer::recordHeld(const Observation& obs, Robot& r, const Vec2& h, const Vec2& goal, const Vec2& aim,
                             double remaining, std::int64_t step) const {
  const double D = disksApart(obs, config_.margin);
  const bool stalled = obs.swarm != nullptr && (goal - h).norm() > D && obs.handle.v_WH.norm() < config_.held_speed;
  // Another robot's handle point within D of the first leg, ahead of h.
  bool on_way = false;
  if (stalled) {
    const auto& p = obs.swarm->p_WH;
    for (std::size_t j = 0; j < p.size() && !on_way; ++j)
      on_way = static_cast<int>(j) != obs.id && onLeg(h, aim, p[j], D);
  }
  if (!stalled) r.stalled_since = std::numeric_limits<double>::quiet_NaN();
  else if (std::isnan(r.stalled_since)) r.stalled_since = obs.t;
  r.stalled_at[step & 1] = stalled && obs.t - r.stalled_since >= config_.held_delay - 1e-9 ? step : -1;
  r.on_way[step & 1] = on_way;
  r.remaining[step & 1] = remaining;
  const bool held = config_.open_hold > 0.0 && on_way;
  if (!held) r.held_since = std::numeric_limits<double>::quiet_NaN();
  else if (std::isnan(r.held_since)) r.held_since = obs.t;
  r.held_at[step & 1] = held && obs.t - r.held_since >= config_.held_delay - 1e-9 ? step : -1;
}

bool EscapeLayer::startYield(const Observation& obs, Robot& r, const Vec2& h, const Vec2& aim,
                             std::int64_t step) const {
  const std::int64_t prev = step - 1;
  if (config_.yield_time <= 0.0 || obs.swarm == nullptr || !stalled(obs.id, prev) || !r.on_way[prev & 1]) return false;
  const Vec2 d = aim - h;
  if (!(d.squaredNorm() > 0.0)) return false;
  const double mine = r.remaining[prev & 1];
  const double touch = disksApart(obs, config_.margin) + config_.margin;
  const auto& p = obs.swarm->p_WH;
  bool yields = false;
  for (std::size_t j = 0; j < p.size() && !yields; ++j) {
    const int jj = static_cast<int>(j);
    if (jj == obs.id || !stalled(jj, prev) || !((p[j] - h).norm() < touch)) continue;
    // Right of way: a stalled robot with no robot on its way (it waits on obstacles, not on
    // robots), then the one with less way left, then the lower id.
    const Robot& other = robots_[j];
    const double theirs = other.remaining[prev & 1];
    yields = !other.on_way[prev & 1] || theirs < mine || (theirs == mine && jj < obs.id);
  }
  if (!yields) return false;
  r.yield_until = obs.t + config_.yield_time;
  r.yield_to = map_->pushOut(Vec2(h - d * (disksApart(obs, config_.margin) / d.norm())));
  return true;
}

void EscapeLayer::clearHeld(Robot& r, std::int64_t step) {
  r.held_at[step & 1] = -1;
  r.held_since = std::numeric_limits<double>::quiet_NaN();
  r.stalled_at[step & 1] = -1;
  r.stalled_since = std::numeric_limits<double>::quiet_NaN();
  r.on_way[step & 1] = false;
}

bool EscapeLayer::stalled(int i, std::int64_t step) const {
  return step >= 0 && robots_[static_cast<std::size_t>(i)].stalled_at[step & 1] == step;
}

bool EscapeLayer::held(int i, std::int64_t step) const {
  return step >= 0 && robots_[static_cast<std::size_t>(i)].held_at[step & 1] == step;
}

void EscapeLayer::adjust(Observation& obs, std::int64_t step) {
  Robot& r = robots_[static_cast<std::size_t>(obs.id)];
  // Held records are about a stopped leader's places (decided before `tell` rewrites it).
  const bool stopped = obs.leader.v_WVL.squaredNorm() == 0.0;
  open(obs, r);
  const Vec2 h = obs.handle.p_WH;
  const Vec2 start = map_->pushOut(h);
  const Vec2 g = goalOf(obs);
  r.goal = g;
  // The law's place becomes `place`; detached: a leader at rest beyond it and a stand-in
  // neighbour, so that every law's target is `place` (core/escape_goal.hpp).
  auto tell = [&obs, &r, this](const Vec2& place, bool detached) {
    if (detached) {
      tellDetached(obs, place, config_.lookahead, r.detached);
    } else {
      obs.offset_W = place - obs.leader.p_WVL;
      obs.place_W = place;
    }
  };

  // Yielding: backing away, the law told the point behind and nothing else (see header).
  if (yielding(obs.id, obs.t)) {
    clearHeld(r, step);
    tell(r.yield_to, true);
    return;
  }
  if (map_->visible(start, g)) {
    r.mode = EscapeMode::Direct;
    r.path.clear();
    r.blocked_since = std::numeric_limits<double>::quiet_NaN();
    tell(g, false);
    if (obs.leader.v_WVL.squaredNorm() == 0.0 && (g - h).norm() < config_.settle_radius) obs.obstacle_points_W = {};
    if (stopped && startYield(obs, r, h, g, step)) {
      clearHeld(r, step);
      tell(r.yield_to, true);
      return;
    }
    if (stopped) recordHeld(obs, r, h, g, g, (g - h).norm(), step);
    else clearHeld(r, step);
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
    clearHeld(r, step);  // held by obstacles, not by robots
    tell(h, true);
    return;
  }
  r.mode = EscapeMode::Detour;
  r.blocked_since = std::numeric_limits<double>::quiet_NaN();
  r.path.back() = g;
  const auto [aim, remaining] = carrot(r.path, h);
  if (stopped && startYield(obs, r, h, aim, step)) {
    clearHeld(r, step);
    tell(r.yield_to, true);
    return;
  }
  if (stopped) recordHeld(obs, r, h, g, aim, remaining, step);
  else clearHeld(r, step);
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
