#include "core/crossing_rule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace formsim {

std::optional<Vec2> wayDirection(const Vec2& p_WH, const Vec2& place_W, double reach) {
  const Vec2 to_place = place_W - p_WH;
  const double way = to_place.norm();
  // Within its own protective disk of its place a robot has no way to be blocked on.
  if (!(way > reach)) return std::nullopt;
  return Vec2(to_place / way);
}

double blockedAhead(const CrossingConfig& config, const Vec2& p_WH, const Vec2& v_WH, double reach, const Vec2& d,
                    std::span<const SafetyNeighbor> neighbors, double margin) {
  // A robot that moves away from this one at least half as fast as this one goes its way (and
  // at least kMinReceding) is not in the way: a column that travels together keeps its line.
  const double receding = std::max(0.5 * v_WH.dot(d), kMinReceding);
  double W = 0.0;
  for (const SafetyNeighbor& j : neighbors) {
    const Vec2 r = j.p_WH - p_WH;
    const double dist = r.norm();
    if (!(dist > 0.0)) continue;
    const double closing = r.dot(d) / dist;  // 1 straight ahead, 0 beside, < 0 behind
    if (!(closing > 0.0)) continue;
    const double gap = std::max(0.0, dist - (reach + j.reach + margin));
    if (!(gap < config.lookahead)) continue;
    if (j.v_WH.dot(r) / dist >= receding) continue;
    W += closing * (1.0 - gap / config.lookahead);
  }
  return std::min(W, 1.0);
}

double blockedByFilter(const Vec2& d, const Vec2& u_nom, const Vec2& u_filtered) {
  const double wanted = u_nom.dot(d);
  if (!(wanted > 0.0)) return 0.0;
  return std::clamp(1.0 - u_filtered.dot(d) / wanted, 0.0, 1.0);
}

Vec2 turnToSide(const CrossingConfig& config, const Vec2& d, const Vec2& v_WH, const Vec2& u_nom, double W,
                double decel) {
  if (config.side == PassSide::Off || W == 0.0) return u_nom;
  // A law held at rest in its own balance short of its place (its pull to the place cancelled
  // by its own push from the robots in the way: u_nom·d ≈ 0) has nothing to turn; a robot at
  // rest gets a pull along the way of at least kMinWayShare · decel first (fading out up to
  // kMinReceding), so that what is turned goes round. A moving robot keeps the law's command.
  Vec2 u = u_nom;
  const double rest = std::max(0.0, 1.0 - v_WH.norm() / kMinReceding);
  const double along = u.dot(d), least = rest * kMinWayShare * decel;
  if (along < least) u += (least - along) * d;
  // Beyond a quarter turn the command leads away from the place: only a robot at rest (held in
  // a jam, where nothing but a step back and aside frees it) is turned so far. A moving robot
  // turned back goes round the robots in its way for ever (a robot outside a ring that opens
  // for it circled it: tests/escape/test_escape_open.cpp).
  const double quarter = 0.5 * std::numbers::pi;
  const double reach_turn = config.max_turn <= quarter ? config.max_turn : quarter + rest * (config.max_turn - quarter);
  const double phi = (config.side == PassSide::Right ? -1.0 : 1.0) * W * reach_turn;
  const double c = std::cos(phi), s = std::sin(phi);
  return Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y());
}

MakeWay makeWay(const CrossingConfig& config, const Vec2& p_WH, double reach, std::span<const SafetyNeighbor> neighbors,
                double margin, double decel) {
  if (config.side == PassSide::Off) return {};
  const double on_the_line = config.side == PassSide::Right ? 1.0 : -1.0;  // j turns right: go to its left
  MakeWay out;
  for (const SafetyNeighbor& j : neighbors) {
    if (!j.has_place) continue;
    const std::optional<Vec2> d = wayDirection(j.p_WH, j.place_W, j.reach);
    if (!d) continue;
    const Vec2 r = p_WH - j.p_WH;
    if (!(r.dot(*d) > 0.0)) continue;
    const double D = reach + j.reach + margin;
    const double across = d->x() * r.y() - d->y() * r.x();  // > 0: i on j's left
    if (!(std::abs(across) < D)) continue;
    const double gap = std::max(0.0, r.norm() - D);
    if (!(gap < config.lookahead)) continue;
    const double s = across > 0.0 ? 1.0 : across < 0.0 ? -1.0 : on_the_line;
    const double w = (1.0 - gap / config.lookahead) * (1.0 - std::abs(across) / D);
    out.push += w * s * Vec2(-d->y(), d->x());
    out.weight += w;
  }
  out.push *= kMakeWayShare * decel;
  out.weight = std::min(out.weight, 1.0);
  return out;
}

}  // namespace formsim
