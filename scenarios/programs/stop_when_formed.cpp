// stop_when_formed: a scenario as a C++ program (docs/library.md).
//
// Runs a scenario file step by step with the library's Simulation and stops as soon as the
// formation error has stayed below a tolerance for a hold time (default 5 s), or at the
// scenario's duration, whichever comes first. A YAML file cannot say this: `formsim run`
// always runs to the end, and its converged_time is only known afterwards.
//
//   stop_when_formed [SCENARIO] [--tolerance M] [--hold S] [--set KEY=VALUE]... [--seed N] [--json]
//
// Prints the stop time, the final formation and shape errors and the collisions (one JSON
// object on stdout with --json). Exit status: 0 formed, 1 not formed by the end of the
// scenario (or the run diverged), 2 bad input (scenario or arguments).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "os/printable.hpp"
#include "sim/run_metrics.hpp"
#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace {

struct Options {
  std::string scenario = FORMSIM_DEFAULT_SCENARIO;  // set by scenarios/CMakeLists.txt
  std::optional<double> tolerance;  ///< [m], > 0; default: the scenario's output.convergence_tolerance
  double hold = 5.0;                ///< [s], >= 0: how long the error must stay below the tolerance
  std::vector<std::string> overrides;
  std::optional<long long> seed;
  bool json = false;
};

struct Outcome {
  bool formed = false;
  double stop_time = 0;                   ///< [s]
  std::optional<double> below_since;      ///< [s] start of the last stretch below the tolerance
  double held = 0;                        ///< [s] length of that stretch at the stop (0 if above)
  double formation_error = 0, shape_error = 0;  ///< [m] at the stop
  std::int64_t robot_robot = 0, robot_obstacle = 0;
  std::string failure;                    ///< non-empty when the run diverged
};

/// The step loop (sense, control, measure, then apply, step, drain), with the custom stop.
/// The hold is counted in steps so that the condition does not depend on rounding of k·dt.
Outcome run(const formsim::ScenarioSpec& spec, double tolerance, double hold) {
  formsim::Simulation sim(spec);
  formsim::RunMetrics metrics(spec);
  const auto hold_steps = static_cast<std::int64_t>(std::ceil(hold / spec.sim.dt - 1e-9));
  std::optional<std::int64_t> below_since;  // first step of the current stretch below tolerance
  Outcome out;
  for (;;) {
    sim.senseAndControl();  // phases 1-2: the snapshot of step k
    const formsim::MetricsSample sample = metrics.sample(sim);
    out.stop_time = sim.time();
    out.formation_error = sample.formation_error;
    out.shape_error = sample.shape_error;
    if (!std::isfinite(sample.formation_error)) {
      out.failure = "the formation error is not finite at t = " + std::to_string(sim.time()) + " s";
      break;
    }
    if (sample.formation_error < tolerance) {
      if (!below_since) below_since = sim.stepIndex();
      if (sim.stepIndex() - *below_since >= hold_steps) {
        out.formed = true;
        break;
      }
    } else {
      below_since.reset();
    }
    if (sim.finished()) break;
    sim.advance();            // phases 3-5: apply, step, drain
    metrics.addContacts(sim);
  }
  if (below_since) {
    out.below_since = static_cast<double>(*below_since) * spec.sim.dt;
    out.held = static_cast<double>(sim.stepIndex() - *below_since) * spec.sim.dt;
  }
  out.robot_robot = metrics.robotRobotCollisions();
  out.robot_obstacle = metrics.robotObstacleCollisions();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"Run a scenario until its formation has held (error below a tolerance) for a while"};
  app.add_option("scenario", opt.scenario, "scenario file (YAML, docs/scenario-format.md)")->capture_default_str();
  app.add_option("--tolerance", opt.tolerance, "formation error bound [m] (default: the scenario's output.convergence_tolerance)")
      ->check(CLI::PositiveNumber);
  app.add_option("--hold", opt.hold, "how long the error must stay below the tolerance [s]")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--set", opt.overrides, "override a scenario key: KEY=VALUE; repeatable")->type_name("KEY=VALUE");
  app.add_option("--seed", opt.seed, "replace the scenario's seed")->check(CLI::NonNegativeNumber);
  app.add_flag("--json", opt.json, "print the outcome as one JSON object on stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  formsim::ScenarioSpec spec;
  try {
    formsim::LoadOptions load;
    load.overrides = opt.overrides;
    if (opt.seed) load.seed = static_cast<std::uint64_t>(*opt.seed);
    spec = formsim::loadScenarioFile(opt.scenario, load);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stop_when_formed: %s\n", formsim::terminalSafe(e.what()).c_str());
    return 2;
  }
  if (!std::isfinite(opt.hold)) {
    std::fprintf(stderr, "stop_when_formed: --hold must be finite\n");
    return 2;
  }
  const double tolerance = opt.tolerance.value_or(spec.output.convergence_tolerance);

  Outcome out;
  try {
    out = run(spec, tolerance, opt.hold);
  } catch (const std::exception& e) {
    out.failure = e.what();
  }

  if (opt.json) {
    nlohmann::json j = {{"scenario", spec.name},
                        {"formed", out.formed},
                        {"stop_time", out.stop_time},
                        {"duration", spec.sim.duration},
                        {"tolerance", tolerance},
                        {"hold", opt.hold},
                        {"below_since", out.below_since ? nlohmann::json(*out.below_since) : nlohmann::json(nullptr)},
                        {"held", out.held},
                        {"formation_error", out.formation_error},
                        {"shape_error", out.shape_error},
                        {"collisions", {{"robot_robot", out.robot_robot}, {"robot_obstacle", out.robot_obstacle}}}};
    if (!out.failure.empty()) j["failure"] = out.failure;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("scenario %s (%s)\n", spec.name.c_str(), spec.source.c_str());
    if (out.formed) {
      std::printf("formed: stopped at t = %.3f s, the formation error below %g m since t = %.3f s\n", out.stop_time,
                  tolerance, *out.below_since);
    } else if (out.failure.empty()) {
      std::printf("not formed: the error did not stay below %g m for %g s by t = %.3f s\n", tolerance, opt.hold,
                  out.stop_time);
    } else {
      std::printf("failed at t = %.3f s: %s\n", out.stop_time, out.failure.c_str());
    }
    std::printf("formation error %.6f m, shape error %.6f m\n", out.formation_error, out.shape_error);
    std::printf("collisions: robot-robot %lld, robot-obstacle %lld\n", static_cast<long long>(out.robot_robot),
                static_cast<long long>(out.robot_obstacle));
  }
  return out.formed ? 0 : 1;
}
