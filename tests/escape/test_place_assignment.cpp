// Places given anew (controller.escape.reassign_period, core/place_assignment.hpp): the exact
// assignment against every permutation, its non-crossing lines (CAPT's property), the tie and
// group rules, and the closed loop: swapped robots take each other's places, their neighbours
// follow the places, a robot outside a ring re-forms without the opening, and places.csv,
// metrics.json and the frames replayed from the folder say who held what.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/place_assignment.hpp"
#include "core/rng.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"
#include "tests/common/files.hpp"
#include "tests/common/shell.hpp"
#include "tests/escape/closed_loop.hpp"

namespace formsim {
namespace {

double totalCost(const std::vector<double>& cost, int n, const std::vector<int>& col) {
  double sum = 0.0;
  for (int r = 0; r < n; ++r) sum += cost[static_cast<std::size_t>(r * n + col[static_cast<std::size_t>(r)])];
  return sum;
}

bool isPermutation(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] != static_cast<int>(i)) return false;
  return true;
}

TEST(PlaceAssignment, TheLeastCostOfAllPermutations) {
  Rng rng(7);
  for (int n = 0; n <= 7; ++n) {
    for (int trial = 0; trial < 40; ++trial) {
      std::vector<double> cost(static_cast<std::size_t>(n * n));
      // Half the trials with small integers, so that ties are frequent.
      for (double& c : cost) c = trial % 2 ? rng.uniform(-5.0, 20.0) : std::floor(rng.uniform(0.0, 4.0));
      const std::vector<int> col = minimumCostAssignment(cost, n);
      ASSERT_EQ(col.size(), static_cast<std::size_t>(n));
      ASSERT_TRUE(isPermutation(col));
      std::vector<int> perm(static_cast<std::size_t>(n));
      std::iota(perm.begin(), perm.end(), 0);
      double best = std::numeric_limits<double>::infinity();
      do best = std::min(best, totalCost(cost, n, perm));
      while (std::next_permutation(perm.begin(), perm.end()));
      if (n == 0) best = 0.0;
      EXPECT_NEAR(totalCost(cost, n, col), best, 1e-9) << "n = " << n << ", trial " << trial;
    }
  }
}

TEST(PlaceAssignment, AllEqualCostsGiveTheIdentity) {
  const int n = 6;
  const std::vector<double> cost(n * n, 3.0);
  const std::vector<int> col = minimumCostAssignment(cost, n);
  for (int r = 0; r < n; ++r) EXPECT_EQ(col[static_cast<std::size_t>(r)], r);
}

// The least distance between robots i and j when every robot moves along its straight line to
// its place in step (position (1 − s) h + s g, s from 0 to 1), sampled finely.
double closestInStep(const Vec2& hi, const Vec2& gi, const Vec2& hj, const Vec2& gj) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 1000; ++k) {
    const double s = k / 1000.0;
    least = std::min(least, ((1 - s) * (hi - hj) + s * (gi - gj)).norm());
  }
  return least;
}

TEST(PlaceAssignment, RobotsMovingInStepToTheirPlacesKeepApart) {
  // Turpin, Michael & Kumar (2014): with the least sum of squared distances every pair has
  // (h_i − h_j)·(g_i − g_j) >= 0 (else swapping their places makes the sum smaller), so robots
  // moving in step along their lines stay at least min(start gap, place gap) / √2 apart.
  Rng rng(11);
  int close_by_id = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 40;
    std::vector<Vec2> h, g;
    // Starts and places on jittered grids 2 m apart (random order), side by side.
    for (int i = 0; i < n; ++i) h.emplace_back(-20.0 + 2.0 * (i % 8) + rng.uniform(-0.3, 0.3), 2.0 * (i / 8) + rng.uniform(-0.3, 0.3));
    for (int i = 0; i < n; ++i) g.emplace_back(2.0 * (i % 5) + rng.uniform(-0.3, 0.3), 2.0 * (i / 5) + rng.uniform(-0.3, 0.3));
    for (int i = n - 1; i > 0; --i) std::swap(g[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(rng.uniform(0.0, i + 1.0))]);
    std::vector<int> id(n);
    std::iota(id.begin(), id.end(), 0);
    const std::vector<int> p = assignPlaces(h, g, {}, id);
    ASSERT_TRUE(isPermutation(p));
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
        const Vec2& ga = g[static_cast<std::size_t>(p[a])];
        const Vec2& gb = g[static_cast<std::size_t>(p[b])];
        EXPECT_GE((h[a] - h[b]).dot(ga - gb), -1e-9) << "trial " << trial << ": robots " << i << ", " << j;
        const double bound = std::min((h[a] - h[b]).norm(), (ga - gb).norm()) / std::sqrt(2.0);
        EXPECT_GE(closestInStep(h[a], ga, h[b], gb), bound - 1e-9) << "trial " << trial << ": robots " << i << ", " << j;
        if (closestInStep(h[a], g[a], h[b], g[b]) < 0.5) ++close_by_id;
      }
    }
  }
  EXPECT_GT(close_by_id, 0) << "by id some robots meet on the way (the test could fail)";
}

