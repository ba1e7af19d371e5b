// The escape layer's opening (controller.escape.open_hold, core/escape.hpp step 6): a robot
// held by robots (its place enclosed by places closer than two protective disks) records itself
// held, every robot reads the same records at the next step and the offsets are scaled apart;
// closed loop on rings made up here, the decision itself on a hand-made snapshot in both robot
// orders, and the keys.

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/escape.hpp"
#include "scenario/error.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"
#include "tests/escape/closed_loop.hpp"

namespace formsim {
namespace {

struct RunResult {
  double final_error = 0.0;  ///< RMS of |h_i − (q_VL + o_i)| at the end, the unscaled places [m]
  double worst = 0.0;        ///< the largest |h_i − (q_VL + o_i)| at the end [m]
  int contacts = 0;
};

RunResult simulate(const std::string& yaml, const std::vector<std::string>& overrides) {
  RunResult r;
  const ClosedLoop run =
      runToEnd(yaml, overrides, [&](std::span<const ContactEvent> contacts) { r.contacts += static_cast<int>(contacts.size()); });
  r.final_error = finalPlaceError(*run.sim, &r.worst);
  return r;
}

// A ring of n places of radius `ring` round a centre place, at a leader at rest at the origin;
// the ring's robots start on their places, the centre's robot `outside` metres out on −x.
// Neighbouring ring places are 2 ring sin(π/n) apart, less than the 2.6 m a robot needs
// between two others (two protective disks of 2 (0.4 + 0.2) + 0.1 m).
std::string ringScenario(int n, double ring, double outside) {
  std::ostringstream s;
  s << "name: ring\nsim: {dt: 0.05, duration: 150}\n"
    << "controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.6, rotate_obstacle_force: false, "
       "saturation: 1.0}\n"
    << "robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 24, range: 3.0}}\n";
  std::ostringstream offsets, starts;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.5) / n;
    offsets << "[" << ring * std::cos(a) << ", " << ring * std::sin(a) << "], ";
    // Start on the place, axle behind the handle point (heading 0, L = 0.2).
    starts << "[" << ring * std::cos(a) - 0.2 << ", " << ring * std::sin(a) << ", 0], ";
  }
  s << "robots: {count: " << n + 1 << ", start: [" << starts.str() << "[" << -outside << ", 0.3, 0]]}\n"
    << "formation: {shape: offsets, offsets: [" << offsets.str() << "[0, 0]], neighbors: none}\n"
    << "leader: {position: [0, 0]}\n";
  return s.str();
}

TEST(EscapeOpen, ARobotOutsideARingReachesTheCentreOnlyWhenTheRingOpens) {
  struct Ring {
    int n;
    double radius, outside;
  };
  for (const Ring& g : {Ring{6, 2.0, 5.0}, Ring{8, 2.6, 6.0}, Ring{5, 1.6, 4.5}}) {
    const std::string yaml = ringScenario(g.n, g.radius, g.outside);
    const std::string what = std::to_string(g.n) + " places of radius " + std::to_string(g.radius);
    // Places by id throughout: the opening alone (reassignment solves this ring another way,
    // tests/escape/test_place_assignment.cpp).
    // The passing rule off too (core/crossing_rule.hpp: its ring robots make way on their own).
    const std::vector<std::string> safe = {"controller.safety.enabled=true", "controller.escape.enabled=true",
                                           "controller.escape.reassign_period=0", "controller.safety.pass_side=off"};
    std::vector<std::string> closed = safe;
    closed.push_back("controller.escape.open_hold=0");
    // Never opened: the centre's robot stays outside the ring (at least a disk away).
    EXPECT_GT(simulate(yaml, closed).worst, 1.3) << what;
    // Opened (the defaults): everyone on the unscaled places at the end, no contact.
    const RunResult open = simulate(yaml, safe);
    EXPECT_LT(open.worst, 0.1) << what;
    EXPECT_EQ(open.contacts, 0) << what;
  }
}

