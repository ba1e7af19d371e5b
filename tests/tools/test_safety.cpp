// The safety layer in closed loop (controller.safety, docs/safety.md): laws that drive robots
// into each other and into obstacles collide without it and touch nothing with it, at several
// step lengths, robot counts and geometries; phase 2b's results do not depend on the thread
// count or on the robots' order; the scenario keys are validated.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "scenario/error.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

using namespace formsim;

namespace {

constexpr double kRadius = 0.4, kMargin = 0.1;

struct Outcome {
  int robot_contacts = 0, obstacle_contacts = 0;
  double min_robot_gap = std::numeric_limits<double>::infinity();     ///< chassis to chassis [m]
  double min_obstacle_gap = std::numeric_limits<double>::infinity();  ///< chassis to surface [m]
  std::int64_t active = 0, infeasible = 0;
};

// Runs the spec to its end, measuring every step's exact gaps (all pairs: small counts only).
Outcome runAndMeasure(const ScenarioSpec& spec) {
  Simulation sim(spec);
  Outcome o;
  while (!sim.finished()) {
    sim.senseAndControl();
    const auto p = sim.axlePositions();
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) o.min_robot_gap = std::min(o.min_robot_gap, (p[i] - p[j]).norm() - 2 * kRadius);
      for (const Obstacle& ob : spec.obstacles) o.min_obstacle_gap = std::min(o.min_obstacle_gap, signedDistance(ob, p[i]) - kRadius);
    }
    sim.advance();
    for (const ContactEvent& e : sim.newContacts()) (e.kind == ContactKind::RobotRobot ? o.robot_contacts : o.obstacle_contacts)++;
  }
  o.active = sim.safetyStats().active_robot_steps;
  o.infeasible = sim.safetyStats().infeasible_robot_steps;
  return o;
}

std::string point(const Vec2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << p.x() << ", " << p.y() << "]";
  return s.str();
}

// A scenario whose law (consensus, leader tracking only: no neighbour terms) sends robot i
// from starts[i] to places[i] around a leader standing at the origin; nothing in the law keeps
// robots apart or away from obstacles.
std::string scenario(const std::vector<Vec2>& starts, const std::vector<double>& headings, const std::vector<Vec2>& places,
                     double dt, double duration, const std::string& obstacles, bool safety, const std::string& extra = "") {
  std::ostringstream y;
  y << "name: safety_test\nsim: {dt: " << dt << ", duration: " << duration << "}\n";
  y << "robot: {radius: " << kRadius << ", handle_length: 0.2, sensor: {rays: 32, range: 3.0}}\n";
  y << "robots:\n  count: " << starts.size() << "\n  start:\n";
  for (std::size_t i = 0; i < starts.size(); ++i)
    y << "    - {x: " << starts[i].x() << ", y: " << starts[i].y() << ", theta: " << headings[i] << "}\n";
  y << "formation:\n  shape: offsets\n  neighbors: none\n  offsets:\n";
  for (const Vec2& o : places) y << "    - " << point(o) << "\n";
  y << "controller: {type: consensus, k_p: 0, k_v: 0, k_l: 0.4, k_d: 0.9, saturation: 2.0, safety: {enabled: "
    << (safety ? "true" : "false") << ", margin: " << kMargin << extra << "}}\n";
  y << "leader: {position: [0, 0]}\n";
  if (!obstacles.empty()) y << "obstacles:\n" << obstacles;
  return y.str();
}

ScenarioSpec load(const std::string& yaml) { return loadScenarioString(yaml, "safety_test.yaml"); }

void expectSafe(const Outcome& o, const std::string& what) {
  EXPECT_EQ(o.robot_contacts, 0) << what;
  EXPECT_EQ(o.obstacle_contacts, 0) << what;
  // The guarantee is for the chassis to stay `margin` away; sampling leaves a little less at
  // most (the barrier is exact per step along the line of the step's start).
  EXPECT_GT(o.min_robot_gap, 0.5 * kMargin) << what;
  EXPECT_GT(o.min_obstacle_gap, 0.5 * kMargin) << what;
}

