// The run loop end to end: outputs, determinism, convergence with a moving leader, frames,
// expectations, and the command line's exit codes.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "render/png_writer.hpp"
#include "tests/common/run_files.hpp"
#include "sim/run.hpp"
#include "scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace formsim;

namespace {

using test::readFile;

fs::path freshDir(const std::string& name) { return test::freshDir("runner", name); }

nlohmann::json metricsOf(const fs::path& dir) { return nlohmann::json::parse(readFile(dir / "metrics.json")); }

// Six robots behind a leader that moves along +x at 0.3 m/s; starts arranged so that no two
// robots' paths to their places cross (the thesis's law has no robot-robot repulsion).
// Damping relative to the leader (docs/model.md §2): with the thesis's absolute damping the
// formation would settle k_f s / (k_VL sqrt(1 + s)) = 3.55 m behind its places.
const char* kDiamond = R"(
name: diamond_moving
seed: 3
sim: {dt: 0.02, duration: 80}
robots:
  count: 6
  start: [[-6, 0.5, 0.3], [-8.5, 3.5, 0], [-8, -2.5, -0.2], [-12, 2, 0.1], [-11, -3.5, 0], [-14.5, 0, 0]]
formation: {shape: diamond, spacing: 3.0}
controller: {type: potential, k_vl: 0.2, k_iv: 0.05, k_f: 0.9, damping: relative, saturation: 1.0}
leader: {path: [[0, 0], [40, 0]], speed: 0.3}
output: {trajectory_every: 5}
)";

int run(const ScenarioSpec& spec, const fs::path& dir) { return test::runQuiet(spec, dir); }

std::string withoutWallTime(nlohmann::json j) {
  j.erase("wall_seconds");
  return j.dump();
}

}  // namespace

TEST(Runner, MovingLeaderDiamondConvergesWithoutCollisions) {
  const ScenarioSpec spec = loadScenarioString(kDiamond, "diamond.yaml");
  const fs::path dir = freshDir("diamond");
  ASSERT_EQ(run(spec, dir), kExitOk);
  const auto m = metricsOf(dir);
  EXPECT_TRUE(m["complete"].get<bool>());
  EXPECT_LT(m["formation_error"]["final"].get<double>(), 0.1);
  EXPECT_EQ(m["collisions"]["robot_robot"].get<int>(), 0);
  EXPECT_EQ(m["collisions"]["robot_obstacle"].get<int>(), 0);
  EXPECT_FALSE(m["converged_time"].is_null());
  EXPECT_EQ(m["steps"].get<int>(), 4000);
  EXPECT_DOUBLE_EQ(m["sim_seconds"].get<double>(), 80.0);
  // The wheels' constraint held: no sideways slip without contacts.
  EXPECT_LT(m["max_lateral_speed"].get<double>(), 1e-3);
  // Final offsets h_i - q_VL equal the diamond's offsets.
  const auto& offsets = m["final_offsets"];
  ASSERT_EQ(offsets.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(offsets[i][0].get<double>(), spec.formation.formation.offsets[i].x(), 0.05) << i;
    EXPECT_NEAR(offsets[i][1].get<double>(), spec.formation.formation.offsets[i].y(), 0.05) << i;
  }
}

TEST(Runner, AbsoluteDampingLagsByTheAnalyticSteadyState) {
  // Same run with the thesis's damping law (3.18): the shape is perfect but the whole formation
  // trails its places by e = k_f s / (k_VL sqrt(1 + s)) (docs/model.md §2).
  ScenarioSpec spec = loadScenarioString(kDiamond, "diamond.yaml",
                                         LoadOptions{{"controller.damping=absolute", "sim.duration=110"}, {}});
  const fs::path dir = freshDir("diamond_lag");
  ASSERT_EQ(run(spec, dir), kExitOk);
  const auto m = metricsOf(dir);
  const double s = 0.3, expected = 0.9 * s / (0.2 * std::sqrt(1 + s));
  EXPECT_NEAR(m["formation_error"]["final"].get<double>(), expected, 0.02 * expected);
  EXPECT_LT(m["shape_error"]["final"].get<double>(), 0.01);
}

TEST(Runner, OutputsHaveTheDocumentedColumnsAndRows) {
  const ScenarioSpec spec = loadScenarioString(kDiamond, "diamond.yaml", LoadOptions{{"sim.duration=2"}, {}});
  const fs::path dir = freshDir("columns");
  ASSERT_EQ(run(spec, dir), kExitOk);
  std::istringstream traj(readFile(dir / "trajectory.csv"));
  std::string line;
  std::getline(traj, line);
  EXPECT_EQ(line, "t,robot,x,y,theta,v,omega,hx,hy,F,T");
  int rows = 0;
  while (std::getline(traj, line)) ++rows;
  // Steps 0, 5, ..., 100 recorded (every 5th of 100 steps, and the last): 21 times × 6 robots.
  EXPECT_EQ(rows, 21 * 6);
  std::istringstream lead(readFile(dir / "leader.csv"));
  std::getline(lead, line);
  EXPECT_EQ(line, "t,x,y,vx,vy");
  std::getline(lead, line);
  EXPECT_EQ(line, "0,0,0,0.3,0");
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
  EXPECT_TRUE(fs::exists(dir / "scenario.json"));
}

