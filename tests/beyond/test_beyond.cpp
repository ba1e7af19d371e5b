// Beyond the thesis (issue 8): the claims of scenarios/beyond/*.yaml, checked on the runs'
// metrics, and `formsim sweep` end to end.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "sim/run.hpp"
#include "scenario/error.hpp"
#include "scenario/loader.hpp"
#include "tests/common/shell.hpp"
#include "tests/common/files.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string scenario(const std::string& name) { return std::string(FORMSIM_SCENARIOS) + "/" + name + ".yaml"; }

// Runs a scenario with overrides and a seed in-process; returns its metrics.json.
json run(const std::string& name, const std::vector<std::string>& overrides, std::uint64_t seed,
         const std::string& tag) {
  LoadOptions options;
  options.overrides = overrides;
  options.seed = seed;
  const ScenarioSpec spec = loadScenarioFile(scenario(name), options);
  RunOptions ro;
  ro.out_dir = std::string(FORMSIM_TEST_OUT) + "/" + name + "_" + tag + "_seed" + std::to_string(seed);
  ro.force = true;  // the folder keeps the previous ctest's run of the same case: replace it
  ro.quiet = true;
  const int code = runScenario(spec, ro);
  EXPECT_TRUE(code == kExitOk || code == kExitExpectationFailed) << name << " exit " << code;
  return json::parse(test::readFile(fs::path(ro.out_dir) / "metrics.json"));
}

// ---- dynamic neighbourhood -----------------------------------------------------------------
// The thesis's controllers feel only J_i: robots crossing the group to reach their places
// collide. With controller.avoid_robots on, none does. Eight seeds each (the scenario files
// give the reasons for radius and gain; docs/beyond.md has the 20-seed figures).
void checkCrossing(const std::string& name) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const json off = run(name, {"controller.avoid_robots.enabled=false"}, seed, "off");
    const json on = run(name, {"controller.avoid_robots.enabled=true"}, seed, "on");
    EXPECT_GT(off["collisions"]["robot_robot"].get<int>(), 0) << name << " seed " << seed;
    EXPECT_EQ(on["collisions"]["robot_robot"].get<int>(), 0) << name << " seed " << seed;
    EXPECT_EQ(on["collisions"]["robot_obstacle"].get<int>(), 0) << name << " seed " << seed;
    // Avoidance keeps the chassis apart (2 × 0.4 m radius), with some margin.
    EXPECT_GT(on["min_robot_distance"].get<double>(), 0.85) << name << " seed " << seed;
  }
}

TEST(DynamicNeighbourhood, PotentialControllerNonNeighboursCollideOffNotOn) { checkCrossing("crossing_potential"); }

TEST(DynamicNeighbourhood, GraphControllerNonNeighboursCollideOffNotOn) { checkCrossing("crossing_graph"); }

TEST(DynamicNeighbourhood, PotentialCircleStillFormsWithAvoidanceOn) {
  // The radius (2 m) is below the circle's chord (2.6 m): formed, nobody is pushed.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const json on = run("crossing_potential", {"controller.avoid_robots.enabled=true"}, seed, "form");
    EXPECT_LT(on["formation_error"]["final"].get<double>(), 0.1) << "seed " << seed;
  }
}