// 260 robots (two chunks of robots with two threads: tools/sim/simulation.cpp's kMinChunk is
// 128) from random starts onto a 20 × 13 grid 2 m apart at a leader at rest: some robots end up
// held, the records open the grid, and one thread or two give the same motion bit for bit.
TEST(EscapeOpen, TheSameMotionOnOneAndTwoThreadsWhileOpening) {
  const std::string yaml =
      "name: big\nseed: 1\nsim: {dt: 0.05, duration: 40}\n"
      "robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 16, range: 3.0}}\n"
      "robots: {count: 260, start: {random: {region: [[-22, -16], [22, 16]], min_separation: 1.6}}}\n"
      "formation: {shape: grid, spacing: 2.0, columns: 20, frame: world}\n"
      "controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.6, rotate_obstacle_force: false, "
      "saturation: 1.0, safety: {enabled: true}, escape: {enabled: true, held_delay: 1.0}}\n"
      "leader: {position: [0, 0]}\n";
  std::vector<std::vector<Vec2>> finals;
  for (const char* threads : {"sim.threads=1", "sim.threads=2"}) {
    LoadOptions lo;
    lo.overrides = {threads};
    const ScenarioSpec spec = loadScenarioString(yaml, "big.yaml", lo);
    Simulation sim(spec);
    bool opened = false;
    for (;;) {
      sim.senseAndControl();
      opened = opened || sim.escape()->scale(0) > 1.0;
      if (sim.finished()) break;
      sim.advance();
    }
    EXPECT_TRUE(opened) << threads;
    std::vector<Vec2> h;
    for (const RobotSnapshot& r : sim.snapshot()) h.push_back(r.handle.p_WH);
    finals.push_back(h);
  }
  ASSERT_EQ(finals[0].size(), finals[1].size());
  for (std::size_t i = 0; i < finals[0].size(); ++i) EXPECT_EQ(finals[0][i], finals[1][i]) << "robot " << i;
}

// ---- the decision on a hand-made snapshot --------------------------------------------------

// Six ring places of radius 2 round a centre place at a leader at rest at the origin: the ring's
// robots on their places, the centre's robot (id 6) at `centre_at`, everyone at rest.
struct Snapshot {
  std::vector<UnicycleState> state;
  std::vector<Vec2> p, v, offsets;
  SwarmView view;
  explicit Snapshot(const Vec2& centre_at) {
    for (int k = 0; k < 6; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 6.0;
      offsets.emplace_back(2.0 * std::cos(a), 2.0 * std::sin(a));
    }
    offsets.emplace_back(0.0, 0.0);
    p = offsets;
    p.back() = centre_at;
    v.assign(p.size(), Vec2::Zero());
    state.assign(p.size(), UnicycleState{});
    view = SwarmView{state, p, v, offsets};
  }
  Observation observe(int i, double t, const Vec2& leader_velocity) const {
    Observation obs;
    obs.id = i;
    obs.t = t;
    obs.dt = 0.05;
    obs.handle.p_WH = p[static_cast<std::size_t>(i)];
    obs.offset_W = offsets[static_cast<std::size_t>(i)];
    obs.place_W = obs.offset_W;
    obs.leader.v_WVL = leader_velocity;
    obs.swarm = &view;
    return obs;
  }
};

// Runs steps 0..steps−1 over every robot in the given order; the places told at the last step.
std::vector<Vec2> placesTold(EscapeLayer& layer, const Snapshot& s, const std::vector<int>& order, int steps,
                             const Vec2& leader_velocity = Vec2::Zero()) {
  std::vector<Vec2> told(s.p.size());
  for (int k = 0; k < steps; ++k) {
    layer.beginStep(k, s.offsets, leader_velocity.squaredNorm() == 0.0);  // as Simulation does, once per step
    for (int i : order) {
      Observation obs = s.observe(i, 0.05 * k, leader_velocity);
      layer.adjust(obs, k);
      told[static_cast<std::size_t>(i)] = obs.place_W;
    }
  }
  return told;
}

EscapeConfig openConfig(double held_delay) {
  EscapeConfig c;
  c.enabled = true;
  c.held_delay = held_delay;
  return c;
}

TEST(EscapeOpen, TheHeldRecordOpensEveryPlaceAtTheNextStepInAnyRobotOrder) {
  const Snapshot s(Vec2(-5.0, 0.0));
  const std::vector<int> forward = {0, 1, 2, 3, 4, 5, 6}, backward = {6, 5, 4, 3, 2, 1, 0};
  EscapeLayer a(openConfig(0.0), {}, 0.4, 7, 0.05), b(openConfig(0.0), {}, 0.4, 7, 0.05);
  // Step 0: the centre's robot is held (its line to the centre passes robot 3 at (−2, 0));
  // nobody is opened yet.
  const std::vector<Vec2> first = placesTold(a, s, forward, 1);
  EXPECT_TRUE(a.held(6, 0));
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(a.held(i, 0)) << "robot " << i;
  for (int i = 0; i < 7; ++i) EXPECT_EQ(first[static_cast<std::size_t>(i)], s.offsets[static_cast<std::size_t>(i)]);
  // Step 1: every offset scaled by (2 D + margin) / d_min = (2 × 1.3 + 0.1) / 2 = 1.35.
  const std::vector<Vec2> one = placesTold(a, s, forward, 2), two = placesTold(b, s, backward, 2);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR((one[static_cast<std::size_t>(i)] - 1.35 * s.offsets[static_cast<std::size_t>(i)]).norm(), 0.0, 1e-12)
        << "robot " << i;
    EXPECT_EQ(one[static_cast<std::size_t>(i)], two[static_cast<std::size_t>(i)]) << "robot " << i;
    EXPECT_DOUBLE_EQ(a.scale(i), 1.35);
  }
}

