// The loader's warnings for settings that cannot do what they seem to (issue 14): a seed with
// nothing random to seed, a run that ends before its leader has gone its way. Exact messages;
// the cases beside each one that must stay silent.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/loader.hpp"

namespace formsim {
namespace {

// Potential law, explicit starts, exact sensors, a 10 m path at 0.5 m/s (20 s) in 30 s.
constexpr const char* kExplicit = R"(name: w
sim: {duration: 30}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
)";

std::vector<std::string> warningsOf(const std::string& yaml, std::vector<std::string> overrides = {},
                                    std::optional<std::uint64_t> seed = std::nullopt) {
  LoadOptions o;
  o.overrides = std::move(overrides);
  o.seed = seed;
  return loadScenarioString(yaml, "w.yaml", o).warnings;
}

const std::string kUselessSeed =
    "seed 7 cannot change anything: the starts are explicit and robot.sensor.noise is 0, so every seed gives the same run";

TEST(ScenarioWarnings, NoWarningForAPlainDeterministicScenario) {
  EXPECT_TRUE(warningsOf(kExplicit).empty());
}

TEST(ScenarioWarnings, SeedWithNothingRandomIsUseless) {
  // In the file, by --set, or by --seed: each names a seed the run cannot use.
  EXPECT_EQ(warningsOf(std::string(kExplicit) + "seed: 7\n"), std::vector<std::string>{kUselessSeed});
  EXPECT_EQ(warningsOf(kExplicit, {"seed=7"}), std::vector<std::string>{kUselessSeed});
  EXPECT_EQ(warningsOf(kExplicit, {}, 7), std::vector<std::string>{kUselessSeed});
}

TEST(ScenarioWarnings, SeedIsUsefulWithEitherSourceOfRandomness) {
  // Sensor noise is drawn from the seed; so are random starts (positions and headings).
  EXPECT_TRUE(warningsOf(std::string(kExplicit) + "seed: 7\nrobot: {sensor: {noise: 0.01}}\n").empty());
  EXPECT_TRUE(warningsOf(kExplicit, {"robots.start={random: {region: [[-10, -10], [10, 10]], min_separation: 2}}"}, 7)
                  .empty());
  EXPECT_TRUE(
      warningsOf(kExplicit, {"robots.start={random: {region: [[-10, -10], [10, 10]], min_separation: 2, heading: 0}}"}, 7)
          .empty());
}

TEST(ScenarioWarnings, DurationEndingBeforeTheLeaderArrives) {
  EXPECT_EQ(warningsOf(kExplicit, {"sim.duration=12"}),
            std::vector<std::string>{"sim.duration 12 s ends before the leader reaches the end of its path (at 20 s: "
                                     "start_time 0 s + 10 m at 0.5 m/s); it stops 4 m short"});
  // The wait at the start counts; pacing can only make it later, and the message says so.
  EXPECT_EQ(warningsOf(kExplicit, {"leader.start_time=15", "leader.pacing={enabled: true}"}),
            std::vector<std::string>{"sim.duration 30 s ends before the leader reaches the end of its path (at 35 s: "
                                     "start_time 15 s + 10 m at 0.5 m/s, later when leader.pacing slows it); it stops "
                                     "2.5 m short"});
  // Arriving exactly at the end is in time.
  EXPECT_TRUE(warningsOf(kExplicit, {"sim.duration=20"}).empty());
  // A fixed leader has no path to finish.
  EXPECT_TRUE(warningsOf(kExplicit, {"leader={position: [0, 0]}", "sim.duration=1"}).empty());
}

TEST(ScenarioWarnings, LeaderWithSpeedZeroNeverGoesItsWay) {
  EXPECT_EQ(warningsOf(kExplicit, {"leader.speed=0"}),
            std::vector<std::string>{"leader.speed is 0: the leader stays at the first waypoint and never goes along "
                                     "its 10 m path"});
}

TEST(ScenarioWarnings, GraphLawDoesNotFollowTheLeaderSoItsPathIsNotWarnedAbout) {
  const std::vector<std::string> w =
      warningsOf(kExplicit, {"controller={type: graph, u_max: 1.0}", "sim.duration=1", "leader.speed=0.5"});
  for (const std::string& s : w) EXPECT_EQ(s.find("leader reaches"), std::string::npos) << s;
}

}  // namespace
}  // namespace formsim
