// Issue 25 item 6, "honest metrics": `arrived` (every robot at its own place, not only in
// shape somewhere) and obstacle clearances that agree with Box2D's contacts.
//
// The arrival cases put the robots where the test wants them with Simulation::setRobotState
// before each sample, so the answer is known by construction (a shape moved 3 m from its
// places, one robot 0.6 m off, a streak shorter than the window). The contact cases drive a
// robot into a wall through the real physics and compare the two measures step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "core/metrics.hpp"
#include "scenario/error.hpp"
#include "scenario/loader.hpp"
#include "sim/run.hpp"
#include "sim/run_metrics.hpp"
#include "sim/simulation.hpp"
#include "tests/common/files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace formsim {
namespace {

constexpr double kHandle = 0.2;  // robot.handle_length below [m]
constexpr double kDt = 0.02;     // sim.dt below [s]

/// Four robots in a square of 3 m around a leader at rest at the origin (places known),
/// potential or graph law; `extra` is appended to the output section.
std::string fourRobots(const std::string& law, double tolerance, double window, double duration = 10) {
  std::ostringstream y;
  y << "name: arrival\nsim: {dt: " << kDt << ", duration: " << duration << "}\n"
    << "robot: {radius: 0.3, handle_length: " << kHandle << "}\n"
    << "robots:\n  count: 4\n  start: [[-10, 0, 0], [-10, 4, 0], [-10, 8, 0], [-10, 12, 0]]\n"
    << "formation: {shape: offsets, offsets: [[1.5, 1.5], [-1.5, 1.5], [-1.5, -1.5], [1.5, -1.5]]"
    << (law == "graph" ? ", neighbors: rigid" : "") << "}\n"
    << "controller: {type: " << law << "}\nleader: {position: [0, 0]}\n"
    << "output: {convergence_tolerance: " << tolerance << ", arrival_window: " << window << "}\n";
  return y.str();
}

/// Puts robot i's handle point at h_i (heading 0, at rest) and senses the world again.
void placeHandles(Simulation& sim, const std::vector<Vec2>& h) {
  for (std::size_t i = 0; i < h.size(); ++i)
    sim.setRobotState(static_cast<int>(i), UnicycleState{h[i] - Vec2(kHandle, 0), 0.0, 0.0, 0.0});
  sim.senseAndControl();
}

/// The places the robots hold at the current step (q_VL + o_p), read after senseAndControl.
std::vector<Vec2> places(const Simulation& sim) {
  std::vector<Vec2> p;
  for (const RobotSnapshot& s : sim.snapshot()) p.push_back(s.place_W);
  return p;
}

/// Runs `steps` steps with the handle points put at where(step) before every sample; returns
/// metrics.json as RunMetrics writes it.
template <class Where>
json runPlaced(const ScenarioSpec& spec, int steps, Where where) {
  Simulation sim(spec);
  RunMetrics metrics(spec);
  for (int k = 0;; ++k) {
    sim.senseAndControl();
    placeHandles(sim, where(k, places(sim)));
    metrics.sample(sim);
    if (k == steps) break;
    sim.advance();
    metrics.addContacts(sim);
  }
  return metrics.toJson(sim, 0.0, "complete", "");
}

std::vector<Vec2> shifted(std::vector<Vec2> p, const Vec2& by) {
  for (Vec2& q : p) q += by;
  return p;
}

TEST(Arrival, InShapeThreeMetresFromThePlacesIsReformedButNotArrived) {
  const ScenarioSpec spec = loadScenarioString(fourRobots("potential", 0.1, 0.5), "a.yaml");
  // The square, exact, but 3 m to the left of its places (a swarm held behind a wall).
  const json m = runPlaced(spec, 50, [](int, const std::vector<Vec2>& p) { return shifted(p, Vec2(-3, 0)); });
  EXPECT_TRUE(m["reformed"].get<bool>());
  EXPECT_FALSE(m["arrived"].get<bool>());
  EXPECT_EQ(m["arrived_robots"].get<int>(), 0);
  EXPECT_TRUE(m["arrived_time"].is_null());
}

TEST(Arrival, AtThePlacesForTheWholeWindowArrivesAtTheStreaksStart) {
  const ScenarioSpec spec = loadScenarioString(fourRobots("potential", 0.1, 0.5), "a.yaml");
  // Off by 1 m until step 20, then 5 cm off (within 0.1 m) to the end, step 50 (t = 1 s).
  const json m = runPlaced(spec, 50, [](int k, const std::vector<Vec2>& p) {
    return shifted(p, k < 20 ? Vec2(1, 0) : Vec2(0, 0.05));
  });
  EXPECT_TRUE(m["arrived"].get<bool>());
  EXPECT_EQ(m["arrived_robots"].get<int>(), 4);
  EXPECT_NEAR(m["arrived_time"].get<double>(), 20 * kDt, 1e-12);
  EXPECT_EQ(m["arrival_window"].get<double>(), 0.5);
  EXPECT_EQ(m["arrival_tolerance"].get<double>(), 0.1);
}

TEST(Arrival, AStreakShorterThanTheWindowHasNotArrived) {
  // At the places from step 20 of 50: 0.6 s in place, window 0.8 s.
  const ScenarioSpec spec = loadScenarioString(fourRobots("potential", 0.1, 0.8), "a.yaml");
  const json m = runPlaced(spec, 50, [](int k, const std::vector<Vec2>& p) {
    return k < 20 ? shifted(p, Vec2(0, -2)) : p;
  });
  EXPECT_FALSE(m["arrived"].get<bool>());
  EXPECT_EQ(m["arrived_robots"].get<int>(), 4);  // all there at the end, not for long enough
  EXPECT_TRUE(m["arrived_time"].is_null());
  // The same with a window of exactly the streak (0.6 s, steps 20..50): arrived.
  const ScenarioSpec exact = loadScenarioString(fourRobots("potential", 0.1, 30 * kDt), "a.yaml");
  const json e = runPlaced(exact, 50, [](int k, const std::vector<Vec2>& p) {
    return k < 20 ? shifted(p, Vec2(0, -2)) : p;
  });
  EXPECT_TRUE(e["arrived"].get<bool>());
}

TEST(Arrival, OneRobotOffForOneStepBreaksTheStreak) {
  const ScenarioSpec spec = loadScenarioString(fourRobots("potential", 0.1, 0.5), "a.yaml");
  const json m = runPlaced(spec, 50, [](int k, std::vector<Vec2> p) {
    if (k == 40) p[2] += Vec2(0, 0.15);  // 0.15 m > 0.1 m, at t = 0.8 s only
    return p;
  });
  EXPECT_FALSE(m["arrived"].get<bool>());  // in place for 0.18 s at the end, window 0.5 s
  EXPECT_EQ(m["arrived_robots"].get<int>(), 4);
}

TEST(Arrival, NeverWithARobotMoreThanHalfAMetreOffWhateverTheTolerance) {
  // A loose convergence tolerance of 2 m: the arrival tolerance stays 0.5 m.
  const ScenarioSpec spec = loadScenarioString(fourRobots("potential", 2.0, 0.0), "a.yaml");
  auto off = [](double d) {
    return [d](int, std::vector<Vec2> p) {
      p[1] += Vec2(d, 0);
      return p;
    };
  };
  const json far = runPlaced(spec, 5, off(0.6));
  EXPECT_EQ(far["arrival_tolerance"].get<double>(), RunMetrics::kMaxArrivalTolerance);
  EXPECT_FALSE(far["arrived"].get<bool>());
  EXPECT_EQ(far["arrived_robots"].get<int>(), 3);
  EXPECT_TRUE(far["reformed"].get<bool>());  // the shape is off by far less than 2 m
  EXPECT_TRUE(runPlaced(spec, 5, off(0.4))["arrived"].get<bool>());
}

TEST(Arrival, WindowZeroIsTheLastStepOnlyAndARunShorterThanTheWindowNeverArrives) {
  const ScenarioSpec zero = loadScenarioString(fourRobots("potential", 0.1, 0.0), "a.yaml");
  const json z = runPlaced(zero, 10, [](int k, const std::vector<Vec2>& p) { return k < 10 ? shifted(p, Vec2(5, 5)) : p; });
  EXPECT_TRUE(z["arrived"].get<bool>());
  EXPECT_NEAR(z["arrived_time"].get<double>(), 10 * kDt, 1e-12);
  // 10 steps (0.2 s) at the places from the start, window 2 s.
  const ScenarioSpec longer = loadScenarioString(fourRobots("potential", 0.1, 2.0), "a.yaml");
  EXPECT_FALSE(runPlaced(longer, 10, [](int, const std::vector<Vec2>& p) { return p; })["arrived"].get<bool>());
}

/// The graph law's places are the rigid fit of the offsets: a turned, moved copy arrives.
std::vector<Vec2> squareTurned(double angle, const Vec2& at, bool mirror) {
  const std::vector<Vec2> o{Vec2(1.5, 1.5), Vec2(-1.5, 1.5), Vec2(-1.5, -1.5), Vec2(1.5, -1.5)};
  std::vector<Vec2> h;
  // A mirror swaps robots 0 and 1 (and 2 and 3): the square itself is symmetric, the labels are not.
  for (std::size_t i = 0; i < o.size(); ++i) {
    const Vec2& p = o[mirror ? (i ^ 1u) : i];
    h.push_back(at + rotate(p, angle));
  }
  return h;
}

TEST(Arrival, GraphLawArrivesAtTheRigidFitOfItsOffsetsNotAtItsMirrorImage) {
  const ScenarioSpec spec = loadScenarioString(fourRobots("graph", 0.1, 0.2), "g.yaml");
  const json turned = runPlaced(spec, 20, [](int, const std::vector<Vec2>&) { return squareTurned(1.0, Vec2(7, -4), false); });
  EXPECT_TRUE(turned["arrived"].get<bool>());
  EXPECT_TRUE(turned["reformed"].get<bool>());
  const json mirrored = runPlaced(spec, 20, [](int, const std::vector<Vec2>&) { return squareTurned(1.0, Vec2(7, -4), true); });
  EXPECT_FALSE(mirrored["arrived"].get<bool>());
  EXPECT_FALSE(mirrored["reformed"].get<bool>());
  // One robot 0.3 m out: the fit spreads it over all four (each place moves by up to
  // 0.3 / 4 and the robot stays about 0.23 m from its fitted place): not arrived at 0.1 m.
  const json bent = runPlaced(spec, 20, [](int, const std::vector<Vec2>&) {
    auto h = squareTurned(1.0, Vec2(7, -4), false);
    h[3] += Vec2(0.3, 0);
    return h;
  });
  EXPECT_FALSE(bent["arrived"].get<bool>());
  EXPECT_EQ(bent["arrived_robots"].get<int>(), 3);
}

TEST(Arrival, WindowIsAValidatedKeyAndArrivedCanBeExpected) {
  std::string y = fourRobots("potential", 0.1, 2.0);
  // expect: may name the new keys (tools/scenario/metric_names.cpp); a boolean compares as 1 or 0.
  EXPECT_NO_THROW(loadScenarioString(y + "expect: {arrived: 1, arrived_robots: {min: 4}, arrived_time: {max: 5}}\n", "e.yaml"));
  for (const char* bad : {"-1", ".inf", ".nan", "soon"}) {
    std::string b = y;
    b.replace(b.find("arrival_window: 2"), 17, std::string("arrival_window: ") + bad);
    try {
      loadScenarioString(b, "bad.yaml");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      EXPECT_EQ(e.line(), 10) << bad;  // the output line
      EXPECT_GT(e.column(), 1) << bad;
      EXPECT_NE(e.key().find("arrival_window"), std::string::npos) << e.what();
    }
  }
}

// ---- clearances and contacts ------------------------------------------------------------

/// One robot driven into a wall (a box whose face is at x = 0) through the real physics.
/// The leader (its place) is 1 m behind the wall and the law has no obstacle term
/// (k_ob = 0), so it drives into the face and stays pressed against it.
std::string intoTheWall(const std::string& obstacle) {
  std::ostringstream y;
  y << "name: into_the_wall\nsim: {dt: 0.01, duration: 8}\n"
    << "robot: {radius: 0.3, handle_length: " << kHandle << "}\n"
    << "robots:\n  count: 1\n  start: [[-2.5, 0, 0]]\n"
    << "formation: {shape: offsets, offsets: [[0, 0]]}\n"
    << "controller: {type: potential, k_ob: 0, k_vl: 0.5, k_f: 1.0}\nleader: {position: [3, 0]}\n"
    << "obstacles:\n  - " << obstacle << "\n";
  return y.str();
}

struct WallRun {
  json metrics;
  double first_contact = -1;              ///< time of the first robot–obstacle contact [s]
  std::vector<double> clearance;          ///< the sample's min_obstacle_clearance per step [m]
  std::vector<double> declared;           ///< the distance chassis to the declared outline [m]
};

WallRun driveIntoTheWall(const std::string& obstacle) {
  const ScenarioSpec spec = loadScenarioString(intoTheWall(obstacle), "wall.yaml");
  Simulation sim(spec);
  RunMetrics metrics(spec);
  WallRun out;
  for (;;) {
    sim.senseAndControl();
    const MetricsSample s = metrics.sample(sim);
    out.clearance.push_back(s.min_obstacle_clearance.value_or(1e9));
    out.declared.push_back(signedDistance(spec.obstacles[0], sim.snapshot()[0].state.p_WA) - spec.robot.params.radius);
    if (sim.finished()) break;
    sim.advance();
    metrics.addContacts(sim);
    for (const ContactEvent& e : sim.newContacts())
      if (e.kind == ContactKind::RobotObstacle && out.first_contact < 0) out.first_contact = sim.time();
  }
  out.metrics = metrics.toJson(sim, 0.0, "complete", "");
  return out;
}

TEST(ContactClearance, ARobotDrivenIntoAWallHasAContactAndANonPositiveClearance) {
  for (const std::string& obstacle :
       {std::string("box: {center: [1, 0], size: [2, 10]}"), std::string("wall: {points: [[0, -5], [0, 5]]}"),
        std::string("polygon: {points: [[0, -5], [2, -5], [2, 5], [0, 5]]}")}) {
    const WallRun r = driveIntoTheWall(obstacle);
    ASSERT_GE(r.metrics["collisions"]["robot_obstacle"].get<int>(), 1) << obstacle;
    ASSERT_TRUE(r.metrics["min_obstacle_clearance"].is_number()) << obstacle;
    EXPECT_LE(r.metrics["min_obstacle_clearance"].get<double>(), 0.0) << obstacle;
    // Box2D's skin: the clearance is measured 1 cm outside the declared face.
    for (std::size_t k = 0; k < r.clearance.size(); ++k)
      ASSERT_NEAR(r.clearance[k], r.declared[k] - 0.01, 1e-6) << obstacle << " step " << k;
    // The two measures agree on when the robot touched, not only that it did: the contact
    // began in the step that starts from the first pose with clearance <= 0, or — the robot
    // arrives at about 1 cm per step, and Box2D's continuous collision (time of impact) stops
    // it inside the step that would have crossed the skin — in the step before it.
    const auto step = static_cast<std::size_t>(std::lround(r.first_contact / 0.01)) - 1;
    std::size_t first_touch = 0;
    while (first_touch < r.clearance.size() && r.clearance[first_touch] > 0.0) ++first_touch;
    EXPECT_TRUE(first_touch == step || first_touch == step + 1) << obstacle << ": contact in step " << step
                                                                << ", first clearance <= 0 at step " << first_touch;
    // Pressed against the face, Box2D keeps the chassis within its skin but off the declared
    // outline (about b2_linearSlop = 5 mm away): the old measure said "no contact" there.
    EXPECT_GT(r.declared.back(), 0.0) << obstacle;
    EXPECT_LE(r.clearance.back(), 0.0) << obstacle;
  }
}

TEST(ContactClearance, CirclesHaveNoSkin) {
  // A circle obstacle has no skin in Box2D: the contact surface is the declared one.
  const WallRun r = driveIntoTheWall("circle: {center: [2, 0], radius: 2}");
  ASSERT_GE(r.metrics["collisions"]["robot_obstacle"].get<int>(), 1);
  for (std::size_t k = 0; k < r.clearance.size(); ++k) ASSERT_NEAR(r.clearance[k], r.declared[k], 1e-9) << k;
  EXPECT_LE(r.metrics["min_obstacle_clearance"].get<double>(), 0.0);
}

TEST(ContactClearance, NoContactKeepsAPositiveClearance) {
  // The leader 0.8 m before the face: the robot stops 0.5 m short of it, no contact.
  std::string y = intoTheWall("box: {center: [1, 0], size: [2, 10]}");
  y.replace(y.find("position: [3, 0]"), 16, "position: [-0.8, 0]");
  y.replace(y.find("duration: 8"), 11, "duration: 20");  // time to settle within 0.1 m for 2 s
  const ScenarioSpec spec = loadScenarioString(y, "short.yaml");
  const fs::path dir = fs::path(::testing::TempDir()) / "formsim_honest_short";
  fs::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  ASSERT_EQ(runScenario(spec, o), kExitOk);
  const json m = json::parse(test::readFile(dir / "metrics.json"));
  EXPECT_EQ(m["collisions"]["robot_obstacle"].get<int>(), 0);
  EXPECT_GT(m["min_obstacle_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(m["arrived"].get<bool>());  // and it is at its place, 0.8 m before the wall
}

}  // namespace
}  // namespace formsim
