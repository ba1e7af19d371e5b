// Scenario loader: values as given, defaults, unit conversions, --set overrides, seeded
// random starts, rigidity warnings, and one malformed file per rule (tests/scenarios_bad).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "core/shapes.hpp"
#include "os/printable.hpp"
#include "scenario/loader.hpp"
#include "tests/common/files.hpp"

namespace formsim {
namespace {

// The gains of a loaded thesis law (the spec holds the law built from them).
const PotentialGains& potentialGains(const ScenarioSpec& s) {
  return dynamic_cast<const PotentialFieldController&>(*s.controller.law).gains();
}
const GraphGains& graphGains(const ScenarioSpec& s) {
  return dynamic_cast<const FormationGraphController&>(*s.controller.law).gains();
}


namespace fs = std::filesystem;

const fs::path kDataDir = FORMSIM_TEST_DATA_DIR;
constexpr double kPi = std::numbers::pi;

// A small valid scenario that tests vary with --set overrides.
const char* const kBase = R"(name: base
robots:
  count: 6
  start:
    - [-10, -5, 0]
    - [-10, 0, 0.5]
    - [-10, 5, 0]
    - [-15, -5, 0]
    - {x: -15, y: 0, theta_deg: 90}
    - [-15, 5, 0]
formation:
  shape: diamond
  spacing: 3
controller:
  type: potential
  k_vl: 0.1
leader:
  path: [[0, 0], [20, 0]]
  speed: 0.5
)";

ScenarioSpec loadBase(std::vector<std::string> overrides = {}) {
  LoadOptions options;
  options.overrides = std::move(overrides);
  return loadScenarioString(kBase, "base.yaml", options);
}

// The message of the ScenarioError that loading throws ("" if none is thrown).
std::string errorOf(const std::string& yaml, std::vector<std::string> overrides = {}) {
  try {
    LoadOptions options;
    options.overrides = std::move(overrides);
    loadScenarioString(yaml, "t.yaml", options);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string baseErrorOf(std::vector<std::string> overrides) { return errorOf(kBase, std::move(overrides)); }

// ----------------------------------------------------------------------- valid files

TEST(ScenarioLoader, FullScenarioLoadsEveryValueAsGiven) {
  const std::string path = (kDataDir / "scenarios_good" / "full.yaml").string();
  const ScenarioSpec s = loadScenarioFile(path);
  EXPECT_EQ(s.name, "passage_full");
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.sim.dt, 0.02);
  EXPECT_DOUBLE_EQ(s.sim.duration, 90.0);
  EXPECT_EQ(s.sim.velocity_iterations, 10);
  EXPECT_EQ(s.sim.position_iterations, 4);

  EXPECT_DOUBLE_EQ(s.robot.params.radius, 0.35);
  EXPECT_DOUBLE_EQ(s.robot.params.mass, 2.0);
  EXPECT_DOUBLE_EQ(s.robot.params.handle_length, 0.25);
  EXPECT_DOUBLE_EQ(s.robot.params.inertia, 0.5 * 2.0 * 0.35 * 0.35);  // uniform disk
  EXPECT_EQ(s.robot.chassis, ChassisShape::Disk);
  EXPECT_DOUBLE_EQ(s.robot.max_force, 500.0);
  EXPECT_DOUBLE_EQ(s.robot.max_torque, 250.0);
  EXPECT_DOUBLE_EQ(s.robot.max_lateral_impulse, 50.0);
  EXPECT_EQ(s.robot.sensor.rays, 32);
  EXPECT_DOUBLE_EQ(s.robot.sensor.range, 4.0);
  EXPECT_DOUBLE_EQ(s.robot.sensor.noise_stddev, 0.01);

  EXPECT_EQ(s.count, 12);
  EXPECT_TRUE(s.start.random);
  EXPECT_EQ(s.start.region_min, Vec2(-30, -10));
  EXPECT_EQ(s.start.region_max, Vec2(-15, 10));
  EXPECT_DOUBLE_EQ(s.start.min_separation, 1.5);
  ASSERT_TRUE(s.start.heading.has_value());
  EXPECT_DOUBLE_EQ(*s.start.heading, kPi / 2);
  ASSERT_EQ(s.start.states.size(), 12u);

  EXPECT_EQ(s.formation.shape, "circle");
  ASSERT_EQ(s.formation.formation.offsets.size(), 12u);
  for (const Vec2& o : s.formation.formation.offsets) EXPECT_NEAR(o.norm(), 6.0, 1e-12);
  ASSERT_EQ(s.formation.formation.neighbors.size(), 12u);
  EXPECT_EQ(s.formation.formation.neighbors[0], (std::vector<int>{1, 11}));
  EXPECT_EQ(s.formation.formation.neighbors[11], (std::vector<int>{0, 10}));
  EXPECT_EQ(s.formation.frame, OffsetFrame::World);
  EXPECT_TRUE(s.formation.edges.empty());  // potential controller: no graph edges

  EXPECT_EQ(s.controller.type, "potential");
  const PotentialGains& g = potentialGains(s);
  EXPECT_DOUBLE_EQ(g.k_vl, 0.05);
  EXPECT_DOUBLE_EQ(g.k_iv, 0.02);
  EXPECT_DOUBLE_EQ(g.k_ob, 2.0);
  EXPECT_DOUBLE_EQ(g.k_f, 0.4);
  EXPECT_FALSE(g.rotate_obstacle_force);
  EXPECT_DOUBLE_EQ(g.saturation, 1.5);
  EXPECT_EQ(g.saturation_mode, SaturationMode::ComponentWise);
  EXPECT_EQ(g.damping, DampingMode::RelativeToLeader);
  EXPECT_TRUE(g.leader_feedforward);
  EXPECT_DOUBLE_EQ(g.k_rr, 0.3);
  EXPECT_DOUBLE_EQ(g.robot_avoid_radius, 1.2);

  ASSERT_EQ(s.leader.waypoints.size(), 3u);
  EXPECT_EQ(s.leader.waypoints[2], Vec2(40, 0));
  EXPECT_DOUBLE_EQ(s.leader.speed, 0.4);
  EXPECT_DOUBLE_EQ(s.leader.start_time, 5.0);

  ASSERT_EQ(s.obstacles.size(), 5u);
  EXPECT_EQ(s.obstacles[0].name, "upper");
  const auto& box = std::get<BoxObstacle>(s.obstacles[0].shape);
  EXPECT_EQ(box.center, Vec2(10, 7));
  EXPECT_EQ(box.size, Vec2(20, 4));
  EXPECT_DOUBLE_EQ(box.angle, 0.0);
  EXPECT_EQ(s.obstacles[2].name, "");
  const auto& circle = std::get<CircleObstacle>(s.obstacles[2].shape);
  EXPECT_EQ(circle.center, Vec2(30, 12));
  EXPECT_DOUBLE_EQ(circle.radius, 1.5);
  EXPECT_EQ(std::get<PolygonObstacle>(s.obstacles[3].shape).vertices.size(), 3u);
  const auto& wall = std::get<WallObstacle>(s.obstacles[4].shape);
  EXPECT_EQ(wall.points.size(), 4u);
  EXPECT_TRUE(wall.closed);

  EXPECT_EQ(s.output.trajectory_every, 5);
  EXPECT_DOUBLE_EQ(s.output.convergence_tolerance, 0.2);
  EXPECT_TRUE(s.output.frames);
  EXPECT_DOUBLE_EQ(s.output.fps, 25.0);
  EXPECT_DOUBLE_EQ(s.output.speedup, 4.0);
  EXPECT_EQ(s.output.width, 640);
  EXPECT_EQ(s.output.height, 360);
  EXPECT_TRUE(s.output.video);
  EXPECT_TRUE(s.output.follow);
  EXPECT_TRUE(s.output.rays);
  EXPECT_DOUBLE_EQ(s.output.trail_seconds, 10.0);
  EXPECT_TRUE(s.output.plots);

  ASSERT_EQ(s.expect.size(), 3u);
  EXPECT_EQ(s.expect[0].metric, "collisions.robot_obstacle");
  EXPECT_EQ(s.expect[0].equals, 0.0);
  EXPECT_FALSE(s.expect[0].min || s.expect[0].max);
  EXPECT_EQ(s.expect[0].where, path + ":68");
  EXPECT_EQ(s.expect[1].metric, "formation_error.final");
  EXPECT_FALSE(s.expect[1].equals || s.expect[1].min);
  EXPECT_EQ(s.expect[1].max, 0.5);
  EXPECT_EQ(s.expect[2].min, 0.0);
  EXPECT_EQ(s.expect[2].max, 0.25);
  // The leader's 60 m at 0.4 m/s from t = 5 s end at 155 s, after the 90 s run (issue 14).
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0],
            "sim.duration 90 s ends before the leader reaches the end of its path (at 155 s: start_time 5 s + 60 m "
            "at 0.4 m/s); it stops 26 m short");
}

