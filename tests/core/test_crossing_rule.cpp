// The passing rule of the safety layer (core/crossing_rule.hpp): the turn it gives, against the
// formula and its symmetries, and the cases it must leave alone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/crossing_rule.hpp"

namespace formsim {
namespace {

constexpr double kReach = 0.3;   // r + L [m]
constexpr double kMargin = 0.1;  // [m]

constexpr double kDecel = 1.0;  // [m/s²]

// What the rule adds to the law's command u before the filter (the first of its two passes).
Vec2 push(const CrossingConfig& c, const Vec2& h, const Vec2& v, const Vec2& place, const Vec2& u,
          const std::vector<SafetyNeighbor>& js) {
  const std::optional<Vec2> d = wayDirection(h, place, kReach);
  if (!d) return Vec2::Zero();
  return turnToSide(c, *d, v, u, blockedAhead(c, h, v, kReach, *d, js, kMargin), kDecel) - u;
}

double angleOf(const Vec2& a, const Vec2& b) { return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)); }

TEST(CrossingRule, TwoRobotsFaceToFaceBothTurnToTheirOwnRight) {
  const CrossingConfig c;
  // A at (−1, 0) going to (5, 0), B at (1, 0) going to (−5, 0), both at rest, each pulled to its place.
  const Vec2 uA(1.0, 0.0), uB(-1.0, 0.0);
  const Vec2 pA = push(c, Vec2(-1, 0), Vec2::Zero(), Vec2(5, 0), uA, {{Vec2(1, 0), Vec2::Zero(), kReach}});
  const Vec2 pB = push(c, Vec2(1, 0), Vec2::Zero(), Vec2(-5, 0), uB, {{Vec2(-1, 0), Vec2::Zero(), kReach}});
  // Right of +x is −y, right of −x is +y: they pass left side to left side.
  EXPECT_LT((uA + pA).y(), 0.0);
  EXPECT_GT((uB + pB).y(), 0.0);
  // The scene is symmetric under the half turn about the origin, and so is the rule.
  EXPECT_NEAR(pA.x(), -pB.x(), 1e-15);
  EXPECT_NEAR(pA.y(), -pB.y(), 1e-15);
  // Gap 2 − 0.7 = 1.3 m of ℓ = 1.5 m straight ahead: W = 1 − 1.3/1.5, φ = −W·90°.
  const double W = 1.0 - 1.3 / 1.5;
  EXPECT_NEAR(angleOf(uA, uA + pA), -W * c.max_turn, 1e-12);
}

TEST(CrossingRule, TheTurnKeepsTheCommandsSizeAndReachesTheMaximumWhenBlocked) {
  CrossingConfig c;
  c.max_turn = 1.0;  // [rad]
  const Vec2 u(0.3, 0.4);
  const Vec2 d = u.normalized();
  // A robot touching (gap 0) straight ahead along the way to the place: W = 1.
  const Vec2 h(2.0, 1.0);
  const Vec2 p = push(c, h, Vec2::Zero(), h + 10.0 * d, u, {{h + 0.7 * d, Vec2::Zero(), kReach}});
  EXPECT_NEAR((u + p).norm(), u.norm(), 1e-15);
  EXPECT_NEAR(angleOf(u, u + p), -1.0, 1e-12);
  // Two of them cannot turn it further than the maximum.
  const Vec2 q = push(c, h, Vec2::Zero(), h + 10.0 * d, u,
                      {{h + 0.7 * d, Vec2::Zero(), kReach}, {h + 0.8 * d, Vec2::Zero(), kReach}});
  EXPECT_NEAR(angleOf(u, u + q), -1.0, 1e-12);
  // pass_side: left mirrors it.
  c.side = PassSide::Left;
  const Vec2 l = push(c, h, Vec2::Zero(), h + 10.0 * d, u, {{h + 0.7 * d, Vec2::Zero(), kReach}});
  EXPECT_NEAR(angleOf(u, u + l), 1.0, 1e-12);
}

TEST(CrossingRule, ABesideRobotCountsByHowMuchTheWayClosesOnIt) {
  const CrossingConfig c;
  const Vec2 u(1.0, 0.0);
  // j at 60° off the way, touching: c_j = cos 60° = 1/2, W = 1/2.
  const Vec2 j = 0.7 * Vec2(std::cos(std::numbers::pi / 3), std::sin(std::numbers::pi / 3));
  const Vec2 p = push(c, Vec2::Zero(), Vec2::Zero(), Vec2(10, 0), u, {{j, Vec2::Zero(), kReach}});
  EXPECT_NEAR(angleOf(u, u + p), -0.5 * c.max_turn, 1e-12);
}