// Robots on a circle, each sent to the antipodal point: every path crosses the centre.
void antipodal(int n, double radius, std::vector<Vec2>& starts, std::vector<double>& headings, std::vector<Vec2>& places,
               double twist) {
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    starts.push_back(radius * Vec2(std::cos(phi), std::sin(phi)));
    headings.push_back(phi + M_PI + twist);  // facing (about) the centre
    places.push_back(-starts.back() + Vec2(0.3 * std::sin(3.0 * phi), 0.0));
  }
}

struct Layout {
  std::vector<Vec2> starts, places;
  std::vector<double> headings;
};

// side × side robots: starts on a grid `gap` apart from (origin, origin), places on a grid
// `place_gap` apart from (place_origin, place_origin), robot k (row-major) heading k·turn.
Layout grid(int side, double gap, double origin, double place_gap, double place_origin, double turn) {
  Layout l;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      l.starts.push_back(Vec2(gap * c + origin, gap * r + origin));
      l.places.push_back(Vec2(place_gap * c + place_origin, place_gap * r + place_origin));
      l.headings.push_back(turn * (r * side + c));
    }
  return l;
}

}  // namespace

TEST(SafetyLayer, HeadOnPairCollidesWithoutAndNeverTouchesWith) {
  for (double dt : {0.01, 0.05, 0.1}) {
    for (double lateral : {0.0, 0.15}) {
      const std::vector<Vec2> starts{Vec2(-5, 0), Vec2(5, lateral)};
      const std::vector<Vec2> places{Vec2(5, lateral), Vec2(-5, 0)};
      const std::vector<double> headings{0.0, M_PI};
      const std::string what = "dt " + std::to_string(dt) + " lateral " + std::to_string(lateral);
      const Outcome off = runAndMeasure(load(scenario(starts, headings, places, dt, 30, "", false)));
      EXPECT_GT(off.robot_contacts, 0) << what;  // the law alone drives them into each other
      const Outcome on = runAndMeasure(load(scenario(starts, headings, places, dt, 30, "", true)));
      expectSafe(on, what);
      EXPECT_GT(on.active, 0) << what;
    }
  }
}

TEST(SafetyLayer, AntipodalSwapsOfManyRobots) {
  struct Case {
    int n;
    double radius, dt;
  };
  for (const Case& c : {Case{6, 5.0, 0.02}, Case{10, 7.0, 0.05}, Case{16, 9.0, 0.1}}) {
    std::vector<Vec2> starts, places;
    std::vector<double> headings;
    antipodal(c.n, c.radius, starts, headings, places, 0.2);
    const std::string what = std::to_string(c.n) + " robots, dt " + std::to_string(c.dt);
    const Outcome off = runAndMeasure(load(scenario(starts, headings, places, c.dt, 40, "", false)));
    EXPECT_GT(off.robot_contacts, 0) << what;
    const Outcome on = runAndMeasure(load(scenario(starts, headings, places, c.dt, 40, "", true)));
    expectSafe(on, what);
  }
}

TEST(SafetyLayer, RobotsDrivenAtObstacles) {
  // A wall, a slanted box, a tree and a wedge-shaped polygon between the robots and their places.
  const std::string obstacles =
      "  - {wall: {points: [[0, -4], [0.5, 4]]}}\n"
      "  - {box: {center: [3, 7], size: [1.0, 3.0], angle_deg: 30}}\n"
      "  - {circle: {center: [-1, -7], radius: 0.6}}\n"
      "  - {polygon: {points: [[0, 10], [1.5, 11], [0, 12]]}}\n";
  const std::vector<Vec2> starts{Vec2(-4, 0), Vec2(-4, 2.5), Vec2(-4, -2.5), Vec2(0, 7), Vec2(-4, -7), Vec2(4, 11)};
  const std::vector<Vec2> places{Vec2(6, 0.5), Vec2(6, 3), Vec2(6, -2.5), Vec2(6, 7), Vec2(2, -7), Vec2(-4, 11)};
  const std::vector<double> headings{0.0, 0.1, -0.1, 0.0, 0.0, M_PI};
  for (double dt : {0.01, 0.05, 0.1}) {
    const std::string what = "dt " + std::to_string(dt);
    const Outcome off = runAndMeasure(load(scenario(starts, headings, places, dt, 30, obstacles, false)));
    EXPECT_GT(off.obstacle_contacts, 3) << what;
    const Outcome on = runAndMeasure(load(scenario(starts, headings, places, dt, 30, obstacles, true)));
    expectSafe(on, what);
    // The same with noisy rays (σ = 1 cm): the margin absorbs it.
    const std::string noisy = std::string(scenario(starts, headings, places, dt, 30, obstacles, true));
    std::string with_noise = noisy;
    with_noise.replace(with_noise.find("range: 3.0}"), 11, "range: 3.0, noise: 0.01}");
    expectSafe(runAndMeasure(load(with_noise)), what + " noisy");
  }
}

