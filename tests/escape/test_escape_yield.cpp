// The escape layer's yielding (controller.escape.yield_time, core/escape.hpp step 7): in a clog,
// a stalled robot (at rest, far from its goal, for held_delay, the leader at rest) with a robot
// on its way backs away D behind itself for yield_time when a stalled robot in touch (within
// D + margin) has the right of way (no robot on its own way, or less way left, or a lower id). The decision on hand-made
// snapshots (two robots side by side, at rest before a leader at rest), in both robot orders.
// The key is read in test_escape_open's key test.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/escape.hpp"

namespace formsim {
namespace {

constexpr double kDt = 0.0625;  // [s] a binary fraction: the steps' times are exact

// Robots at rest at p with places q (offsets from a leader at rest at the origin).
struct Clog {
  std::vector<UnicycleState> state;
  std::vector<Vec2> p, v, offsets;
  SwarmView view;
  Clog(std::vector<Vec2> at, std::vector<Vec2> places) : p(std::move(at)), offsets(std::move(places)) {
    v.assign(p.size(), Vec2::Zero());
    state.assign(p.size(), UnicycleState{});
    view = SwarmView{state, p, v, offsets};
  }
  Observation observe(int i, std::int64_t step) const {
    Observation obs;
    obs.id = i;
    obs.t = kDt * static_cast<double>(step);
    obs.dt = kDt;
    obs.handle.p_WH = p[static_cast<std::size_t>(i)];
    obs.offset_W = offsets[static_cast<std::size_t>(i)];
    obs.place_W = obs.offset_W;
    obs.swarm = &view;
    return obs;
  }
};

EscapeConfig yieldConfig(double yield_time) {
  EscapeConfig c;
  c.enabled = true;
  c.held_delay = 0.0;
  c.yield_time = yield_time;
  c.open_scale_max = 1.0;  // the held records without the opening's scale: the places stay
  return c;
}

// The places told at step `step` (steps 0..step run over every robot in `order`).
std::vector<Vec2> placesTold(EscapeLayer& layer, const Clog& s, const std::vector<int>& order, std::int64_t steps) {
  std::vector<Vec2> told(s.p.size());
  for (std::int64_t k = 0; k < steps; ++k) {
    layer.beginStep(k, s.offsets, true);
    for (int i : order) {
      Observation obs = s.observe(i, k);
      layer.adjust(obs, k);
      told[static_cast<std::size_t>(i)] = obs.place_W;
    }
  }
  return told;
}

// Runs `steps` steps and expects every robot told its own place at the last (nobody yields).
void expectNobodyYields(EscapeLayer& layer, const Clog& s, std::int64_t steps) {
  const std::vector<Vec2> told = placesTold(layer, s, {0, 1}, steps);
  for (std::size_t i = 0; i < told.size(); ++i) EXPECT_EQ(told[i], s.offsets[i]) << "robot " << i;
}

// Robot 0 at (−3, 0.5) heading for (3, −1), robot 1 at (−3, −0.5) heading for (4, 1): each
// stands within D = 2 (r + L) + margin = 1.3 m of the other's first leg, ahead of it (r = 0.4 m
// and L = 0.2 m, RobotParams' defaults; margin 0.1 m).
TEST(EscapeYield, OfTwoStalledRobotsInTouchTheOneWithMoreWayLeftBacksAway) {
  // Robot 1's place is farther: it has more way left and yields.
  const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {4.0, 1.0}});
  const double D = 2.0 * (RobotParams{}.radius + RobotParams{}.handle_length) + 0.1;
  for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}}) {
    EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
    // Step 0: both record themselves held; nobody has read a record yet.
    const std::vector<Vec2> first = placesTold(layer, s, order, 1);
    EXPECT_TRUE(layer.held(0, 0));
    EXPECT_TRUE(layer.held(1, 0));
    EXPECT_EQ(first[1], s.offsets[1]);
    // Step 1: robot 1 backs away toward D behind itself, opposite its way; robot 0 keeps its place.
    EscapeLayer again(yieldConfig(3.0), {}, 0.4, 2, kDt);
    const std::vector<Vec2> told = placesTold(again, s, order, 2);
    const Vec2 u = (s.offsets[1] - s.p[1]).normalized();
    EXPECT_NEAR((told[1] - (s.p[1] - D * u)).norm(), 0.0, 1e-12);
    EXPECT_EQ(told[0], s.offsets[0]);
    EXPECT_FALSE(again.held(1, 1)) << "a yielding robot records itself not held";
    EXPECT_TRUE(again.held(0, 1));
  }
}

