// The controller interface and the built-in laws of the literature, in closed loop against the
// ideal model: exact unicycle dynamics (rk4Step) with the commands turned into wheel inputs by
// wheelInputFor, as Simulation does, but without Box2D.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/behavior_controller.hpp"
#include "core/consensus_controller.hpp"
#include "core/controller_registry.hpp"
#include "core/leader_follower_controller.hpp"
#include "core/metrics.hpp"
#include "core/robot_model.hpp"
#include "core/unicycle_integrator.hpp"

namespace formsim {
namespace {

struct IdealRun {
  double final_error = 0, max_late_error = 0;
};

// n robots, offsets o_i and neighbour sets J_i, a leader from the origin along +x at `speed`;
// robots start at their places displaced by `start_error` and turned by 0.3 rad.
IdealRun runIdeal(const Controller& law, const std::vector<Vec2>& offsets, const std::vector<std::vector<int>>& nbrs,
                  double speed, double duration, Vec2 start_error = Vec2(-1.5, 1.0)) {
  const double dt = 0.01;
  const std::size_t n = offsets.size();
  RobotParams params;
  std::vector<UnicycleState> states(n);
  for (std::size_t i = 0; i < n; ++i) {
    states[i].theta = 0.3 * static_cast<double>(i % 3) - 0.3;
    states[i].p_WA = offsets[i] + start_error - params.handle_length * Vec2(std::cos(states[i].theta), std::sin(states[i].theta));
  }
  IdealRun out;
  const int steps = static_cast<int>(std::lround(duration / dt));
  std::vector<Vec2> p(n), v(n);
  std::vector<int> ids;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    LeaderSample leader;
    leader.p_WVL = Vec2(speed * t, 0.0);
    leader.v_WVL = Vec2(speed, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const HandleState h = handleState(states[i], params.handle_length);
      p[i] = h.p_WH;
      v[i] = h.v_WH;
    }
    const double e = formationError(p, leader.p_WVL, offsets);
    if (t > 0.8 * duration) out.max_late_error = std::max(out.max_late_error, e);
    out.final_error = e;
    if (k == steps) break;
    const SwarmView swarm{states, p, v, offsets};
    std::vector<Command> cmds(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Vec2> np, nv, no;
      std::vector<double> nd;
      for (int j : nbrs[i]) {
        np.push_back(p[static_cast<std::size_t>(j)]);
        nv.push_back(v[static_cast<std::size_t>(j)]);
        no.push_back(offsets[static_cast<std::size_t>(j)]);
        nd.push_back((offsets[static_cast<std::size_t>(j)] - offsets[i]).norm());
      }
      Observation obs;
      obs.id = static_cast<int>(i);
      obs.t = t;
      obs.dt = dt;
      obs.state = states[i];
      obs.handle = {p[i], v[i]};
      obs.params = params;
      obs.leader = leader;
      obs.offset_W = offsets[i];
      obs.place_W = leader.p_WVL + offsets[i];
      obs.neighbor_id = nbrs[i];
      obs.neighbor_p_WH = np;
      obs.neighbor_v_WH = nv;
      obs.neighbor_offset_W = no;
      obs.neighbor_distance = nd;
      obs.swarm = &swarm;
      cmds[i] = law.control(obs);  // every command from the same snapshot
    }
    for (std::size_t i = 0; i < n; ++i) states[i] = rk4Step(states[i], params, wheelInputFor(cmds[i], states[i], params, dt), dt);
  }
  return out;
}

const std::vector<Vec2> kDiamond = {{4, 0}, {0, 3}, {-4, 0}, {0, -3}, {-8, 0}, {0, 6}};
const std::vector<std::vector<int>> kRing = {{5, 1}, {0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 0}};

TEST(ControllerRegistry, HoldsTheFiveBuiltInsWithBuildableDefaults) {
  for (const char* name : {"potential", "graph", "consensus", "behavior", "leader_follower"}) {
    const ControllerInfo* info = findController(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_NE(info->build(info->defaults()), nullptr) << name;
    for (const ParamDecl& d : info->params) EXPECT_FALSE(d.doc.empty()) << name << "." << d.name;
  }
  EXPECT_EQ(findController("nope"), nullptr);
}

TEST(ControllerRegistry, RefusesADefaultOutsideItsRange) {
  ControllerInfo info = *findController("consensus");
  info.name = "bad_default";
  info.params[0].default_number = -1.0;  // k_p >= 0
  EXPECT_THROW(registerController(info), std::invalid_argument);
  EXPECT_EQ(findController("bad_default"), nullptr);
}

TEST(WheelInputFor, VelocityLoopIsFirstOrderWithItsTimeConstant) {
  RobotParams p;  // m = 1 kg, J = 0.08 kg m²
  UnicycleState s;
  s.v = 0.5;
  s.omega = -1.0;
  const WheelInput in = wheelInputFor({CommandKind::UnicycleVelocity, Vec2(1.5, 1.0)}, s, p, 0.01);
  EXPECT_DOUBLE_EQ(in.force, 1.0 * (1.5 - 0.5) / kVelocityLoopTau);
  EXPECT_DOUBLE_EQ(in.torque, 0.08 * (1.0 + 1.0) / kVelocityLoopTau);
  // A long step lengthens the time constant to 2 dt (no overshoot of the sampled loop).
  EXPECT_DOUBLE_EQ(wheelInputFor({CommandKind::UnicycleVelocity, Vec2(1.5, 1.0)}, s, p, 0.5).force, 1.0 / 1.0);
  const WheelInput direct = wheelInputFor({CommandKind::WheelInput, Vec2(3.0, -0.25)}, s, p, 0.01);
  EXPECT_EQ(direct.force, 3.0);
  EXPECT_EQ(direct.torque, -0.25);
  // handleAccelerationOf inverts eq. 2.5.
  const Vec2 u(0.3, -0.7);
  const WheelInput fl = wheelInputFor({CommandKind::HandleAcceleration, u}, s, p, 0.01);
  EXPECT_LT((handleAccelerationOf(s, p, fl) - u).norm(), 1e-12);
}

TEST(Consensus, FormsAroundAMovingLeaderOnTheIdealModel) {
  const auto law = findController("consensus")->build(findController("consensus")->defaults());
  const IdealRun r = runIdeal(*law, kDiamond, kRing, 0.4, 40.0);
  EXPECT_LT(r.final_error, 1e-4);
}

TEST(Consensus, BatchFormEqualsPerRobotForm) {
  const auto law = findController("consensus")->build(findController("consensus")->defaults());
  std::vector<Observation> obs(2);
  const std::vector<Vec2> np = {Vec2(1, 2)}, nv = {Vec2(0.1, 0)}, no = {Vec2(3, 0)};
  for (int i = 0; i < 2; ++i) {
    obs[i].id = i;
    obs[i].handle.p_WH = Vec2(i, -i);
    obs[i].neighbor_p_WH = np;
    obs[i].neighbor_v_WH = nv;
    obs[i].neighbor_offset_W = no;
  }
  std::vector<Command> out(2);
  law->controlBatch(obs, out);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(out[i].value, law->control(obs[i]).value);
}

TEST(Consensus, DisplacementTermDrivesRelativePositionsToTheOffsets) {
  ConsensusGains g;
  g.k_l = g.k_d = 0.0;
  g.k_v = 0.0;
  g.k_p = 2.0;
  g.feedforward = false;
  const ConsensusController law(g);
  const std::vector<Vec2> np = {Vec2(1, 0)}, nv = {Vec2::Zero()}, no = {Vec2(3, 0)};
  Observation o;
  o.handle.p_WH = Vec2(0, 0);
  o.neighbor_p_WH = np;
  o.neighbor_v_WH = nv;
  o.neighbor_offset_W = no;
  // h_i − h_j = (−1, 0), o_i − o_j = (−3, 0): u = −k_p ((−1) − (−3)) = −4 along x.
  EXPECT_EQ(law.control(o).value, Vec2(-4.0, 0.0));
}

TEST(Behavior, SchemasHaveBalchArkinZones) {
  EXPECT_EQ(formationMagnitude(0.01, 0.05, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(formationMagnitude(1.025, 0.05, 2.0), 0.5);
  EXPECT_EQ(formationMagnitude(3.0, 0.05, 2.0), 1.0);
  EXPECT_EQ(avoidMagnitude(2.5, 2.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(avoidMagnitude(1.25, 2.0, 0.5), 0.5);
  EXPECT_EQ(avoidMagnitude(0.2, 2.0, 0.5), 1.0);
}

TEST(Behavior, KeepsFormationWithinTheDeadZoneOnTheIdealModel) {
  const ControllerInfo& info = *findController("behavior");
  const auto law = info.build(info.defaults());
  const IdealRun r = runIdeal(*law, kDiamond, kRing, 0.4, 40.0);
  // Inside the dead zone (0.05 m) the formation schema stops pulling: each robot rests within it.
  EXPECT_LT(r.max_late_error, 0.05 + 1e-3);
  EXPECT_GT(r.final_error, 0.0);
}

TEST(LeaderFollower, AtTheDesiredPlaceItCommandsTheLeadersMotion) {
  LeaderFollowerGains g;
  UnicycleState leader;
  leader.v = 0.5;
  UnicycleState follower;
  const Vec2 r_d(-2.0, 1.0);  // 2 m behind, 1 m left, in the leader's (heading 0) frame
  const double d = 0.2;
  follower.p_WA = leader.p_WA + r_d - d * Vec2(1, 0);
  follower.v = 0.5;
  const Vec2 cmd = lpsiControl(follower, d, leader, r_d, g);
  EXPECT_NEAR(cmd.x(), 0.5, 1e-12);
  EXPECT_NEAR(cmd.y(), 0.0, 1e-12);
}

TEST(LeaderFollower, AColumnFormsBehindAMovingLeaderOnTheIdealModel) {
  const ControllerInfo& info = *findController("leader_follower");
  const auto law = info.build(info.defaults());
  // A column: robot 0 follows the virtual leader, robot i follows robot i − 1.
  const std::vector<Vec2> column = {{0, 0}, {-2, 0}, {-4, 0}, {-6, 0}};
  const std::vector<std::vector<int>> chain = {{}, {0}, {1}, {2}};
  const IdealRun r = runIdeal(*law, column, chain, 0.4, 60.0, Vec2(-1.0, 0.8));
  // The off-axis point is the handle point (d = L), where the formation error is measured.
  EXPECT_LT(r.final_error, 1e-3);
}

}  // namespace
}  // namespace formsim