TEST(SafetyLayer, RobotsPushedTogetherByTheirLaw) {
  // A 5 × 5 grid 2 m apart whose places are a grid 0.5 m apart: the law packs the chassis
  // (0.8 m wide) into each other; the layer keeps them `margin` apart instead.
  const auto [starts, places, headings] = grid(5, 2.0, -4, 0.5, -1, 0.3);
  for (double dt : {0.02, 0.1}) {
    const std::string what = "dt " + std::to_string(dt);
    const Outcome off = runAndMeasure(load(scenario(starts, headings, places, dt, 20, "", false)));
    EXPECT_GT(off.robot_contacts, 10) << what;
    const Outcome on = runAndMeasure(load(scenario(starts, headings, places, dt, 20, "", true)));
    expectSafe(on, what);
  }
}

TEST(SafetyLayer, SameBytesForAnyThreadCount) {
  // 400 robots (four chunks of 100 at four threads) pushed together, with obstacles.
  const auto [starts, places, headings] = grid(20, 2.0, -19, 1.1, -10, 0.7);
  const std::string obstacles = "  - {circle: {center: [0, 0], radius: 0.8}}\n  - {wall: {points: [[-25, 21], [25, 21]]}}\n";
  const std::string yaml = scenario(starts, headings, places, 0.05, 3, obstacles, true);
  std::vector<std::vector<UnicycleState>> runs;
  for (int threads : {1, 2, 4}) {
    ScenarioSpec spec = load(yaml);
    spec.sim.threads = threads;
    Simulation sim(spec);
    std::vector<UnicycleState> all;
    while (!sim.finished()) {
      sim.senseAndControl();
      for (const RobotSnapshot& s : sim.snapshot()) all.push_back(s.state);
      sim.advance();
    }
    EXPECT_GT(sim.safetyStats().active_robot_steps, 0);
    runs.push_back(all);
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].size(), runs[0].size());
    for (std::size_t k = 0; k < runs[0].size(); ++k) {
      ASSERT_EQ(runs[r][k].p_WA, runs[0][k].p_WA) << "entry " << k;
      ASSERT_EQ(runs[r][k].theta, runs[0][k].theta) << "entry " << k;
    }
  }
}

TEST(SafetyLayer, ResultsDoNotDependOnRobotOrder) {
  // The same robots numbered in reverse: each robot's motion is the same (to rounding: the
  // constraints reach the QP in another order). Starts and places are irregular, so the run
  // is not balanced on a symmetric deadlock where rounding would decide.
  std::vector<Vec2> starts, places;
  std::vector<double> headings;
  antipodal(9, 6.0, starts, headings, places, 0.35);
  for (std::size_t k = 0; k < starts.size(); ++k) starts[k] += Vec2(0.2 * std::cos(3.1 * k), 0.2 * std::sin(1.7 * k));
  const std::vector<Vec2> rs(starts.rbegin(), starts.rend()), rp(places.rbegin(), places.rend());
  const std::vector<double> rh(headings.rbegin(), headings.rend());
  // Over 1 s: later, rounding differences of the QP (constraints in another order) grow where
  // a robot sits on a constraint's boundary (docs/safety.md §4).
  // Simulation keeps a reference to its spec: the specs must outlive it.
  const ScenarioSpec spec_a = load(scenario(starts, headings, places, 0.05, 1, "", true));
  const ScenarioSpec spec_b = load(scenario(rs, rh, rp, 0.05, 1, "", true));
  Simulation a(spec_a);
  Simulation b(spec_b);
  const std::size_t n = starts.size();
  double worst = 0;
  while (!a.finished()) {
    a.senseAndControl();
    b.senseAndControl();
    for (std::size_t i = 0; i < n; ++i) {
      worst = std::max(worst, (a.snapshot()[i].state.p_WA - b.snapshot()[n - 1 - i].state.p_WA).norm());
      EXPECT_EQ(a.snapshot()[i].safety_active, b.snapshot()[n - 1 - i].safety_active);
    }
    a.advance();
    b.advance();
  }
  EXPECT_GT(a.safetyStats().active_robot_steps, 0);
  EXPECT_EQ(a.safetyStats().active_robot_steps, b.safetyStats().active_robot_steps);
  EXPECT_LT(worst, 1e-6);
}