TEST(CrossingRule, LeavesAloneWhatIsNotInTheWay) {
  const CrossingConfig c;
  const Vec2 u(1.0, 0.0), h = Vec2::Zero(), place(10, 0);
  const SafetyNeighbor ahead{Vec2(1, 0), Vec2::Zero(), kReach};
  // Behind, exactly beside, beyond the lookahead.
  EXPECT_EQ(push(c, h, Vec2::Zero(), place, u, {{Vec2(-1, 0), Vec2::Zero(), kReach}}), Vec2::Zero());
  EXPECT_EQ(push(c, h, Vec2::Zero(), place, u, {{Vec2(0, 0.7), Vec2::Zero(), kReach}}), Vec2::Zero());
  EXPECT_EQ(push(c, h, Vec2::Zero(), place, u, {{Vec2(0.7 + 1.5, 0), Vec2::Zero(), kReach}}), Vec2::Zero());
  // Ahead, but moving away at least half as fast as this robot goes its way (a column).
  EXPECT_EQ(push(c, h, Vec2(0.4, 0), place, u, {{Vec2(1, 0), Vec2(0.2, 0), kReach}}), Vec2::Zero());
  EXPECT_NE(push(c, h, Vec2(0.4, 0), place, u, {{Vec2(1, 0), Vec2(0.19, 0), kReach}}), Vec2::Zero());
  // At rest and j creeping away slower than v_min: still in the way.
  EXPECT_NE(push(c, h, Vec2::Zero(), place, u, {{Vec2(1, 0), Vec2(0.049, 0), kReach}}), Vec2::Zero());
  // At its place (within its protective disk of it): a formation that holds is not turned.
  EXPECT_EQ(push(c, h, Vec2::Zero(), Vec2(0.29, 0), u, {ahead}), Vec2::Zero());
  // Off, or no turn allowed.
  CrossingConfig off;
  off.side = PassSide::Off;
  EXPECT_EQ(push(off, h, Vec2::Zero(), place, u, {ahead}), Vec2::Zero());
  CrossingConfig none;
  none.max_turn = 0.0;
  EXPECT_EQ(push(none, h, Vec2::Zero(), place, u, {ahead}), Vec2::Zero());
}

TEST(CrossingRule, TheTurnIsTheSameWhateverTheNeighboursOrderAndFrame) {
  const CrossingConfig c;
  const std::vector<SafetyNeighbor> js{{Vec2(0.9, 0.2), Vec2(-0.1, 0), kReach},
                                       {Vec2(1.2, -0.4), Vec2(0, 0.1), kReach},
                                       {Vec2(0.5, 0.6), Vec2::Zero(), kReach}};
  const Vec2 u(0.8, 0.1), place(6, 1);
  const Vec2 p = push(c, Vec2::Zero(), Vec2(0.1, 0), place, u, js);
  ASSERT_NE(p, Vec2::Zero());
  const std::vector<SafetyNeighbor> reversed(js.rbegin(), js.rend());
  const Vec2 q = push(c, Vec2::Zero(), Vec2(0.1, 0), place, u, reversed);
  EXPECT_NEAR((p - q).norm(), 0.0, 1e-15);
  // Rotated and translated as a whole, the push is the same push rotated: no direction of the
  // world is preferred.
  const double a = 0.7;
  const auto R = [a](const Vec2& x) { return Vec2(std::cos(a) * x.x() - std::sin(a) * x.y(), std::sin(a) * x.x() + std::cos(a) * x.y()); };
  const Vec2 t(3, -2);
  std::vector<SafetyNeighbor> moved;
  for (const SafetyNeighbor& j : js) moved.push_back({R(j.p_WH) + t, R(j.v_WH), j.reach});
  const Vec2 m = push(c, t, R(Vec2(0.1, 0)), R(place) + t, R(u), moved);
  EXPECT_NEAR((m - R(p)).norm(), 0.0, 1e-12);
}

TEST(CrossingRule, ARobotHeldAtRestInItsLawsBalanceIsGivenAPullAlongItsWayToTurn) {
  const CrossingConfig c;
  const Vec2 d(1.0, 0.0);
  // The law's pull cancelled by its own push away from the robot ahead: u_nom = 0.
  const Vec2 at_rest = turnToSide(c, d, Vec2::Zero(), Vec2::Zero(), 1.0, kDecel);
  EXPECT_NEAR(at_rest.norm(), kMinWayShare * kDecel, 1e-15);
  EXPECT_NEAR(angleOf(d, at_rest), -c.max_turn, 1e-12);
  // Half of kMinReceding: half the pull; from kMinReceding on, none (nothing to turn).
  EXPECT_NEAR(turnToSide(c, d, Vec2(0.5 * kMinReceding, 0), Vec2::Zero(), 1.0, kDecel).norm(),
              0.5 * kMinWayShare * kDecel, 1e-15);
  EXPECT_EQ(turnToSide(c, d, Vec2(kMinReceding, 0), Vec2::Zero(), 1.0, kDecel), Vec2::Zero());
  // Not blocked: the command is the law's, whatever it is.
  EXPECT_EQ(turnToSide(c, d, Vec2::Zero(), Vec2(0.01, 0.02), 0.0, kDecel), Vec2(0.01, 0.02));
}

