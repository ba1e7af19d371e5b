// The shape measures of a whole run (issue 14): a folded formation under the graph law has
// every edge at its length and is still not converged; a correct formation turned by 90° is
// converged and re-formed although its translation-only shape error reads metres. The
// folded configuration is built from the loader's own `neighbors: rigid` graph of a
// 20-robot V, so the test holds for whatever minimally rigid graph the loader chooses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics.hpp"
#include "core/procrustes.hpp"
#include "scenario/loader.hpp"
#include "sim/run.hpp"
#include "tests/common/files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace formsim {
namespace {

constexpr double kHandle = 0.2;  // robot.handle_length of the scenarios below [m]

/// A 20-robot V under the graph law with a minimally rigid graph, robots starting (at rest,
/// heading 0) with their handle points at `handles`; the law has nothing to correct when
/// every edge is at its length, so they stay there.
std::string scenarioWithHandles(const std::vector<Vec2>& handles) {
  std::ostringstream y;
  y.precision(17);
  y << "name: folded_v\nsim: {dt: 0.02, duration: 2}\nrobot: {radius: 0.4, handle_length: " << kHandle << "}\n"
    << "robots:\n  count: " << handles.size() << "\n  start: [";
  for (std::size_t i = 0; i < handles.size(); ++i)
    y << (i ? ", " : "") << "[" << handles[i].x() - kHandle << ", " << handles[i].y() << ", 0]";
  y << "]\nformation: {shape: v, spacing: 2.5, angle_deg: 30, neighbors: rigid}\n"
    << "controller: {type: graph, u_max: 1.0, lambda1: 0.5}\nleader: {position: [0, 0]}\n"
    << "output: {convergence_tolerance: 0.05}\n";
  return y.str();
}

/// The loader's V and its rigid graph (the starts do not matter for those: a row of robots).
ScenarioSpec probeV() {
  std::vector<Vec2> row;
  for (int i = 0; i < 20; ++i) row.push_back(Vec2(3.0 * i, 0));
  return loadScenarioString(scenarioWithHandles(row), "probe.yaml");
}

json run(const std::string& name, const std::string& yaml) {
  const ScenarioSpec spec = loadScenarioString(yaml, name + ".yaml");
  const fs::path dir = fs::path(::testing::TempDir()) / ("formsim_shape_" + name);
  fs::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  EXPECT_EQ(runScenario(spec, o), kExitOk);
  return json::parse(test::readFile(dir / "metrics.json"));
}

/// p reflected across the line through a and b.
Vec2 reflect(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized();
  const Vec2 d = p - a;
  return a + 2 * d.dot(u) * u - d;
}

TEST(ShapeMetrics, FoldedRigidVHasItsEdgesAndIsNotConverged) {
  const ScenarioSpec v = probeV();
  const std::vector<Vec2>& o = v.formation.formation.offsets;
  ASSERT_EQ(o.size(), 20u);
  std::map<int, std::vector<int>> adjacent;
  for (const Edge& e : v.formation.edges) {
    adjacent[e.i].push_back(e.j);
    adjacent[e.j].push_back(e.i);
  }
  // A minimally rigid graph of a V: fold one robot that hangs on exactly two others over the
  // line through them. Its two edges keep their lengths (a reflection is an isometry), every
  // other robot stays: all edge lengths are exact, the shape is another one.
  std::vector<Vec2> folded;
  for (const auto& [i, nbrs] : adjacent) {
    std::vector<int> distinct = nbrs;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() != 2) continue;
    const Vec2 moved = reflect(o[static_cast<std::size_t>(i)], o[static_cast<std::size_t>(distinct[0])],
                               o[static_cast<std::size_t>(distinct[1])]);
    bool clear = (moved - o[static_cast<std::size_t>(i)]).norm() > 1.0;
    for (std::size_t k = 0; k < o.size(); ++k)
      clear = clear && (k == static_cast<std::size_t>(i) || (moved - o[k]).norm() > 1.2);
    if (!clear) continue;
    folded = o;
    folded[static_cast<std::size_t>(i)] = moved;
    break;
  }
  ASSERT_FALSE(folded.empty()) << "no robot of the rigid V's graph hangs on two others with room to fold";
  for (Vec2& p : folded) p += Vec2(30, -12);  // anywhere: the measures ignore translation
  ASSERT_LT(edgeDistanceError(folded, v.formation.edges), 1e-12);
  const double expected = procrustesFit(folded, o).error_mirrored;
  ASSERT_GT(expected, 0.1);