TEST(SafetyLayer, OffChangesNothing) {
  // enabled: false (with other keys) gives the same motion as no safety key at all, and warns.
  std::vector<Vec2> starts, places;
  std::vector<double> headings;
  antipodal(6, 5.0, starts, headings, places, 0.2);
  const std::string with = scenario(starts, headings, places, 0.05, 5, "", false);
  std::string without = with;
  without.replace(without.find(", safety: {"), without.find("}}\n", without.find(", safety: {")) + 1 - without.find(", safety: {"), "");
  const ScenarioSpec s1 = load(with), s2 = load(without);
  EXPECT_FALSE(s1.controller.safety.enabled);
  EXPECT_EQ(s1.warnings.size(), 1u);
  Simulation a(s1), b(s2);
  while (!a.finished()) {
    a.advance();
    b.advance();
  }
  for (std::size_t i = 0; i < starts.size(); ++i) EXPECT_EQ(a.snapshot()[i].state.p_WA, b.snapshot()[i].state.p_WA);
  EXPECT_EQ(a.safetyStats().active_robot_steps, 0);
}

TEST(SafetyLayer, KeysAreValidatedWithPositions) {
  const std::string base =
      "name: t\nrobots: {count: 2, start: [[0, 0, 0], [3, 0, 0]]}\nformation: {shape: line, spacing: 3}\n"
      "leader: {position: [0, 0]}\ncontroller:\n  type: potential\n  safety: ";
  auto error = [&](const std::string& safety) -> std::string {
    try {
      load(base + safety + "\n");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("{enabled: true, margin: -0.1}").find("safety_test.yaml:7:"), std::string::npos);
  EXPECT_NE(error("{enabled: true, margin: -0.1}").find("controller.safety.margin"), std::string::npos);
  EXPECT_NE(error("{enabled: true, decel: 0}").find("controller.safety.decel"), std::string::npos);
  EXPECT_NE(error("{enabled: true, margn: 0.1}").find("did you mean 'margin'"), std::string::npos);
  EXPECT_NE(error("{enabled: true, range: 1.2}").find("expected range > 2 (radius + handle_length) + margin = 1.3 m"),
            std::string::npos);
  EXPECT_NE(error("yes").find("controller.safety"), std::string::npos);
  // horizon needs a sensor that sees beyond the protective disk.
  const std::string short_sensor =
      "name: t\nrobot: {sensor: {range: 0.9}}\nrobots: {count: 1, start: [[0, 0, 0]]}\nformation: {shape: offsets, "
      "offsets: [[0, 0]]}\nleader: {position: [0, 0]}\ncontroller: {type: potential, safety: {enabled: true}}\n";
  try {
    load(short_sensor);
    ADD_FAILURE() << "a 0.9 m sensor with horizon on was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.sensor.range > 2 handle_length + radius + margin = 0.9 m"), std::string::npos)
        << e.what();
  }
  // Accepted: the values land in the spec; a decel beyond the motors warns.
  const ScenarioSpec ok = load(
      "name: t\nrobot: {max_force: 0.5}\nrobots: {count: 2, start: [[0, 0, 0], [3, 0, 0]]}\nformation: {shape: line, "
      "spacing: 3}\nleader: {position: [0, 0]}\ncontroller: {type: graph, safety: {enabled: true, margin: 0.2, range: 5, "
      "decel: 0.8, horizon: false}}\n");
  EXPECT_TRUE(ok.controller.safety.enabled);
  EXPECT_EQ(ok.controller.safety.margin, 0.2);
  EXPECT_EQ(ok.controller.safety.range, 5.0);
  EXPECT_EQ(ok.controller.safety.decel, 0.8);
  EXPECT_FALSE(ok.controller.safety.horizon);
  EXPECT_TRUE(std::any_of(ok.warnings.begin(), ok.warnings.end(), [](const std::string& w) {
    return w.find("controller.safety.decel: decel 0.8 m/s^2 exceeds what the motors give") != std::string::npos;
  }));
}