// ---- leader pacing ---------------------------------------------------------------------------
TEST(LeaderPacing, PassageAtSpeedLargestErrorFallsAndNoRobotFallsBehind) {
  // 8 m passage, rotation on, leader at 0.8 m/s: the circle is held up at the entrance.
  const std::vector<std::string> base = {"leader.speed=0.8"};
  auto with = [&](const char* extra) {
    auto v = base;
    v.push_back(extra);
    return v;
  };
  const json off = run("passage_paced", with("leader.pacing.enabled=false"), 1, "off");
  const json on = run("passage_paced", with("leader.pacing.enabled=true"), 1, "on");
  const double fe_off = off["formation_error"]["max"], fe_on = on["formation_error"]["max"];
  const double rob_off = off["max_robot_error"]["value"], rob_on = on["max_robot_error"]["value"];
  EXPECT_LT(fe_on, fe_off - 0.3);   // measured 4.37 vs 4.89 m
  EXPECT_LT(rob_on, rob_off - 0.8);  // measured 5.89 vs 7.03 m
  EXPECT_EQ(on["collisions"]["robot_obstacle"].get<int>(), 0);
  EXPECT_LE(on["collisions"]["robot_robot"].get<int>(), off["collisions"]["robot_robot"].get<int>());
  // The paced leader still arrives, and the circle re-forms.
  EXPECT_FALSE(on["converged_time"].is_null());
  EXPECT_LT(on["formation_error"]["final"].get<double>(), 0.1);
}

TEST(LeaderPacing, WithoutRotationTheLeaderWaitsInsteadOfLeavingTheGroup) {
  // Without the rotation the circle cannot enter the 8 m passage (docs/model.md §2). Unpaced,
  // the leader walks on and leaves the group tens of metres behind; paced, it waits at the
  // entrance (stop_error 4 m) and no robot is left far behind, though it never gets through.
  const json off = run("passage_paced", {"controller.rotate_obstacle_force=false", "leader.pacing.enabled=false"}, 1, "norot_off");
  const json on = run("passage_paced", {"controller.rotate_obstacle_force=false", "leader.pacing.enabled=true"}, 1, "norot_on");
  EXPECT_GT(off["max_robot_error"]["value"].get<double>(), 40.0);  // measured 54.7 m
  EXPECT_LT(on["max_robot_error"]["value"].get<double>(), 10.0);   // measured 8.6 m
  EXPECT_LT(on["formation_error"]["max"].get<double>(), 6.0);      // measured 4.97 m (vs 37.3)
}

// ---- planned leader path -------------------------------------------------------------------
double pathClearance(const ScenarioSpec& spec) {
  double best = 1e300;
  const auto& w = spec.leader.waypoints;
  for (std::size_t k = 1; k < w.size(); ++k)
    for (int i = 0; i <= 400; ++i) {
      const Vec2 p = w[k - 1] + (w[k] - w[k - 1]) * (i / 400.0);
      for (const Obstacle& o : spec.obstacles) best = std::min(best, signedDistance(o, p));
    }
  return best;
}

TEST(PlannedLeader, KeepsTheFormationsRadiusWhereTheWayAroundIsFree) {
  const ScenarioSpec spec = loadScenarioFile(scenario("passage_planned"));
  ASSERT_GE(spec.leader.waypoints.size(), 3u);
  EXPECT_EQ(spec.leader.waypoints.front(), Vec2(-25, 0));
  EXPECT_EQ(spec.leader.waypoints.back(), Vec2(50, 12));
  EXPECT_GE(pathClearance(spec), 6.4 - 1e-6);  // 6 m circle + 0.4 m chassis
  for (const std::string& w : spec.warnings) EXPECT_EQ(w.find("squeeze"), std::string::npos) << w;
}

TEST(PlannedLeader, SqueezesThroughThePassageWhenItIsTheOnlyWay) {
  const ScenarioSpec spec = loadScenarioFile(scenario("passage_planned_squeeze"));
  bool warned = false;
  for (const std::string& w : spec.warnings) warned = warned || w.find("must squeeze") != std::string::npos;
  EXPECT_TRUE(warned);
  const double c = pathClearance(spec);
  EXPECT_GE(c, 5.0 - 2e-3);  // half the 10 m passage, to the bisection's tolerance
  EXPECT_LE(c, 5.0 + 1e-6);
}