TEST(ScenarioLoader, DefaultsWhenOmitted) {
  const ScenarioSpec s = loadScenarioFile((kDataDir / "scenarios_good" / "minimal.yaml").string());
  const SimSpec sim;
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.sim.dt, sim.dt);
  EXPECT_EQ(s.sim.duration, sim.duration);
  EXPECT_EQ(s.sim.velocity_iterations, sim.velocity_iterations);
  EXPECT_EQ(s.sim.position_iterations, sim.position_iterations);

  const RobotBodyDef body;
  EXPECT_EQ(s.robot.params.radius, body.params.radius);
  EXPECT_EQ(s.robot.params.mass, body.params.mass);
  EXPECT_EQ(s.robot.params.handle_length, body.params.handle_length);
  EXPECT_EQ(s.robot.chassis, ChassisShape::Disk);
  EXPECT_EQ(s.robot.max_force, body.max_force);
  EXPECT_EQ(s.robot.max_torque, body.max_torque);
  EXPECT_EQ(s.robot.max_lateral_impulse, body.max_lateral_impulse);
  EXPECT_EQ(s.robot.sensor.rays, body.sensor.rays);
  EXPECT_EQ(s.robot.sensor.range, body.sensor.range);
  EXPECT_EQ(s.robot.sensor.noise_stddev, body.sensor.noise_stddev);

  const PotentialGains gains;
  const PotentialGains& g = potentialGains(s);
  EXPECT_EQ(g.k_vl, gains.k_vl);
  EXPECT_EQ(g.k_iv, gains.k_iv);
  EXPECT_EQ(g.k_ob, gains.k_ob);
  EXPECT_EQ(g.k_f, gains.k_f);
  EXPECT_EQ(g.saturation, gains.saturation);
  EXPECT_EQ(g.saturation_mode, gains.saturation_mode);
  EXPECT_EQ(g.rotate_obstacle_force, gains.rotate_obstacle_force);
  EXPECT_EQ(g.damping, gains.damping);
  EXPECT_EQ(g.leader_feedforward, gains.leader_feedforward);
  EXPECT_EQ(g.k_rr, 0.0);
  EXPECT_EQ(g.robot_avoid_radius, 0.0);

  // The diamond of makeShape with its default spacing and neighbours.
  ShapeParams params;
  params.kind = ShapeKind::Diamond;
  params.count = 6;
  const Formation expected = makeShape(params);
  EXPECT_EQ(s.formation.formation.offsets, expected.offsets);
  EXPECT_EQ(s.formation.formation.neighbors, expected.neighbors);
  EXPECT_EQ(s.formation.frame, OffsetFrame::World);

  ASSERT_EQ(s.leader.waypoints.size(), 1u);
  EXPECT_EQ(s.leader.waypoints[0], Vec2(0, 0));
  EXPECT_EQ(s.leader.speed, 0.0);
  EXPECT_EQ(s.leader.start_time, 0.0);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_TRUE(s.expect.empty());

  const OutputSpec out;
  EXPECT_EQ(s.output.trajectory_every, out.trajectory_every);
  EXPECT_EQ(s.output.convergence_tolerance, out.convergence_tolerance);
  EXPECT_EQ(s.output.frames, out.frames);
  EXPECT_EQ(s.output.width, out.width);
  EXPECT_EQ(s.output.height, out.height);
  EXPECT_EQ(s.output.trail_seconds, out.trail_seconds);

  EXPECT_FALSE(s.start.random);
  ASSERT_EQ(s.start.states.size(), 6u);
  EXPECT_EQ(s.start.states[4].p_WA, Vec2(-15, 0));
  EXPECT_EQ(s.start.states[4].v, 0.0);
  EXPECT_EQ(s.start.states[4].omega, 0.0);
}

