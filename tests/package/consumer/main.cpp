// The package test's consumer: a user program built against an installed formsim.
//
// It loads a 2 s scenario from a YAML string, runs it step by step with the library's
// Simulation and RunMetrics, runs it once more through runScenario(), and checks what can be
// checked exactly. Exit 0 when every check holds, 1 otherwise (each failure is printed).
// argv[1]: a writable directory for runScenario's outputs.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/metrics.hpp"
#include "sim/run.hpp"
#include "sim/run_metrics.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace {

// Three robots, their handles 1 m from their places, a leader moving at 0.5 m/s along +x.
// Fast gains with the damping relative to the leader (docs/model.md §2: no steady lag), so
// the formation error falls well within the 2 s (measured: 1 m -> 0.011 m). No neighbours,
// written as three empty lists: `neighbors: none` (an empty neighbour vector) makes
// Simulation's constructor index past the end at the time of writing (reported).
constexpr const char* kScenario = R"(
name: consumer_check
sim: {dt: 0.01, duration: 2}
robots:
  count: 3
  start: [[-1.2, 2, 0], [-1.2, -2, 0], [-3.2, 0, 0]]
formation:
  shape: offsets
  offsets: [[0, 2], [0, -2], [-2, 0]]
  neighbors: [[], [], []]
controller: {type: potential, k_vl: 4, k_iv: 0, k_f: 4, damping: relative}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
)";

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s  %s\n", ok ? "pass" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const formsim::ScenarioSpec spec = formsim::loadScenarioString(kScenario, "consumer_check");
  check(spec.count == 3, "the loader read 3 robots");

  formsim::Simulation sim(spec);
  formsim::RunMetrics metrics(spec);
  check(sim.totalSteps() == 200, "2 s at dt = 0.01 s is 200 steps");

  double initial_error = -1, final_error = -1;
  bool consistent = true;
  for (;;) {
    sim.senseAndControl();
    const formsim::MetricsSample sample = metrics.sample(sim);
    // RunMetrics' formation error is core's formationError on the snapshot (run_metrics.hpp).
    const double direct = formsim::formationError(sim.handlePositions(), sim.leader().p_WVL, sim.offsetsW());
    consistent = consistent && sample.formation_error == direct;
    if (initial_error < 0) initial_error = sample.formation_error;
    final_error = sample.formation_error;
    if (sim.finished()) break;
    sim.advance();
    metrics.addContacts(sim);
  }
  check(consistent, "RunMetrics::sample equals core formationError at every step");
  // Handles start 1 m behind their places (axle 1.2 m behind, L = 0.2 m): RMS error 1 m.
  check(std::abs(initial_error - 1.0) < 1e-6, "initial formation error is 1 m (measured " + std::to_string(initial_error) + ")");
  check(std::isfinite(final_error) && final_error < 0.1 * initial_error,
        "formation error down to a tenth in 2 s (final " + std::to_string(final_error) + " m)");
  check(std::abs(sim.time() - 2.0) < 1e-12, "the run ends at t = 2 s");
  // The leader moves 0.5 m/s × 2 s along +x from the origin (core/leader_path.hpp).
  check((sim.leader().p_WVL - formsim::Vec2(1.0, 0.0)).norm() < 1e-12, "the leader is at (1, 0) at the end");
  check(metrics.robotRobotCollisions() == 0 && metrics.robotObstacleCollisions() == 0, "no collisions");

  // The same scenario through runScenario: the same step loop, so the same final error, bit
  // for bit (formsim is deterministic), written to metrics.json.
  const std::string out_dir = argv[1];
  formsim::RunOptions options;
  options.out_dir = out_dir;
  options.quiet = true;
  check(formsim::runScenario(spec, options) == formsim::kExitOk, "runScenario returns kExitOk");
  std::ifstream in(out_dir + "/metrics.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  check(!doc.is_discarded() && doc.value("complete", false), "metrics.json is complete");
  check(!doc.is_discarded() && doc["formation_error"]["final"].get<double>() == final_error,
        "metrics.json's final formation error equals the step loop's");

  // A value out of range is a ScenarioError naming its key (the loader, linked with yaml-cpp).
  bool threw = false;
  try {
    formsim::LoadOptions bad;
    bad.overrides = {"controller.k_vl=-1"};
    formsim::loadScenarioString(kScenario, "consumer_check", bad);
  } catch (const formsim::ScenarioError& e) {
    threw = e.key() == "controller.k_vl";
  }
  check(threw, "--set controller.k_vl=-1 throws ScenarioError with key controller.k_vl");

  std::printf("%s: %d check(s) failed\n", argv[0], failures);
  return failures == 0 ? 0 : 1;
}