TEST(EscapeYield, TheBackingAwayLastsYieldTimeAndComesAgainOnlyAfterHeldDelay) {
  const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {4.0, 1.0}});
  EscapeConfig c = yieldConfig(1.0);
  c.held_delay = 0.5;
  EscapeLayer layer(c, {}, 0.4, 2, kDt);
  // Held from step 0, recorded from t = 0.5 s (step 8); robot 1 yields at step 9 (t = 0.5625 s)
  // until t = 1.5625 s (steps 9..24); held again from step 25, recorded at step 33, yields at 34.
  std::vector<bool> yielding;
  for (std::int64_t k = 0; k < 36; ++k) {
    layer.beginStep(k, s.offsets, true);
    for (int i : {0, 1}) {
      Observation obs = s.observe(i, k);
      layer.adjust(obs, k);
      if (i == 1) yielding.push_back(obs.place_W != s.offsets[1]);
      else EXPECT_EQ(obs.place_W, s.offsets[0]) << "step " << k;
    }
  }
  for (std::int64_t k = 0; k < 36; ++k) {
    const bool expected = (k >= 9 && k <= 24) || k >= 34;
    EXPECT_EQ(yielding[static_cast<std::size_t>(k)], expected) << "step " << k;
  }
}

TEST(EscapeYield, EqualWayLeftTheHigherIdYields) {
  // Mirror images: the same way left (to the last bit); robot 1 yields, robot 0 does not.
  const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {3.0, 1.0}});
  EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
  const std::vector<Vec2> told = placesTold(layer, s, {1, 0}, 2);
  EXPECT_EQ(told[0], s.offsets[0]);
  EXPECT_NE(told[1], s.offsets[1]);
}

TEST(EscapeYield, ARobotWithNoRobotOnItsWayHasTheRightOfWay) {
  // Robot 1 heads east from beside robot 0 (robot 0 is not ahead of it): it waits on no robot.
  // Robot 0's way passes robot 1: it yields, although robot 1 has more way left.
  const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {5.0, -0.5}});
  EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
  const std::vector<Vec2> told = placesTold(layer, s, {1, 0}, 2);
  EXPECT_TRUE(layer.held(0, 0));
  EXPECT_FALSE(layer.held(1, 0));
  EXPECT_TRUE(layer.stalled(1, 1));
  EXPECT_EQ(told[1], s.offsets[1]);
  EXPECT_NEAR((told[0] - (s.p[0] - 1.3 * (s.offsets[0] - s.p[0]).normalized())).norm(), 0.0, 1e-12);
  // Neither on the other's way (both head east): neither yields.
  const Clog side({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, 1.5}, {4.0, -0.5}});
  EscapeLayer both(yieldConfig(3.0), {}, 0.4, 2, kDt);
  expectNobodyYields(both, side, 3);
  EXPECT_TRUE(both.stalled(0, 2));
  EXPECT_TRUE(both.stalled(1, 2));
}

TEST(EscapeYield, NoYieldWithoutAStalledRobotInTouchAMovingLeaderOrWithYieldTimeZero) {
  // Robot 1 beside robot 0 but not stalled (its place is where it stands): robot 0 waits.
  {
    const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {-3.0, -0.5}});
    EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
    const std::vector<Vec2> told = placesTold(layer, s, {0, 1}, 3);
    EXPECT_TRUE(layer.held(0, 2));
    EXPECT_EQ(told[0], s.offsets[0]);
  }
  // Both stalled, but 2 m apart (more than D + margin = 1.4 m): neither backs away.
  {
    const Clog s({{-3.0, 1.0}, {-3.0, -1.0}}, {{3.0, -1.0}, {4.0, 1.0}});
    EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
    expectNobodyYields(layer, s, 3);
    EXPECT_TRUE(layer.stalled(0, 2));
    EXPECT_TRUE(layer.stalled(1, 2));
  }
  // yield_time 0: both stay held, neither backs away.
  {
    const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {4.0, 1.0}});
    EscapeLayer layer(yieldConfig(0.0), {}, 0.4, 2, kDt);
    expectNobodyYields(layer, s, 3);
    EXPECT_TRUE(layer.held(0, 2));
    EXPECT_TRUE(layer.held(1, 2));
  }
  // A moving leader: no held records, so no yielding.
  {
    const Clog s({{-3.0, 0.5}, {-3.0, -0.5}}, {{3.0, -1.0}, {4.0, 1.0}});
    EscapeLayer layer(yieldConfig(3.0), {}, 0.4, 2, kDt);
    for (std::int64_t k = 0; k < 3; ++k) {
      layer.beginStep(k, s.offsets, false);
      for (int i : {0, 1}) {
        Observation obs = s.observe(i, k);
        obs.leader.v_WVL = Vec2(0.3, 0.0);
        layer.adjust(obs, k);
        EXPECT_EQ(obs.place_W, s.offsets[static_cast<std::size_t>(i)]) << "step " << k << " robot " << i;
      }
    }
  }
}

}  // namespace
}  // namespace formsim