TEST(EscapeOpen, NoOpeningWithoutAHoldAMovingLeaderOrBeforeTheDelay) {
  const std::vector<int> order = {0, 1, 2, 3, 4, 5, 6};
  // The centre's robot on its place: nobody is held, the places stay.
  {
    const Snapshot s(Vec2(0.0, 0.0));
    EscapeLayer layer(openConfig(0.0), {}, 0.4, 7, 0.05);
    const std::vector<Vec2> told = placesTold(layer, s, order, 5);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(told[static_cast<std::size_t>(i)], s.offsets[static_cast<std::size_t>(i)]);
  }
  // The centre's robot outside the ring, but the leader moves: no record, no opening.
  {
    const Snapshot s(Vec2(-5.0, 0.0));
    EscapeLayer layer(openConfig(0.0), {}, 0.4, 7, 0.05);
    placesTold(layer, s, order, 3, Vec2(0.3, 0.0));
    EXPECT_FALSE(layer.held(6, 2));
    EXPECT_DOUBLE_EQ(layer.scale(0), 1.0);
  }
  // held_delay 1 s at dt 0.05: recorded from t = 1 s (step 20), opened at step 21.
  {
    const Snapshot s(Vec2(-5.0, 0.0));
    EscapeLayer layer(openConfig(1.0), {}, 0.4, 7, 0.05);
    placesTold(layer, s, order, 20);
    EXPECT_FALSE(layer.held(6, 19));
    EXPECT_DOUBLE_EQ(layer.scale(0), 1.0);
    placesTold(layer, s, order, 22);
    EXPECT_DOUBLE_EQ(layer.scale(0), 1.35);
  }
  // open_hold 0: never.
  {
    const Snapshot s(Vec2(-5.0, 0.0));
    EscapeConfig c = openConfig(0.0);
    c.open_hold = 0.0;
    EscapeLayer layer(c, {}, 0.4, 7, 0.05);
    placesTold(layer, s, order, 5);
    EXPECT_FALSE(layer.held(6, 4));
    EXPECT_DOUBLE_EQ(layer.scale(0), 1.0);
  }
}

// ---- the keys ------------------------------------------------------------------------------

const char* kMinimal =
    "name: m\nrobots: {count: 1, start: [[0, 0, 0]]}\nformation: {shape: offsets, offsets: [[0, 0]]}\n"
    "leader: {position: [1, 0]}\ncontroller: {type: potential}\n";

TEST(EscapeOpen, KeysAreReadAndOutOfRangeValuesNamed) {
  LoadOptions lo;
  lo.overrides = {"controller.escape={open_hold: 12, held_speed: 0.02, held_delay: 4, open_scale_max: 1.5, "
                  "yield_time: 2.5}"};
  const EscapeConfig c = loadScenarioString(kMinimal, "a.yaml", lo).controller.escape;
  EXPECT_EQ(c.open_hold, 12.0);
  EXPECT_EQ(c.held_speed, 0.02);
  EXPECT_EQ(c.held_delay, 4.0);
  EXPECT_EQ(c.open_scale_max, 1.5);
  EXPECT_EQ(c.yield_time, 2.5);
  EXPECT_EQ(loadScenarioString(kMinimal, "a.yaml", {}).controller.escape.yield_time, 3.0);
  for (const char* bad : {"controller.escape={open_hold: -1}", "controller.escape={held_speed: -0.1}",
                          "controller.escape={held_delay: -2}", "controller.escape={open_scale_max: 0.9}",
                          "controller.escape={yield_time: -1}"}) {
    LoadOptions b;
    b.overrides = {bad};
    try {
      (void)loadScenarioString(kMinimal, "a.yaml", b);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScenarioError& e) {
      const std::string key = std::string(bad).substr(19, std::string(bad).find(':') - 19);
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace formsim
