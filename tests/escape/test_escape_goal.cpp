// What the escape layer tells a detached robot's law (core/escape_goal.hpp): for each of the
// five built-in laws, a robot at rest whose observation is rewritten for a detour toward w gets
// a command whose handle acceleration points toward w (positive component along w − h), over
// headings all round and waypoints near and far; a hold (w = h) gives no push; the stand-in
// neighbour adds no pull to a displacement law (consensus pulls as from its place alone); and
// the old rewrite (a leader at rest on w, zero offset, no neighbours) fails the first test for
// leader_follower, which is why the rewrite exists.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/controller_registry.hpp"
#include "core/escape_goal.hpp"
#include "core/robot_model.hpp"

namespace formsim {
namespace {

constexpr double kDt = 0.05;  // [s] the step the command is held for (velocity loop's τ = 0.1 s)

// A robot at rest at axle q, heading theta, with real neighbours and a leader that the
// rewrite must replace (they pull elsewhere: toward (−30, 0)).
struct Scene {
  UnicycleState state;
  RobotParams params;
  std::vector<int> nbr_id{0, 2};
  std::vector<Vec2> nbr_p{Vec2(-30, 1), Vec2(-30, -1)}, nbr_v{Vec2(0.3, 0), Vec2(0.3, 0)},
      nbr_o{Vec2(0, 1), Vec2(0, -1)};
  std::vector<double> nbr_d{1.0, 1.0};
  std::vector<UnicycleState> swarm_state{3};
  std::vector<Vec2> swarm_p{3, Vec2(-30, 0)}, swarm_v{3, Vec2::Zero()}, swarm_o{3, Vec2::Zero()};
  SwarmView swarm;