TEST(ScenarioLoader, DegreesAreConvertedToRadians) {
  const ScenarioSpec s = loadBase({"obstacles=[{box: {center: [30, 30], size: [2, 1], angle_deg: 30}}]",
                                   "formation={shape: v, spacing: 2, angle_deg: 60}"});
  EXPECT_NEAR(s.start.states[4].theta, kPi / 2, 1e-15);  // {x, y, theta_deg: 90}
  EXPECT_DOUBLE_EQ(s.start.states[1].theta, 0.5);         // [x, y, theta] is radians
  EXPECT_NEAR(std::get<BoxObstacle>(s.obstacles[0].shape).angle, kPi / 6, 1e-15);
  ShapeParams params;
  params.kind = ShapeKind::V;
  params.count = 6;
  params.spacing = 2;
  params.v_angle = kPi / 3;
  const Formation expected = makeShape(params);
  ASSERT_EQ(s.formation.formation.offsets.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_NEAR((s.formation.formation.offsets[i] - expected.offsets[i]).norm(), 0.0, 1e-12);
}

TEST(ScenarioLoader, BoxChassisUsesItsCircumscribedCircle) {
  const ScenarioSpec s = loadBase({"robot={chassis: box, box_size: [0.6, 0.8], mass: 3}"});
  EXPECT_EQ(s.robot.chassis, ChassisShape::Box);
  EXPECT_EQ(s.robot.box_size, Vec2(0.6, 0.8));
  EXPECT_DOUBLE_EQ(s.robot.params.radius, 0.5);  // half the 0.6 × 0.8 diagonal
  EXPECT_DOUBLE_EQ(s.robot.params.inertia, 3.0 * (0.36 + 0.64) / 12.0);
}

TEST(ScenarioLoader, ClockwisePolygonIsNormalizedToCounterClockwise) {
  const ScenarioSpec s = loadBase({"obstacles=[{polygon: {points: [[20, 20], [20, 22], [22, 22], [22, 20]]}}]"});
  const auto& polygon = std::get<PolygonObstacle>(s.obstacles[0].shape);
  EXPECT_NEAR(polygonArea(polygon.vertices), 4.0, 1e-12);  // positive: counter-clockwise
}

TEST(ScenarioLoader, SaturationNoneAndInfinityMeanNoLimit) {
  EXPECT_TRUE(std::isinf(potentialGains(loadBase({"controller.saturation=none"})).saturation));
  EXPECT_TRUE(std::isinf(potentialGains(loadBase({"controller.saturation=.inf"})).saturation));
  EXPECT_EQ(potentialGains(loadBase({"controller.saturation=2.5"})).saturation, 2.5);
}

TEST(ScenarioLoader, GraphGainsDeriveTheOtherLambda) {
  const std::vector<std::string> graph = {"controller={type: graph, u_max: 2, lambda2: 0.3}"};
  const ScenarioSpec s = loadBase(graph);
  EXPECT_EQ(s.controller.type, "graph");
  EXPECT_DOUBLE_EQ(graphGains(s).u_max, 2.0);
  EXPECT_NEAR(graphGains(s).lambda1, 0.7, 1e-15);
  // 0.3 + 0.7 is not exactly 1 in binary: accepted within the tolerance.
  EXPECT_NO_THROW(loadBase({"controller={type: graph, lambda1: 0.7, lambda2: 0.3}"}));
  EXPECT_NE(baseErrorOf({"controller={type: graph, lambda1: 0.7, lambda2: 0.4}"})
                .find("expected lambda1 + lambda2 = 1 (eq. 4.9), found 0.7 + 0.4 = 1.1"),
            std::string::npos);
}

TEST(ScenarioLoader, GraphEdgesGivenOrDerivedFromOffsets) {
  const ScenarioSpec s =
      loadBase({"controller={type: graph}", "formation.edges=[[0, 1], [1, 0, 2.5], [2, 3]]", "formation.spacing=2"});
  ASSERT_EQ(s.formation.edges.size(), 3u);
  const auto& o = s.formation.formation.offsets;
  EXPECT_EQ(s.formation.edges[0].i, 0);
  EXPECT_EQ(s.formation.edges[0].j, 1);
  EXPECT_DOUBLE_EQ(s.formation.edges[0].distance, (o[0] - o[1]).norm());
  EXPECT_DOUBLE_EQ(s.formation.edges[1].distance, 2.5);
  // Default: one edge per neighbour entry with the offsets' distances.
  const ScenarioSpec d = loadBase({"controller={type: graph}"});
  EXPECT_EQ(d.formation.edges.size(), edgesFromFormation(d.formation.formation).size());
}

// ------------------------------------------------------------------------ warnings

TEST(ScenarioLoader, NonRigidGraphWarnsWithTheMissingCount) {
  // A ring of 6 (circle's default neighbours): 6 constraints of the 2·6 − 3 = 9 needed.
  const ScenarioSpec ring = loadBase({"controller={type: graph}", "formation={shape: circle, spacing: 2}"});
  ASSERT_EQ(ring.warnings.size(), 1u);
  EXPECT_EQ(ring.warnings[0].rfind("formation graph is not rigid: 3 of the 9 independent distance constraints "
                                   "(2n−3) are missing",
                                   0),
            0u)
      << ring.warnings[0];
  // The same circle with a minimally rigid graph, and the triangulated triangle: no warning.
  EXPECT_TRUE(loadBase({"controller={type: graph}", "formation={shape: circle, spacing: 2, neighbors: rigid}"})
                  .warnings.empty());
  EXPECT_TRUE(loadBase({"controller={type: graph}", "formation={shape: triangle, spacing: 2}"}).warnings.empty());
  // Rigidity is a graph-controller matter: the potential controller does not warn.
  EXPECT_TRUE(loadBase({"formation={shape: circle, spacing: 2}"}).warnings.empty());
}

// ----------------------------------------------------------------------- overrides

TEST(ScenarioLoader, OverridesSetNumbersBoolsListsAndNestedKeys) {
  const ScenarioSpec s = loadBase({
      "controller.k_ob=3.5",                  // number
      "output.frames=true",                   // bool, section created
      "robot.sensor.rays=8",                  // nested, both maps created
      "leader.path=[[0, 0], [10, 0], [10, 10]]",  // list
      "leader.path.1=[5, 0]",                 // list element by index
      "leader.path.3=[20, 20]",               // one past the end appends
      "controller.avoid_robots={enabled: true, radius: 2}",  // map
      "controller.k_ob=4.5",                  // later overrides win
  });
  EXPECT_EQ(potentialGains(s).k_ob, 4.5);
  EXPECT_TRUE(s.output.frames);
  EXPECT_EQ(s.robot.sensor.rays, 8);
  ASSERT_EQ(s.leader.waypoints.size(), 4u);
  EXPECT_EQ(s.leader.waypoints[1], Vec2(5, 0));
  EXPECT_EQ(s.leader.waypoints[2], Vec2(10, 10));
  EXPECT_EQ(s.leader.waypoints[3], Vec2(20, 20));
  EXPECT_EQ(potentialGains(s).robot_avoid_radius, 2.0);
  EXPECT_EQ(potentialGains(s).k_rr, 0.5);  // gain's default
  EXPECT_EQ(potentialGains(s).k_vl, 0.1);  // untouched
}

TEST(ScenarioLoader, OverrideExpectTakesTheRestOfThePathAsTheMetric) {
  const ScenarioSpec s = loadBase({"expect.formation_error.final={max: 0.2}", "expect.collisions.robot_robot=0"});
  ASSERT_EQ(s.expect.size(), 2u);
  EXPECT_EQ(s.expect[0].metric, "formation_error.final");
  EXPECT_EQ(s.expect[0].max, 0.2);
  EXPECT_EQ(s.expect[0].where, "--set expect.formation_error.final={max: 0.2}");
  EXPECT_EQ(s.expect[1].metric, "collisions.robot_robot");
  EXPECT_EQ(s.expect[1].equals, 0.0);
}

TEST(ScenarioLoader, OverrideWithUnknownKeyIsRejectedWithSuggestion) {
  EXPECT_EQ(baseErrorOf({"controller.k_VL=0.2"}),
            "--set controller.k_VL=0.2: controller.k_VL: unknown key 'k_VL' in controller; did you mean 'k_vl'?");
  EXPECT_EQ(baseErrorOf({"robot.sensor.rayz=3"}),
            "--set robot.sensor.rayz=3: robot.sensor.rayz: unknown key 'rayz' in robot.sensor; did you mean 'rays'?");
  // A new top-level section created by the override is named by it too.
  EXPECT_EQ(baseErrorOf({"simm.dt=0.1"}), "--set simm.dt=0.1: simm: unknown key 'simm' at the top level; did you "
                                          "mean 'sim'?");
}

TEST(ScenarioLoader, OverrideWithBadValueNamesTheOverride) {
  EXPECT_EQ(baseErrorOf({"robot.sensor.rays=0"}),
            "--set robot.sensor.rays=0: robot.sensor.rays: expected an integer in 1..1024, found 0");
  EXPECT_EQ(baseErrorOf({"controller.k_ob=strong"}),
            "--set controller.k_ob=strong: controller.k_ob: expected a finite number >= 0, found string 'strong'");
  // A later override of the parent replaces the earlier one: the error names the later.
  EXPECT_EQ(baseErrorOf({"robot.sensor.rays=4", "robot.sensor={rays: 0}"}),
            "--set robot.sensor={rays: 0}: robot.sensor.rays: expected an integer in 1..1024, found 0");
}

TEST(ScenarioLoader, MalformedOverridesAreErrors) {
  EXPECT_EQ(baseErrorOf({"controller.k_ob"}), "--set controller.k_ob: expected KEY=VALUE, e.g. controller.k_ob=2.0");
  EXPECT_EQ(baseErrorOf({"=3"}), "--set =3: expected KEY=VALUE, e.g. controller.k_ob=2.0");
  EXPECT_NE(baseErrorOf({"controller..k_ob=3"}).find("expected KEY=VALUE with KEY a dotted path"), std::string::npos);
  EXPECT_NE(baseErrorOf({"leader.path=[1, 2"}).find("--set leader.path=[1, 2: leader.path: VALUE is not valid YAML"),
            std::string::npos);
  EXPECT_EQ(baseErrorOf({"leader.path.7=[1, 2]"}),
            "--set leader.path.7=[1, 2]: leader.path.7: expected a list index in 0..2, found '7'");
  EXPECT_EQ(baseErrorOf({"leader.speed.x=1"}),
            "--set leader.speed.x=1: leader.speed.x: cannot set 'leader.speed.x': 'leader.speed' is a single value, "
            "not a map or list");
}

TEST(ScenarioLoader, SeedOptionReplacesTheFileSeed) {
  const std::string path = (kDataDir / "scenarios_good" / "graph_v.yaml").string();
  LoadOptions options;
  options.seed = 99;
  const ScenarioSpec overridden = loadScenarioFile(path, options);
  EXPECT_EQ(overridden.seed, 99u);
  const ScenarioSpec as_file = loadScenarioFile(path);
  EXPECT_EQ(as_file.seed, 3u);
  EXPECT_NE(overridden.start.states[0].p_WA, as_file.start.states[0].p_WA);
  // --seed 3 is the same run as the file's seed 3.
  options.seed = 3;
  EXPECT_EQ(loadScenarioFile(path, options).start.states[6].p_WA, as_file.start.states[6].p_WA);
}

// ------------------------------------------------------------------ random starts

const std::vector<std::string> kRandomWithPillar = {
    "robots.count=30",
    "robots.start={random: {region: [[-10, -10], [10, 10]], min_separation: 1.5}}",
    "formation={shape: grid, spacing: 2}",
    "obstacles=[{name: pillar, circle: {center: [0, 0], radius: 4}}, {wall: {points: [[-10, 8], [10, 8]]}}]",
};

ScenarioSpec randomScenario(std::uint64_t seed) {
  LoadOptions options;
  options.overrides = kRandomWithPillar;
  options.seed = seed;
  return loadScenarioString(kBase, "random.yaml", options);
}

TEST(ScenarioLoader, RandomStartsAreDeterministicPerSeed) {
  const ScenarioSpec a = randomScenario(5), b = randomScenario(5), c = randomScenario(6);
  ASSERT_EQ(a.start.states.size(), 30u);
  int differing = 0;
  for (std::size_t i = 0; i < 30; ++i) {
    EXPECT_EQ(a.start.states[i].p_WA, b.start.states[i].p_WA);
    EXPECT_EQ(a.start.states[i].theta, b.start.states[i].theta);
    if (a.start.states[i].p_WA != c.start.states[i].p_WA) ++differing;
  }
  EXPECT_EQ(differing, 30);
}

TEST(ScenarioLoader, RandomStartsKeepSeparationRegionAndObstacleClearance) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const ScenarioSpec s = randomScenario(seed);
    const auto& states = s.start.states;
    const double r = s.robot.params.radius;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const Vec2 p = states[i].p_WA;
      EXPECT_GE(p.x(), -10.0);
      EXPECT_LT(p.x(), 10.0);
      EXPECT_GE(p.y(), -10.0);
      EXPECT_LT(p.y(), 10.0);
      EXPECT_GE(p.norm(), 4.0 + r) << "robot " << i << " overlaps the pillar";
      EXPECT_GE(std::abs(p.y() - 8.0), r) << "robot " << i << " overlaps the wall";
      EXPECT_GE(states[i].theta, -kPi);
      EXPECT_LT(states[i].theta, kPi);
      for (std::size_t j = 0; j < i; ++j) EXPECT_GE((states[j].p_WA - p).norm(), 1.5) << i << ", " << j;
    }
  }
}