TEST(PlaceAssignment, AnEqualOptimumKeepsTheCurrentPlaces) {
  // Two robots on the perpendicular bisector of their two places: either assignment costs
  // the same, so neither order of the current places changes.
  const std::vector<Vec2> h = {{0.0, 1.0}, {0.0, -1.0}};
  const std::vector<Vec2> g = {{-1.0, 0.0}, {1.0, 0.0}};
  EXPECT_EQ(assignPlaces(h, g, {}, std::vector<int>{0, 1}), (std::vector<int>{0, 1}));
  EXPECT_EQ(assignPlaces(h, g, {}, std::vector<int>{1, 0}), (std::vector<int>{1, 0}));
  // Moved a little toward place 1, robot 0 takes it.
  const std::vector<Vec2> h2 = {{0.1, 1.0}, {0.0, -1.0}};
  EXPECT_EQ(assignPlaces(h2, g, {}, std::vector<int>{0, 1}), (std::vector<int>{1, 0}));
}

TEST(PlaceAssignment, RobotsTakePlacesOfTheirOwnGroupOnly) {
  // Robots 0 and 2 (group 0) stand on places 3 and 1 (group 1): they cannot take them.
  const std::vector<Vec2> g = {{0, 0}, {10, 0}, {0, 5}, {10, 5}};
  const std::vector<Vec2> h = {{10, 5}, {0, 0.2}, {10, 0.1}, {0, 5}};
  const std::vector<int> group = {0, 1, 0, 1};
  const std::vector<int> p = assignPlaces(h, g, group, std::vector<int>{0, 1, 2, 3});
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(group[static_cast<std::size_t>(p[i])], group[i]) << i;
  // Group 0 (places 0, 2): robot 0 at (10, 5) is nearer (0, 5), robot 2 at (10, 0.1) nearer (0, 0).
  EXPECT_EQ(p[0], 2);
  EXPECT_EQ(p[2], 0);
  // Group 1 (places 1, 3): robot 1 at (0, 0.2) nearer (10, 0)? |.|² 100.04 vs 100+23 => place 1.
  EXPECT_EQ(p[1], 1);
  EXPECT_EQ(p[3], 3);
}

// Three robots on a line at a leader at rest at the origin; robots 0 and 2 start on each
// other's places. Spring neighbours: 0–1, 1–2 (places).
std::string lineScenario() {
  return "name: swap\nsim: {dt: 0.05, duration: 60}\n"
         "robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 16, range: 3.0}}\n"
         "robots: {count: 3, start: [[3.8, 0, 0], [-0.2, 0, 0], [-4.2, 0, 0]]}\n"
         "formation: {shape: offsets, offsets: [[-4, 0], [0, 0], [4, 0]], neighbors: [[1], [0, 2], [1]]}\n"
         "controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.6, rotate_obstacle_force: false, "
         "saturation: 1.0, safety: {enabled: true}, escape: {enabled: true}}\n"
         "leader: {position: [0, 0]}\n";
}

