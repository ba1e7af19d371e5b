// sensed.csv and rays.csv (output.sensing, docs/outputs.md): written only when asked, at the
// trajectory's times, with points where the geometry puts them.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/loader.hpp"
#include "sim/run.hpp"
#include "tests/common/run_files.hpp"

namespace fs = std::filesystem;
using namespace formsim;

namespace {

// One robot at the origin facing +x; the box's left face is the line x = 2. Four rays of 3 m:
// ray 0 (along +x) hits the face 2 m ahead, rays 1..3 (+y, -x, -y) see nothing.
const char* kFacingWall = R"(
name: facing_wall
sim: {dt: 0.01, duration: 0.05}
robot: {sensor: {rays: 4, range: 3.0}}
robots:
  count: 1
  start: [[0, 0, 0]]
formation: {shape: offsets, offsets: [[0, 0]]}
controller: {type: potential}
leader: {position: [0, 0]}
obstacles:
  - {box: {center: [3, 0], size: [2, 10]}}
output: {trajectory_every: 2, sensing: true}
)";

struct Row {
  double t;
  int robot;
  double x, y;
};

std::vector<Row> readRows(const fs::path& path) {
  std::istringstream in(test::readFile(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,robot,x,y") << path;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    char c1, c2, c3;
    std::istringstream f(line);
    f >> r.t >> c1 >> r.robot >> c2 >> r.x >> c3 >> r.y;
    EXPECT_TRUE(f && c1 == ',' && c2 == ',' && c3 == ',') << line;
    rows.push_back(r);
  }
  return rows;
}

/// trajectory.csv's times and axle positions of robot 0.
std::map<double, std::pair<double, double>> axles(const fs::path& path) {
  std::istringstream in(test::readFile(path));
  std::string line;
  std::getline(in, line);
  std::map<double, std::pair<double, double>> out;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string t, robot, x, y;
    std::getline(f, t, ',');
    std::getline(f, robot, ',');
    std::getline(f, x, ',');
    std::getline(f, y, ',');
    out[std::stod(t)] = {std::stod(x), std::stod(y)};
  }
  return out;
}

}  // namespace

TEST(SensingFiles, RaysAndSensedPointsAreWhereTheWallIsAtTheTrajectorysTimes) {
  const ScenarioSpec spec = loadScenarioString(kFacingWall, "facing_wall.yaml");
  const fs::path dir = test::freshDir("sensing", "wall");
  ASSERT_EQ(test::runQuiet(spec, dir), kExitOk);
  const auto axle = axles(dir / "trajectory.csv");
  // Steps 0, 2, 4 and the last (5).
  ASSERT_EQ(axle.size(), 4u);

  const std::vector<Row> rays = readRows(dir / "rays.csv");
  ASSERT_EQ(rays.size(), 4u * 4u);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const Row& r = rays[k];
    ASSERT_EQ(axle.count(r.t), 1u) << "ray row at a time trajectory.csv does not have: " << r.t;
    EXPECT_EQ(r.robot, 0);
    const auto [ax, ay] = axle.at(r.t);
    if (k % 4 == 0) {
      EXPECT_NEAR(r.x, 2.0, 1e-4) << "ray 0 ends on the box's face";
    } else {
      EXPECT_NEAR(std::hypot(r.x - ax, r.y - ay), 3.0, 1e-4) << "ray " << k % 4 << " has its full range";
    }
  }
  const std::vector<Row> sensed = readRows(dir / "sensed.csv");
  ASSERT_EQ(sensed.size(), 4u) << "one obstacle sensed at each recorded time";
  for (const Row& s : sensed) {
    ASSERT_EQ(axle.count(s.t), 1u);
    EXPECT_NEAR(s.x, 2.0, 1e-4);
    EXPECT_NEAR(s.y, axle.at(s.t).second, 1e-3);
  }
}

TEST(SensingFiles, NotWrittenUnlessAskedAndTheOtherFilesAreTheSameBytes) {
  ScenarioSpec spec = loadScenarioString(kFacingWall, "facing_wall.yaml");
  const fs::path with = test::freshDir("sensing", "with");
  ASSERT_EQ(test::runQuiet(spec, with), kExitOk);
  spec.output.sensing = false;
  // Into a folder holding an earlier run's sensing files, with --force: they go.
  const fs::path without = test::freshDir("sensing", "without");
  fs::create_directories(without);
  fs::copy_file(with / "rays.csv", without / "rays.csv");
  fs::copy_file(with / "sensed.csv", without / "sensed.csv");
  EXPECT_ANY_THROW(test::runQuiet(spec, without));  // refused without --force: another run's files
  EXPECT_TRUE(fs::exists(without / "sensed.csv"));
  ASSERT_EQ(test::runQuiet(spec, without, true), kExitOk);
  EXPECT_FALSE(fs::exists(without / "sensed.csv"));
  EXPECT_FALSE(fs::exists(without / "rays.csv"));
  for (const char* name : {"trajectory.csv", "leader.csv", "series.csv"}) {
    EXPECT_EQ(test::readFile(with / name), test::readFile(without / name)) << name;
  }
}
