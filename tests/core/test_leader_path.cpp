// Virtual leader path sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/leader_path.hpp"

namespace formsim {
namespace {

LeaderPath lPath() {
  LeaderPath p;
  p.waypoints = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)};
  p.speed = 1.0;
  p.start_time = 2.0;
  return p;
}

TEST(LeaderPath, Length) {
  EXPECT_DOUBLE_EQ(pathLength(lPath()), 20.0);
  LeaderPath one;
  one.waypoints = {Vec2(3, 4)};
  EXPECT_EQ(pathLength(one), 0.0);
}

TEST(LeaderPath, WaitsThenMovesAlongSegments) {
  const LeaderPath p = lPath();
  LeaderSample s = sampleLeader(p, 1.0);
  EXPECT_EQ(s.p_WVL, Vec2(0, 0));
  EXPECT_EQ(s.v_WVL, Vec2::Zero());
  EXPECT_EQ(s.s, 0.0);
  EXPECT_NEAR(s.heading, 0.0, 1e-15);

  s = sampleLeader(p, 7.0);  // 5 m along the first segment
  EXPECT_LT((s.p_WVL - Vec2(5, 0)).norm(), 1e-12);
  EXPECT_LT((s.v_WVL - Vec2(1, 0)).norm(), 1e-15);
  EXPECT_EQ(s.a_WVL, Vec2::Zero());
  EXPECT_NEAR(s.s, 5.0, 1e-12);

  s = sampleLeader(p, 17.0);  // 15 m: half way up the second segment
  EXPECT_LT((s.p_WVL - Vec2(10, 5)).norm(), 1e-12);
  EXPECT_LT((s.v_WVL - Vec2(0, 1)).norm(), 1e-15);
  EXPECT_NEAR(s.heading, std::numbers::pi / 2, 1e-15);
}

TEST(LeaderPath, StopsAtTheEnd) {
  const LeaderPath p = lPath();
  for (double t : {22.0, 30.0, 1e6}) {
    const LeaderSample s = sampleLeader(p, t);
    EXPECT_EQ(s.p_WVL, Vec2(10, 10));
    EXPECT_EQ(s.v_WVL, Vec2::Zero());
    EXPECT_NEAR(s.s, 20.0, 1e-12);
    EXPECT_NEAR(s.heading, std::numbers::pi / 2, 1e-15);  // last segment's
  }
}

TEST(LeaderPath, SinglePointAndRepeatedWaypoints) {
  LeaderPath one;
  one.waypoints = {Vec2(3, 4)};
  one.speed = 2.0;
  const LeaderSample s = sampleLeader(one, 10.0);
  EXPECT_EQ(s.p_WVL, Vec2(3, 4));
  EXPECT_EQ(s.v_WVL, Vec2::Zero());
  EXPECT_EQ(s.heading, 0.0);

  LeaderPath rep;
  rep.waypoints = {Vec2(0, 0), Vec2(0, 0), Vec2(0, -4), Vec2(0, -4), Vec2(3, -4)};
  rep.speed = 1.0;
  EXPECT_DOUBLE_EQ(pathLength(rep), 7.0);
  LeaderSample a = sampleLeader(rep, 0.0);
  EXPECT_NEAR(a.heading, -std::numbers::pi / 2, 1e-15);  // first real segment's
  a = sampleLeader(rep, 5.0);
  EXPECT_LT((a.p_WVL - Vec2(1, -4)).norm(), 1e-12);
  EXPECT_LT((a.v_WVL - Vec2(1, 0)).norm(), 1e-15);
}

TEST(LeaderPath, SampleAtArcLength) {
  const LeaderPath p = lPath();
  LeaderSample s = sampleAtArcLength(p, 15.0, 2.0);
  EXPECT_LT((s.p_WVL - Vec2(10, 5)).norm(), 1e-12);
  EXPECT_LT((s.v_WVL - Vec2(0, 2)).norm(), 1e-15);
  s = sampleAtArcLength(p, -3.0, 2.0);  // clamped
  EXPECT_EQ(s.p_WVL, Vec2(0, 0));
  EXPECT_LT((s.v_WVL - Vec2(2, 0)).norm(), 1e-15);
  s = sampleAtArcLength(p, 25.0, 2.0);
  EXPECT_EQ(s.p_WVL, Vec2(10, 10));
  EXPECT_EQ(s.v_WVL, Vec2::Zero());
  // Corner: exactly at 10 m the leader has entered the second segment.
  s = sampleAtArcLength(p, 10.0, 1.0);
  EXPECT_LT((s.v_WVL - Vec2(0, 1)).norm(), 1e-15);
}

TEST(LeaderPath, RejectsBadInput) {
  LeaderPath p;
  EXPECT_THROW(sampleLeader(p, 0.0), std::invalid_argument);
  p.waypoints = {Vec2(0, 0), Vec2(1, 0)};
  p.speed = -1.0;
  EXPECT_THROW(sampleLeader(p, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