TEST(ScenarioLoader, RandomStartsFollowTheDocumentedDrawOrder) {
  // No obstacles and a roomy region: every first draw is accepted, so robot i gets the
  // (3i)th, (3i+1)th uniforms as x, y and the (3i+2)th as its heading.
  const ScenarioSpec s = loadBase({"robots.start={random: {region: [[0, 0], [1000, 1000]], min_separation: 1}}",
                                   "seed=42"});
  Rng rng(42);
  for (const UnicycleState& state : s.start.states) {
    const double x = rng.uniform(0, 1000), y = rng.uniform(0, 1000);
    EXPECT_EQ(state.p_WA, Vec2(x, y));
    EXPECT_EQ(state.theta, rng.uniform(-kPi, kPi));
  }
  // A fixed heading draws nothing for it.
  const ScenarioSpec fixed = loadBase(
      {"robots.start={random: {region: [[0, 0], [1000, 1000]], min_separation: 1, heading: 0.25}}", "seed=42"});
  Rng rng2(42);
  for (const UnicycleState& state : fixed.start.states) {
    const double x = rng2.uniform(0, 1000), y = rng2.uniform(0, 1000);
    EXPECT_EQ(state.p_WA, Vec2(x, y));
    EXPECT_EQ(state.theta, 0.25);
  }
}