TEST(CrossingRule, OnlyARobotAtRestIsTurnedBeyondAQuarterTurn) {
  const CrossingConfig c;  // 135°
  ASSERT_GT(c.max_turn, std::numbers::pi / 2);
  const Vec2 d(1.0, 0.0), u(1.0, 0.0);
  EXPECT_NEAR(angleOf(u, turnToSide(c, d, Vec2::Zero(), u, 1.0, kDecel)), -c.max_turn, 1e-12);
  // Moving (at kMinReceding or faster): at most a quarter turn, so the command never leads away
  // from the place and the robot does not circle the robots in its way.
  EXPECT_NEAR(angleOf(u, turnToSide(c, d, Vec2(0.3, 0.0), u, 1.0, kDecel)), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(angleOf(u, turnToSide(c, d, Vec2(0.3, 0.0), u, 0.5, kDecel)), -std::numbers::pi / 4, 1e-12);
}

TEST(CrossingRule, ARobotAtItsPlaceStepsOutOfTheWayOfARobotThatMustPass) {
  const CrossingConfig c;
  // j at (−1, 0.1) going to (5, 0); i at the origin, at its place, slightly right of j's line.
  SafetyNeighbor j{Vec2(-1, 0.1), Vec2::Zero(), kReach, true, Vec2(5, 0)};
  const Vec2 aside = makeWay(c, Vec2::Zero(), kReach, std::span<const SafetyNeighbor>(&j, 1), kMargin, kDecel).push;
  EXPECT_LT(aside.y(), 0.0);  // i is on j's right: it steps further right, out of the corridor
  // Its size: kMakeWayShare · decel · (1 − gap/ℓ)(1 − |across|/D).
  const Vec2 r = Vec2::Zero() - j.p_WH;
  const Vec2 dj = (j.place_W - j.p_WH).normalized();
  const double across = std::abs(dj.x() * r.y() - dj.y() * r.x());
  const double expected = kMakeWayShare * kDecel * (1.0 - (r.norm() - 0.7) / c.lookahead) * (1.0 - across / 0.7);
  EXPECT_NEAR(aside.norm(), expected, 1e-12);
  EXPECT_NEAR(makeWay(c, Vec2::Zero(), kReach, std::span<const SafetyNeighbor>(&j, 1), kMargin, kDecel).weight,
              expected / (kMakeWayShare * kDecel), 1e-12);
  // Not in the way (behind j, or beside its corridor), or j has no place: nothing.
  SafetyNeighbor behind{Vec2(1, 0), Vec2::Zero(), kReach, true, Vec2(5, 0)};
  EXPECT_EQ(makeWay(c, Vec2::Zero(), kReach, std::span<const SafetyNeighbor>(&behind, 1), kMargin, kDecel).push, Vec2::Zero());
  SafetyNeighbor beside{Vec2(-1, 0.8), Vec2::Zero(), kReach, true, Vec2(5, 0.8)};
  EXPECT_EQ(makeWay(c, Vec2::Zero(), kReach, std::span<const SafetyNeighbor>(&beside, 1), kMargin, kDecel).push, Vec2::Zero());
  SafetyNeighbor no_place{Vec2(-1, 0.1), Vec2::Zero(), kReach, false, Vec2(5, 0)};
  EXPECT_EQ(makeWay(c, Vec2::Zero(), kReach, std::span<const SafetyNeighbor>(&no_place, 1), kMargin, kDecel).push, Vec2::Zero());
}

TEST(CrossingRule, TheFiltersShareOfTheProgressTakenAway) {
  const Vec2 d(0.0, 1.0);
  EXPECT_DOUBLE_EQ(blockedByFilter(d, Vec2(0.3, 2.0), Vec2(5.0, 0.5)), 0.75);
  EXPECT_DOUBLE_EQ(blockedByFilter(d, Vec2(0.0, 2.0), Vec2(0.0, -1.0)), 1.0);  // sent back: all of it
  EXPECT_DOUBLE_EQ(blockedByFilter(d, Vec2(0.0, 2.0), Vec2(0.0, 3.0)), 0.0);   // more than asked: none
  EXPECT_DOUBLE_EQ(blockedByFilter(d, Vec2(1.0, -1.0), Vec2::Zero()), 0.0);    // the law pulls back: none
}

}  // namespace
}  // namespace formsim