TEST(PlaceAssignment, SwappedRobotsTakeEachOthersPlacesAtTheFirstStep) {
  const ClosedLoop run = runToEnd(lineScenario(), {}, [](auto) {});
  const Simulation& sim = *run.sim;
  EXPECT_EQ(std::vector<int>(sim.placeOf().begin(), sim.placeOf().end()), (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(sim.reassignments(), 1);
  EXPECT_EQ(sim.reassignedRobots(), 2);
  // Already on their places: they stay there (no robot crossed the middle one).
  double worst = 0.0;
  EXPECT_LT(finalPlaceError(sim, &worst), 0.05);
  EXPECT_NEAR(sim.offsetsW()[0].x(), 4.0, 1e-12);
  EXPECT_NEAR(sim.offsetsW()[2].x(), -4.0, 1e-12);
  // By id the two must pass the middle robot: without the passing rule (core/crossing_rule.hpp)
  // they have not both arrived at the end; with it (the default) every robot is on its place.
  const ClosedLoop by_id =
      runToEnd(lineScenario(), {"controller.escape.reassign_period=0", "controller.safety.pass_side=off"}, [](auto) {});
  EXPECT_EQ(by_id.sim->reassignments(), 0);
  EXPECT_EQ(std::vector<int>(by_id.sim->placeOf().begin(), by_id.sim->placeOf().end()), (std::vector<int>{0, 1, 2}));
  EXPECT_GT(finalPlaceError(*by_id.sim), 0.5);
  const ClosedLoop passing = runToEnd(lineScenario(), {"controller.escape.reassign_period=0"}, [](auto) {});
  EXPECT_EQ(passing.sim->reassignments(), 0);
  double passing_worst = 0.0;
  finalPlaceError(*passing.sim, &passing_worst);
  EXPECT_LT(passing_worst, 0.1);
}

TEST(PlaceAssignment, TheLawSeesTheNeighboursOfThePlaceItHolds) {
  // After the swap robot 0 holds place 2, whose neighbour is place 1 (robot 1); robot 2 holds
  // place 0 (neighbour place 1, robot 1); robot 1 holds place 1 (neighbours places 0 and 2,
  // robots 2 and 0). A law that records what it is told shows it.
  struct Seen {
    std::vector<int> ids;
    std::vector<double> distances;
    Vec2 offset;
  };
  struct Recorder : Controller {
    mutable std::vector<Seen> seen = std::vector<Seen>(3);
    Command control(const Observation& obs) const override {
      Seen& s = seen[static_cast<std::size_t>(obs.id)];
      s.ids.assign(obs.neighbor_id.begin(), obs.neighbor_id.end());
      s.distances.assign(obs.neighbor_distance.begin(), obs.neighbor_distance.end());
      s.offset = obs.offset_W;
      return {};
    }
  };
  ScenarioSpec spec = loadScenarioString(lineScenario(), "swap.yaml", {});
  auto recorder = std::make_shared<Recorder>();
  spec.controller.law = recorder;
  spec.controller.safety.enabled = false;
  Simulation sim(spec);
  sim.senseAndControl();
  const auto& s = recorder->seen;
  EXPECT_EQ(s[0].ids, (std::vector<int>{1}));
  EXPECT_EQ(s[1].ids, (std::vector<int>{2, 0}));
  EXPECT_EQ(s[2].ids, (std::vector<int>{1}));
  EXPECT_EQ(s[0].distances, (std::vector<double>{4.0}));
  EXPECT_EQ(s[0].offset, Vec2(4.0, 0.0));
  EXPECT_EQ(s[2].offset, Vec2(-4.0, 0.0));
  EXPECT_EQ(s[1].offset, Vec2(0.0, 0.0));
}

TEST(PlaceAssignment, ARobotOutsideARingReFormsWithoutTheOpening) {
  // Six ring places of radius 2 and a centre place; the centre's robot starts 5 m out (the
  // ring's places are 2 m apart, too close for it to pass between two robots: by id it stays
  // out without the opening, tests/escape/test_escape_open.cpp). With the places given anew it
  // takes a ring place and a ring robot takes the centre: nobody passes between two others,
  // and the opening is off.
  std::ostringstream s;
  s << "name: ring\nsim: {dt: 0.05, duration: 150}\n"
    << "controller: {type: potential, k_vl: 0.1, k_iv: 0.05, k_ob: 1.0, k_f: 0.6, rotate_obstacle_force: false, "
       "saturation: 1.0, safety: {enabled: true}, escape: {enabled: true, open_hold: 0}}\n"
    << "robot: {radius: 0.4, mass: 1.0, handle_length: 0.2, sensor: {rays: 24, range: 3.0}}\n";
  std::ostringstream offsets, starts;
  for (int k = 0; k < 6; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * (k + 0.5) / 6;
    offsets << "[" << 2.0 * std::cos(a) << ", " << 2.0 * std::sin(a) << "], ";
    starts << "[" << 2.0 * std::cos(a) - 0.2 << ", " << 2.0 * std::sin(a) << ", 0], ";
  }
  s << "robots: {count: 7, start: [" << starts.str() << "[-5, 0.3, 0]]}\n"
    << "formation: {shape: offsets, offsets: [" << offsets.str() << "[0, 0]], neighbors: none}\n"
    << "leader: {position: [0, 0]}\n";
  int contacts = 0;
  const ClosedLoop run = runToEnd(s.str(), {}, [&](auto c) { contacts += static_cast<int>(c.size()); });
  double worst = 0.0;
  finalPlaceError(*run.sim, &worst);
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(contacts, 0);
  EXPECT_GT(run.sim->reassignments(), 0);
  // Robot 6 (outside) no longer holds the centre place 6.
  EXPECT_NE(run.sim->placeOf()[6], 6);
}

TEST(PlaceAssignment, TheRunFolderSaysWhoHeldWhichPlace) {
  const std::filesystem::path dir = test::freshDir("place_assignment", "run");
  const std::filesystem::path yaml = dir.string() + ".yaml";
  {
    std::ofstream(yaml) << lineScenario() << "output: {trajectory_every: 1}\n";
  }
  const test::ShellResult r =
      test::shell(std::string(FORMSIM_BIN) + " run " + yaml.string() + " --out " + dir.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  // places.csv: the two changes of step 0.
  EXPECT_EQ(test::readFile(dir / "places.csv"), "step,t,robot,place\n0,0,0,2\n0,0,2,0\n");
  const nlohmann::json m = nlohmann::json::parse(test::readFile(dir / "metrics.json"));
  EXPECT_EQ(m["places"]["reassignments"], 1);
  EXPECT_EQ(m["places"]["robots_moved"], 2);
  EXPECT_EQ(m["places"]["final"], nlohmann::json::array({2, 1, 0}));
  // metrics.json's final offsets are each robot's position from the leader: robot 0 at +4.
  EXPECT_NEAR(m["final_offsets"][0][0].get<double>(), 4.0, 0.05);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(yaml);
}

}  // namespace
}  // namespace formsim