TEST(ScenarioLoader, InfeasibleRandomRegionFailsPromptly) {
  // Caught by the area bound before any draw: 1000 robots 1.5 m apart do not fit in 5 m × 5 m.
  const std::string crowded = baseErrorOf(
      {"robots.count=1000", "formation={shape: grid}", "robots.start={random: {region: [[0, 0], [5, 5]]}}",
       "robots.start.random.min_separation=1.5"});
  EXPECT_NE(crowded.find("cannot hold 1000 robots at min_separation 1.5 m: at most 20 points"), std::string::npos)
      << crowded;
  // Passes the bound but an obstacle covers the region: rejection sampling gives up.
  const std::string covered =
      baseErrorOf({"robots.start={random: {region: [[0, 0], [5, 5]]}}",
                   "obstacles=[{box: {center: [2.5, 2.5], size: [6, 6]}}]"});
  EXPECT_NE(covered.find("robot 0 found no free place in 1000 random tries"), std::string::npos) << covered;
}

TEST(ScenarioLoader, ExplicitStartsMustNotOverlapEachOther) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("[-10, 0, 0.5]"), 13, "[-10, -4.5, 0]");
  EXPECT_EQ(errorOf(yaml), "t.yaml:6:7: robots.start.1: robot 1 starts overlapping robot 0: their axles are 0.5 m "
                           "apart, the chassis need 0.8 m");
}