TEST(Runner, SameScenarioAndSeedGiveIdenticalBytes) {
  // Random starts drawn from the seed, sensor noise on, obstacles and contacts.
  const char* yaml = R"(
name: determinism
seed: 11
sim: {dt: 0.02, duration: 20}
robot: {sensor: {rays: 16, range: 3.0, noise: 0.02}}
robots:
  count: 12
  start: {random: {region: [[-12, -12], [12, 12]], min_separation: 1.5}}
formation: {shape: circle, radius: 5}
controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.5}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [6, 6], size: [3, 3]}
  - circle: {center: [-5, -6], radius: 1.5}
)";
  const ScenarioSpec a = loadScenarioString(yaml, "det.yaml");
  const ScenarioSpec b = loadScenarioString(yaml, "det.yaml");
  const fs::path da = freshDir("det_a"), db = freshDir("det_b");
  ASSERT_EQ(run(a, da), kExitOk);
  ASSERT_EQ(run(b, db), kExitOk);
  EXPECT_EQ(readFile(da / "trajectory.csv"), readFile(db / "trajectory.csv"));
  EXPECT_EQ(readFile(da / "series.csv"), readFile(db / "series.csv"));
  EXPECT_EQ(withoutWallTime(metricsOf(da)), withoutWallTime(metricsOf(db)));
  // A different seed draws different starts.
  const ScenarioSpec c = loadScenarioString(yaml, "det.yaml", LoadOptions{{}, 12});
  const fs::path dc = freshDir("det_c");
  ASSERT_EQ(run(c, dc), kExitOk);
  EXPECT_NE(readFile(da / "trajectory.csv"), readFile(dc / "trajectory.csv"));
}

TEST(Runner, FramesMatchRateAndDurationAndDoNotChangeTheRun) {
  const ScenarioSpec plain = loadScenarioString(kDiamond, "diamond.yaml", LoadOptions{{"sim.duration=3"}, {}});
  const ScenarioSpec framed = loadScenarioString(
      kDiamond, "diamond.yaml",
      LoadOptions{{"sim.duration=3", "output.frames=true", "output.fps=10", "output.size=[320, 180]"}, {}});
  const fs::path dp = freshDir("plain"), df = freshDir("framed");
  ASSERT_EQ(run(plain, dp), kExitOk);
  ASSERT_EQ(run(framed, df), kExitOk);
  EXPECT_EQ(readFile(dp / "trajectory.csv"), readFile(df / "trajectory.csv"));
  // Frames at t = 0, 0.1, ..., 3.0 s: 31 of them.
  int frames = 0;
  for (const auto& e : fs::directory_iterator(df / "frames")) frames += e.path().extension() == ".png";
  EXPECT_EQ(frames, 31);
  const render::Image first = render::readPng((df / "frames" / "frame_000000.png").string());
  EXPECT_EQ(first.width, 320);
  EXPECT_EQ(first.height, 180);
  EXPECT_TRUE(fs::exists(df / "frames" / "frame_000030.png"));
  EXPECT_FALSE(fs::exists(df / "frames" / "frame_000031.png"));
}

TEST(Runner, FailedExpectationsGiveExitCodeThree) {
  const std::string yaml = std::string(kDiamond) + "expect:\n  formation_error.final: {max: 0.000001}\n  collisions.robot_robot: 0\n";
  const ScenarioSpec spec = loadScenarioString(yaml, "expect.yaml", LoadOptions{{"sim.duration=5"}, {}});
  const fs::path dir = freshDir("expect");
  EXPECT_EQ(run(spec, dir), kExitExpectationFailed);
  std::string report;
  EXPECT_FALSE(checkExpectations(spec, readFile(dir / "metrics.json"), report));
  EXPECT_NE(report.find("FAIL  formation_error.final"), std::string::npos) << report;
  EXPECT_NE(report.find("pass  collisions.robot_robot"), std::string::npos) << report;
}

TEST(Runner, UnusableOutputDirectoryFailsBeforeTheRun) {
  const fs::path base = freshDir("blocked");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  const ScenarioSpec spec = loadScenarioString(kDiamond, "diamond.yaml");
  RunOptions options;
  options.out_dir = (base / "file" / "sub").string();
  options.quiet = true;
  EXPECT_THROW(runScenario(spec, options), std::runtime_error);
}

TEST(Runner, FormationWithoutNeighboursRuns) {
  // `neighbors: none`: every J_i empty; each robot is pulled to its place by the leader alone.
  const ScenarioSpec spec = loadScenarioString(kDiamond, "diamond.yaml",
                                               LoadOptions{{"formation.neighbors=none", "sim.duration=5"}, {}});
  ASSERT_EQ(spec.formation.formation.neighbors.size(), 6u);
  const fs::path dir = freshDir("no_neighbours");
  EXPECT_EQ(run(spec, dir), kExitOk);
  EXPECT_TRUE(metricsOf(dir)["complete"].get<bool>());
}