  Observation observation(const Vec2& q, double theta) {
    state.p_WA = q;
    state.theta = theta;
    Observation o;
    o.id = 1;
    o.dt = kDt;
    o.state = state;
    o.handle = handleState(state, params.handle_length);
    o.params = params;
    o.leader.p_WVL = Vec2(-30, 0);
    o.leader.v_WVL = Vec2(0.3, 0);
    o.leader.heading = 0.0;
    o.offset_W = Vec2(0, 2);
    o.place_W = o.leader.p_WVL + o.offset_W;
    o.neighbor_id = nbr_id;
    o.neighbor_p_WH = nbr_p;
    o.neighbor_v_WH = nbr_v;
    o.neighbor_offset_W = nbr_o;
    o.neighbor_distance = nbr_d;
    swarm = {swarm_state, swarm_p, swarm_v, swarm_o};
    o.swarm = &swarm;
    return o;
  }
};

Vec2 handleAcceleration(const Controller& law, const Observation& o) {
  const Command c = law.control(o);
  if (c.kind == CommandKind::HandleAcceleration) return c.value;
  return handleAccelerationOf(o.state, o.params, wheelInputFor(c, o.state, o.params, kDt));
}

std::shared_ptr<const Controller> builtin(const std::string& name) {
  const ControllerInfo* info = findController(name);
  EXPECT_NE(info, nullptr) << name;
  return info->build(info->defaults());
}

const char* const kLaws[] = {"potential", "consensus", "behavior", "graph", "leader_follower"};

TEST(EscapeGoal, EveryBuiltInLawAcceleratesTowardTheWaypointFromRest) {
  for (const char* name : kLaws) {
    const auto law = builtin(name);
    Scene scene;
    int cases = 0;
    for (int k = 0; k < 16; ++k) {  // headings all round, including facing away from w
      const double theta = 2.0 * M_PI * k / 16 + 0.1;
      for (const Vec2& way : {Vec2(3, 0), Vec2(-1, 4), Vec2(0.6, -0.5), Vec2(-20, -15)}) {
        Observation o = scene.observation(Vec2(1, 2), theta);
        const Vec2 w = o.handle.p_WH + way;
        DetachedNeighbor storage;
        tellDetached(o, w, 1.0, storage);
        EXPECT_NEAR((o.leader.p_WVL + o.offset_W - w).norm(), 0.0, 1e-12) << name;
        const Vec2 a = handleAcceleration(*law, o);
        // Positive along w − h, and by more than rounding: a real push toward the waypoint.
        EXPECT_GT(a.dot(way.normalized()), 1e-3) << name << " theta " << theta << " way " << way.transpose()
                                                   << " a " << a.transpose();
        ++cases;
      }
    }
    EXPECT_EQ(cases, 64);
  }
}

TEST(EscapeGoal, AHoldGivesNoPushForEveryLaw) {
  // w = h at rest: every target is where the robot is; no law pushes it anywhere.
  for (const char* name : kLaws) {
    const auto law = builtin(name);
    Scene scene;
    for (double theta : {0.0, 1.0, 2.5, -2.0}) {
      Observation o = scene.observation(Vec2(-4, 3), theta);
      DetachedNeighbor storage;
      tellDetached(o, o.handle.p_WH, 1.0, storage);
      EXPECT_LT(handleAcceleration(*law, o).norm(), 1e-9) << name << " theta " << theta;
    }
  }
}

TEST(EscapeGoal, TheStandInIsInFormationWithTheRobotAndNoOtherRobot) {
  // One neighbour on the waypoint with the robot's own id (leader_follower's leader robot, the
  // first neighbour j < i, is then none: it follows the told leader), in formation with the
  // robot for displacement terms, at desired distance 0 for distance laws.
  Scene scene;
  Observation o = scene.observation(Vec2(0, 0), 0.3);
  o.handle.v_WH = Vec2(0.2, -0.1);
  DetachedNeighbor storage;
  tellDetached(o, Vec2(5, 5), 2.0, storage);
  ASSERT_EQ(o.neighbor_id.size(), 1u);
  EXPECT_EQ(o.neighbor_id[0], o.id);
  EXPECT_EQ(o.neighbor_p_WH[0], Vec2(5, 5));
  EXPECT_EQ(o.neighbor_v_WH[0], o.handle.v_WH);
  EXPECT_LT(((o.neighbor_p_WH[0] - o.handle.p_WH) - (o.neighbor_offset_W[0] - o.offset_W)).norm(), 1e-12);
  EXPECT_EQ(o.neighbor_distance[0], 0.0);
  EXPECT_EQ(o.leader.v_WVL, Vec2::Zero());
  EXPECT_DOUBLE_EQ((o.leader.p_WVL - o.place_W).norm(), 2.0);  // the told leader, `lead` beyond
  EXPECT_EQ(o.place_W, Vec2(5, 5));
}

TEST(EscapeGoal, ConsensusPullsAsFromItsPlaceAlone) {
  // The stand-in adds no pull to a displacement law: consensus's command is its leader terms'
  // −k_l (h − w) − k_d ḣ (defaults k_l = 0.5 1/s², k_d = 1 1/s), as from its real place with
  // its neighbours holding theirs.
  const auto law = builtin("consensus");
  Scene scene;
  Observation o = scene.observation(Vec2(1, 2), 0.4);
  o.handle.v_WH = Vec2(0.1, 0.3);
  const Vec2 w = o.handle.p_WH + Vec2(6, -2);
  DetachedNeighbor storage;
  tellDetached(o, w, 1.0, storage);
  const Vec2 expected = -0.5 * (o.handle.p_WH - w) - 1.0 * o.handle.v_WH;
  EXPECT_LT((law->control(o).value - expected).norm(), 1e-12);
}

TEST(EscapeGoal, TheOldRewriteLeftLeaderFollowerWithoutATarget) {
  // The rewrite before: a leader at rest on w, zero offset, no neighbours. l–ψ's desired
  // distance is then 0 and its bearing undefined (atan2(0, 0) − θ_L): the bearing term turns
  // the command off w. The new rewrite aims it at w (first test).
  const auto law = builtin("leader_follower");
  Scene scene;
  int away = 0;
  double worst = 0.0;  // the largest angle between the command and the way [rad]
  for (int k = 0; k < 16; ++k)
    for (const Vec2& way : {Vec2(3, 0), Vec2(-1, 4), Vec2(10, -2)}) {
    Observation o = scene.observation(Vec2(1, 2), 2.0 * M_PI * k / 16 + 0.1);
    const Vec2 w = o.handle.p_WH + way;
    o.leader.p_WVL = w;
    o.leader.v_WVL = o.leader.a_WVL = Vec2::Zero();
    o.offset_W = Vec2::Zero();
    o.place_W = w;
    o.neighbor_id = {};
    o.neighbor_p_WH = o.neighbor_v_WH = o.neighbor_offset_W = {};
    o.neighbor_distance = {};
    const Vec2 u = handleAcceleration(*law, o);
    if (u.dot(way) <= 0.0) ++away;
    worst = std::max(worst, std::acos(std::clamp(u.dot(way) / (u.norm() * way.norm()), -1.0, 1.0)));
  }
  // The bearing error is −atan2(h − w) whatever the leader's heading: B = l α2 (−φ) turns the
  // command from −A (toward w, A = −α1 l) by atan(B/|A|) = atan((α2/α1) |Δψ|), up to atan π ≈ 72°
  // with the default gains. While each speed was clipped on its own, |ω| at omega_max turned it
  // further, away from w in 14 of these 48 cases; one factor for both keeps that direction
  // (docs/model.md §3a), so none points away now, but the command is still not aimed at w.
  EXPECT_GT(worst, 0.5);
  EXPECT_LT(worst, std::atan(M_PI) + 1e-9);
  EXPECT_EQ(away, 0);
}

}  // namespace
}  // namespace formsim