// -------------------------------------------------------------- error reporting

TEST(ScenarioLoader, ErrorCarriesFileLineColumnAndKey) {
  try {
    loadScenarioString("name: x\nsim:\n  dt: -1\n", "where.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "where.yaml:3:7: sim.dt: expected a number in (0, 1], found -1");
    EXPECT_EQ(e.file(), "where.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 7);
    EXPECT_EQ(e.key(), "sim.dt");
  }
}

TEST(ScenarioLoader, MisspeltKeywordSuggestsTheNearest) {
  EXPECT_EQ(baseErrorOf({"formation.shape=circel"}),
            "--set formation.shape=circel: formation.shape: expected one of diamond, line, triangle, circle, v, "
            "square, grid, offsets, found string 'circel'; did you mean 'circle'?");
}

TEST(ScenarioLoader, UnknownKeyWithoutNearMatchListsTheAllowedKeys) {
  EXPECT_EQ(baseErrorOf({"sim.foo=1"}),
            "--set sim.foo=1: sim.foo: unknown key 'foo' in sim (allowed: dt, duration, velocity_iterations, "
            "position_iterations, threads)");
}

TEST(ScenarioLoader, MissingFileIsAnErrorNamingIt) {
  const std::string path = (kDataDir / "scenarios_good" / "no_such_file.yaml").string();
  try {
    loadScenarioFile(path);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open the file", 0), 0u) << e.what();
  }
}

// ------------------------------------------------------------- files on disk

// The ```yaml blocks of docs/scenario-format.md that are whole scenarios (begin with name:).
std::vector<std::string> docExamples() {
  const std::string doc = test::readFile(kDataDir.parent_path() / "docs" / "scenario-format.md");
  std::vector<std::string> blocks;
  const std::string open = "```yaml\n", close = "```";
  for (std::size_t at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
    const std::size_t begin = at + open.size(), end = doc.find(close, begin);
    if (end == std::string::npos) break;
    const std::string block = doc.substr(begin, end - begin);
    if (block.rfind("name:", 0) == 0) blocks.push_back(block);
    at = end + close.size();
  }
  return blocks;
}

TEST(ScenarioFormatDoc, ExamplesLoadAndTheCompleteOneIsTheTestedFile) {
  const std::vector<std::string> blocks = docExamples();
  ASSERT_GE(blocks.size(), 2u);
  for (const std::string& block : blocks) EXPECT_NO_THROW(loadScenarioString(block, "doc.yaml")) << block;
  // The complete example is full.yaml below its comment lines, so its tested values are the doc's.
  const std::string full = test::readFile(kDataDir / "scenarios_good" / "full.yaml");
  EXPECT_EQ(full.substr(full.find("name: passage_full")), blocks[0]);
}

std::vector<std::string> yamlFiles(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kDataDir / dir))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - 5);  // drop ".yaml"
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class BadScenario : public testing::TestWithParam<std::string> {};