  const json m = run("folded", scenarioWithHandles(folded));
  EXPECT_LT(m["formation_error"]["final"].get<double>(), 1e-6);  // the edges: all at their length
  EXPECT_LT(m["max_relative_edge_error"].get<double>(), 1e-6);
  EXPECT_TRUE(m["converged_time"].is_null()) << "a folded V is not converged";
  EXPECT_FALSE(m["reformed"].get<bool>());
  EXPECT_NEAR(m["procrustes_error_mirrored"]["final"].get<double>(), expected, 1e-6);
  EXPECT_GE(m["procrustes_error"]["final"].get<double>(), m["procrustes_error_mirrored"]["final"].get<double>());
}

TEST(ShapeMetrics, RotatedCorrectVIsConvergedAndReformed) {
  const ScenarioSpec v = probeV();
  std::vector<Vec2> turned;
  for (const Vec2& p : v.formation.formation.offsets) turned.push_back(rotate(p, std::numbers::pi / 2) + Vec2(-4, 7));
  const json m = run("turned", scenarioWithHandles(turned));
  EXPECT_EQ(m["converged_time"].get<double>(), 0.0);
  EXPECT_TRUE(m["reformed"].get<bool>());
  EXPECT_LT(m["procrustes_error"]["final"].get<double>(), 1e-6);
  EXPECT_NEAR(m["procrustes_scale"]["final"].get<double>(), 1.0, 1e-6);
  EXPECT_GT(m["shape_error"]["final"].get<double>(), 5.0);  // translation-only: sees the turn
}

TEST(ShapeMetrics, MirroredCorrectVIsConvergedButNotReformed) {
  // A mirror image has every distance of the shape: the graph law cannot tell it apart, so it
  // converges; it is not the formation the right way round.
  const ScenarioSpec v = probeV();
  std::vector<Vec2> mirrored;
  for (const Vec2& p : v.formation.formation.offsets) mirrored.push_back(Vec2(-p.x(), p.y()) + Vec2(3, 3));
  const json m = run("mirrored", scenarioWithHandles(mirrored));
  EXPECT_EQ(m["converged_time"].get<double>(), 0.0);
  EXPECT_FALSE(m["reformed"].get<bool>());
  EXPECT_LT(m["procrustes_error_mirrored"]["final"].get<double>(), 1e-6);
  EXPECT_GT(m["procrustes_error"]["final"].get<double>(), 0.5);
}

TEST(ShapeMetrics, SeriesCsvEndsWithTheProcrustesColumns) {
  const ScenarioSpec v = probeV();
  run("series", scenarioWithHandles(v.formation.formation.offsets));
  const std::string text = test::readFile(fs::path(::testing::TempDir()) / "formsim_shape_series" / "series.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header,
            "t,formation_error,shape_error,min_robot_distance,min_obstacle_clearance,procrustes_error,"
            "procrustes_error_mirrored,procrustes_scale");
  // The first row: at the offsets (to Box2D's single-precision positions), so errors 0 and
  // scale 1 in the last three fields.
  const std::string row = text.substr(header.size() + 1, text.find('\n', header.size() + 1) - header.size() - 1);
  std::vector<std::string> fields;
  std::stringstream ss(row);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 8u) << row;
  EXPECT_LT(std::abs(std::stod(fields[5])), 1e-5);
  EXPECT_LT(std::abs(std::stod(fields[6])), 1e-5);
  EXPECT_NEAR(std::stod(fields[7]), 1.0, 1e-6);
}

}  // namespace
}  // namespace formsim
