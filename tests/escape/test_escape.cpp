// The escape layer (controller.escape, core/escape.hpp; issue 14 item 2): its road map, the
// way out of traps where the thesis's law stops (closed loop, geometry made up here and
// varied), the blocked record when no way exists, and the key's validation.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/escape.hpp"
#include "core/escape_roadmap.hpp"
#include "scenario/error.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"
#include "tests/escape/closed_loop.hpp"

namespace formsim {
namespace {

Obstacle wall(std::vector<Vec2> points) {
  Obstacle o;
  o.shape = WallObstacle{std::move(points), false};
  return o;
}
Obstacle box(Vec2 center, Vec2 size) {
  Obstacle o;
  o.shape = BoxObstacle{center, size, 0.0};
  return o;
}

double pathLength(const std::vector<Vec2>& p) {
  double s = 0;
  for (std::size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
  return s;
}

// ---- road map ------------------------------------------------------------------------------

TEST(EscapeRoadMap, PathRoundAWallKeepsTheClearanceAndIsNearlyShortest) {
  // A wall from (0, -L) to (0, L): the shortest way from (-3, 0) to (3, 0) keeping c goes
  // round an end: at least 2 √(9 + L²) (through the end itself), at most that plus the
  // rounding of the N-gon (c / cos(π/N) around the end) on both sides.
  for (double L : {2.0, 5.0, 9.0}) {
    const double c = 0.5;
    const EscapeRoadMap map({wall({{0, -L}, {0, L}})}, c, 12);
    const auto path = map.path({-3, 0}, {3, 0});
    ASSERT_TRUE(path) << L;
    EXPECT_EQ(path->front(), Vec2(-3, 0));
    EXPECT_EQ(path->back(), Vec2(3, 0));
    const double through_end = 2 * std::sqrt(9 + L * L);
    EXPECT_GE(pathLength(*path), through_end);
    EXPECT_LE(pathLength(*path), 2 * std::sqrt(9 + (L + 2 * c) * (L + 2 * c)));
    // Every vertex keeps c from the wall (up to the N-gon's circumscription: never less).
    for (const Vec2& p : *path) {
      const Vec2 q = closestPointOnSegment({0, -L}, {0, L}, p);
      EXPECT_GE((p - q).norm(), c - 1e-9) << p.transpose();
    }
    EXPECT_FALSE(map.visible({-3, 0}, {3, 0}));
    EXPECT_TRUE(map.visible({-3, L + 1}, {3, L + 1}));
  }
}

TEST(EscapeRoadMap, AGapNarrowerThanTwiceTheClearanceHasNoPath) {
  // Two boxes leave a gap of width w at x = 0 in an otherwise closed line (a closed wall
  // round the whole arena keeps anything from going round).
  for (double w : {0.6, 0.9}) {
    std::vector<Obstacle> obstacles = {box({0, 10 + w / 2}, {0.4, 20}), box({0, -10 - w / 2}, {0.4, 20})};
    Obstacle arena;
    arena.shape = WallObstacle{{{-15, -20}, {15, -20}, {15, 20}, {-15, 20}}, true};
    obstacles.push_back(arena);
    EXPECT_FALSE(EscapeRoadMap(obstacles, 0.5, 12).path({-5, 0}, {5, 0})) << w;  // 2c = 1.0 > w
    EXPECT_TRUE(EscapeRoadMap(obstacles, 0.25, 12).path({-5, 0}, {5, 0})) << w;  // 2c = 0.5 < w
  }
}

TEST(EscapeRoadMap, PushOutLeavesEveryHullOnTheNearSide) {
  const EscapeRoadMap map({wall({{0, -5}, {0, 5}})}, 0.5, 12);
  const Vec2 p = map.pushOut({-0.2, 1.0});
  EXPECT_TRUE(map.isFree(p));
  EXPECT_LT(p.x(), -0.49);  // out on the side it came from, not through the wall
  EXPECT_EQ(map.pushOut({-3, 0}), Vec2(-3, 0));
}

// ---- closed loop -------------------------------------------------------------------------

struct RunResult {
  double final_error = 0;  ///< RMS ‖h_i − place_i‖ at the end [m]
  int robot_obstacle = 0;
  bool blocked_out = false;
  std::vector<int> blocked;
  double end_time = 0;
};

RunResult simulate(const std::string& yaml, const std::vector<std::string>& overrides) {
  RunResult r;
  const ClosedLoop run = runToEnd(yaml, overrides, [&](std::span<const ContactEvent> contacts) {
    for (const ContactEvent& e : contacts) r.robot_obstacle += e.kind == ContactKind::RobotObstacle ? 1 : 0;
  });
  const Simulation& sim = *run.sim;
  r.final_error = finalPlaceError(sim);
  r.blocked_out = sim.blockedOut();
  if (sim.escape())
    for (const BlockedRobot& b : sim.escape()->blocked()) r.blocked.push_back(b.id);
  r.end_time = sim.time();
  return r;
}

std::string robotsYaml(const std::vector<Vec2>& starts, double heading) {
  std::ostringstream s;
  s << "robots:\n  count: " << starts.size() << "\n  start: [";
  for (std::size_t k = 0; k < starts.size(); ++k)
    s << (k ? ", " : "") << "[" << starts[k].x() << ", " << starts[k].y() << ", " << heading << "]";
  s << "]\n";
  return s.str();
}

// The thesis's potential law with gains that make a free robot settle in well under a minute.
const char* kLaw =
    "controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.6, rotate_obstacle_force: false, "
    "saturation: 1.0}\n"
    "robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 24, range: 3.0}}\n";

// A U-shaped cup (a wall of three sides, open away from the goal) of depth D and width W with
// one robot inside near its bottom and its place beyond the bottom, at a fixed leader.
std::string cupScenario(double depth, double width, double beyond) {
  std::ostringstream s;
  s << "name: cup\nsim: {dt: 0.05, duration: 150}\n" << kLaw
    << robotsYaml({{-0.9, 0.3 * width / 2}}, 0.0)
    << "formation: {shape: offsets, offsets: [[0, 0]], neighbors: none}\n"
    << "leader: {position: [" << beyond << ", 0]}\n"
    << "obstacles:\n  - wall: {points: [[" << -depth << ", " << width / 2 << "], [0, " << width / 2 << "], [0, "
    << -width / 2 << "], [" << -depth << ", " << -width / 2 << "]]}\n";
  return s.str();
}

TEST(EscapeClosedLoop, OutOfUCupsWhereThePlainLawStops) {
  struct Cup {
    double depth, width, beyond;
  };
  for (const Cup& c : {Cup{4.0, 5.0, 5.0}, Cup{6.5, 3.2, 3.0}, Cup{3.0, 8.0, 8.0}}) {
    const std::string yaml = cupScenario(c.depth, c.width, c.beyond);
    const RunResult plain = simulate(yaml, {});
    // Held at the bottom: its place is beyond a wall at least `beyond` away.
    EXPECT_GT(plain.final_error, c.beyond * 0.8) << "depth " << c.depth << " width " << c.width;
    const RunResult out = simulate(yaml, {"controller.escape.enabled=true"});
    EXPECT_LT(out.final_error, 0.1) << "depth " << c.depth << " width " << c.width;
    EXPECT_EQ(out.robot_obstacle, 0);
    EXPECT_FALSE(out.blocked_out);
    EXPECT_TRUE(out.blocked.empty());
  }
}

// Three robots behind a wall of length L, their places beyond it (a moving leader).
std::string wallScenario(double length, double offset_y) {
  std::ostringstream s;
  s << "name: wall\nsim: {dt: 0.05, duration: 200}\n" << kLaw
    << robotsYaml({{-2.0, -3.0 + offset_y}, {0.0, -2.5 + offset_y}, {2.0, -3.0 + offset_y}}, 1.2)
    << "formation: {shape: line, spacing: 2.0}\n"
    << "leader: {path: [[0, 4], [0, 10]], speed: 0.3}\n"
    << "obstacles:\n  - wall: {points: [[" << -length / 2 << ", 0], [" << length / 2 << ", 0]]}\n";
  return s.str();
}

TEST(EscapeClosedLoop, PastLongWallsWhereThePlainLawStops) {
  for (const auto& [length, dy] : std::vector<std::pair<double, double>>{{12.0, 0.0}, {20.0, -1.0}, {8.0, 0.5}}) {
    const std::string yaml = wallScenario(length, dy);
    const RunResult plain = simulate(yaml, {});
    EXPECT_GT(plain.final_error, 5.0) << "wall " << length;
    const RunResult out = simulate(yaml, {"controller.escape.enabled=true"});
    EXPECT_LT(out.final_error, 0.1) << "wall " << length;
    EXPECT_EQ(out.robot_obstacle, 0) << "wall " << length;
  }
}

TEST(EscapeClosedLoop, AGapNarrowerThanARobotBlocksExactlyTheRobotsBehindIt) {
  // A wall across the arena with a gap of 0.6 m (a robot is 0.8 m across); the leader sits
  // beyond it. Robots 0 and 2 start beyond the wall (they reach their places), 1 and 3 before
  // it: those two, and only those, are blocked, and the run ends blocked_timeout after.
  std::ostringstream s;
  s << "name: gap\nsim: {dt: 0.05, duration: 300}\n" << kLaw
    << robotsYaml({{4.0, 1.0}, {-4.0, 1.0}, {4.0, -1.0}, {-4.0, -1.0}}, 0.0)
    << "formation: {shape: offsets, offsets: [[0, 1.5], [0, -1.5], [1.5, 0], [-1.5, 0]], neighbors: none}\n"
    << "leader: {position: [6, 0]}\n"
    << "obstacles:\n"
    << "  - box: {center: [0, 10.3], size: [0.4, 20]}\n"
    << "  - box: {center: [0, -10.3], size: [0.4, 20]}\n"
    << "  - wall: {points: [[-12, -21], [12, -21], [12, 21], [-12, 21]], closed: true}\n";
  const RunResult r = simulate(s.str(), {"controller.escape={enabled: true, blocked_timeout: 15}"});
  EXPECT_TRUE(r.blocked_out);
  EXPECT_EQ(r.blocked, (std::vector<int>{1, 3}));
  EXPECT_NEAR(r.end_time, 15.0, 0.051);  // blocked from the first step, timeout 15 s
  EXPECT_EQ(r.robot_obstacle, 0);
}

// ---- settling (settle_radius) -------------------------------------------------------------

// One robot whose place is `d` from a long wall, at a fixed leader, started 4 m out on the
// free side: the line to its place is free, so the layer is Direct all the way.
std::string wallSideScenario(double d) {
  std::ostringstream s;
  s << "name: side\nsim: {dt: 0.05, duration: 120}\n" << kLaw << robotsYaml({{-4.0, 4.0}}, 0.0)
    << "formation: {shape: offsets, offsets: [[0, 0]], neighbors: none}\n"
    << "leader: {position: [0, " << d << "]}\n"
    << "obstacles:\n  - wall: {points: [[-10, 0], [10, 0]]}\n";
  return s.str();
}

TEST(EscapeSettle, APlaceNearAWallIsHeldOnlyWhenTheFreeLineHidesTheWall) {
  // The law's obstacle term k_ob / d pushes a robot off a place within its sensing range (3 m
  // from the axle) until the place's pull k_vl e balances it: e ≈ k_ob Σ 1/d / k_vl, tens of
  // centimetres here. With settle_radius the law near its free goal (the leader stopped) sees no obstacle points,
  // so it settles on the place; the safety layer still keeps the chassis off the wall.
  for (double d : {1.0, 1.6, 2.3}) {
    const std::string yaml = wallSideScenario(d);
    const RunResult biased = simulate(yaml, {"controller.safety.enabled=true", "controller.escape.enabled=true"});
    EXPECT_GT(biased.final_error, 0.1) << "place " << d << " m from the wall";
    const RunResult settled = simulate(
        yaml, {"controller.safety.enabled=true", "controller.escape={enabled: true, settle_radius: 2}"});
    EXPECT_LT(settled.final_error, 0.01) << "place " << d << " m from the wall";
    EXPECT_EQ(settled.robot_obstacle, 0) << "place " << d << " m from the wall";
  }
}

Observation observationAt(const Vec2& h, const Vec2& place, const std::vector<Vec2>& points) {
  Observation obs;
  obs.id = 0;
  obs.dt = 0.05;
  obs.handle.p_WH = h;
  obs.place_W = place;
  obs.leader.p_WVL = place;
  obs.obstacle_points_W = points;
  return obs;
}

TEST(EscapeSettle, HidesObstaclePointsOnlyOnAFreeLineWithinTheRadiusOfAStoppedLeader) {
  EscapeConfig config;
  config.enabled = true;
  config.settle_radius = 2.0;
  const std::vector<Obstacle> obstacles = {wall({{-10, 0}, {10, 0}}), wall({{5, 2}, {5, 8}})};
  const std::vector<Vec2> points = {{0, 0}, {1, 0}};
  EscapeLayer layer(config, obstacles, 0.4, 1, 0.05);
  // Free line, goal 1.5 m away: hidden.
  Observation near = observationAt({-1.5, 2}, {0, 2}, points);
  layer.adjust(near, 0);
  EXPECT_EQ(layer.mode(0), EscapeMode::Direct);
  EXPECT_TRUE(near.obstacle_points_W.empty());
  // Free line, goal 2.5 m away: kept.
  Observation far = observationAt({-2.5, 2}, {0, 2}, points);
  layer.adjust(far, 1);
  EXPECT_EQ(far.obstacle_points_W.size(), 2U);
  // Goal 1.8 m away behind the wall x = 5: a detour, kept.
  Observation behind = observationAt({4.1, 5}, {5.9, 5}, points);
  layer.adjust(behind, 2);
  EXPECT_EQ(layer.mode(0), EscapeMode::Detour);
  EXPECT_EQ(behind.obstacle_points_W.size(), 2U);
  // A moving leader: the places still move, the law keeps its obstacle term.
  Observation moving = observationAt({-1.5, 2}, {0, 2}, points);
  moving.leader.v_WVL = Vec2(0.3, 0.0);
  layer.adjust(moving, 3);
  EXPECT_EQ(layer.mode(0), EscapeMode::Direct);
  EXPECT_EQ(moving.obstacle_points_W.size(), 2U);
  // settle_radius 0 (the default) never hides them.
  EscapeLayer off(EscapeConfig{.enabled = true}, obstacles, 0.4, 1, 0.05);
  Observation plain = observationAt({-1.5, 2}, {0, 2}, points);
  off.adjust(plain, 0);
  EXPECT_EQ(plain.obstacle_points_W.size(), 2U);
}

// ---- the key ------------------------------------------------------------------------------

const char* kMinimal =
    "name: m\nrobots: {count: 1, start: [[0, 0, 0]]}\nformation: {shape: offsets, offsets: [[0, 0]]}\n"
    "leader: {position: [1, 0]}\n";

TEST(EscapeKey, DefaultsOffAndReadsEveryParameter) {
  const std::string base = std::string(kMinimal) + "controller: {type: potential}\n";
  EXPECT_FALSE(loadScenarioString(base, "a.yaml").controller.escape.enabled);
  LoadOptions lo;
  lo.overrides = {
      "controller.escape={margin: 0.2, lookahead: 2, replan_period: 0.5, blocked_timeout: 7, circle_segments: 16, "
      "settle_radius: 1.5}"};
  const EscapeConfig c = loadScenarioString(base, "a.yaml", lo).controller.escape;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.margin, 0.2);
  EXPECT_EQ(c.lookahead, 2.0);
  EXPECT_EQ(c.replan_period, 0.5);
  EXPECT_EQ(c.blocked_timeout, 7.0);
  EXPECT_EQ(c.circle_segments, 16);
  EXPECT_EQ(c.settle_radius, 1.5);
  EXPECT_EQ(EscapeConfig{}.settle_radius, 0.0);  // off unless asked for
}

TEST(EscapeKey, ErrorsNameFileLineAndKey) {
  const std::string text = std::string(kMinimal) + "controller:\n  type: potential\n  escape: {margin: -1}\n";
  try {
    loadScenarioString(text, "bad.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:7:"), std::string::npos) << what;
    EXPECT_NE(what.find("margin"), std::string::npos) << what;
  }
  const std::string circles = std::string(kMinimal) + "controller:\n  type: potential\n  escape: {circle_segments: 4}\n";
  EXPECT_THROW(loadScenarioString(circles, "bad.yaml"), ScenarioError);
  const std::string settle = std::string(kMinimal) + "controller:\n  type: potential\n  escape: {settle_radius: -1}\n";
  EXPECT_THROW(loadScenarioString(settle, "bad.yaml"), ScenarioError);
  const std::string unknown = std::string(kMinimal) + "controller:\n  type: potential\n  escape: {lookahaed: 1}\n";
  EXPECT_THROW(loadScenarioString(unknown, "bad.yaml"), ScenarioError);
}

TEST(EscapeKey, AGraphLawHasNoPlacesToEscapeTo) {
  const std::string text =
      "name: g\nrobots: {count: 3, start: [[0, 0, 0], [2, 0, 0], [0, 2, 0]]}\n"
      "formation: {shape: triangle, spacing: 2}\nleader: {position: [0, 0]}\n"
      "controller:\n  type: graph\n  escape: {enabled: true}\n";
  try {
    loadScenarioString(text, "g.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("steers each robot to a place"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace formsim