TEST_P(BadScenario, FailsWithTheExpectedMessage) {
  const fs::path path = kDataDir / "scenarios_bad" / GetParam();
  const std::string text = test::readFile(path);
  const std::string marker = "# expect-error: ";
  ASSERT_EQ(text.rfind(marker, 0), 0u) << "the file must begin with '" << marker << "<substring>'";
  const std::size_t end = text.find('\n');
  const std::string expected = text.substr(marker.size(), end == std::string::npos ? end : end - marker.size());
  ASSERT_FALSE(expected.empty());
  try {
    loadScenarioFile(path.string());
    FAIL() << "loaded without error";
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message << "\nexpected: " << expected;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadScenario, testing::ValuesIn(yamlFiles("scenarios_bad")), testName);

TEST(BadScenarioDirectory, HoldsAtLeast25Cases) { EXPECT_GE(yamlFiles("scenarios_bad").size(), 25u); }

class GoodScenario : public testing::TestWithParam<std::string> {};

TEST_P(GoodScenario, Loads) {
  const fs::path path = kDataDir / "scenarios_good" / GetParam();
  const ScenarioSpec s = loadScenarioFile(path.string());
  EXPECT_EQ(static_cast<int>(s.start.states.size()), s.count);
  EXPECT_EQ(static_cast<int>(s.formation.formation.offsets.size()), s.count);
}

INSTANTIATE_TEST_SUITE_P(Files, GoodScenario, testing::ValuesIn(yamlFiles("scenarios_good")), testName);

// ---- issue 16: strict typing is strict, strings are UTF-8 and shown escaped -----------------

TEST(ScenarioStrings, Utf8ValidityFollowsRfc3629) {
  EXPECT_TRUE(isValidUtf8("plain ascii"));
  EXPECT_TRUE(isValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));  // é € 😀
  EXPECT_FALSE(isValidUtf8("caf\xe9"));                                     // Latin-1
  EXPECT_FALSE(isValidUtf8("\xc0\xaf"));                                    // overlong '/'
  EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));                                // a surrogate
  EXPECT_FALSE(isValidUtf8("\xf4\x90\x80\x80"));                            // above U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xe2\x82"));                                    // cut short
}

TEST(ScenarioStrings, PrintableEscapesWhatATerminalActsOn) {
  EXPECT_EQ(printable("a\x1b[31mb"), "a\\x1B[31mb");
  EXPECT_EQ(printable("line\nnext\ttab\r\x7f"), "line\\nnext\\ttab\\r\\x7F");
  EXPECT_EQ(printable("\xc2\x9b" "2J"), "\\u009B2J");          // C1 CSI
  EXPECT_EQ(printable("\xe2\x80\xae" "abc"), "\\u202Eabc");    // right-to-left override
  EXPECT_EQ(printable("caf\xe9"), "caf\\xE9");
  EXPECT_EQ(printable("caf\xc3\xa9 m\xc2\xb2"), "caf\xc3\xa9 m\xc2\xb2");  // kept
}

