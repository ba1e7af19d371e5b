// A stranger's run folder whose scenario.json holds values that parse but cannot be worked
// through (issue 26): `sim.dt: 1e-300` hung render; a 10^6-point polygon or a 50 MB name made
// render and plot run for minutes. The readers now check what follows from the values (step
// and frame counts, contact steps, polygon sizes, robot counts) before any work, with a message
// naming the file and key (exit 2), and show at most 200 bytes of a name. And a YAML document
// nested deeper than the scenario format's limit is refused at its line:col with the limit,
// not with yaml-cpp's "bad file".

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "os/process.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Result {
  int code = -1;
  std::string err;
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path workDir(const std::string& tag) {
  const fs::path d = fs::path(::testing::TempDir()) / "formsim_bounded_folders" /
                     (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Result formsim(const std::vector<std::string>& args, const fs::path& dir) {
  std::string cmd = FORMSIM_BIN;
  for (const std::string& a : args) cmd += " '" + a + "'";
  const fs::path err = dir / "stderr.txt";
  const int status = std::system((cmd + " >/dev/null 2>'" + err.string() + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), readFile(err)};
}

/// A finished run of two robots (1 s), to be edited.
fs::path runFolder(const fs::path& dir) {
  const fs::path scenario = dir / "two.yaml";
  std::ofstream(scenario) << "name: two\nrobots: {count: 2, start: [[0, 0, 0], [0, 1, 0]]}\n"
                             "formation: {shape: line, spacing: 1}\ncontroller: {type: potential}\n"
                             "leader: {position: [1, 0]}\nsim: {dt: 0.05, duration: 1}\n"
                             "obstacles: [{box: {center: [5, 5], size: [1, 1]}}]\n";
  const fs::path run = dir / "run";
  EXPECT_EQ(formsim({"run", scenario.string(), "--out", run.string(), "--quiet"}, dir).code, 0);
  return run;
}

json load(const fs::path& p) { return json::parse(readFile(p)); }
void save(const fs::path& p, const json& j) { std::ofstream(p, std::ios::binary) << j.dump(); }

void expectRefused(const Result& r, const std::string& key, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("scenario.json: '" + key + "'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(BoundedFolders, RenderRefusesATimeStepThatMakesMoreStepsThanAnyRun) {
  const fs::path dir = workDir("");
  const fs::path run = runFolder(dir);
  json s = load(run / "scenario.json");
  s["sim"]["dt"] = 1e-300;  // 1e300 steps: render walked them one by one, for ever
  save(run / "scenario.json", s);
  expectRefused(formsim({"render", run.string(), "--quiet"}, dir), "sim.duration",
                "expected at most 1000000000 steps (duration / dt), found 1 s / 1e-300 s = 1e+300");
  s["sim"]["dt"] = 1e-3;
  s["sim"]["duration"] = 1e7;  // 1e10 steps, above the scenario format's 1e9
  save(run / "scenario.json", s);
  expectRefused(formsim({"render", run.string(), "--quiet"}, dir), "sim.duration", "found 10000000 s / 0.001 s = 1e+10");
  s["sim"]["dt"] = 2.0;  // the format's range is (0, 1]
  s["sim"]["duration"] = 10.0;
  save(run / "scenario.json", s);
  expectRefused(formsim({"render", run.string(), "--quiet"}, dir), "sim.dt", "expected a time step in (0, 1] s, found 2");
  EXPECT_FALSE(fs::exists(run / "render"));
}

TEST(BoundedFolders, RenderRefusesAContactOutsideTheRun) {
  const fs::path dir = workDir("");
  const fs::path run = runFolder(dir);
  json m = load(run / "metrics.json");
  m["collisions"]["events"] = json::array({{{"time", 1e300}, {"kind", "robot_robot"}, {"robots", {0, 1}}}});
  save(run / "metrics.json", m);
  const Result r = formsim({"render", run.string(), "--quiet"}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("'collisions.events[0].time': expected a time in the run, 0..1.05 s"), std::string::npos) << r.err;
}

TEST(BoundedFolders, EveryReaderRefusesAPolygonOfAMillionPoints) {
  const fs::path dir = workDir("");
  const fs::path run = runFolder(dir);
  json s = load(run / "scenario.json");
  // A convex polygon of 10^6 points on a circle, written as text (a JSON tree of them is slow).
  std::string points = "[";
  char buf[64];
  for (int k = 0; k < 1000000; ++k) {
    std::snprintf(buf, sizeof buf, "%s[%.9f,%.9f]", k == 0 ? "" : ",", 5 + std::cos(k * 6.283185307179586e-6),
                  5 + std::sin(k * 6.283185307179586e-6));
    points += buf;
  }
  s["obstacles"] = json::array({{{"kind", "polygon"}, {"points", "@POINTS@"}}});
  std::string text = s.dump();
  text.replace(text.find("\"@POINTS@\""), 10, points + "]");
  std::ofstream(run / "scenario.json", std::ios::binary) << text;
  for (const char* command : {"render", "plot", "view"}) {
    SCOPED_TRACE(command);
    expectRefused(formsim({command, run.string()}, dir), "obstacles[0].points",
                  "expected a polygon of 3 to 8 points (the scenario format's), found 1000000");
  }
}

TEST(BoundedFolders, EveryReaderRefusesARobotCountNoRunHas) {
  const fs::path dir = workDir("");
  const fs::path run = runFolder(dir);
  json s = load(run / "scenario.json");
  s["count"] = 2000000000;  // sized vectors of 2e9 robots before the rows were read
  save(run / "scenario.json", s);
  for (const char* command : {"render", "plot", "view"}) {
    SCOPED_TRACE(command);
    expectRefused(formsim({command, run.string()}, dir), "count", "expected 1 to 100000 robots, found 2000000000");
  }
}

TEST(BoundedFolders, AHugeNameIsCutInTitles) {
  if (formsim::os::findProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = workDir("");
  const fs::path run = runFolder(dir);
  json s = load(run / "scenario.json");
  s["name"] = std::string(50 << 20, 'N');  // 50 MB: each frame and plot title measured all of it
  save(run / "scenario.json", s);
  EXPECT_EQ(formsim({"plot", run.string()}, dir).code, 0);
  const std::string script = readFile(run / "plots/trajectory.gp");
  EXPECT_NE(script.find(std::string(200, 'N') + "..."), std::string::npos);
  EXPECT_EQ(script.find(std::string(201, 'N')), std::string::npos) << "the title holds at most 200 bytes of the name";
  EXPECT_LT(fs::file_size(run / "plots/trajectory.gp"), 100000u);
  EXPECT_EQ(formsim({"render", run.string(), "--quiet", "--size", "320x240"}, dir).code, 0);
  EXPECT_TRUE(fs::exists(run / "render/frames/frame_000000.png"));
}

TEST(BoundedFolders, DeepYamlNestingIsRefusedAtItsPlaceWithTheLimit) {
  const fs::path dir = workDir("");
  const fs::path file = dir / "deep.yaml";
  std::ofstream(file) << "name: deep\nrobots: " << std::string(1000000, '[') << std::string(1000000, ']') << "\n";
  const Result r = formsim({"validate", file.string()}, dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("deep.yaml:2:72: maps and lists are nested more than 64 deep here"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad file"), std::string::npos) << r.err;
  // Block style, and a --set value, alike.
  std::string block = "name: deep\n";
  for (int k = 0; k < 70; ++k) block += std::string(static_cast<std::size_t>(2 * k), ' ') + "k" + std::to_string(k) + ":\n";
  std::ofstream(dir / "block.yaml") << block;
  const Result b = formsim({"validate", (dir / "block.yaml").string()}, dir);
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("block.yaml:66:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("nested more than 64 deep"), std::string::npos) << b.err;
  const fs::path good = fs::path(FORMSIM_SOURCE_DIR) / "tests/scenarios_good/minimal.yaml";
  const Result o = formsim({"validate", good.string(), "--set", "name=" + std::string(100, '[') + std::string(100, ']')}, dir);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("nested more than 64 deep"), std::string::npos) << o.err;
}

}  // namespace
