#pragma once
// The generated workload of `formsim bench` (issue 6, docs/performance.md): N robots in
// formations of 12 on circles, each group following its own leader path (straight for even
// groups, a two-segment polyline for odd ones) across a field of random boxes and circles
// covering about 5 % of its area; 16 rays × 3 m sensing, the potential controller with the
// obstacle-force rotation (eq. 3.10–3.14) and robot–robot repulsion, motor limits, Box2D.
//
// Layout: the field is a square grid of cells of `cell` metres, one group per cell (the last
// group may have fewer than 12 robots). Each cell gets its own obstacles, kept out of a disk
// around the group's start so no robot starts inside one. Everything comes from the seed
// through core/rng.hpp (counter-based), so the workload is the same on every machine.

#include <cstdint>
#include <string>

#include "scenario/spec.hpp"

namespace formsim {

struct BenchWorkloadDef {
  int robots = 1000;              ///< N [-], 1..ScenarioSpec::kMaxRobots
  int group_size = 12;            ///< robots per formation [-], >= 3 (a circle)
  double cell = 24.0;             ///< side of one group's square cell [m], > formation diameter + 4 m
  double obstacle_fraction = 0.05;///< area covered by obstacles [-], in [0, 0.3]
  double leader_speed = 0.5;      ///< [m/s], >= 0
  double duration = 10.0;         ///< simulated time of the scenario [s], > 0 (runs may stop earlier)
  int threads = 1;                ///< sim.threads, 1..64
  std::uint64_t seed = 6;         ///< any value
  /// The registered law the robots run, with its defaults; "potential" is the tuned thesis law
  /// below. Must be a law of offsets around a leader (groups).
  std::string controller = "potential";
};

/// The scenario (potential controller, groups, obstacles, starts on the places). Throws
/// std::invalid_argument for values out of the documented ranges.
ScenarioSpec benchScenario(const BenchWorkloadDef& def);

/// Obstacle area of the generated field divided by the field's area [-] (for the table).
double obstacleCoverage(const ScenarioSpec& spec, const BenchWorkloadDef& def);

}  // namespace formsim