// A whole message keeps formsim's own line breaks and tabs, and escapes everything else a
// terminal acts on (issue 26 "Terminal control bytes", issue 27 "the literal \\n in messages").
TEST(ScenarioStrings, TerminalSafeKeepsLinesAndEscapesTheRest) {
  EXPECT_EQ(terminalSafe("first\n\tsecond"), "first\n\tsecond");
  EXPECT_EQ(terminalSafe("a\x1b]0;t\x07" "b\r"), "a\\x1B]0;t\\x07b\\r");
  EXPECT_EQ(terminalSafe("\xc2\x9b" "2J \xe2\x80\xae caf\xe9"), "\\u009B2J \\u202E caf\\xE9");
  EXPECT_EQ(terminalSafe("caf\xc3\xa9"), "caf\xc3\xa9");
}

// A --set value is one YAML value, and YAML text holds no control characters (issue 26,
// "The YAML edge cases"): a second document was dropped unread, a NUL changed the parse.
TEST(ScenarioStrings, SetValuesAreOneDocumentAndTextHasNoControlCharacters) {
  EXPECT_EQ(baseErrorOf({"sim.dt=0.01\n---\nsim: {dt: 5}"}),
            "--set sim.dt=0.01\\n---\\nsim: {dt: 5}: VALUE holds more than one YAML document (a line '---'): give one value");
  EXPECT_NE(baseErrorOf({std::string("name=a\x01" "b")}).find("a control character is not allowed in YAML text, found U+0001"),
            std::string::npos);
  EXPECT_EQ(baseErrorOf({"sim.dt=0.01\n"}), "");  // one document, a line end: fine
  std::string text(kBase);
  text += "# a comment with DEL \x7f\n";
  EXPECT_NE(errorOf(text).find("found U+007F"), std::string::npos) << errorOf(text);
}

TEST(ScenarioStrings, EveryTagIsRejectedWherePlainValuesWork) {
  for (const char* value : {"!!str 5", "!!float 1", "!!int 3", "!!null ~", "!local x", "!<tag:yaml.org,2002:str> 5"}) {
    const std::string e = baseErrorOf({std::string("sim.dt=") + value});
    EXPECT_NE(e.find("YAML tags are not accepted"), std::string::npos) << value << ": " << e;
  }
  EXPECT_NE(errorOf(std::string(kBase) + "sim: !!map {dt: 0.01}\n").find("t.yaml:20:6: YAML tags are not accepted, found '!!map'"),
            std::string::npos)
      << errorOf(std::string(kBase) + "sim: !!map {dt: 0.01}\n");
  EXPECT_EQ(baseErrorOf({"sim.dt=0.01"}), "");
}

TEST(ScenarioStrings, ControlCharactersInMessagesAreEscaped) {
  const std::string e = errorOf(std::string(kBase) + "\"x\\e]0;owned\\a\": 1\n");
  EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
  EXPECT_EQ(e.find('\a'), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'x\\x1B]0;owned\\x07'"), std::string::npos) << e;
}

TEST(ScenarioSize, TextAboveTheLimitIsRefusedBeforeParsing) {
  std::string text(kBase);
  text += "# " + std::string(kMaxScenarioBytes - text.size() - 3, 'x') + "\n";
  ASSERT_EQ(text.size(), kMaxScenarioBytes);
  EXPECT_EQ(errorOf(text), "");  // exactly the limit: read
  text += "\n";
  EXPECT_EQ(errorOf(text), "t.yaml: the file is larger than 16777216 bytes (16 MiB), the limit of a scenario file");
}

TEST(ScenarioSize, EndlessFileIsReadOnlyUpToTheLimit) {
  try {
    loadScenarioFile("/dev/zero");
    FAIL() << "loaded /dev/zero";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: the file is larger than 16777216 bytes (16 MiB), the limit of a scenario file");
  }
}

// The duplicate-key check is a hash set (linear): a map of 100,000 keys loads, and a repeat
// of its first key after all of them is found, at its line. No timing: a quadratic check
// would still pass, only slowly; this keeps the behaviour right on large maps.
TEST(ScenarioDuplicateKeys, LargeMapsAreCheckedWhole) {
  std::string text(kBase);
  text += "expect:\n";
  constexpr int kKeys = 100000;
  // Names of metrics that exist (expect: checks them): a contact event's time, any index.
  for (int k = 0; k < kKeys; ++k) text += "  collisions.events." + std::to_string(k) + ".time: {min: 0}\n";
  const ScenarioSpec spec = loadScenarioString(text, "t.yaml");
  EXPECT_EQ(spec.expect.size(), static_cast<std::size_t>(kKeys));
  const int line = 20 + kKeys + 1;  // kBase is 19 lines, then "expect:" and the keys
  text += "  collisions.events.0.time: 1\n";
  EXPECT_EQ(errorOf(text), "t.yaml:" + std::to_string(line) + ":3: expect.collisions.events.0.time: duplicate key "
                           "'collisions.events.0.time'");
}

}  // namespace
}  // namespace formsim