std::string loadError(const std::string& yaml) {
  try {
    loadScenarioString(yaml, "t");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(PlannedLeader, LoaderErrors) {
  const std::string head = "name: t\nrobots: {count: 2, start: [[-20, 3, 0], [-20, -3, 0]]}\nformation: {shape: line}\n"
                           "controller: {type: potential}\n";
  EXPECT_NE(loadError(head + "leader: {path: [[0,0],[1,0]], plan: {start: [0,0], goal: [1,0]}, speed: 1}\n")
                .find("plan"),
            std::string::npos);
  EXPECT_NE(loadError(head + "leader: {plan: {start: [0,0], goal: [5,0], clearance: wide}, speed: 1}\n")
                .find("or the word formation"),
            std::string::npos);
  EXPECT_NE(loadError(head + "leader: {plan: {start: [0,0], goal: [20,0], clearance: 1}, speed: 1}\n"
                             "obstacles:\n  - wall: {points: [[18,-2],[22,-2],[22,2],[18,2]], closed: true}\n")
                .find("no path from start to goal"),
            std::string::npos);
  EXPECT_NE(loadError(head + "leader: {plan: {start: [0,0], goal: [5,0]}}\n").find("speed"), std::string::npos);
  const ScenarioSpec ok = loadScenarioString(
      head + "leader: {plan: {start: [-10,0], goal: [10,0], clearance: 1}, speed: 1}\n"
             "obstacles:\n  - box: {center: [0, 0], size: [4, 2]}\n",
      "t");
  EXPECT_GT(ok.leader.waypoints.size(), 2u);
  EXPECT_GE(pathClearance(ok), 1.0 - 1e-6);
  // "formation": the formation's radius (a 2-robot line of spacing 2: 1 m) + chassis 0.4 m.
  const ScenarioSpec f = loadScenarioString(
      head + "leader: {plan: {start: [-10,0], goal: [10,0], clearance: formation}, speed: 1}\n"
             "obstacles:\n  - box: {center: [0, 0], size: [4, 2]}\n",
      "t");
  EXPECT_GE(pathClearance(f), 1.4 - 1e-6);
  EXPECT_LT(pathClearance(f), 1.4 + 0.05);
}

// ---- formsim sweep ---------------------------------------------------------------------------
using Result = test::ShellResult;

Result sh(const std::string& command) { return test::shell(command); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

TEST(Sweep, RunsEveryCombinationEmitsJobsAndCollectsTheSameSummary) {
  const fs::path dir = fs::path(FORMSIM_TEST_OUT) / "sweep";
  fs::remove_all(dir);
  const std::string bin = FORMSIM_BIN;
  // 2 values × 2 seeds of a 5 s crossing.
  const std::string args = scenario("crossing_potential") +
                           " --seeds 2 --vary controller.avoid_robots.enabled=false,true --vary sim.duration=5:5:1 --jobs 2";
  const Result r = sh(bin + " sweep " + args + " --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = lines(test::readFile(dir / "summary.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0],
            "index,controller.avoid_robots.enabled,sim.duration,seed,exit_code,status,collisions_rr,collisions_ro,"
            "formation_error_final,formation_error_max,converged_time,wall_seconds,success,run");
  const char* expect[4][3] = {{"false", "5", "1"}, {"false", "5", "2"}, {"true", "5", "1"}, {"true", "5", "2"}};
  for (int k = 0; k < 4; ++k) {
    const auto f = fields(rows[k + 1]);
    ASSERT_EQ(f.size(), 14u) << rows[k + 1];
    EXPECT_EQ(f[0], std::to_string(k));  // combination order, not completion order
    EXPECT_EQ(f[1], expect[k][0]);
    EXPECT_EQ(f[2], expect[k][1]);
    EXPECT_EQ(f[3], expect[k][2]);
    EXPECT_EQ(f[4], "0");
    EXPECT_EQ(f[5], "complete");
    // The row's numbers are the run's own metrics.
    const json m = json::parse(test::readFile(dir / "runs" / f[13] / "metrics.json"));
    EXPECT_EQ(f[6], std::to_string(m["collisions"]["robot_robot"].get<int>()));
    EXPECT_NEAR(std::stod(f[9]), m["formation_error"]["max"].get<double>(), 1e-6);
    EXPECT_DOUBLE_EQ(m["sim_seconds"].get<double>(), 5.0);
  }
  // Seed k of the sweep is `--seed k`: the same run as formsim run --seed 1 from the file.
  EXPECT_EQ(fields(rows[1])[13], "0_controller.avoid_robots.enabled=false_sim.duration=5_seed1");

  // --collect rebuilds exactly the same summary from the folders.
  const std::string before = test::readFile(dir / "summary.csv");
  fs::remove(dir / "summary.csv");
  const Result c = sh(bin + " sweep --quiet --collect " + dir.string());
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_EQ(test::readFile(dir / "summary.csv"), before);

  // --emit-jobs: one formsim run line per run, same order and folders; running one line
  // reproduces that run's metrics (apart from the wall-clock time).
  const fs::path jobs_dir = fs::path(FORMSIM_TEST_OUT) / "sweep_jobs";
  fs::remove_all(jobs_dir);
  const Result e = sh(bin + " sweep " + args + " --quiet --out " + jobs_dir.string() + " --emit-jobs " +
                      (jobs_dir.string() + ".txt") + " --program formsim");
  ASSERT_EQ(e.code, 0) << e.output;
  const auto jl = lines(test::readFile(jobs_dir.string() + ".txt"));
  ASSERT_EQ(jl.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(jl[k].rfind("formsim run ", 0), 0u) << jl[k];
    EXPECT_NE(jl[k].find("--seed " + std::string(expect[k][2]) + " "), std::string::npos) << jl[k];
    EXPECT_NE(jl[k].find("--set controller.avoid_robots.enabled=" + std::string(expect[k][0])), std::string::npos);
    EXPECT_NE(jl[k].find(fields(rows[k + 1])[13]), std::string::npos) << jl[k];
  }
  EXPECT_FALSE(fs::exists(jobs_dir / "runs"));  // nothing was run
  const std::string line3 = bin + jl[3].substr(std::string("formsim").size());
  ASSERT_EQ(sh(line3).code, 0);
  json a = json::parse(test::readFile(dir / "runs" / fields(rows[4])[13] / "metrics.json"));
  json b = json::parse(test::readFile(jobs_dir / "runs" / fields(rows[4])[13] / "metrics.json"));
  a.erase("wall_seconds");
  b.erase("wall_seconds");
  EXPECT_EQ(a, b);
  // Collect on the emitted sweep: the one finished run has its row, the others are empty.
  ASSERT_EQ(sh(bin + " sweep --quiet --collect " + jobs_dir.string()).code, 0);
  const auto cr = lines(test::readFile(jobs_dir / "summary.csv"));
  ASSERT_EQ(cr.size(), 5u);
  EXPECT_EQ(fields(cr[4])[5], "complete");
  EXPECT_EQ(fields(cr[1])[4], "");
}

TEST(Sweep, BadVaryIsExit2WithAClearMessage) {
  const std::string bin = FORMSIM_BIN;
  const std::string base = bin + " sweep " + scenario("crossing_potential") + " --seeds 1 --out " +
                           (fs::path(FORMSIM_TEST_OUT) / "sweep_bad").string() + " --vary ";
  for (const char* bad : {"controller.k_vl", "controller.k_vl=1:2", "controller.k_vl=a:2:3", "controller.k_vl=1:2:0",
                          "controller.k_vl=1:2:2.5", "=1,2", "controller.k_vl=1,,2", "controller..k=1"}) {
    const Result r = sh(base + "'" + bad + "'");
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("expected KEY=A:B:STEPS"), std::string::npos) << bad << ": " << r.output;
  }
  // A well-formed axis the loader rejects (unknown key) is also exit 2, before anything runs.
  const Result r = sh(base + "controller.k_typo=1,2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("k_typo"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(FORMSIM_TEST_OUT) / "sweep_bad" / "runs"));
}

}  // namespace
}  // namespace formsim
